"""Identification: calibration of the reported standard errors over many seeded records, and timings.

For each case a record is simulated with known coefficients, noise (5e-5 rad) and quantisation (8.7e-5 rad, like
the KVLCC2 encoder), identified, and the z-score ``(fitted - truth) / stderr`` of every coefficient kept. Honest
standard errors give z-scores with a standard deviation near 1 and about 95 % of them within 2.

Usage::

    python benchmarks/bench_identify.py [--seeds 20]
"""

from __future__ import annotations

import argparse
import math
import time

import numpy as np

import shiproll as sr
from shiproll.identify._simfit import model_value
from shiproll.identify.synthetic import decay_record, measured, wave_record

DECAY = sr.RollModel(2.5, zeta=0.01, quadratic_damping=0.1)
TANK = sr.RollModel.from_capsize_angle(4.2, math.radians(82), zeta=0.14, quadratic_damping=0.05, coulomb=0.84)
COMPONENTS = [sr.WaveComponent(0.16, 4.8), sr.WaveComponent(0.05, 5.2, math.radians(60))]


def decay_case(truth, kw, seed):
    t, phi = decay_record(truth, 0.17, release_time=2.003, t_end=40.0, offset=0.002, seed=seed)
    fit = sr.identify.roll_decay(t, phi, **kw)
    z = {n: (fit.params[n] - model_value(truth, n)) / fit.stderr[n] for n in fit.var_names
         if n in sr.identify._simfit.MODEL_UNITS}
    z["offset"] = (fit.params["offset"] - 0.002) / fit.stderr["offset"]
    return z


def forced_case(seed, propagate):
    t, eta = wave_record(COMPONENTS, t_end=20.0, dt=0.01, noise=0.003, quantum=0.001, seed=seed)
    waves = sr.identify.wave_components(t, eta, n=2)
    res = sr.simulate(TANK, sr.WaveExcitation(COMPONENTS), y0=(0.0, 0.0), t_span=(0.0, t[-1]), t_eval=t)
    phi = measured(res.phi, 5e-5, 8.7e-5, seed=seed)
    fit = sr.identify.forced(t, phi, waves if propagate else waves.excitation(),
                             TANK.with_params(quadratic_damping=0.2, coulomb=0.5))
    return {k: (fit.params[k] - getattr(TANK, k)) / fit.stderr[k] for k in ("quadratic_damping", "coulomb")}


def wave_case(seed):
    t, eta = wave_record(COMPONENTS, t_end=60.0, mean=0.003, noise=0.005, quantum=0.001, seed=seed)
    fit = sr.identify.wave_components(t, eta, n=2)
    z = {}
    for k, c in enumerate(COMPONENTS, 1):
        for name in ("amplitude", "omega", "phase"):
            z[f"{name}_{k}"] = (fit.params[f"{name}_{k}"] - getattr(c, name)) / fit.stderr[f"{name}_{k}"]
    return z


def table(title, rows):
    names = list(rows[0])
    z = np.array([[r[n] for n in names] for r in rows])
    print(f"\n{title} ({len(rows)} seeds)")
    print(f"  {'parameter':18s} {'std(z)':>7s} {'max|z|':>7s} {'|z|<2':>6s}")
    for j, n in enumerate(names):
        print(f"  {n:18s} {z[:, j].std():7.2f} {np.abs(z[:, j]).max():7.2f} {np.mean(np.abs(z[:, j]) < 2):6.0%}")


def timings():
    t, phi = decay_record(DECAY, 0.17, release_time=2.003, t_end=40.0, offset=0.002, seed=0)
    sr.identify.roll_decay(t, phi)  # compile and warm up
    out = {}
    for label, kw in (("peaks only (refine=False)", dict(refine=False)), ("simulation fit", {})):
        start = time.perf_counter()
        for _ in range(5):
            fit = sr.identify.roll_decay(t, phi, **kw)
        out[label] = ((time.perf_counter() - start) / 5, fit.nfev)
    print("\nroll_decay on a 40 s record at 100 Hz (4000 samples), side by side in this run:")
    for label, (sec, nfev) in out.items():
        print(f"  {label:28s} {1e3 * sec:8.1f} ms  ({nfev} function evaluations)")
    ratio = out["simulation fit"][0] / out["peaks only (refine=False)"][0]
    print(f"  ratio simulation fit / peaks only: {ratio:.1f}")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=20)
    n = parser.parse_args(argv).seeds
    timings()
    cases = {"decay, linear + quadratic": (DECAY, {}),
             "decay, + Coulomb": (DECAY.with_params(coulomb=0.01), dict(parts=("linear", "quadratic", "coulomb"))),
             "decay, + cubic restoring": (DECAY.with_params(restoring={3: 3.0}), dict(restoring="cubic"))}
    for title, (truth, kw) in cases.items():
        table(title, [decay_case(truth, kw, s) for s in range(n)])
    table("wave components, 60 s gauge record", [wave_case(s) for s in range(n)])
    table("forced roll, waves identified from a 20 s gauge, their uncertainty propagated",
          [forced_case(s, True) for s in range(n)])
    table("forced roll, the same without propagation", [forced_case(s, False) for s in range(n)])


if __name__ == "__main__":
    main()
