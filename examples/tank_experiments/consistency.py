"""The reference tank experiments as a consistency study: the report and the figures of the documentation.

    python examples/tank_experiments/consistency.py -o tank-consistency-out [--figures docs/_static/tank-consistency]

runs :func:`shiproll.tank_study.run_study` (the paper's coefficients held fixed; the excitation level and mean
calibrated to each free envelope; outcome maps by the ensemble; band edges at -10 deg; uncertainty bands; the
restoring-shape hypothesis; about 2.5 min on 2 cores) and writes into the output folder ``report.md`` (what the
gallery page quotes) and the maps as NetCDF; into the figures folder

* ``maps_2.4.png``, ``maps_2.8.png`` - capsize, impacts per period and peak roll against the excitation level,
  one column per excitation family, with the envelope level and the breaking ceilings under both readings of h;
* ``bands.png`` - the band at -10 deg of each variant against its calibrated level (hypotheses hatched);
* ``restoring_shapes.png`` - the restoring curves through the 82 deg zero (the hypothesis);
* ``minus10.png`` - the single-frequency run at -10 deg at the band's upper edge and at the envelope level.
"""

from __future__ import annotations

import argparse
import math
import time
from pathlib import Path

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from shiproll.plotting import tank_study as plots  # noqa: E402
from shiproll.tank_study import paper, run_study  # noqa: E402
from shiproll.tank_study.families import SHORT  # noqa: E402
from shiproll.tank_study.envelope import built_up_record  # noqa: E402

STYLE = {"font.size": 7, "axes.titlesize": 7, "axes.labelsize": 7, "legend.fontsize": 6, "xtick.labelsize": 6,
         "ytick.labelsize": 6, "lines.linewidth": 0.9}
DPI = 110


def maps_figure(result, speed, path):
    fams = [f for f in result.options["families"] if (f, speed) in result.maps]
    fig, axes = plt.subplots(3, len(fams), figsize=(3.0 * len(fams), 5.6), sharex="col", sharey="row", squeeze=False,
                             constrained_layout=True, gridspec_kw={"height_ratios": [1.0, 1.0, 1.6]})
    for j, fam in enumerate(fams):
        plots.outcome_map(result.maps[(fam, speed)], axes=axes[:, j], legend=False, title=SHORT[fam])
        if j:
            for a in axes[:, j]:
                a.set_ylabel("")
    handles, labels = axes[2, 0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="outside lower center", ncols=4, frameon=False)
    fig.suptitle(f"motor speed {speed:g} rad/s", fontsize=8)
    fig.savefig(path, dpi=DPI)
    plt.close(fig)


def minus10_figure(result, path):
    """Single frequency, -10 deg, 2.4 rad/s: at the band's upper edge and at the envelope level."""
    model = paper.paper_model()
    fit = result.fits[("single", 2.4)]
    edge = result.edges[("single", 2.4, -10)][-1]["upper"]
    fig, axes = plt.subplots(1, 2, figsize=(7.0, 2.2), sharey=True, constrained_layout=True)
    for ax, level, what in ((axes[0], edge, "upper edge of the band"), (axes[1], fit.level, "free-envelope level")):
        for angle, colour, name in ((None, "0.5", "no barrier"), (math.radians(-10.0), "C3", "barrier -10 deg")):
            t, phi, tc = built_up_record(model, "single", 2.4, level, fit.constant / fit.level * level,
                                         paper.barrier(angle))
            label = name if math.isnan(tc) else f"{name}: capsizes at {tc:.1f} s"
            ax.plot(t, np.degrees(phi), color=colour, lw=0.6, label=label)
        ax.set_title(f"single frequency, F = {level:.2f} 1/s^2 ({what})")
        ax.set_xlabel("time [s]")
        ax.axhline(-10.0, color="C3", lw=0.6, ls="--")
        ax.set_ylim(-60, 90)
        ax.legend(loc="lower right", frameon=False)
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("roll angle [deg]")
    fig.savefig(path, dpi=DPI)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("-o", "--output", type=Path, default=Path("tank-consistency-out"))
    ap.add_argument("--figures", type=Path, default=None, help="folder for the figures (default: the output folder)")
    ap.add_argument("--step", type=float, default=0.5, help="level step of the maps [1/s^2]")
    a = ap.parse_args(argv)
    out, figs = a.output, a.figures or a.output
    out.mkdir(parents=True, exist_ok=True)
    figs.mkdir(parents=True, exist_ok=True)
    plt.rcParams.update(STYLE)
    started = time.perf_counter()
    result = run_study(step=a.step, progress=print)
    (out / "report.md").write_text(result.report())
    for (fam, speed), ds in result.maps.items():
        ds.to_netcdf(out / f"map_{fam}_{speed:g}.nc", engine="h5netcdf")
    for speed in result.options["speeds"]:
        maps_figure(result, speed, figs / f"maps_{speed:g}.png")
    fig = plots.band_chart(result.bands, title="band at -10 deg, motor speed 2.4 rad/s")
    fig.savefig(figs / "bands.png", dpi=DPI)
    plt.close(fig)
    models = [paper.paper_model()] + [b["variant"].model for b in result.bands if b["variant"].hypothesis]
    labels = ["the paper's quintic (zeros at 82 and 180 deg)"] + [
        "HYPOTHESIS: " + b["variant"].label for b in result.bands if b["variant"].hypothesis]
    fig = plots.restoring_shapes(models, labels, title="restoring curves through the 82 deg zero, same slope at 0")
    fig.savefig(figs / "restoring_shapes.png", dpi=DPI)
    plt.close(fig)
    minus10_figure(result, figs / "minus10.png")
    print("\n".join(result.verdict()))
    print(f"report.md and the maps in {out}, figures in {figs} ({time.perf_counter() - started:.0f} s)")


if __name__ == "__main__":
    main()
