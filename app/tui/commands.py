"""The command palette (Ctrl+P): every key-bound action of ours active on the screen, by its name
(the app's first, then the screen's, then the focused widget's: it opens on "Edit", not on
Textual's "Cursor up"), plus the few actions that have no key (open a specific kind of file,
save as, add a cycle variant)."""

from __future__ import annotations

from functools import partial

from textual.command import DiscoveryHit, Hit, Hits, Provider

#: Actions without a key: (title, help, app action).
EXTRA_COMMANDS = (
    ("Open cycle…", "Load a load cycle (CSV or YAML manifest)", "open_file('cycle')"),
    ("Open catalogue…", "Load a catalogue of PDS and transmissions", "open_file('catalog')"),
    ("Add cycle variant…", "Add a cycle to the study (e.g. another payload)", "open_file('variant')"),
    ("Save catalogue as…", "Write the edited catalogue to another file", "save_as"),
    ("Diagnose a measured trace…", "Model vs measurement: a drive trace (CSV) against the pair's "
     "τ_m(t), the missing effects, the margins with them", "measured"),
)


class KaplaneCommands(Provider):
    """Offers the active bindings of the screen and the extra commands, fuzzy-matched."""

    def _commands(self) -> list[tuple[str, str, str, object]]:
        seen: set[tuple[str, str]] = set()
        out = []
        rank = {self.app: 0, self.screen: 1}
        ours = [a for a in self.screen.active_bindings.values() if a.binding.id is not None]
        for active in sorted(ours, key=lambda a: rank.get(a.node, 2)):
            b = active.binding
            if not b.description or (b.action, b.description) in seen:
                continue
            seen.add((b.action, b.description))
            keys = self.app.get_key_display(b)
            out.append((b.description, f"{b.tooltip or b.description} — key {keys}", b.action,
                        active.node))
        for title, help_text, action in EXTRA_COMMANDS:
            out.append((title, help_text, action, self.app))
        return out

    async def discover(self) -> Hits:
        for title, help_text, action, node in self._commands():
            yield DiscoveryHit(title, partial(self.app.run_action, action, node), help=help_text)

    async def search(self, query: str) -> Hits:
        matcher = self.matcher(query)
        for title, help_text, action, node in self._commands():
            score = matcher.match(title)
            if score > 0:
                yield Hit(score, matcher.highlight(title), partial(self.app.run_action, action, node),
                          help=help_text)
