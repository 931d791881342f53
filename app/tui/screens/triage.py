"""The first view: one row per PDS of the catalogue (triage sheet) beside the K–A plane of the
current axis. Enter opens the feasibility sheet of the PDS under the cursor."""

from __future__ import annotations

from textual.binding import Binding
from textual.widgets import DataTable

from app.tui import figures
from app.tui.screens.base import EditTarget
from app.tui.screens.sheet_screen import SheetScreen
from app.tui.sheets import MARGIN_LEGEND, plural, triage_columns, triage_rows
from app.tui.widgets.plot import PlotView


class TriageScreen(SheetScreen):
    """Which PDS can serve which axis, and why not."""

    BINDINGS = [
        Binding("enter", "open_pairs", "Pairs", id="triage.pairs",
                tooltip="The feasibility sheet of the PDS under the cursor"),
        Binding("d", "detail", "Detail", id="triage.detail", show=False,
                tooltip="Intervals (paper and exact), quick rejections, why it fails"),
        Binding("escape", "clear_filters", "Clear filters", id="triage.clear", show=False),
    ]
    SHEET_ID = "triage-sheet"

    def columns(self):
        return triage_columns(self.session.axis_names)

    def all_rows(self):
        s = self.session
        every_variant = self.app.every_variant() if len(s.variants) > 1 else None
        return triage_rows(s.sizing(), s.ideal, every_variant)

    def status_text(self) -> str:
        s = self.session
        shown = self.filter.describe()
        return (f"{self.sheet.shown_text()} PDS × {plural(len(s.catalog.transmissions), 'gearbox', 'gearboxes')}"
                f"{' · ' + shown if shown else ''} · {MARGIN_LEGEND}")

    def _refresh_plot(self) -> None:
        row = self.sheet.current_row
        self.plot.figure = figures.ka_figure(self.session, row.pds if row else None)
        self.plot.highlight = figures.pds_key(self.session, row.pds) if row else None

    def on_plot_view_point_selected(self, event: PlotView.PointSelected) -> None:
        pds = figures.pds_of_key(self.session, event.key)
        if pds is not None:
            self.sheet.move_to_key(self.session.catalog.pds[pds].id)

    def on_data_table_cell_selected(self, event: DataTable.CellSelected) -> None:
        event.stop()
        self.action_open_pairs()

    def action_open_pairs(self) -> None:
        """The pairs of the PDS under the cursor: one pairs screen, made once and opened on
        each PDS in turn (no new screen to build and style at every Enter)."""
        row = self.sheet.current_row
        if row is not None:
            from app.tui.screens.feasibility import FeasibilityScreen

            if not self.app.is_screen_installed(FeasibilityScreen.NAME):
                self.app.install_screen(FeasibilityScreen(), FeasibilityScreen.NAME)
            self.app.get_screen(FeasibilityScreen.NAME).open_on(row.key)
            self.app.push_screen(FeasibilityScreen.NAME)

    def action_detail(self) -> None:
        row = self.sheet.current_row
        if row is not None:
            from app.tui.screens.detail import DetailScreen

            self.app.push_screen(DetailScreen(row.pds))

    def action_clear_filters(self) -> None:
        self.clear_filters()

    def edit_target(self) -> EditTarget | None:
        row, col = self.sheet.current_row, self.sheet.current_column
        if row is None:
            return None
        return EditTarget("pds", row.pds, col.field if col and col.section == "pds" else None)

    def selected_pair(self) -> tuple[int, int] | None:
        """The PDS under the cursor with the engine's pick of its transmission on this axis."""
        row = self.sheet.current_row
        if row is None:
            return None
        from app.plots.choice import pick_pair

        s = self.session
        pick = pick_pair(s.sizing(), s.axis_sizing(), s.catalog.pds[row.pds].id)
        return pick.p, pick.t
