"""Interruptions handled alike: Ctrl-C (SIGINT) and a batch scheduler's SIGTERM.

While the command line runs (``signals_interrupt``), both signals raise ``Interrupted`` in the
main thread, a ``KeyboardInterrupt``, so every ``except KeyboardInterrupt`` and ``with`` block
on the way out (the run file closes as "interrupted", worker pools stop their workers) treats
a SIGTERM as it treats a Ctrl-C. Compiled kernels do not see the signal: it is raised when the
running kernel returns to Python, at the end of its chunk of steps, which is the safe point.
A command that knows what it has kept turns it into ``Stopped``, whose one line says what was
interrupted, what is kept and where, and how to continue; the command line prints it and exits
with 128 + the signal's number (130 for SIGINT, 143 for SIGTERM).
"""

import signal
from contextlib import contextmanager

SIGNALS = (signal.SIGINT, signal.SIGTERM)


class Interrupted(KeyboardInterrupt):
    """The work was stopped by a signal."""

    def __init__(self, signum: int = signal.SIGINT):
        self.signum = int(signum)
        super().__init__(self.name)

    @property
    def name(self) -> str:
        return signal.Signals(self.signum).name

    @property
    def exit_code(self) -> int:
        return 128 + self.signum


class Stopped(Exception):
    """An interrupted command's account of itself: ``lines`` to print, ``exit_code``."""

    def __init__(self, lines: list[str] | str, exit_code: int):
        self.lines = [lines] if isinstance(lines, str) else list(lines)
        self.exit_code = exit_code
        super().__init__("\n".join(self.lines))


def interrupted(err: BaseException | None) -> Interrupted:
    """``err`` as an ``Interrupted`` (a plain KeyboardInterrupt is a SIGINT)."""
    return err if isinstance(err, Interrupted) else Interrupted(signal.SIGINT)


def _raise(signum, frame):
    raise Interrupted(signum)


def raise_on_signals() -> None:
    """From now on SIGINT and SIGTERM raise ``Interrupted`` in this process's main thread
    (worker processes call it when they start)."""
    for signum in SIGNALS:
        signal.signal(signum, _raise)


@contextmanager
def signals_interrupt():
    """SIGINT and SIGTERM raise ``Interrupted`` while inside; the handlers before are
    restored on the way out."""
    previous = {signum: signal.getsignal(signum) for signum in SIGNALS}
    raise_on_signals()
    try:
        yield
    finally:
        for signum, handler in previous.items():
            signal.signal(signum, handler)
