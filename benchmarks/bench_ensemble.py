"""Benchmark of the ensemble engine and the basin maps. Run: python benchmarks/bench_ensemble.py

Prints, in one run and on the same machine:

1. the peak double-precision rate, measured by an FMA micro-kernel on all cores (and the nominal
   figure from the clock and the vector units, stated as such);
2. RK4-step throughput of the lockstep ensemble kernel on the tank case with a barrier at -20 deg
   (impacts, dry friction, sticking; every event located), on all cores, as steps/s and % of peak;
3. the ratio against integrating each trajectory with ``solve_ivp`` (an event-and-restart loop);
4. the ratio against ``pynamicalsys``' ``basin_of_attraction`` on the same smooth forced roll case (no
   barrier, no friction), same grid, step and time, and the agreement of the two maps;
5. the gain from early termination on a basin map of the tank case with the barrier.

JIT compilation is excluded everywhere (one warm-up call first).
"""

import math
import os
import sys
import time
from pathlib import Path

import numba
import numpy as np
from numba import njit, prange

import shiproll as sr
from shiproll import basins, ensemble
from shiproll.scenario import Scenario

sys.path.insert(0, str(Path(__file__).parent))
import solve_ivp_loop  # noqa: E402

EXAMPLES = Path(sr.__file__).parent / "examples"
# flops of one lane-step as the kernel executes it: 4 evaluations x (degree-7 Horner 14 + damping 9
# + 2) + stage updates 12 + final combination 14 (event tests not counted)
FLOPS_PER_RK4_STEP = 4 * (14 + 9 + 2) + 12 + 14
_W = 128


@njit(parallel=True, fastmath={"contract"})
def _fma_chains(n, nb):
    out = np.zeros(nb)
    for b in prange(nb):
        a = np.empty(_W)
        for j in range(_W):
            a[j] = 1e-3 * j
        for _ in range(n):
            for j in range(_W):
                a[j] = a[j] * 0.9999999 + 1e-9
        out[b] = a.sum()
    return out


def best(fn, repeat=3):
    times, out = [], None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return min(times), out


def peak_rate():
    nt = numba.get_num_threads()
    _fma_chains(10, nt)
    n = 300_000
    t, _ = best(lambda: _fma_chains(n, nt))
    measured = nt * n * _W * 2 / t
    mhz = None
    try:
        mhz = float([ln for ln in open("/proc/cpuinfo") if ln.startswith("cpu MHz")][0].split(":")[1])
    except (OSError, IndexError, ValueError):
        pass
    print(f"cores (numba threads): {nt}")
    print(f"peak FP64, measured (FMA micro-kernel, {_W} independent chains per core, all cores): "
          f"{measured / 1e9:.1f} GFLOP/s")
    if mhz:
        for width, units in ((4, "AVX2 256-bit"), (8, "AVX-512")):
            print(f"peak FP64, nominal {mhz:.0f} MHz x {nt} cores x 2 FMA units x {width} doubles x 2 ({units}): "
                  f"{mhz * 1e6 * nt * 2 * width * 2 / 1e9:.1f} GFLOP/s")
    return measured, nt


def tank():
    """The fixed benchmark case (bench_case.toml): tank model, moderate waves, barrier at -20 deg."""
    return Scenario.load(Path(__file__).parent / "bench_case.toml").build()[:3]


