"""size_study(only=...) evaluates one kind of pair table, the same as the full study's."""

import dataclasses

import numpy as np
import pytest

from app import PROJECT_ROOT
from app.engine.study import first_rejection, ratios_inside, size_study
from app.model.catalog import load_catalog
from app.model.cycle import load_cycle


@pytest.mark.parametrize("ideal", [True, False])
def test_one_table_alone_is_the_full_studys(ideal):
    cycle = load_cycle(PROJECT_ROOT / "cycles" / "palletiser-lift.yaml")
    catalog = load_catalog(PROJECT_ROOT / "catalogs" / "datasheets.yaml")
    full, alone = size_study(cycle, catalog), size_study(cycle, catalog, only=ideal)
    for a, b in zip(full.axes, alone.axes):
        assert (b.real if ideal else b.ideal) is None
        with pytest.raises(ValueError, match="sized without"):
            b.table(not ideal)
        for f in dataclasses.fields(a.table(ideal)):
            x, y = getattr(a.table(ideal), f.name), getattr(b.table(ideal), f.name)
            assert np.array_equal(x, y, equal_nan=True) if isinstance(x, np.ndarray) else x == y
        for p in range(len(catalog.pds)):
            assert ratios_inside(a, p) == ratios_inside(b, p)
            assert first_rejection(full, a.name, p, ideal) == first_rejection(alone, a.name, p, ideal)
