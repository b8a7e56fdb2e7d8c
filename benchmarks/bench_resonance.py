"""Benchmark of the HERM sweep. Run: python benchmarks/bench_resonance.py

A 40-frequency sweep up and down (0.6 to 1.4 omega_n) of a harmonic moment m0 = 3 1/s^2 (peak roll about
22 deg near 3.9 rad/s) on the tank model of ``examples/tank_no_barrier.toml`` (omega_n 4.2 rad/s, zeta 0.14,
a 0.05 1/rad, dry friction M_f 0.84 1/s^2, capsize at 82 deg), rtol 1e-10, atol 1e-12 throughout:

1. ``sr.resonance.herm_sweep`` on the tank model as it is (compiled engine, Filippov dry friction with
   stick-slip events), after JIT: the time to compare with the 10 s target;
2. the ratio: the same sweep with ``scipy.integrate.solve_ivp`` (RK45, the same Dormand-Prince pair) written
   below, against ``herm_sweep``, both on the FRICTION-FREE tank model (M_f = 0), where the two integrate the
   same equation: the same blocks of whole cycles, the same steady-state test, the same carried-over state, the
   same tolerances and the same analysis of the last 4 cycles;
3. why not with friction: ``solve_ivp`` with a plain ``M_f * sign(phi')`` term crawls (the velocity chatters
   around zero while the ship should stick, at steps near round-off); it is given 20 s of wall time on the first
   4 cycles of one frequency and the simulated time it reached is printed.
"""

from __future__ import annotations

import math
import time
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp

import shiproll as sr
from shiproll.resonance._steady import SteadyRun, _cycle_stats, _steady_change, analyse
from shiproll.scenario import Scenario

ROOT = Path(__file__).resolve().parents[1]
SCENARIO = ROOT / "src" / "shiproll" / "examples" / "tank_no_barrier.toml"
MOMENT = 3.0                       # 1/s^2
N_OMEGA = 40
RTOL, ATOL = 1e-10, 1e-12
CYCLES, SPC, STEADY_RTOL, STEADY_ATOL, MAX_CYCLES = 4, 200, 1e-6, 1e-10, 400


def ivp_settle(model, m0, omega, y0):
    """run_to_steady of shiproll.resonance._steady, with solve_ivp and a sign() friction term."""
    c = model.polynomial()[::-1]                     # highest power first, for Horner
    c1, qa, mf = model.linear_damping, model.quadratic_damping, model.coulomb

    def rhs(t, y):
        phi, v = y
        g = 0.0
        for coef in c:
            g = g * phi + coef
        return (v, m0 * math.sin(omega * t) - g - c1 * v - qa * v * abs(v) - mf * np.sign(v))

    period = 2.0 * math.pi / omega
    state, amps, means, keep, done, change = np.array(y0, float), [], [], [], 0, math.inf
    while done < MAX_CYCLES:
        n = min(CYCLES, MAX_CYCLES - done)
        t_eval = period * (done + np.arange(n * SPC + 1) / SPC)
        sol = solve_ivp(rhs, (t_eval[0], t_eval[-1]), state, method="RK45", t_eval=t_eval, rtol=RTOL, atol=ATOL)
        if sol.status != 0:
            return SteadyRun(-1, sol.message, False, done, None)
        phi, v = sol.y
        acc = np.array([rhs(t, y)[1] for t, y in zip(sol.t, sol.y.T)])
        a, m = _cycle_stats(phi, SPC)
        amps += a.tolist()
        means += m.tolist()
        keep = (keep + [(sol.t, phi, v, acc)])[-2:]
        state, done = sol.y[:, -1].copy(), done + n
        if len(amps) > CYCLES:
            change = _steady_change(amps, means, CYCLES, STEADY_ATOL / STEADY_RTOL)
            if change <= STEADY_RTOL:
                break
    t, phi, v, acc = (np.concatenate([blk[i][(1 if k else 0):] for k, blk in enumerate(keep)])[-(CYCLES * SPC + 1):]
                      for i in range(4))
    return SteadyRun(0, "", change <= STEADY_RTOL, done, tuple(state), t, phi, v, acc)


