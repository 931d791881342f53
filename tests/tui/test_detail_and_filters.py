"""The per-PDS detail shows intervals that mean what (31) says, checked in the time domain; the
ratio-range filter keeps exactly the pairs inside it."""

import re

import numpy as np
import pytest
from driving import drive, sheet_on, until

from app.engine.timedomain import pair_trace
from app.model.catalog import Transmission
from app.tui.screens.detail import detail_lines
from app.tui.screens.dialogs import InputDialog
from app.tui.screens.feasibility import FeasibilityScreen
from app.tui.session import Session
from app.tui.widgets.sheet import Sheet


def test_rms_interval_ends_are_where_the_rms_torque_equals_the_rated_torque(study):
    cycle_path, catalog_path = study
    s = Session.open([cycle_path], catalog_path)
    p = 3
    text = "\n".join(detail_lines(s, p))
    lo, hi = (float(v) for v in re.search(r"RMS \(31\)\s+\[([\d.e+-]+), ([\d.e+-]+)\]", text).groups())
    axis = s.cycle.axis("x")
    pds = s.catalog.pds[p]
    w = np.max(np.abs(axis.omega))
    for k in (lo, hi):
        ratio = k / (np.sqrt(pds.j_m) * w)  # K = i_t sqrt(J_m) w (11)-(12)
        ideal = Transmission("probe", "probe", ratio, 0.0, 1.0)
        tau_m = pair_trace(axis, pds, ideal, ideal=True).tau_m
        rms = np.sqrt(np.sum(s.cycle.weights * tau_m ** 2) / s.cycle.period)
        assert abs(rms / pds.tau_rated - 1) < 2e-3  # the text shows 4 significant digits
    assert "quick rejection (29)" in text and "exact peak (E1)" in text


def test_ratio_range_filter_keeps_the_pairs_inside(study):
    async def scenario(app, pilot):
        await pilot.press("enter")
        assert await until(pilot, lambda: sheet_on(app, FeasibilityScreen))
        sheet = app.screen.query_one(Sheet)
        await pilot.press("P")
        await pilot.press("b")
        assert await until(pilot, lambda: isinstance(app.screen, InputDialog))
        assert len(sheet.rows_model) == 5 * 8
        app.screen.query_one("#dialog-input").value = "5-12"
        await pilot.press("enter")
        assert await until(pilot, lambda: isinstance(app.screen, FeasibilityScreen)
                           and len(sheet.rows_model) < 5 * 8)
        ratios = sorted({r.cells["ratio"].value for r in sheet.rows_model})
        assert ratios == [5.0, 7.0, 9.0, 12.0] and len(sheet.rows_model) == 5 * 4
        assert "i_t 5…12" in str(app.screen.query_one("#status").render())
    drive(study, scenario)


def test_detail_of_a_pair_shows_its_headroom_checked_on_the_motor_trace():
    # the delta robot's cycle has dtau_dpayload: at the payload the detail names, the pair's
    # RMS torque (its limit on axis 1) is exactly the rated torque
    from app.defaults import DEFAULT_CATALOG, DEFAULT_CYCLE
    from app.engine.sensitivity import headroom, scaled_axis

    s = Session.open([DEFAULT_CYCLE], DEFAULT_CATALOG)
    p = next(i for i, x in enumerate(s.catalog.pds) if x.id == "PDS4")
    t = next(i for i, x in enumerate(s.catalog.transmissions) if x.id == "G9")
    pds, tr = s.catalog.pds[p], s.catalog.transmissions[t]
    line = next(x for x in detail_lines(s, p, t) if x.startswith("headroom (E6)"))
    h = headroom(s.cycle, "axis1", pds, tr, "payload", s.ideal, s.mode)
    assert f"payload +{h.limit:.3g} kg" in line and "dynamic part ×" in line
    tau_m = pair_trace(scaled_axis(s.cycle.axis("axis1"), "payload", h.limit), pds, tr,
                       mode=s.mode).tau_m
    rms = np.sqrt(np.sum(s.cycle.weights * tau_m ** 2) / s.cycle.period)
    assert rms == pytest.approx(pds.tau_rated, rel=1e-6)
    assert not any(x.startswith("headroom") for x in detail_lines(s, p))  # no pair, no headroom


def test_detail_names_margins_as_the_sheet_does(study):
    from app.tui.sheets import MARGIN_NAMES

    cycle_path, catalog_path = study
    s = Session.open([cycle_path], catalog_path)
    lines = detail_lines(s, 0)
    pair_lines = [x for x in lines if "worst margin" in x]
    assert len(pair_lines) == len(s.catalog.transmissions)
    for line in pair_lines:
        assert "(limited by " in line and line.split("(limited by ")[1][:-1] in MARGIN_NAMES.values()
    assert not any(key in "\n".join(lines) for key in MARGIN_NAMES if key.startswith("m_"))
