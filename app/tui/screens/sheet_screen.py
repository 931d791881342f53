"""What the two sheet screens (triage, pairs) share: a sheet above the K–A plane, the search line,
a filter expression (`F`) that Esc clears, a status line that names the pane with the keys, and
`p` putting the keys back on the sheet whenever the sheet is shown."""

from __future__ import annotations

from dataclasses import replace

from rich.text import Text
from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import Container
from textual.widgets import Static

from app.tui.screens.base import StudyScreen, cycle_layout
from app.tui.sheet_layout import SheetLayout
from app.tui.sheets import Column, Row, RowFilter
from app.tui.widgets.footer import KeysFooter
from app.tui.widgets.plot import PlotView
from app.tui.widgets.search import SearchLine
from app.tui.widgets.sheet import Sheet
from app.tui.widgets.titlebar import TitleBar

FILTER_HELP = "e.g. axis2.worst >= 1.2 and ratio <= 12, pds == PDS4, verdict ~ T2max, not feasible"


class SheetScreen(StudyScreen):
    """A sheet of rows beside the K–A plane; subclasses give the columns, rows and status."""

    BINDINGS = [
        Binding("F", "filter", "Filter", id="sheet.filter", show=False,
                tooltip=f"Keep the rows a filter expression accepts ({FILTER_HELP})"),
    ]
    SHEET_ID = "sheet"

    def __init__(self, row_filter: RowFilter | None = None) -> None:
        super().__init__()
        self.filter = row_filter or RowFilter()
        self._status = ""
        self._plotted: str | None = None

    def compose(self) -> ComposeResult:
        yield TitleBar()
        yield Static(id="status", classes="status", markup=False)
        with Container(id="body", classes="split"):
            yield Sheet(id=self.SHEET_ID)
            yield PlotView(id="ka-plot")
        yield SearchLine()
        yield KeysFooter()

    def on_mount(self) -> None:
        self.refresh_study()
        self.sheet.focus()

    @property
    def sheet(self) -> Sheet:
        return self.query_one(f"#{self.SHEET_ID}", Sheet)

    @property
    def plot(self) -> PlotView:
        return self.query_one("#ka-plot", PlotView)

    # --- what a subclass gives ------------------------------------------------------------
    def columns(self) -> list[Column]:
        raise NotImplementedError

    def all_rows(self) -> list[Row]:
        """Every row, before the filter."""
        raise NotImplementedError

    def status_text(self) -> str:
        raise NotImplementedError

    def filter_columns(self) -> list[Column]:
        """The columns a filter expression may name (the sheet's own, unless overridden)."""
        return self.columns()

    def filter_rows(self, rows: list[Row]) -> list[Row]:
        """The rows the filter sees, one per row (the rows themselves, unless overridden)."""
        return rows

    # --- drawing --------------------------------------------------------------------------
    @property
    def layout_name(self) -> str:
        """The sheet's name in the study file's layouts: "triage", "pairs"."""
        return self.SHEET_ID.removesuffix("-sheet")

    def refresh_study(self) -> None:
        self.sheet.sheet_layout = self.session.layouts.get(self.layout_name, SheetLayout())
        rows = self.all_rows()
        self.sheet.show(self.columns(), [r for r, seen in zip(rows, self.filter_rows(rows))
                                         if self.filter.keep(seen)])
        self.set_status(self.status_text())
        self._plot_row()

    def _plot_row(self) -> None:
        """The K–A plane for the row under the cursor, and which row that was."""
        row = self.sheet.current_row
        self._plotted = row.key if row else None
        self._refresh_plot()

    def _refresh_plot(self) -> None:
        """Draw the K–A plane for the row under the cursor (override)."""

    def set_status(self, text: str) -> None:
        self._status = text
        self._show_status()

    def _show_status(self) -> None:
        """The status line, led by the pane that has the keys."""
        pane = "plot" if self.plot.has_focus else "sheet"
        line = Text()
        line.append(f"[{pane}]", style="bold reverse")
        line.append(" " + self._status)
        self.query_one("#status", Static).update(line)

    def on_descendant_focus(self) -> None:
        if self._status:
            self._show_status()

    def on_sheet_layout_changed(self, event: Sheet.LayoutChanged) -> None:
        """Keep the new layout in the session and the study file (a failure to write is told,
        the layout stays for the session)."""
        from app.model.errors import KaplaneError

        try:
            path = self.session.set_layout(self.layout_name, event.layout)
        except (KaplaneError, OSError) as exc:
            self.notify(f"Columns not saved: {exc}", severity="warning", timeout=6)
            return
        self.notify(f"Columns saved in {path.name}", timeout=2)

    def on_sheet_row_chosen(self, event: Sheet.RowChosen) -> None:
        if event.key != self._plotted:  # the first row's arrival after a redraw draws nothing new
            self._plot_row()

    def cycle_layout(self) -> None:
        """Sheet and plot → sheet → plot → both; the keys go to the sheet whenever it shows."""
        layout = cycle_layout(self.query_one("#body", Container))
        (self.plot if layout == "plot" else self.sheet).focus()

    def show_axis(self, name: str) -> None:
        """The axis key was pressed: its columns come into view."""
        self.sheet.reveal([c.key for c in self.columns() if c.key.startswith(f"{name}.")])

    def current_figure(self):
        return self.plot.figure

    # --- filters --------------------------------------------------------------------------
    def action_filter(self) -> None:
        from app.tui.filter_expr import FilterError, parse_filter
        from app.tui.screens.dialogs import InputDialog

        def check(text: str) -> str | None:
            try:
                parse_filter(text, self.filter_columns())
            except FilterError as exc:
                return str(exc)
            return None

        def done(text: str | None) -> None:
            if text is not None:
                self.filter = replace(self.filter,
                                      expression=parse_filter(text, self.filter_columns()))
                self.refresh_study()
        current = self.filter.expression.text if self.filter.expression else ""
        self.app.push_screen(InputDialog(f"Filter the rows ({FILTER_HELP}; empty: none)",
                                         current, check=check), done)

    def clear_filters(self) -> bool:
        """Drop every filter but the sheet's PDS; whether there was one."""
        cleared = self.filter.cleared()
        if cleared == self.filter:
            return False
        self.filter = cleared
        self.refresh_study()
        self.notify("Filters cleared.")
        return True
