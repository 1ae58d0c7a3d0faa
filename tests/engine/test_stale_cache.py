"""The stale-cache guard clears the cached kernels of the engine, the laws (the effects chain
included) and the calibration's fast loop when an engine or law source changes, and nothing
else; with the sources unchanged it leaves the cache alone."""

import os
from pathlib import Path

import numba

from pcdem_cli.jit import cache_guard as jit

PACKAGE = Path(os.path.abspath(jit.__file__)).parent.parent  # as Numba names its folders


def test_a_changed_source_clears_the_guarded_caches_only(tmp_path, monkeypatch):
    monkeypatch.setattr(numba.config, "CACHE_DIR", str(tmp_path))
    guarded = [jit._cache_folder(PACKAGE / folder) for folder in jit._GUARDED]
    other = tmp_path / "elsewhere_0123"
    for folder in [*guarded, other]:
        folder.mkdir(parents=True, exist_ok=True)
        (folder / "kernel-1.py311.nbi").write_text("")
        (folder / "kernel-1.py311.1.nbc").write_text("")
    stamp = guarded[0] / "engine_sources.sha256"  # the engine's folder
    stamp.write_text("an older fingerprint")
    jit.drop_stale_cache()
    for folder in guarded:
        assert not list(folder.glob("*.nb?")), folder.name
    assert len(list(other.glob("*.nb?"))) == 2
    # unchanged sources: the next start keeps what was compiled since
    (guarded[1] / "kernel-2.py311.nbi").write_text("")
    jit.drop_stale_cache()
    assert (guarded[1] / "kernel-2.py311.nbi").exists()
