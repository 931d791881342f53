"""The sheets as a spreadsheet user drives them: frozen key columns, the axis key scrolling its
columns into view, search and jump, filter expressions, sort marks, the focused pane, copy."""

import base64

import numpy as np
from driving import drive, screen_text, scrolled_to_the_last_column, sheet_on, type_text, until

from app.engine.study import best_margins
from app.tui.screens.dialogs import ConfirmDialog, InputDialog
from app.tui.screens.feasibility import FeasibilityScreen
from app.tui.screens.triage import TriageScreen
from app.tui.widgets.plot import PlotView
from app.tui.widgets.sheet import Sheet


def rows_of(text: str, first: str) -> list[str]:
    """The screen lines that start (after the focus bar) with `first`."""
    return [line for line in text.splitlines() if line[1:].lstrip().startswith(first)]


def column_index(sheet: Sheet, key: str) -> int:
    return [c.key for c in sheet.columns_spec].index(key)


def test_key_columns_stay_when_the_sheet_scrolls_right(study):
    async def scenario(app, pilot):
        sheet = app.screen.query_one(Sheet)
        text = await scrolled_to_the_last_column(app, pilot)
        assert "first rejection" in text
        assert len(rows_of(text, "PDS")) == 6  # header and the 5 rows keep their key cell
        assert "x i range" not in text  # the axis columns did scroll away
        sheet.move_to_key("PDS4")
        await pilot.press("enter")
        assert await until(pilot, lambda: sheet_on(app, FeasibilityScreen))
        pairs = app.screen.query_one(Sheet)
        pairs.move_cursor(column=column_index(pairs, "verdict"))
        assert await until(pilot, lambda: "verdict" in screen_text(app))
        line = next(x for x in screen_text(app).splitlines() if " G9 " in x)
        assert line.split()[1:4] == ["PDS4", "G9", "9"] and "feasible" in line
    drive(study, scenario, size=(80, 24))


def test_the_axis_key_brings_its_columns_into_view(study):
    async def scenario(app, pilot):
        sheet = app.screen.query_one(Sheet)
        sheet.move_cursor(column=len(sheet.columns_spec) - 1)
        assert await until(pilot, lambda: "first rejection" in screen_text(app))
        await pilot.press("1")
        assert await until(pilot, lambda: "x i range" in screen_text(app))
        header = screen_text(app).splitlines()[3]
        assert header.index("PDS") < header.index("x i range") < header.index("x worst M")
        await pilot.press("2")
        assert await until(pilot, lambda: "z worst M" in screen_text(app).splitlines()[3])
    drive(study, scenario, size=(60, 20))


def test_search_jumps_as_you_type_and_n_goes_on(study):
    async def scenario(app, pilot):
        await pilot.press("enter")
        assert await until(pilot, lambda: sheet_on(app, FeasibilityScreen))
        sheet = app.screen.query_one(Sheet)
        await pilot.press("P")  # all PDS: 5 × 8 pairs
        assert await until(pilot, lambda: len(sheet.rows_model) == 40)
        sheet.move_cursor(row=0)
        await pilot.press("slash")
        await type_text(pilot, "g12")
        assert await until(pilot, lambda: sheet.current_row.key == "PDS1/G12")
        lines = screen_text(app).splitlines()
        assert lines[-2].startswith(" / g12") and "Help" in lines[-1]  # the line above the keys
        await pilot.press("enter")
        assert await until(pilot, lambda: sheet.has_focus)
        await pilot.press("n")
        assert await until(pilot, lambda: sheet.current_row.key == "PDS2/G12")
        await pilot.press("N")
        await pilot.press("N")
        assert await until(pilot, lambda: sheet.current_row.key == "PDS5/G12")  # wraps
        await pilot.press("slash")
        await type_text(pilot, "PDS3/G4")
        assert await until(pilot, lambda: sheet.current_row.key == "PDS3/G4")
        await pilot.press("escape")  # back where the search began
        assert await until(pilot, lambda: sheet.has_focus and sheet.current_row.key == "PDS5/G12")
        await pilot.press("colon")
        await type_text(pilot, "pds2/g7")
        await pilot.press("enter")
        assert await until(pilot, lambda: sheet.has_focus and sheet.current_row.key == "PDS2/G7")
    drive(study, scenario)


def test_go_to_a_row_by_id_on_the_triage_sheet(study):
    async def scenario(app, pilot):
        sheet = app.screen.query_one(Sheet)
        await pilot.press("colon")
        await type_text(pilot, "pds5")
        await pilot.press("enter")
        assert await until(pilot, lambda: sheet.has_focus and sheet.current_row.key == "PDS5")
        await pilot.press("colon")
        await type_text(pilot, "PDS9")
        await pilot.press("enter")  # no such row: the line stays open, the cursor stays
        assert await until(pilot, lambda: any("PDS9" in n.message for n in app._notifications))
        assert sheet.current_row.key == "PDS5" and not sheet.has_focus
    drive(study, scenario)


