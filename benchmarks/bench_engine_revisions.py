"""The engine before and after a change, measured side by side in one run.

Run: python benchmarks/bench_engine_revisions.py [--base REV ...] [--rounds N] [--cases NAME ...]

Each ``REV`` (default: the last commit before the shared contact module) is checked out into a temporary
git worktree; each round runs the same cases once with every base tree's ``src`` and once with this tree's,
alternating, in fresh processes (each tree with its own numba cache, compiled before timing), and the
best figure of each tree over the rounds is compared (fastest time, highest rate). The cases are defined
here, not read from scenario files, so every revision integrates exactly the same problems:

* ``simulate``: one trajectory of the tank model (capsize angle 82 deg, dry friction) in two-component
  waves against a barrier at -20 deg, 200 forcing periods, rtol 1e-8 (what ``bench_simulate.py`` times),
  with every step as output and with output every 5 ms, and the same trajectory by a ``solve_ivp`` DOP853
  event-and-restart loop (``solve_ivp_loop.py``, run in a process of this tree, the same for every column);
* ``chatter``: a ship pressed onto the barrier by a harmonic moment, constant e = 0.7, 40 s;
* ``ensemble``: 4096 trajectories of the same tank case, 4 common periods of the two wave components
  (15.7 s, 1664 RK4 steps each), lockstep RK4 on all cores (what ``bench_ensemble.py`` times), as RK4
  steps per second;
* ``basins``: a basin map of 120 x 120 cells, 50 periods at RK4 T/128, smooth forced roll (the tank model
  without friction and barrier, one wave component at 4.8 rad/s: ``bench_ensemble.py``'s comparison with
  pynamicalsys), and the share of its cells that agree with the same map by the core simulator at rtol
  1e-10 (computed once, with this tree); pynamicalsys' ``basin_of_attraction`` on the same grid where it is
  installed;
* ``seaway``: 64 one-hour realisations of ``bench_seaway.py``'s ship (Hs 7 m, Tp 14 s) by
  ``sr.seaway.run`` on one numba thread and on all, as realisation-hours per second and the speed-up;
* ``cold``: ``shiproll simulate benchmarks/bench_case.toml`` with an empty numba cache (wall time of the
  command; the second, warm run is printed too).
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_BASE = "01517e3"  # the engine before engine/contact.py (an earlier release of this package)
ALL = ("simulate", "chatter", "ensemble", "basins", "seaway", "cold")

CASES = r'''
import json, math, sys, time
import numpy as np
import numba
import shiproll as sr

wanted = set(sys.argv[1].split(","))
ref_path = sys.argv[2]

def best(fn, repeat):
    out = None
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return min(times), out

model = sr.RollModel.from_capsize_angle(4.2, math.radians(82), zeta=0.14, quadratic_damping=0.05, coulomb=0.84)
waves = sr.WaveExcitation([sr.WaveComponent(0.16, 4.8), sr.WaveComponent(0.05, 5.2, math.radians(60))])
floe = sr.Barrier(math.radians(-20), 0.73)
T = 2 * math.pi / 4.8
res = {}
if "simulate" in wanted:
    run = lambda: sr.simulate(model, waves, barrier=floe, y0=(0.0, 0.0), t_span=(0.0, 200 * T), rtol=1e-8, atol=1e-10)
    run()
    res["simulate"], r = best(run, 7)
    res["simulate_impacts"] = len(r.impacts)
    res["simulate_nfev"] = int(r.nfev)
    # the same with output times (every 5 ms, as the command line writes it): where the scheme may change
    t_out = np.arange(0.0, 200 * T, 0.005)
    run_out = lambda: sr.simulate(model, waves, barrier=floe, y0=(0.0, 0.0), t_span=(0.0, 200 * T), t_eval=t_out,
                                  rtol=1e-8, atol=1e-10)
    run_out()
    res["simulate_teval"], r = best(run_out, 7)
    res["simulate_teval_nfev"] = int(r.nfev)
if "chatter" in wanted:
    chat = lambda: sr.simulate(sr.RollModel(0.5), sr.HarmonicMoment(-5.0, 0.5), barrier=sr.Barrier(-0.1, 0.7),
                               y0=(0.0, 0.0), t_span=(0.0, 40.0))
    chat()
    res["chatter"], r = best(chat, 7)
if "ensemble" in wanted:
    rng = np.random.default_rng(0)
    y0 = np.column_stack([rng.uniform(-0.3, 1.2, 4096), rng.uniform(-3, 3, 4096)])
    ens = lambda: sr.ensemble.run(model, waves, floe, y0=y0, periods=4)  # 1664 RK4 steps per 15.7 s period
    ens()
    t_ens, ds = best(ens, 3)
    res["ensemble"] = t_ens
    res["ensemble_steps_per_s"] = float(ds.periods_run.sum()) * ds.attrs["steps_per_period"][0] / t_ens
if "basins" in wanted:
    from shiproll import basins
    smooth = sr.RollModel.from_capsize_angle(4.2, math.radians(82), zeta=0.14, quadratic_damping=0.05)
    one = sr.WaveExcitation([sr.WaveComponent(0.16, 4.8)])
    kw = dict(phi=(-1.3, 1.3, 120), dphi=(-4.0, 4.0, 120), periods=50)
    basins.compute(smooth, one, phi=(-1, 1, 4), dphi=(-1, 1, 4), periods=2, steps_per_period=128)
    res["basins"], ds = best(lambda: basins.compute(smooth, one, **kw, steps_per_period=128), 3)
    res["basins_agree"] = float((ds.label.values == np.load(ref_path)).mean())
if "seaway" in wanted:
    from shiproll.scenario import Scenario
    sc = Scenario.from_dict({"model": {"omega_n": 0.45, "zeta": 0.03, "quadratic_damping": 0.1,
                                       "capsize_angle_deg": 50}, "simulation": {"t_end": 1.0}})
    case = sr.seaway.DeadShip(sc.model.build(), sr.seaway.SeaState(hs=7.0, tp=14.0))
    sea = lambda: sr.seaway.run(case, exposure=3600.0, realisations=64, seed=1, angles=[math.radians(30.0)])
    sr.seaway.run(case, exposure=60.0, realisations=2, seed=0)
    nt = numba.config.NUMBA_NUM_THREADS
    rates = {}
    for threads in (1, nt, 1, nt):
        numba.set_num_threads(threads)
        t, ds = best(sea, 1)
        rates[threads] = max(rates.get(threads, 0.0), 64.0 / t)
    numba.set_num_threads(nt)
    res["seaway_one_per_s"] = rates[1]
    res["seaway_all_per_s"] = rates[nt]
    res["seaway_threads"] = nt
    res["seaway_peak"] = float(ds.peak_roll_angle.max())
print("RESULT " + json.dumps(res))
'''

REFERENCE = r'''
import json, math, sys, time
sys.path.insert(0, sys.argv[1])
import shiproll as sr
import solve_ivp_loop
model = sr.RollModel.from_capsize_angle(4.2, math.radians(82), zeta=0.14, quadratic_damping=0.05, coulomb=0.84)
waves = sr.WaveExcitation([sr.WaveComponent(0.16, 4.8), sr.WaveComponent(0.05, 5.2, math.radians(60))])
floe = sr.Barrier(math.radians(-20), 0.73)
T = 2 * math.pi / 4.8
t0 = time.perf_counter()
n_imp, nfev = solve_ivp_loop.run(model, waves, floe, (0.0, 0.0), (0.0, 200 * T), 1e-8, 1e-10, method="DOP853")
print("RESULT " + json.dumps({"ivp": time.perf_counter() - t0, "ivp_impacts": n_imp, "ivp_nfev": nfev}))
'''

BASIN_REFERENCE = r'''
import math, sys
import numpy as np
import shiproll as sr
from shiproll import basins
smooth = sr.RollModel.from_capsize_angle(4.2, math.radians(82), zeta=0.14, quadratic_damping=0.05)
one = sr.WaveExcitation([sr.WaveComponent(0.16, 4.8)])
ds = basins.compute(smooth, one, phi=(-1.3, 1.3, 120), dphi=(-4.0, 4.0, 120), periods=50, method="adaptive",
                    rtol=1e-10, atol=1e-12)
np.save(sys.argv[1], ds.label.values)
'''''


def _result(out):
    line = [x for x in out.stdout.splitlines() if x.startswith("RESULT ")][-1]
    return json.loads(line[len("RESULT "):])


def run_case(src: Path, cache: Path, cases, ref: Path) -> dict:
    env = dict(os.environ, PYTHONPATH=str(src), NUMBA_CACHE_DIR=str(cache))
    out = subprocess.run([sys.executable, "-c", CASES, ",".join(cases), str(ref)], env=env, capture_output=True,
                         text=True)
    if out.returncode != 0:
        print(f"  ({src.parent.name}: {out.stderr.strip().splitlines()[-1] if out.stderr.strip() else 'failed'})")
        return {}
    return _result(out)


def run_reference() -> dict:
    env = dict(os.environ, PYTHONPATH=str(ROOT / "src"))
    out = subprocess.run([sys.executable, "-c", REFERENCE, str(ROOT / "benchmarks")], env=env, capture_output=True,
                         text=True, check=True)
    return _result(out)


def cold_start(src: Path) -> dict:
    """Wall time of ``shiproll simulate`` with an empty numba cache, then warm."""
    exe = shutil.which("shiproll") or str(Path(sys.executable).with_name("shiproll"))
    res = {}
    with tempfile.TemporaryDirectory() as cache, tempfile.TemporaryDirectory() as out:
        env = dict(os.environ, PYTHONPATH=str(src), NUMBA_CACHE_DIR=cache)
        for key in ("cold", "warm"):
            t0 = time.perf_counter()
            r = subprocess.run([exe, "simulate", str(ROOT / "benchmarks" / "bench_case.toml"), "-o", out], env=env,
                               capture_output=True)
            if r.returncode != 0:
                return {}
            res[key] = time.perf_counter() - t0
    return res


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--base", action="append", help=f"git revision to compare against (repeatable; default {DEFAULT_BASE})")
    ap.add_argument("--rounds", type=int, default=3, help="alternating rounds (the best of each tree is kept)")
    ap.add_argument("--cases", nargs="+", default=list(ALL), choices=ALL, help="which cases to run")
    args = ap.parse_args()
    bases = args.base or [DEFAULT_BASE]
    kernel_cases = [c for c in args.cases if c != "cold"]
    names = [f"base {b}" for b in bases] + ["this"]
    runs = {name: [] for name in names}
    ivp = []
    with tempfile.TemporaryDirectory() as tmp:
        trees = {}
        for b in bases:
            tree = Path(tmp) / f"base-{b}"
            subprocess.run(["git", "-C", str(ROOT), "worktree", "add", "--detach", "-q", str(tree), b], check=True)
            trees[f"base {b}"] = tree / "src"
        trees["this"] = ROOT / "src"
        ref = Path(tmp) / "basin_reference.npy"
        if "basins" in args.cases:  # the map by the core simulator at rtol 1e-10, once, with this tree
            subprocess.run([sys.executable, "-c", BASIN_REFERENCE, str(ref)], check=True,
                           env=dict(os.environ, PYTHONPATH=str(ROOT / "src")))
        try:
            for k in range(args.rounds):
                order = names if k % 2 == 0 else names[::-1]
                for name in order:
                    r = run_case(trees[name], Path(tmp) / f"cache-{name.replace(' ', '-')}", kernel_cases, ref) \
                        if kernel_cases else {}
                    if "cold" in args.cases:
                        r.update(cold_start(trees[name]))
                    runs[name].append(r)
                if "simulate" in args.cases:
                    ivp.append(run_reference())
        finally:
            for b in bases:
                subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force", str(Path(tmp) / f"base-{b}")],
                               check=True)
    best = {}
    for name, rs in runs.items():
        keys = set().union(*rs) if rs else set()
        best[name] = {key: (max if key.endswith("_per_s") or key.endswith("agree") else min)(r[key] for r in rs if key in r)
                      for key in keys}
    print(f"best of {args.rounds} alternating rounds; {os.cpu_count()} CPUs, numba threads "
          f"{os.environ.get('NUMBA_NUM_THREADS', 'default')}; {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}")
    width = max(len(n) for n in names)

    def row(title, fmt, key, lower_is_better=True):
        print(f"  {title}")
        this = best["this"].get(key)
        for name in names:
            v = best[name].get(key)
            if v is None:
                print(f"    {name:<{width}}  -")
                continue
            rel = ""
            if name != "this" and this is not None and v:
                rel = f"   this is {v / this if lower_is_better else this / v:.2f}x faster"
            print(f"    {name:<{width}}  {fmt(v)}{rel}")

    if "simulate" in args.cases:
        row("one trajectory, tank case, 200 periods with impacts, rtol 1e-8", lambda v: f"{v * 1e3:8.2f} ms", "simulate")
        t_ivp = min(r["ivp"] for r in ivp)
        print(f"    solve_ivp DOP853 event-and-restart loop: {t_ivp:.3f} s ({ivp[0]['ivp_impacts']} impacts, "
              f"{ivp[0]['ivp_nfev']} evaluations; engine impacts {best['this'].get('simulate_impacts')}, "
              f"evaluations {best['this'].get('simulate_nfev')})")
        for name in names:
            if "simulate" in best[name]:
                print(f"    {name:<{width}}  {t_ivp / best[name]['simulate']:7.1f}x faster than the solve_ivp loop")
        row("the same with output every 5 ms", lambda v: f"{v * 1e3:8.2f} ms", "simulate_teval")
        for name in names:
            b = best[name]
            if "simulate_teval" in b:
                print(f"    {name:<{width}}  {t_ivp / b['simulate_teval']:7.1f}x faster than the solve_ivp loop; "
                      f"{b['simulate_teval_nfev']} evaluations")
    if "chatter" in args.cases:
        row("chattering into a stick, 40 s", lambda v: f"{v * 1e3:8.3f} ms", "chatter")
    if "ensemble" in args.cases:
        row("lockstep RK4 ensemble, 4096 x 4 x 1664 steps, all cores", lambda v: f"{v:.3e} RK4 steps/s",
            "ensemble_steps_per_s", lower_is_better=False)
    if "basins" in args.cases:
        row("basin map 120 x 120, 50 periods, RK4 T/128, smooth forced roll", lambda v: f"{v:8.3f} s", "basins")
        for name in names:
            if "basins_agree" in best[name]:
                print(f"    {name:<{width}}  cells agreeing with the core simulator at rtol 1e-10: "
                      f"{100 * best[name]['basins_agree']:.2f} %")
        try:
            import pynamicalsys  # noqa: F401
            print("    pynamicalsys: see bench_ensemble.py for its basin_of_attraction on this case")
        except ImportError:
            print("    pynamicalsys is not installed here: no ratio against its basin_of_attraction")
    if "seaway" in args.cases:
        row("seaway, 64 one-hour realisations, realisations per second on all numba threads",
            lambda v: f"{v:8.2f} /s", "seaway_all_per_s", lower_is_better=False)
        for name in names:
            b = best[name]
            if "seaway_one_per_s" in b:
                print(f"    {name:<{width}}  one thread {b['seaway_one_per_s']:.2f} /s, {b['seaway_threads']} threads "
                      f"{b['seaway_all_per_s']:.2f} /s: speed-up {b['seaway_all_per_s'] / b['seaway_one_per_s']:.2f}; "
                      f"peak roll {b['seaway_peak']:.6f} rad")
    if "cold" in args.cases:
        row("shiproll simulate benchmarks/bench_case.toml, empty numba cache", lambda v: f"{v:8.2f} s", "cold")
        row("the same, warm", lambda v: f"{v:8.2f} s", "warm")


if __name__ == "__main__":
    main()
