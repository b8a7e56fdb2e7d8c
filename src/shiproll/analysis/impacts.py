"""Impacts in a measured roll record: detection, one-sided velocities and restitution.

The velocity jumps at an impact, so the velocities just before and just after must each come from the
samples on their own side only. A centred smoothing filter (Savitzky-Golay, moving average then gradient)
mixes the two sides over its window: it smears the jump and biases the coefficient of restitution. Here a
low-order polynomial is fitted to the ``window`` samples before the impact sample and another to the
``window`` samples after it; the impact is where the two fits meet, and each fit's derivative there is
the velocity on its side.
"""

from __future__ import annotations

import math

import numpy as np
import xarray as xr
from numpy.polynomial import polynomial as P
from scipy.optimize import brentq
from scipy.signal import find_peaks

from .._metadata import attrs
from .._validation import finite_array, finite_float, positive_float, warn_if_degrees

__all__ = ["detect_impacts", "impacts_per_period", "impact_map"]

_VARS = ("impact_time", "impact_angle", "velocity_before", "velocity_after", "restitution")


def _side(barrier_angle: float, side: str | None) -> int:
    """+1 for a barrier below the data (the motion keeps ``phi >= barrier_angle``), -1 above."""
    if side is None:
        if barrier_angle == 0.0:
            raise ValueError("barrier_angle=0 does not tell which side the barrier is on; pass side='below' or 'above'")
        return 1 if barrier_angle < 0.0 else -1
    if side not in ("below", "above"):
        raise ValueError(f"side must be 'below', 'above' or None, got {side!r}")
    return 1 if side == "below" else -1


def _meeting_time(pb: np.ndarray, pa: np.ndarray, lo: float, hi: float) -> float:
    """Local time in ``[lo, hi]`` where the two fitted polynomials meet; 0 (the impact sample) when they do not."""
    diff = P.polysub(pb, pa)
    f_lo, f_hi = P.polyval(lo, diff), P.polyval(hi, diff)
    if f_lo * f_hi > 0.0:
        return 0.0
    return float(brentq(lambda x: P.polyval(x, diff), lo, hi, xtol=1e-12)) if f_lo != f_hi else 0.0


