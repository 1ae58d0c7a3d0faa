"""Progress line: throttling, fields, rate and ETA."""

import io

import pytest

from pcdem_cli.progress import Progress, format_seconds


def test_line_shows_stage_fraction_fields_rate_and_eta():
    p = Progress("compaction", stream=io.StringIO())
    line = p.line(0.25, steps=1000, now=p.start + 10.0, fields={"strain": 0.0512, "stage_t": "3 s"})
    assert line.startswith("[compaction]  25.0 %")
    assert "strain 0.0512" in line and "stage_t 3 s" in line
    assert "100 steps/s" in line
    assert line.endswith("ETA 0:30")  # 10 s for a quarter: 30 s to go


def test_a_stage_that_may_end_sooner_marks_its_eta_an_upper_bound():
    """The pour runs until the bed is at rest, at most its longest time: its ETA is a bound."""
    p = Progress("deposition", stream=io.StringIO())
    line = p.line(0.1, steps=1000, now=p.start + 10.0, fields={}, at_most=True)
    assert line.endswith("ETA ≤ 1:30")
    assert p.line(0.1, steps=1000, now=p.start + 10.0, fields={}).endswith("ETA 1:30")


def test_updates_are_throttled_but_the_last_one_always_shows():
    out = io.StringIO()
    p = Progress("deposition", stream=out, interval_s=3600.0)
    p.update(0.1)
    p.update(0.2)  # within the interval: not drawn
    p.update(1.0)  # completion is always drawn
    lines = out.getvalue().splitlines()
    assert len(lines) == 2 and "100.0 %" in lines[-1]


def test_format_seconds():
    assert format_seconds(59.4) == "0:59"
    assert format_seconds(3725) == "1:02:05"


def test_a_log_file_gets_a_line_every_log_interval_and_the_end_of_each_stage(monkeypatch):
    """Not a terminal: at most one line per LOG_INTERVAL_S of wall time, whatever the caller
    asks, and always the stage's last one."""
    from pcdem_cli import progress

    clock = [0.0]
    monkeypatch.setattr(progress.time, "perf_counter", lambda: clock[0])
    out = io.StringIO()  # isatty() is False, as for a log file
    p = Progress("compaction", stream=out, interval_s=0.5)
    for k in range(1, 60):  # an update every second for a minute
        clock[0] = float(k)
        p.update(k / 100.0)
    p.update(1.0)
    lines = out.getvalue().splitlines()
    # the first update, then one every 10 s (11, 21, ..., 51), then the end
    assert len(lines) == 1 + 5 + 1
    assert "100.0 %" in lines[-1] and "\r" not in out.getvalue()


def test_task_progress_weighs_the_fraction_by_the_estimated_costs(capsys):
    from pcdem_cli.sweep.run import TaskProgress

    long, short = object(), object()
    progress = TaskProgress("paper", 3, 1, "task(s)", costs={long: 9.0, short: 1.0})
    progress({short: "done"}, 2)
    assert "[paper]  10.0 %  done 2/3  failed 0  running 1" in capsys.readouterr().err
    counted = TaskProgress("sweep", 2, 0)
    counted({short: "done"}, 2)
    assert "[sweep]  50.0 %  done 1/2" in capsys.readouterr().err


def test_the_compaction_counts_its_progress_by_the_plate_travel_not_the_strain():
    """The plate moves at a set speed, so the ETA follows its travel: before the pre-load the
    strain is 0, and the travel still to come to the pre-load is counted as none (short, by
    the approach left, never by hours); after it, the travel over its full length."""
    from types import SimpleNamespace

    from pcdem_cli.protocols.specimen.compaction import travel_done

    comp = SimpleNamespace(stop_displacement_m=0.040)
    # 10 mm travelled, the pre-load not met: 10 / (10 + 40)
    assert travel_done(0.010, None, 0.199, 0.200, comp) == pytest.approx(0.2)
    # the plate started 1 mm below the mould top, met the pre-load 16 mm below it (15 mm of
    # travel) and has travelled 35 mm: 35 / (15 + 40)
    assert travel_done(0.035, 0.016, 0.199, 0.200, comp) == pytest.approx(35.0 / 55.0)
    assert travel_done(0.055, 0.016, 0.199, 0.200, comp) == pytest.approx(1.0)
