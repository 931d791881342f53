"""The study's long-lived objects kept out of the cycle collector's full collections.

A full collection walks every tracked object: the modules, Textual, the session and its sheets,
80,000-140,000 objects, 50-110 ms a collection on this machine, landing on every other key of a
2,000-entry study. Once a study is on screen, `settle` collects what is garbage then and freezes
the rest (`gc.freeze`): later full collections walk only what was made since. Reference counting
still frees a frozen object; only a frozen object that later becomes part of unreachable cycles
is never reclaimed (a screen or figure of that moment, replaced later): the next `settle`, when
another study or catalogue is opened, unfreezes and collects those first, so at most one
moment's worth of them is kept.
"""

from __future__ import annotations

import gc


def settle() -> None:
    """Unfreeze, collect, and freeze what survives (the study now on screen)."""
    gc.unfreeze()
    gc.collect()
    gc.freeze()
