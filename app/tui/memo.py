"""Results kept for the last few engine sizings they were made from, by the sizing's id: an entry
goes when the memo is full (the oldest first) or when its sizing is no longer kept elsewhere (by
the session), so its id cannot name another sizing and a memo never keeps a sizing alive (one of
10,000 PDS × 20 transmissions × 3 axes holds ~250 MB)."""

from __future__ import annotations

import weakref
from collections.abc import Callable
from typing import Any


class SizingMemo:
    """At most `size` values, each keyed by (id of its sizing, *key)."""

    def __init__(self, size: int) -> None:
        self.size = size
        self._values: dict[tuple, tuple[weakref.ref, Any]] = {}

    def __len__(self) -> int:
        return len(self._values)

    def get(self, sizing, key: tuple, build: Callable[[], Any]) -> Any:
        """The value kept for (sizing, key), else `build()` kept."""
        full = (id(sizing), *key)
        kept = self._values.get(full)
        if kept is not None:
            return kept[1]
        value = build()
        while len(self._values) >= self.size:
            self._values.pop(next(iter(self._values)), None)
        # the callback runs as the sizing is freed, before its id can be another's
        self._values[full] = (weakref.ref(sizing, lambda _, k=full: self._values.pop(k, None)),
                              value)
        return value
