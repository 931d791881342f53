"""`kaplane` with no command opens the TUI; `kaplane tui` takes cycles, a catalogue, a mode; the
default study is the delta robot's payload family, opened on the 4 kg cycle."""

from app import cli
from app.defaults import DEFAULT_CYCLE, default_cycles, sibling_variants


def test_bare_kaplane_is_the_tui_and_its_options_parse():
    assert cli.DEFAULT_COMMAND == "tui" and "tui" in cli.COMMANDS
    args = cli.build_parser().parse_args(["tui", "--cycle", "a.csv", "--cycle", "b.csv",
                                          "--catalog", "c.yaml", "--efficiency-mode", "paper"])
    assert args.cycle == ["a.csv", "b.csv"] and args.catalog == "c.yaml"
    assert args.efficiency_mode == "paper" and args.run.__module__ == "app.commands.tui"


def test_payload_siblings_are_ordered_by_mass(tmp_path):
    for name in ("lift-10kg.yaml", "lift-2kg.yaml", "lift-0.5kg.yaml", "lift-2kg-old.yaml",
                 "other-3kg.yaml"):
        (tmp_path / name).write_text("")
    assert [p.name for p in sibling_variants(tmp_path / "lift-2kg.yaml")] == \
        ["lift-0.5kg.yaml", "lift-2kg.yaml", "lift-10kg.yaml"]
    assert sibling_variants(tmp_path / "other-3kg.yaml") == [tmp_path / "other-3kg.yaml"]


def test_default_study_starts_on_the_default_cycle():
    cycles, start = default_cycles()
    assert cycles[start] == DEFAULT_CYCLE
    if DEFAULT_CYCLE.exists():
        assert [p.name for p in cycles] == [f"delta-payload-{m}kg.yaml" for m in (0, 2, 4)]


def test_the_app_does_not_import_the_command_line():
    import ast

    from app import PROJECT_ROOT

    for path in (PROJECT_ROOT / "app" / "tui").rglob("*.py"):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            names = [node.module or ""] if isinstance(node, ast.ImportFrom) else \
                [a.name for a in node.names] if isinstance(node, ast.Import) else []
            assert not any(n == "app.commands" or n.startswith(("app.commands.", "app.cli"))
                           for n in names), f"{path.name} imports {names}"


def test_a_study_that_fails_after_start_shows_its_error_over_any_screen(study):
    # the start screen's message was looked up on the screen on top, and a dialog up there made
    # the app stop with NoMatches (exit 0); now the error shows and the app keeps running
    from driving import drive, until

    from app.model.errors import KaplaneError
    from app.tui.screens.dialogs import ErrorDialog

    async def scenario(app, pilot):
        app.push_screen(ErrorDialog("first", "a dialog on top"))
        assert await until(pilot, lambda: isinstance(app.screen, ErrorDialog))
        app._start_failed(KaplaneError("study.yaml", "cycle", "a readable cycle", "none"))
        assert await until(pilot, lambda: isinstance(app.screen, ErrorDialog)
                           and len(app.screen_stack) >= 3)
        assert app.is_running

    drive(study, scenario)