def throughput(peak, nt):
    model, exc, bar = tank()
    rng = np.random.default_rng(0)
    n = 4096
    y0 = np.column_stack([rng.uniform(bar.angle, 0.8, n), rng.uniform(-2.5, 2.5, n)])
    periods = 2
    ensemble.run(model, exc, bar, y0=y0[:64], periods=1)
    t, ds = best(lambda: ensemble.run(model, exc, bar, y0=y0, periods=periods))
    numba.set_num_threads(1)
    t1, _ = best(lambda: ensemble.run(model, exc, bar, y0=y0[:1024], periods=periods))
    numba.set_num_threads(nt)
    nsub = int(ds.attrs["steps_per_period"][0])
    steps = nsub * periods * n
    rate, rate1 = steps / t, nsub * periods * 1024 / t1
    imp = float(ds.impact_count.sum()) / n / periods
    stuck = float((ds.stick_time.sum("section") > 0).mean())
    T = ds.attrs["forcing_period"]
    # accuracy at this step: sections against the core simulator at tight tolerance
    err = 0.0
    for i in range(4):
        ref = sr.simulate(model, exc, barrier=bar, y0=y0[i], t_span=(0.0, periods * T),
                          t_eval=T * np.arange(periods + 1), rtol=1e-11, atol=1e-13)
        err = max(err, float(np.max(np.abs(ds.roll_angle[i].values - ref.phi))))
    print(f"\nensemble RK4 (lockstep, {ensemble.kernel_lanes()} lanes, fixed step T/{nsub}, T = {T:.3f} s = 12 wave "
          f"periods) on the tank case, barrier -20 deg:")
    print(f"  {n} trajectories x {periods} forcing periods: {t:.3f} s; {imp:.1f} impacts per trajectory-period, "
          f"{100 * stuck:.0f} % of trajectories stick at some time; every event located")
    print(f"  sections within {err:.1e} rad of the core simulator (rtol 1e-11)")
    print(f"  throughput on {nt} cores: {rate:.3e} RK4 steps/s; on 1 core: {rate1:.3e} RK4 steps/s")
    print(f"  = {rate * FLOPS_PER_RK4_STEP / 1e9:.1f} GFLOP/s at {FLOPS_PER_RK4_STEP} flop/step "
          f"= {100 * rate * FLOPS_PER_RK4_STEP / peak:.1f} % of the measured peak (target >= 15 %)")
    print(f"  target 3e8 steps/s on two current cores: reached {rate / 3e8:.2f} of it")
    return nsub / rate1, T  # core-seconds per trajectory-period


def versus_solve_ivp(t_ens_core_per_traj_period, T, nt):
    model, exc, bar = tank()
    starts = [(0.1, 0.0), (0.3, -1.0), (-0.2, 1.5)]
    t0 = time.perf_counter()
    for y in starts:
        solve_ivp_loop.run(model, exc, bar, y, (0.0, T), rtol=1e-8, atol=1e-10)
    t_ivp = (time.perf_counter() - t0) / len(starts)
    ratio = t_ivp / t_ens_core_per_traj_period
    print(f"\nsolve_ivp RK45 event-and-restart loop (rtol 1e-8, atol 1e-10, as the core simulator's default), "
          f"one trajectory over one forcing period: {t_ivp * 1e3:.1f} ms")
    print(f"  ensemble on 1 core: {t_ens_core_per_traj_period * 1e3:.4f} ms per trajectory-period")
    print(f"  ratio per core: {ratio:.0f}x (target >= 3000x); wall clock on {nt} cores vs one solve_ivp loop: "
          f"about {ratio * nt:.0f}x")


def smooth_case():
    base = Scenario.load(EXAMPLES / "tank_no_barrier.toml").build()[0]
    model = base.with_params(coulomb=0.0)
    exc = sr.WaveExcitation([sr.WaveComponent(0.16, 4.8)])
    return model, exc


