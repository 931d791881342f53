"""Mutated files and options fed to every command as a user would (subprocesses, each bounded):
each case is named after the cause in issue 10 and ends in exit 0 with valid output, or exit 2
with one `kaplane: error:` line saying where and what was expected."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
import yaml
from fuzz_run import kaplane, refused, succeeded

from app import PROJECT_ROOT

PAPER = PROJECT_ROOT / "catalogs" / "paper.yaml"
EXPORT = "Time [ms];speed [rpm];torque [mN m]\n0;0;100\n10;60;200,5\n20;120;300\n30;60;250\n40;0;100\n"
MAPPING = {"time": {"column": "Time [ms]", "unit": "ms"},
           "axes": {"j1": {"omega": {"column": "speed [rpm]", "unit": "rpm"},
                           "tau": {"column": "torque [mN m]", "unit": "mN*m"}}}}


def catalogue(folder: Path, name: str, change) -> Path:
    """The paper catalogue with `change(doc)` applied, written as `name`."""
    doc = yaml.safe_load(PAPER.read_text(encoding="utf-8"))
    change(doc)
    path = folder / name
    path.write_text(yaml.safe_dump(doc, allow_unicode=True), encoding="utf-8")
    return path


def import_map(folder: Path, name: str, **fields) -> Path:
    doc = yaml.safe_load(yaml.safe_dump(MAPPING))
    doc.update({k: v for k, v in fields.items() if k != "axes"})
    if "axes" in fields:
        doc["axes"] = fields["axes"]
    path = folder / name
    path.write_text(yaml.safe_dump(doc, allow_unicode=True), encoding="utf-8")
    return path


@pytest.fixture(scope="module")
def files(tmp_path_factory) -> dict[str, Path]:
    """The mutated inputs, written once."""
    d = tmp_path_factory.mktemp("fuzz-commands")
    out: dict[str, Path] = {}
    (d / "constant-speed.csv").write_text(
        "t,axis1.omega,axis1.alpha,axis1.tau\n" + "".join(f"{k / 10},2,0,0.5\n" for k in range(5)))
    out["constant-speed"] = d / "constant-speed.csv"
    (d / "export.csv").write_text(EXPORT)
    out["export"] = d / "export.csv"
    (d / "huge-cell.csv").write_text("t,a.omega,a.tau\n0,1,\"" + "9" * 200_000 + "\"\n")
    out["huge-cell"] = d / "huge-cell.csv"
    out["map"] = import_map(d, "map.yaml")
    for name, value in (("nan", math.nan), ("tiny", "1e-9"), ("huge", "1e9")):
        out[f"map-resample-{name}"] = import_map(d, f"map-resample-{name}.yaml", resample=value)
    inf_scale = yaml.safe_load(yaml.safe_dump(MAPPING["axes"]))
    inf_scale["j1"]["tau"]["scale"] = math.inf
    out["map-scale-inf"] = import_map(d, "map-scale-inf.yaml", axes=inf_scale)
    out["map-formula"] = import_map(d, "map-formula.yaml",
                                    axes={"=cmd|' /C calc'!A0": MAPPING["axes"]["j1"]})
    out["long-id"] = catalogue(d, "long-id.yaml",
                               lambda doc: doc["pds"][0].update(id="P" * 10_000))
    out["escape-id"] = catalogue(d, "escape-id.yaml",
                                 lambda doc: doc["pds"][0].update(id="PDS\x1b[2J1"))
    out["overflow"] = catalogue(d, "overflow.yaml",
                                lambda doc: doc["pds"][1].update(J_m="1e-300 kg*m**2"))
    sub = d / "sub"
    sub.mkdir()
    (d / "secret.csv").write_text("root:x:0:0:root:/root:/bin/bash\n")
    (sub / "outside.yaml").write_text("data: ../secret.csv\n")
    out["outside"] = sub / "outside.yaml"
    (d / "malformed.yaml").write_text("pds: [\n")
    out["malformed"] = d / "malformed.yaml"
    out["unknown-field"] = catalogue(d, "unknown-field.yaml",
                                     lambda doc: doc["pds"][0].update(nmae="typo"))
    (d / "nan.csv").write_text("t,a.omega,a.tau\n0,1,1\n0.1,nan,1\n0.2,1,1\n0.3,1,1\n")
    out["nan-cycle"] = d / "nan.csv"
    out["folder"] = d
    return out


def test_zero_acceleration_cycle_sizes_with_the_optimum_at_infinity(files):
    """ZeroDivisionError in the optima: a constant speed has K_opt = ∞ (null) and A_min = 0, and
    every ideal pair's RMS margin is τ_rated i / τ_rms (no acceleration, no inertia torque)."""
    doc = json.loads(succeeded(kaplane("size", "--json", "--ideal", "--cycle",
                                       files["constant-speed"])))
    axis = doc["axes"][0]
    assert axis["optima"]["k_opt_rms"] is None and axis["optima"]["a_rms_min"] == 0.0
    assert axis["optima"]["k_opt_peak"] is None and axis["optima"]["a_peak_min"] == 0.0
    catalog = yaml.safe_load(PAPER.read_text(encoding="utf-8"))
    value = {(p["id"], key): float(p[key].split()[0]) for p in catalog["pds"]
             for key in ("tau_rated", "omega_max")}  # in N*m and rad/s
    for pair in axis["pairs"]:
        rated, top = value[pair["pds"], "tau_rated"], value[pair["pds"], "omega_max"]
        assert pair["m_tau_rated"] == pytest.approx(rated * pair["ratio"] / 0.5, rel=1e-12)
        assert pair["m_v"] == pytest.approx(top / (2 * pair["ratio"]), rel=1e-12)


