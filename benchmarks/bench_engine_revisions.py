"""The engine before and after a change, measured side by side in one run.

Run: python benchmarks/bench_engine_revisions.py [--base REV] [--rounds N]

``REV`` (default: the last commit before the shared contact module) is checked out into a temporary
git worktree; each round runs the same cases once with that tree's ``src`` and once with this tree's,
in fresh processes (each tree with its own numba cache, compiled before timing), and the best time of
each over the rounds is compared. The cases are defined here, not read from scenario files, so both
revisions integrate exactly the same problems:

* ``simulate``: one trajectory of the tank model (capsize angle 82 deg, dry friction) in two-component
  waves against a barrier at -20 deg, 200 forcing periods, rtol 1e-8 (what ``bench_simulate.py`` times);
* ``chatter``: a ship pressed onto the barrier by a harmonic moment, constant e = 0.7, 40 s;
* ``ensemble``: 4096 trajectories of the same tank case, 4 common periods of the two wave components
  (15.7 s, 1664 RK4 steps each), lockstep RK4 on all cores (what ``bench_ensemble.py`` times), as RK4
  steps per second.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_BASE = "01517e3"  # the engine before engine/contact.py (an earlier release of this package)

CASES = r'''
import json, math, sys, time
import numpy as np
import shiproll as sr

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
run = lambda: sr.simulate(model, waves, barrier=floe, y0=(0.0, 0.0), t_span=(0.0, 200 * T), rtol=1e-8, atol=1e-10)
run()
res["simulate"], r = best(run, 7)
res["simulate_impacts"] = len(r.impacts)
chat = lambda: sr.simulate(sr.RollModel(0.5), sr.HarmonicMoment(-5.0, 0.5), barrier=sr.Barrier(-0.1, 0.7),
                           y0=(0.0, 0.0), t_span=(0.0, 40.0))
chat()
res["chatter"], r = best(chat, 7)
rng = np.random.default_rng(0)
y0 = np.column_stack([rng.uniform(-0.3, 1.2, 4096), rng.uniform(-3, 3, 4096)])
ens = lambda: sr.ensemble.run(model, waves, floe, y0=y0, periods=4)  # 1664 RK4 steps per 15.7 s period
ens()
t_ens, ds = best(ens, 3)
steps = float(ds.periods_run.sum()) * ds.attrs["steps_per_period"][0]
res["ensemble"] = t_ens
res["ensemble_steps_per_s"] = steps / t_ens
print("RESULT " + json.dumps(res))
'''


def run_case(src: Path, cache: Path) -> dict:
    env = dict(os.environ, PYTHONPATH=str(src), NUMBA_CACHE_DIR=str(cache))
    out = subprocess.run([sys.executable, "-c", CASES], env=env, capture_output=True, text=True, check=True)
    line = [x for x in out.stdout.splitlines() if x.startswith("RESULT ")][-1]
    return json.loads(line[len("RESULT "):])


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--base", default=DEFAULT_BASE, help="git revision to compare against")
    ap.add_argument("--rounds", type=int, default=3, help="alternating rounds (best of each is kept)")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        tree = Path(tmp) / "base"
        subprocess.run(["git", "-C", str(ROOT), "worktree", "add", "--detach", "-q", str(tree), args.base], check=True)
        try:
            runs = {"base": [], "this": []}
            for k in range(args.rounds):
                for name, src in (("base", tree / "src"), ("this", ROOT / "src")):
                    runs[name].append(run_case(src, Path(tmp) / f"cache-{name}"))
        finally:
            subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force", str(tree)], check=True)
    best = {name: {key: (max if key.endswith("_per_s") else min)(r[key] for r in rs) for key in rs[0]}
            for name, rs in runs.items()}
    b, t = best["base"], best["this"]
    print(f"engine at {args.base} (base) against this tree, best of {args.rounds} alternating rounds")
    print(f"  simulate, tank case, 200 periods   base {b['simulate'] * 1e3:8.2f} ms   this {t['simulate'] * 1e3:8.2f} ms"
          f"   this/base {t['simulate'] / b['simulate']:.3f}   (impacts {b['simulate_impacts']} / {t['simulate_impacts']})")
    print(f"  simulate, chattering into a stick  base {b['chatter'] * 1e3:8.2f} ms   this {t['chatter'] * 1e3:8.2f} ms"
          f"   this/base {t['chatter'] / b['chatter']:.3f}")
    print(f"  ensemble, 4096 x 4 x 1664 steps    base {b['ensemble_steps_per_s']:.3e} steps/s   this "
          f"{t['ensemble_steps_per_s']:.3e} steps/s   this/base {t['ensemble_steps_per_s'] / b['ensemble_steps_per_s']:.3f}")


if __name__ == "__main__":
    main()
