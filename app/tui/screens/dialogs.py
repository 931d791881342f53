"""Small modal dialogs: an error (the loader's own message), a yes/no question, a line of input."""

from __future__ import annotations

from typing import Callable

from textual import events
from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import Horizontal, Vertical
from textual.widgets import Button, Input, Label, Static

from app.tui.screens.modal import Modal


class ErrorDialog(Modal[None]):
    """Shows what went wrong (e.g. `file: pds[3].J_m: expected ..., found ...`); the app keeps
    its previous state."""

    BINDINGS = [Binding("escape,enter,q", "dismiss", "Close", id="dialog.close")]

    def __init__(self, heading: str, message: str) -> None:
        super().__init__()
        self.heading, self.message = heading, message

    def compose(self) -> ComposeResult:
        with Vertical(classes="dialog error"):
            yield Label(f"✗ {self.heading}", classes="dialog-title")
            yield Static(self.message, classes="dialog-body", markup=False)
            yield Label("The previous state is kept. Enter or Esc closes.", classes="dialog-hint")

    def action_dismiss(self) -> None:
        self.dismiss(None)


class ConfirmDialog(Modal[bool]):
    """A yes/no question: `y` / `n` (or Esc) answer it."""

    BINDINGS = [Binding("y", "answer(True)", "Yes", id="dialog.yes"),
                Binding("n,escape", "answer(False)", "No", id="dialog.no")]

    def __init__(self, question: str, yes: str = "Yes", no: str = "No") -> None:
        super().__init__()
        self.question, self.yes, self.no = question, yes, no

    def compose(self) -> ComposeResult:
        with Vertical(classes="dialog"):
            yield Static(self.question, classes="dialog-body", markup=False)
            with Horizontal(classes="dialog-buttons"):
                yield Button(f"{self.yes} (y)", id="yes", variant="primary")
                yield Button(f"{self.no} (n)", id="no")

    def on_button_pressed(self, event: Button.Pressed) -> None:
        self.dismiss(event.button.id == "yes")

    def action_answer(self, value: bool) -> None:
        self.dismiss(value)


class ChoiceDialog(Modal[str | None]):
    """A question with a few answers, each a button with its key (Esc: the last answer); the
    buttons go under each other when the dialog is too narrow for them side by side."""

    DEFAULT_CSS = """
    ChoiceDialog .dialog-buttons.-stacked { layout: vertical; }
    ChoiceDialog .dialog-buttons.-stacked Button { width: 100%; margin: 0; }
    """

    def __init__(self, question: str, choices: tuple[tuple[str, str, str], ...]) -> None:
        """`choices`: (answer, key, button label), the first the default button."""
        super().__init__()
        self.question, self.choices = question, choices

    def compose(self) -> ComposeResult:
        with Vertical(classes="dialog"):
            yield Static(self.question, classes="dialog-body", markup=False)
            with Horizontal(classes="dialog-buttons"):
                for i, (answer, key, label) in enumerate(self.choices):
                    yield Button(f"{label} ({key})", id=f"choice-{answer}",
                                 variant="primary" if i == 0 else "default")

    def on_resize(self) -> None:
        buttons = self.query_one(".dialog-buttons", Horizontal)
        # a button is its label, its padding and tall border (4), and a margin of 2 before it
        wanted = sum(max(len(label) + len(key) + 3 + 4, 16) + 2 for _, key, label in self.choices)
        buttons.set_class(wanted > self.query_one(".dialog", Vertical).content_size.width,
                          "-stacked")

    def on_button_pressed(self, event: Button.Pressed) -> None:
        self.dismiss(event.button.id.removeprefix("choice-"))

    def on_key(self, event: events.Key) -> None:
        keys = {key: answer for answer, key, _ in self.choices} | {"escape": self.choices[-1][0]}
        if event.key in keys:
            event.stop()
            self.dismiss(keys[event.key])


class InputDialog(Modal[str | None]):
    """One line of text; Enter accepts, Esc cancels (None). With `check`, a text it finds fault
    with (its message) stays in the dialog with the message under it, never dropped."""

    BINDINGS = [Binding("escape", "cancel", "Cancel", id="dialog.cancel")]

    def __init__(self, prompt: str, value: str = "", placeholder: str = "",
                 check: Callable[[str], str | None] | None = None) -> None:
        super().__init__()
        self.prompt, self.value, self.placeholder, self.check = prompt, value, placeholder, check

    def compose(self) -> ComposeResult:
        with Vertical(classes="dialog"):
            yield Static(self.prompt, classes="dialog-title", markup=False)
            yield Input(self.value, placeholder=self.placeholder, id="dialog-input")
            yield Static("", id="dialog-error", classes="dialog-error", markup=False)
            yield Label("Enter accepts · Esc cancels", classes="dialog-hint")

    @property
    def error(self) -> str:
        return str(self.query_one("#dialog-error", Static).render())

    def on_input_submitted(self, event: Input.Submitted) -> None:
        fault = self.check(event.value) if self.check else None
        if fault:
            error = self.query_one("#dialog-error", Static)
            error.update(f"✗ {fault}")
            error.add_class("-shown")
            return
        self.dismiss(event.value)

    def action_cancel(self) -> None:
        self.dismiss(None)


class ColumnsDialog(Modal[frozenset[str] | None]):
    """Which columns a sheet shows: Space ticks or unticks the one under the cursor, Enter
    applies (the keys of the unticked ones), Esc cancels (None)."""

    BINDINGS = [Binding("enter", "apply", "Apply", id="dialog.apply", priority=True),
                Binding("escape", "cancel", "Cancel", id="dialog.cancel")]
    DEFAULT_CSS = "ColumnsDialog #columns-list { height: 1fr; }"

    def __init__(self, columns, hidden: frozenset[str]) -> None:
        """`columns`: the sheet's `Column`s that may be hidden."""
        super().__init__()
        self.columns, self.hidden = columns, hidden

    def compose(self) -> ComposeResult:
        from textual.widgets import SelectionList

        with Vertical(classes="dialog picker"):
            yield Label("Columns shown (remembered in the study)", classes="dialog-title")
            yield SelectionList[str](*((c.label, c.key, c.key not in self.hidden)
                                       for c in self.columns), id="columns-list")
            yield Static("Space shows or hides · Enter applies · Esc cancels",
                         classes="dialog-hint")  # wraps in a narrow terminal

    def action_apply(self) -> None:
        from textual.widgets import SelectionList

        shown = set(self.query_one("#columns-list", SelectionList).selected)
        self.dismiss(frozenset(c.key for c in self.columns if c.key not in shown))

    def action_cancel(self) -> None:
        self.dismiss(None)
