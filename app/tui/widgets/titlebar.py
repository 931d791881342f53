"""The title line of every screen: "kaplane — what is loaded".

Textual's `Header` updates itself from an asynchronous watcher that looks up its child widget;
when the title changes while a screen is being replaced (the start screen, as the study
arrives), that lookup fails on the half-removed header and takes the app down. This line is
one widget, updated in place by a synchronous watcher, so it cannot. Too long a line loses its
middle ("kaplane — delta-pay…ower-flow"): both ends say something.
"""

from __future__ import annotations

from rich.text import Text
from textual.widgets import Static

from app.tui.elide import elide_middle


class TitleBar(Static):
    """One line docked at the top: the app's title and sub-title."""

    DEFAULT_CSS = """
    TitleBar {
        dock: top;
        width: 100%;
        height: 1;
        background: $panel;
        color: $foreground;
        text-align: center;
        text-style: bold;
    }
    """

    def __init__(self) -> None:
        super().__init__(markup=False)  # file names may hold brackets

    def on_mount(self) -> None:
        self.watch(self.app, "title", self._show)
        self.watch(self.app, "sub_title", self._show)

    def _show(self) -> None:
        self.refresh()

    def render(self) -> Text:
        app = self.app
        line = f"{app.title} — {app.sub_title}" if app.sub_title else app.title
        return Text(elide_middle(line, self.size.width), no_wrap=True)
