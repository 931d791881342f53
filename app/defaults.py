"""The built-in default study: the paper's delta robot with a 4 kg payload, and its catalogue."""

import re
from pathlib import Path

from app import PROJECT_ROOT

DEFAULT_CYCLE = PROJECT_ROOT / "cycles" / "delta-payload-4kg.yaml"
DEFAULT_CATALOG = PROJECT_ROOT / "catalogs" / "paper.yaml"
CYCLES_DIR = PROJECT_ROOT / "cycles"
CATALOGS_DIR = PROJECT_ROOT / "catalogs"


def sibling_variants(path: Path) -> list[Path]:
    """Cycle files beside `path` that differ only in a payload number (delta-payload-0kg …)."""
    match = re.search(r"(\d+(?:\.\d+)?)kg", path.stem)
    if not match:
        return [path]
    pattern = re.escape(path.stem[: match.start()]) + r"\d+(?:\.\d+)?kg" + re.escape(path.stem[match.end():])
    found = [p for p in path.parent.glob(f"*{path.suffix}") if re.fullmatch(pattern, p.stem)]
    return sorted(found or [path], key=lambda p: float(re.search(r"(\d+(?:\.\d+)?)kg", p.stem)[1]))


def default_cycles() -> tuple[list[Path], int]:
    """The default cycle's payload family (delta-payload-0/2/4kg), and the default's place in it."""
    family = sibling_variants(DEFAULT_CYCLE) if DEFAULT_CYCLE.exists() else [DEFAULT_CYCLE]
    return family, family.index(DEFAULT_CYCLE) if DEFAULT_CYCLE in family else 0
