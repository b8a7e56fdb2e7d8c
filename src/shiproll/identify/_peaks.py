"""Free-decay record primitives: noise level, release, offset, refined peaks, equivalent damping per half cycle."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.polynomial import polynomial as P


def noise_level(x: np.ndarray) -> float:
    """Robust standard deviation of white noise on a smooth record, from its third differences.

    The third difference of white noise of variance ``s^2`` has variance ``20 s^2``; a smooth signal sampled
    well above its frequency contributes almost nothing. Uses the median absolute deviation.
    """
    d3 = np.diff(np.asarray(x, dtype=float), 3)
    if d3.size == 0:
        return 0.0
    return float(1.4826 * np.median(np.abs(d3 - np.median(d3))) / math.sqrt(20.0))


@dataclass(frozen=True)
class Release:
    """Where the free decay starts: ``index`` of the first sample used, the estimated release ``time`` [s] and
    ``angle`` [rad, offset removed], ``kind`` ("held": a plateau ends; "peak": a first extremum), and
    ``latest`` [s], the latest time the release can have happened."""

    index: int
    time: float
    angle: float
    kind: str
    latest: float


def _vertex(t, y, i, m):
    """Extremum of a quartic fitted to samples ``i-m .. i+m``: (time, value)."""
    lo, hi = max(i - m, 0), min(i + m + 1, y.size)
    if hi - lo < 5:
        return float(t[i]), float(y[i])
    scale = m * (t[1] - t[0])
    tau = (t[lo:hi] - t[i]) / scale
    c = P.polyfit(tau, y[lo:hi], 4)
    roots = P.polyroots(P.polyder(c))
    roots = roots[(np.abs(roots.imag) < 1e-9) & (np.abs(roots.real) <= 1.0)].real
    if roots.size == 0:
        return float(t[i]), float(y[i])
    r = roots[np.argmin(np.abs(roots))]
    return float(t[i] + r * scale), float(P.polyval(r, c))


def find_release(t: np.ndarray, y: np.ndarray, sigma: float) -> Release:
    """Release of a free decay in the offset-free record ``y``.

    The largest excursion ``A`` sets the side; before the record first crosses zero after reaching ``A/2``
    the last sample within ``4 sigma + 1e-4 A`` of the largest excursion is found. When the eighth of a period
    before it stays within 2 % of that excursion it ends a plateau (the model held, then let go): the release
    happened before the first sample clearly below the plateau (by more than ``6 sigma + 1e-4 A``).
    Otherwise the release is the extremum of a local fit (the model pushed and let go at its first peak).
    """
    big = np.abs(y)
    amp = float(big.max())
    i_big = int(np.argmax(big > 0.5 * amp))
    s = 1.0 if y[i_big] > 0 else -1.0
    after = np.flatnonzero(s * y[i_big:] < 0.0)
    i_zero = i_big + int(after[0]) if after.size else y.size
    seg = s * y[:i_zero]
    top = float(seg.max())
    tol = 4.0 * sigma + 1e-4 * amp
    near = np.flatnonzero(seg >= top - tol)
    i_rel = int(near[-1])
    quarter = max(i_zero - i_rel, 4)  # samples from the release to the crossing, about a quarter period
    j0 = max(i_rel - quarter // 2, 0)
    if i_rel - j0 >= 2 and np.all(seg[j0:i_rel + 1] > top - 0.02 * amp):
        level = float(np.median(seg[j0:i_rel + 1]))
        moving = np.flatnonzero(seg[i_rel:] < level - 6.0 * sigma - 1e-4 * amp)
        i_go = min(i_rel + (int(moving[0]) if moving.size else 1), y.size - 1)
        return Release(index=i_go, time=float(t[i_go - 1]), angle=s * level, kind="held", latest=float(t[i_go]))
    m = max(3, int(round(quarter / 2.5)))
    i_top = int(np.argmax(seg))
    tv, yv = _vertex(t, y, i_top, m)
    idx = min(int(np.searchsorted(t, tv, side="right")) + 2, t.size - 1)
    return Release(index=idx, time=tv, angle=yv, kind="peak", latest=float(t[idx]))


def half_cycle_peaks(t, y, start: int, release: Release, sigma: float, min_amplitude: float):
    """Refined extrema of the free decay after ``start``, the release first: ``(times [s], signed values)``.

    Half cycles are cut at crossings of zero with a dead band of ``3 sigma``; in each the largest excursion is
    refined by a local quartic fit over about a fifth of a half cycle. The list stops at the first half cycle
    whose amplitude falls below ``min_amplitude``.
    """
    yy, tt = y[start:], t[start:]
    band = 3.0 * sigma
    state = np.where(yy > band, 1, np.where(yy < -band, -1, 0))
    known = np.flatnonzero(state)
    if known.size == 0:
        return np.array([release.time]), np.array([release.angle])
    filled = state[known][np.maximum(np.searchsorted(known, np.arange(yy.size), side="right") - 1, 0)]
    cuts = np.concatenate([[0], np.flatnonzero(np.diff(filled)) + 1, [yy.size]])
    times, values = [release.time], [release.angle]
    half = np.diff(cuts[1:-1])
    m = max(3, int(round(np.median(half) / 10.0))) if half.size else 3
    for a, b in zip(cuts[:-1], cuts[1:]):
        if b - a < 3:
            continue
        k = a + int(np.argmax(np.abs(yy[a:b])))
        if np.sign(yy[k]) == np.sign(values[-1]) or k in (0, yy.size - 1) or k == b - 1:
            continue  # the release half cycle, or a half cycle cut by the record end
        if abs(yy[k]) < min_amplitude:
            break
        tv, yv = _vertex(tt, yy, k, m)
        times.append(tv)
        values.append(yv)
    return np.asarray(times), np.asarray(values)


def offset_from_peaks(values: np.ndarray) -> float:
    """Offset estimated from alternating peaks: median of ``(p[k-1] + 2 p[k] + p[k+1]) / 4``.

    For peaks ``(-r)^k A`` about zero this sum is ``(1 - r)^2`` times a peak, second order in the decay per
    half cycle, so what remains is the offset.
    """
    if values.size < 3:
        return 0.0
    return float(np.median((values[:-2] + 2.0 * values[1:-1] + values[2:]) / 4.0))


def equivalent_damping(values: np.ndarray):
    """Per half cycle: mean amplitude ``(|A_k| + |A_k+1|)/2`` and ``zeta_eq = d / sqrt(pi^2 + d^2)``,
    ``d = ln(|A_k| / |A_k+1|)`` the logarithmic decrement over the half cycle."""
    a = np.abs(values)
    d = np.log(a[:-1] / a[1:])
    return 0.5 * (a[:-1] + a[1:]), d / np.sqrt(math.pi**2 + d**2)


def extrema(t: np.ndarray, y: np.ndarray, sigma: float):
    """Refined extremum of every complete half cycle of ``y`` about zero: ``(times [s], signed values)``.

    Half cycles are cut at crossings of zero with a dead band of ``3 sigma``; the partial half cycles at both
    ends of the record are left out.
    """
    band = 3.0 * sigma
    state = np.where(y > band, 1, np.where(y < -band, -1, 0))
    known = np.flatnonzero(state)
    if known.size == 0:
        return np.zeros(0), np.zeros(0)
    filled = state[known][np.maximum(np.searchsorted(known, np.arange(y.size), side="right") - 1, 0)]
    cuts = np.flatnonzero(np.diff(filled)) + 1
    if cuts.size < 2:
        return np.zeros(0), np.zeros(0)
    m = max(3, int(round(np.median(np.diff(cuts)) / 10.0)))
    times, values = [], []
    for a, b in zip(cuts[:-1], cuts[1:]):
        k = a + int(np.argmax(np.abs(y[a:b])))
        tv, yv = _vertex(t, y, k, m)
        times.append(tv)
        values.append(yv)
    return np.asarray(times), np.asarray(values)
