"""Basin stores: reopened without recomputing, every kind of damage found, one writer at a time."""

import importlib
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

import shiproll as sr
from shiproll import basins
compute_mod = importlib.import_module("shiproll.basins.compute")
from shiproll.stores.lock import StoreLock, lock_path

SOFT = sr.RollModel.from_capsize_angle(1.0, 1.2, zeta=0.1)
WAVE = sr.HarmonicMoment(0.12, 0.9)
KW = dict(phi=(-1.3, 1.3, 18), dphi=(-1.2, 1.2, 15), periods=30, tile=(5, 6))
VARS = ("label", "status", "capsize_time", "convergence_time", "periods_run", "reference_safe", "attractor_angle",
        "attractor_velocity", "fraction", "regime", "period", "lyapunov_exponent")


def _equal(a, b):
    for name in VARS:
        np.testing.assert_array_equal(a[name].values, b[name].values, err_msg=name)


@pytest.fixture(scope="module")
def whole():
    return basins.compute(SOFT, WAVE, **KW)


@pytest.fixture()
def finished(tmp_path):
    store = tmp_path / "b.zarr"
    basins.compute(SOFT, WAVE, **KW, store=store)
    return store


def _no_work(monkeypatch):
    def refuse(*a, **k):
        raise AssertionError("recomputed")

    monkeypatch.setattr(compute_mod, "_run", refuse)


def test_finished_store_reopens_without_recomputing(finished, whole, monkeypatch):
    _no_work(monkeypatch)
    again = basins.compute(SOFT, WAVE, **KW, store=finished)
    _equal(whole, again)
    assert again.period.dims == ("attractor",) and again.period.values.tolist() == whole.period.values.tolist()
    lazy = basins.compute(SOFT, WAVE, **KW, store=finished, dask=True)
    assert lazy.label.chunks == ((5, 5, 5), (6, 6, 6))
    np.testing.assert_array_equal(lazy.label.values, whole.label.values)


def test_erosion_store_resumes_without_recomputing(tmp_path, monkeypatch):
    kw = dict(scales=[0.5, 1.0], phi=(-1.2, 1.2, 10), dphi=(-1.2, 1.2, 10), periods=20, store=tmp_path / "E")
    first = basins.erosion(SOFT, WAVE, **kw)
    _no_work(monkeypatch)
    second = basins.erosion(SOFT, WAVE, **kw)
    np.testing.assert_array_equal(first.gim.values, second.gim.values)
    np.testing.assert_array_equal(first.fraction.values, second.fraction.values)


def _chunk(store, name, a=1, b=1):
    return Path(store, name, "c", str(a), str(b))


def _delete(path):
    path.unlink()


