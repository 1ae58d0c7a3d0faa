"""When things go wrong, pcdem says what happened in one line and loses nothing: an output path
that cannot be used, a full disk, SIGINT or SIGTERM during a run or a sweep (and no worker left
behind), a damaged or partial run folder given to `pcdem report`, a sweep task that raises or
whose worker is killed.

The runs are the small specimen of tests/protocols/conftest.py, pressed slowly enough
(``SLOW``: about 10 s) to be stopped in the middle.
"""

import errno
import os
import re
import shutil
import signal
import subprocess
import sys
import threading
import time
import uuid
from pathlib import Path

import pytest
import yaml

from pcdem_cli.config import load_config
from pcdem_cli.io.run_file import RunFile, read_provenance, recorded
from pcdem_cli.sweep.execute import DONE, FAILED, Task, execute, open_pool, read_error
from pcdem_cli.sweep.run import run_sweep
from tests.conftest import CONFIGS, ROOT, pcdem_main
from tests.protocols.conftest import BASE, SMALL, merged
from tests.sweep.conftest import write_sweep

# the small specimen stops on its load (strain 0.14), 2-4 s after its file appears on a warm
# cache at 40 mm/min, too soon for a signal sent 2 s in: at 5 mm/min it takes several times that
SLOW = merged(SMALL, {"protocol": {"compaction": {"press_speed_mm_per_min": 5.0,
                                                   "stop_displacement_mm": 20.0}}})


def _yaml(folder: Path, changes: dict, name="small.yaml") -> Path:
    path = folder / name
    path.write_text(yaml.safe_dump({"extends": BASE.resolve().as_posix(), **changes},
                                   sort_keys=False), encoding="utf-8")
    return path


@pytest.fixture
def mount_tmpfs(tmp_path):
    """A tmpfs of a given size (and read-only if asked), or the test is skipped."""
    mounted = []

    def mount(size: str, read_only: bool = False) -> Path:
        point = tmp_path / f"tmpfs_{len(mounted)}"
        point.mkdir()
        options = f"size={size}" + (",ro" if read_only else "")
        done = subprocess.run(["mount", "-t", "tmpfs", "-o", options, "tmpfs", str(point)],
                              capture_output=True, text=True)
        if done.returncode != 0:
            pytest.skip(f"cannot mount a tmpfs here ({done.stderr.strip() or 'not permitted'})")
        mounted.append(point)
        return point

    yield mount
    for point in mounted:
        subprocess.run(["umount", str(point)], capture_output=True)


# --- output paths, checked before any work --------------------------------------------------

@pytest.mark.parametrize("command", [["run", "SMALL"], ["mix", str(CONFIGS / "G022.yaml")],
                                     ["calibrate", "shyshko"], ["synth", "shyshko"]])
def test_an_output_path_that_is_a_file_is_one_line_and_exit_2(monkeypatch, capsys, tmp_path,
                                                              command):
    small = _yaml(tmp_path, SMALL)
    target = tmp_path / "taken"
    target.write_text("not a folder")
    args = [small if a == "SMALL" else a for a in command]
    code, _, err = pcdem_main(monkeypatch, capsys, *args, "--out", target)
    assert code == 2 and len(err) == 1, err
    assert err[0] == f"{target}: --out: exists and is a file; give a folder (made if missing)"
    assert target.read_text() == "not a folder"


def test_an_output_folder_that_cannot_be_written_is_one_line(monkeypatch, capsys, tmp_path,
                                                             mount_tmpfs):
    read_only = mount_tmpfs("1m", read_only=True)
    code, _, err = pcdem_main(monkeypatch, capsys, "run", _yaml(tmp_path, SMALL), "--out",
                              read_only / "out", "--quiet")
    assert code == 2 and len(err) == 1, err
    assert "cannot be written (Read-only file system)" in err[0] and str(read_only) in err[0]


def test_a_disk_without_room_is_refused_before_work(monkeypatch, capsys, tmp_path, mount_tmpfs):
    small_disk = mount_tmpfs("1m")
    code, _, err = pcdem_main(monkeypatch, capsys, "run", _yaml(tmp_path, SMALL), "--out",
                              small_disk / "out", "--quiet")
    assert code == 2 and len(err) == 1, err
    assert "MiB free on its disk, at least 50 MiB are needed" in err[0]
    assert not (small_disk / "out").exists()  # nothing was made


