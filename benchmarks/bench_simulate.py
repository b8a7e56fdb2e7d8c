"""Benchmark of the core simulator. Run: python benchmarks/bench_simulate.py

1. One trajectory of 200 forcing periods of the benchmark case (bench_case.toml: the tank model in moderate
   waves, barrier at -20 deg): the compiled
   engine against a solve_ivp event-and-restart loop at the same tolerance (JIT excluded).
2. Cold and warm start time of ``shiproll simulate`` (cold: an empty numba cache).
"""

import math
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import shiproll as sr
from shiproll.scenario import Scenario

sys.path.insert(0, str(Path(__file__).parent))
import solve_ivp_loop  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
SCENARIO = ROOT / "benchmarks" / "bench_case.toml"  # fixed case: tank model, moderate waves, barrier -20 deg


def best_of(fn, repeat):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return min(times), out


def trajectory_benchmark(rtol=1e-8, atol=1e-10):
    sc = Scenario.load(SCENARIO)
    model, exc, barrier, _ = sc.build()
    period = 2 * math.pi / sc.forcing_omega()
    span = (0.0, 200 * period)
    engine = lambda: sr.simulate(model, exc, barrier=barrier, y0=(0.0, 0.0), t_span=span, rtol=rtol, atol=atol)
    engine()  # JIT compile / load from cache
    t_eng, res = best_of(engine, 5)
    ref = lambda: solve_ivp_loop.run(model, exc, barrier, (0.0, 0.0), span, rtol, atol)
    t_ref, (n_imp, nfev) = best_of(ref, 1)
    print(f"trajectory: tank case, barrier -20 deg, 200 forcing periods ({span[1]:.1f} s), rtol={rtol:g}, atol={atol:g}")
    print(f"  shiproll engine        {t_eng * 1e3:9.2f} ms   impacts={len(res.impacts):4d}  rhs evals={res.nfev}")
    print(f"  solve_ivp RK45 loop    {t_ref * 1e3:9.2f} ms   impacts={n_imp:4d}  rhs evals={nfev}")
    print(f"  ratio                  {t_ref / t_eng:9.1f} x faster")
    return t_ref / t_eng


def cli_start_times(cold_runs=3):
    """Cold starts (each with a fresh, empty numba cache) alternating with warm ones; the fastest of each counts
    (the least disturbed by other load on a shared machine), every run is printed."""
    exe = shutil.which("shiproll") or str(Path(sys.executable).with_name("shiproll"))
    cold, warm = [], []
    for _ in range(cold_runs):
        with tempfile.TemporaryDirectory() as cache, tempfile.TemporaryDirectory() as out:
            env = dict(os.environ, NUMBA_CACHE_DIR=cache)
            cmd = [exe, "simulate", str(SCENARIO), "-o", out]
            for times in (cold, warm):
                t0 = time.perf_counter()
                subprocess.run(cmd, env=env, check=True, capture_output=True)
                times.append(time.perf_counter() - t0)
    print("shiproll simulate benchmarks/bench_case.toml (60 s of roll, NetCDF + JSON + 2 PNGs)")
    print(f"  cold start (empty numba cache)  {min(cold):6.2f} s   (runs: {', '.join(f'{x:.2f}' for x in cold)})")
    print(f"  warm start (cache filled)       {min(warm):6.2f} s   (runs: {', '.join(f'{x:.2f}' for x in warm)})")


if __name__ == "__main__":
    trajectory_benchmark()
    cli_start_times()
