"""Where a free decay starts: release time and angle, and the offset (steps 1-2 of :func:`roll_decay`)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._validation import finite_float, positive_float
from . import _checks, _peaks

__all__ = ["find_release", "DecayStart"]


@dataclass(frozen=True)
class DecayStart:
    """Where a free decay starts: release ``time`` [s], ``angle`` [rad, from the offset], the ``offset``
    (equilibrium angle) [rad] and ``kind`` ("held": a plateau ends; "peak": pushed and let go at a first
    extremum; "given").

    Examples
    --------
    >>> import numpy as np, shiproll as sr
    >>> t = np.arange(0.0, 30.0, 0.01)
    >>> phi = 0.01 + np.where(t < 5, 0.15, 0.15 * np.exp(-0.03 * (t - 5)) * np.cos(2.5 * (t - 5)))
    >>> start = sr.identify.find_release(t, phi)   # held at 0.16 rad until 5 s, about an offset of 0.01 rad
    >>> type(start).__name__, start.kind, round(start.time, 2), round(start.angle, 3), round(start.offset, 3)
    ('DecayStart', 'held', 5.0, 0.15, 0.01)
    """

    time: float
    angle: float
    offset: float
    kind: str


def find_release(t, phi, *, offset="peaks", release=None) -> DecayStart:
    """Release and offset of a free-decay record (steps 1-2 of :func:`roll_decay`), e.g. to predict a repeat run.

    Parameters
    ----------
    t, phi : array_like, shape (n,)
        Times [s] (uniform) and roll angle [rad].
    offset : {"peaks", "tail"} or float
        As in :func:`roll_decay`.
    release : float, optional
        A release time [s] to use instead of finding it.

    Returns
    -------
    DecayStart

    Examples
    --------
    >>> import numpy as np, shiproll as sr
    >>> t = np.arange(0.0, 30.0, 0.01)
    >>> phi = 0.01 + np.where(t < 5, 0.15, 0.15 * np.exp(-0.03 * (t - 5)) * np.cos(2.5 * (t - 5)))
    >>> s = sr.identify.find_release(t, phi)
    >>> s.kind, round(s.time, 2), round(s.angle, 3), round(s.offset, 3)
    ('held', 5.0, 0.15, 0.01)
    """
    t, phi = _check_record(t, phi)
    if isinstance(offset, str) and offset not in ("peaks", "tail"):
        raise ValueError(f"offset={offset!r} is not known; use 'peaks', 'tail' or an angle in rad")
    off, rel, _, _, _ = _locate(t, phi, offset, release, None)
    return DecayStart(time=rel.time, angle=rel.angle, offset=off, kind=rel.kind)


def _check_record(t, phi):
    t, phi = _checks.record(t, phi, "phi", angle=True)
    if np.ptp(phi) == 0.0:
        raise ValueError("phi is constant, so the record holds no decay; pass the roll-angle column of a decay test")
    return t, phi


def _locate(t, phi, offset, release, min_amplitude):
    """Offset, release and refined peaks (one pass, or two when the offset comes from the peaks)."""
    sigma = _peaks.noise_level(phi)
    tail = float(np.mean(phi[-max(phi.size // 10, 1):]))
    off = tail if isinstance(offset, str) else finite_float("offset", offset)
    for _ in range(2 if offset == "peaks" else 1):
        y = phi - off
        if release is None:
            rel = _peaks.find_release(t, y, sigma)
        else:
            tr = finite_float("release", release)
            if not t[0] <= tr < t[-1]:
                raise ValueError(f"release={tr} s lies outside the record [{t[0]:g}, {t[-1]:g}] s; give a time inside it")
            i = int(np.searchsorted(t, tr, side="left"))
            rel = _peaks.Release(index=i, time=tr, angle=float(np.interp(tr, t, y)), kind="given", latest=float(t[i]))
        floor = max(0.02 * abs(rel.angle), 10.0 * sigma) if min_amplitude is None else positive_float(
            "min_amplitude", min_amplitude)
        tp, vp = _peaks.half_cycle_peaks(t, y, rel.index, rel, sigma, floor)
        if offset == "peaks":
            off += _peaks.offset_from_peaks(vp)
    return off, rel, tp, vp, sigma