def test_a_disk_that_fills_during_a_run_is_one_line_and_keeps_what_was_written(
        monkeypatch, capsys, tmp_path):
    append = RunFile.append
    calls = []

    def fill_up(self, stage, sample):
        if len(calls) == 5:
            raise OSError(errno.ENOSPC, "No space left on device")
        calls.append(stage)
        append(self, stage, sample)

    monkeypatch.setattr(RunFile, "append", fill_up)
    out = tmp_path / "out"
    code, _, err = pcdem_main(monkeypatch, capsys, "run", _yaml(tmp_path, SMALL), "--out", out,
                              "--quiet")
    assert code == 2 and len(err) == 1, err
    assert err[0].startswith("pcdem: the disk is full") and "is kept" in err[0]
    path = out / "specimens" / "seed_1" / "run.h5"
    assert read_provenance(path)["status"] == "failed"
    assert recorded(path)["samples"] == 5


# --- interruptions ------------------------------------------------------------------------

def _environment(tag: str) -> dict:
    """The test's processes carry a tag in their environment, so that any worker they leave
    behind can be found."""
    return {**os.environ, "PCDEM_TEST_TAG": tag, "PYTHONPATH": str(ROOT)}


def _processes(read: str):
    """(pid, bytes of /proc/<pid>/<read>) of every process that can be read."""
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                yield int(entry.name), (entry / read).read_bytes()
            except OSError:
                continue


def _tagged(tag: str) -> list[int]:
    return [pid for pid, env in _processes("environ") if f"PCDEM_TEST_TAG={tag}".encode() in env]


def _no_process_left(tag: str, within_s: float = 10.0) -> list[int]:
    deadline = time.monotonic() + within_s
    while _tagged(tag) and time.monotonic() < deadline:
        time.sleep(0.1)
    return _tagged(tag)


def _start(args: list, tag: str) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-m", "pcdem_cli", *map(str, args)], cwd=ROOT,
                            env=_environment(tag), stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)


def _wait_for(paths, timeout_s: float = 120.0) -> None:
    deadline = time.monotonic() + timeout_s
    while not all(p.exists() for p in paths()) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert all(p.exists() for p in paths()), "the work never started"


@pytest.mark.parametrize("signum", [signal.SIGINT, signal.SIGTERM])
def test_a_signal_stops_a_run_with_one_line_and_a_readable_file(tmp_path, signum):
    tag = uuid.uuid4().hex
    out = tmp_path / "out"
    files = [out / "specimens" / "seed_1" / "run.h5"]
    proc = _start(["run", _yaml(tmp_path, SLOW), "--out", out, "--seeds", 1, "--quiet"], tag)
    _wait_for(lambda: files)
    time.sleep(2.0)  # into the deposition or beyond
    proc.send_signal(signum)
    stdout, stderr = proc.communicate(timeout=60)
    name = signal.Signals(signum).name
    assert proc.returncode == 128 + signum, stderr
    lines = stderr.strip().splitlines()
    assert len(lines) == 1, stderr
    assert f"interrupted by {name}: seed 1 in the " in lines[0]
    assert "s of simulated time; kept: " in lines[0] and "run the same command again" in lines[0]
    held = recorded(files[0])
    assert held["status"] == "interrupted" and held["samples"] > 0
    assert not (out / "summary.json").exists()
    # `pcdem report` on it: a partial run, said so, not an error
    report = subprocess.run([sys.executable, "-m", "pcdem_cli", "report", str(out)], cwd=ROOT,
                            capture_output=True, text=True, env=_environment(tag))
    assert report.returncode == 0, report.stderr
    assert "a partial run, no specimen finished" in report.stdout
    assert f"stopped in the {held['stage'].replace('_', '-')}" in report.stdout
    assert _no_process_left(tag) == []


