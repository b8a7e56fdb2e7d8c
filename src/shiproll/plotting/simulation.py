"""Plots for papers: time history with impacts and stick intervals, phase portrait.

Each function takes ``ax=`` (a new figure is made when None) and returns the figure; none calls
``show()``. Angles are drawn in degrees, as people read them; the data stay in radians.
"""

from __future__ import annotations

from ._axes import angle_scale as _scale
from ._axes import axes
from ._axes import legend_below
from ._axes import portrait_labels as _portrait_labels

__all__ = ["phase_portrait", "time_history"]


def _axes(ax, figsize=(7.0, 3.2)):
    return axes(ax, figsize)


def time_history(result, ax=None, degrees=True, barrier=True, title=None):
    """Roll angle against time, impacts marked, stick intervals shaded.

    Parameters
    ----------
    result : SimulationResult
    ax : matplotlib Axes, optional
    degrees : bool
        Draw angles in degrees (default) or radians.

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, ax = _axes(ax)
    k, unit = _scale(degrees)
    ax.plot(result.t, k * result.phi, lw=0.9, color="C0", label="roll angle")
    imp = result.impacts
    if len(imp):
        ax.plot(imp["time"], k * imp["angle"], "v", ms=3.5, color="C3", label=f"impacts ({len(imp)})")
    labelled = set()
    for s in result.sticks:
        kind = str(s["kind"])
        ax.axvspan(s["start"], s["end"], color="C2" if kind == "friction" else "C1", alpha=0.18, lw=0,
                   label=None if kind in labelled else f"stuck ({kind})")
        labelled.add(kind)
    if barrier and result.barrier is not None:
        ax.axhline(k * result.barrier.angle, color="k", lw=1.2, ls="--", label="barrier")
    ax.set_xlabel("time [s]")
    ax.set_ylabel(f"roll angle [{unit}]")
    ax.margins(x=0)
    if result.capsized:  # the run ends there: leave room after it so the mark is not hidden by the frame
        t0, t1 = float(result.t[0]), float(result.capsize_time)
        ax.set_xlim(t0, t1 + 0.03 * max(t1 - t0, 1e-9))
        ax.axvline(t1, color="C3", lw=1.0, ls=":")
        ax.plot([t1], [k * float(result.phi[-1])], "X", color="C3", ms=7, label=f"capsize at {t1:.3g} s")
    if title:
        ax.set_title(title, loc="left", fontsize="medium")
    legend_below(ax, ncols=3)  # under the axes: never over the title or the record
    return fig


def phase_portrait(result, ax=None, degrees=True, title=None, skip=0.0):
    """Roll velocity against roll angle; ``skip`` drops the first seconds (the transient)."""
    fig, ax = _axes(ax, figsize=(4.2, 3.6))
    k, unit = _scale(degrees)
    keep = result.t >= result.t[0] + skip
    ax.plot(k * result.phi[keep], k * result.dphi[keep], lw=0.7, color="C0")
    _portrait_labels(ax, k, unit, None if result.barrier is None else result.barrier.angle, title)
    return fig
