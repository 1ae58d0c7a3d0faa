"""The contract between the framework and a contact law or an effect, checked at import.

What a law and an effect see of one contact at one step is one record, ``Contact`` (SI):

* ``u``: overlap of the outer layers (m): (R_T,i + R_T,j) - distance, or R_T,i - distance to
  the wall (``wall=True``; ``r_j``, ``t_j`` are then 0). u < 0 is a gap.
* ``u_dot``: du/dt, positive when approaching; ``dt``: the time step (s).
* ``r_*``: core radius R_ag, ``t_*``: paste thickness t_eq (m); ``m_eff``: effective mass (kg).
* ``(dsx, dsy, dsz)``: relative tangential displacement increment of i w.r.t. j at the contact
  point over this step, in the tangent plane; ``(nx, ny, nz)``: unit normal from i to j.
* ``(wx, wy, wz)``: angular velocity of i relative to j (ω_i − ω_j; ω_i at a wall), rad/s.

A **law** is one module of ``pcdem_cli/laws/`` plus its line in ``registry.LAWS``. It declares:

``NAME``, ``SUMMARY``
    the value of ``contact.law`` that selects it, and one line for help texts.
``Params``
    the pydantic model of its config section ``contact.<NAME>`` (None: it has none).
``PARAMS``, ``pack(contact) -> np.ndarray``
    the names of its float64 parameter row and the row from a ``ContactConfig`` (SI, K
    applied). Values enter the kernels only through this row, so changing one never
    recompiles anything.
``SCALED_BY_K``
    the entries of ``PARAMS`` that ``contact.scaling_K`` multiplies (paper §6.2); a contract
    test checks that ``pack`` scales exactly these.
``HISTORY``
    the names of its per-contact float64 history slots. Slot 0 is ``"state"``; 0.0 means "no
    contact": when the law leaves it at 0 the contact is forgotten (its row is cleared, the
    effects do not act) and the law returns zero force.
``reach(t_i, t_j, params) -> float`` (njit)
    largest gap (the most negative u) at which an *existing* contact still carries force. New
    contacts form only at u > 0; the neighbour cutoff is widened by it. ``t_j = 0`` at a wall.
``force(c: Contact, params, hist) -> (fn, ftx, fty, ftz)`` (njit, allocation-free)
    ``fn`` the normal force (N, positive = repulsive: pushes i away from j), ``ft*`` the
    tangential force on i (N); ``hist`` (the contact's row) is updated in place. A pure
    function of its arguments and the row; its ``.py_func`` runs as plain Python for tests.
``step_limits(params, volume_m3) -> (stiffness N/m, explicit dashpot N·s/m)``
    what the law's stiffest spring and strongest *explicit* dashpot are at a paste overlap
    ``volume_m3`` (the core contact excluded: the run's numerics choose that stiffness), so
    that the automatic time step resolves the law.
``PASTE_LAYER``
    whether the law models the paste layer (the specimen runs need one).
``COEFFICIENTS``
    ``{column: PARAMS entry}``: coefficients per unit paste volume, reported times V_u in the
    single-contact record (``pcdem contact``).

An **effect** (``pcdem_cli/laws/effects/``, see that package) declares ``NAME``, ``Params``,
``PARAMS``, ``pack``, ``SCALED_BY_K`` (the ``Params`` fields that ``contact.scaling_K``
multiplies: a paste property is written for the two-sphere paste, K = 1, like Table 2),
``HISTORY``, ``step_limits(p, volume_m3, radius_m)`` (as a law's, at a contact between cores of
effective radius ``radius_m``: a film force depends on it), ``SIGNATURE``, ``APPLIES_TO`` (the
experiments the diagnosis tries it on; empty only with ``NOT_A_CANDIDATE``, the reason) and
``apply(c: Contact, f, params, hist) -> f`` with f = (fn, ftx, fty, ftz, mx, my, mz): the
forces and the effects' torque M on i so far (a couple: −M acts on j), its term added.
"""

from collections import namedtuple

import numpy as np

#: one contact at one step, as the law and the effects see it (module docstring)
Contact = namedtuple("Contact", ("u", "u_dot", "dt", "r_i", "t_i", "r_j", "t_j", "wall",
                                 "m_eff", "dsx", "dsy", "dsz", "nx", "ny", "nz",
                                 "wx", "wy", "wz"))

LAW_ATTRIBUTES = ("NAME", "SUMMARY", "Params", "PARAMS", "pack", "SCALED_BY_K", "HISTORY",
                  "reach", "force", "step_limits", "PASTE_LAYER", "COEFFICIENTS")
EFFECT_ATTRIBUTES = ("NAME", "Params", "PARAMS", "pack", "SCALED_BY_K", "HISTORY", "apply",
                     "step_limits", "SIGNATURE", "APPLIES_TO", "FITTING")
EXPERIMENTS = ("two_sphere", "specimen")


class ContractError(RuntimeError):
    """A registered law or effect does not declare what the framework needs."""