def test_filter_expression_keeps_what_the_engine_says_and_esc_clears_it(study):
    async def scenario(app, pilot):
        sheet = app.screen.query_one(Sheet)
        worst = best_margins(app.session.sizing().axes[1].table(False))
        expected = [p.id for p, w in zip(app.session.catalog.pds, worst) if w >= 2]
        assert 0 < len(expected) < 5
        await pilot.press("F")
        assert await until(pilot, lambda: isinstance(app.screen, InputDialog))
        await type_text(pilot, "z.worst >= abc")
        await pilot.press("enter")  # refused with the reason, the text kept
        assert await until(pilot, lambda: "expected a number" in app.screen.error)
        app.screen.query_one("#dialog-input").value = "z.worst >= 2 and not pds == PDS9"
        await pilot.press("enter")
        assert await until(pilot, lambda: isinstance(app.screen, TriageScreen)
                           and [r.key for r in sheet.rows_model] == expected)
        assert "where z.worst >= 2" in str(app.screen.query_one("#status").render())
        await pilot.press("escape")
        assert await until(pilot, lambda: len(sheet.rows_model) == 5)
    drive(study, scenario)


def test_a_bad_ratio_range_is_refused_not_dropped(study):
    async def scenario(app, pilot):
        await pilot.press("enter")
        assert await until(pilot, lambda: sheet_on(app, FeasibilityScreen))
        for bad in ("b", "abc"):
            await pilot.press("b")
            assert await until(pilot, lambda: isinstance(app.screen, InputDialog))
            app.screen.query_one("#dialog-input").value = bad
            await pilot.press("enter")
            assert await until(pilot, lambda: f"not a ratio range: '{bad}'" in app.screen.error)
            await pilot.press("escape")
            assert await until(pilot, lambda: isinstance(app.screen, FeasibilityScreen))
        assert app.screen.filter.ratio_min is None and app.screen.filter.ratio_max is None
    drive(study, scenario)


def test_sort_marks_its_column_and_failing_rows_sort_by_their_margin(study):
    async def scenario(app, pilot):
        sheet = app.screen.query_one(Sheet)
        table = app.session.sizing().axes[0].table(False)
        # PDS1 serves no pair on x: it shows its best failing pair's worst margin, with ✗
        row = next(r for r in sheet.rows_model if r.key == "PDS1")
        assert row.cells["x.worst"].text == f"✗ {np.nanmax(table.worst[0]):.2f}"
        sheet.move_cursor(column=column_index(sheet, "x.worst"))
        await pilot.press("s")
        assert await until(pilot, lambda: "x worst M ▲" in screen_text(app))
        assert [r.key for r in sheet.rows_model][0] == "PDS1"
        await pilot.press("s")
        assert await until(pilot, lambda: "x worst M ▼" in screen_text(app))
        values = [r.cells["x.worst"].value for r in sheet.rows_model]
        assert values == sorted(values, reverse=True) and sheet.rows_model[-1].key == "PDS1"
        # stable: sorting by "all axes" keeps the margin order within each group
        sheet.move_cursor(column=column_index(sheet, "every"))
        await pilot.press("s")
        assert await until(pilot, lambda: "all axes ▲" in screen_text(app))
        assert "x worst M ▼" not in screen_text(app)
        served = [r.cells["x.worst"].value for r in sheet.rows_model if r.feasible]
        assert served == sorted(served, reverse=True)
    drive(study, scenario, size=(160, 30))


def test_the_pane_with_the_keys_is_marked_and_p_gives_them_back_to_the_sheet(study):
    async def scenario(app, pilot):
        sheet, plot = app.screen.query_one(Sheet), app.screen.query_one(PlotView)

        def status() -> str:
            return str(app.screen.query_one("#status").render())

        def bar(widget) -> str:
            region = widget.region
            return screen_text(app).splitlines()[region.y + 1][region.x]
        assert await until(pilot, lambda: status().startswith("[sheet]")
                           and (bar(sheet), bar(plot)) == ("▌", " "))
        await pilot.press("tab")
        assert await until(pilot, lambda: plot.has_focus and status().startswith("[plot]")
                           and (bar(sheet), bar(plot)) == (" ", "▌"))
        await pilot.press("p")  # the sheet alone
        assert await until(pilot, lambda: sheet.has_focus and not plot.display)
        await pilot.press("p")  # the plot alone
        assert await until(pilot, lambda: plot.has_focus and not sheet.display)
        await pilot.press("p")  # both again: the keys are the sheet's
        assert await until(pilot, lambda: sheet.has_focus and plot.display and sheet.display)
        assert await until(pilot, lambda: status().startswith("[sheet]"))
        await pilot.press("j")
        assert await until(pilot, lambda: sheet.cursor_row == 1)
    drive(study, scenario)


