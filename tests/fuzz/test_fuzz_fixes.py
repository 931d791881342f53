"""The smaller points of issue 10, each against an independent computation: the rejection hint
is the nearest miss of the table shown (size, size --ideal, the report's page 6), a study file's
odd effect is a clear error, user text cannot drive the terminal, degenerate cycle values are
refused where they would break the engine."""

from __future__ import annotations

import warnings

import numpy as np
import pytest

from fuzz_run import no_controls

from app import PROJECT_ROOT
from app.diagnose.study import load_study
from app.engine.study import first_rejection, size_study
from app.model.catalog import load_catalog
from app.model.cycle import build_cycle, load_cycle
from app.model.errors import KaplaneError, printable
from app.plots.report import rejected_table

CYCLE = PROJECT_ROOT / "cycles" / "delta-payload-4kg.yaml"
CATALOG = PROJECT_ROOT / "catalogs" / "paper.yaml"


@pytest.fixture(scope="module", params=["power-flow", "paper"])
def sizing(request):
    return size_study(load_cycle(CYCLE), load_catalog(CATALOG), request.param)


@pytest.mark.parametrize("ideal", [False, True])
def test_rejection_hint_is_the_nearest_miss_of_the_table_shown(sizing, ideal):
    hints = 0
    for a in sizing.axes:
        table = a.table(ideal)
        worst = np.full(table.worst.shape, np.inf)
        for values in table.margins().values():  # the smallest margin that applies, recomputed
            worst = np.where(np.isfinite(values), np.minimum(worst, values), worst)
        for p, pid in enumerate(table.pds_ids):
            why = first_rejection(sizing, a.name, p, ideal)
            if a.pds.reject_rms[p] or a.pds.reject_ube[p] or not a.pds.feasible[p]:
                continue
            if table.feasible[p].any():
                assert why is None, (pid, why)  # `size --ideal` never explains away an ok pair
                continue
            nearest = int(np.argmax(np.where(table.feasible[p], -np.inf, worst[p])))
            assert f"nearest miss {table.transmission_ids[nearest]}: " in why, (pid, why)
            assert why.endswith("; ".join(table.reasons(p, nearest)))
            hints += 1
    assert hints or ideal  # the paper study has PDS rejected by the catalogue's ratios


def test_report_page_of_rejections_quotes_the_nearest_miss(sizing):
    rows = rejected_table(sizing).rows
    misses = [why for _, _, why in rows if "no catalogue ratio" in why]
    assert misses and all("nearest miss G" in why for why in misses)


def test_study_file_with_a_list_as_effect(tmp_path):
    path = tmp_path / "c.study.yaml"
    path.write_text("pds: PDS4\ntransmission: G9\nadded:\n  axis1:\n    - effect: [1]\n")
    with pytest.raises(KaplaneError, match=r"c.study.yaml: added.axis1\[0\].effect: expected"):
        load_study(path)


def test_control_characters_are_escaped_in_error_lines():
    assert printable("PDS\x1b[2J1\n") == "PDS\\x1b[2J1\\n" and printable("ω ok") == "ω ok"
    exc = KaplaneError("cat.yaml", "pds[0].id", "an id", '"\x1b]0;title\x07"')
    assert no_controls(str(exc)) and "\\x1b]0;title\\x07" in str(exc)


def test_size_tables_show_user_text_plain_and_short():
    from app.commands.size_tables import MAX_SHOWN, markup, plain_text

    long = plain_text("P" * 10_000)
    assert len(long.plain) == MAX_SHOWN and long.plain.endswith("…") and not long.spans
    assert plain_text("a\x1b[2Jb").plain == "a\\x1b[2Jb"
    assert markup("[red]x") == "\\[red]x"  # rich markup in a name is text, not a style


