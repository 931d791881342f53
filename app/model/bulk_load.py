"""Loading many small objects at once: Python's cycle collector paused meanwhile."""

from __future__ import annotations

import gc
from collections.abc import Iterator
from contextlib import contextmanager


@contextmanager
def gc_paused() -> Iterator[None]:
    """The cycle collector off for the block: a loader that builds 100,000s of objects which all
    stay alive (YAML nodes, catalogue entries) would otherwise trigger collections that walk them
    again and again (half the load time of a 10,000-entry catalogue). Reference counting still
    frees everything else; the collector runs again after the outermost block."""
    enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if enabled:
            gc.enable()
