"""`?`: the keys of the screen on show first, then every other screen's and widget's, generated
from their bindings so the list cannot fall behind the code; the help text after them.

A full screen (a modal one would repaint the sheet and plot dimmed behind it) with the text in a
`RichLog`, which renders it once and then draws only the lines in view: Textual's Markdown
widget took a second to lay out the tables. The text is built once per screen kind."""

from __future__ import annotations

from functools import cache
from importlib.resources import files

from rich.console import Group
from rich.markdown import Markdown
from rich.measure import Measurement
from rich.table import Table
from rich.text import Text
from textual.app import ComposeResult
from textual.binding import Binding
from textual.screen import Screen
from textual.widgets import RichLog

#: Keys that are not bindings of ours (Textual's own, and the plot's arrows).
ALSO = (("Ctrl+P", "command palette: every action by name"),
        ("Tab Shift+Tab", "move focus (sheet ↔ plot)"),
        ("arrows hjkl", "move the cursor / pan the plot"))
KEY_NAMES = {"question_mark": "?", "slash": "/", "plus": "+", "equals_sign": "=", "minus": "-",
             "left_square_bracket": "[", "right_square_bracket": "]", "escape": "Esc",
             "enter": "Enter", "delete": "Del", "colon": ":", "ctrl+s": "Ctrl+S",
             "ctrl+r": "Ctrl+R", "left": "←", "right": "→", "up": "↑", "down": "↓",
             "less_than_sign": "<", "greater_than_sign": ">", "pageup": "PgUp",
             "pagedown": "PgDn"}


def binding_sources() -> list[tuple[str, type]]:
    """(heading, class) of everything that declares keys, in the order the help lists them."""
    from app.tui.app import KaplaneApp
    from app.tui.screens.detail import DetailScreen
    from app.tui.screens.diagnose import DiagnoseScreen
    from app.tui.screens.feasibility import FeasibilityScreen
    from app.tui.screens.files import FilePicker
    from app.tui.screens.palette import PaletteScreen
    from app.tui.screens.figure_view import FigureScreen
    from app.tui.screens.sheet_screen import SheetScreen
    from app.tui.screens.triage import TriageScreen
    from app.tui.widgets.plot import PlotView
    from app.tui.widgets.sheet import Sheet

    return [("Everywhere", KaplaneApp), ("Triage sheet", TriageScreen),
            ("Feasibility sheet", FeasibilityScreen), ("Any sheet", Sheet),
            ("Triage and feasibility sheets", SheetScreen),
            ("Plot (when focused)", PlotView), ("PDS detail", DetailScreen),
            ("Time and variants views", FigureScreen), ("Model vs measurement", DiagnoseScreen),
            ("File picker", FilePicker), ("Command palette", PaletteScreen)]


def key_text(binding: Binding) -> str:
    if binding.key_display:
        return binding.key_display
    return " ".join(KEY_NAMES.get(k.strip(), k.strip()) for k in binding.key.split(","))


def listed(bindings) -> list[Binding]:
    """The bindings the help names: all but those a binding of the same action stands for by
    its key display (`1…9` for the nine axis keys), so the axis keys take one line, not nine."""
    out, grouped = [], set()
    for b in bindings:
        b = b if isinstance(b, Binding) else Binding(*b)
        name = b.action.split("(")[0]
        if name in grouped:
            continue
        if b.key_display:
            grouped.add(name)
        out.append(b)
    return out


def ordered_sources(current: type | None) -> list[tuple[str, type]]:
    """The sources with those that apply to the `current` screen (its class, its bases and the
    widgets it holds) first, then the app's, then the rest."""
    sources = binding_sources()
    mine = [s for s in sources if current is not None and isinstance(s[1], type)
            and issubclass(current, s[1]) and s[0] != "Everywhere"]
    if any(s[0] == "Triage and feasibility sheets" for s in mine):
        mine += [s for s in sources if s[0] in ("Any sheet", "Plot (when focused)")]
    first = mine + [s for s in sources if s[0] == "Everywhere"]
    return first + [s for s in sources if s not in first]


def key_rows(current: type | None = None) -> list[tuple[str, list[tuple[str, str]]]]:
    """(heading, [(keys, what)]) of every binding grouped by where it applies, the current
    screen's groups first."""
    out = []
    for heading, cls in ordered_sources(current):
        rows = []
        for b in listed(cls.BINDINGS):
            text = b.tooltip or b.description
            if b.description and text != b.description:
                text = f"{b.description}: {text}"
            rows.append((key_text(b), text))
        out.append((heading, rows))
    return out + [("Also", list(ALSO))]


def keys_text(current: type | None = None) -> Text:
    """The key tables as plain text (headings, then a line per key)."""
    return Text("\n".join(f"{heading}\n" + "\n".join(f"  {k:<14} {t}" for k, t in rows)
                          for heading, rows in key_rows(current)))


class FullWidth:
    """A renderable that measures as wide as it is given, without measuring what it holds: the
    help's tables and Markdown fill the width anyway, and measuring them (the `RichLog` does, to
    size what it writes) took a third of the help's first opening."""

    def __init__(self, renderable) -> None:
        self.renderable = renderable

    def __rich_console__(self, console, options):
        yield self.renderable

    def __rich_measure__(self, console, options) -> Measurement:
        return Measurement(options.max_width, options.max_width)


@cache
def help_renderable(current: type | None) -> FullWidth:
    """The key tables (a text column that wraps beside the keys), then the help text; built
    once per screen kind."""
    parts = []
    for heading, rows in key_rows(current):
        parts.append(Text(heading, style="bold underline"))
        table = Table(box=None, show_header=False, padding=(0, 1), pad_edge=True)
        table.add_column(style="bold", no_wrap=True, min_width=14)
        table.add_column(ratio=1)
        for keys, text in rows:
            table.add_row(keys, text)
        parts += [table, Text("")]
    prose = files("app.tui").joinpath("help.md").read_text(encoding="utf-8")
    return FullWidth(Group(*parts, Markdown(prose)))


class HelpScreen(Screen[None]):
    """The keys and the help text; Esc, q or ? closes it."""

    BINDINGS = [Binding("escape,q,question_mark", "dismiss", "Close", id="help.close"),
                Binding("j", "scroll(1)", "Down", show=False, id="help.down"),
                Binding("k", "scroll(-1)", "Up", show=False, id="help.up")]

    def __init__(self, current: type | None = None) -> None:
        super().__init__()
        self.current = current

    def compose(self) -> ComposeResult:
        from app.tui.widgets.footer import KeysFooter
        from app.tui.widgets.titlebar import TitleBar

        yield TitleBar()
        yield RichLog(id="help-scroll", wrap=True, auto_scroll=False)
        yield KeysFooter()

    def on_mount(self) -> None:
        log = self.query_one("#help-scroll", RichLog)
        log.write(help_renderable(self.current), scroll_end=False)
        log.focus()

    def action_scroll(self, step: int) -> None:
        scroll = self.query_one("#help-scroll")
        scroll.scroll_relative(y=3 * step, animate=False)

    def action_dismiss(self) -> None:
        self.dismiss(None)
