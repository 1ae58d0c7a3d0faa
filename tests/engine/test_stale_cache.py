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


def test_a_registering_process_caches_in_a_folder_of_its_registrations(
        tmp_path, monkeypatch, registration_cache):
    from tests.laws.toys import toy_pull, toy_spring

    monkeypatch.setattr(numba.config, "CACHE_DIR", str(tmp_path))
    jit.use_own_cache(toy_spring)
    law_only = Path(numba.config.CACHE_DIR)
    assert law_only.parent == tmp_path and law_only.name.startswith("registered_")
    jit.use_own_cache(toy_pull)  # a second registration: a folder beside the first, not in it
    both = Path(numba.config.CACHE_DIR)
    assert both.parent == tmp_path and both != law_only
    # the name is the registered sources': the same registrations find the same folder
    assert jit.own_cache_folder([toy_spring, toy_pull]) == both
    assert jit.own_cache_folder([toy_pull, toy_spring]) != both


def test_the_folder_survives_numba_rereading_the_environment(tmp_path, monkeypatch,
                                                             registration_cache):
    from tests.laws.toys import toy_spring

    monkeypatch.setattr(numba.config, "CACHE_DIR", str(tmp_path))
    jit.use_own_cache(toy_spring)
    folder = numba.config.CACHE_DIR
    # a NUMBA_ variable changed after the registration (``prepare`` sets the threading order):
    # the next compile re-reads the environment, which has no NUMBA_CACHE_DIR of this folder
    monkeypatch.setenv("NUMBA_PCDEM_TEST_CHANGE", "1")
    jit.keep_own_cache()
    numba.core.config.reload_config()  # what the compiler does first
    assert numba.config.CACHE_DIR == folder


def test_a_plain_process_keeps_its_cache(tmp_path, monkeypatch, registration_cache):
    monkeypatch.setattr(numba.config, "CACHE_DIR", str(tmp_path))
    jit.keep_own_cache()
    assert numba.config.CACHE_DIR == str(tmp_path)
