"""The output folder of a command, checked before any work is done (and before anything is made).

A path that is a file, a folder that cannot be made or written, or a disk with too little free
space is a user mistake reported in one line (exit 2) before a specimen is poured, not a
traceback after minutes of work. ``free_bytes`` is a floor, not an estimate: a run writes tens
of megabytes (snapshots), a table a few kilobytes.
"""

import shutil
import tempfile
from pathlib import Path

from ..errors import UserError

MIB = 2**20
#: free space a run's folder needs at least (a specimen's run.h5 with its snapshots)
RUN_FREE_BYTES = 50 * MIB
#: free space a command that writes tables and figures needs at least
TABLES_FREE_BYTES = 5 * MIB


def check_output_dir(path: Path, option: str = "--out",
                     free_bytes: int = RUN_FREE_BYTES) -> Path:
    """UserError unless ``path`` can be the output folder: not a file, in a folder that can
    be written (``path`` itself, or the nearest of its parents that exists: the command makes
    the rest), on a disk with ``free_bytes`` free. Nothing is made here."""
    path = Path(path)
    where = f"{path}: {option}"
    if path.exists() and not path.is_dir():
        raise UserError(f"{where}: exists and is a file; give a folder (made if missing)")
    existing = next(p for p in (path, *path.parents) if p.exists())
    if not existing.is_dir():
        raise UserError(f"{where}: {existing} is a file, not a folder")
    try:
        with tempfile.TemporaryFile(dir=existing):
            pass
    except OSError as err:
        raise UserError(f"{where}: {existing} cannot be written ({err.strerror}); give a "
                        "folder you can write to") from None
    free = shutil.disk_usage(existing).free
    if free < free_bytes:
        raise UserError(f"{where}: only {free / MIB:.1f} MiB free on its disk, at least "
                        f"{free_bytes / MIB:.0f} MiB are needed; free some space or give a "
                        "folder on another disk")
    return path
