"""Predicted barrier cases of the reference tank experiments with the calibrated excitation.

Nothing here is fitted to a barrier case: the excitation is the one :mod:`calibration` fitted to the
no-barrier envelope, the model and the restitution laws are the paper's. Each case follows the tank's protocol
as far as it is known: the barrier is in place while the waves build up (the calibration's stages, one beat
each), then the full waves act for ``SETTLE_BEATS + MEASURE_BEATS`` beats and the last ``MEASURE_BEATS`` are
analysed.

Per case: the outcome (capsize time or the regime of the settled motion from
:func:`shiproll.ensemble.regimes`), roll range, impacts per principal wave period
(:func:`shiproll.analysis.impacts_per_period`), FFT peaks (:func:`shiproll.analysis.spectrum`), the ridge of
the Morlet scalogram (:func:`shiproll.analysis.scalogram`), and the largest fraction of the calibrated wave
moment under which the case survives the whole run (a diagnostic, by bisection; not a tuning).
"""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

import shiproll as sr  # noqa: E402
from shiproll.ensemble.regimes import CAPSIZE, CHAOTIC, MODULATED, PERIODIC_FREE, PERIODIC_IMPACT, UNDECIDED  # noqa: E402

import calibration as cal  # noqa: E402

BARRIERS_DEG = (-40, -30, -20, -10)
#: the restitution laws of the experiments: the tank average, the measured exponential law, and scatter around 0.73
EXPONENTIAL = (-0.209, -0.0296)
SCATTER, SEEDS = 0.05, (0, 1, 2, 3, 4)
DT = 0.01            # output step of the records [s]
SCALOGRAM_DT = 0.05  # sampling of the record given to cwt(x, 1:128, 'morl') [s]: pseudo-periods 0.06..7.9 s
MAX_STEPS = 2_000_000


def laws():
    """``[(key, label, [law per seed])]`` of the three restitution cases."""
    return [
        ("constant", "e = 0.73", [0.73]),
        ("exponential", "exponential e(v), z1 = -0.209, z2 = -0.0296", [sr.ExponentialRestitution(*EXPONENTIAL)]),
        ("random", f"e = 0.73 +/- {SCATTER:g} ({len(SEEDS)} seeds)",
         [sr.RandomRestitution(sr.ConstantRestitution(0.73), SCATTER, seed=s) for s in SEEDS]),
    ]


@dataclass
class Record:
    """One simulated case: the record and where it ended."""

    t: np.ndarray
    phi: np.ndarray
    dphi: np.ndarray
    impacts: np.ndarray
    sticks: list
    capsize_time: float = math.nan
    capsize_stage: float = math.nan
    failure: str = ""
    full_from: float = 0.0      # start of the full excitation [s]
    window: tuple = (0.0, 0.0)  # analysed span [s]
    extra: dict = field(default_factory=dict)


def run_case(model, args, barrier, scale=1.0) -> Record:
    """Build the waves up with the barrier in place, then run at ``scale`` times the calibrated moment.

    The analysed window is the last ``MEASURE_BEATS`` beats, or the last beat before a capsize.
    """
    speed = args["motor_speed"]
    tb = cal.beat_period(speed, args.get("offset", cal.REFLECTED_OFFSET))
    stages = [(s * scale, tb) for s in cal.RAMP] + [(scale, (cal.SETTLE_BEATS + cal.MEASURE_BEATS) * tb)]
    t, y = 0.0, (0.0, 0.0)
    ts, ps, vs, imps, sticks = [], [], [], [], []
    rec = Record(np.empty(0), np.empty(0), np.empty(0), np.empty((0, 4)), [])
    rec.full_from = len(cal.RAMP) * tb
    for s, length in stages:
        # a uniform grid of absolute times, plus the end of the stage (where the next one starts)
        grid = DT * np.arange(math.ceil(t / DT - 1e-9), math.floor((t + length) / DT + 1e-9) + 1)
        grid = grid[(grid >= t) & (grid < t + length - 1e-9)]
        t_eval = np.append(grid, t + length)
        try:
            res = sr.simulate(model, cal.scaled(args, s), barrier=barrier, y0=y, t_span=(t, t + length),
                              t_eval=t_eval, rtol=1e-9, atol=1e-11, max_steps=MAX_STEPS)
        except (ValueError, RuntimeError) as exc:  # a failed run is a result, not an abort
            rec.failure = str(exc).split(";")[0]
            break
        keep = np.abs(res.t / DT - np.round(res.t / DT)) < 1e-6  # grid samples only
        if ts:
            keep &= res.t > ts[-1][-1] + 0.5 * DT
        ts.append(res.t[keep])
        ps.append(res.phi[keep])
        vs.append(res.dphi[keep])
        if len(res.impacts):
            imps.append(np.column_stack([res.impacts["time"], res.impacts["angle"], res.impacts["velocity_before"],
                                         res.impacts["velocity_after"]]))
        sticks.extend(list(res.sticks))
        if res.capsized:
            rec.capsize_time, rec.capsize_stage = float(res.capsize_time), s / scale
            break
        if res.status != 0:
            rec.failure = res.message
            break
        t, y = t + length, (float(res.phi[-1]), float(res.dphi[-1]))
    if not ts:  # failed at once
        return rec
    rec.t, rec.phi, rec.dphi = np.concatenate(ts), np.concatenate(ps), np.concatenate(vs)
    rec.impacts = np.concatenate(imps) if imps else np.empty((0, 4))
    rec.sticks = sticks
    end = rec.t[-1]
    if math.isnan(rec.capsize_time) and not rec.failure:
        rec.window = (end - cal.MEASURE_BEATS * tb, end)
    else:  # the last beat before the capsize (or failure)
        rec.window = (max(0.0, end - tb), end)
    return rec


