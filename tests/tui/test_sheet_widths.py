"""The sheet gives every column its width itself (Textual need not measure 9,000 cells): the
widths Textual would find, and a refresh that changes texts in place leaves the table as a
fresh one would be, without adding its rows again."""

import asyncio

from rich.text import Text
from textual.app import App
from textual.widgets import DataTable

from app.tui.sheets import Cell, Column, Row
from app.tui.widgets.sheet import Sheet

COLUMNS = [Column("id", "PDS", numeric=False, frozen=True),
           Column("m", "worst M"), Column("why", "first rejection", numeric=False)]


def rows(why: str, margin: str) -> list[Row]:
    return [Row(f"P{k}", {"id": Cell(f"P{k}", f"P{k}"), "m": Cell(1.0, f"✓ {margin}", "tight"),
                          "why": Cell(why, why * (k + 1))}, k) for k in range(3)]


class Host(App):
    monochrome = False

    def compose(self):
        yield Sheet(id="sheet")
        yield DataTable(id="plain")


def run(scenario) -> None:
    async def main():
        app = Host()
        async with app.run_test(size=(120, 20)) as pilot:
            await scenario(app, pilot)
    asyncio.run(main())


def widths(table: DataTable) -> list[int]:
    return [c.get_render_width(table) for c in table.ordered_columns]


def test_the_columns_are_as_wide_as_textual_would_make_them():
    async def scenario(app, pilot):
        sheet, plain = app.query_one(Sheet), app.query_one("#plain", DataTable)
        shown = rows("τ_rated—", "12.50")
        sheet.show(COLUMNS, shown)
        for c in COLUMNS:
            plain.add_column(Text(c.label), key=c.key)
        plain.add_rows([[Text(r.cells[c.key].text) for c in COLUMNS] for r in shown])
        await pilot.pause()
        assert widths(sheet) == widths(plain) == [2 + 3, 2 + 7, 2 + 3 * 8]
    run(scenario)


def test_new_texts_in_the_same_rows_leave_the_table_as_a_fresh_one():
    async def scenario(app, pilot):
        sheet = app.query_one(Sheet)
        sheet.show(COLUMNS, rows("ab", "1.5"))
        await pilot.pause()
        keys = list(sheet.rows)
        for why, margin in (("abcdefgh", "12.50"), ("a", "1.0")):  # wider, then narrower
            sheet.show(COLUMNS, rows(why, margin))
            await pilot.pause()
            assert list(sheet.rows) == keys  # changed in place, not added again
            assert widths(sheet) == [5, 2 + max(7, len(f"✓ {margin}")), 2 + max(15, 3 * len(why))]
            assert sheet.virtual_size.width == sum(widths(sheet))
            assert [[str(sheet.get_cell_at((i, j))) for j in range(3)] for i in range(3)] == [
                [f"P{k}", f"✓ {margin}", why * (k + 1)] for k in range(3)]
    run(scenario)
