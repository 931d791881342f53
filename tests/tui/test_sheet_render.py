"""The sheet draws its cells by hand (not through Rich's layout of a padded renderable): the
segments are DataTable's own for every kind of cell, justification, width (one too narrow for
the text too), cursor, hover, frozen column and colour or none. New rows, not measured, leave the
table as large as DataTable's measuring would."""

import asyncio

from rich.style import Style
from textual.app import App
from textual.widgets import DataTable

from app.tui.sheets import Cell, Column, Row
from app.tui.widgets.sheet import Sheet

COLUMNS = [Column("id", "PDS", numeric=False, frozen=True),
           Column("m", "worst M"), Column("why", "first rejection", numeric=False),
           Column("n", "n")]
KINDS = ("fail", "tight", "comfortable", "")


def rows() -> list[Row]:
    out = []
    for k, kind in enumerate(KINDS):
        cells = {"id": Cell(f"P{k}", f"P{k}"), "m": Cell(1.0, f"✗ {k}.50", kind),
                 "why": Cell("", "—" * k + "τ_rated")}
        if k != 2:  # a row without one of the cells
            cells["n"] = Cell(float(k), "" if k == 1 else f"{k}")
        out.append(Row(f"P{k}", cells, k))
    return out


class Host(App):
    def __init__(self, monochrome: bool) -> None:
        super().__init__()
        self.monochrome = monochrome

    def compose(self):
        yield Sheet(id="sheet")


def on_sheet(scenario, monochrome: bool = False):
    """`scenario(sheet, pilot)` on a sheet showing `rows()`; what it returns."""
    async def main():
        app = Host(monochrome)
        async with app.run_test(size=(80, 12)) as pilot:
            sheet = app.query_one(Sheet)
            sheet.show(COLUMNS, rows())
            await pilot.pause()
            return await scenario(sheet, pilot)
    return asyncio.run(main())


def test_hand_drawn_cells_are_datatables_own():
    async def compare(sheet, pilot) -> int:
        compared = 0
        for r in range(len(KINDS)):
            for c, column in enumerate(sheet.ordered_columns):
                natural = column.get_render_width(sheet)
                for width in (natural, natural + 3, 4, 3, 2, 1):
                    for base in (Style(), Style(bgcolor="#202020", color="#e0e0e0")):
                        for cursor, hover in ((False, False), (True, False), (False, True)):
                            sheet._cell_render_cache.clear()
                            fast = sheet._render_cell(r, c, base, width, cursor, hover)
                            sheet._cell_render_cache.clear()
                            slow = DataTable._render_cell(sheet, r, c, base, width, cursor, hover)
                            assert fast == slow, (r, c, width, cursor, hover, sheet.app.monochrome)
                            compared += 1
        return compared

    for monochrome in (False, True):
        assert on_sheet(compare, monochrome) == len(KINDS) * len(COLUMNS) * 6 * 2 * 3


def test_a_cell_is_drawn_once_until_the_table_changes():
    async def scenario(sheet, pilot):
        first = sheet._render_cell(0, 1, Style(), 10)
        assert sheet._render_cell(0, 1, Style(), 10) is first
        sheet.show(COLUMNS, rows()[::-1])
        await pilot.pause()
        assert sheet._render_cell(0, 1, Style(), 10) is not first
    on_sheet(scenario)


def test_new_rows_leave_the_sizes_datatable_would_find():
    async def scenario(sheet, pilot):
        ours = (sheet.virtual_size, [c.get_render_width(sheet) for c in sheet.ordered_columns])
        assert ours[0].height == len(KINDS) + 1 and ours[0].width == sum(ours[1])
        DataTable._update_dimensions(sheet, list(sheet.rows))
        assert (sheet.virtual_size,
                [c.get_render_width(sheet) for c in sheet.ordered_columns]) == ours
    on_sheet(scenario)
