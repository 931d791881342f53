"""A measured trace is diagnosed for the pair it was recorded on: `kaplane synth` writes the pair
in its header, `kaplane tui --measured` opens on it (or on --pds/--transmission), and the sheet's
M asks before diagnosing a trace for a pair other than its own."""

import asyncio

import pytest
from driving import started, until
from test_diagnose_screen import settle, status

from app import cli
from app.commands.tui import measured_pair
from app.model.errors import KaplaneError
from app.model.measurement import recorded_pair, write_trace
from app.tui.app import KaplaneApp
from app.tui.screens.diagnose import DiagnoseScreen
from app.tui.screens.dialogs import ChoiceDialog
from app.tui.screens.files import FilePicker
from app.tui.widgets.sheet import Sheet

TRACE_PAIR = ("PDS4", "G9")


def synth(study, path, pair=TRACE_PAIR):
    """A trace written by the `kaplane synth` command itself (its header as users get it)."""
    cycle, catalog = study
    assert cli.main(["synth", "--cycle", str(cycle), "--catalog", str(catalog), "--pds", pair[0],
                     "--transmission", pair[1], "--periods", "3", "--rate", "2000",
                     "-o", str(path)]) == 0
    return path


def parse(*argv):
    return cli.build_parser().parse_args(["tui", *argv])


def test_the_synth_header_records_the_pair_and_other_traces_none(study, tmp_path):
    trace = synth(study, tmp_path / "trace.csv")
    assert recorded_pair(trace) == TRACE_PAIR
    assert recorded_pair(synth(study, tmp_path / "other.csv", ("PDS2", "G20"))) == ("PDS2", "G20")
    from app.model.measurement import load_trace

    plain = tmp_path / "plain.csv"
    write_trace(load_trace(trace), plain, "recorded on the bench")
    assert recorded_pair(plain) is None
    body = trace.read_text().split("\n", 1)[1]  # a synth line after the data does not count
    (tmp_path / "late.csv").write_text(body + trace.read_text().split("\n", 1)[0] + "\n")
    assert recorded_pair(tmp_path / "late.csv") is None
    assert recorded_pair(tmp_path / "missing.csv") is None


def test_tui_options_choose_the_pair_over_the_header(study, tmp_path, capsys):
    cycle, catalog = study
    trace = str(synth(study, tmp_path / "trace.csv"))
    assert measured_pair(parse("--measured", trace), catalog) == TRACE_PAIR
    assert measured_pair(parse("--measured", trace, "--pds", "PDS5"), catalog) == ("PDS5", "G9")
    assert measured_pair(parse("--measured", trace, "--pds", "PDS5", "--transmission", "G5"),
                         catalog) == ("PDS5", "G5")
    assert measured_pair(parse(), catalog) is None
    plain = tmp_path / "plain.csv"
    plain.write_text("\n".join(line for line in open(trace) if not line.startswith("#")))
    assert measured_pair(parse("--measured", str(plain)), catalog) is None
    with pytest.raises(KaplaneError, match="only --pds"):
        measured_pair(parse("--measured", str(plain), "--pds", "PDS5"), catalog)
    with pytest.raises(KaplaneError, match=r'--transmission: expected one of .*G5.*found "G99"'):
        measured_pair(parse("--measured", trace, "--transmission", "G99"), catalog)
    other = tmp_path / "elsewhere.csv"
    other.write_text(open(trace).read().replace("PDS4 + G9", "PDS99 + G9", 1))
    with pytest.raises(KaplaneError, match=r'elsewhere.csv: header \(pds recorded\): expected one '
                                           r'of .*paper.yaml.*or --pds, found "PDS99"'):
        measured_pair(parse("--measured", str(other)), catalog)
    # the one-line error and exit 2, before any screen opens
    assert cli.main(["tui", "--cycle", str(cycle), "--catalog", str(catalog), "--pds", "PDS5"]) == 2
    assert capsys.readouterr().err.startswith("kaplane: error: --pds/--transmission: expected "
                                              "--measured too")


def best_pair(app):
    from app.plots.choice import pick_pair

    s = app.session
    pick = pick_pair(s.sizing(), s.axis_sizing())
    return s.pair_ids(pick.p, pick.t)


def run_app(study, trace, scenario, pair=None, size=(100, 30)):
    cycle, catalog = study

    async def main():
        app = KaplaneApp([cycle], catalog, measured=trace, measured_pair=pair)
        async with app.run_test(size=size) as pilot:
            await scenario(app, pilot)
    asyncio.run(main())


async def on_row(app, pilot, pds: str) -> tuple[str, str]:
    """The triage sheet up with the cursor on `pds`: the pair under the cursor (ids)."""
    await started(app, pilot)
    app.screen.query_one(Sheet).move_to_key(pds)
    return app.session.pair_ids(*app.screen.selected_pair())


async def pick(app, pilot, trace) -> None:
    """M, and the trace chosen in the file picker."""
    await pilot.press("M")
    assert await until(pilot, lambda: isinstance(app.screen, FilePicker))
    app.screen.dismiss(trace)


async def diagnosed(app, pilot) -> None:
    """Until the diagnosis screen shows a finished diagnosis."""
    await settle(app, pilot, lambda: isinstance(app.screen, DiagnoseScreen)
                 and app.screen.view is not None)


