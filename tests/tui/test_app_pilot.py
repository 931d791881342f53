"""The TUI driven by keys (Textual's pilot): load, sort, filter, edit → numbers as an independent
time-domain computation says, undo restores them, save round-trips, a bad file gives the dialog."""

import numpy as np
from driving import drive, sheet_on, type_text, until

from app.engine.timedomain import pair_trace
from app.model.catalog import load_catalog
from app.model.cycle import load_cycle
from app.tui.screens.dialogs import ChoiceDialog, ConfirmDialog, ErrorDialog, InputDialog
from app.tui.screens.feasibility import FeasibilityScreen
from app.tui.screens.triage import TriageScreen
from app.tui.widgets.plot import PlotView
from app.tui.widgets.sheet import Sheet
from app.tui.widgets.titlebar import TitleBar


def m_tau_rated(cycle_path, catalog, axis, p, t):
    """M_τ,rated = τ_rated / τ_m,rms (36) from the motor torque trace itself (trapezoidal RMS)."""
    cycle = load_cycle(cycle_path)
    trace = pair_trace(cycle.axis(axis), catalog.pds[p], catalog.transmissions[t])
    rms = np.sqrt(np.sum(cycle.weights * trace.tau_m ** 2) / cycle.period)
    return catalog.pds[p].tau_rated / rms


def cell_text(sheet: Sheet, row_key: str, col_key: str) -> str:
    row = next(r for r in sheet.rows_model if r.key == row_key)
    return row.cells[col_key].text


def test_triage_sheet_has_a_row_per_pds_and_says_why_one_fails(study):
    async def scenario(app, pilot):
        sheet = app.screen.query_one(Sheet)
        assert [r.key for r in sheet.rows_model] == ["PDS1", "PDS2", "PDS3", "PDS4", "PDS5"]
        assert cell_text(sheet, "PDS1", "every") == "✗ no"
        assert cell_text(sheet, "PDS1", "why").startswith("x: ")
        assert cell_text(sheet, "PDS5", "every") == "✓ yes"
        assert "synthetic-1kg" in app.sub_title and "paper" in app.sub_title
        assert str(app.screen.query_one(TitleBar).render()) == f"kaplane — {app.sub_title}"
    drive(study, scenario)


def test_enter_opens_pairs_and_margins_match_the_time_domain(study):
    cycle, catalog_path = study

    async def scenario(app, pilot):
        sheet = app.screen.query_one(Sheet)
        sheet.move_to_key("PDS4")
        await pilot.press("enter")
        assert await until(pilot, lambda: sheet_on(app, FeasibilityScreen))
        pairs = app.screen.query_one(Sheet)
        assert {r.cells["pds"].value for r in pairs.rows_model} == {"PDS4"}
        cat = load_catalog(catalog_path)
        expected = m_tau_rated(cycle, cat, "x", 3, 4)
        assert cell_text(pairs, "PDS4/G9", "m_tau_rated").endswith(f"{expected:.2f}")
    drive(study, scenario)


def test_sort_filter_and_search_in_the_pairs_sheet(study):
    async def scenario(app, pilot):
        await pilot.press("enter")
        assert await until(pilot, lambda: sheet_on(app, FeasibilityScreen))
        pairs = app.screen.query_one(Sheet)
        await pilot.press("P")  # all PDS
        assert await until(pilot, lambda: len(pairs.rows_model) == 5 * 8)

        def m_v():
            return [r.cells["m_v"].value for r in pairs.rows_model]
        pairs.move_cursor(column=[c.key for c in pairs.columns_spec].index("m_v"))
        await pilot.press("s")
        assert await until(pilot, lambda: (pairs.sort_key, pairs.sort_reverse) == ("m_v", False))
        assert m_v() == sorted(m_v())
        await pilot.press("s")
        assert await until(pilot, lambda: (pairs.sort_key, pairs.sort_reverse) == ("m_v", True))
        assert m_v() == sorted(m_v(), reverse=True)
        await pilot.press("f")
        table = app.session.table()
        assert await until(pilot, lambda: len(pairs.rows_model) == int(table.feasible.sum()))
        assert all(r.cells["verdict"].text == "✓ feasible" for r in pairs.rows_model)
        await pilot.press("F")
        assert await until(pilot, lambda: isinstance(app.screen, InputDialog))
        await type_text(pilot, "tr == G12")
        await pilot.press("enter")
        assert await until(pilot, lambda: isinstance(app.screen, FeasibilityScreen)
                           and {r.cells["tr"].value for r in pairs.rows_model} == {"G12"})
    drive(study, scenario)


