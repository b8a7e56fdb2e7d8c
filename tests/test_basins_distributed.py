"""Basin maps on dask clusters that lose workers or restart: the same bits as a local run."""

import importlib
import os
import signal

import numpy as np
import pytest

import shiproll as sr
from shiproll import basins

distributed = pytest.importorskip("distributed")
compute_mod = importlib.import_module("shiproll.basins.compute")
dist_mod = importlib.import_module("shiproll.stores.cluster")

SOFT = sr.RollModel.from_capsize_angle(1.0, 1.2, zeta=0.1)
WAVE = sr.HarmonicMoment(0.12, 0.9)
KW = dict(phi=(-1.3, 1.3, 18), dphi=(-1.2, 1.2, 15), periods=30, tile=(5, 6))
VARS = ("label", "status", "capsize_time", "convergence_time", "periods_run", "attractor_angle", "fraction")
CLUSTER = dict(threads_per_worker=1, dashboard_address=None, silence_logs=50)


@pytest.fixture(scope="module")
def local():
    return basins.compute(SOFT, WAVE, **KW)


def _equal(a, b):
    for name in VARS:
        np.testing.assert_array_equal(a[name].values, b[name].values, err_msg=name)


def test_worker_closed_without_a_nanny_loses_nothing(local):
    with distributed.LocalCluster(processes=False, n_workers=2, **CLUSTER) as cluster, \
            distributed.Client(cluster, set_as_default=False) as client:
        closed = []

        def kill_one(done, total):
            if done == 1:
                worker = next(iter(cluster.workers.values()))
                cluster.sync(worker.close, executor_wait=False)
                closed.append(len(client.nthreads()))

        ds = basins.compute(SOFT, WAVE, **KW, scheduler=client, callback=kill_one)
    assert closed == [1]
    _equal(local, ds)


@pytest.mark.parametrize("event", ["kill", "restart"])
def test_killed_worker_with_a_nanny_and_a_restart_of_a_one_worker_cluster(local, event):
    with distributed.LocalCluster(processes=True, n_workers=1, **CLUSTER) as cluster, \
            distributed.Client(cluster, set_as_default=False) as client:
        pid = next(iter(client.run(os.getpid).values()))
        seen = []

        def strike(done, total):
            seen.append(done)
            if done == 2:
                os.kill(pid, signal.SIGKILL) if event == "kill" else client.restart()

        ds = basins.compute(SOFT, WAVE, **KW, scheduler=cluster.scheduler_address, callback=strike)
        assert next(iter(client.run(os.getpid).values())) != pid   # a new worker process did the rest
    assert seen == list(range(1, 10))
    _equal(local, ds)


@pytest.fixture()
def no_seeds(monkeypatch):
    def refuse(*a, **k):
        raise AssertionError("seeds computed before the cluster was checked")

    monkeypatch.setattr(compute_mod, "_seed_table", refuse)
    monkeypatch.setattr(dist_mod, "CONNECT_TIMEOUT", 1.0)
    monkeypatch.setattr(dist_mod, "WORKER_WAIT", 0.5)


def test_unreachable_scheduler_is_one_sentence_before_any_work(no_seeds):
    with pytest.raises(ValueError, match=r"cannot reach the dask scheduler at tcp://127.0.0.1:1 within 1 s .*"
                                         "check the address"):
        basins.compute(SOFT, WAVE, **KW, scheduler="tcp://127.0.0.1:1")


def test_cluster_without_workers_is_one_sentence_before_any_work(no_seeds):
    with distributed.LocalCluster(processes=False, n_workers=0, **CLUSTER) as cluster:
        with pytest.raises(ValueError, match=r"the dask cluster at .* has no workers after 0.5 s; start some"):
            basins.compute(SOFT, WAVE, **KW, scheduler=cluster.scheduler_address)


def test_wrong_scheduler_and_callback_types_fail_before_any_work(no_seeds):
    with pytest.raises(TypeError, match="scheduler must be a dask scheduler address .*got int"):
        basins.compute(SOFT, WAVE, **KW, scheduler=3)
    with pytest.raises(TypeError, match="callback must be a function .*got int"):
        basins.compute(SOFT, WAVE, **KW, callback=5)


def test_cluster_run_into_a_store_resumes_locally(local, tmp_path):
    class Stop(RuntimeError):
        pass

    def stop(done, total):
        if done == 4:
            raise Stop("stopped")

    store = tmp_path / "b.zarr"
    with distributed.LocalCluster(processes=False, n_workers=1, **CLUSTER) as cluster, \
            distributed.Client(cluster, set_as_default=False) as client:
        with pytest.raises(Stop):
            basins.compute(SOFT, WAVE, **KW, scheduler=client, store=store, callback=stop)
    computed = []
    _equal(local, basins.compute(SOFT, WAVE, **KW, store=store, callback=lambda d, t: computed.append(d)))
    assert computed == list(range(5, 10))


def test_a_cluster_that_loses_every_worker_ends_the_run_with_one_sentence(monkeypatch, tmp_path):
    monkeypatch.setattr(dist_mod, "WORKERS_GONE", 2.0)
    monkeypatch.setattr(dist_mod, "LOOK", 0.25)
    store = tmp_path / "b.zarr"
    with distributed.LocalCluster(processes=False, n_workers=1, **CLUSTER) as cluster, \
            distributed.Client(cluster, set_as_default=False) as client:
        def close_all(done, total):
            if done == 2:
                for worker in list(cluster.workers.values()):
                    cluster.sync(worker.close, executor_wait=False)

        with pytest.raises(ValueError, match=r"the dask cluster has had no workers for 2 s with \d+ tile\(s\) left; "
                                             r"start workers and rerun \(a store keeps the finished tiles\)"):
            basins.compute(SOFT, WAVE, **KW, scheduler=client, store=store, callback=close_all)
    done = []
    basins.compute(SOFT, WAVE, **KW, store=store, callback=lambda d, t: done.append(d))
    assert done and done[0] >= 3  # the finished tiles were kept