def _truncate(path):
    data = path.read_bytes()
    path.write_bytes(data[: len(data) // 2])


def _flip(path):
    data = bytearray(path.read_bytes())
    data[len(data) // 2] ^= 0x40
    path.write_bytes(bytes(data))


@pytest.mark.parametrize("damage", [_delete, _truncate, _flip], ids=["deleted", "truncated", "bit-flipped"])
@pytest.mark.parametrize("name", ["status", "seed_attractor", "tail_angle"])
def test_damaged_chunk_is_found_and_recomputed_bit_identically(finished, whole, damage, name):
    path = _chunk(finished, name) if name != "tail_angle" else _chunk(finished, name) / "0"
    damage(path)
    report, grid = basins.verify(finished)
    assert not report.intact and list(report.damaged) == [4]
    assert report.lines(grid)[0].startswith("tile 4 (velocity rows 5:10, angle columns 6:12)")
    assert "rerun the same command" in report.lines(grid)[0]
    computed = []
    with pytest.warns(UserWarning, match="tile 4 of the basin store .* is damaged .*; computing it again"):
        again = basins.compute(SOFT, WAVE, **KW, store=finished, callback=lambda d, t: computed.append(d))
    assert computed == [9]                 # only the damaged tile ran again
    _equal(whole, again)
    assert basins.verify(finished)[0].intact


@pytest.mark.parametrize("damage", [_delete, _truncate], ids=["deleted", "truncated"])
def test_lost_tile_done_flag_is_rewritten_from_the_digest(finished, whole, damage, monkeypatch):
    damage(_chunk(finished, "tile_done", 0, 2))
    report = basins.verify(finished)[0]
    assert report.intact and report.repaired_flags and report.repaired_flags[0][0] == 2
    _no_work(monkeypatch)
    _equal(whole, basins.compute(SOFT, WAVE, **KW, store=finished))


def test_damaged_labels_of_a_finished_store_are_merged_again(finished, whole):
    _flip(_chunk(finished, "label", 2, 0))
    report = basins.verify(finished)[0]
    assert list(report.final_damaged) == [6]
    computed = []
    again = basins.compute(SOFT, WAVE, **KW, store=finished, callback=lambda d, t: computed.append(d))
    assert computed == []                  # the tiles were intact: only the merge ran
    _equal(whole, again)


def test_damaged_digest_and_attractor_table_are_found(finished, whole):
    _flip(_chunk(finished, "tile_digest", 0, 0) / "0")
    Path(finished, "fraction", "c", "0").unlink()
    report = basins.verify(finished)[0]
    assert 0 in report.damaged and -1 in report.final_damaged
    with pytest.warns(UserWarning, match="tile 0 of the basin store"):
        _equal(whole, basins.compute(SOFT, WAVE, **KW, store=finished))


def test_removed_metadata_is_refused_with_the_fix(finished):
    Path(finished, "status", "zarr.json").unlink()
    with pytest.raises(ValueError, match=r"has lost the metadata of its 'status' array .*overwrite=True"):
        basins.compute(SOFT, WAVE, **KW, store=finished)
    with pytest.raises(ValueError, match="has lost the metadata of its 'status' array"):
        basins.verify(finished)
    Path(finished, "zarr.json").unlink()
    with pytest.raises(ValueError, match="has no readable group metadata .*start again with overwrite=True"):
        basins.compute(SOFT, WAVE, **KW, store=finished)
    assert not lock_path(finished).exists()       # a refused run leaves no lock behind


def test_second_writer_is_refused_and_a_stale_lock_taken_over(tmp_path, whole):
    store = tmp_path / "b.zarr"
    with StoreLock(store):
        with pytest.raises(ValueError, match=rf"store .*b.zarr is in use by process {os.getpid()} on host"):
            basins.compute(SOFT, WAVE, **KW, store=store)
    dead = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"], capture_output=True, text=True)
    lock_path(store).write_text(f'{{"pid": {int(dead.stdout)}, "host": "elsewhere", "started": "x"}}')
    with pytest.warns(UserWarning, match=rf"took over the stale lock .* left by process {int(dead.stdout)}"):
        _equal(whole, basins.compute(SOFT, WAVE, **KW, store=store))
    assert not lock_path(store).exists()


def test_second_writer_in_another_process_is_refused(tmp_path):
    store = tmp_path / "b.zarr"
    code = ("import sys, time; from shiproll.stores.lock import StoreLock\n"
            "with StoreLock(sys.argv[1]):\n    print('locked', flush=True); time.sleep(30)\n")
    env = {**os.environ, "PYTHONPATH": str(Path(sr.__file__).parents[1])}
    holder = subprocess.Popen([sys.executable, "-c", code, str(store)], stdout=subprocess.PIPE, text=True, env=env)
    try:
        assert holder.stdout.readline().strip() == "locked"
        with pytest.raises(ValueError, match=rf"is in use by process {holder.pid} on host"):
            basins.compute(SOFT, WAVE, **KW, store=store)
    finally:
        holder.kill()
        holder.wait()
    time.sleep(0.1)
    with pytest.warns(UserWarning, match="took over the stale lock"):
        assert basins.compute(SOFT, WAVE, **{**KW, "periods": 5}, store=store).attrs["periods"] == 5


def test_attractors_found_after_the_seeds_label_the_same_however_tiled(tmp_path):
    m = sr.RollModel.from_capsize_angle(1.0, 1.4, zeta=0.02)
    kw = dict(phi=(-1.0, 1.0, 24), dphi=(-1.0, 1.0, 24), periods=80, seeds=1)
    a = basins.compute(m, sr.HarmonicMoment(0.05, 0.8), **kw, tile=(5, 7))
    assert a.attrs["attractors_from_seeds"] == 1 and a.sizes["attractor"] == 2   # one found by the tiles
    b = basins.compute(m, sr.HarmonicMoment(0.05, 0.8), **kw, tile=64, store=tmp_path / "s.zarr")
    np.testing.assert_array_equal(a.label.values, b.label.values)
    assert set(np.unique(a.label.values)) >= {0, 1}


def test_changed_seed_table_is_refused(finished):
    import zarr

    group = zarr.open_group(str(finished), mode="r+")
    group.attrs["shiproll_finished"] = False
    group.attrs["seed_table"] = group.attrs["seed_table"].replace('"tol": 0.001', '"tol": 0.002')
    with pytest.raises(ValueError, match="seed attractor table in the basin store .* does not match its digest"):
        basins.compute(SOFT, WAVE, **KW, store=finished)


def test_run_killed_with_sigkill_resumes_bit_identically(tmp_path, whole):
    store = tmp_path / "b.zarr"
    code = ("import sys, time, shiproll as sr\nfrom shiproll import basins\n"
            "m = sr.RollModel.from_capsize_angle(1.0, 1.2, zeta=0.1)\n"
            "basins.compute(m, sr.HarmonicMoment(0.12, 0.9), phi=(-1.3, 1.3, 18), dphi=(-1.2, 1.2, 15), periods=30,\n"
            "               tile=(5, 6), store=sys.argv[1], callback=lambda d, t: time.sleep(0.3))\n")
    env = {**os.environ, "PYTHONPATH": str(Path(sr.__file__).parents[1])}
    run = subprocess.Popen([sys.executable, "-c", code, str(store)], env=env)
    try:
        deadline = time.time() + 120
        while len(list(Path(store, "tile_done", "c").rglob("*")) if Path(store, "tile_done", "c").exists() else []) < 5:
            assert time.time() < deadline and run.poll() is None, "the run did not get going"
            time.sleep(0.05)
    finally:
        run.send_signal(signal.SIGKILL)
        run.wait()
    report = basins.verify(store)[0]
    assert report.intact and 0 < len(report.ok) < 9 and report.todo
    computed = []
    with pytest.warns(UserWarning, match="took over the stale lock"):
        again = basins.compute(SOFT, WAVE, **KW, store=store, callback=lambda d, t: computed.append(d))
    assert len(computed) == len(report.todo)
    _equal(whole, again)
