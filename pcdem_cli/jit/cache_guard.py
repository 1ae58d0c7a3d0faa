"""The guards against stale kernels in Numba's on-disk cache.

Numba checks only the source file of a cached function itself, not the files of the
functions it calls, so after an edit of a law, a wall or an effect the engine's cached
kernels would silently keep the old machine code. A fingerprint of every source with
compiled code, stored beside the engine's cache, catches that (``drop_stale_cache``).

A registration (``laws.registry.register``, ``laws.effects.registry.register``) changes the
kernels without changing their files: the contact force and everything that inlines it are
compiled with the registered law or effect in a slot that a plain process leaves empty. Both
kinds of process would otherwise share one cache index, and the one that compiles second loads
the other's kernels (a registered law's force then falls to the empty slot: zero). So a process
that registers moves its cache to a folder of its own (``use_own_cache``), named by the
package's sources and the registered modules' sources.
"""

import functools
import hashlib
import os
import tempfile
from pathlib import Path
from types import ModuleType

import numba
import numba.core.config


def _sources_fingerprint(folders) -> str:
    digest = hashlib.sha256()
    for folder in folders:
        for path in sorted(Path(folder).rglob("*.py")):
            digest.update(path.name.encode())
            digest.update(path.read_bytes())
    return digest.hexdigest()


#: package folders with cached kernels that call into sources of other files
_GUARDED = ("engine", "laws", "laws/effects", "calibrate")
#: the sources those kernels call into (``laws`` includes ``laws/effects``)
_FINGERPRINTED = ("jit", "engine", "laws")


def _package() -> Path:
    return Path(os.path.abspath(__file__)).parent.parent


@functools.cache
def _package_fingerprint() -> str:
    """The fingerprint of the sources the kernels call into, read once per process (the
    guard and a registration's folder both need it)."""
    return _sources_fingerprint([_package() / folder for folder in _FINGERPRINTED])


def _cache_folder(source_folder: Path) -> Path:
    """Where Numba keeps the cache of a source folder: beside it, or under NUMBA_CACHE_DIR in a
    folder named as Numba names it (the folder's name and the SHA-1 of its path)."""
    if not numba.config.CACHE_DIR:
        return source_folder / "__pycache__"
    digest = hashlib.sha1(str(source_folder).encode()).hexdigest()
    return Path(numba.config.CACHE_DIR) / f"{source_folder.name}_{digest}"


def drop_stale_cache() -> None:
    """Delete the cached kernels of the engine, the laws and their callers when any engine or
    law source has changed.

    Numba checks only the source file of the cached function itself, not the functions it
    calls from other modules, so an edit there would silently keep the old machine code: an
    engine kernel calling the walls or a law, the effects chain calling an effect's ``apply``,
    the laws calling ``tangential``, the calibration's fast loop calling the Burger law. A
    fingerprint of the engine and law sources, stored beside the engine's cache, catches it.
    Where the cache folder cannot be written, Numba uses another one and this guard does
    nothing.
    """
    package = _package()
    engine = package / "engine"
    cache = _cache_folder(engine)
    stamp = cache / "engine_sources.sha256"
    fingerprint = _package_fingerprint()
    try:
        if stamp.exists() and stamp.read_text() == fingerprint:
            return
        cache.mkdir(parents=True, exist_ok=True)
        for folder in _GUARDED:
            cached = _cache_folder(package / folder)
            for pattern in ("*.nbi", "*.nbc"):
                for path in cached.glob(pattern):
                    path.unlink(missing_ok=True)
        stamp.write_text(fingerprint)
    except OSError:
        return


#: the modules registered in this process, in order, and the cache folder they were given
_registered: list[ModuleType] = []
_own_cache: dict[str, str] = {}


def _module_source(module: ModuleType) -> bytes:
    """A module's source file, or only its name where it has none (defined at run time)."""
    path = getattr(module, "__file__", None)
    try:
        return module.__name__.encode() + (Path(path).read_bytes() if path else b"")
    except OSError:
        return module.__name__.encode()


def own_cache_folder(modules) -> Path:
    """The cache folder of a process that registered ``modules``: under the user's
    NUMBA_CACHE_DIR if there is one, else beside the package's sources (a temporary folder if
    those cannot be written). Its name changes with any package or registered source, so it
    never holds kernels of other sources and needs no stamp."""
    digest = hashlib.sha256(_package_fingerprint().encode())
    for module in modules:
        digest.update(_module_source(module))
    name = f"registered_{digest.hexdigest()[:16]}"
    base = _own_cache.get("base")
    if base is None:  # the first registration: the cache the process was started with
        base = numba.config.CACHE_DIR or str(_package() / "__pycache__")
        _own_cache["base"] = base
    try:  # Numba makes the folder; where the base cannot be written, it would give up caching
        Path(base).mkdir(parents=True, exist_ok=True)
        tempfile.TemporaryFile(dir=base).close()
    except OSError:
        base = tempfile.gettempdir()
    return Path(base) / name


def use_own_cache(module: ModuleType) -> None:
    """Move this process's Numba cache to the folder of its registrations (``module`` added);
    kernels defined from now on (the contact force, the effects chain, the engine: all
    imported after a registration) are cached there."""
    _registered.append(module)
    _own_cache["folder"] = str(own_cache_folder(_registered))
    keep_own_cache()


def keep_own_cache() -> None:
    """Re-assert the registrations' cache folder. Numba re-reads its settings from the
    environment at a compile when a NUMBA_ variable changed (the threading-layer choice of
    ``prepare`` does), which would put the cache back: so the change is read now, first."""
    folder = _own_cache.get("folder")
    if folder is None:
        return
    numba.core.config.reload_config()
    numba.config.CACHE_DIR = folder
