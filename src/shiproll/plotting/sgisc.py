"""Plots of the second-generation intact stability criteria (:mod:`shiproll.sgisc`): each takes a criterion's
dataset and returns the figure (matplotlib imported inside the functions).

* :func:`weather_criterion` - dead-ship level 1: GZ with the levers lw1, lw2 and the areas a and b shaded;
* :func:`sea_states` - dead-ship level 2: C_S of each sea state with its bounds and weight;
* :func:`check1_cases` - parametric roll level 2 check 1: the wave cases on the Mathieu chart;
* :func:`check2_speeds` - check 2: the steady roll of each wave case over speed, with the roll limit.
"""

from __future__ import annotations

import math

from ..constants import KNOT
from ._axes import axes as _axes

__all__ = ["check1_cases", "check2_speeds", "sea_states", "weather_criterion"]


def weather_criterion(ds, ax=None):
    """GZ over heel with the levers lw1, lw2 and the areas a and b of the weather criterion shaded.

    ``ds`` is the dataset of :func:`shiproll.sgisc.weather_criterion`; ``ax`` an Axes to draw in (a new figure
    when None). Returns the figure.
    """
    import numpy as np

    phi, gz = ds["heel_angle"].values, ds["gz"].values
    phi = np.concatenate([-phi[:0:-1], phi])
    gz = np.concatenate([-gz[:0:-1], gz])
    lw1, lw2 = float(ds.steady_wind_heeling_lever), float(ds.gust_wind_heeling_lever)
    th0, th1, thr = float(ds.steady_heel_angle), float(ds.roll_back_angle), float(ds.gust_intercept_angle)
    th2 = float(ds.limit_angle_theta2)
    start = th0 - th1 if np.isfinite(th0) else -th1
    thc = float(ds.second_intercept_angle)
    lo, hi = math.degrees(start) - 5.0, min(90.0, math.degrees(max(th2, thc if np.isfinite(thc) else th2)) + 10.0)
    fig, ax = _axes(ax, (7.0, 4.2))
    deg = np.degrees(phi)
    keep = (deg >= lo) & (deg <= hi)
    ax.plot(deg[keep], gz[keep], color="k", label="GZ")
    ax.axhline(lw1, color="C0", ls="--", label="lw1 (steady wind)")
    ax.axhline(lw2, color="C3", ls="--", label="lw2 = 1.5 lw1 (gust)")
    if np.isfinite(thr):
        fine = np.linspace(start, thr, 200)
        ax.fill_between(np.degrees(fine), np.interp(fine, phi, gz), lw2, color="C3", alpha=0.3,
                        label=f"a = {float(ds.area_a):.4f} m rad")
        if th2 > thr:
            fine = np.linspace(thr, th2, 200)
            ax.fill_between(np.degrees(fine), np.interp(fine, phi, gz), lw2, color="C2", alpha=0.3,
                            label=f"b = {float(ds.area_b):.4f} m rad")
    ax.axvline(math.degrees(th2), color="0.5", lw=0.8)
    ax.axhline(0.0, color="0.5", lw=0.5)
    ax.set_xlim(lo, hi)
    ax.set_xlabel("heel angle [deg]")
    ax.set_ylabel("lever [m]")
    ax.set_title(f"dead-ship level 1 (IS Code weather criterion): b / a = {float(ds.area_ratio):.3f}")
    ax.legend(loc="upper left", fontsize="small", frameon=False)
    return fig


