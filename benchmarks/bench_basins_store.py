"""Peak memory and time of basin maps with and without a Zarr store.

Run: ``python benchmarks/bench_basins_store.py [--sizes 1000 2000] [--periods 3]``

Each case runs in a fresh process (so peak resident memory is its own): a warm-up map loads the
compiled kernels, then the timed map. The two paths run alternately ``--repeat`` times and the fastest
run of each counts (the least disturbed by other load); peak memory is the largest seen. Printed per grid size, side by side: time and peak memory of
the in-memory path and of the store path, their ratio, and the store path's peak memory above the
warmed-up process (the part that grows with the grid). Periods are kept small (a few forcing periods,
32 RK4 steps each) so the whole run takes minutes; with so few periods almost every cell ends its
time undecided, which is the worst case of the merge (every cell a candidate).
"""

import argparse
import json
import os
import subprocess
import sys
import tempfile

CHILD = r"""
import json, os, resource, shutil, sys, time
import shiproll as sr
from shiproll import basins

n, periods, mode, where = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3], sys.argv[4]
m = sr.RollModel.from_capsize_angle(1.0, 1.2, zeta=0.1)
exc = sr.HarmonicMoment(0.12, 0.9)
kw = dict(periods=periods, steps_per_period=32, seeds=4, tile=128)
basins.compute(m, exc, phi=(-1.3, 1.3, 32), dphi=(-1.2, 1.2, 32), **kw,
               store=None if mode == "memory" else os.path.join(where, "warm.zarr"))
def rss_mb():
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024
base = rss_mb()
t = time.perf_counter()
ds = basins.compute(m, exc, phi=(-1.3, 1.3, n), dphi=(-1.2, 1.2, n), **kw,
                    store=None if mode == "memory" else os.path.join(where, "big.zarr"))
frac = ds.fraction.values.tolist()
elapsed = time.perf_counter() - t
peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
print(json.dumps({"time": elapsed, "peak": peak, "base": base, "fraction": frac}))
"""


def run(n, periods, mode):
    with tempfile.TemporaryDirectory() as where:
        out = subprocess.run([sys.executable, "-c", CHILD, str(n), str(periods), mode, where], capture_output=True,
                             text=True, check=True, env=os.environ)
    return json.loads(out.stdout.strip().splitlines()[-1])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--sizes", type=int, nargs="+", default=[1000, 2000])
    ap.add_argument("--periods", type=int, default=3)
    ap.add_argument("--repeat", type=int, default=3, help="runs of each path, alternating (the fastest counts)")
    args = ap.parse_args()
    print(f"basin maps of n x n cells, {args.periods} forcing periods x 32 RK4 steps, tiles of 128 x 128, "
          f"{os.cpu_count()} cores; fastest of {args.repeat} alternating runs (load average at the start "
          f"{os.getloadavg()[0]:.1f})")
    print(f"{'cells':>11} | {'memory: s':>9} {'peak MB':>8} | {'store: s':>9} {'peak MB':>8} {'above warm':>10} | "
          f"{'time store/memory':>17} | same fractions")
    for n in args.sizes:
        mems, stos = [], []
        for _ in range(args.repeat):
            mems.append(run(n, args.periods, "memory"))
            stos.append(run(n, args.periods, "store"))
        mem = min(mems, key=lambda r: r["time"])
        sto = min(stos, key=lambda r: r["time"])
        peak = max(r["peak"] for r in stos)
        above = max(r["peak"] - r["base"] for r in stos)
        same = all(r["fraction"] == mems[0]["fraction"] for r in mems + stos)
        print(f"{n:>5}x{n:<5} | {mem['time']:9.2f} {max(r['peak'] for r in mems):8.0f} | {sto['time']:9.2f} "
              f"{peak:8.0f} {above:10.0f} | {sto['time'] / mem['time']:17.2f} | {same}", flush=True)


if __name__ == "__main__":
    main()
