"""The per-PDS view: its K–A points, quick rejections (26), (29), its feasibility interval in
K and in ratio, paper (30)-(34) and exact (E1), and why each failing pair fails."""

from __future__ import annotations

import numpy as np
from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import VerticalScroll
from textual.widgets import Static

from app.tui.screens.base import StudyScreen
from app.tui.sheets import MARGIN_GLYPHS, MARGIN_NAMES, margin_kind, ratio_range_text
from app.tui.widgets.footer import KeysFooter
from app.tui.widgets.titlebar import TitleBar


def _interval(lo: float, hi: float) -> str:
    return "empty" if not (np.isfinite(lo) and np.isfinite(hi)) else f"[{lo:.4g}, {hi:.4g}]"


def detail_lines(session, p: int, t: int | None = None) -> list[str]:
    """The text of the detail view, every number taken from the engine's results."""
    from app.engine.study import first_rejection

    s = session
    a = s.axis_sizing()
    pds = s.catalog.pds[p]
    an, opt, table = a.pds, a.optima, s.table()
    yes = lambda flag: "✗ yes, rejected" if flag else "✓ no"  # noqa: E731
    lines = [
        f"{pds.id} — {pds.name}   {a.name}, {'ideal' if s.ideal else 'real'} "
        f"transmissions, efficiency {s.mode}",
        "",
        f"K_pds,max = {an.k_pds_max[p]:.4g}   A_pds,rated = {an.a_pds_rated[p]:.4g}   "
        f"A_pds,max = {an.a_pds_max[p]:.4g}   (8)-(10)",
        f"min A_m,rms = {opt.a_rms_min:.4g} at K = {opt.k_opt_rms:.4g} (28)-(29);   "
        f"min A_m,ube = {opt.a_ube_min:.4g} at K = {opt.k_opt_ube:.4g} (25)-(26)",
        f"quick rejection (29), A_pds,rated below min A_m,rms: {yes(an.reject_rms[p])}",
        f"quick rejection (26), A_pds,max below min A_m,ube: {yes(an.reject_ube[p])}",
        "",
        "feasibility interval in K          paper (30)-(34)        exact peak (E1)",
        f"  upper-bound peak (30) / exact     {_interval(an.k_min_ube[p], an.k_max_ube[p]):22} "
        f"{_interval(an.k_min_peak[p], an.k_max_peak[p])}",
        f"  RMS (31)                          {_interval(an.k_min_rms[p], an.k_max_rms[p])}",
        f"  K_m (32)-(33)                     {_interval(an.k_min[p], an.k_max[p]):22} "
        f"{_interval(an.k_min_exact[p], an.k_max_exact[p])}",
        f"  ideal ratio i_t                   {ratio_range_text(an.ratio_min[p], an.ratio_max[p]):22} "
        f"{ratio_range_text(an.ratio_min_exact[p], an.ratio_max_exact[p])}",
        f"  feasible (34)                     {'✓ yes' if an.feasible[p] else '✗ no':22} "
        f"{'✓ yes' if an.feasible_exact[p] else '✗ no'}",
        "",
    ]
    if t is not None:
        lines += [headroom_line(s, p, t), ""]
    why = first_rejection(s.sizing(), a.name, p)
    lines.append(f"verdict on {a.name}: " + (f"✗ {why}" if why else "✓ has a feasible pair"))
    lines.append("")
    lines.append("pairs:")
    for k, tr in enumerate(s.catalog.transmissions):
        w = table.worst[p, k]
        mark = MARGIN_GLYPHS[margin_kind(w)]
        limit = table.limiting(p, k)
        head = (f"  {mark} {tr.id:<10} i_t={tr.ratio:<6g} worst margin {w:.3g} "
                f"(limited by {MARGIN_NAMES.get(limit, limit)})")
        lines.append(("▶" if k == t else " ") + head[1:])
        for reason in table.reasons(p, k):
            lines.append(f"      – {reason}")
    return lines


def headroom_line(session, p: int, t: int) -> str:
    """E6 for the selected pair: the payload it still takes, the factor its dynamic or static
    load may grow by, before its smallest margin reaches 1 (the parts the cycle gives)."""
    from app.engine.sensitivity import PAYLOAD_COLUMN, headroom
    from app.plots.labels import headroom_text

    s = session
    axis = s.axis_sizing().axis
    pds, tr = s.catalog.pds[p], s.catalog.transmissions[t]
    parts = [("payload", "payload")] if PAYLOAD_COLUMN in axis.extras else []
    if axis.tau_static is not None:
        parts += [("dynamic", "dynamic part"), ("static", "static part")]
    if not parts:
        return f"headroom (E6) of {pds.id} + {tr.id}: the cycle gives no payload or static column"
    cells = [label + " " + headroom_text(headroom(s.cycle, axis.name, pds, tr, factor, s.ideal,
                                                  s.mode))
             for factor, label in parts]
    return f"headroom (E6) of {pds.id} + {tr.id}: " + " · ".join(cells)


class DetailScreen(StudyScreen):
    """A scrollable text view of one PDS on the current axis."""

    BINDINGS = [Binding("escape", "app.pop_screen", "Back", id="detail.back"),
                Binding("j", "scroll_down", "Down", show=False, id="detail.down"),
                Binding("k", "scroll_up", "Up", show=False, id="detail.up")]

    def __init__(self, pds: int, transmission: int | None = None) -> None:
        super().__init__()
        self.pds, self.transmission = pds, transmission

    def compose(self) -> ComposeResult:
        yield TitleBar()
        with VerticalScroll(id="detail-scroll"):
            yield Static(id="detail", markup=False)
        yield KeysFooter()

    def on_mount(self) -> None:
        self.refresh_study()
        self.query_one("#detail-scroll").focus()

    def refresh_study(self) -> None:
        if self.pds >= len(self.session.catalog.pds):
            self.app.pop_screen()
            return
        self.query_one("#detail", Static).update("\n".join(
            detail_lines(self.session, self.pds, self.transmission)))

    def action_scroll_down(self) -> None:
        self.query_one("#detail-scroll").scroll_down()

    def action_scroll_up(self) -> None:
        self.query_one("#detail-scroll").scroll_up()
