"""`kaplane` without a command is `kaplane tui`, with the TUI's options too: `kaplane --cycle X
--catalog Y` opens the TUI on those files; `kaplane`'s own options and commands stay its own."""

from pathlib import Path

import pytest

from app import PROJECT_ROOT
from app.cli import main
from app.defaults import default_cycles

CATALOG = PROJECT_ROOT / "catalogs" / "paper.yaml"
CYCLE = PROJECT_ROOT / "cycles" / "delta-payload-4kg.yaml"


@pytest.fixture
def opened(monkeypatch):
    """The arguments the TUI would be opened with (the app is built, not run)."""
    import app.tui.app as tui_app

    calls = []

    class Recorder(tui_app.KaplaneApp):
        def run(self, *args, **kwargs):
            calls.append(self)

    monkeypatch.setattr(tui_app, "KaplaneApp", Recorder)
    return calls


def test_tui_options_without_the_command_open_the_tui_on_those_files(opened):
    assert main(["--cycle", str(CYCLE), "--catalog", str(CATALOG),
                 "--efficiency-mode", "paper"]) == 0
    (app,) = opened
    assert app.cycle_paths == [CYCLE] and app.catalog_path == CATALOG
    assert app.start_mode == "paper"
    assert main(["--catalog", str(CATALOG)]) == 0  # the default cycles, this catalogue
    cycles, start = default_cycles()
    assert opened[1].catalog_path == CATALOG and opened[1].start_variant == start
    assert opened[1].cycle_paths == [Path(c) for c in cycles]


def test_bare_kaplane_opens_the_default_study(opened):
    assert main([]) == 0
    from app.defaults import DEFAULT_CATALOG

    assert opened[0].catalog_path == DEFAULT_CATALOG


def test_own_options_and_commands_are_not_the_tuis(opened, capsys):
    with pytest.raises(SystemExit) as exc:
        main(["--version"])
    assert exc.value.code == 0 and capsys.readouterr().out.startswith("kaplane ")
    with pytest.raises(SystemExit):
        main(["--help"])
    assert "COMMAND" in capsys.readouterr().out
    with pytest.raises(SystemExit) as exc:
        main(["--no-such-option"])  # neither the TUI's nor kaplane's: refused
    assert exc.value.code == 2 and "--no-such-option" in capsys.readouterr().err
    assert not opened
