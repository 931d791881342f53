"""Running kaplane as a user does (a subprocess with a time limit) and judging how it ended."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

from app import PROJECT_ROOT

#: Seconds a fuzz case may take: far above any of them on a loaded 2-core machine, far below a hang.
TIME_LIMIT = 60
#: What must never reach the user's terminal.
FORBIDDEN = ("Traceback", "Warning:", "\x1b")


def kaplane(*args: str | Path, cwd: Path = PROJECT_ROOT) -> subprocess.CompletedProcess:
    """`kaplane ARGS` in `cwd`, stdin closed, output captured, at most `TIME_LIMIT` seconds."""
    env = {**os.environ, "COLUMNS": "100", "PYTHONWARNINGS": "default"}
    return subprocess.run([sys.executable, "-m", "app", *map(str, args)], cwd=cwd, env=env,
                          capture_output=True, text=True, timeout=TIME_LIMIT,
                          stdin=subprocess.DEVNULL)


def _clean(result: subprocess.CompletedProcess) -> None:
    for word in FORBIDDEN:
        assert word not in result.stdout + result.stderr, (word, result.stderr[-2000:])


def succeeded(result: subprocess.CompletedProcess) -> str:
    """Exit 0 and nothing alarming printed; the standard output."""
    _clean(result)
    assert result.returncode == 0, result.stderr[-2000:]
    return result.stdout


def refused(result: subprocess.CompletedProcess, *words: str) -> str:
    """Exit 2 with exactly one line `kaplane: error: ...` holding `words`; the line."""
    _clean(result)
    lines = result.stderr.strip().splitlines()
    assert result.returncode == 2 and len(lines) == 1, (result.returncode, result.stderr[-2000:])
    assert lines[0].startswith("kaplane: error: "), lines[0]
    for word in words:
        assert word in lines[0], (word, lines[0])
    return lines[0]


def no_controls(text: str) -> bool:
    """Whether `text` is safe on a terminal: no control, format or separator character."""
    from app.model.errors import is_control

    return not any(is_control(c) for c in text)