def test_sigterm_during_the_first_compile_ends_the_run_within_seconds(tmp_path):
    """A fresh install compiles the engine for a minute or two, with no safe point in it: the
    watchdog stops it where it is once the grace has passed, well within a batch scheduler's
    30 s, and the one line says why."""
    tag = uuid.uuid4().hex
    out = tmp_path / "out"
    cache = tmp_path / "cold_cache"
    env = {**_environment(tag), "NUMBA_CACHE_DIR": str(cache)}
    proc = subprocess.Popen([sys.executable, "-m", "pcdem_cli", "run", _yaml(tmp_path, SMALL),
                             "--out", str(out), "--seeds", "1", "--quiet"], cwd=ROOT, env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    _wait_for(lambda: [out / "specimens" / "seed_1" / "run.h5"])
    # the pour first compiles the step of its contacts (seconds) and passes a safe point; the
    # engine's compile (a minute or more, cold) starts once that is cached
    # (a path that never exists keeps _wait_for waiting while none is cached)
    _wait_for(lambda: sorted(cache.glob("**/contact_step.wall_rates*.nbi"))
              or [cache / "not compiled yet"])
    time.sleep(1.0)  # compiling the engine: a cold compile takes far longer than this
    proc.send_signal(signal.SIGTERM)
    sent = time.monotonic()
    _, stderr = proc.communicate(timeout=60)
    assert time.monotonic() - sent < 10.0
    assert proc.returncode == 143, stderr
    lines = stderr.strip().splitlines()
    assert len(lines) == 1, stderr
    assert "interrupted by SIGTERM (no safe point within 5 s, so stopped where it was: the " \
        "engine's first compile" in lines[0]
    assert recorded(out / "specimens" / "seed_1" / "run.h5")["status"] == "interrupted"
    assert _no_process_left(tag) == []


def test_sigterm_during_a_two_worker_run_leaves_no_worker(tmp_path):
    tag = uuid.uuid4().hex
    out = tmp_path / "out"
    proc = _start(["run", _yaml(tmp_path, SLOW), "--out", out, "--seeds", 2, "--quiet"], tag)
    _wait_for(lambda: [out / "specimens" / f"seed_{s}" / "run.h5" for s in (1, 2)])
    time.sleep(1.0)
    proc.send_signal(signal.SIGTERM)
    _, stderr = proc.communicate(timeout=60)
    assert proc.returncode == 143, stderr
    lines = stderr.strip().splitlines()
    assert len(lines) == 1 and "seed 1 in the " in lines[0] and "seed 2 in the " in lines[0]
    for seed in (1, 2):
        assert recorded(out / "specimens" / f"seed_{seed}" / "run.h5")["status"] == \
            "interrupted"
    assert _no_process_left(tag) == []


@pytest.fixture(scope="module")
def slow_sweep(tmp_path_factory):
    folder = tmp_path_factory.mktemp("slow_sweep")
    base = _yaml(folder, SLOW, "slow.yaml")
    return write_sweep(folder, {"name": "slow", "base": str(base), "mode": "zip",
                                "axes": {"contact.scaling_K": [1e5, 2e5, 3e5]}, "seeds": 1,
                                "metrics": ["max_stress_MPa"]})


def _specimen_files(out: Path):
    return sorted(out.glob("variants/*/specimens/seed_*/run.h5"))


@pytest.mark.parametrize("signum", [signal.SIGINT, signal.SIGTERM])
def test_a_signal_during_a_two_worker_sweep_leaves_no_worker(tmp_path, slow_sweep, signum):
    tag = uuid.uuid4().hex
    out = tmp_path / "sweep"
    proc = _start(["sweep", slow_sweep, "--out", out, "--workers", 2, "--quiet"], tag)
    deadline = time.monotonic() + 120
    while len(_specimen_files(out)) < 2 and time.monotonic() < deadline:
        time.sleep(0.05)
    proc.send_signal(signum)  # to the parent alone, as a scheduler or `kill` sends it
    _, stderr = proc.communicate(timeout=60)
    assert proc.returncode == 128 + signum, stderr
    lines = stderr.strip().splitlines()
    assert len(lines) == 1 and f"interrupted by {signal.Signals(signum).name}" in lines[0]
    assert "run the same command again to continue" in lines[0]
    assert _no_process_left(tag) == []


def test_a_signal_during_a_calibration_is_one_line(tmp_path):
    tag = uuid.uuid4().hex
    proc = _start(["calibrate", "shyshko", "--out", tmp_path / "cal", "--starts", 64], tag)
    time.sleep(4.0)  # into the fits
    proc.send_signal(signal.SIGTERM)
    _, stderr = proc.communicate(timeout=60)
    assert proc.returncode == 143, stderr
    lines = [line for line in stderr.strip().splitlines() if line]
    assert lines == ["pcdem calibrate shyshko: interrupted by SIGTERM before it wrote its "
                     "outputs (they are written when it finishes); run the same command again"]
    assert _no_process_left(tag) == []


# --- damaged and partial run folders -------------------------------------------------------

@pytest.fixture(scope="module")
def finished_run(tmp_path_factory):
    folder = tmp_path_factory.mktemp("finished")
    out = folder / "out"
    done = subprocess.run([sys.executable, "-m", "pcdem_cli", "run", str(_yaml(folder, SMALL)),
                           "--out", str(out), "--quiet"], cwd=ROOT, capture_output=True,
                          text=True)
    assert done.returncode == 0, done.stderr
    return out


@pytest.mark.parametrize("damage", ["truncated", "corrupted"])
def test_report_on_a_damaged_run_file_is_one_line_naming_it(monkeypatch, capsys, tmp_path,
                                                            finished_run, damage):
    run = tmp_path / "run"
    shutil.copytree(finished_run, run)
    path = run / "specimens" / "seed_1" / "run.h5"
    data = path.read_bytes()
    if damage == "truncated":
        path.write_bytes(data[: len(data) // 2])
    else:
        path.write_bytes(data[:512] + bytes(len(data) - 512))  # all but the header zeroed
    code, _, err = pcdem_main(monkeypatch, capsys, "report", run)
    assert code == 2 and len(err) == 1, err
    assert err[0].startswith(f"{path}: ")
    assert "cannot be read as a pcdem run file" in err[0] or "unreadable part" in err[0]


# --- failing sweep tasks -------------------------------------------------------------------

def _tasks(folder: Path, configs: list[dict]) -> list[Task]:
    return [Task(folder / f"v{k}", c, 1) for k, c in enumerate(configs)]


def test_a_sweep_task_that_raises_is_recorded_and_the_others_finish(tmp_path):
    good = load_config(_yaml(tmp_path, SMALL)).model_dump(mode="json")
    bad = merged(good, {"contact": {"scaling_K": -1.0}})  # fails to validate in the worker
    tasks = _tasks(tmp_path, [good, bad, good])
    with open_pool(2) as pool:
        status = execute(tasks, pool)
    assert [status[t] for t in tasks] == [DONE, FAILED, DONE]
    message = read_error(tasks[1].variant_dir, 1)
    assert message.startswith("ValidationError:") and "scaling_K" in message


def _workers_of(pid: int) -> list[int]:
    """Spawned pool workers whose parent is ``pid``."""
    children = {child for child, stat in _processes("stat")
                if int(stat.rsplit(b")", 1)[1].split()[1]) == pid}
    return [child for child, cmdline in _processes("cmdline")
            if child in children and b"spawn_main" in cmdline]


def test_a_killed_sweep_worker_fails_its_task_only_and_the_rerun_retries_it(tmp_path,
                                                                            slow_sweep):
    out = tmp_path / "sweep"
    result = {}
    thread = threading.Thread(target=lambda: result.update(
        outcome=run_sweep(slow_sweep, out, workers=2, quiet=True)))
    thread.start()
    deadline = time.monotonic() + 120
    while len(_specimen_files(out)) < 2 and time.monotonic() < deadline:
        time.sleep(0.05)
    workers = _workers_of(os.getpid())
    assert len(workers) == 2, workers
    os.kill(workers[0], signal.SIGKILL)
    thread.join(timeout=300)
    outcome = result["outcome"]
    assert (outcome.ran, outcome.failed) == (3, 1)
    errors = sorted(out.glob("variants/*/specimens/seed_1/error.json"))
    assert len(errors) == 1 and "worker process running this task died" in \
        errors[0].read_text()
    again = run_sweep(slow_sweep, out, workers=2, quiet=True)
    assert (again.skipped, again.ran, again.failed) == (2, 1, 0)


# --- the command line itself ------------------------------------------------------------

def test_a_usage_error_is_typer_s_message_and_exit_2_without_a_traceback(monkeypatch, capsys):
    code, _, err = pcdem_main(monkeypatch, capsys, "run", "--bogus")
    text = "\n".join(err)
    assert code == 2 and "No such option: --bogus" in text and "Traceback" not in text


def _requirement_name(spec: str) -> str:
    return re.split(r"[\s<>=!~;\[(]", spec.strip(), maxsplit=1)[0].lower().replace("_", "-")


def _with_their_requirements(names: set[str]) -> set[str]:
    """``names`` and every distribution they require, transitively (extras not followed)."""
    from importlib import metadata

    seen, todo = set(), list(names)
    while todo:
        name = todo.pop()
        if name in seen:
            continue
        seen.add(name)
        try:
            requires = metadata.requires(name) or []
        except metadata.PackageNotFoundError:
            continue
        todo += [_requirement_name(r) for r in requires if "extra ==" not in r]
    return seen


def test_the_command_line_needs_only_the_declared_dependencies():
    """Every third-party module the console entry imports belongs to a declared dependency or
    to something a declared dependency requires (click, for one, is typer's own copy in typer
    ≥ 0.16, and comes in only with the test extras)."""
    import tomllib
    from importlib import metadata

    declared = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["dependencies"]
    allowed = _with_their_requirements({_requirement_name(d) for d in declared})
    def imported(statement: str) -> set[str]:
        probe = (f"import sys; {statement}; "
                 "print(' '.join(sorted({m.split('.')[0] for m in sys.modules})))")
        done = subprocess.run([sys.executable, "-c", probe], cwd=ROOT, capture_output=True,
                              text=True, timeout=120, check=True)
        return set(done.stdout.split())

    # what the interpreter loads before any import (site hooks such as setuptools') is not ours
    third_party = (imported("import pcdem_cli.cli") - imported("pass")
                   - set(sys.stdlib_module_names) - {"pcdem_cli"})
    owners = metadata.packages_distributions()
    undeclared = {}
    for module in sorted(third_party):
        dists = {d.lower().replace("_", "-") for d in owners.get(module, [])}
        if dists and not dists & allowed:
            undeclared[module] = sorted(dists)
    assert undeclared == {}
    assert {"numpy", "numba", "pydantic", "typer"} <= third_party
