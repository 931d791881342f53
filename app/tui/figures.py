"""The TUI's link to the plot-spec builders in `app.plots` (the same specs the PNG/PDF export
draws with matplotlib), and the keys that tie plot points to sheet rows.

K–A figures key the PDS points by PDS id and the ratio points by transmission id
(`app.plots.ka`); the sheets use those ids too, so a ringed point and a sheet row name each other.
"""

from __future__ import annotations

from app.tui.memo import SizingMemo

KA_MEMO_SIZE = 16
#: The K–A figures of the last few (sizing, axis, PDS, transmission) drawn, while the session keeps
#: the sizing: a figure is a function of the four, and the same figure object lets the plot keep
#: what it drew (Enter on the same PDS again, the cursor back on a row).
_KA_MEMO = SizingMemo(KA_MEMO_SIZE)


def ka_figure(session, pds: int | None, transmission: int | None = None):
    """The RMS and peak K–A panels of the current axis for a PDS (the engine's best pair of it
    when `transmission` is None; the best pair of the axis when `pds` is None too)."""
    from app.plots.ka import ka_figure as build

    cat, sizing = session.catalog, session.sizing()
    pds_id = None if pds is None else cat.pds[pds].id
    tr_id = None if transmission is None or pds is None else cat.transmissions[transmission].id
    return _KA_MEMO.get(sizing, (session.axis_name, pds_id, tr_id),
                        lambda: build(sizing, (session.axis_name,), pds_id, tr_id))


def pds_key(session, p: int) -> str:
    return session.catalog.pds[p].id


def pds_of_key(session, key: str) -> int | None:
    ids = [p.id for p in session.catalog.pds]
    return ids.index(key) if key in ids else None


def pair_key_of(session, p: int, t: int | None) -> str | None:
    """The plot key of a pair's ratio point: its transmission id (ideal and non-ideal points)."""
    return None if t is None else session.catalog.transmissions[t].id


def pair_of_key(session, pds: int | None, key: str) -> tuple[int, int] | None:
    ids = [t.id for t in session.catalog.transmissions]
    return (pds, ids.index(key)) if pds is not None and key in ids else None


def time_view(p: int, t: int):
    """Builder of the time-domain view of the pair (p, t) on the current axis (paper Fig. 23):
    |τ_m(t)| against τ_pds,rated and τ_pds,max with the RMS, ω_m(t) against ω_pds,max."""
    def build(session):
        from app.plots.time import time_figure

        pds, tr = session.catalog.pds[p], session.catalog.transmissions[t]
        how = ("ideal transmission (η = 1, J_t = 0)" if session.ideal
               else f"catalogue transmission, efficiency {session.mode}")
        status = (f"{session.axis_name}: {pds.id} with {tr.id} (i_t = {tr.ratio:g}), {how} · "
                  "+/- zoom, arrows pan, 0 resets")
        return status, time_figure(session.sizing(), (session.axis_name,), pds.id, tr.id,
                                   ideal=session.ideal)
    return build


#: The variants figure of the last (cycles, axis), kept with its cycles (so their ids stay
#: unique): a function of those alone (cycles are frozen), so `v` again opens at once.
_LAST_VARIANTS: dict[tuple, tuple] = {}


def variants_view(session):
    """Builder of the cycle variants side by side (paper Figs 14-16 style): one column per cycle
    of the study, mixed curves solid and dynamic-only dashed, for the current axis."""
    from app.plots.payload import payload_figure

    cycles = [v.cycle for v in session.variants]
    names = ", ".join(v.label for v in session.variants)
    key = (tuple(id(c) for c in cycles), session.axis_name)
    if key not in _LAST_VARIANTS:
        figure = payload_figure(cycles, (session.axis_name,))
        _LAST_VARIANTS.clear()
        _LAST_VARIANTS[key] = (cycles, figure)
    return (f"{session.axis_name}: {len(cycles)} cycle variants ({names}); dashed: dynamic only",
            _LAST_VARIANTS[key][1])


def report_inputs(session):
    """The files the report names, with SHA-256; an edited, unsaved catalogue is named as such,
    with the hash of the text it would save."""
    import hashlib

    from app.model.inputs import InputFile, input_files

    editor = session.editor
    files = input_files(session.variant.path, editor.path)
    if not editor.dirty:
        return files
    text = editor.text().encode("utf-8")
    return tuple(f if f.role != "catalogue" else
                 InputFile("catalogue (with unsaved edits made in kaplane)", f.path,
                           hashlib.sha256(text).hexdigest()) for f in files)


def write_report(session, path, selections=None) -> int:
    """The study's PDF report through the figures module; returns the page count."""
    import datetime as dt

    from app.figures.report import write_report as write
    from app.plots.report import report_document

    created = dt.datetime.now(dt.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    doc = report_document(session.sizing(), report_inputs(session), selections or {}, created)
    path.parent.mkdir(parents=True, exist_ok=True)
    return write(doc, path)
