"""One-line progress display for long work: stage, simulated time, rate, ETA.

Writes to stderr (stdout stays for results such as ``--json``), redraws at most every
``interval_s`` of wall time on a terminal; when stderr is not a terminal (a log file, a batch
job's output) it prints a plain line at most every ``LOG_INTERVAL_S`` and one at the end of
each stage, so logs read well and stay short. Callers report the fraction done; the ETA
extrapolates the rate since the stage began. A stage that ends on a condition (a bed at rest,
a load reached) reports the fraction of its longest run, and its ETA is marked an upper bound
("ETA ≤").
"""

import sys
import time
from typing import TextIO

#: seconds between two progress lines in a log (stderr not a terminal)
LOG_INTERVAL_S = 10.0


class Progress:
    def __init__(self, stage: str, stream: TextIO | None = None, interval_s: float = 0.5):
        self.stage = stage
        self.stream = stream if stream is not None else sys.stderr
        self.tty = self.stream.isatty()
        self.interval_s = interval_s if self.tty else max(interval_s, LOG_INTERVAL_S)
        self.start = time.perf_counter()
        self.last = -float("inf")

    def update(self, fraction: float, steps: int = 0, at_most: bool = False,
               **fields: str | float) -> None:
        """``fraction`` of the stage done (0-1), ``steps`` taken so far, extra fields to show;
        ``at_most``: the fraction is of the stage's longest run (it may end sooner)."""
        now = time.perf_counter()
        if now - self.last < self.interval_s and fraction < 1.0:
            return
        self.last = now
        line = self.line(fraction, steps, now, fields, at_most)
        self.stream.write(("\r" if self.tty else "") + line)
        if not self.tty:
            self.stream.write("\n")
        self.stream.flush()

    def line(self, fraction: float, steps: int, now: float, fields: dict,
             at_most: bool = False) -> str:
        elapsed = now - self.start
        parts = [f"[{self.stage}] {100.0 * fraction:5.1f} %"]
        parts += [f"{k} {v:.4g}" if isinstance(v, float) else f"{k} {v}" for k, v in fields.items()]
        if steps and elapsed > 0:
            parts.append(f"{steps / elapsed:,.0f} steps/s")
        if 0.0 < fraction < 1.0:
            bound = "≤ " if at_most else ""
            parts.append(f"ETA {bound}{format_seconds(elapsed * (1.0 - fraction) / fraction)}")
        return "  ".join(parts)

    def done(self) -> None:
        if self.tty:
            self.stream.write("\n")
            self.stream.flush()


def format_seconds(seconds: float) -> str:
    seconds = int(round(seconds))
    minutes, s = divmod(seconds, 60)
    hours, m = divmod(minutes, 60)
    return f"{hours}:{m:02d}:{s:02d}" if hours else f"{m}:{s:02d}"