def survives(model, args, barrier, scale) -> bool:
    rec = run_case(model, args, barrier, scale)
    return math.isnan(rec.capsize_time) and not rec.failure


def safe_fraction(model, args, barrier, tol=0.01) -> float:
    """Largest fraction of the calibrated wave moment that the case survives (bisection to ``tol``)."""
    if survives(model, args, barrier, 1.0):
        return 1.0
    lo, hi = 0.0, 1.0
    while hi - lo > tol:
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if survives(model, args, barrier, mid) else (lo, mid)
    return lo


def window_of(rec):
    inside = (rec.t >= rec.window[0] - 1e-9) & (rec.t <= rec.window[1] + 1e-9)
    return rec.t[inside], rec.phi[inside], rec.dphi[inside]


def regime_label(model, args, barrier, rec) -> tuple[str, dict]:
    """The regime vocabulary of the experiments from :func:`shiproll.ensemble.regimes` on the settled motion."""
    if rec.failure:
        return f"failed: {rec.failure}", {}
    if not math.isnan(rec.capsize_time):
        stage = "" if rec.capsize_stage == 1.0 else f" (build-up at {rec.capsize_stage:.0%})"
        return f"capsize at t = {rec.capsize_time:.1f} s{stage}", {}
    speed = args["motor_speed"]
    w1 = 2.0 * speed
    t_b = rec.full_from
    i = int(np.searchsorted(rec.t, t_b))
    y0 = [(rec.phi[i], rec.dphi[i])]
    ds = sr.ensemble.regimes(model, cal.tank_excitation(**args), barrier, y0=y0, periods=40, method="adaptive",
                             phase=w1 * rec.t[i], lyapunov_periods=20)
    code = int(ds.regime[0])
    q, imp = int(ds.period[0]), float(ds.impacts_per_cycle[0])
    stick, chatter = bool(ds.sticking[0]), bool(ds.chattering[0])
    info = {"code": code, "period_beats": q, "impacts_per_beat": imp, "lyapunov": float(ds.lyapunov_exponent[0])}
    if code == CAPSIZE:
        return f"capsize at t = {float(ds.capsize_time[0]):.1f} s (regime run)", info
    names = {PERIODIC_FREE: "non-impact periodic", PERIODIC_IMPACT: "modulated impact motion",
             MODULATED: "modulated (quasi-periodic)", CHAOTIC: "chaotic impact motion", UNDECIDED: "undecided"}
    label = names.get(code, "undecided")
    if code in (PERIODIC_FREE, PERIODIC_IMPACT) and q > 1:
        label += f", period {q} beats"
    if code == PERIODIC_IMPACT:
        label += f" ({imp:.0f} impacts per beat)"
    if chatter:
        label += ", chattering"
    if stick:
        label += ", sticking"
    return label, info


def analyse(model, args, barrier, rec) -> dict:
    """Roll range, impacts per wave period, FFT peaks, scalogram ridge and regime of one record."""
    speed = args["motor_speed"]
    T1 = 2.0 * math.pi / (2.0 * speed)
    t, phi, dphi = window_of(rec)
    out = {"window": rec.window, "t": t, "phi": phi, "dphi": dphi}
    out["range_deg"] = (float(np.degrees(phi.min())), float(np.degrees(phi.max()))) if phi.size else (math.nan,) * 2
    times = rec.impacts[:, 0] if len(rec.impacts) else np.empty(0)
    span = rec.window[1] - rec.window[0]
    if span >= T1:
        ipp = sr.analysis.impacts_per_period(times, T1, t_start=rec.window[0], t_end=rec.window[1])
        out["impacts_per_period"] = float(ipp.impacts_per_period)
    else:
        out["impacts_per_period"] = math.nan
    out["n_impacts"] = int(np.count_nonzero((times >= rec.window[0]) & (times <= rec.window[1])))
    if span >= 4 * T1:
        spec = sr.analysis.spectrum(t, phi, n_peaks=3)
        out["spectrum"] = spec
        out["peaks"] = list(zip(spec.peak_omega.values, np.degrees(spec.peak_amplitude.values)))
        out["mean_deg"] = float(np.degrees(spec.amplitude.values[0])) * np.sign(phi.mean())
        step = int(round(SCALOGRAM_DT / DT))
        sc = sr.analysis.scalogram(t[::step], phi[::step])
        out["scalogram"] = sc
        out["ridge_period"] = float(sc.pseudo_period[int(sc.magnitude.mean("time").argmax("scale"))])
    else:
        out["spectrum"], out["peaks"], out["mean_deg"], out["scalogram"] = None, [], math.nan, None
        out["ridge_period"] = math.nan
    out["regime"], out["regime_info"] = regime_label(model, args, barrier, rec)
    return out


