"""Tiled runs: a killed run resumes to the uninterrupted result; a dask cluster gives the same bits."""

import numpy as np
import pytest

import shiproll as sr
from shiproll import basins

SOFT = sr.RollModel.from_capsize_angle(1.0, 1.2, zeta=0.1)
WAVE = sr.HarmonicMoment(0.12, 0.9)
KW = dict(phi=(-1.3, 1.3, 18), dphi=(-1.2, 1.2, 15), periods=30, tile=(5, 6))
VARS = ("label", "status", "capsize_time", "convergence_time", "periods_run", "attractor_angle",
        "attractor_velocity", "fraction", "regime")


class Killed(RuntimeError):
    pass


def _equal(a, b):
    for name in VARS:
        np.testing.assert_array_equal(a[name].values, b[name].values, err_msg=name)


def test_killed_run_resumes_and_equals_an_uninterrupted_one(tmp_path):
    whole = basins.compute(SOFT, WAVE, **KW)
    seen = []

    def kill_after_four(done, total):
        seen.append(done)
        if done == 4:
            raise Killed("simulated kill")

    store = tmp_path / "basins.zarr"
    with pytest.raises(Killed):
        basins.compute(SOFT, WAVE, **KW, store=store, callback=kill_after_four)
    assert seen == [1, 2, 3, 4]
    computed = []
    resumed = basins.compute(SOFT, WAVE, **KW, store=store, callback=lambda d, t: computed.append(d))
    assert computed == list(range(5, 10))          # 9 tiles, 4 were done: nothing recomputed
    _equal(whole, resumed)
    import xarray as xr

    again = xr.open_dataset(store, engine="zarr", consolidated=False)
    np.testing.assert_array_equal(again.label.values, whole.label.values)
    assert again.label.attrs["units"] == "1"


def test_store_with_other_settings_is_refused(tmp_path):
    store = tmp_path / "b.zarr"
    basins.compute(SOFT, WAVE, **KW, store=store)
    with pytest.raises(ValueError, match="holds a run with other settings; pass overwrite=True"):
        basins.compute(SOFT, WAVE, **{**KW, "periods": 31}, store=store)
    ds = basins.compute(SOFT, WAVE, **{**KW, "periods": 31}, store=store, overwrite=True)
    assert ds.attrs["periods"] == 31


def test_dask_local_cluster_equals_the_local_run():
    distributed = pytest.importorskip("distributed")
    local = basins.compute(SOFT, WAVE, **KW)
    with distributed.LocalCluster(processes=False, n_workers=1, threads_per_worker=2, dashboard_address=None) as cluster:
        remote = basins.compute(SOFT, WAVE, **KW, scheduler=cluster.scheduler_address)
        with distributed.Client(cluster) as client:
            via_client = basins.compute(SOFT, WAVE, **KW, scheduler=client)
    _equal(local, remote)
    _equal(local, via_client)


def test_missing_distributed_says_what_to_install(monkeypatch):
    import sys

    monkeypatch.setitem(sys.modules, "distributed", None)
    with pytest.raises(ImportError, match=r"pip install shiproll\[distributed\]"):
        basins.compute(SOFT, WAVE, **KW, scheduler="tcp://127.0.0.1:1")
