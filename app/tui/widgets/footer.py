"""The key line at the bottom of every screen: the screen's shown keys, `? Help`, `q Quit` and the
palette key always among them; when the line is too narrow the other keys drop from the right,
whole, so no key stands without its label."""

from __future__ import annotations

from rich.text import Text
from textual import events
from textual.widget import Widget

#: Actions the line never drops (with the palette key, which closes the line).
ALWAYS = ("help", "quit_study")
PALETTE = "command_palette"


class KeysFooter(Widget):
    """One line docked at the bottom; a click on a key runs its action."""

    DEFAULT_CSS = """
    KeysFooter {
        dock: bottom;
        height: 1;
        background: $footer-background;
        color: $footer-foreground;
    }
    """

    def __init__(self) -> None:
        super().__init__()
        self._spans: list[tuple[int, int, str, object]] = []

    def on_mount(self) -> None:
        self.screen.bindings_updated_signal.subscribe(self, self._bindings_changed)

    def on_unmount(self) -> None:
        self.screen.bindings_updated_signal.unsubscribe(self)

    def _bindings_changed(self, _screen) -> None:
        self.refresh()

    def entries(self) -> list[tuple[str, str, str, bool, object]]:
        """(key shown, label, action, always kept, node) of the keys to show, one per action."""
        seen, out, palette = set(), [], None
        for active in self.screen.active_bindings.values():
            b = active.binding
            if b.action == PALETTE and self.app.ENABLE_COMMAND_PALETTE:
                palette = (self.app.get_key_display(b), "palette", b.action, True, active.node)
            if not b.show or b.action in seen:
                continue
            seen.add(b.action)
            out.append((self.app.get_key_display(b), b.description, b.action, b.action in ALWAYS,
                        active.node))
        return out + ([palette] if palette else [])

    def fitted(self, width: int) -> list[tuple[str, str, str, bool, object]]:
        """The entries that fit in `width` cells: the optional ones drop from the right."""
        entries = self.entries()
        while sum(len(k) + len(d) + 2 for k, d, *_ in entries) > width:
            optional = [i for i, e in enumerate(entries) if not e[3]]
            if not optional:
                break
            del entries[optional[-1]]
        return entries

    def render(self) -> Text:
        colours = self.app.get_css_variables()
        key_style = f"bold {colours.get('footer-key-foreground', '')}".strip()
        line, self._spans = Text(no_wrap=True, overflow="crop"), []
        for key, label, action, _, node in self.fitted(self.size.width):
            start = len(line)
            line.append(f" {key}", style=key_style)
            line.append(f" {label}")
            self._spans.append((start, len(line), action, node))
        return line

    def on_resize(self, event: events.Resize) -> None:
        self.refresh()

    async def on_click(self, event: events.Click) -> None:
        hit = next(((a, node) for lo, hi, a, node in self._spans if lo <= event.x < hi), None)
        if hit is not None:
            await self.app.run_action(*hit)