def predict(fits: dict, with_margin=True, progress=print, scale=1.0) -> list[dict]:
    """Every case: ``{speed, angle, law, label, runs: [(rec, analysis)], safe_fraction}``.

    ``scale`` multiplies the calibrated wave and constant moments (1: the prediction).
    """
    model = cal.tank_model()
    rows = []
    for speed, fit in fits.items():
        for angle in BARRIERS_DEG:
            for key, label, law_list in laws():
                runs = []
                for law in law_list:
                    barrier = sr.Barrier(math.radians(angle), law)
                    args = _scaled_args(fit.excitation_args, scale)
                    rec = run_case(model, args, barrier)
                    runs.append((rec, analyse(model, args, barrier, rec)))
                margin = (safe_fraction(model, fit.excitation_args, sr.Barrier(math.radians(angle), law_list[0]))
                          if with_margin else math.nan)
                rows.append({"speed": speed, "angle": angle, "law": key, "label": label, "runs": runs,
                             "safe_fraction": margin})
                if progress:
                    progress(f"  motor {speed:g} rad/s, barrier {angle} deg, {label}: {runs[0][1]['regime']}")
    return rows


def _scaled_args(args, scale):
    return {**args, "alpha0": args["alpha0"] * scale, "constant": args["constant"] * scale}


# ---------------------------------------------------------------------------------------------------- table
def _fmt(x, spec=".1f"):
    return "-" if x is None or (isinstance(x, float) and not math.isfinite(x)) else format(x, spec)


def _peaks(a):
    if not a["peaks"]:
        return "-"
    parts = [f"{w:.2f} ({amp:.1f})" for w, amp in a["peaks"]]
    mean = a["mean_deg"]
    return ", ".join(parts) + (f"; mean {mean:+.1f}" if math.isfinite(mean) else "")


def table(rows) -> str:
    """The prediction table (markdown)."""
    head = ("| motor speed [rad/s] | barrier [deg] | restitution | regime / outcome | roll range [deg] | "
            "impacts per wave period | FFT peaks [rad/s] (amplitude [deg]) | scalogram ridge [s] | "
            "survives up to (of the calibrated moment) |")
    lines = [head, "| " + " | ".join(["---"] * 9) + " |"]
    for r in rows:
        an = [a for _, a in r["runs"]]
        if len(an) == 1:
            a = an[0]
            regime, rng = a["regime"], f"{_fmt(a['range_deg'][0])} .. {_fmt(a['range_deg'][1])}"
            ipp, peaks, ridge = _fmt(a["impacts_per_period"], ".2f"), _peaks(a), _fmt(a["ridge_period"], ".2f")
        else:
            regs = sorted({x["regime"].split(" at t =")[0].split(" (")[0] for x in an})
            caps = [x for x in an if x["regime"].startswith("capsize")]
            regime = "; ".join(regs)
            if caps:
                regime += f" ({len(caps)}/{len(an)} seeds" + (
                    f", t = {min(_t(x) for x in caps):.1f}..{max(_t(x) for x in caps):.1f} s)" if caps else ")")
            lo = min(x["range_deg"][0] for x in an)
            hi = max(x["range_deg"][1] for x in an)
            rng = f"{_fmt(lo)} .. {_fmt(hi)}"
            vals = [x["impacts_per_period"] for x in an if math.isfinite(x["impacts_per_period"])]
            ipp = f"{np.mean(vals):.2f} +/- {np.std(vals):.2f}" if vals else "-"
            peaks, ridge = _peaks(an[0]) + " (seed 0)", _fmt(an[0]["ridge_period"], ".2f")
        margin = r["safe_fraction"]
        lines.append(f"| {r['speed']:g} | {r['angle']} | {r['label']} | {regime} | {rng} | {ipp} | {peaks} | {ridge} | "
                     f"{_fmt(margin, '.2f')} |")
    return "\n".join(lines)


def _t(a):
    return float(a["regime"].split("t = ")[1].split(" s")[0])