def test_zero_acceleration_cycle_plots_and_reports(files, tmp_path):
    succeeded(kaplane("plot", "ka", "--cycle", files["constant-speed"], "-o", tmp_path / "k.png"))
    succeeded(kaplane("report", "--cycle", files["constant-speed"], "-o", tmp_path / "r.pdf"))
    assert (tmp_path / "k.png").read_bytes().startswith(b"\x89PNG")
    assert (tmp_path / "r.pdf").read_bytes().startswith(b"%PDF")


def test_csv_field_over_131072_characters(files, tmp_path):
    refused(kaplane("cycle", "import", files["huge-cell"], "--col", "t=t", "--col",
                    "a.omega=a.omega", "--col", "a.tau=a.tau", "-o", tmp_path / "c.csv"),
            "huge-cell.csv: line 2", "field limit")


@pytest.mark.parametrize("rate", ["nan", "inf", "1e10", "0"])
def test_resample_option_out_of_range(files, tmp_path, rate):
    refused(kaplane("cycle", "import", files["export"], "--map", files["map"], "--resample", rate,
                    "-o", tmp_path / "c.csv"), "--resample: expected a rate in Hz")


@pytest.mark.parametrize("name, words", [
    ("nan", ("resample: expected a rate in Hz",)),
    ("tiny", ("resample: expected a rate giving 4 to 2,000,000 samples", "1e-09 Hz")),
    ("huge", ("resample: expected a rate giving 4 to 2,000,000 samples", "1e+09 Hz")),
])
def test_resample_field_out_of_range(files, tmp_path, name, words):
    """`resample: 1e-9` (a YAML string) is 1e-9 Hz like the number, not a 1 ns step."""
    refused(kaplane("cycle", "import", files["export"], "--map", files[f"map-resample-{name}"],
                    "-o", tmp_path / "c.csv"), f"map-resample-{name}.yaml", *words)


def test_scale_inf_in_a_map(files, tmp_path):
    refused(kaplane("cycle", "import", files["export"], "--map", files["map-scale-inf"],
                    "-o", tmp_path / "c.csv"), "axes.j1.tau.scale", "finite")


def test_csv_formula_injection_in_axis_names(files, tmp_path):
    refused(kaplane("cycle", "import", files["export"], "--map", files["map-formula"],
                    "-o", tmp_path / "c.csv"), "formula")
    assert not (tmp_path / "c.csv").exists()


@pytest.mark.parametrize("dpi", ["inf", "1e6", "1e-6"])
def test_plot_dpi_out_of_range(tmp_path, dpi):
    refused(kaplane("plot", "cycle", "--dpi", dpi, "-o", tmp_path / "c.png"),
            "--dpi: expected a resolution in dots per inch from 10 to 600")


def test_synth_rate_nan(tmp_path):
    refused(kaplane("synth", "--pds", "PDS4", "--transmission", "G9", "--rate", "nan",
                    "-o", tmp_path / "s.csv"), "--rate: expected a sample rate in Hz")


def test_limit_minus_one():
    """Refused by the option parser itself, in the same one-line form as every refusal."""
    refused(kaplane("size", "--limit", "-1"), "kaplane size: argument --limit")


def test_option_parser_errors_are_one_line():
    refused(kaplane("size", "--no-such-option"), "unrecognized arguments: --no-such-option")
    refused(kaplane("diagnose", "--pds", "PDS4"), "the following arguments are required")


def test_catalogue_id_of_10000_characters_does_not_hang(files):
    out = succeeded(kaplane("size", "--catalog", files["long-id"]))
    assert "P" * 100 not in out and "…" in out


def test_terminal_escape_sequences_in_ids(files):
    """Refused at load, and shown escaped in the one error line (no ESC reaches the terminal)."""
    refused(kaplane("size", "--catalog", files["escape-id"]), "pds[0].id",
            "without control characters", "PDS\\x1b[2J1")


