"""The command palette (our own screen, app/tui/screens/palette.py) and the backdrop every modal
draws: opens on our actions, narrows as one types, runs the one picked by Enter, ↓ or a click, and
the sheet behind it is tinted cell for cell as Textual's own ModalScreen tints it."""

from driving import cells, drive, sheet_on, type_text, until
from textual.screen import ModalScreen

from app.tui.screens.dialogs import ConfirmDialog
from app.tui.screens.feasibility import FeasibilityScreen
from app.tui.screens.modal import Modal
from app.tui.screens.palette import HitList, PaletteScreen
from app.tui.screens.triage import TriageScreen


def screen_cells(strips) -> list[list[tuple[str, object]]]:
    """Each screen cell as (character, style), a list per line."""
    return [cells(strip) for strip in strips]


def titles(app) -> list[str]:
    return [command.title for _, command in app.screen.query_one(HitList).hits]


async def open_palette(app, pilot) -> HitList:
    await pilot.press("ctrl+p")
    assert await until(pilot, lambda: isinstance(app.screen, PaletteScreen))
    return app.screen.query_one(HitList)


def test_the_backdrop_is_textuals_tint_cell_for_cell(study, monkeypatch):
    async def scenario(app, pilot):
        for opened in (lambda: app.push_screen(ConfirmDialog("Quit?")),
                       lambda: app.action_command_palette()):
            opened()
            assert await until(pilot, lambda: isinstance(app.screen, Modal))
            await pilot.pause()
            ours = screen_cells(app.screen._compositor.render_strips())
            monkeypatch.setattr(Modal, "render", ModalScreen.render)
            app.screen.refresh()
            await pilot.pause()
            textuals = screen_cells(app.screen._compositor.render_strips())
            monkeypatch.undo()
            assert ours == textuals
            under = screen_cells(app.screen_stack[-2]._compositor.render_strips())
            assert ours[0][0][0] == under[0][0][0] and ours[0][0][1].bgcolor != under[0][0][1].bgcolor
            await pilot.press("escape")
            assert await until(pilot, lambda: isinstance(app.screen, TriageScreen))
    drive(study, scenario, size=(120, 36))


def test_the_palette_lists_our_actions_first_and_narrows_as_one_types(study):
    async def scenario(app, pilot):
        hits = await open_palette(app, pilot)
        assert titles(app)[0] == "Edit" and "Cursor up" not in titles(app)
        assert {"Save catalogue as…", "Open cycle…", "Theme"} <= set(titles(app))
        assert titles(app).count("Quit") == 1  # ours, not Textual's too
        assert "Axis 2" in titles(app) and "Axis 3" not in titles(app)  # the study has 2 axes
        await type_text(pilot, "sav")
        assert await until(pilot, lambda: titles(app)[:1] == ["Save"])
        assert all("s" in t.lower() and "v" in t.lower() for t in titles(app))
        assert hits.render().plain.splitlines()[0].startswith("Save")
        await type_text(pilot, "zzq")
        assert await until(pilot, lambda: not hits.hits)
        assert hits.render().plain == "No matching command"
        await pilot.press("enter")  # nothing to run: the palette stays
        assert isinstance(app.screen, PaletteScreen)
        await pilot.press("escape")
        assert await until(pilot, lambda: isinstance(app.screen, TriageScreen))
        assert not app.session.editor.dirty
    drive(study, scenario)


def test_enter_runs_the_highlighted_command_on_the_screen_it_was_opened_on(study):
    async def scenario(app, pilot):
        await open_palette(app, pilot)
        await type_text(pilot, "open")
        assert await until(pilot, lambda: bool(titles(app)))
        chosen = app.screen.query_one(HitList).chosen
        assert chosen.title == "Open"
        await pilot.press("enter")
        assert await until(pilot, lambda: sheet_on(app, FeasibilityScreen))
    drive(study, scenario)


def test_arrows_move_the_highlight_and_a_click_runs_the_row(study):
    async def scenario(app, pilot):
        hits = await open_palette(app, pilot)
        first = hits.render().plain.splitlines()
        await pilot.press("down", "down", "up")
        assert await until(pilot, lambda: hits.cursor == 1)
        assert hits.chosen.title == titles(app)[1]
        await pilot.press("up", "up")  # clamped at the top
        assert await until(pilot, lambda: hits.cursor == 0)
        assert hits.render().plain.splitlines() == first
        await pilot.press("pagedown")
        assert await until(pilot, lambda: hits.cursor == min(len(titles(app)) - 1, hits.rows))
        assert hits.top <= hits.cursor < hits.top + hits.rows  # kept in view
        await pilot.press("escape")
        assert await until(pilot, lambda: isinstance(app.screen, TriageScreen))

        hits = await open_palette(app, pilot)
        await type_text(pilot, "op")
        assert await until(pilot, lambda: bool(titles(app)))
        row = next(i for i, t in enumerate(titles(app)) if t == "Open")
        await pilot.click(HitList, offset=(3, 2 * row + 1))  # on its help line
        assert await until(pilot, lambda: sheet_on(app, FeasibilityScreen))
    drive(study, scenario)


def test_the_palette_fits_a_small_terminal(study):
    async def scenario(app, pilot):
        hits = await open_palette(app, pilot)
        assert hits.rows == (20 - 7) // 2
        assert hits.region.bottom <= 20 and len(hits.render().plain.splitlines()) == 2 * hits.rows
        assert all(len(line) <= hits.content_size.width
                   for line in hits.render().plain.splitlines())
        await pilot.resize_terminal(60, 30)
        assert await until(pilot, lambda: hits.rows == (30 - 7) // 2
                           and hits.region.height == 2 * hits.rows)
    drive(study, scenario, size=(60, 20))
