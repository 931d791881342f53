"""The cycle collector kept off the keys: the study's long-lived objects frozen out of its full
collections, and full collections run while the app is idle instead of inside a key.

A full collection walks every tracked object: the modules, Textual, the session and its sheets,
80,000-140,000 objects, 50-110 ms on this machine, and CPython runs one every 70,000 net
allocations or so: every other key of a 2,000-entry study. So:

- once a study is on screen (at the next idle tick), `settle` collects what is garbage then and
  freezes the rest (`gc.freeze`): full collections walk only what was made since. Reference
  counting still frees a frozen object; only frozen objects that later become unreachable
  cycles stay, until the next `settle` (another study, catalogue or variant opened) unfreezes
  and collects them: at most one moment's worth.
- `IdleCollector` raises CPython's third threshold (full collections after `FULL_EVERY` young
  ones, not 10) and runs a full collection of the unfrozen objects when a tick of
  `IDLE_TICK` seconds passed with the process nearly idle. Young collections run as before
  and free most cycles; what reaches the old generation waits until the user pauses, or for
  `FULL_EVERY` young collections if they never do (~50 keys of a 2,000-entry study: ~35 MB of
  garbage, then a 200-400 ms collection; 1,000 let ~400 MB gather).
"""

from __future__ import annotations

import gc
import time

#: Young (generation 1) collections between automatic full ones (CPython's default: 10).
FULL_EVERY = 100
#: Seconds between looks at whether the app is idle.
IDLE_TICK = 1.0
#: The share of a tick's wall time the process may have used on the CPU and count as idle.
IDLE_SHARE = 0.05


def settle() -> None:
    """Unfreeze, collect, and freeze what survives (the study now on screen)."""
    gc.unfreeze()
    gc.collect()
    gc.freeze()


class IdleCollector:
    """Full collections while the app is idle: `start` when the app starts, `tick` every
    `IDLE_TICK` seconds, `stop` (CPython's thresholds back) when it ends; `settle_when_idle`
    when a study is on screen (the settle waits for an idle tick too: it is a full collection
    of everything, 50-100 ms)."""

    def __init__(self) -> None:
        self._thresholds = gc.get_threshold()
        self._cpu = time.process_time()
        self._settle = False

    def settle_when_idle(self) -> None:
        self._settle = True

    def start(self) -> None:
        young, middle, _ = self._thresholds
        gc.set_threshold(young, middle, FULL_EVERY)
        self._cpu = time.process_time()

    def tick(self) -> bool:
        """Whether the last tick was idle; if it was, settle if asked to, else collect if young
        collections promoted objects since the last full collection."""
        idle = time.process_time() - self._cpu < IDLE_SHARE * IDLE_TICK
        if idle and self._settle:
            settle()
            self._settle = False
        elif idle and gc.get_count()[2] > 0:
            gc.collect()
        self._cpu = time.process_time()
        return idle

    def stop(self) -> None:
        gc.set_threshold(*self._thresholds)
