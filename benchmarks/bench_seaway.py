"""Benchmark of the seaway realisations. Run: python benchmarks/bench_seaway.py

Prints, in one run and on the same machine, realisation-hours simulated per second of wall time for the
example ship (``examples/seaway/softening.toml``: natural period 14 s, quadratic damping, capsize at
50 deg) in a JONSWAP sea Hs 7 m, Tp 14 s with 200 wave components:

1. :func:`shiproll.seaway.run` (the lockstep RK4 kernel of the ensemble engine, one system per
   realisation, sampled every tenth of the shortest wave period, 4 steps per sample) on all cores
   (``NUMBA_NUM_THREADS``, two on the reference machine) and on one, with the roll moment tabulated
   at the RK4 stage times (the default) and as the sum of sines;
2. the same realisations by :func:`shiproll.simulate` one after the other (adaptive, rtol 1e-8), one core;
3. the ratio, and the agreement of the peak roll angles of the two;
4. the wall time of a full scatter-diagram dead-ship assessment (:func:`shiproll.sgisc.dead_ship_level2`,
   which runs :func:`shiproll.seaway.assess`) of the same ship over a **synthetic** diagram the size of
   IACS Rec. 34's (17 x 18 cells; :func:`full_diagram`, not the published values, which were not found),
   16 one-hour realisations per sea state, with a Zarr store;
5. the scaling over workers: the same assessment of a smaller diagram (4 x 4 sea states, 16 one-hour
   realisations each) on a local ``dask.distributed`` cluster of 1 and of 2 worker processes, one thread
   and one numba thread each, timed after every worker has run one sea state (JIT caches loaded), the
   fastest of three runs alternating between the two clusters, and the same cells run in this process on
   one numba thread. Two cores bound what this machine can show;
   the ratio per worker is the figure a larger cluster extrapolates from.

JIT compilation is excluded (one warm-up call first).
"""

import math
import time
from pathlib import Path

import numba
import numpy as np

import shiproll as sr
from shiproll.scenario import Scenario

EXAMPLES = Path(sr.__file__).parent / "examples"
HOURS = 1.0


def case():
    sc = Scenario.from_dict({"model": {"omega_n": 0.45, "zeta": 0.03, "quadratic_damping": 0.1,
                                       "capsize_angle_deg": 50}, "simulation": {"t_end": 1.0}})
    return sr.seaway.DeadShip(sc.model.build(), sr.seaway.SeaState(hs=7.0, tp=14.0))


def ensemble_rate(c, n, threads, forcing="table"):
    numba.set_num_threads(threads)
    t0 = time.perf_counter()
    ds = sr.seaway.run(c, exposure=3600.0 * HOURS, realisations=n, seed=1, angles=[math.radians(30.0)],
                       forcing=forcing)
    el = time.perf_counter() - t0
    return n * HOURS / el, el, ds


def simulate_rate(c, n, ds):
    seeds = c.seeds(1, n)
    warm = ds.attrs["warmup"]
    peaks = []
    t0 = time.perf_counter()
    for k in range(n):
        xi = c.excitation(seed=1, realisation=k, n_components=200, _seeds=seeds)
        t_eval = warm + np.arange(0.0, 3600.0 * HOURS, ds.attrs["sample_dt"])
        r = sr.simulate(c.model, xi, y0=(0.0, 0.0), t_span=(0.0, warm + 3600.0 * HOURS), t_eval=t_eval)
        peaks.append(np.nanmax(np.abs(r.phi)))
    el = time.perf_counter() - t0
    return n * HOURS / el, el, np.array(peaks)