def test_control_characters_in_catalogue_and_manifest_texts(tmp_path):
    small = (PROJECT_ROOT / "tests" / "data" / "model_catalog_small.yaml").read_text("utf-8")
    (tmp_path / "c.yaml").write_text(small.replace("id: M1", 'id: "M\\e[2J1"'), "utf-8")
    (tmp_path / "m.yaml").write_text('name: "a\\x07"\ndata: c.csv\n')
    with pytest.raises(KaplaneError, match=r"pds\[0\]\.id: expected a text without control"):
        load_catalog(tmp_path / "c.yaml")
    with pytest.raises(KaplaneError, match=r"m.yaml: name: expected a text without control"):
        load_cycle(tmp_path / "m.yaml")


T = np.linspace(0.0, 0.3, 4)


@pytest.mark.parametrize("columns, words", [
    ({"a.omega": np.ones(4), "a.tau": np.array([1, 1, 2e-311, 1])},
     "line 3, column a.tau: expected 0 or a number of magnitude 1e-100 to 1e+09"),
    ({"a.omega": np.ones(4) * 2e9, "a.tau": np.ones(4)}, "line 1, column a.omega"),
    ({"=cmd|' /C calc'!A0.omega": np.ones(4), "=cmd|' /C calc'!A0.tau": np.ones(4)}, "formula"),
    ({"a\x1b.omega": np.ones(4), "a\x1b.tau": np.ones(4)}, "printable"),
], ids=["subnormal", "beyond 1e9", "formula axis", "escape in axis"])
def test_degenerate_cycle_values(columns, words):
    """What would break the engine is refused wherever a cycle is built."""
    with pytest.raises(KaplaneError) as info:
        build_cycle("c", T, columns, origin="c.csv", lines=np.arange(1, 5))
    assert words in str(info.value) and no_controls(str(info.value))


def test_import_errors_name_the_export_line_and_overflow_silently_refused(tmp_path):
    from app.model.cycle_import import ImportMap, import_cycle, parse_column_option

    export = tmp_path / "e.csv"
    export.write_text("a;b\n# exported\n0;2\n1;3\n2;1e308\n3;5\n")
    cols = tuple(parse_column_option(c) for c in ("x.omega=b@rpm", "x.tau=b@kN*m"))
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no numpy overflow warning on the way to the error
        with pytest.raises(KaplaneError, match=r"e.csv: line 5, column x.omega: expected 0 or"):
            import_cycle(export, ImportMap(parse_column_option("t=a"), cols))


def test_a_unit_overflowing_a_manifest_or_trace_value_is_refused_by_line(tmp_path):
    from app.model.measurement import load_trace

    (tmp_path / "c.csv").write_text("t,a.omega,a.tau\n0,1e307,1\n0.1,1,1\n0.2,1,1\n0.3,1,1\n")
    (tmp_path / "c.yaml").write_text("data: c.csv\nunits: {a.omega: krpm}\n")
    rows = "".join(f"{k / 10},{1e307 if k == 3 else k},1\n" for k in range(20))
    (tmp_path / "t.csv").write_text("t,a.omega_m,a.tau_m\n# scope\n" + rows)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(KaplaneError, match=r"c.csv: line 2, column a.omega: expected a finite"):
            load_cycle(tmp_path / "c.yaml")
        with pytest.raises(KaplaneError, match=r"t.csv: line 6, column a.omega_m: expected a fin"):
            load_trace(tmp_path / "t.csv", units={"a.omega_m": "krpm"})


def test_a_cycle_file_whose_axis_never_moves(tmp_path):
    """Built (mechanics may compute holding torques at rest), but not loaded for sizing."""
    (tmp_path / "still.csv").write_text("t,a.omega,a.tau\n0,0,1\n1,0,1\n2,0,1\n3,0,1\n")
    with pytest.raises(KaplaneError, match=r"still.csv: column a.omega: expected a speed that is "
                                           r"not zero in every sample, found zero throughout"):
        load_cycle(tmp_path / "still.csv")
