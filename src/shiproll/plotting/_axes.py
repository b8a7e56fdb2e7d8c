"""The one axes helper of every plot: a figure when none is given, angle scaling, portrait labels.

matplotlib is imported inside the functions, so importing a plot module costs nothing until a plot is
drawn. Sizes are for a journal column (about 6.5 x 3.4 in) unless a plot asks for another.
"""

from __future__ import annotations

import math

FIGSIZE = (6.8, 3.4)


def axes(ax=None, figsize=FIGSIZE):
    """``(figure, axes)``: the given axes and its figure, or a new figure with constrained layout."""
    import matplotlib.pyplot as plt

    if ax is None:
        _, ax = plt.subplots(figsize=figsize, constrained_layout=True)
    return ax.figure, ax


def angle_scale(degrees: bool):
    """``(factor, unit)`` that turns radians into what the plot shows: degrees, as people read them."""
    return (math.degrees(1.0), "deg") if degrees else (1.0, "rad")


def portrait_labels(ax, k, unit, barrier_angle, title):
    """Barrier line, axis labels and title of a phase portrait (angles scaled by ``k``)."""
    if barrier_angle is not None:  # the legend above the axes, never over the trajectory
        ax.axvline(k * barrier_angle, color="k", lw=1.2, ls="--", label="barrier")
        ax.legend(loc="lower right", bbox_to_anchor=(1.0, 1.0), fontsize="small", frameon=False, borderaxespad=0.1)
    ax.set_xlabel(f"roll angle [{unit}]")
    ax.set_ylabel(f"roll velocity [{unit}/s]")
    if title:
        ax.set_title(title, loc="left", fontsize="medium")


def legend_below(ax, ncols=4, handles=None, labels=None):
    """A frameless legend under the axes, clear of its tick labels and x label (of ``handles`` and ``labels``
    drawn elsewhere when given, e.g. in the top panel of a column).

    The gap is measured in points from the tick and label sizes (call it after ``set_xlabel``), so the legend
    keeps clear of the label however short the axes is.
    """
    import matplotlib as mpl
    from matplotlib.font_manager import FontProperties
    from matplotlib.transforms import ScaledTranslation

    rc = mpl.rcParams
    ticks = rc["xtick.major.size"] + rc["xtick.major.pad"] + 1.25 * FontProperties(
        size=rc["xtick.labelsize"]).get_size_in_points()
    label = ax.xaxis.label
    lines = label.get_text().count("\n") + 1 if label.get_text() else 0
    gap = ticks + (rc["axes.labelpad"] + 1.25 * label.get_size() * lines if lines else 0.0) + 2.0
    below = ax.transAxes + ScaledTranslation(0.0, -gap / 72.0, ax.figure.dpi_scale_trans)
    extra = () if handles is None else (handles, labels)
    ax.legend(*extra, loc="upper center", bbox_to_anchor=(0.5, 0.0), bbox_transform=below, fontsize="small",
              frameon=False, ncols=ncols, borderaxespad=0.0)
