"""A task of several slots (a specimen given every core) runs only when its slots are free, and
nothing starts beside it; tasks start in the order given."""

import threading
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path

from pcdem_cli.sweep.execute import DONE, Pool, execute

_lock = threading.Lock()


@dataclass(eq=False)
class _Sleep:
    name: str
    slots: int
    log: list
    folder: Path = Path(".")

    def submit(self, executor):
        return executor.submit(self._run)

    def _run(self):
        with _lock:
            self.log.append(("start", self.name, self.slots))
        time.sleep(0.05)
        with _lock:
            self.log.append(("end", self.name, self.slots))
        return DONE


def test_a_task_of_every_slot_runs_alone_and_the_order_is_kept():
    log = []
    tasks = [_Sleep("wide", 2, log), _Sleep("a", 1, log), _Sleep("b", 1, log),
             _Sleep("too wide", 5, log), _Sleep("c", 1, log)]
    with ThreadPoolExecutor(max_workers=4) as ex:
        status = execute(tasks, Pool(ex, 2, "threads"))
    assert set(status.values()) == {DONE}
    used, most = 0, 0
    for event, _, slots in log:
        used += min(slots, 2) if event == "start" else -min(slots, 2)
        most = max(most, used)
    assert most == 2  # never more than the pool's slots at once
    starts = [name for event, name, _ in log if event == "start"]
    assert starts == ["wide", "a", "b", "too wide", "c"]
    # "a" starts only after "wide" ended; "too wide" (clamped to 2) only after "a" and "b"
    assert log.index(("end", "wide", 2)) < log.index(("start", "a", 1))
    assert log.index(("start", "too wide", 5)) > max(log.index(("end", "a", 1)),
                                                      log.index(("end", "b", 1)))
