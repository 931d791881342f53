"""The command palette (Ctrl+P): every key-bound action of ours active on the screen, by its name
(the app's first, then the screen's, then the focused widget's: it opens on "Edit", not on
"Cursor up"), the few actions that have no key (open a specific kind of file, save as, add a cycle
variant) and Textual's system commands (theme, screenshot), fuzzy-matched as one types.

Our own screen rather than Textual's CommandPalette: that one gathers its hits in a worker and
draws the list in two or three passes (~120-170 ms on the paper catalogue, over the 100 ms every
key is held to); this one draws its list once, from the commands it is given."""

from __future__ import annotations

from dataclasses import dataclass
from functools import partial
from typing import Callable

from textual import events
from textual.app import App, ComposeResult
from textual.binding import Binding
from textual.containers import Vertical
from textual.content import Content
from textual.fuzzy import Matcher
from textual.screen import Screen
from textual.widget import Widget
from textual.widgets import Input

from app.tui.screens.modal import Modal

#: Actions without a key: (title, help, app action).
EXTRA_COMMANDS = (
    ("Open cycle…", "Load a load cycle (CSV or YAML manifest)", "open_file('cycle')"),
    ("Open catalogue…", "Load a catalogue of PDS and transmissions", "open_file('catalog')"),
    ("Add cycle variant…", "Add a cycle to the study (e.g. another payload)", "open_file('variant')"),
    ("Save catalogue as…", "Write the edited catalogue to another file", "save_as"),
    ("Diagnose a measured trace…", "Model vs measurement: a drive trace (CSV) against the pair's "
     "τ_m(t), the missing effects, the margins with them", "measured"),
)


@dataclass(frozen=True)
class Command:
    """One line of the palette: what it is called, what it does, and what runs it."""

    title: str
    help: str
    run: Callable[[], object]


def palette_commands(app: App, screen: Screen) -> list[Command]:
    """The commands offered over `screen`, in the order the palette lists them before a search
    (the axis keys only for the axes the study's cycle has)."""
    seen: set[tuple[str, str]] = set()
    out = []
    rank = {app: 0, screen: 1}
    session = getattr(app, "session", None)
    missing = {f"axis({i})" for i in range(len(session.axis_names) if session else 9, 9)}
    ours = [a for a in screen.active_bindings.values() if a.binding.id is not None]
    for active in sorted(ours, key=lambda a: rank.get(a.node, 2)):
        b = active.binding
        if not b.description or (b.action, b.description) in seen or b.action in missing:
            continue
        seen.add((b.action, b.description))
        out.append(Command(b.description,
                           f"{b.tooltip or b.description} — key {app.get_key_display(b)}",
                           partial(app.run_action, b.action, active.node)))
    for title, help_text, action in EXTRA_COMMANDS:
        out.append(Command(title, help_text, partial(app.run_action, action, app)))
    titles = {c.title for c in out}
    out += [Command(c.title, c.help, c.callback) for c in app.get_system_commands(screen)
            if c.title not in titles and c.title != "Keys"]  # our help is `?`
    return out


