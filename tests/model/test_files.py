"""Every file kaplane writes goes through `atomic_write`: mode kept, symlinks written through,
bad output paths refused, its own stale temporary files cleaned; cycles written as a checked
pair; outputs kept off the run's inputs and off a neighbour of another kind."""

from __future__ import annotations

import os
import stat
import subprocess
import sys
from pathlib import Path

import pytest

from app.model.cycle import load_cycle, write_cycle
from app.model.errors import KaplaneError
from app.model.files import atomic_write, refuse_inputs

DATA = Path(__file__).resolve().parents[1] / "data"
ROOT = Path(__file__).resolve().parents[2]


def _mode(path: Path) -> int:
    return stat.S_IMODE(path.stat().st_mode)


@pytest.fixture
def umask():
    """Set the umask for one test, restoring the old one after."""
    old = os.umask(0o022)
    yield os.umask
    os.umask(old)


def test_a_new_file_gets_the_umasks_mode(tmp_path, umask):
    atomic_write(tmp_path / "new.txt", "x")
    assert _mode(tmp_path / "new.txt") == 0o644
    umask(0o077)
    atomic_write(tmp_path / "private.txt", "x")
    assert _mode(tmp_path / "private.txt") == 0o600


@pytest.mark.parametrize("mode", [0o644, 0o640, 0o664, 0o755])
def test_an_existing_file_keeps_its_mode(tmp_path, umask, mode):
    path = tmp_path / "kept.csv"
    path.write_text("old")
    path.chmod(mode)
    atomic_write(path, b"new")
    assert path.read_bytes() == b"new" and _mode(path) == mode


def test_a_symlink_is_written_through_to_its_target(tmp_path):
    target = tmp_path / "real" / "cycle.csv"
    target.parent.mkdir()
    target.write_text("old")
    link = tmp_path / "link.csv"
    link.symlink_to(target)
    atomic_write(link, "new")
    assert link.is_symlink() and os.readlink(link) == str(target)
    assert target.read_text() == "new"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["link.csv", "real"]
    assert [p.name for p in target.parent.iterdir()] == ["cycle.csv"]


@pytest.mark.parametrize("where, found", [
    ("a-dir", "found a directory"),
    ("missing/out.png", "found no folder"),
    ("file.png/sub.png", "is a file"),
])
def test_bad_output_paths_are_refused_with_a_clear_error(tmp_path, where, found):
    (tmp_path / "a-dir").mkdir()
    (tmp_path / "file.png").write_text("a figure")
    with pytest.raises(KaplaneError) as info:
        atomic_write(tmp_path / where, "x")
    assert str(info.value).startswith(f"{tmp_path / where}: expected ") and found in str(info.value)
    assert not (tmp_path / "missing").exists()              # no silent mkdir -p
    assert (tmp_path / "file.png").read_text() == "a figure"


@pytest.mark.skipif(os.geteuid() == 0, reason="root may write in any folder")
def test_an_unwritable_folder_is_refused(tmp_path):
    folder = tmp_path / "ro"
    folder.mkdir(mode=0o555)
    with pytest.raises(KaplaneError, match="expected a folder kaplane may write in"):
        atomic_write(folder / "out.csv", "x")


def test_a_folder_refusing_the_temporary_file_is_a_clear_error(tmp_path, monkeypatch):
    def denied(*args, **kwargs):
        raise PermissionError(13, "Permission denied")

    monkeypatch.setattr(os, "open", denied)
    with pytest.raises(KaplaneError, match="out.csv: expected a folder kaplane may write in, "
                                           "found Permission denied"):
        atomic_write(tmp_path / "out.csv", "x")


def test_a_failed_write_keeps_the_old_file_and_leaves_no_temporary(tmp_path, monkeypatch):
    path = tmp_path / "out.csv"
    path.write_text("old")

    def full(fd):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(os, "fsync", full)
    with pytest.raises(KaplaneError, match="found No space left on device"):
        atomic_write(path, "new")
    assert path.read_text() == "old" and [p.name for p in tmp_path.iterdir()] == ["out.csv"]


def _dead_pid() -> int:
    child = subprocess.Popen([sys.executable, "-c", "pass"])
    child.wait()
    return child.pid


def test_stale_temporary_files_of_ended_processes_are_removed(tmp_path):
    dead = tmp_path / f".out.csv.kaplane-tmp-{_dead_pid()}-0"
    live = tmp_path / f".out.csv.kaplane-tmp-{os.getppid()}-3"     # a running writer's
    other = tmp_path / f".other.csv.kaplane-tmp-{_dead_pid()}-0"   # another file's
    mine = tmp_path / ".out.csv.tmp"                               # not kaplane's pattern
    for p in (dead, live, other, mine):
        p.write_text("half")
    atomic_write(tmp_path / "out.csv", "whole")
    assert not dead.exists() and live.exists() and other.exists() and mine.exists()
    assert (tmp_path / "out.csv").read_text() == "whole"


