"""The files a study read, as its report names them: role, path as given, SHA-256 of the bytes.
Below both the command line and the terminal application, which write the same report."""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from pathlib import Path

from app.model.files import load_yaml


@dataclass(frozen=True)
class InputFile:
    """An input of the study as the report names it: role, path as given, SHA-256 of its bytes."""

    role: str
    path: str
    sha256: str


def shown_path(path: Path) -> str:
    """The path relative to the working directory when it lies below it, else as given."""
    try:
        return str(path.resolve().relative_to(Path.cwd().resolve()))
    except ValueError:
        return str(path)


def input_files(cycle_path: Path, catalog_path: Path) -> tuple[InputFile, ...]:
    """The files the study read, with their SHA-256: the cycle (and its CSV), the catalogue."""
    files = [("cycle", cycle_path)]
    if cycle_path.suffix.lower() in (".yaml", ".yml"):
        doc = load_yaml(cycle_path)
        if isinstance(doc, dict) and isinstance(doc.get("data"), str):
            files.append(("cycle data", cycle_path.parent / doc["data"]))
    files.append(("catalogue", catalog_path))
    return tuple(InputFile(role, shown_path(path), _sha256(path)) for role, path in files)


def _sha256(path: Path) -> str:
    """The file's SHA-256, read in pieces: an hour-long cycle is 200 MB."""
    with path.open("rb") as f:
        return hashlib.file_digest(f, "sha256").hexdigest()