def test_catalogue_overflow_is_refused_not_null(files):
    refused(kaplane("size", "--json", "--catalog", files["overflow"]), "overflow.yaml",
            "pds[1].J_m", "inertia between")


def test_manifest_data_outside_its_folder(files):
    line = refused(kaplane("size", "--cycle", files["outside"]), "outside.yaml: data",
                   "manifest's own folder")
    assert "root:x" not in line


@pytest.mark.parametrize("args, words", [
    (["--catalog", "catalogs/nope.yaml"], ("catalogs/nope.yaml", "a readable file")),
    (["--catalog", "{malformed}"], ("malformed.yaml: line 2", "valid YAML")),
    (["--catalog", "{unknown-field}"], ("pds[0].nmae", "an unknown field")),
    (["--cycle", "{nan-cycle}"], ("nan.csv: line 3, column a.omega", "a finite number")),
    (["tui", "--cycle", "a-0kg.csv", "--cycle", "a-2kg.csv", "--catalog", "mine.yaml",
      "--efficiency-mode", "paper"], ("a-0kg.csv", "a readable file")),
], ids=["missing catalogue", "malformed yaml", "unknown field", "nan in cycle", "docs example"])
def test_tui_with_a_bad_file_exits_2_before_textual(files, args, words):
    args = [files[a[1:-1]] if a.startswith("{") else a for a in args]
    refused(kaplane(*args, cwd=PROJECT_ROOT), *words)


def trace_file(folder: Path, name: str, speed: float, span: float) -> Path:
    """A 16-sample drive trace of axis1 over `span` seconds, speeds `speed` × a sine."""
    t = np.linspace(0.0, span, 16).tolist()
    rows = [f"{x!r},{speed * math.sin(3 * x)!r},{0.1 * math.cos(3 * x)!r}" for x in t]
    path = folder / name
    path.write_text("t,axis1.omega_m,axis1.tau_m\n" + "\n".join(rows) + "\n")
    return path


def test_16_sample_trace_is_not_aligned_at_an_absurd_offset(tmp_path):
    refused(kaplane("diagnose", "--pds", "PDS4", "--transmission", "G9", "--measured",
                    trace_file(tmp_path, "short.csv", 100.0, 0.015)),
            "expected a recording of at least one cycle period (3.93 s), found 0.015 s")


def test_trace_speeds_times_1e300_overflowing_the_alignment(tmp_path):
    refused(kaplane("diagnose", "--pds", "PDS4", "--transmission", "G9", "--measured",
                    trace_file(tmp_path, "huge.csv", 1e300, 8.0)),
            "huge.csv: line 3, column axis1.omega_m", "magnitude 1e-100 to 1e+09")


@pytest.fixture(scope="module")
def noise_free(tmp_path_factory) -> Path:
    """A synthetic trace of the default study with no noise at all."""
    path = tmp_path_factory.mktemp("diagnose") / "clean.csv"
    succeeded(kaplane("synth", "--pds", "PDS4", "--transmission", "G9", "--periods", "2",
                      "--rate", "500", "--noise", "0", "--speed-noise", "0", "-o", path))
    return path


def test_trace_whose_torque_is_exactly_constant(noise_free, tmp_path):
    # the structure test divided by a zero noise level; now judged against the resolution
    lines = noise_free.read_text().splitlines()
    header = [i for i, line in enumerate(lines) if line.startswith("t,")][0]
    names = lines[header].split(",")
    rows = []
    for line in lines[header + 1:]:
        cells = line.split(",")
        rows.append(",".join("0.5" if n.endswith("tau_m") else c for n, c in zip(names, cells)))
    path = tmp_path / "constant.csv"
    path.write_text("\n".join(lines[: header + 1] + rows) + "\n")
    out = succeeded(kaplane("diagnose", "--pds", "PDS4", "--transmission", "G9",
                           "--measured", path, "--json"))
    doc = json.loads(out)
    assert all(a["noise"] > 0 for a in doc["axes"].values())


def test_add_compliance_on_any_trace(noise_free):
    # a documented effect that could never be added (KeyError 'f_r'): added when the trace shows
    # a resonance line, else left out of the model with the rest of the diagnosis intact
    out = succeeded(kaplane("diagnose", "--pds", "PDS4", "--transmission", "G9",
                           "--measured", noise_free, "--add", "compliance", "--json"))
    assert set(json.loads(out)["axes"]) == {"axis1", "axis2", "axis3"}


def test_no_float_noise_in_the_diagnosis_of_a_noise_free_trace(noise_free):
    # a gain or a parameter below its own resolution shows as 0, never as 7.11e-19
    out = succeeded(kaplane("diagnose", "--pds", "PDS4", "--transmission", "G9",
                           "--measured", noise_free))
    for line in out.splitlines():
        if " gain " in line:
            assert "e-1" not in line.split(" gain ")[1].split()[0], line