def test_a_killed_writer_leaves_a_temporary_file_that_the_next_write_removes(tmp_path):
    out = tmp_path / "out.csv"
    code = ("import os, app.model.files as f\n"
            "real = os.replace\n"
            "os.replace = lambda a, b: os._exit(9)\n"
            f"f.atomic_write({str(out)!r}, 'half')\n")
    run = subprocess.run([sys.executable, "-c", code], cwd=ROOT)
    assert run.returncode == 9
    left = [p.name for p in tmp_path.iterdir()]
    assert len(left) == 1 and left[0].startswith(".out.csv.kaplane-tmp-")
    atomic_write(out, "whole")
    assert [p.name for p in tmp_path.iterdir()] == ["out.csv"]


def _cycle():
    return load_cycle(DATA / "model_cycle_closed.csv")


def test_a_cycle_pair_names_the_csvs_checksum_and_loads_back(tmp_path):
    import hashlib

    import yaml

    manifest = write_cycle(_cycle(), tmp_path / "c.csv")
    doc = yaml.safe_load(manifest.read_text())
    assert doc["data_sha256"] == hashlib.sha256((tmp_path / "c.csv").read_bytes()).hexdigest()
    again = load_cycle(manifest)
    assert again.axis_names == _cycle().axis_names and "data_sha256" not in again.meta


def test_a_write_killed_between_the_two_files_of_a_pair_is_found_on_load(tmp_path):
    write_cycle(_cycle(), tmp_path / "c.csv", header="first")
    code = ("import os, app.model.cycle as c\n"
            "from app.model.files import atomic_write\n"
            "calls = []\n"
            "def killed(path, data):\n"
            "    if calls: os._exit(9)\n"
            "    calls.append(path); atomic_write(path, data)\n"
            "c.atomic_write = killed\n"
            f"c.write_cycle(c.load_cycle({str(DATA / 'model_cycle_wrap.yaml')!r}), "
            f"{str(tmp_path / 'c.csv')!r}, header='second')\n")
    assert subprocess.run([sys.executable, "-c", code], cwd=ROOT).returncode == 9
    assert (tmp_path / "c.csv").read_text().startswith("# second")   # the new CSV, old manifest
    with pytest.raises(KaplaneError, match=r"c\.yaml: data_sha256: expected the checksum of "
                                           r"c\.csv as written with this manifest"):
        load_cycle(tmp_path / "c.yaml")
    with pytest.raises(KaplaneError, match="data_sha256"):
        load_cycle(tmp_path / "c.csv")                                # found through its manifest


def test_a_hand_edited_csv_is_named_and_accepted_once_the_checksum_is_deleted(tmp_path):
    manifest = write_cycle(_cycle(), tmp_path / "c.csv", header="made by a test")
    csv = tmp_path / "c.csv"
    csv.write_text(csv.read_text().replace("# made", "# edited", 1))
    with pytest.raises(KaplaneError, match="delete data_sha256 to take the CSV as it is"):
        load_cycle(manifest)
    manifest.write_text("".join(line for line in manifest.read_text().splitlines(True)
                                if not line.startswith("data_sha256")))
    assert load_cycle(manifest).axis_names == _cycle().axis_names


def test_a_cycle_is_written_to_a_csv_path_only(tmp_path):
    with pytest.raises(KaplaneError, match=r"out\.yaml: expected a \.csv path for the cycle"):
        write_cycle(_cycle(), tmp_path / "out.yaml")
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("neighbour", [
    (DATA / "model_catalog_small.yaml").read_text(),        # a catalogue named like the cycle
    "data: other.csv\n",                                   # the manifest of another CSV
    "a: [unclosed\n",                                      # not YAML at all
])
def test_a_neighbour_of_another_kind_is_not_replaced(tmp_path, neighbour):
    (tmp_path / "paper.yaml").write_text(neighbour)
    with pytest.raises(KaplaneError, match=r"paper\.yaml: expected no file, or the manifest of "
                                           r"paper\.csv"):
        write_cycle(_cycle(), tmp_path / "paper.csv")
    assert (tmp_path / "paper.yaml").read_text() == neighbour
    assert not (tmp_path / "paper.csv").exists()


def test_its_own_manifest_is_replaced(tmp_path):
    write_cycle(_cycle(), tmp_path / "c.csv", header="one")
    write_cycle(_cycle(), tmp_path / "c.csv", header="two")
    assert load_cycle(tmp_path / "c.csv").axis_names == _cycle().axis_names


def test_an_output_that_is_an_input_is_refused(tmp_path):
    source = tmp_path / "export.csv"
    source.write_text("t\n")
    (tmp_path / "alias.csv").symlink_to(source)
    refuse_inputs([tmp_path / "other.csv"], [source, None])
    for out in (source, tmp_path / "alias.csv", tmp_path / "." / "export.csv"):
        with pytest.raises(KaplaneError, match=f"-o: {out}: expected an output path that is not "
                                               "one of the command's inputs"):
            refuse_inputs([out], [source])
