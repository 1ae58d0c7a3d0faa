"""Optional extra physics added on top of a contact law, one module per effect.

Recipe for a new effect ``<name>``:

1. ``effects/<name>.py`` declares ``NAME``, a pydantic ``Params`` model (unit-suffixed fields),
   ``HISTORY`` and ``PARAMS`` (names of its history slots and packed parameters), ``pack(p)``
   (float64 row of len(PARAMS) from a validated ``Params``), an njit ``reach(t_i, t_j, params)``
   and an njit ``apply(u, u_dot, dt, r_i, t_i, r_j, t_j, wall, m_eff, dsx, dsy, dsz, nx, ny, nz,
   wx, wy, wz, fn, ftx, fty, ftz, mx, my, mz, params, hist) -> (fn, ftx, fty, ftz, mx, my, mz)``
   that returns the forces and the torque with its contribution added. The arguments are the
   law's (``pcdem_cli.laws``), plus (wx, wy, wz), the angular velocity of i relative to j
   (ω_i − ω_j; ω_i at a wall), rad/s; (mx, my, mz) is the effects' torque on i so far (N·m), a
   couple: the engine applies −M to j. An effect without a torque returns mx, my, mz as given.
   It also declares ``step_limits(p, volume_m3) -> (stiffness N/m, dashpot N·s/m)``, what it
   adds to the stiffest spring and the strongest explicit dashpot of a contact with that paste
   overlap, so that the automatic time step resolves it (a force that flips with the sign of a
   speed is written as a stiff spring-slider, not a steep rate function: that keeps it finite).
2. ``chain.py``: append the module to ``EFFECTS`` (the registry line; the chain's fixed slots
   pick it up, and a contract test fails if a module in this folder is not registered;
   ``common.py`` holds what several effects share and is not one).
3. A config switches it on with ``contact.effects: {<name>: {...its Params...}}``.

Why a fixed chain with a packed on/off flag rather than a factory of composed closures: Numba's
``cache=True`` keys compiled code by the defining function and file, so closures built at run time
over different effect sets cannot be cached reliably, and passing functions as arguments makes
one specialisation per function object. A fixed chain compiles once, caches, and switching an
effect on or off, or changing its values, only changes the packed float row: no recompilation,
and an off effect costs one load and one predictable branch per contact.
"""

# The guard against stale Numba caches (``engine.jit.drop_stale_cache``, run on importing the
# engine package) must run before the chain's cached code is first loaded: the chain's cache
# is keyed by chain.py alone and would not notice an edit to an effect's ``apply``.
import pcdem_cli.engine  # noqa: E402, F401