def ivp_sweep(model, omegas, m0):
    """Up then down, state carried over; returns the roll amplitude (fundamental) per direction."""
    out = {}
    state = (0.0, 0.0)
    for name, order in (("up", omegas), ("down", omegas[::-1])):
        amp = []
        for w in order:
            run = ivp_settle(model, m0, float(w), state)
            state = run.end_state if run.t is not None else (0.0, 0.0)
            amp.append(analyse(run, model, m0, float(w), 1.0, CYCLES)[0]["roll_amplitude"] if run.t is not None
                       else math.nan)
        out[name] = np.array(amp if name == "up" else amp[::-1])
    return out


def time_engine(model, omegas):
    times = []
    for _ in range(3):
        t0 = time.perf_counter()
        ds = sr.resonance.herm_sweep(model, omegas, MOMENT, direction="both", rtol=RTOL, atol=ATOL)
        times.append(time.perf_counter() - t0)
    return min(times), ds


def describe(ds) -> str:
    return (f"cycles run={int(ds.cycles_run.sum())}  unsteady={ds.attrs['unsteady_points']}  "
            f"failed={ds.attrs['failed_points']}  peak roll={math.degrees(float(ds.roll_peak_amplitude.max())):.2f} deg")


class _OutOfTime(Exception):
    pass


def sign_friction_crawl(model, omega, budget_s=20.0):
    """solve_ivp with M_f sign(phi') from rest for 4 cycles, stopped after budget_s of wall time."""
    c = model.polynomial()[::-1]
    c1, qa, mf = model.linear_damping, model.quadratic_damping, model.coulomb
    deadline = time.perf_counter() + budget_s
    reached = [0.0]
    calls = [0]

    def rhs(t, y):
        calls[0] += 1
        if calls[0] % 1000 == 0 and time.perf_counter() > deadline:
            raise _OutOfTime
        reached[0] = max(reached[0], t)
        g = 0.0
        for coef in c:
            g = g * y[0] + coef
        return (y[1], MOMENT * math.sin(omega * t) - g - c1 * y[1] - qa * y[1] * abs(y[1]) - mf * np.sign(y[1]))

    t_end = CYCLES * 2.0 * math.pi / omega
    t0 = time.perf_counter()
    try:
        solve_ivp(rhs, (0.0, t_end), (0.0, 0.0), method="RK45", rtol=RTOL, atol=ATOL)
        done = True
    except _OutOfTime:
        done = False
    return done, time.perf_counter() - t0, reached[0], t_end, calls[0]


def main():
    model = Scenario.load(SCENARIO).model.build()
    omegas = np.linspace(0.6, 1.4, N_OMEGA) * model.omega_n
    sr.resonance.herm_sweep(model, omegas[:3], MOMENT, direction="both")        # JIT compile / load from cache
    print(f"HERM sweep, {N_OMEGA} frequencies {omegas[0]:.3f}..{omegas[-1]:.3f} rad/s up and down, moment "
          f"{MOMENT:g} 1/s^2, rtol={RTOL:g}, atol={ATOL:g}, last {CYCLES} cycles at {SPC} samples per period")
    t_eng, ds = time_engine(model, omegas)
    print(f"1. tank model {model.to_dict()}")
    print(f"  herm_sweep (compiled engine, dry friction)  {t_eng:8.3f} s   {describe(ds)}")

    smooth = model.with_params(coulomb=0.0)
    t_eng, ds = time_engine(smooth, omegas)
    t0 = time.perf_counter()
    ref = ivp_sweep(smooth, omegas, MOMENT)
    t_ivp = time.perf_counter() - t0
    diff = max(float(np.nanmax(np.abs(ds.roll_amplitude.sel(direction=d).values / ref[d] - 1.0))) for d in ref)
    print("2. tank model without dry friction (M_f = 0): the same smooth equation for both")
    print(f"  herm_sweep (compiled engine)                {t_eng:8.3f} s   {describe(ds)}")
    print(f"  solve_ivp RK45 sweep (same algorithm)       {t_ivp:8.3f} s")
    print(f"  ratio                                       {t_ivp / t_eng:8.1f} x faster   "
          f"(largest amplitude difference {diff:.2e} relative)")

    done, spent, reached, t_end, calls = sign_friction_crawl(model, float(omegas[16]))
    state = "finished" if done else "stopped"
    print(f"3. solve_ivp with M_f*sign(phi') on the tank model, first {CYCLES} cycles ({t_end:.3f} s) at "
          f"omega={omegas[16]:.3f} rad/s from rest: {state} after {spent:.1f} s of wall time at t={reached:.4g} s "
          f"({calls} rhs calls)")


if __name__ == "__main__":
    main()
