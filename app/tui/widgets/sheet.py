"""A spreadsheet of `sheets.Row`s: a cell cursor (arrows or hjkl), the key columns frozen at the
left while the rest scrolls, sort by the cursor's column (marked ▲/▼ in the header; stable, so
earlier sorts order the ties), search with `/`, `n`, `N` and a jump to a row by id with `:`,
margins coloured by class with their glyph in the text, the cursor kept on its row across
refreshes, at most `MAX_ROWS` rows in the table; a refresh with the same rows rewrites only the
cells that changed. Columns can be hidden (`H`) and narrowed or widened (`<`, `>`): the sheet's
`SheetLayout`, which it posts when the user changes it."""

from __future__ import annotations

from rich.cells import cell_len, set_cell_size
from rich.segment import Segment
from rich.style import Style
from rich.text import Text
from textual.binding import Binding
from textual.geometry import Region, Size
from textual.message import Message
from textual.widgets import DataTable

from app.tui.elide import elide_middle
from app.tui.sheet_layout import SheetLayout
from app.tui.sheets import Cell, Column, Row, sort_rows

#: Rows put in the table at once; sorting and filtering act on all rows, the table shows the
#: first ones (a 2,000-entry catalogue still repaints fast).
MAX_ROWS = 500
#: RGB per cell class (the glyph in the text carries the same meaning without colour).
KIND_STYLES = {"fail": "bold rgb(255,95,95)", "tight": "rgb(240,200,60)",
               "comfortable": "rgb(110,210,110)", "": ""}
#: The same without colour (NO_COLOR): a failing cell stands out, never dimmer than the text.
MONO_STYLES = {"fail": "bold reverse", "tight": "bold", "comfortable": "", "": ""}
#: Sorts remembered (the last one leads, the earlier ones order its ties).
SORT_DEPTH = 3
#: Fewest cells a column that gives way (`Column.max_width`) is narrowed to.
MIN_ELASTIC = 6
#: Cells `<` and `>` take off or add to a column.
WIDTH_STEP = 2


class CellText:
    """A cell's text, style and justification: one object a cell, not a `Text`'s three for the
    cycle collector to walk. The sheet draws it by hand (`Sheet._render_cell`); as a Rich
    renderable it is a `Text` made when drawn. It has no `__rich_measure__`: every column is
    given its width (its widest text, as Textual finds it), and the sheet does not have
    Textual measure the cells of new rows (`Sheet._update_dimensions`)."""

    __slots__ = ("text", "style", "justify")

    def __init__(self, text: str, style: str = "", justify: str = "left") -> None:
        self.text, self.style, self.justify = text, style, justify

    def __rich_console__(self, console, options):
        return Text(self.text, style=self.style, justify=self.justify).__rich_console__(
            console, options)

    def __str__(self) -> str:
        return self.text


def _natural_width(header: str, key: str, rows: list[Row]) -> int:
    """The width Textual gives a column sized by its content: its widest text or header."""
    return max([cell_len(header)] + [cell_len(r.cells[key].text)
                                           for r in rows if key in r.cells])


def _shown(cell) -> tuple[str, str] | None:
    """What a cell puts on screen: its text and its class."""
    return None if cell is None else (cell.text, cell.kind)