def detect_impacts(
    t,
    phi,
    barrier_angle: float,
    window: int = 8,
    tolerance: float = 0.01,
    *,
    order: int = 2,
    side: str | None = None,
) -> xr.Dataset:
    """Impacts against a one-sided barrier in a measured roll-angle record.

    An impact is a velocity reversal next to the barrier: a local extremum of the angle, towards the
    barrier, lying within ``tolerance`` of ``barrier_angle``, where the motion arrives towards the barrier
    and leaves away from it. The sample nearest the barrier is left out; a polynomial of degree ``order``
    is fitted to the ``window`` samples before it and another to the ``window`` samples after it (never
    across a neighbouring impact). The impact time is where the two fits meet, and ``velocity_before`` /
    ``velocity_after`` are their derivatives there (one-sided fits: no smearing of the jump).

    Sign convention: a barrier at a negative angle (port) lies below the data, the motion keeps
    ``phi >= barrier_angle`` and impacts are local minima; a positive angle (starboard) lies above, with
    ``phi <= barrier_angle`` and local maxima. ``side`` overrides this.

    Parameters
    ----------
    t : array_like, shape (n,)
        Times [s], strictly increasing.
    phi : array_like, shape (n,)
        Measured roll angle [rad].
    barrier_angle : float
        Angle of the barrier [rad].
    window : int
        Samples in each one-sided fit (at least ``order + 2``); also the least spacing between impacts.
    tolerance : float
        Largest distance from the barrier of an impact sample [rad]; the record may not pass the barrier
        by more than this.
    order : int
        Degree of the one-sided polynomials (2 fits a flight under a nearly constant moment).
    side : {"below", "above"}, optional
        Where the barrier lies with respect to the data; by default from the sign of ``barrier_angle``.

    Returns
    -------
    xarray.Dataset
        Along ``impact``: ``impact_time`` [s], ``impact_angle`` [rad], ``velocity_before`` and
        ``velocity_after`` [rad/s], ``restitution = |velocity_after / velocity_before|`` [1] and
        ``impact_sample``; ``attrs`` hold the settings and ``n_rejected`` (extrema near the barrier
        without a clear reversal or with too few samples to fit).

    Raises
    ------
    ValueError
        When the record passes the barrier by more than ``tolerance`` (barrier on the wrong side).

    Examples
    --------
    >>> import numpy as np
    >>> t = np.arange(0.0, 4.0, 0.01)
    >>> tau = np.mod(t - 0.505, 1.0)  # flights of 1 s starting at 0.505 s with 0.5 rad/s, g = 1 rad/s^2
    >>> phi = -0.1 + 0.5 * tau - 0.5 * tau**2
    >>> table = detect_impacts(t, phi, barrier_angle=-0.1)
    >>> np.round(table.restitution.values, 3).tolist()
    [1.0, 1.0, 1.0, 1.0]
    """
    t = finite_array("t", t, min_size=3)
    phi = finite_array("phi", phi, min_size=3)
    if phi.shape != t.shape:
        raise ValueError(f"t and phi must have the same length, got {t.size} and {phi.size}; pass matching arrays")
    if (np.diff(t) <= 0).any():
        raise ValueError("t must increase strictly; sort the record by time first")
    barrier_angle = finite_float("barrier_angle", barrier_angle)
    warn_if_degrees("barrier_angle", barrier_angle)
    tolerance = positive_float("tolerance", tolerance)
    for name, value, least in (("order", order, 1), ("window", window, None)):
        least = order + 2 if least is None else least
        if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < least:
            raise ValueError(f"{name} must be an integer >= {least}, got {value!r}")
    s = _side(barrier_angle, side)
    where = "below" if s > 0 else "above"
    y = s * (phi - barrier_angle)  # distance from the barrier, >= 0 on the free side
    if y.min() < -tolerance:
        i = int(np.argmin(y))
        raise ValueError(
            f"the record passes the barrier at {barrier_angle:g} rad by {-y.min():.3g} rad (phi={phi[i]:.4g} rad "
            f"at t={t[i]:g} s), more than tolerance={tolerance:g} rad, so the barrier does not lie {where} the "
            f"data; check barrier_angle and its sign, or pass side='{'above' if s > 0 else 'below'}'"
        )
    cand, _ = find_peaks(-y, height=-tolerance, distance=window)
    dt = float(np.median(np.diff(t)))
    rows, samples, rejected = [], [], 0
    for j, i in enumerate(cand):
        lo = max(i - window, cand[j - 1] + 1 if j else 0)
        hi = min(i + window, cand[j + 1] - 1 if j + 1 < cand.size else t.size - 1)
        if i - lo < order + 2 or hi - i < order + 2:
            rejected += 1
            continue
        tb, ta = (t[lo:i] - t[i]) / dt, (t[i + 1:hi + 1] - t[i]) / dt  # local time in samples
        pb, pa = P.polyfit(tb, y[lo:i], order), P.polyfit(ta, y[i + 1:hi + 1], order)
        tau = _meeting_time(pb, pa, tb[-1], ta[0])
        vb, va = P.polyval(tau, P.polyder(pb)) / dt, P.polyval(tau, P.polyder(pa)) / dt
        if not (vb < 0.0 < va):
            rejected += 1
            continue
        y_imp = 0.5 * (P.polyval(tau, pb) + P.polyval(tau, pa))
        rows.append((t[i] + tau * dt, barrier_angle + s * y_imp, s * vb, s * va, abs(va / vb)))
        samples.append(int(i))
    table = np.asarray(rows, dtype=float).reshape(-1, len(_VARS))
    # noise of a one-sided velocity: white angle noise (third differences, robust) through the fit weights
    d3 = np.diff(y, 3)
    sigma = float(1.4826 * np.median(np.abs(d3 - np.median(d3))) / math.sqrt(20.0)) if d3.size else 0.0
    basis = np.vander(np.arange(-window, 0, dtype=float), order + 1, increasing=True)
    weights = np.linalg.pinv(basis)[1]  # derivative at the impact sample (local time 0), per sample
    velocity_noise = sigma * float(np.linalg.norm(weights)) / dt
    ds = xr.Dataset(
        {name: ("impact", table[:, k], attrs(name)) for k, name in enumerate(_VARS)},
        coords={"impact": ("impact", np.arange(len(rows)), attrs("impact"))},
        attrs={"barrier_angle": barrier_angle, "side": where, "window": int(window), "order": int(order),
               "tolerance": tolerance, "n_rejected": rejected, "velocity_noise": velocity_noise},
    )
    ds["impact_sample"] = ("impact", np.asarray(samples, dtype=int), attrs("impact_sample"))
    return ds


