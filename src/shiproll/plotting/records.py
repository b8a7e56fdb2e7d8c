"""Plots of measured records and fits: overlay of measured and predicted roll, spectrum, scalogram, phase
portrait, time history with impacts marked, restitution against impact speed.

Each function takes ``ax=`` (a new figure is made when None) and returns the figure; none calls ``show()``;
matplotlib is imported inside the functions. Angles are drawn in degrees unless ``degrees=False``.
"""

from __future__ import annotations

import numpy as np

from ._axes import angle_scale as _scale
from ._axes import axes as _axes
from ._axes import legend_below as _legend_below
from ._axes import portrait_labels as _portrait_labels

__all__ = ["overlay", "time_history", "spectrum", "peak_marks", "scalogram", "phase_portrait", "impacts", "restitution"]


def overlay(t, measured, predicted, ax=None, labels=("measured", "predicted"), title=None, degrees=True,
            ylabel=None, peaks=None):
    """Measured and predicted records on one axis, with their difference.

    Parameters
    ----------
    t, measured, predicted : array_like, shape (n,)
        Times [s] and the two records (roll angle [rad] unless ``ylabel`` says otherwise).
    ax : matplotlib Axes, optional
    labels : (str, str)
    degrees : bool
        Draw angles in degrees; set False for other signals (then ``ylabel`` names them).
    peaks : (times, measured amplitudes, predicted amplitudes, centre), optional
        Matched peak amplitudes to mark (as from :func:`shiproll.identify.compare`).

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> import numpy as np
    >>> t = np.linspace(0, 10, 200)
    >>> fig = overlay(t, 0.1 * np.sin(t), 0.1 * np.sin(1.01 * t))
    >>> len(fig.axes[0].lines)
    3
    """
    fig, ax = _axes(ax)
    k, unit = _scale(degrees)
    t, m, p = (np.asarray(a, dtype=float) for a in (t, measured, predicted))
    ax.plot(t, k * m, lw=1.0, color="0.25", label=labels[0])
    ax.plot(t, k * p, lw=0.9, color="C3", ls="--", label=labels[1])
    ax.plot(t, k * (p - m), lw=0.6, color="C0", alpha=0.7, label="difference")
    if peaks is not None:
        pt, pm, pp, centre = peaks
        sign = np.sign(np.interp(pt, t, m) - centre)
        ax.plot(pt, k * (centre + sign * np.asarray(pm)), "o", ms=2.5, color="0.25", label="_peaks measured")
        ax.plot(pt, k * (centre + sign * np.asarray(pp)), "x", ms=3.0, color="C3", label="_peaks predicted")
    ax.set_xlabel("time [s]")
    ax.set_ylabel(ylabel or f"roll angle [{unit}]")
    ax.margins(x=0)
    if title:
        ax.set_title(title, loc="left", fontsize="medium")
    _legend_below(ax)
    return fig


def time_history(t, phi, ax=None, title=None, degrees=True, barrier_angle=None):
    """A measured roll record against time (``barrier_angle`` [rad] drawn when given); returns the figure."""
    fig, ax = _axes(ax)
    k, unit = _scale(degrees)
    ax.plot(t, k * np.asarray(phi, dtype=float), lw=0.8, color="C0", label="roll angle")
    ax.set_xlabel("time [s]")
    ax.set_ylabel(f"roll angle [{unit}]")
    if barrier_angle is not None:
        ax.axhline(k * barrier_angle, color="k", lw=1.2, ls="--", label="barrier")
        _legend_below(ax)
    ax.margins(x=0)
    if title:
        ax.set_title(title, loc="left", fontsize="medium")
    return fig


def spectrum(ds, ax=None, title=None, omega_max=None, degrees=True):
    """Amplitude spectrum (from :func:`shiproll.analysis.spectrum`) against angular frequency, peaks marked.

    ``omega_max`` [rad/s] limits the axis (default: three times the largest peak frequency).
    """
    fig, ax = _axes(ax)
    k, unit = _scale(degrees)
    w, a = ds.omega.values, ds.amplitude.values
    ax.plot(w[1:], k * a[1:], lw=0.9, color="C0")
    top = omega_max if omega_max is not None else (3.0 * ds.peak_omega.values.max() if ds.sizes["peak"] else w[-1])
    top = min(top, w[-1])
    ax.set_xlim(0.0, top)
    for (wp, yp), (dx, dy) in zip(*peak_marks(ds, top)):
        ax.plot(wp, k * yp, "v", color="C3", ms=4)  # on the plotted curve, at the refined frequency
        ax.annotate(f"{wp:.3f} rad/s", (wp, k * yp), textcoords="offset points", xytext=(dx, dy), fontsize="small",
                    arrowprops={"arrowstyle": "-", "lw": 0.5, "color": "0.5"} if dy > 4 else None)
    ax.set_xlabel("angular frequency [rad/s]")
    ax.set_ylabel(f"amplitude [{unit}]")
    if title:
        ax.set_title(title, loc="left", fontsize="medium")
    return fig