def test_edit_reruns_the_engine_and_undo_redo_restore(study):
    cycle, catalog_path = study

    async def scenario(app, pilot):
        sheet = app.screen.query_one(Sheet)
        sheet.move_to_key("PDS4")
        sheet.move_cursor(column=[c.key for c in sheet.columns_spec].index("tau_rated"))
        await pilot.press("e")
        assert await until(pilot, lambda: isinstance(app.screen, InputDialog))
        inp = app.screen.query_one("#dialog-input")
        inp.value = "500 mN*m"
        await pilot.press("enter")
        assert await until(pilot, lambda: cell_text(sheet, "PDS4", "tau_rated") == "500 mN*m")
        assert app.session.editor.dirty and "*" in app.sub_title
        await pilot.press("enter")
        assert await until(pilot, lambda: sheet_on(app, FeasibilityScreen))
        pairs = app.screen.query_one(Sheet)
        edited = load_catalog(catalog_path)
        edited_pds = [p if p.id != "PDS4" else type(p)(**{**p.__dict__, "tau_rated": 0.5})
                      for p in edited.pds]
        cat = type(edited)(edited.name, tuple(edited_pds), edited.transmissions)
        edited_text = f"{m_tau_rated(cycle, cat, 'x', 3, 4):.2f}"
        loaded_text = f"{m_tau_rated(cycle, edited, 'x', 3, 4):.2f}"
        assert edited_text != loaded_text
        assert cell_text(pairs, "PDS4/G9", "m_tau_rated").endswith(edited_text)
        await pilot.press("u")
        assert await until(pilot, lambda: not app.session.editor.dirty)
        assert cell_text(pairs, "PDS4/G9", "m_tau_rated").endswith(loaded_text)
        await pilot.press("U")
        assert await until(pilot, lambda: app.session.editor.dirty)
        assert cell_text(pairs, "PDS4/G9", "m_tau_rated").endswith(edited_text)
    drive(study, scenario)


def test_bad_edit_shows_the_loader_message_and_keeps_the_state(study):
    async def scenario(app, pilot):
        sheet = app.screen.query_one(Sheet)
        sheet.move_cursor(row=2, column=[c.key for c in sheet.columns_spec].index("J_m"))
        await pilot.press("e")
        assert await until(pilot, lambda: isinstance(app.screen, InputDialog))
        app.screen.query_one("#dialog-input").value = "3 kg"
        await pilot.press("enter")
        assert await until(pilot, lambda: isinstance(app.screen, ErrorDialog))
        assert "pds[2].J_m" in app.screen.message
        await pilot.press("escape")
        assert await until(pilot, lambda: isinstance(app.screen, TriageScreen))
        assert not app.session.editor.dirty
        assert cell_text(sheet, "PDS3", "J_m") == "1.70e-5 kg*m**2"
    drive(study, scenario)


def test_duplicate_delete_save_round_trip(study):
    _, catalog_path = study

    async def scenario(app, pilot):
        sheet = app.screen.query_one(Sheet)
        sheet.move_to_key("PDS2")
        await pilot.press("A")
        assert await until(pilot, lambda: [r.key for r in sheet.rows_model][:3]
                           == ["PDS1", "PDS2", "PDS2-copy"])
        sheet.move_to_key("PDS1")
        await pilot.press("D")
        assert await until(pilot, lambda: isinstance(app.screen, ConfirmDialog))
        await pilot.press("y")
        assert await until(pilot, lambda: [r.key for r in sheet.rows_model][0] == "PDS2")
        await pilot.press("ctrl+s")
        assert await until(pilot, lambda: not app.session.editor.dirty)
        saved = load_catalog(catalog_path)
        assert [p.id for p in saved.pds] == ["PDS2", "PDS2-copy", "PDS3", "PDS4", "PDS5"]
        assert saved.pds[1].j_m == saved.pds[0].j_m
        assert not app.session.editor.dirty
    drive(study, scenario)