def test_measured_at_start_opens_on_the_traces_own_pair(study, tmp_path):
    trace = synth(study, tmp_path / "trace.csv")

    async def scenario(app, pilot):
        await diagnosed(app, pilot)
        assert best_pair(app) != TRACE_PAIR  # else the test could not tell the two apart
        assert app.screen.pair == TRACE_PAIR and app.screen.source == "recorded in the trace"
        assert status(app).startswith("x: PDS4 + G9 ")
    run_app(study, trace, scenario)


def test_measured_at_start_with_a_pair_of_the_command_line_is_not_asked(study, tmp_path):
    trace = synth(study, tmp_path / "trace.csv")

    async def scenario(app, pilot):
        await diagnosed(app, pilot)
        assert app.screen.pair == ("PDS5", "G9")
        assert app.screen.source == "--pds/--transmission"
        assert status(app).startswith("x: PDS5 + G9 ")
    run_app(study, trace, scenario, pair=("PDS5", "G9"))


def test_the_sheets_m_asks_when_the_cursor_is_on_another_pair(study, tmp_path):
    trace = synth(study, tmp_path / "trace.csv")

    async def pick_trace(app, pilot):
        await pick(app, pilot, trace)
        assert await until(pilot, lambda: isinstance(app.screen, ChoiceDialog))
        return app.screen

    async def scenario(app, pilot):
        cursor = await on_row(app, pilot, "PDS5")
        assert cursor != TRACE_PAIR
        dialog = await pick_trace(app, pilot)
        assert (f"trace.csv was recorded on PDS4 + G9 (its header); the cursor's pair is "
                f"{' + '.join(cursor)}") in dialog.question
        await pilot.press("c")
        await diagnosed(app, pilot)
        assert app.screen.pair == cursor and status(app).startswith(f"x: {' + '.join(cursor)} ")
        await pilot.press("escape")
        assert await until(pilot, lambda: not isinstance(app.screen, DiagnoseScreen))

        await pick_trace(app, pilot)
        await pilot.press("n")  # cancel: no diagnosis
        assert await until(pilot, lambda: not isinstance(app.screen, ChoiceDialog))
        await pilot.pause(0.2)
        assert not isinstance(app.screen, DiagnoseScreen)

        await pick_trace(app, pilot)
        await pilot.press("t")
        await diagnosed(app, pilot)
        assert app.screen.pair == TRACE_PAIR and status(app).startswith("x: PDS4 + G9 ")

        # M on the diagnosis screen: another trace of another pair asks again, against the
        # pair on show
        await pick(app, pilot, synth(study, tmp_path / "other.csv", ("PDS3", "G9")))
        assert await until(pilot, lambda: isinstance(app.screen, ChoiceDialog))
        assert "the pair on show is PDS4 + G9" in app.screen.question
        await pilot.press("t")
        await settle(app, pilot, lambda: isinstance(app.screen, DiagnoseScreen)
                     and app.screen.view is not None and app.screen.pair == ("PDS3", "G9"))
        assert status(app).startswith("x: PDS3 + G9 ") and "other.csv" in status(app)
    run_app(study, None, scenario)


def test_a_trace_of_the_cursors_own_pair_opens_without_asking(study, tmp_path):
    async def scenario(app, pilot):
        cursor = await on_row(app, pilot, "PDS3")
        await pick(app, pilot, synth(study, tmp_path / "trace.csv", cursor))
        await diagnosed(app, pilot)
        assert app.screen.pair == cursor and app.screen.source == "recorded in the trace"
    run_app(study, None, scenario)


@pytest.mark.parametrize("size", [(60, 20), (80, 24)], ids=["60x20", "80x24"])
def test_the_pair_dialog_shows_every_answer_in_a_narrow_terminal(study, size):
    from driving import drive, screen_text

    labels = ("PDS4 + G9 (t)", "PDS5 + G16 (c)", "Cancel (n)")

    async def scenario(app, pilot):
        app.push_screen(ChoiceDialog("trace.csv was recorded on PDS4 + G9 (its header); the "
                                     "cursor's pair is PDS5 + G16. Diagnose the trace for which "
                                     "pair?", (("trace", "t", "PDS4 + G9"),
                                               ("other", "c", "PDS5 + G16"),
                                               ("cancel", "n", "Cancel"))))
        assert await until(pilot, lambda: isinstance(app.screen, ChoiceDialog))
        await pilot.pause(0.1)
        text = screen_text(app)
        assert all(label in text for label in labels), text
        stacked = app.screen.query_one(".dialog-buttons").has_class("-stacked")
        assert stacked == (size[0] < 80)
    drive(study, scenario, size)


def test_a_recorded_pair_the_catalogue_lacks_is_told_and_the_cursors_is_diagnosed(
        study, tmp_path):
    trace = synth(study, tmp_path / "trace.csv", ("PDS5", "G16"))
    elsewhere = tmp_path / "elsewhere.csv"
    elsewhere.write_text(trace.read_text().replace("PDS5 + G16", "PDS99 + G16", 1))

    async def scenario(app, pilot):
        cursor = await on_row(app, pilot, "PDS5")
        await pick(app, pilot, elsewhere)
        await diagnosed(app, pilot)
        assert app.screen.pair == cursor and app.screen.source == "the cursor's pair"
        assert any("records PDS99 + G16, which the catalogue does not hold" in n.message
                   for n in app._notifications)
    run_app(study, None, scenario)
