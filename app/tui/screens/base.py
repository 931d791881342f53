"""What every study screen shares: it redraws from the session when the study changes, and it
tells the app which catalogue entry and field its cursor is on (for edits).

A new view (e.g. the diagnosis screen over `app.diagnose`) is a `StudyScreen` subclass in its
own module: it reads `self.session`, redraws in `refresh_study`, and gets one binding plus one
`action_*` in `KaplaneApp` that pushes it; adding its class to `help.binding_sources` lists
its keys in the help, and the palette offers them while it is shown."""

from __future__ import annotations

from dataclasses import dataclass

from textual.screen import Screen
from textual.widget import Widget

from app.model.catalog_edit import Section


#: Sheet-and-plot layouts `p` steps through (the sheet above the plot, full width, in "split").
LAYOUTS = ("split", "sheet", "plot")


def cycle_layout(body: Widget) -> str:
    """Sheet and plot → sheet alone → plot alone → both again; the layout now shown."""
    current = next((name for name in LAYOUTS if body.has_class(name)), "split")
    body.remove_class(current)
    shown = LAYOUTS[(LAYOUTS.index(current) + 1) % len(LAYOUTS)]
    body.add_class(shown)
    return shown


@dataclass(frozen=True)
class EditTarget:
    """The catalogue entry (and field, if the cursor is on a catalogue column) under the cursor."""

    section: Section
    index: int
    field: str | None = None


class StudyScreen(Screen):
    """A screen drawn from the app's session; `refresh_study` redraws it from engine results."""

    stale = False

    @property
    def session(self):
        return self.app.session

    def refresh_study(self) -> None:
        """Redraw from the session (override)."""

    def edit_target(self) -> EditTarget | None:
        """The entry under the cursor (override where the screen has a sheet)."""
        return None

    def selected_pair(self) -> tuple[int, int] | None:
        """(pds, transmission) indices of the pair under the cursor, if any."""
        return None

    def current_figure(self):
        """The plot spec on show, for export (None when the screen has no plot)."""
        return None

    def show_axis(self, name: str) -> None:
        """The axis key chose axis `name` (override: bring what shows it into view)."""

    def on_screen_resume(self) -> None:
        if self.stale:
            self.stale = False
            self.refresh_study()
