"""The feasibility sheet: every PDS × transmission pair of the current axis with its K–A
requirement, margins (35)-(42), E4 checks and verdict; filter, search, sort, and the K–A plane
with the pair under the cursor ringed."""

from __future__ import annotations

from dataclasses import replace

from textual.binding import Binding

from app.tui import figures
from app.tui.screens.base import EditTarget
from app.tui.screens.dialogs import InputDialog
from app.tui.screens.sheet_screen import SheetScreen
from app.tui.sheets import (FEASIBILITY_COLUMNS, MARGIN_LEGEND, Row, RowFilter,
                            feasibility_rows, parse_ratio_range, plural, triage_columns,
                            triage_rows)
from app.tui.widgets.plot import PlotView


class FeasibilityScreen(SheetScreen):
    """Pairs of one axis; `pds_id` preselects the PDS filter."""

    BINDINGS = [
        Binding("escape", "back", "Back", id="pairs.back",
                tooltip="Clear the filters; back to the triage sheet when there are none"),
        Binding("f", "toggle_feasible", "Feasible only", id="pairs.feasible",
                tooltip="Show only the feasible pairs, or all"),
        Binding("P", "toggle_pds", "One PDS / all", id="pairs.pds", show=False),
        Binding("b", "ratio_range", "Ratio range", id="pairs.ratio", show=False,
                tooltip="Keep pairs with i_t in a range, e.g. 5-12, >7, <12"),
        Binding("d", "detail", "Detail", id="pairs.detail", show=False),
    ]
    SHEET_ID = "pairs-sheet"
    #: The name the triage sheet installs its one pairs screen under.
    NAME = "pairs"

    def __init__(self, pds_id: str | None = None) -> None:
        super().__init__(RowFilter(pds=pds_id))
        self.chosen_pds = pds_id

    def open_on(self, pds_id: str) -> None:
        """Show the pairs of this PDS, no other filter, when the screen is next shown."""
        self.filter, self.chosen_pds = RowFilter(pds=pds_id), pds_id
        self.stale = self.is_mounted  # a new screen draws itself when it mounts

    def columns(self):
        return FEASIBILITY_COLUMNS

    def all_rows(self):
        s = self.session
        pds = None
        if self.filter.pds is not None:
            ids = [p.id for p in s.catalog.pds]
            pds = ids.index(self.filter.pds) if self.filter.pds in ids else None
        return feasibility_rows(s.table(), s.catalog, pds)

    def filter_columns(self):
        """The pairs' columns and, by PDS, the triage sheet's (e.g. `axis2.worst >= 1.2 and
        ratio <= 12`: pairs whose PDS has a margin of 1.2 on axis 2)."""
        own = {c.key for c in FEASIBILITY_COLUMNS}
        return FEASIBILITY_COLUMNS + [c for c in triage_columns(self.session.axis_names)
                                      if c.key not in own]

    def filter_rows(self, rows):
        """Each pair with its PDS's triage cells beside its own (its own win a shared key)."""
        if self.filter.expression is None:
            return rows
        s = self.session
        triage = triage_rows(s.sizing(), s.ideal)
        return [Row(r.key, {**triage[r.pds].cells, **r.cells}, r.pds, r.transmission, r.feasible)
                for r in rows]

    def status_text(self) -> str:
        return (f"{self.session.axis_name}: {plural(self.sheet.shown_text(), 'pair')} · "
                f"{self.filter.describe() or 'all pairs'} · {MARGIN_LEGEND}")

    def _refresh_plot(self) -> None:
        row = self.sheet.current_row
        self.plot.figure = figures.ka_figure(self.session, row.pds if row else None,
                                             row.transmission if row else None)
        self.plot.highlight = figures.pair_key_of(self.session, row.pds, row.transmission) \
            if row else None

    def on_plot_view_point_selected(self, event: PlotView.PointSelected) -> None:
        row = self.sheet.current_row
        pair = figures.pair_of_key(self.session, row.pds if row else None, event.key)
        if pair is not None:
            s = self.session
            self.sheet.move_to_key(f"{s.catalog.pds[pair[0]].id}/{s.catalog.transmissions[pair[1]].id}")

    def action_back(self) -> None:
        if not self.clear_filters():
            self.app.pop_screen()

    def action_toggle_feasible(self) -> None:
        self.filter = replace(self.filter, feasible_only=not self.filter.feasible_only)
        self.refresh_study()

    def action_toggle_pds(self) -> None:
        row = self.sheet.current_row
        if self.filter.pds is None:
            pds = self.chosen_pds or (row.cells["pds"].value if row else None)
        else:
            pds = None
        self.filter = replace(self.filter, pds=pds)
        self.refresh_study()

    def action_ratio_range(self) -> None:
        def check(text: str) -> str | None:
            try:
                parse_ratio_range(text)
            except ValueError:
                return f"not a ratio range: {text.strip()!r} (try 5-12, >7 or <12)"
            return None

        def done(text: str | None) -> None:
            if text is not None:
                lo, hi = parse_ratio_range(text)
                self.filter = replace(self.filter, ratio_min=lo, ratio_max=hi)
                self.refresh_study()
        self.app.push_screen(InputDialog("Ratio range i_t (e.g. 5-12, >7, <12; empty: all)",
                                         check=check), done)

    def action_detail(self) -> None:
        row = self.sheet.current_row
        if row is not None:
            from app.tui.screens.detail import DetailScreen

            self.app.push_screen(DetailScreen(row.pds, row.transmission))

    def on_data_table_cell_selected(self, event) -> None:
        event.stop()
        self.action_detail()

    def edit_target(self) -> EditTarget | None:
        row, col = self.sheet.current_row, self.sheet.current_column
        if row is None:
            return None
        if col is not None and col.key == "pds":
            return EditTarget("pds", row.pds)
        field = col.field if col and col.section == "transmissions" else None
        return EditTarget("transmissions", row.transmission, field)

    def selected_pair(self) -> tuple[int, int] | None:
        row = self.sheet.current_row
        return (row.pds, row.transmission) if row else None
