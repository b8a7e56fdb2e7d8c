"""Benchmark of coupled motions in the time domain. Run: python benchmarks/bench_cummins.py [--rounds 5]

A box barge (10 x 4 m, draught 1 m, 184 wetted panels with a lid) free in sway, heave and roll, its Cummins model from
the hull (memory fitted to 40 BEM frequencies), the large-angle GZ and Ikeda's viscous damping, in a regular beam wave
of 5 cm at the roll resonance, 1000 s at rtol 1e-6, atol 1e-9 (engineering tolerances). Side by side in one run,
the fastest of several alternating rounds:

1. ``sr.coupled.simulate`` (compiled): the coupled run;
2. ``sr.simulate`` (the 1-dof engine) on roll alone, the same roll model per effective roll inertia under the roll
   component of the same wave;
3. ``scipy.integrate.solve_ivp`` (RK45, the same tolerances) on the same coupled equations, the right-hand side in
   numpy (the matrices of the compiled run, the GZ curve by the model's own interpolant).

Printed: the times, their ratios, and the largest difference of the roll angle between 1 and 3.
"""

from __future__ import annotations

import argparse
import logging
import math
import tempfile
import time

import numpy as np


def build():
    from shiproll.hull import Hull, cummins_model

    logging.getLogger("capytaine").setLevel(logging.ERROR)
    box = Hull.box(10.0, 4.0, 3.0, draught=1.0, n=(10, 6, 4))
    with tempfile.TemporaryDirectory() as cache:
        return cummins_model(box, kg=1.0, kxx=1.6, omegas=np.linspace(0.1, 4.0, 40), cache_dir=cache,
                             progress=False)


def solve_ivp_run(model, forces, t_eval, rtol, atol):
    """The same equations through solve_ivp (no barrier, no friction: a smooth run)."""
    from scipy.integrate import solve_ivp

    from shiproll.coupled.simulate import pack

    sys, lin = pack(model, forces)
    P, Q, R = lin[:3]
    Wc, Ws, wq, wo = lin[8:]
    Am, Bm, _ = model.memory.matrices()          # the dense realisation, as one would write it in numpy
    n = len(model.dofs)
    r = model.roll_index
    roll = model.roll_model()
    c1, a = roll.linear_damping, roll.quadratic_damping

    def rhs(t, y):
        x, v, z = y[:n], y[n:2 * n], y[2 * n:]
        acc = Wc @ np.cos(wo * t) + Ws @ np.sin(wo * t) - P @ x - Q @ v - R @ z
        a_roll = -float(roll.restoring_moment(x[r])) - c1 * v[r] - a * v[r] * abs(v[r])
        return np.concatenate([v, acc + wq * a_roll, Am @ z + Bm @ v])

    y0 = np.zeros(2 * n + Am.shape[0])
    return solve_ivp(rhs, (t_eval[0], t_eval[-1]), y0, t_eval=t_eval, rtol=rtol, atol=atol, method="RK45")


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=5, help="alternating rounds; the fastest of each is kept")
    args = parser.parse_args(argv)
    import shiproll as sr
    from shiproll.coupled import simulate

    model = build()
    w = model.natural_roll_frequency
    forces = model.regular_wave(0.05, w)
    t_end, rtol, atol = 1000.0, 1e-6, 1e-9
    t_eval = np.linspace(0.0, t_end, 20001)
    roll = model.roll_model()
    moment = forces.amplitude[0, model.roll_index]
    wave = sr.HarmonicMoment(abs(moment) / model.effective_roll_inertia, w, math.atan2(moment.real, moment.imag))
    simulate(model, forces, t_span=(0.0, 10.0), rtol=rtol, atol=atol)             # compile outside the timing
    sr.simulate(roll, wave, y0=(0.0, 0.0), t_span=(0.0, 10.0), rtol=rtol, atol=atol, scheme="dopri5")
    best = {"coupled": math.inf, "1-dof": math.inf, "solve_ivp": math.inf}
    ref = None
    for _ in range(max(1, args.rounds)):
        t0 = time.perf_counter()
        res = simulate(model, forces, t_span=(0.0, t_end), t_eval=t_eval, rtol=rtol, atol=atol)
        best["coupled"] = min(best["coupled"], time.perf_counter() - t0)
        t0 = time.perf_counter()
        sr.simulate(roll, wave, y0=(0.0, 0.0), t_span=(0.0, t_end), t_eval=t_eval, rtol=rtol, atol=atol,
                    scheme="dopri5")
        best["1-dof"] = min(best["1-dof"], time.perf_counter() - t0)
        if ref is None or args.rounds > 1:
            t0 = time.perf_counter()
            ref = solve_ivp_run(model, forces, t_eval, rtol, atol)
            best["solve_ivp"] = min(best["solve_ivp"], time.perf_counter() - t0)
    n_states = 2 * len(model.dofs) + model.memory.order
    print(f"coupled {', '.join(model.dofs)} with {model.memory.order} memory states ({n_states} states), "
          f"{t_end:g} s in a regular wave of 5 cm at {w:.3f} rad/s, rtol {rtol:g}, atol {atol:g}; fastest of "
          f"{args.rounds} alternating rounds:")
    print(f"  sr.coupled.simulate     {best['coupled']:8.3f} s   ({res.counters[1]} steps, roll amplitude "
          f"{math.degrees(np.abs(res.phi[-2000:]).max()):.2f} deg)")
    print(f"  sr.simulate, roll alone {best['1-dof']:8.3f} s   coupled / 1-dof {best['coupled'] / best['1-dof']:.1f}x")
    print(f"  solve_ivp (RK45, numpy) {best['solve_ivp']:8.3f} s   solve_ivp / coupled "
          f"{best['solve_ivp'] / best['coupled']:.0f}x; largest roll difference "
          f"{np.abs(ref.y[model.roll_index] - res.phi).max():.2e} rad")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