def test_save_asks_before_overwriting_a_file_changed_on_disk(study):
    _, catalog_path = study

    async def scenario(app, pilot):
        await pilot.press("A")
        assert await until(pilot, lambda: app.session.editor.dirty)
        catalog_path.write_text(catalog_path.read_text() + "\n# edited elsewhere\n")
        await pilot.press("ctrl+s")
        assert await until(pilot, lambda: isinstance(app.screen, ConfirmDialog))
        await pilot.press("n")
        assert await until(pilot, lambda: isinstance(app.screen, TriageScreen))
        assert catalog_path.read_text().endswith("# edited elsewhere\n")
        assert app.session.editor.dirty
        await pilot.press("ctrl+s")
        assert await until(pilot, lambda: isinstance(app.screen, ConfirmDialog))
        await pilot.press("y")
        assert await until(pilot, lambda: not app.session.editor.dirty)
        assert "PDS1-copy" in catalog_path.read_text()
    drive(study, scenario)


def test_quit_with_unsaved_edits_asks_and_can_save_first(study):
    _, catalog_path = study

    async def scenario(app, pilot):
        await pilot.press("A")
        assert await until(pilot, lambda: app.session.editor.dirty)
        await pilot.press("q")
        assert await until(pilot, lambda: isinstance(app.screen, ChoiceDialog))
        await pilot.press("n")
        assert await until(pilot, lambda: isinstance(app.screen, TriageScreen))
        await pilot.press("ctrl+q")
        assert await until(pilot, lambda: isinstance(app.screen, ChoiceDialog))
        await pilot.press("escape")
        assert await until(pilot, lambda: isinstance(app.screen, TriageScreen))
        assert app.is_running and "PDS1-copy" not in catalog_path.read_text()
        await pilot.press("q")
        assert await until(pilot, lambda: isinstance(app.screen, ChoiceDialog))
        await pilot.press("s")  # save and quit
        assert await until(pilot, lambda: not app.is_running)
    drive(study, scenario)
    assert [p.id for p in load_catalog(catalog_path).pds][:2] == ["PDS1", "PDS1-copy"]