def impacts_per_period(
    impact_times, period: float, t_start: float | None = None, t_end: float | None = None
) -> xr.Dataset:
    """Impacts counted per forcing period, and their mean number per period.

    Parameters
    ----------
    impact_times : array_like
        Times of the impacts [s], e.g. ``detect_impacts(...).impact_time``.
    period : float
        Forcing period [s].
    t_start, t_end : float, optional
        Span counted [s]; by default from half a period before the first impact to half a period after the
        last, so impacts once per period sit in the middle of their periods. Only whole periods are counted;
        for impacts every n-th period pass a span of whole multiples of n periods (e.g. up to the record end).

    Returns
    -------
    xarray.Dataset
        ``impact_count`` and ``cycle_start`` [s] along ``cycle``, and the scalar ``impacts_per_period``
        (1 for one impact per period, 0.5 for one every second period, 2 for two per period).

    Examples
    --------
    >>> float(impacts_per_period([1.0, 3.0, 5.0, 7.0], period=1.0, t_end=8.5).impacts_per_period)
    0.5
    """
    times = np.sort(finite_array("impact_times", impact_times, min_size=0))
    period = positive_float("period", period)
    if times.size == 0 and (t_start is None or t_end is None):
        raise ValueError("impact_times is empty; pass t_start and t_end to count zero impacts over a span")
    t_start = times[0] - 0.5 * period if t_start is None else finite_float("t_start", t_start)
    t_end = times[-1] + 0.5 * period if t_end is None else finite_float("t_end", t_end)
    n = int(math.floor((t_end - t_start) / period + 1e-9))
    if n < 1:
        raise ValueError(
            f"the span from t_start={t_start:g} s to t_end={t_end:g} s holds no whole period of {period:g} s; "
            f"widen the span"
        )
    starts = t_start + period * np.arange(n)
    inside = times[(times >= t_start) & (times < t_start + n * period)]
    counts = np.bincount(((inside - t_start) // period).astype(int).clip(0, n - 1), minlength=n)
    return xr.Dataset(
        {
            "impact_count": ("cycle", counts, attrs("impact_count")),
            "cycle_start": ("cycle", starts, attrs("cycle_start")),
            "impacts_per_period": ((), counts.sum() / n, attrs("impacts_per_period")),
        },
        coords={"cycle": ("cycle", np.arange(n), attrs("cycle"))},
        attrs={"period": period, "t_start": t_start, "t_end": t_end},
    )


def impact_map(impact_times, velocity_before, period: float, t0: float = 0.0) -> xr.Dataset:
    """Impact map: forcing phase at each impact against the impact velocity.

    Parameters
    ----------
    impact_times : array_like
        Times of the impacts [s].
    velocity_before : array_like
        Roll velocity just before each impact [rad/s].
    period : float
        Forcing period [s].
    t0 : float
        Time of zero forcing phase [s].

    Returns
    -------
    xarray.Dataset
        ``impact_phase`` [rad, in [0, 2 pi)] and ``velocity_before`` [rad/s] along ``impact``.

    Examples
    --------
    >>> ds = impact_map([0.5, 1.5], [-0.3, -0.3], period=1.0)
    >>> [round(v, 4) for v in ds.impact_phase.values.tolist()]
    [3.1416, 3.1416]
    """
    times = finite_array("impact_times", impact_times, min_size=0)
    vel = finite_array("velocity_before", velocity_before, min_size=0)
    if vel.shape != times.shape:
        raise ValueError(f"impact_times and velocity_before must have the same length, got {times.size} and {vel.size}")
    period = positive_float("period", period)
    phase = 2.0 * math.pi * np.mod((times - finite_float("t0", t0)) / period, 1.0)
    return xr.Dataset(
        {
            "impact_phase": ("impact", phase, attrs("impact_phase")),
            "velocity_before": ("impact", vel, attrs("velocity_before")),
        },
        coords={"impact": ("impact", np.arange(times.size), attrs("impact"))},
        attrs={"period": period, "t0": float(t0)},
    )