def test_copy_writes_osc_52_and_the_fallback_file(study, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    written = []

    async def scenario(app, pilot):
        monkeypatch.setattr(app._driver, "write", written.append)
        sheet = app.screen.query_one(Sheet)
        sheet.move_to_key("PDS3")
        sheet.move_cursor(column=column_index(sheet, "J_m"))
        await pilot.press("y")
        assert await until(pilot, lambda: app.clipboard == "1.70e-5 kg*m**2")
        await pilot.press("Y")
        assert await until(pilot, lambda: app.clipboard.startswith("PDS\t"))
        header, cells = app.clipboard.split("\n")
        assert header.split("\t")[column_index(sheet, "J_m")] == "J_m"
        assert cells.split("\t")[:1] == ["PDS3"] and "1.70e-5 kg*m**2" in cells.split("\t")
        await pilot.press("enter")
        assert await until(pilot, lambda: sheet_on(app, FeasibilityScreen))
        app.screen.query_one(Sheet).move_to_key("PDS3/G9")
        await pilot.press("C")
        assert await until(pilot, lambda: app.clipboard.startswith("PDS3 + G9 on x"))
        pairs = app.screen.query_one(Sheet)
        row = next(r for r in pairs.rows_model if r.key == "PDS3/G9")
        assert f"M_τ,rated  {row.cells['m_tau_rated'].text}" in app.clipboard
        assert (tmp_path / "exports" / "clipboard.txt").read_text() == app.clipboard + "\n"
    drive(study, scenario)
    osc = [w for w in written if w.startswith("\x1b]52;c;")]
    assert len(osc) == 3
    assert base64.b64decode(osc[0][7:-1]).decode() == "1.70e-5 kg*m**2"


def test_delete_asks_and_keeps_the_cursor_in_place(study):
    async def scenario(app, pilot):
        sheet = app.screen.query_one(Sheet)
        sheet.move_to_key("PDS3")
        await pilot.press("D")
        assert await until(pilot, lambda: isinstance(app.screen, ConfirmDialog))
        await pilot.press("n")
        assert await until(pilot, lambda: isinstance(app.screen, TriageScreen))
        assert len(sheet.rows_model) == 5 and not app.session.editor.dirty
        await pilot.press("D")
        assert await until(pilot, lambda: isinstance(app.screen, ConfirmDialog))
        await pilot.press("y")
        assert await until(pilot, lambda: len(sheet.rows_model) == 4)
        assert sheet.current_row.key == "PDS4"  # the row after the deleted one, not row 1
    drive(study, scenario)


def test_without_colour_a_failing_cell_is_reversed_not_dimmed(study):
    async def scenario(app, pilot):
        sheet = app.screen.query_one(Sheet)
        row = next(r for r in sheet.rows_model if r.key == "PDS1")
        column = sheet.columns_spec[column_index(sheet, "x.worst")]
        assert row.cells["x.worst"].kind == "fail"
        app.no_color = True
        style = sheet._cell(row.cells["x.worst"], column).style
        assert "reverse" in str(style) and "rgb" not in str(style)
        app.no_color = False
        assert "rgb(255,95,95)" in str(sheet._cell(row.cells["x.worst"], column).style)
    drive(study, scenario)


def test_the_pairs_filter_may_name_the_pds_margins_of_another_axis(study):
    async def scenario(app, pilot):
        await pilot.press("enter")
        assert await until(pilot, lambda: sheet_on(app, FeasibilityScreen))
        sheet = app.screen.query_one(Sheet)
        await pilot.press("P")
        assert await until(pilot, lambda: len(sheet.rows_model) == 40)
        worst = best_margins(app.session.sizing().axes[1].table(False))
        cat = app.session.catalog
        expected = sorted(f"{p.id}/{t.id}" for p, w in zip(cat.pds, worst) if w >= 2.5
                          for t in cat.transmissions if t.ratio <= 12)
        await pilot.press("F")
        assert await until(pilot, lambda: isinstance(app.screen, InputDialog))
        app.screen.query_one("#dialog-input").value = "z.worst >= 2.5 and ratio <= 12"
        await pilot.press("enter")
        assert await until(pilot, lambda: isinstance(app.screen, FeasibilityScreen)
                           and len(sheet.rows_model) < 40)
        assert sorted(r.key for r in sheet.rows_model) == expected and expected
    drive(study, scenario)


def test_one_pairs_screen_opens_on_each_pds_in_turn_with_no_filter_left(study):
    async def scenario(app, pilot):
        first = None
        for pds in ("PDS4", "PDS2", "PDS4"):
            app.screen.query_one(Sheet).move_to_key(pds)
            await pilot.press("enter")
            assert await until(pilot, lambda: isinstance(app.screen, FeasibilityScreen))
            screen, sheet = app.screen, app.screen.query_one(Sheet)
            assert await until(pilot, lambda: sheet.rows_model and all(  # noqa: B023
                r.key.startswith(f"{pds}/") for r in sheet.rows_model))
            assert len(sheet.rows_model) == 8 and screen.filter.describe() == f"PDS {pds}"
            assert first is None or screen is first
            first = screen
            await pilot.press("f")  # feasible only: gone when the screen opens again
            assert await until(pilot, lambda: screen.filter.feasible_only)  # noqa: B023
            await pilot.press("escape", "escape")
            assert await until(pilot, lambda: isinstance(app.screen, TriageScreen))
    drive(study, scenario)