def sea_states(ds, ax=None):
    """C_S of each sea state of the scatter diagram, with its bounds and weight written in the cell.

    ``ds`` is the dataset of :func:`shiproll.sgisc.dead_ship_level2`; ``ax`` an Axes to draw in (a new figure
    sized to the diagram when None). Returns the figure.
    """
    import numpy as np

    hs, tz = ds["hs"].values, ds["tz"].values
    cs, lo, hi, w = (ds[n].values for n in ("short_term_index", "short_term_index_lower", "short_term_index_upper",
                                             "sea_state_probability"))
    fig, ax = _axes(ax, (1.6 * tz.size + 2.5, 1.0 * hs.size + 1.8))
    mesh = ax.pcolormesh(np.arange(tz.size + 1) - 0.5, np.arange(hs.size + 1) - 0.5, np.ma.masked_invalid(cs),
                         cmap="Reds", vmin=0.0, vmax=1.0)
    for i in range(hs.size):
        for j in range(tz.size):
            if w[i, j] > 0:  # white on the dark cells, black on the light ones
                ax.text(j, i, f"{cs[i, j]:.3g}\n[{lo[i, j]:.2g}, {hi[i, j]:.2g}]\nW {w[i, j]:.3g}", ha="center",
                        va="center", fontsize="x-small", color="w" if cs[i, j] > 0.55 else "k")
    ax.set_xticks(range(tz.size), [f"{t:g}" for t in tz])
    ax.set_yticks(range(hs.size), [f"{h:g}" for h in hs])
    ax.set_xlabel("Tz [s]")
    ax.set_ylabel("Hs [m]")
    fig.colorbar(mesh, ax=ax, label="C_S, probability within the exposure [1]")
    ax.set_title(f"dead-ship level 2: C = {float(ds.dead_ship_index):.4g} "
                 f"[{float(ds.dead_ship_index_lower):.3g}, {float(ds.dead_ship_index_upper):.3g}]", fontsize="medium")
    return fig


def check1_cases(ds, ax=None):
    """The Mathieu chart at the case damping with every wave case at its even speeds and both headings.

    ``ds`` is the dataset of :func:`shiproll.sgisc.parametric_level2_check1`; ``ax`` an Axes to draw in (a new
    figure when None). Returns the figure.
    """
    import numpy as np
    from ..parametric import mathieu_chart
    from .parametric import mathieu_chart as draw

    h = ds["modulation"].values
    top = max(0.05, 1.5 * float(np.nanmax(h))) if np.isfinite(h).any() else 0.05
    chart = mathieu_chart(np.linspace(0.25, 3.0, 111), np.linspace(0.0, top, 41), float(ds["damping_ratio"]))
    fig = draw(chart, ax=ax, title="level 2 check 1: the wave cases on the Mathieu chart")
    ax = fig.axes[0] if ax is None else ax
    ratio = ds["frequency_ratio"].values
    hh = np.broadcast_to(h[:, None, None], ratio.shape)
    unstable = ds["stable"].values == 0
    ax.scatter(ratio[~unstable], hh[~unstable], facecolors="none", edgecolors="C0", s=20, zorder=3, label="stable")
    ax.scatter(ratio[unstable], hh[unstable], color="C3", edgecolors="k", s=20, zorder=3, label="parametric roll")
    first = ds["unstable_ratio"].values  # the lowest unstable speed of each case (a tongue centre may lie off the grid)
    ax.scatter(first, h, marker="*", color="C3", edgecolors="k", s=80, zorder=4, label="lowest unstable speed")
    ax.legend(loc="upper left", fontsize="small", frameon=False)
    return fig


def check2_speeds(ds, ax=None):
    """The steady roll amplitude of each wave case over speed, head and following seas, with the roll limit.

    ``ds`` is the dataset of :func:`shiproll.sgisc.parametric_level2_check2`; ``ax`` an Axes to draw in (a new
    figure when None). Returns the figure.
    """
    import numpy as np

    knot = KNOT
    fig, ax = _axes(ax, (7.0, 4.2))
    u = ds["ship_speed"].values / knot
    amp = np.degrees(ds["roll_amplitude"].values)
    for i in range(amp.shape[0]):
        for b, (style, name) in enumerate((("--", "following"), ("-", "head"))):
            ax.plot(u, amp[i, :, b], style, marker="o", ms=3, color=f"C{i % 10}",
                    label=f"case {i}, {name} seas" if amp.shape[0] <= 4 else (None if b else f"case {i}"))
    limit = float(ds["roll_limit"])
    if np.isfinite(limit):
        ax.axhline(math.degrees(limit), color="k", lw=0.8, ls=":", label="roll limit")
    ax.set_xlabel("ship speed [kn]")
    ax.set_ylabel("steady roll amplitude [deg]")
    c2 = float(ds["c2"])
    ax.set_title("level 2 check 2" + (f": C2 = {c2:.4g}" if np.isfinite(c2) else ""))
    ax.legend(loc="upper left", fontsize="small", frameon=False)
    return fig
