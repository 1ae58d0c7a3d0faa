"""The guard against stale kernels in Numba's on-disk cache.

Numba checks only the source file of a cached function itself, not the files of the
functions it calls, so after an edit of a law, a wall or an effect the engine's cached
kernels would silently keep the old machine code. A fingerprint of every source with
compiled code, stored beside the engine's cache, catches that.
"""

import hashlib
import os
from pathlib import Path

import numba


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
    package = Path(os.path.abspath(__file__)).parent.parent
    engine = package / "engine"
    cache = _cache_folder(engine)
    stamp = cache / "engine_sources.sha256"
    fingerprint = _sources_fingerprint([package / folder for folder in _FINGERPRINTED])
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
