"""``shiproll basins`` and ``erosion`` on a store twice, ``--verify``, and failures as one sentence."""

from pathlib import Path

from typer.testing import CliRunner

import shiproll as sr
from shiproll.cli import app

EXAMPLES = Path(sr.__file__).parent / "examples"
TANK = EXAMPLES / "tank_barrier_-20deg.toml"
runner = CliRunner()
BASINS = ("--grid", "12x10", "--periods", "4", "--phi-deg", "-30:40", "--dphi", "-2:2", "--tile", "5")


def _run(*args):
    return runner.invoke(app, [str(a) for a in args])


def _text(result):
    return " ".join(result.output.split())    # rich wraps long lines


def test_basins_twice_on_one_store_and_verify(tmp_path):
    out = tmp_path / "b.zarr"
    first = _run("basins", TANK, *BASINS, "-o", out)
    assert first.exit_code == 0, first.output
    second = _run("basins", TANK, *BASINS, "-o", out)
    assert second.exit_code == 0, second.output
    gim = [line for line in first.output.splitlines() if line.startswith("GIM")]
    assert gim and gim[0].split(";")[0] == [x for x in second.output.splitlines() if x.startswith("GIM")][0].split(";")[0]
    ok = _run("basins", TANK, "--verify", "-o", out)
    assert ok.exit_code == 0 and "6 of 6 tiles match their digests; finished" in _text(ok)
    chunk = out / "status" / "c" / "1" / "0"
    data = bytearray(chunk.read_bytes())
    data[len(data) // 2] ^= 1
    chunk.write_bytes(bytes(data))
    bad = _run("basins", TANK, "--verify", "-o", out)
    assert bad.exit_code == 1 and "tile 3 (velocity rows 5:10, angle columns 0:5)" in _text(bad)
    assert "5 of 6 tiles match" in _text(bad)
    fixed = _run("basins", TANK, *BASINS, "-o", out)
    assert fixed.exit_code == 0, fixed.output
    assert _run("basins", TANK, "--verify", "-o", out).exit_code == 0


def test_verify_of_a_missing_store_is_one_sentence(tmp_path):
    r = _run("basins", TANK, "--verify", "-o", tmp_path / "none.zarr")
    assert r.exit_code == 2 and "there is no basin store at" in _text(r) and "Traceback" not in r.output


def test_erosion_twice_resumes(tmp_path):
    args = ("erosion", EXAMPLES / "tank_no_barrier.toml", "--amplitude-scale", "0.5:1.5:2", "--grid", "6x6",
            "--periods", "3", "-o", tmp_path / "ero")
    first = _run(*args)
    assert first.exit_code == 0, first.output
    second = _run(*args)
    assert second.exit_code == 0, second.output
    assert [x for x in first.output.splitlines() if "GIM" in x] == [x for x in second.output.splitlines() if "GIM" in x]
    ok = _run("erosion", "S", "--verify", "-o", tmp_path / "ero")
    assert ok.exit_code == 0 and "3 of 3 stores intact" in _text(ok), ok.output
    chunk = sorted(p for p in (tmp_path / "ero" / "stores").glob("scale_000.zarr/status/c/**/*") if p.is_file())[0]
    data = bytearray(chunk.read_bytes())
    data[0] ^= 1  # the first cell (the chunk is a whole tile, 64 x 64, of which the grid uses 6 x 6)
    chunk.write_bytes(bytes(data))
    bad = _run("erosion", "S", "--verify", "-o", tmp_path / "ero")
    assert bad.exit_code == 1 and "damaged:" in _text(bad) and "2 of 3 stores intact" in _text(bad)
    none = _run("erosion", "S", "--verify", "-o", tmp_path / "nothing")
    assert none.exit_code == 2 and "holds no basin stores" in _text(none)


def test_unreachable_scheduler_on_the_command_line(tmp_path, monkeypatch):
    import importlib

    monkeypatch.setattr(importlib.import_module("shiproll.stores.cluster"), "CONNECT_TIMEOUT", 1.0)
    r = _run("basins", TANK, *BASINS, "--scheduler", "tcp://127.0.0.1:1", "-o", tmp_path / "b.zarr")
    assert r.exit_code == 2 and "cannot reach the dask scheduler" in _text(r) and "Traceback" not in r.output


def test_disk_errors_are_one_sentence(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("x")
    r = _run("basins", TANK, *BASINS, "-o", blocker / "b.zarr")
    assert r.exit_code == 2 and "error:" in r.output and "Traceback" not in r.output