def versus_pynamicalsys(nt):
    model, exc = smooth_case()
    T = 2 * math.pi / 4.8
    steps, periods, n_side = 128, 40, 60
    phi, dphi = (-1.3, 1.3, n_side), (-4.0, 4.0, n_side)
    print(f"\npynamicalsys comparison: smooth forced roll (tank model without friction and barrier, one wave "
          f"component at 4.8 rad/s), {n_side}x{n_side} grid, RK4 step T/{steps}, {periods} periods:")
    try:
        from pynamicalsys import ContinuousDynamicalSystem
    except ImportError as err:
        print(f"  pynamicalsys not available ({err}); pip install pynamicalsys to run this part")
        return
    h = exc.harmonics(model)
    c = model.polynomial()
    params = np.array([model.linear_damping, model.quadratic_damping, h[0, 0], h[0, 1], h[0, 2], *c])

    @njit
    def roll(t, u, p):
        x, v = u[0], u[1]
        g = 0.0
        for k in range(p.size - 1, 4, -1):
            g = g * x + p[k]
        return np.array([v, p[2] * np.sin(p[3] * t + p[4]) - g - p[0] * v - p[1] * v * abs(v)])

    dyn = ContinuousDynamicalSystem(equations_of_motion=roll, system_dimension=2, parameters=params)
    dyn.integrator("rk4", time_step=T / steps)
    pp, vv = np.meshgrid(np.linspace(*phi), np.linspace(*dphi))
    u = np.column_stack([pp.ravel(), vv.ravel()])
    keep = 10
    call = lambda uu: dyn.basin_of_attraction(uu, num_intersections=keep, transient_time=(periods - keep) * T,
                                              map_type="SM", sampling_time=T, eps=0.05)
    call(u[:8])
    t_p, lab_p = best(lambda: call(u), repeat=1)
    kw = dict(phi=phi, dphi=dphi, periods=periods, steps_per_period=steps)
    basins.compute(model, exc, phi=(-1, 1, 4), dphi=(-1, 1, 4), periods=2, steps_per_period=steps)
    t_s, ds = best(lambda: basins.compute(model, exc, **kw), repeat=2)
    t_full, _ = best(lambda: basins.compute(model, exc, **kw, early_termination=False), repeat=1)
    ours = ds.label.values.ravel()
    # DBSCAN clusters: the ones centred beyond the vanishing angle are capsized motions
    theirs = np.full(ours.shape, -9)
    # map each DBSCAN cluster to the label of ours it overlaps most (its capsized clusters lie near +-pi)
    cap = model.vanishing_angle
    for k in np.unique(lab_p):
        sel = lab_p == k
        vals, cnt = np.unique(ours[sel], return_counts=True)
        theirs[sel] = vals[np.argmax(cnt)]
    agree = float((theirs == ours).mean())
    n_cap_ours = float((ours == -1).mean())
    print(f"  pynamicalsys basin_of_attraction (RK4, DBSCAN of section centroids): {t_p:.2f} s, "
          f"{len(np.unique(lab_p))} clusters")
    print(f"  shiproll basins.compute (lockstep RK4, early termination, events located): {t_s:.3f} s, "
          f"{ds.sizes['attractor']} attractors, capsize fraction {n_cap_ours:.3f} (vanishing angle {cap:.3f} rad)")
    print(f"  maps agree on {100 * agree:.2f} % of cells (target >= 98 %; clusters matched to labels by majority)")
    print(f"  ratio {t_p / t_s:.1f}x faster (target >= 50x); without early termination "
          f"({t_full:.3f} s, every cell all {periods} periods) {t_p / t_full:.1f}x")


def early_termination_gain():
    model, exc, bar = tank()
    kw = dict(phi=(bar.angle, math.radians(60), 48), dphi=(-3.0, 3.0, 48), periods=12)
    basins.compute(model, exc, bar, phi=(bar.angle, 0.5, 4), dphi=(-1, 1, 4), periods=2)
    t_on, on = best(lambda: basins.compute(model, exc, bar, **kw), repeat=1)
    t_off, off = best(lambda: basins.compute(model, exc, bar, **kw, early_termination=False), repeat=1)
    agree = float((on.label.values == off.label.values).mean())
    print(f"\nearly termination, tank case with barrier, 48x48 cells, up to 12 forcing periods "
          f"({12 * on.attrs['forcing_period']:.0f} s) per cell:")
    print(f"  mean periods per cell {float(on.periods_run.mean()):.2f} with, {float(off.periods_run.mean()):.2f} without")
    print(f"  {t_on:.2f} s with, {t_off:.2f} s without: gain {t_off / t_on:.1f}x; labels agree on {100 * agree:.1f} % of cells")


if __name__ == "__main__":
    print(f"shiproll {sr.__version__}, numba {numba.__version__}, threading layer on {os.cpu_count()} CPUs")
    peak, nt = peak_rate()
    per, T = throughput(peak, nt)
    versus_solve_ivp(per, T, nt)
    versus_pynamicalsys(nt)
    early_termination_gain()
