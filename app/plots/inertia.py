"""Drive-train inertia torques at the load shaft next to the load torque (paper Figs 20-22):
how much the motor's and gearbox's own inertia add, against the PDS torque reduced to the shaft."""

from __future__ import annotations

import numpy as np

from app.engine.reflected import reflected_torques
from app.engine.study import Sizing
from app.plots.choice import pick_axes, pick_pair
from app.plots.labels import TIME_LABEL, axis_color, without_legend
from app.plots.spec import FigureSpec, Panel, RefLine, Series

TORQUE_LABEL = "τ at section (l) [N·m]"


def rated_lines(rated_ideal: float, rated_real: float) -> tuple[RefLine, ...]:
    """±τ_pds,rated at the load shaft: ideal dashed, real (×η) solid, black as in the paper."""
    return (RefLine("y", rated_ideal, "i_t τ_pds,rated (ideal)", "black", "dashed"),
            RefLine("y", -rated_ideal, "", "black", "dashed"),
            RefLine("y", rated_real, "η i_t τ_pds,rated (real)", "black", "solid"),
            RefLine("y", -rated_real, "", "black", "solid"))


def inertia_figure(sizing: Sizing, axes: tuple[str, ...] | None = None, pds_id: str | None = None,
                   transmission_id: str | None = None) -> FigureSpec:
    """Per axis: left τ_am (54, ideal) and τ_amt (56, real); right the load torque τ_l; both on
    one torque scale, with the PDS's rated torque at the shaft."""
    t = sizing.cycle.t
    panels, notes = [], []
    for n, a in enumerate(pick_axes(sizing, axes)):
        pick = pick_pair(sizing, a, pds_id, transmission_id)
        pds = sizing.catalog.pds[pick.p]
        tr = sizing.catalog.transmissions[pick.t]
        r = reflected_torques(a.axis, pds, tr)
        colour = axis_color(n)
        lines = rated_lines(r.tau_rated_ideal, r.tau_rated_real)
        top = 1.1 * max(r.tau_rated_ideal, float(np.max(np.abs(a.axis.tau))),
                        float(np.max(np.abs(r.tau_amt))))
        pair = f"{pds.id} with {tr.id} (i = {tr.ratio:g})"
        left = Panel(f"{a.name}: drive-train inertia, {pair}", TIME_LABEL, TORQUE_LABEL,
                     ylim=(-top, top), lines=lines, series=(
                         Series(t, r.tau_am, "τ_am = κ² α_l (54)", colour, "dashed", 1.2,
                                key=f"{a.name}.tau_am"),
                         Series(t, r.tau_amt, "τ_amt = κ*² α_l (56)", colour, key=f"{a.name}.tau_amt")))
        right = Panel(f"{a.name}: load torque", TIME_LABEL, TORQUE_LABEL, ylim=(-top, top),
                      lines=lines, series=(Series(t, a.axis.tau, "τ_l", colour,
                                                  key=f"{a.name}.tau_l"),))
        if n:
            left, right = without_legend(left), without_legend(right)
        panels += [left, right]
        peak_load = float(np.max(np.abs(a.axis.tau)))
        share = (f"{100 * float(np.max(np.abs(r.tau_amt))) / peak_load:.0f} % of peak |τ_l|"
                 if peak_load > 0 else "all of the torque (τ_l = 0)")
        notes.append(f"{a.name}: {pair}; peak |τ_amt| is {share}"
                     + ("" if not pick.automatic else " (pair chosen by kaplane)"))
    return FigureSpec("Inertia torques of motor and transmission at the load shaft",
                      tuple(panels), rows=len(panels) // 2, cols=2, notes=tuple(notes))
