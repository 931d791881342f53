"""The line under a sheet where `/` searches (the cursor follows each key typed) and `:` jumps to
a row by id. Enter keeps the row reached, Esc puts the cursor back where it was."""

from __future__ import annotations

from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import Horizontal
from textual.widgets import Input, Label

from app.tui.widgets.sheet import Sheet

PROMPTS = {"search": "/", "goto": "go to:"}


class SearchLine(Horizontal):
    """Hidden until a sheet opens it; `mode` is "search" or "goto"."""

    DEFAULT_CSS = """
    SearchLine { height: 1; display: none; background: $panel; }
    SearchLine.-open { display: block; }
    SearchLine Label { width: auto; padding: 0 1; text-style: bold; }
    SearchLine Input { border: none; height: 1; padding: 0; width: 1fr; background: $panel; }
    SearchLine Input:focus { border: none; }
    SearchLine.-missing Input { color: $error; }
    """

    BINDINGS = [Binding("escape", "cancel", "Cancel", id="search.cancel")]

    def __init__(self) -> None:
        super().__init__(id="search-line")
        self.sheet: Sheet | None = None
        self.mode = "search"
        self.origin = (0, 0)

    def compose(self) -> ComposeResult:
        yield Label("/", id="search-prompt")
        yield Input(id="search-input", placeholder="text to find (Enter keeps, Esc goes back)")

    @property
    def input(self) -> Input:
        return self.query_one("#search-input", Input)

    def open(self, sheet: Sheet, mode: str) -> None:
        self.sheet, self.mode = sheet, mode
        self.origin = (sheet.cursor_row, sheet.cursor_column)
        self.query_one("#search-prompt", Label).update(PROMPTS[mode])
        self.input.placeholder = ("text to find (Enter keeps, Esc goes back)" if mode == "search"
                                  else "row id, e.g. PDS4 or G9 (Enter jumps)")
        self.input.value = ""
        self.remove_class("-missing")
        self.add_class("-open")
        self.input.focus()

    def close(self) -> None:
        self.remove_class("-open")
        if self.sheet is not None:
            self.sheet.focus()

    def on_input_changed(self, event: Input.Changed) -> None:
        event.stop()
        if self.mode != "search" or self.sheet is None:
            return
        found = self.sheet.find(event.value, self.origin[0]) if event.value.strip() else True
        self.set_class(not found, "-missing")

    def on_input_submitted(self, event: Input.Submitted) -> None:
        event.stop()
        sheet, text = self.sheet, event.value.strip()
        if sheet is None:
            return
        if self.mode == "search":
            if text:
                sheet.search_text = text
        elif text and not sheet.goto(text):
            self.add_class("-missing")
            self.notify(f"No row with the id “{text}”.", severity="warning")
            return
        self.close()

    def action_cancel(self) -> None:
        if self.sheet is not None:
            self.sheet.move_cursor(row=self.origin[0], column=self.origin[1], animate=False)
        self.close()