def peak_marks(ds, omega_max):
    """Marker points and label offsets of the spectral peaks of ``ds`` shown up to ``omega_max`` [rad/s].

    Markers sit on the plotted curve (the bin amplitudes, linearly interpolated at the refined peak frequency,
    which the refined amplitude between bins would overshoot). Labels are offset upwards in steps of 11 points
    wherever a label would start within 14 % of the axis width of the previous one.

    Returns ``([(omega, amplitude_on_curve)], [(dx, dy) in points])``, in order of frequency.
    """
    w, a = ds.omega.values, ds.amplitude.values
    peaks = sorted(float(x) for x in ds.peak_omega.values if 0.0 < float(x) <= omega_max)
    points = [(wp, float(np.interp(wp, w, a))) for wp in peaks]
    offsets, last, level = [], None, 0
    for wp, _ in points:
        level = level + 1 if last is not None and wp - last < 0.14 * omega_max else 0
        offsets.append((4, 2 + 11 * level))
        last = wp
    return points, offsets


def scalogram(ds, ax=None, title=None, cmap="viridis"):
    """Magnitude of a scalogram (from :func:`shiproll.analysis.scalogram`) over time and pseudo-period.

    The colour bar carries the record's units (``scalogram(..., units=)``), or says they are the record's.
    """
    fig, ax = _axes(ax, figsize=(7.0, 3.6))
    mesh = ax.pcolormesh(ds.time.values, ds.pseudo_period.values, ds.magnitude.values, shading="auto", cmap=cmap,
                         rasterized=True)
    unit = ds.magnitude.attrs.get("units", "same as signal")
    fig.colorbar(mesh, ax=ax, label=f"|wavelet coefficient| [{'as the record' if unit == 'same as signal' else unit}]")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("pseudo-period [s]")
    if title:
        ax.set_title(title, loc="left", fontsize="medium")
    return fig


def phase_portrait(t, phi, dphi=None, ax=None, title=None, degrees=True, barrier_angle=None):
    """Roll velocity against roll angle of a record (velocity by the Savitzky-Golay derivative of
    :func:`shiproll.analysis.velocity` when not given; the method is written in the figure's corner)."""
    from ..analysis.portraits import velocity

    fig, ax = _axes(ax, figsize=(4.2, 3.6))
    k, unit = _scale(degrees)
    phi = np.asarray(phi, dtype=float)
    if dphi is None:
        dphi, how = velocity(t, phi)
        short = how.split(" (")[0] + (how[how.find(" over"):] if " over" in how else "")
        ax.text(0.01, 0.01, f"velocity: {short}", transform=ax.transAxes, fontsize="x-small", color="0.4",
                va="bottom")
    dphi = np.asarray(dphi, dtype=float)
    ax.plot(k * phi, k * dphi, lw=0.6, color="C0")
    _portrait_labels(ax, k, unit, barrier_angle, title)
    return fig


def impacts(t, phi, table, ax=None, title=None, degrees=True):
    """Time history with the impacts of a :func:`shiproll.analysis.detect_impacts` table marked."""
    fig = time_history(t, phi, ax=ax, title=title, degrees=degrees, barrier_angle=table.attrs.get("barrier_angle"))
    ax = fig.axes[0] if ax is None else ax
    k, _ = _scale(degrees)
    n = table.sizes["impact"]
    ax.plot(table.impact_time.values, k * table.impact_angle.values, "v", ms=3.5, color="C3", label=f"impacts ({n})")
    _legend_below(ax)
    return fig


def restitution(speed, e, law=None, ax=None, title=None, scatter=None):
    """Measured coefficient of restitution against impact speed, with a fitted law (and +/- its scatter)."""
    fig, ax = _axes(ax, figsize=(4.6, 3.4))
    speed = np.abs(np.asarray(speed, dtype=float))
    ax.plot(speed, e, "o", ms=3.0, color="C0", label=f"impacts ({speed.size})")
    if law is not None and speed.size:
        v = np.linspace(0.0, speed.max() * 1.05, 200)
        ev = law(v)
        ax.plot(v, ev, color="C3", lw=1.2, label="fitted law")
        if scatter:
            ax.fill_between(v, ev - scatter, ev + scatter, color="C3", alpha=0.15, lw=0, label="+/- scatter")
    ax.set_xlabel("impact speed |v-| [rad/s]")
    ax.set_ylabel("coefficient of restitution e [1]")
    ax.legend(loc="lower left", fontsize="small", frameon=False)
    if title:
        ax.set_title(title, loc="left", fontsize="medium")
    return fig