def main():
    c = case()
    cores = numba.config.NUMBA_NUM_THREADS
    for forcing in ("table", "harmonics"):  # compile
        sr.seaway.run(c, exposure=60.0, realisations=2, seed=0, forcing=forcing)
    sr.simulate(c.model, c.excitation(seed=0, realisation=0, n_components=8), y0=(0, 0), t_span=(0, 1))
    n_ens, n_sim = 64, 4
    rate_all, el_all, ds = ensemble_rate(c, n_ens, cores)
    rate_one, el_one, _ = ensemble_rate(c, n_ens // 2, 1)
    rate_h, el_h, ds_h = ensemble_rate(c, n_ens // 2, cores, "harmonics")
    numba.set_num_threads(cores)
    rate_sim, el_sim, peaks = simulate_rate(c, n_sim, ds)
    ours = ds.peak_roll_angle.values[:n_sim]
    print(f"seaway realisations, {HOURS:g} h each, Hs 7 m Tp 14 s, 200 components, sample "
          f"{ds.attrs['sample_dt']:.3f} s, {ds.attrs['steps_per_sample']} RK4 steps per sample")
    print(f"{'engine':<44}{'cores':>6}{'realisations':>14}{'wall [s]':>10}{'realisation-h/s':>17}")
    print(f"{'sr.seaway.run, tabulated moment':<44}{cores:>6}{n_ens:>14}{el_all:>10.2f}{rate_all:>17.3f}")
    print(f"{'sr.seaway.run, tabulated moment':<44}{1:>6}{n_ens // 2:>14}{el_one:>10.2f}{rate_one:>17.3f}")
    print(f"{'sr.seaway.run, sum of sines per stage':<44}{cores:>6}{n_ens // 2:>14}{el_h:>10.2f}{rate_h:>17.3f}")
    print(f"{'sr.simulate per realisation (adaptive)':<44}{1:>6}{n_sim:>14}{el_sim:>10.2f}{rate_sim:>17.3f}")
    print(f"ratio ensemble ({cores} cores) / simulate (1 core): {rate_all / rate_sim:.1f}; per core: "
          f"{rate_one / rate_sim:.1f}; {cores}-core speed-up of the ensemble: {rate_all / rate_one:.2f}; "
          f"table / sum of sines: {rate_all / rate_h:.1f}")
    d = np.nanmax(np.abs(ds.peak_roll_angle.values[:n_ens // 2] - ds_h.peak_roll_angle.values))
    print(f"largest difference of the peak roll, tabulated vs sum of sines: {math.degrees(d):.2e} deg")
    print(f"peak roll of the first {n_sim} realisations, ensemble vs simulate [deg]: "
          + ", ".join(f"{math.degrees(a):.3f}/{math.degrees(b):.3f}" for a, b in zip(ours, peaks)))
    scatter_time(c)
    cluster_scaling(c)


def full_diagram():
    """A synthetic diagram the size of IACS Rec. 34's (Hs 0.5..16.5 m by Tz 1.5..18.5 s, 17 x 18 cells).

    NOT its values (the table was not found): a smooth joint density, Hs log-normal about 2.5 m and Tz about
    4.5 sqrt(Hs) s, cut where waves would break (Hs > 0.1 g Tz^2 / (2 pi)) and where a cell would hold less than
    1e-5 of the probability, as a table of counts per 100,000 would.
    """
    hs, tz = np.arange(0.5, 17.0, 1.0), np.arange(1.5, 19.0, 1.0)
    H, T = np.meshgrid(hs, tz, indexing="ij")
    w = np.exp(-0.5 * (np.log(H / 2.5) / 0.6) ** 2) / H * np.exp(-0.5 * ((T - 4.5 * np.sqrt(H)) / 1.5) ** 2)
    w[H > 0.1 * 9.81 * T**2 / (2 * math.pi)] = 0.0
    w /= w.sum()
    w[w < 1e-5] = 0.0
    return sr.seaway.ScatterDiagram(hs=hs, tz=tz, probability=w / w.sum())


def scatter_time(c):
    import tempfile

    diagram = full_diagram()
    cells = int((diagram.probability > 0).sum())
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        res = sr.sgisc.dead_ship_level2(c.ship, diagram, exposure=3600.0 * HOURS, realisations=16, seed=2,
                                        failure_angle=math.radians(40.0), store=Path(tmp) / "scatter.zarr")
        el = time.perf_counter() - t0
    n = cells * 16 * HOURS
    print(f"full scatter-diagram dead-ship assessment (sr.sgisc.dead_ship_level2; synthetic 17 x 18 diagram the size "
          f"of IACS Rec. 34, {cells} sea states with a probability > 0, 16 realisations x {HOURS:g} h each = "
          f"{n:g} realisation-h, Zarr store, {numba.config.NUMBA_NUM_THREADS} cores): {el:.1f} s = {el / 60:.2f} min "
          f"(target < 10 min; {n / el:.2f} realisation-h/s); C (roll past 40 deg within {HOURS:g} h) "
          f"{float(res.dataset.dead_ship_index):.4g}")


def _small_diagram():
    hs, tz = np.array([3.0, 5.0, 7.0, 9.0]), np.array([7.0, 9.0, 11.0, 13.0])
    w = np.exp(-((hs[:, None] - 5.0) ** 2) / 8.0 - ((tz[None, :] - 10.0) ** 2) / 6.0)
    return sr.seaway.ScatterDiagram(hs=hs, tz=tz, probability=w / w.sum())


def cluster_scaling(c, workers=(1, 2), rounds=3):
    import contextlib
    import logging

    import distributed

    diagram = _small_diagram()
    opts = dict(exposure=3600.0, realisations=16, seed=5)
    numba.set_num_threads(1)
    sr.seaway.assess(c.ship, diagram, **{**opts, "exposure": 60.0})  # warm this process
    t0 = time.perf_counter()
    local = sr.seaway.assess(c.ship, diagram, **opts)
    el_local = time.perf_counter() - t0
    numba.set_num_threads(numba.config.NUMBA_NUM_THREADS)
    times = {w: [] for w in workers}
    same = True
    logging.getLogger("distributed").setLevel(logging.CRITICAL)  # workers' heartbeats to a closing scheduler
    with contextlib.ExitStack() as stack:
        clients = {}
        for w in workers:  # every cluster up and warm first; then the runs alternate between them
            cluster = stack.enter_context(distributed.LocalCluster(
                n_workers=w, threads_per_worker=1, processes=True, dashboard_address=":0",
                env={"NUMBA_NUM_THREADS": "1"}))
            clients[w] = stack.enter_context(distributed.Client(cluster))
            warm = sr.seaway.ScatterDiagram(hs=diagram.hs[:1], tz=diagram.tz[:w], probability=np.full((1, w), 1.0 / w))
            sr.seaway.assess(c.ship, warm, **{**opts, "exposure": 60.0}, scheduler=clients[w])
        for _ in range(rounds):
            for w in workers:
                t0 = time.perf_counter()
                ds = sr.seaway.assess(c.ship, diagram, **opts, scheduler=clients[w])
                times[w].append(time.perf_counter() - t0)
                same &= np.array_equal(ds.capsize_event_count.values, local.capsize_event_count.values, equal_nan=True)
    n = 16 * 16 * 1.0
    print(f"cluster scaling (4 x 4 sea states x 16 realisations x 1 h = {n:g} realisation-h, 1 numba thread per "
          f"worker, fastest of {rounds} alternating runs): this process {el_local:.1f} s")
    base = min(times[workers[0]])
    for w in workers:
        best = min(times[w])
        print(f"  {w} worker(s): {best:.1f} s (runs {', '.join(f'{x:.1f}' for x in times[w])}), {n / best:.2f} "
              f"realisation-h/s, speed-up over 1 worker {base / best:.2f} (efficiency {base / best / w:.2f})")
    print(f"  capsize counts identical to the in-process run on every cluster: {same}")


if __name__ == "__main__":
    main()
