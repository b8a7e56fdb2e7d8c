"""Reproduce the reference tank experiments: calibration, predicted barrier cases, figures, basin.

    python examples/tank_experiments/reproduce.py -o tank-experiments-out

writes into the output folder

* ``calibration.md`` - the fitted excitation per motor speed with standard errors and what it stands for;
* ``prediction_table.md`` - the predicted barrier cases (-40, -30, -20, -10 deg; e = 0.73, the exponential
  law, random e) at both motor speeds, the table of the user guide; ``below_margin_table.md`` - the same cases at
  ``BELOW_MARGIN`` of the calibrated moment, where every case survives (the regimes the model has there);
* ``no_barrier_<speed>.png`` - the calibrated free response: time history, FFT, phase portrait, scalogram;
* ``barrier_<speed>_<law>[_<scale>].png`` - the paper's figure set per barrier angle (rows): time history,
  FFT, phase portrait and Morlet scalogram (columns);
* ``sensitivity.md`` - the held assumptions on the reflected component varied, refitted, and the barrier
  cases rerun;
* ``basin_2.4_-20deg.png`` - basins of safe operation (Part I picture) at the calibrated moment and at
  ``BELOW_MARGIN`` of it.

The tables are printed as they are written. Nothing is tuned to a barrier case (see ``predictions.py``).
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import shiproll as sr  # noqa: E402
from shiproll.plotting import records as pr  # noqa: E402
from shiproll.scenario import Scenario  # noqa: E402

import calibration as cal  # noqa: E402
import predictions as pred  # noqa: E402

ROOT = HERE.parents[1]
SCENARIO = {2.4: ROOT / "src" / "shiproll" / "examples" / "tank_no_barrier.toml",
            2.8: HERE / "scenarios" / "tank_2.8_no_barrier.toml"}
#: fraction of the calibrated moment below every case's capsize margin (the second table)
BELOW_MARGIN = 0.4
STYLE = {"font.size": 7, "axes.titlesize": 7, "axes.labelsize": 7, "legend.fontsize": 6, "xtick.labelsize": 6,
         "ytick.labelsize": 6, "lines.linewidth": 0.7, "savefig.dpi": 200}


def calibration_table(fits) -> str:
    lines = ["| motor speed [rad/s] | reported roll [deg] | fitted alpha0 (h1 = 0.16 m) | constant moment [1/s^2] | "
             "incident moment [1/s^2] | wave slope, alpha0 = 1 [deg] | wave height in the 0.89 m tank, alpha0 = 1 [m] | "
             "steepness (breaking) | alpha0 needed at breaking |",
             "| " + " | ".join(["---"] * 9) + " |"]
    for speed, f in fits.items():
        p, e, ph = f.params, f.stderr, f.physical
        lines.append(
            f"| {speed:g} | {f.target_deg[0]:g} .. {f.target_deg[1]:g} | {p['alpha0']:.3f} +/- {e['alpha0']:.3f} | "
            f"{p['constant']:+.3f} +/- {e['constant']:.3f} | {ph['incident_moment'][0]:.2f} +/- {ph['incident_moment'][1]:.2f} | "
            f"{ph['wave_slope_deg'][0]:.1f} +/- {ph['wave_slope_deg'][1]:.1f} | "
            f"{ph['wave_height_tank'][0]:.3f} +/- {ph['wave_height_tank'][1]:.3f} | "
            f"{ph['steepness'][0]:.3f} ({ph['breaking_steepness'][0]:.3f}) | {ph['alpha0_at_breaking'][0]:.2f} |")
    return "\n".join(lines)


def sensitivity_table(fits) -> str:
    """The held assumptions varied: refitted alpha0 and constant, and whether the barrier cases still capsize."""
    model = cal.tank_model()
    variants = [dict(ratio=r, phase_deg=p, offset=cal.REFLECTED_OFFSET) for r in (0.2, cal.REFLECTION_RATIO, 0.4)
                for p in (0.0, 15.0)] + [dict(ratio=cal.REFLECTION_RATIO, phase_deg=cal.PHASE_DEG, offset=o)
                                         for o in (-0.4, 0.8)]
    lines = ["| motor speed [rad/s] | reflected: ratio, phase [deg], offset [rad/s] | alpha0 | constant [1/s^2] | "
             "capsizes with e = 0.73 at -40 / -30 / -20 / -10 deg |", "| --- | --- | --- | --- | --- |"]
    for speed in fits:
        for v in variants:
            f = cal.calibrate(speed, **v)
            caps = []
            for angle in pred.BARRIERS_DEG:
                rec = pred.run_case(model, f.excitation_args, sr.Barrier(math.radians(angle), 0.73))
                caps.append("yes" if math.isfinite(rec.capsize_time) else "no")
            lines.append(f"| {speed:g} | {v['ratio']:g}, {v['phase_deg']:g}, {v['offset']:+g} | "
                         f"{f.params['alpha0']:.3f} +/- {f.stderr['alpha0']:.3f} | {f.params['constant']:+.3f} | "
                         f"{' / '.join(caps)} |")
    return "\n".join(lines)


def no_barrier_figure(speed, out):
    res = Scenario.load(SCENARIO[speed]).run()
    fig, ax = plt.subplots(1, 4, figsize=(10.0, 2.3), layout="constrained",
                           gridspec_kw={"width_ratios": [2.2, 1.2, 1.0, 2.0]})
    pr.time_history(res.t, res.phi, ax=ax[0], title=f"motor speed {speed:g} rad/s, no barrier (calibrated)")
    lo, hi = cal.ENVELOPE_DEG[speed]
    for v in (lo, hi):
        ax[0].axhline(v, color="C3", lw=0.6, ls=":")
    pr.spectrum(sr.analysis.spectrum(res.t, res.phi, n_peaks=2), ax=ax[1], omega_max=15.0, title="FFT")
    pr.phase_portrait(res.t, res.phi, res.dphi, ax=ax[2], title="phase portrait")
    step = int(round(pred.SCALOGRAM_DT / 0.005))
    pr.scalogram(sr.analysis.scalogram(res.t[::step], res.phi[::step]), ax=ax[3], title="Morlet scalogram")
    path = out / f"no_barrier_{speed:g}.png"
    fig.savefig(path)
    plt.close(fig)
    return path


def barrier_figure(rows, speed, law, out, suffix=""):
    sel = [r for r in rows if r["speed"] == speed and r["law"] == law]
    fig, axes = plt.subplots(len(sel), 4, figsize=(10.0, 1.9 * len(sel)), layout="constrained",
                             gridspec_kw={"width_ratios": [2.2, 1.2, 1.0, 2.0]}, squeeze=False)
    for ax, r in zip(axes, sel):
        rec, a = r["runs"][0]
        bar = math.radians(r["angle"])
        sep = "\n" if len(a["regime"]) > 38 else " "
        pr.time_history(rec.t, rec.phi, ax=ax[0], barrier_angle=bar, title=f"barrier {r['angle']} deg:{sep}{a['regime']}")
        if ax[0].get_legend():
            ax[0].get_legend().remove()
        ax[0].axvspan(*rec.window, color="0.9", zorder=0)
        if a["spectrum"] is not None:
            pr.spectrum(a["spectrum"], ax=ax[1], omega_max=15.0, title="FFT")
        else:
            ax[1].text(0.5, 0.5, "span too short", ha="center", va="center", transform=ax[1].transAxes)
        pr.phase_portrait(rec.t, rec.phi, rec.dphi, ax=ax[2], barrier_angle=bar, title="phase portrait")
        step = int(round(pred.SCALOGRAM_DT / pred.DT))
        pr.scalogram(sr.analysis.scalogram(rec.t[::step], rec.phi[::step]), ax=ax[3], title="Morlet scalogram")
    scale = "" if not suffix else f", {float(suffix.strip('_')):.0%} of the calibrated moment"
    fig.suptitle(f"motor speed {speed:g} rad/s, {sel[0]['label']}{scale} (seed 0 where random); "
                 "shaded: span of the FFT", fontsize=8)
    path = out / f"barrier_{speed:g}_{law}{suffix}.png"
    fig.savefig(path)
    plt.close(fig)
    return path


def basin_figure(fits, out, n=80, periods=6):
    """Basins of safe operation, 2.4 rad/s, barrier -20 deg, e = 0.73: calibrated and below the margin."""
    from shiproll.plotting import basins as bplots

    model = cal.tank_model()
    args = fits[2.4].excitation_args
    barrier = sr.Barrier(math.radians(-20), 0.73)
    fig, axes = plt.subplots(1, 2, figsize=(8.0, 3.2), layout="constrained")
    lines = []
    for ax, scale in zip(axes, (1.0, BELOW_MARGIN)):
        exc = cal.tank_excitation(**pred._scaled_args(args, scale))
        t0 = time.perf_counter()
        ds = sr.basins.compute(model, exc, barrier, phi=(barrier.angle, math.radians(80), n), dphi=(-4.0, 4.0, n),
                               periods=periods)
        wall = time.perf_counter() - t0
        frac = ds.fraction.to_series()
        safe = float(frac[frac.index >= 0].sum())
        capsize = float(frac.get(-1, 0.0))
        gim = float(sr.basins.integrity(ds).gim) if safe > 0 else 0.0
        what = "calibrated moment" if scale == 1.0 else f"{scale:.0%} of the calibrated moment"
        bplots.basin_map(ds, ax=ax, title=f"2.4 rad/s, barrier -20 deg, e = 0.73, {what}")
        lines.append(f"| {what} | {n}x{n} | {periods} beats | {safe:.3f} | {capsize:.3f} | {gim:.3f} | {wall:.1f} |")
    path = out / "basin_2.4_-20deg.png"
    fig.savefig(path)
    plt.close(fig)
    head = ["| excitation | grid | periods | safe fraction | capsize fraction | GIM | wall time [s] |",
            "| --- | --- | --- | --- | --- | --- | --- |"]
    return path, "\n".join(head + lines)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("-o", "--output", type=Path, default=Path("tank-experiments-out"))
    ap.add_argument("--no-margin", action="store_true", help="skip the capsize-margin bisection")
    ap.add_argument("--basin-grid", type=int, default=80)
    a = ap.parse_args(argv)
    out = a.output
    out.mkdir(parents=True, exist_ok=True)
    plt.rcParams.update(STYLE)
    t_all = time.perf_counter()

    fits = {s: cal.calibrate(s) for s in sorted(cal.ENVELOPE_DEG)}
    text = calibration_table(fits)
    (out / "calibration.md").write_text(text + "\n")
    print("Calibration (examples/tank_experiments/calibration.py)\n" + text + "\n")
    for speed in fits:
        no_barrier_figure(speed, out)

    t0 = time.perf_counter()
    rows = pred.predict(fits, with_margin=not a.no_margin, progress=None)
    text = pred.table(rows)
    (out / "prediction_table.md").write_text(text + "\n")
    print(f"Predicted barrier cases ({time.perf_counter() - t0:.1f} s)\n" + text + "\n")
    for speed in fits:
        for law in ("constant", "exponential", "random"):
            barrier_figure(rows, speed, law, out)

    low = pred.predict(fits, with_margin=False, progress=None, scale=BELOW_MARGIN)
    text = pred.table(low)
    (out / "below_margin_table.md").write_text(text + "\n")
    print(f"The same cases at {BELOW_MARGIN:.0%} of the calibrated moment (below every capsize margin)\n" + text + "\n")
    for speed in fits:
        for law in ("constant", "exponential"):
            barrier_figure(low, speed, law, out, suffix=f"_{BELOW_MARGIN:g}")

    text = sensitivity_table(fits)
    (out / "sensitivity.md").write_text(text + "\n")
    print("The held assumptions on the reflected component varied (each refitted to the envelope)\n" + text + "\n")

    _, text = basin_figure(fits, out, n=a.basin_grid)
    (out / "basin.md").write_text(text + "\n")
    print("Basin of safe operation, motor speed 2.4 rad/s, barrier -20 deg, e = 0.73\n" + text + "\n")
    print(f"All written to {out} in {time.perf_counter() - t_all:.1f} s")


if __name__ == "__main__":
    main()