class Sheet(DataTable):
    """The rows of one sheet; posts `RowChosen` when the cursor moves to another row."""

    BINDINGS = [
        Binding("enter", "select_cursor", "Open", id="sheet.open",
                tooltip="Open the row: pairs of a PDS, or the detail of a pair"),
        Binding("h", "cursor_left", "Left", show=False, id="sheet.left"),
        Binding("j", "cursor_down", "Down", show=False, id="sheet.down"),
        Binding("k", "cursor_up", "Up", show=False, id="sheet.up"),
        Binding("l", "cursor_right", "Right", show=False, id="sheet.right"),
        Binding("g", "scroll_top", "First row", show=False, id="sheet.top"),
        Binding("G", "scroll_bottom", "Last row", show=False, id="sheet.bottom"),
        Binding("s", "sort", "Sort", id="sheet.sort", show=False,
                tooltip="Sort by the cursor's column; again to reverse (ties keep the last sort)"),
        Binding("slash", "find", "Search", id="sheet.search", show=False,
                tooltip="Search the rows as you type; Enter keeps the row, Esc goes back"),
        Binding("n", "find_next(1)", "Next match", id="sheet.next", show=False),
        Binding("N", "find_next(-1)", "Previous match", id="sheet.previous", show=False),
        Binding("colon", "goto", "Go to row", id="sheet.goto", show=False,
                tooltip="Jump to a row by its id (e.g. PDS4, G9 or PDS4/G9)"),
        Binding("H", "columns", "Columns", id="sheet.columns", show=False,
                tooltip="Hide or show columns (remembered in the study)"),
        Binding("less_than_sign", "width(-1)", "Narrower", id="sheet.narrower", show=False,
                tooltip="Narrow the cursor's column (remembered in the study)"),
        Binding("greater_than_sign", "width(1)", "Wider", id="sheet.wider", show=False,
                tooltip="Widen the cursor's column (remembered in the study)"),
    ]

    class RowChosen(Message):
        """The cursor is now on the row with this key."""

        def __init__(self, sheet: "Sheet", key: str) -> None:
            super().__init__()
            self.sheet = sheet
            self.key = key

    class LayoutChanged(Message):
        """The user hid, showed, narrowed or widened columns: the sheet's layout now."""

        def __init__(self, sheet: "Sheet", layout: SheetLayout) -> None:
            super().__init__()
            self.sheet = sheet
            self.layout = layout

    def __init__(self, **kwargs) -> None:
        super().__init__(cursor_type="cell", zebra_stripes=True, **kwargs)
        self.columns_spec: list[Column] = []
        #: Every column the sheet was given, hidden ones included (`columns_spec`: those shown).
        self.all_columns: list[Column] = []
        self.sheet_layout = SheetLayout()
        #: Widths fitted to the terminal for the columns that give way, and the width each
        #: column of fixed width is shown at ({key: cells}; the others take their content's).
        self.fitted: dict[str, int] = {}
        self._widths: dict[str, int] = {}
        #: (key, header, width) of each column in the table: a show that changes none of them
        #: keeps the columns.
        self._heads: list[tuple[str, str, int]] = []
        #: The table's cells by column key and `Cell`, and the fixed widths and styles they
        #: were drawn with.
        self._drawn: dict[str, dict[Cell | None, CellText]] = {}
        self._drawn_as: tuple = ({}, {})
        self.rows_model: list[Row] = []
        self.all_rows: list[Row] = []
        #: (column key, descending) of the sorts asked for, the leading one last.
        self.sorts: list[tuple[str, bool]] = []
        #: The text `n` and `N` look for (the last search).
        self.search_text = ""
        self._last_row: str | None = None

    @property
    def sort_key(self) -> str | None:
        return self.sorts[-1][0] if self.sorts else None

    @property
    def sort_reverse(self) -> bool:
        return bool(self.sorts) and self.sorts[-1][1]

    @property
    def current_row(self) -> Row | None:
        if not self.rows_model or self.cursor_row >= len(self.rows_model):
            return None
        return self.rows_model[self.cursor_row]

    @property
    def current_column(self) -> Column | None:
        if not self.columns_spec or self.cursor_column >= len(self.columns_spec):
            return None
        return self.columns_spec[self.cursor_column]

    def show(self, columns: list[Column], rows: list[Row], keep: str | None = None) -> None:
        """Replace the content; the cursor stays on row `keep` (or its current row) and column."""
        keep = keep or (self.current_row.key if self.current_row else None)
        col = self.cursor_column
        self.all_columns = columns
        hidden = self.sheet_layout.hidden
        columns = [c for i, c in enumerate(columns) if i == 0 or c.key not in hidden]
        keys = {c.key for c in columns}
        for key, reverse in self.sorts:
            if key in keys:
                rows = sort_rows(rows, key, reverse)
        self.all_rows = rows
        rows = rows[:MAX_ROWS]
        fixed = self._fixed_widths(columns, rows)
        labels = [(c.key, self._header(c).plain) for c in columns]
        heads = [(key, label, fixed[key] if key in fixed else _natural_width(label, key, rows))
                 for key, label in labels]
        same_rows = [r.key for r in rows] == [r.key for r in self.rows_model]
        same_labels = labels == [h[:2] for h in self._heads]
        old_rows, old_fixed = self.rows_model, self._widths
        self.columns_spec, self.rows_model, self._widths = columns, rows, fixed
        if same_rows and same_labels and fixed == old_fixed:
            self._resize(heads)
            self._update_changed(old_rows)
        else:
            same_columns = heads == self._heads
            self.clear(columns=not same_columns)
            if not same_columns:
                self._heads = heads
                for c, (key, _, width) in zip(columns, heads):
                    self.add_column(self._header(c), key=key, width=width)
                self.fixed_columns = next((i for i, c in enumerate(columns) if not c.frozen),
                                          len(columns))
            self.add_rows(self._table_cells())
        target = next((i for i, r in enumerate(rows) if r.key == keep), 0)
        if rows:
            self.move_cursor(row=target, column=min(col, len(columns) - 1), animate=False)

    def _fixed_widths(self, columns: list[Column], rows: list[Row]) -> dict[str, int]:
        """The columns shown at a fixed width: those the user sized, and those that give way
        (at most their `max_width`, or what `reveal` fitted, never wider than their texts)."""
        out = {}
        for c in columns:
            if c.key in self.sheet_layout.widths:
                out[c.key] = self.sheet_layout.widths[c.key]
            elif c.max_width:
                texts = [r.cells[c.key].text for r in rows if c.key in r.cells]
                natural = max(map(cell_len, texts + [c.label]))
                out[c.key] = min(natural, self.fitted.get(c.key, c.max_width))
        return out

    def relayout(self) -> None:
        """Show the rows again with the layout and widths as they are now."""
        self.show(self.all_columns, self.all_rows)

    def _resize(self, heads: list[tuple[str, str, int]]) -> None:
        """Give the columns these widths, those of the texts now (the same columns and rows:
        a mode whose rejection texts are longer widens their column, no row added again)."""
        if heads != self._heads:
            self._heads = heads
            for key, _, width in heads:
                self.columns[key].width = width
            self.virtual_size = Size(sum(c.get_render_width(self) for c in self.columns.values()),
                                     self.virtual_size.height)

    def _table_cells(self) -> list[list[CellText]]:
        """The table's cells for the rows now, those of cells the table holds already (a sort
        brings the same cells in another order) taken from it, when they are drawn alike."""
        styles = self._styles()  # once, not per cell: a 500-row sheet has 9,000 cells
        drawn = (self._widths, styles)
        old = self._drawn if drawn == self._drawn_as else {}
        made: dict[str, dict[Cell | None, CellText]] = {c.key: {} for c in self.columns_spec}
        table = []
        for r in self.rows_model:
            line = []
            for c in self.columns_spec:
                cell, mine = r.cells.get(c.key), made[c.key]
                text = mine.get(cell) or old.get(c.key, {}).get(cell) or self._cell(cell, c, styles)
                mine[cell] = text
                line.append(text)
            table.append(line)
        self._drawn, self._drawn_as = made, drawn
        return table

    def _update_changed(self, old_rows: list[Row]) -> None:
        """Rewrite only the cells whose text or class changed (the same rows in the same order,
        every column as wide as before): an edit of one entry then costs a few cells. A row or
        cell that is the old one itself is not read; the new cells go into the table's data
        with one repaint for all (DataTable's `update_cell` repaints at each: a mode change
        rewrites ~1,400 cells of a 500-row sheet)."""
        styles = self._styles()
        changed = False
        for i, (old, new) in enumerate(zip(old_rows, self.rows_model)):
            if old is new:
                continue
            data = None
            for c in self.columns_spec:
                now, was = new.cells.get(c.key), old.cells.get(c.key)
                if now is not was and _shown(was) != _shown(now):
                    data = data or self._data[self._row_locations.get_key(i)]
                    data[c.key] = self._cell(now, c, styles)
                    changed = True
        if changed:
            self._update_count += 1
            self.refresh()

    def _header(self, c: Column) -> Text:
        mark = ""
        if c.key == self.sort_key:
            mark = " ▼" if self.sort_reverse else " ▲"
        return Text(c.label + mark, style="bold" if c.field else "")

    def _styles(self) -> dict[str, str]:
        """The style of each cell class, with colour or without."""
        return MONO_STYLES if self.app.monochrome else KIND_STYLES

    def _cell(self, cell, column: Column, styles: dict[str, str] | None = None) -> CellText:
        if cell is None:
            return CellText("")
        styles = styles or self._styles()
        width = self._widths.get(column.key)
        text = cell.text if width is None else elide_middle(cell.text, width)
        return CellText(text, style=styles.get(cell.kind, ""),
                        justify="right" if column.numeric else "left")

    def _update_dimensions(self, new_rows) -> None:
        """DataTable's, without measuring every cell of the new rows when no column takes its
        width from them and no row its height (the sheet gives every column its width, every
        row one line): ~9,000 cells for a sort of a 500-row sheet."""
        if any(c.auto_width for c in self.columns.values()) or any(
                self.rows[k].auto_height or self.rows[k].label is not None
                for k in new_rows if k in self.rows):
            super()._update_dimensions(new_rows)
            return
        width = sum(c.get_render_width(self) for c in self.columns.values())
        self.virtual_size = Size(width + self._row_label_column_width,
                                 self._total_row_height + (self.header_height
                                                           if self.show_header else 0))

    def _render_cell(self, row_index: int, column_index: int, base_style: Style, width: int,
                     cursor: bool = False, hover: bool = False):
        """DataTable's rendering of a cell, made by hand for a one-line `CellText` (the pad, the
        text justified in the column, the pad, styled as DataTable layers them) instead of through
        Rich's layout of a padded renderable: 0.2 ms a cell, the 400 cells a repaint of the sheet
        draws. The same segments (tested against DataTable's own rendering); headers, row labels
        and anything else go the usual way."""
        if row_index < 0 or column_index < 0:
            return super()._render_cell(row_index, column_index, base_style, width, cursor, hover)
        row_key = self._row_locations.get_key(row_index)
        column_key = self._column_locations.get_key(column_index)
        key = (row_key, column_key, base_style, cursor, hover, self._show_hover_cursor,
               self._update_count, self._pseudo_class_state)
        lines = self._cell_render_cache.get(key)
        if lines is not None:
            return lines
        cell = self._data[row_key].get(column_key)
        inner = width - 2 * self.cell_padding
        if not isinstance(cell, CellText) or self.rows[row_key].height != 1 or inner < 1:
            return super()._render_cell(row_index, column_index, base_style, width, cursor, hover)
        component, post = self._get_styles_to_render_cell(
            False, False, row_index < self.fixed_rows or column_index < self.fixed_columns,
            hover, cursor, self.show_cursor, self._show_hover_cursor,
            self.cursor_foreground_priority == "css", self.cursor_background_priority == "css")
        pre = base_style + Style.from_meta({"row": row_index, "column": column_index}) + component
        text, used = cell.text, cell_len(cell.text)
        if used > inner:
            text = set_cell_size(text, inner)
        elif cell.justify == "right":
            text = " " * (inner - used) + text
        else:
            text = text + " " * (inner - used)
        pad = Segment(" " * self.cell_padding, pre + post)
        style = pre + self.app.console.get_style(cell.style) + post if cell.style else pad.style
        lines = [[pad, Segment(text, style), pad]]
        self._cell_render_cache[key] = lines
        return lines

    def move_to_key(self, key: str) -> bool:
        """Put the cursor on the row with this key (e.g. a point picked on the plot)."""
        for i, r in enumerate(self.rows_model):
            if r.key == key:
                self.move_cursor(row=i, animate=False)
                return True
        return False

    def reveal(self, keys: list[str]) -> None:
        """Scroll the columns with these keys into view beside the frozen ones (the first of
        them at least, when they do not all fit); a frozen column that gives way is narrowed
        (down to `MIN_ELASTIC`) so that they fit, or widened again when there is room."""
        index = [i for i, c in enumerate(self.columns_spec) if c.key in keys]
        if not index:
            return
        frozen = self.columns_spec[:self.fixed_columns]
        elastic = [c for c in frozen if c.max_width and c.key not in self.sheet_layout.widths]
        if elastic:
            def width(i: int) -> int:
                return self.columns[self.columns_spec[i].key].get_render_width(self)
            need = sum(width(i) for i in index)
            room = self.scrollable_content_region.width - sum(width(i)
                                                              for i in range(len(frozen)))
            c = elastic[0]
            now = self._widths[c.key]
            self.fitted[c.key] = max(MIN_ELASTIC, min(c.max_width, now + room - need))
            if self._fixed_widths([c], self.rows_model)[c.key] != now:
                self.relayout()
                self.call_after_refresh(self._scroll_columns, keys)
                return
        self._scroll_columns(keys)

    def _scroll_columns(self, keys: list[str]) -> None:
        index = [i for i, c in enumerate(self.columns_spec) if c.key in keys]
        if not index:
            return
        first, last = (self._get_column_region(i) for i in (index[0], index[-1]))
        frozen = sum(self.columns[c.key].get_render_width(self)
                     for c in self.columns_spec[:self.fixed_columns])
        width = min(last.right - first.x, max(1, self.scrollable_content_region.width - frozen))
        self.scroll_to_region(Region(first.x, int(self.scroll_y), width, 1),
                              spacing=self._get_fixed_offset(), animate=False, force=True)

    # --- layout: hidden columns and widths ------------------------------------------------
    def set_layout(self, layout: SheetLayout) -> None:
        """Show the sheet with this layout and post it (when it changed)."""
        if layout != self.sheet_layout:
            self.sheet_layout = layout
            self.relayout()
            self.post_message(self.LayoutChanged(self, layout))

    def action_columns(self) -> None:
        from app.tui.screens.dialogs import ColumnsDialog

        def done(hidden: frozenset[str] | None) -> None:
            if hidden is not None:
                self.set_layout(self.sheet_layout.with_hidden(hidden))
        self.app.push_screen(ColumnsDialog(self.all_columns[1:], self.sheet_layout.hidden), done)

    def action_width(self, step: int) -> None:
        c = self.current_column
        if c is None:
            return
        shown = self.columns[c.key].get_render_width(self) - 2 * self.cell_padding
        now = self._widths.get(c.key, shown)
        self.set_layout(self.sheet_layout.with_width(c.key, now + step * WIDTH_STEP))

    def action_sort(self) -> None:
        c = self.current_column
        if c is None:
            return
        reverse = not self.sort_reverse if self.sort_key == c.key else False
        self.sorts = [s for s in self.sorts if s[0] != c.key][-(SORT_DEPTH - 1):] + [(c.key, reverse)]
        self.show(self.all_columns, self.all_rows)

    # --- search and jump ------------------------------------------------------------------
    def find(self, text: str, start: int, step: int = 1) -> bool:
        """Put the cursor on the first row from `start` on (wrapping; backwards for step -1)
        whose key or cells hold `text` (case ignored); whether one does."""
        needle = text.strip().lower()
        n = len(self.rows_model)
        if not needle or not n:
            return False
        for i in range(n):
            r = (start + step * i) % n
            row = self.rows_model[r]
            if needle in row.key.lower() or any(needle in c.text.lower()
                                                for c in row.cells.values()):
                self.move_cursor(row=r, animate=False)
                return True
        return False

    def action_find(self) -> None:
        from app.tui.widgets.search import SearchLine

        self.screen.query_one(SearchLine).open(self, "search")

    def action_goto(self) -> None:
        from app.tui.widgets.search import SearchLine

        self.screen.query_one(SearchLine).open(self, "goto")

    def action_find_next(self, step: int) -> None:
        if not self.search_text:
            self.notify("Nothing to look for: / searches.")
        elif not self.find(self.search_text, self.cursor_row + step, step):
            self.notify(f"No row holds “{self.search_text}”.", severity="warning")

    def goto(self, text: str) -> bool:
        """Put the cursor on the row whose key or id cell is `text` (case ignored), else on the
        first whose key starts with it; whether there is one."""
        want = text.strip().lower()
        if not want:
            return False
        ids = [c.key for c in self.columns_spec if c.frozen and not c.numeric]
        for exact in (True, False):
            for i, r in enumerate(self.rows_model):
                names = [r.key.lower()] + [str(r.cells[k].value).lower() for k in ids]
                if (want in names) if exact else r.key.lower().startswith(want):
                    self.move_cursor(row=i, animate=False)
                    return True
        return False

    # --- copy -----------------------------------------------------------------------------
    def cell_text(self) -> str | None:
        """The text of the cell under the cursor."""
        row, col = self.current_row, self.current_column
        if row is None or col is None:
            return None
        cell = row.cells.get(col.key)
        return "" if cell is None else cell.text

    def row_text(self) -> str | None:
        """The row under the cursor as two tab-separated lines, headers then cells (pastes
        into a spreadsheet as a small table)."""
        row = self.current_row
        if row is None:
            return None
        cells = [row.cells.get(c.key) for c in self.columns_spec]
        return ("\t".join(c.label for c in self.columns_spec) + "\n"
                + "\t".join("" if c is None else c.text for c in cells))

    def shown_text(self) -> str:
        """"N rows", or "first 500 of N rows" when the table holds only the first ones."""
        n = len(self.all_rows)
        return f"first {len(self.rows_model)} of {n}" if n > len(self.rows_model) else f"{n}"

    def on_data_table_cell_highlighted(self, event: DataTable.CellHighlighted) -> None:
        row = self.current_row
        if row is not None and row.key != self._last_row:
            self._last_row = row.key
            self.post_message(self.RowChosen(self, row.key))