class HitList(Widget):
    """The commands that match, two lines each (title with the matched letters marked, then
    what it does), the highlighted one in the cursor's colours; scrolls to keep it in view."""

    DEFAULT_CSS = """
    HitList { height: auto; padding: 0 1; }
    HitList > .hitlist--cursor { background: $block-cursor-background;
                                 color: $block-cursor-foreground; text-style: bold; }
    HitList > .hitlist--match { text-style: bold underline; }
    HitList > .hitlist--help { color: $text-muted; }
    """
    COMPONENT_CLASSES = {"hitlist--cursor", "hitlist--match", "hitlist--help"}

    def __init__(self, **kwargs) -> None:
        super().__init__(**kwargs)
        self.hits: list[tuple[Content, Command]] = []
        self.cursor = self.top = 0
        self.rows = 8

    def show(self, hits: list[tuple[Content, Command]]) -> None:
        self.hits, self.cursor, self.top = hits, 0, 0
        self.refresh(layout=True)

    def move(self, by: int) -> None:
        """The highlight `by` rows down (up when negative), clamped to the list."""
        if self.hits:
            self.cursor = max(0, min(len(self.hits) - 1, self.cursor + by))
            self.top = min(max(self.top, self.cursor - self.rows + 1), self.cursor)
            self.refresh()

    def fit(self, rows: int) -> None:
        """Show `rows` commands at most, the highlighted one still in view."""
        self.rows = rows
        self.move(0)
        self.refresh(layout=True)

    @property
    def chosen(self) -> Command | None:
        return self.hits[self.cursor][1] if self.hits else None

    def get_content_height(self, container, viewport, width: int) -> int:
        return 2 * max(1, min(self.rows, len(self.hits)))

    def render(self) -> Content:
        width = max(1, self.content_size.width)
        if not self.hits:
            return Content("No matching command").stylize("italic")
        lines = []
        cursor = self.get_visual_style("hitlist--cursor")
        help_style = self.get_visual_style("hitlist--help", partial=True)
        for i in range(self.top, min(len(self.hits), self.top + self.rows)):
            title, command = (line.truncate(width, ellipsis=True, pad=True)
                              for line in (self.hits[i][0], Content("  " + self.hits[i][1].help)))
            lines += ([title.stylize(cursor), command.stylize(cursor)] if i == self.cursor
                      else [title, command.stylize(help_style)])
        return Content("\n").join(lines)

    def on_click(self, event: events.Click) -> None:
        if self.hits and event.y >= 0:
            self.cursor = min(len(self.hits) - 1, self.top + event.y // 2)
            self.screen.run_chosen()


class PaletteScreen(Modal[None]):
    """Type to narrow the commands, ↑/↓ (PgUp/PgDn) to pick, Enter or a click runs one, Esc
    closes."""

    BINDINGS = [Binding("escape", "close", "Close", id="palette.close"),
                Binding("down", "move(1)", "Next command", id="palette.down"),
                Binding("up", "move(-1)", "Previous command", id="palette.up"),
                Binding("pagedown", "page(1)", "Page down", id="palette.pagedown"),
                Binding("pageup", "page(-1)", "Page up", id="palette.pageup")]

    def __init__(self, commands: list[Command]) -> None:
        super().__init__(id="palette")
        self.commands = commands

    def compose(self) -> ComposeResult:
        with Vertical():
            yield Input(placeholder="Search for commands…", id="palette-input")
            yield HitList(id="palette-hits")

    @property
    def hit_list(self) -> HitList:
        return self.query_one(HitList)

    def on_mount(self) -> None:
        self.fit_rows()
        self.hit_list.show([(Content(c.title), c) for c in self.commands])

    def on_resize(self) -> None:
        self.fit_rows()

    def fit_rows(self) -> None:
        """As many two-line rows as fit under the margin, the input and its border."""
        self.hit_list.fit(max(1, (self.size.height - 3 - 3 - 1) // 2))

    def on_input_changed(self, event: Input.Changed) -> None:
        query = event.value.strip()
        if not query:
            self.hit_list.show([(Content(c.title), c) for c in self.commands])
            return
        matcher = Matcher(query, match_style=self.hit_list.get_visual_style("hitlist--match", partial=True))
        scored = [(matcher.match(c.title), c) for c in self.commands]
        ranked = sorted((s for s in scored if s[0] > 0), key=lambda s: -s[0])  # stable
        self.hit_list.show([(matcher.highlight(c.title), c) for _, c in ranked])

    def on_input_submitted(self, event: Input.Submitted) -> None:
        event.stop()
        self.run_chosen()

    def run_chosen(self) -> None:
        """Close the palette, then run the highlighted command (on the screen it was opened on)."""
        chosen = self.hit_list.chosen
        if chosen is not None:
            self.dismiss()
            self.app.call_later(chosen.run)

    def action_move(self, by: int) -> None:
        self.hit_list.move(by)

    def action_page(self, by: int) -> None:
        self.hit_list.move(by * self.hit_list.rows)

    def action_close(self) -> None:
        self.dismiss()
