"""The cycle collector is off while a catalogue loads, and as it was afterwards."""

import gc

import pytest

from app import PROJECT_ROOT
from app.model import catalog
from app.model.bulk_load import gc_paused
from app.model.errors import KaplaneError


@pytest.mark.parametrize("enabled", [True, False])
def test_the_collector_is_paused_and_restored(enabled):
    (gc.enable if enabled else gc.disable)()
    try:
        with gc_paused():
            assert not gc.isenabled()
            with gc_paused():
                assert not gc.isenabled()
            assert not gc.isenabled()  # an inner block leaves the outer one's pause alone
        assert gc.isenabled() is enabled
    finally:
        gc.enable()


def test_a_failed_load_restores_the_collector(tmp_path, monkeypatch):
    seen = []
    load_yaml = catalog.load_yaml
    monkeypatch.setattr(catalog, "load_yaml", lambda path: (seen.append(gc.isenabled()),
                                                            load_yaml(path))[1])
    catalog.load_catalog(PROJECT_ROOT / "catalogs" / "paper.yaml")
    bad = tmp_path / "bad.yaml"
    bad.write_text("pds: [1]\ntransmissions: [1]\n", encoding="utf-8")
    with pytest.raises(KaplaneError):
        catalog.load_catalog(bad)
    assert seen == [False, False] and gc.isenabled()
