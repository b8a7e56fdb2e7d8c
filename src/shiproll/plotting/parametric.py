"""The Mathieu stability chart with the ship's operating points (:mod:`shiproll.parametric`).

matplotlib is imported inside the functions; the figure is returned, never shown.
"""

from __future__ import annotations

import numpy as np

from ..constants import KNOT
from ._axes import axes

__all__ = ["mathieu_chart", "risk_polar"]


def mathieu_chart(chart, points=None, ax=None, title=None, label_speed=True):
    """Instability tongues over ``(omega_e / omega_n, h)`` shaded by the growth rate, with operating points.

    Parameters
    ----------
    chart : xarray.Dataset
        From :func:`shiproll.parametric.mathieu_chart` (``floquet_exponent``, ``stable``).
    points : xarray.Dataset, optional
        From :func:`shiproll.parametric.operating_points`: each speed and heading drawn at its
        ``(frequency_ratio, modulation)``; unstable points filled, stable ones open.
    ax : matplotlib Axes, optional
    title : str, optional
    label_speed : bool
        Write the speed [kn] beside each point.

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, ax = axes(ax, figsize=(6.4, 3.8))
    r = chart["frequency_ratio"].values
    h = chart["modulation"].values
    expo = np.where(chart["stable"].values.astype(bool), np.nan, chart["floquet_exponent"].values)
    mesh = ax.pcolormesh(r, h, expo.T, shading="nearest", cmap="Reds", vmin=0.0)
    fig.colorbar(mesh, ax=ax, label="growth rate per unit $\\omega_n t$ [1]")
    ax.contour(r, h, chart["stable"].values.T.astype(float), levels=[0.5], colors="k", linewidths=0.8)
    if points is not None:
        ratio = points["frequency_ratio"].values
        hh = np.full(ratio.shape, float(points["modulation"]))
        stable = points["stable"].values
        unstable = stable == 0
        ax.scatter(ratio[~unstable], hh[~unstable], facecolors="none", edgecolors="C0", s=28, zorder=3,
                   label="operating point, stable")
        ax.scatter(ratio[unstable], hh[unstable], color="C3", edgecolors="k", s=28, zorder=3,
                   label="operating point, parametric roll")
        if label_speed:
            speeds = np.broadcast_to(points["ship_speed"].values[:, None], ratio.shape)
            for x, y, u in zip(ratio.ravel(), hh.ravel(), speeds.ravel()):
                if np.isfinite(x):
                    ax.annotate(f"{u / KNOT:.0f} kn", (x, y), textcoords="offset points", xytext=(0, 6),
                                ha="center", fontsize="x-small")
        ax.legend(loc="upper left", fontsize="small", frameon=False)
    ax.set_xlim(r.min(), r.max())
    ax.set_ylim(h.min(), h.max())
    ax.set_xlabel("frequency ratio $\\omega_e / \\omega_n$ [1]")
    ax.set_ylabel("modulation $h = \\Delta GM / GM$ [1]")
    zeta = chart.attrs.get("zeta")
    ax.set_title(title if title is not None else (f"Mathieu chart, zeta = {zeta:g}" if zeta is not None else ""))
    return fig


def risk_polar(risk, ax=None, title=None):
    """Polar plot of the Floquet growth rate over wave heading (angle) and ship speed (radius, kn).

    Parameters
    ----------
    risk : xarray.Dataset
        From :func:`shiproll.parametric.risk_over_headings` (``floquet_exponent``, ``stable``).
    ax : matplotlib polar Axes, optional
        A new polar figure is made when None (head seas at the top, following seas at the bottom).
    title : str, optional

    Returns
    -------
    matplotlib.figure.Figure
    """
    import matplotlib.pyplot as plt

    if ax is None:
        fig, ax = plt.subplots(figsize=(4.8, 4.2), subplot_kw=dict(projection="polar"), constrained_layout=True)
    fig = ax.figure
    mu = risk["wave_heading"].values
    kn = risk["ship_speed"].values / KNOT
    expo = np.where(risk["stable"].values == 0, risk["floquet_exponent"].values, np.nan)
    theta, rad = np.meshgrid(mu, kn)
    ax.set_theta_zero_location("S")  # following seas (mu = 0) at the bottom, head seas at the top
    top = float(np.nanmax(expo)) if np.isfinite(expo).any() else 1.0  # all stable: an empty scale from zero
    mesh = ax.pcolormesh(theta, rad, expo, shading="nearest", cmap="Reds", vmin=0.0, vmax=max(top, 1e-12))
    ax.scatter(theta[risk["stable"].values == 1], rad[risk["stable"].values == 1], s=6, color="0.6",
               label="stable")
    fig.colorbar(mesh, ax=ax, label="growth rate per unit $\\omega_n t$ [1]", shrink=0.8)
    ax.set_ylim(0.0, max(float(kn.max()), 1e-9))
    ax.set_xlabel("wave heading [deg], head seas at the top\nradius: ship speed [kn]; grey dots: stable",
                  fontsize="small")
    ax.set_title(title if title is not None else "parametric roll risk")
    return fig