def contact(u=0.0, u_dot=0.0, dt=1.0e-4, r_i=0.0, t_i=0.0, r_j=0.0, t_j=0.0, wall=False,
            m_eff=1.0, ds=(0.0, 0.0, 0.0), n=(0.0, 0.0, 1.0), w=(0.0, 0.0, 0.0)) -> Contact:
    """A ``Contact`` built from Python values, every field coerced to the type the kernels
    are compiled for (a float given as an int would compile another specialisation)."""
    return Contact(float(u), float(u_dot), float(dt), float(r_i), float(t_i), float(r_j),
                   float(t_j), bool(wall), float(m_eff), *map(float, ds), *map(float, n),
                   *map(float, w))


def _missing(module, attributes) -> list[str]:
    return [a for a in attributes if not hasattr(module, a)]


def _fail(module, problem: str):
    raise ContractError(f"{module.__name__}: {problem} (the contract: pcdem_cli/laws/contract.py)")


def _names(module, attribute):
    names = getattr(module, attribute)
    if not isinstance(names, tuple) or not all(isinstance(n, str) for n in names):
        _fail(module, f"{attribute} must be a tuple of names")
    if len(set(names)) != len(names):
        _fail(module, f"{attribute} repeats a name")
    return names


def _compiled(module, attribute):
    if not hasattr(getattr(module, attribute), "py_func"):
        _fail(module, f"{attribute} must be a numba.njit function")


def check_law(module) -> None:
    """Raise ContractError unless ``module`` declares everything a law must."""
    missing = _missing(module, LAW_ATTRIBUTES)
    if missing:
        _fail(module, f"a law must declare {', '.join(missing)}")
    params = _names(module, "PARAMS")
    history = _names(module, "HISTORY")
    if not history or history[0] != "state":
        _fail(module, 'HISTORY must start with the slot "state"')
    unknown = [n for n in _names(module, "SCALED_BY_K") if n not in params]
    unknown += [n for n in module.COEFFICIENTS.values() if n not in params]
    if unknown:
        _fail(module, f"{', '.join(unknown)} named but not in PARAMS")
    _compiled(module, "reach")
    _compiled(module, "force")


def check_effect(module) -> None:
    """Raise ContractError unless ``module`` declares everything an effect must."""
    missing = _missing(module, EFFECT_ATTRIBUTES)
    if missing:
        _fail(module, f"an effect must declare {', '.join(missing)}")
    _names(module, "PARAMS")
    _names(module, "HISTORY")
    unknown = [n for n in _names(module, "SCALED_BY_K") if n not in module.Params.model_fields]
    if unknown:
        _fail(module, f"{', '.join(unknown)} named in SCALED_BY_K but not fields of Params")
    _fitting(module)
    _compiled(module, "apply")


def _fitting(module) -> None:
    """FITTING: a fitting (its fitted and held fields, Params fields; bounds in order) for
    each experiment the effect applies to, and none for any other."""
    fitting, applies = module.FITTING, tuple(module.APPLIES_TO)
    unknown = [e for e in applies if e not in EXPERIMENTS]
    if unknown:
        _fail(module, f"APPLIES_TO names {', '.join(unknown)}; allowed: {', '.join(EXPERIMENTS)}")
    if not applies and not getattr(module, "NOT_A_CANDIDATE", ""):
        _fail(module, "APPLIES_TO is empty: an effect the diagnosis never tries says why in "
              "NOT_A_CANDIDATE")
    if not isinstance(fitting, dict) or sorted(fitting) != sorted(applies):
        _fail(module, f"FITTING must map each experiment of APPLIES_TO ({', '.join(applies)}) "
              "to its fitting.Fitting")
    fields = module.Params.model_fields
    for experiment, spec in fitting.items():
        names = [f.name for f in getattr(spec, "fitted", ())] + list(getattr(spec, "fixed", {}))
        if not getattr(spec, "fitted", ()):
            _fail(module, f"FITTING[{experiment!r}] fits no field")
        bad = [n for n in names if n not in fields]
        if bad:
            _fail(module, f"FITTING[{experiment!r}] names {', '.join(bad)}, not fields of Params")
        reversed_ = [f.name for f in spec.fitted if not f.lower < f.upper]
        if reversed_:
            _fail(module, f"FITTING[{experiment!r}]: {', '.join(reversed_)} has lower >= upper")


def check_registry(modules, check) -> None:
    """Check every module of a registry with ``check`` (``check_law`` or ``check_effect``),
    and that no name is registered twice."""
    for module in modules:
        check(module)
    names = [module.NAME for module in modules]
    twice = sorted({n for n in names if names.count(n) > 1})
    if twice:
        raise ContractError(f"names registered twice: {', '.join(twice)}")


def check_row(module, row: np.ndarray) -> np.ndarray:
    """A packed row as the kernels need it: float64, one value per PARAMS entry."""
    row = np.asarray(row, dtype=np.float64)
    if row.shape != (len(module.PARAMS),):
        _fail(module, f"pack returned {row.shape[0] if row.ndim == 1 else row.shape} values "
              f"for {len(module.PARAMS)} PARAMS")
    return row
