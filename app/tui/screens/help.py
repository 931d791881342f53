"""`?`: the keys of the screen on show first, then every other screen's and widget's, generated
from their bindings so the list cannot fall behind the code; the help text after them.

A full screen (a modal one would repaint the sheet and plot dimmed behind it) with the text in
`HelpText`, which draws the lines of the text rendered once per width (Textual's Markdown widget
took a second to lay out the tables; Rich's rendering of them, ~130 ms, is done by the app's
warm-up for the terminal's width, so the first `?` only draws)."""

from __future__ import annotations

from functools import cache
from importlib.resources import files

from rich.console import Console, Group
from rich.markdown import Markdown
from rich.segment import Segment
from rich.table import Table
from rich.text import Text
from textual.app import ComposeResult
from textual.binding import Binding
from textual.geometry import Size
from textual.screen import Screen
from textual.scroll_view import ScrollView
from textual.strip import Strip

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


@cache
def help_renderable(current: type | None) -> Group:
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
    return Group(*parts, Markdown(prose))


@cache
def help_lines(current: type | None, width: int, console: Console) -> tuple[Strip, ...]:
    """The help of `current` rendered `width` cells wide, a strip per line (may run in a
    thread: the app's warm-up renders the first sheets' help for the terminal's width)."""
    segments = console.render(help_renderable(current), console.options.update_width(width))
    return tuple(Strip.from_lines(list(Segment.split_lines(segments))))


class HelpText(ScrollView, can_focus=True):
    """The help's lines at the width the widget has (wrapped again when it changes), drawn a
    line at a time; `GUTTER` cells of the width go to its padding and scroll bar."""

    GUTTER = 4  # `padding: 0 1` in app.tcss and the vertical scroll bar of 2, always shown
    DEFAULT_CSS = "HelpText { overflow-y: scroll; overflow-x: hidden; }"

    def __init__(self, current: type | None, **kwargs) -> None:
        super().__init__(**kwargs)
        self.current = current
        self.lines: tuple[Strip, ...] = ()

    def on_resize(self) -> None:
        width = self.scrollable_content_region.width
        if width > 0:
            self.lines = help_lines(self.current, width, self.app.console)
            self.virtual_size = Size(width, len(self.lines))
            self.refresh()

    def render_line(self, y: int) -> Strip:
        index, width = self.scroll_offset.y + y, self.scrollable_content_region.width
        if index >= len(self.lines):
            return Strip.blank(width, self.rich_style)
        return self.lines[index].crop_extend(0, width, self.rich_style).apply_style(self.rich_style)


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
        yield HelpText(self.current, id="help-scroll")
        yield KeysFooter()

    def on_mount(self) -> None:
        self.query_one(HelpText).focus()

    def action_scroll(self, step: int) -> None:
        scroll = self.query_one("#help-scroll")
        scroll.scroll_relative(y=3 * step, animate=False)

    def action_dismiss(self) -> None:
        self.dismiss(None)
