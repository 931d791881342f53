"""The title line survives the sub-title changing while screens are replaced (what happens when
the study arrives over the start screen); Textual's `Header` fails here with NoMatches on a
half-removed header, which stops the app."""

import asyncio
import random

from textual.app import App
from textual.screen import Screen
from textual.widgets import Static

from app.tui.widgets.titlebar import TitleBar


class Titled(Screen):
    def compose(self):
        yield TitleBar()
        yield Static("body")


class Switching(App):
    def on_mount(self) -> None:
        self.push_screen(Titled())


def test_title_follows_the_sub_title_while_screens_are_switched():
    rng = random.Random(1)

    async def main():
        app = Switching()
        async with app.run_test() as pilot:
            await pilot.pause()
            for i in range(300):
                app.switch_screen(Titled())
                for _ in range(rng.randint(0, 3)):
                    await asyncio.sleep(0)
                app.sub_title = f"study {i}"
                for _ in range(rng.randint(0, 6)):
                    await asyncio.sleep(0)
            await pilot.pause()
            shown = str(app.screen.query_one(TitleBar).render())
            assert shown == f"{app.title} — study 299"
    asyncio.run(main())


def test_a_long_title_loses_its_middle_not_its_ends():
    from app.tui.elide import elide_middle

    line = "kaplane — delta-payload-4kg 3/3 · paper · axis1 · real · power-flow"
    for width in (20, 21, 59, 60):
        shown = elide_middle(line, width)
        head, tail = shown.split("…")
        assert len(shown) == width and line.startswith(head) and line.endswith(tail)
        assert abs(len(head) - len(tail)) <= 1
    assert elide_middle(line, len(line)) == line
