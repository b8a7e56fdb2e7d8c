"""Plots of seaway statistics (:func:`shiproll.seaway.exceedance`): the exceedance curve with its bands.

matplotlib is imported inside the functions; angles are drawn in degrees, the data stay in radians.
"""

from __future__ import annotations

import numpy as np

from ._axes import angle_scale, axes, legend_below

__all__ = ["exceedance_curve"]


def _duration(seconds):
    """An exposure as people say it: ``"3 h"``, ``"20 min"``, ``"45 s"``."""
    for size, unit in ((3600.0, "h"), (60.0, "min")):
        if seconds >= size:
            return f"{seconds / size:.3g} {unit}"
    return f"{seconds:.3g} s"


def exceedance_curve(st, ax=None, degrees=True, title=None):
    """Probability of exceeding each roll angle within the exposure, with confidence bands.

    Counted probabilities (markers) with their Clopper-Pearson band (shaded), the probability from the
    fitted Poisson rate (line) with its band (hatched), and the capsize probability as a horizontal line
    with its band; probabilities of zero are drawn at their upper bound only (open markers).

    Parameters
    ----------
    st : xarray.Dataset
        From :func:`shiproll.seaway.exceedance`.
    ax : matplotlib Axes, optional
    degrees : bool
    title : str, optional

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, ax = axes(ax)
    k, unit = angle_scale(degrees)
    a = k * st.angle.values
    p, lo, hi = (st[n].values for n in ("event_probability", "event_probability_lower", "event_probability_upper"))
    n = float(np.max(st.realisations_used.values))
    floor = 0.2 / max(n, 1.0)
    level = int(round(100 * float(st.attrs.get("confidence_level", 0.95))))
    ax.fill_between(a, np.maximum(lo, floor), hi, color="C0", alpha=0.25, lw=0, label=f"counted, {level} % band")
    seen = p > 0
    ax.plot(a[seen], p[seen], "o", color="C0", ms=4, label="counted")
    ax.plot(a[~seen], hi[~seen], "v", mfc="none", color="C0", ms=5, label="none counted: upper bound")
    rp, rlo, rhi = (st[n].values for n in ("rate_probability", "rate_probability_lower", "rate_probability_upper"))
    ax.plot(a, np.maximum(rp, floor), "-", color="C1", lw=1.0, label="from the Poisson rate")
    ax.fill_between(a, np.maximum(rlo, floor), np.maximum(rhi, floor), facecolor="none", edgecolor="C1", hatch="///",
                    lw=0, alpha=0.6, label=f"Poisson rate, {level} % band")
    cap = float(st.capsize_event_probability)
    clo, chi = float(st.capsize_event_probability_lower), float(st.capsize_event_probability_upper)
    ax.axhspan(max(clo, floor), chi, color="C3", alpha=0.12, lw=0)
    ax.axhline(max(cap, floor), color="C3", lw=1.0, ls="--", label=f"capsize {cap:.3g} [{clo:.3g}, {chi:.3g}]")
    ax.set_yscale("log")
    ax.set_ylim(floor, 1.5)
    ax.set_xlabel(f"roll angle [{unit}]")
    ax.set_ylabel(f"P(|roll| > angle) within {_duration(float(st.exposure))} [1]")
    ax.set_title(title or f"exceedance within the exposure, {int(n)} realisations")
    legend_below(ax, ncols=2)
    return fig
