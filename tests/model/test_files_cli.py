"""The write rules as the commands meet them: exit 2 and one `kaplane: error:` line, nothing
overwritten, when an output is a folder, sits in a missing one, is one of the run's inputs, or
would replace a neighbouring file of another kind."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from app.cli import main

DATA = Path(__file__).resolve().parents[1] / "data"
ROOT = Path(__file__).resolve().parents[2]
COLS = ["--col", "t=Time [ms]@ms", "--col", "axis1.omega=n1@rpm", "--col", "axis1.tau=T1@N*m"]


@pytest.fixture
def export(tmp_path) -> Path:
    path = tmp_path / "export.csv"
    path.write_text("Time [ms],n1,T1\n" + "".join(f"{10 * k},{100 * (k % 4)},{1 + k % 3}\n"
                                                   for k in range(9)))
    return path


def _refused(capsys, argv: list[str], *words: str) -> str:
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err.startswith("kaplane: error: ") and err.count("\n") == 1, err
    for word in words:
        assert word in err, err
    return err


def test_import_writes_a_pair_that_loads(tmp_path, export):
    from app.model.cycle import load_cycle

    assert main(["cycle", "import", str(export), *COLS, "-o", str(tmp_path / "c.csv")]) == 0
    assert load_cycle(tmp_path / "c.yaml").axis_names == ("axis1",)


def test_import_onto_its_manifest_name_is_refused(capsys, tmp_path, export):
    _refused(capsys, ["cycle", "import", str(export), *COLS, "-o", str(tmp_path / "out.yaml")],
             "out.yaml: expected a .csv path for the cycle")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["export.csv"]


def test_import_onto_its_own_source_is_refused(capsys, export):
    before = export.read_bytes()
    _refused(capsys, ["cycle", "import", str(export), *COLS, "-o", str(export)],
             "expected an output path that is not one of the command's inputs",
             f"found the input {export}")
    assert export.read_bytes() == before


def test_import_map_is_an_input_too(capsys, tmp_path, export):
    mapping = tmp_path / "m.yaml"
    mapping.write_text("time: {column: 'Time [ms]', unit: ms}\naxes:\n  a:\n"
                       "    omega: {column: n1, unit: rpm}\n    tau: T1\n")
    before = mapping.read_bytes()
    _refused(capsys, ["cycle", "import", str(export), "--map", str(mapping), "-o",
                      str(tmp_path / "m.csv")], f"found the input {mapping}")
    assert mapping.read_bytes() == before


def test_a_cycle_beside_a_catalogue_of_its_name_is_refused(capsys, tmp_path, export):
    catalogue = tmp_path / "paper.yaml"
    shutil.copy(ROOT / "catalogs" / "paper.yaml", catalogue)
    _refused(capsys, ["cycle", "import", str(export), *COLS, "-o", str(tmp_path / "paper.csv")],
             "paper.yaml: expected no file, or the manifest of paper.csv")
    assert catalogue.read_bytes() == (ROOT / "catalogs" / "paper.yaml").read_bytes()
    assert not (tmp_path / "paper.csv").exists()


@pytest.mark.parametrize("output, words", [
    ("a-dir.png", "expected a file to write, found a directory"),
    ("missing/ka.png", "expected a path in an existing folder, found no folder"),
    ("f.png/sub.png", "is a file"),
])
def test_plot_to_a_bad_path_is_refused(capsys, tmp_path, output, words):
    (tmp_path / "a-dir.png").mkdir()
    (tmp_path / "f.png").write_bytes(b"figure")
    _refused(capsys, ["plot", "ka", "-o", str(tmp_path / output)], words)
    assert not (tmp_path / "missing").exists() and (tmp_path / "f.png").read_bytes() == b"figure"


def _study(tmp_path: Path) -> Path:
    for name in ("model_cycle_wrap.yaml", "model_cycle_wrap.csv"):
        shutil.copy(DATA / name, tmp_path / name)
    return tmp_path / "model_cycle_wrap.yaml"


@pytest.mark.parametrize("target, found", [
    ("model_cycle_wrap.csv", "model_cycle_wrap.csv"),   # the cycle's CSV (and its manifest)
    ("trace.csv", "trace.csv"),                         # the measured trace
    ("cat.csv", "cat.yaml"),                            # its manifest would replace the catalogue
])
def test_write_corrected_onto_an_input_is_refused(capsys, tmp_path, target, found):
    manifest = _study(tmp_path)
    trace = tmp_path / "trace.csv"
    trace.write_text("t,x.omega_m,x.tau_m\n")
    shutil.copy(ROOT / "catalogs" / "paper.yaml", tmp_path / "cat.yaml")
    before = {p.name: p.read_bytes() for p in tmp_path.iterdir()}
    _refused(capsys, ["diagnose", "--cycle", str(manifest), "--catalog", str(tmp_path / "cat.yaml"),
                      "--pds", "PDS4", "--transmission", "G9", "--measured", str(trace), "--add",
                      "viscous", "--write-corrected", str(tmp_path / target)],
             "--write-corrected: ", f"found the input {tmp_path / found}")
    assert {p.name: p.read_bytes() for p in tmp_path.iterdir()} == before


def test_synth_onto_its_cycle_is_refused(capsys, tmp_path):
    manifest = _study(tmp_path)
    csv = tmp_path / "model_cycle_wrap.csv"
    before = csv.read_bytes()
    _refused(capsys, ["synth", "--cycle", str(manifest), "--pds", "PDS4", "--transmission", "G9",
                      "-o", str(csv)], f"found the input {csv}")
    assert csv.read_bytes() == before


def test_the_corrected_cycle_is_named_and_sourced_as_the_correction(capsys, tmp_path):
    from app.defaults import DEFAULT_CYCLE
    from app.model.cycle import load_cycle

    trace, out = tmp_path / "trace.csv", tmp_path / "corrected.csv"
    assert main(["synth", "--pds", "PDS4", "--transmission", "G9", "--effect", "viscous,b=1e-4",
                 "--periods", "2", "--rate", "500", "--seed", "3", "-o", str(trace)]) == 0
    assert main(["diagnose", "--pds", "PDS4", "--transmission", "G9", "--measured", str(trace),
                 "--add", "viscous", "--write-corrected", str(out)]) == 0
    capsys.readouterr()
    original, corrected = load_cycle(DEFAULT_CYCLE), load_cycle(out)
    assert corrected.name == f"{original.name} (corrected)"
    assert corrected.source.startswith("kaplane diagnose --cycle ")
    assert f"--add viscous --write-corrected {out}" in corrected.source
    assert corrected.source != original.source and "viscous" in corrected.description
