"""The one list of contact laws: ``LAWS``. Adding a law is its module plus one entry here.

Everything that needs to know the laws reads this list: the config schema (``contact.law``
and one section per law), the compiled contact force (``contact_force``: a law's id in the
kernels is its index here), the time-step choice (each law's ``step_limits``), the CLI's
``--law`` choices. Each module is checked against the contract (``contract.check_law``) when
this module is imported, so an incomplete law fails at once, not in a run.

``register`` adds a law defined outside the package (a research variant, a test's toy law). It
must be called before the config schema or the compiled contact force are imported: both
read the list once, and a law registered later is refused by them with that message.
"""

from types import ModuleType

from ..jit import use_own_cache
from . import burger, hooke, kelvin_voigt
from .contract import check_law, check_registry

#: the registry: the laws pcdem knows, by ``contact.law`` name
LAWS: tuple[ModuleType, ...] = (burger, kelvin_voigt, hooke)
check_registry(LAWS, check_law)
#: the package's own laws: what a process that registers nothing compiles
BUILT_IN = LAWS


def register(module: ModuleType) -> None:
    """Add a law module to the registry (checked first); see the module docstring."""
    global LAWS
    check_registry((*LAWS, module), check_law)
    LAWS = (*LAWS, module)
    use_own_cache(module)  # its kernels differ from a plain process's: jit/cache_guard.py


def names() -> tuple[str, ...]:
    return tuple(law.NAME for law in LAWS)


def paste_law_names() -> tuple[str, ...]:
    """The laws that model the paste layer: those a specimen run can use."""
    return tuple(law.NAME for law in LAWS if law.PASTE_LAYER)


def get_law(name: str) -> ModuleType:
    """The law module registered under ``name`` (a ``ContactConfig.law`` value)."""
    for law in LAWS:
        if law.NAME == name:
            return law
    raise KeyError(f"unknown contact law {name!r}; known: {', '.join(names())}")
