"""The file picker: a tree rooted at cycles/, catalogs/ or the working directory (`r` switches),
or a typed path; it returns the chosen path, and the caller loads it."""

from __future__ import annotations

from pathlib import Path
from typing import Iterable

from rich.text import Text
from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import Vertical
from textual.widgets import DirectoryTree, Input, Label

SUFFIXES = (".yaml", ".yml", ".csv")

from app.tui.screens.modal import Modal


class DataTree(DirectoryTree):
    """Folders and data files only; j/k move like the arrows."""

    BINDINGS = [Binding("j", "cursor_down", "Down", show=False, id="files.down"),
                Binding("k", "cursor_up", "Up", show=False, id="files.up")]

    def filter_paths(self, paths: Iterable[Path]) -> Iterable[Path]:
        return [p for p in paths if not p.name.startswith(".")
                and (p.is_dir() or p.suffix.lower() in SUFFIXES)]


class FilePicker(Modal[Path | None]):
    """Pick a cycle or catalogue file; `roots` are (label, folder) pairs, the first shown first."""

    BINDINGS = [
        Binding("escape", "cancel", "Cancel", id="files.cancel"),
        Binding("r", "next_root", "Switch folder", id="files.root",
                tooltip="cycles/ → catalogs/ → working directory"),
        Binding("slash", "focus_path", "Type a path", id="files.type"),
    ]

    def __init__(self, heading: str, roots: list[tuple[str, Path]]) -> None:
        super().__init__()
        self.heading = heading
        self.roots = [(label, path) for label, path in roots if path.is_dir()] or [("here", Path.cwd())]
        self.root_index = 0

    def compose(self) -> ComposeResult:
        label, path = self.roots[0]
        with Vertical(classes="dialog picker"):
            yield Label(self.heading, classes="dialog-title")
            yield Input(placeholder="type a path and press Enter (/ to focus)", id="picker-path")
            yield Label(self._root_text(), id="picker-root", classes="dialog-hint")
            yield DataTree(path, id="picker-tree")
            yield Label("Enter opens · r switches folder · Esc cancels", classes="dialog-hint")

    def on_mount(self) -> None:
        self.query_one(DataTree).focus()

    def _root_text(self) -> Text:
        """The folders, the current one in brackets (plain text: a label is never markup)."""
        return Text("folder: " + " · ".join(f"[{label}]" if i == self.root_index else label
                                            for i, (label, _) in enumerate(self.roots)))

    def action_next_root(self) -> None:
        self.root_index = (self.root_index + 1) % len(self.roots)
        tree = self.query_one(DataTree)
        tree.path = self.roots[self.root_index][1]
        self.query_one("#picker-root", Label).update(self._root_text())

    def action_focus_path(self) -> None:
        self.query_one(Input).focus()

    def on_directory_tree_file_selected(self, event: DirectoryTree.FileSelected) -> None:
        self.dismiss(Path(event.path))

    def on_input_submitted(self, event: Input.Submitted) -> None:
        text = event.value.strip()
        if text:
            self.dismiss(Path(text).expanduser())

    def action_cancel(self) -> None:
        self.dismiss(None)
