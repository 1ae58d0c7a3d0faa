"""Interruptions handled alike: Ctrl-C (SIGINT) and a batch scheduler's SIGTERM.

While the command line runs (``signals_interrupt``), both signals end the work as an
``Interrupted``, a ``KeyboardInterrupt``, so every ``except KeyboardInterrupt`` and ``with``
block on the way out (the run file closes as "interrupted", worker pools stop their workers)
treats a SIGTERM as it treats a Ctrl-C. Where the work is a simulation (``deferred``: a
specimen, in this process or in a worker) the signal is only noted, and ``check()`` raises it
at the next safe point: the engine calls it between two chunks of steps, the placement between
two particles, the two-sphere fits between two curves. Raising at once from the handler could
land where Python ignores exceptions (HDF5's weak-reference callbacks run all the time while a
run records) and be lost. Elsewhere (waiting for workers, fitting) it is raised at once.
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


_pending = 0  # the signal received
_deferring = 0  # inside ``deferred`` blocks


def note(signum: int) -> None:
    """Remember a signal for the next ``check``."""
    global _pending
    _pending = int(signum)


def on_signal(signum, frame) -> None:
    """The handler: remember the signal; raise ``Interrupted`` unless a simulation runs."""
    note(signum)
    if not _deferring:
        raise Interrupted(signum)


def pending() -> int:
    """The signal received (0: none)."""
    return _pending


def check() -> None:
    """Raise ``Interrupted`` if a signal was received."""
    if _pending:
        raise Interrupted(_pending)


@contextmanager
def deferred():
    """A simulation's block: a signal is noted, and raised by the next ``check()``."""
    global _deferring
    _deferring += 1
    try:
        yield
    finally:
        _deferring -= 1
    check()  # a signal that came after the last safe point


def raise_on_signals() -> None:
    """From now on SIGINT and SIGTERM are handled by ``on_signal`` in this process (worker
    processes have their own handler, ``worker_pool``)."""
    for signum in SIGNALS:
        signal.signal(signum, on_signal)


@contextmanager
def signals_interrupt():
    """SIGINT and SIGTERM raise ``Interrupted`` while inside; the handlers before are
    restored on the way out."""
    global _pending
    previous = {signum: signal.getsignal(signum) for signum in SIGNALS}
    _pending = 0
    raise_on_signals()
    try:
        yield
    finally:
        for signum, handler in previous.items():
            signal.signal(signum, handler)
        _pending = 0