def test_opening_a_bad_file_shows_the_dialog_and_keeps_the_study(study, tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("pds:\n  - id: X\n    J_m: -2\ntransmissions: []\n")

    async def scenario(app, pilot):
        before = app.session.catalog
        app.load_file(bad, "any")
        await app.workers.wait_for_complete()
        assert await until(pilot, lambda: isinstance(app.screen, ErrorDialog))
        assert "bad.yaml" in app.screen.message
        await pilot.press("escape")
        assert await until(pilot, lambda: isinstance(app.screen, TriageScreen))
        assert app.session.catalog is before
    drive(study, scenario)


def test_axis_keys_modes_and_plot_follow_the_cursor(study):
    async def scenario(app, pilot):
        await pilot.press("2")
        assert await until(pilot, lambda: app.session.axis_name == "z")
        assert "· z ·" in app.sub_title
        sheet = app.screen.query_one(Sheet)
        plot = app.screen.query_one(PlotView)
        sheet.move_to_key("PDS3")
        assert await until(pilot, lambda: plot.highlight == "PDS3")
        assert plot.figure.panels[0].title.startswith("z")
        plot.focus()
        await pilot.press("right_square_bracket")
        assert await until(pilot, lambda: plot.highlight != "PDS3")
        assert sheet.current_row.key == plot.highlight
        await pilot.press("m")
        assert await until(pilot, lambda: app.session.mode == "paper")
        await pilot.press("i")
        assert await until(pilot, lambda: app.session.ideal)
    drive(study, scenario)


def test_help_lists_every_key_and_the_palette_offers_them(study):
    from rich.text import Text

    from app.tui.screens.help import binding_sources, help_renderable, keys_text, listed

    text = keys_text().plain
    for _, cls in binding_sources():
        shown = listed(cls.BINDINGS)
        for b in cls.BINDINGS:
            stands_for = [s for s in shown if s.key_display
                          and s.action.split("(")[0] == b.action.split("(")[0]]
            assert b in shown or stands_for, f"{b.key} of {cls.__name__} is not in the help"
        for b in shown:
            assert (b.tooltip or b.description) in text
    assert "1…9" in text and "Axis 2" not in text  # the axis keys take one line
    assert "Previous match" in text and "Zoom out" in text and "Pan down" in text

    async def scenario(app, pilot):
        from app.tui.screens.palette import palette_commands

        titles = [c.title for c in palette_commands(app, app.screen)]
        for wanted in ("Edit", "Undo", "Save", "Export PNG", "Open file", "Save catalogue as…"):
            assert wanted in titles
        assert titles[0] == "Edit" and "Cursor up" not in titles  # the app's actions first
        await pilot.press("question_mark")
        assert await until(pilot, lambda: type(app.screen).__name__ == "HelpScreen")
        shown = help_renderable(app.screen.current)
        assert str(shown.renderables[0]) == "Triage sheet"  # this screen's keys first
        await pilot.press("escape")
        await pilot.press("enter")
        assert await until(pilot, lambda: sheet_on(app, FeasibilityScreen))
        await pilot.press("question_mark")
        assert await until(pilot, lambda: type(app.screen).__name__ == "HelpScreen")
        headings = [str(r) for r in help_renderable(app.screen.current).renderables
                    if isinstance(r, Text) and str(r)]
        assert headings[0] == "Feasibility sheet"
        assert headings.index("Triage and feasibility sheets") < headings.index("Everywhere")
    drive(study, scenario)



def test_time_view_variants_and_exports_name_their_files(study, make_cycle, tmp_path,
                                                         monkeypatch):
    from pypdf import PdfReader

    from app.tui.screens.figure_view import FigureScreen

    monkeypatch.chdir(tmp_path)
    heavy = make_cycle(tmp_path / "synthetic-3kg.csv", scale=1.5)

    async def scenario(app, pilot):
        app.load_file(heavy, "variant")
        assert await until(pilot, lambda: len(app.session.variants) == 2)
        assert [v.label for v in app.session.variants] == ["synthetic-1kg", "synthetic-3kg"]
        sheet = app.screen.query_one(Sheet)
        sheet.move_to_key("PDS4")
        await pilot.press("t")
        assert await until(pilot, lambda: isinstance(app.screen, FigureScreen))
        spec = app.screen.current_figure()
        # the pair shown is the engine's best transmission for PDS4 on axis x
        from app.engine.study import best_per_pds
        best = best_per_pds(app.session.table())[3].transmission
        assert f"PDS4 with {app.session.catalog.transmissions[best].id}" in spec.panels[0].title
        png = tmp_path / "exports" / "synthetic-3kg-x-figure.png"
        await pilot.press("x")
        assert await until(pilot, lambda: any(str(png) in n.message for n in app._notifications))
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        await pilot.press("escape")
        await pilot.press("v")
        assert await until(pilot, lambda: isinstance(app.screen, FigureScreen)
                           and len(app.screen.current_figure().panels) == 2)
        panels = app.screen.current_figure().panels
        assert len(panels) == 2
        assert "synthetic-1kg" in panels[0].title and "synthetic-3kg" in panels[1].title
        pdf = tmp_path / "exports" / "synthetic-3kg-report.pdf"
        await pilot.press("escape")
        await pilot.press("X")
        assert await until(pilot, lambda: any(str(pdf) in n.message for n in app._notifications))
        assert len(PdfReader(pdf).pages) >= 1
    drive(study, scenario)
