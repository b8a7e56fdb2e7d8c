"""Figures of the tank consistency study: outcome maps, the band at -10 deg per variant, the restoring shapes.

Each function takes ``axes``/``ax`` (or makes a figure) and returns the figure; nothing is shown; matplotlib is
imported inside the functions.
"""

from __future__ import annotations

import math

import numpy as np

from ._axes import axes as _axes
from ._axes import legend_below

__all__ = ["band_chart", "outcome_map", "restoring_shapes"]

_COLOURS = {-40: "#1f77b4", -30: "#ff7f0e", -20: "#2ca02c", -10: "#d62728"}


def _marks(ax, ds, label=True):
    """The envelope level (with its standard error) and the breaking ceilings under both readings of h."""
    f, sd = ds.attrs.get("envelope_level"), ds.attrs.get("envelope_level_sd", 0.0)
    if f is not None:
        ax.axvspan(f - sd, f + sd, color="0.85", lw=0)
        ax.axvline(f, color="0.3", lw=1.0, label="free envelope level" if label else None)
    for key, style, words in (("ceiling_amplitude_reading", "--", "breaking, h the amplitude"),
                              ("ceiling_slope_reading", ":", "breaking, pi h/lambda the slope")):
        if key in ds.attrs:
            ax.axvline(ds.attrs[key], color="k", lw=0.9, ls=style, label=words if label else None)


def outcome_map(ds, axes=None, title=None, legend=True):
    """Capsize, impacts per period and peak roll against the excitation level, one line per barrier angle.

    Parameters
    ----------
    ds : xarray.Dataset
        A map of :func:`shiproll.tank_study.maps.outcome_maps` (its attributes ``envelope_level`` and the
        breaking ceilings, where present, are marked).
    axes : sequence of 3 Axes, optional
    title : str, optional
    legend : bool
        Draw the legend under the lowest axes (False: leave it to the caller, e.g. one legend for a grid).

    A triangle above the top axes marks the first level at which the run from rest capsizes.

    Examples
    --------
    >>> fig = outcome_map(ds)   # doctest: +SKIP
    """
    import matplotlib.pyplot as plt

    if axes is None:
        fig, axes = plt.subplots(3, 1, figsize=(6.8, 6.4), sharex=True, constrained_layout=True,
                                 gridspec_kw={"height_ratios": [1.0, 1.0, 1.6]})
    else:
        fig = axes[0].figure
    x = ds.level.values
    for k, b in enumerate(ds.barrier_angle.values):
        row = ds.isel(barrier_angle=k)
        free = not np.isfinite(b)
        deg = None if free else round(math.degrees(b))
        colour = "k" if free else _COLOURS.get(deg, f"C{k}")
        name = "no barrier" if free else f"barrier {deg} deg"
        cap = row.capsized.values
        if "capsize_fraction" in row:
            axes[0].step(x, row.capsize_fraction.values, where="mid", color=colour, lw=1.0)
        first = np.flatnonzero(cap)
        if first.size:
            axes[0].plot(x[first[0]], 1.08, "v", color=colour, ms=5, clip_on=False)
        if not free:
            axes[1].plot(x, np.where(cap, np.nan, row.impacts_per_period.values), "-", color=colour, lw=1.2)
        axes[2].plot(x, np.degrees(np.where(cap, np.nan, row.peak_angle.values)), "-", color=colour,
                     lw=1.6 if free else 1.2, label=name)
    axes[0].set_ylim(-0.03, 1.12)
    axes[0].set_ylabel("fraction of initial\nconditions capsizing [1]")
    axes[1].set_ylabel("impacts per\nwave period [1]")
    axes[2].set_ylabel("peak roll [deg]")
    axes[2].set_xlabel(f"principal moment amplitude F [{ds.level.attrs.get('units', '1/s^2')}]")
    for i, a in enumerate(axes):
        _marks(a, ds, label=(i == 2))
        a.grid(alpha=0.3)
    if legend:
        legend_below(axes[2], ncols=3)  # under the axes, over no curve
    if title:
        axes[0].set_title(title)
    return fig


def band_chart(rows, ax=None, title=None):
    """The band of one impact per period at -10 deg for each variant, with its calibrated level.

    Bars: levels with one impact per period, no capsize and a peak below the free roll; dots: the level of the
    free envelope with its standard error.

    Parameters
    ----------
    rows : list of dict
        Results of :func:`shiproll.tank_study.bands.run_variant`; hypotheses are drawn hatched and labelled.

    Examples
    --------
    >>> fig = band_chart(rows)   # doctest: +SKIP
    """
    fig, ax = _axes(ax, (6.8, 0.32 * len(rows) + 1.6))
    labels, band_label = [], "one impact per period"
    for y, r in enumerate(rows):
        v, f = r["variant"], r["fit"]
        for law in r["laws"]:
            for e in law["edges"]:
                ax.barh(y, e["upper"] - e["lower"], left=e["lower"], height=0.6 / len(r["laws"]) ** 0.5,
                        color="#9ecae1" if not v.hypothesis else "white", edgecolor="#3182bd",
                        hatch="//" if v.hypothesis else None, alpha=0.8 if len(r["laws"]) > 1 else 1.0,
                        label=band_label)
                band_label = "_band"  # one legend entry for all bars
        ax.errorbar(f.level, y, xerr=f.level_sd, fmt="o", color="k", ms=4, capsize=2,
                    label="_level" if labels else "calibrated level, +/- one s.e.")
        labels.append(("HYPOTHESIS: " if v.hypothesis else "") + v.label)
    ax.set_yticks(range(len(rows)), labels, fontsize=7)
    ax.invert_yaxis()
    ax.set_xlabel("principal moment amplitude F [1/s^2]")
    ax.grid(alpha=0.3, axis="x")
    legend_below(ax, ncols=2)
    if title:
        ax.set_title(title)
    return fig


def restoring_shapes(models, labels, ax=None, title=None):
    """Restoring moment curves ``G(phi)`` of several models [1/s^2] against the roll angle [deg].

    Examples
    --------
    >>> import shiproll as sr
    >>> fig = restoring_shapes([sr.RollModel(1.0)], ["linear"])
    """
    fig, ax = _axes(ax, (5.0, 3.2))
    phi = np.radians(np.linspace(0.0, 90.0, 361))
    for m, lab in zip(models, labels):
        ax.plot(np.degrees(phi), m.restoring_moment(phi), label=lab)
    ax.axhline(0.0, color="k", lw=0.6)
    ax.set_xlabel("roll angle [deg]")
    ax.set_ylabel("restoring moment G [1/s^2]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, frameon=False)
    if title:
        ax.set_title(title)
    return fig
