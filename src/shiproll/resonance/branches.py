"""Branches of a nonlinear response curve: the backbone, the hysteresis band and the jump frequencies.

A softening ship (restoring that weakens with heel, e.g. :meth:`RollModel.from_capsize_angle`) has a response
curve that leans towards low frequencies: over a band of frequencies two steady motions coexist, a sweep up
follows the lower branch and jumps up at the upper end of the band, a sweep down follows the upper branch and
jumps down near the peak. The backbone, the frequency of free undamped roll against its amplitude, runs through
the peak.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.integrate import quad

from .._validation import finite_array

__all__ = ["backbone", "hysteresis"]


def _half_period(model, amplitude: float) -> float:
    """Time from 0 to the turning point ``amplitude`` of free undamped roll through the upright with energy V(A)."""
    energy = float(model.potential(amplitude))

    def integrand(theta):
        phi = amplitude * math.sin(theta)
        gap = energy - float(model.potential(phi))
        return abs(amplitude) * math.cos(theta) / math.sqrt(2.0 * gap) if gap > 0.0 else 0.0

    value, _ = quad(integrand, 0.0, 0.5 * math.pi, limit=200)
    return value


def _turning_point(model, energy: float, side: float, start: float) -> float:
    """Angle on ``side`` (+1 / -1) where the potential first reaches ``energy`` (NaN if it never does)."""
    hi = abs(start)
    limit = abs(model.vanishing_angle if side > 0 else model.vanishing_angle_port)
    limit = min(limit, math.pi) if math.isfinite(limit) else 4.0 * hi + 1.0
    while float(model.potential(side * hi)) < energy:
        if hi >= limit:
            return math.nan
        hi = min(2.0 * hi, limit)
    lo = 0.0
    for _ in range(80):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if float(model.potential(side * mid)) < energy else (lo, mid)
    return side * 0.5 * (lo + hi)


def backbone(model, amplitudes) -> np.ndarray:
    """Frequency [rad/s] of free undamped roll of ``model`` at each roll amplitude (the backbone curve).

    The period is the energy integral ``T = 2 * integral dphi / sqrt(2 (V(A) - V(phi)))`` between the starboard
    turning point ``A`` and the port turning point of the same energy, with ``V`` the potential of the
    restoring moment; damping, friction and the barrier are left out.

    Parameters
    ----------
    model : RollModel
        Its restoring (polynomial or GZ curve) is used.
    amplitudes : array_like
        Starboard roll amplitudes ``A`` [rad] > 0.

    Returns
    -------
    ndarray
        ``omega_b(A)`` [rad/s]; NaN where ``A`` lies beyond the range of stability (no oscillation).

    Examples
    --------
    >>> import shiproll as sr
    >>> m = sr.RollModel(1.0, restoring={3: -0.1})
    >>> w = backbone(m, [1e-3, 0.5])
    >>> round(float(w[0]), 6), bool(w[1] < 1.0)          # omega_n at small amplitude, softening above
    (1.0, True)
    """
    amps = finite_array("amplitudes", np.atleast_1d(amplitudes))
    if np.any(amps <= 0.0):
        raise ValueError(f"amplitudes must be positive roll angles in rad, got {amps.min()}; pass values > 0")
    out = np.full(amps.shape, math.nan)
    for i, a in enumerate(amps):
        if a >= abs(model.vanishing_angle) or float(model.restoring_moment(a)) <= 0.0:
            continue
        energy = float(model.potential(a))
        port = _turning_point(model, energy, -1.0, a)
        if not math.isfinite(port) or float(model.restoring_moment(port)) >= 0.0:
            continue
        period = 2.0 * (_half_period(model, a) + _half_period(model, port))
        out[i] = 2.0 * math.pi / period
    return out


def hysteresis(omegas, up, down, rtol=0.01) -> dict:
    """Hysteresis band and jump frequencies from the amplitudes of a sweep up and a sweep down.

    The band is the range of grid frequencies where the two branches differ by more than ``rtol`` relative; the
    jump of each sweep is the step at an edge of the band where its amplitude changes by more than half the gap
    between the branches at that edge (the larger if both do), reported at the middle of that step.

    Parameters
    ----------
    omegas : array_like, shape (n,)
        Increasing frequencies [rad/s].
    up, down : array_like, shape (n,)
        Roll amplitudes [rad] of the sweep up and the sweep down at ``omegas`` (NaN where a point failed).
    rtol : float, optional
        Relative difference of the branches that counts as two different motions (default 1 %).

    Returns
    -------
    dict
        ``band`` (low, high) [rad/s]; ``jump_omega`` and ``jump_size`` (amplitude after minus before [rad]) for
        ``"up"`` and ``"down"``; NaN where the branches never differ or a jump lies outside the grid.

    Examples
    --------
    >>> w = np.array([1.0, 1.1, 1.2, 1.3, 1.4])
    >>> h = hysteresis(w, [0.1, 0.2, 0.3, 0.9, 0.3], [0.1, 0.8, 0.9, 0.9, 0.3])
    >>> h["band"], h["jump_omega"]["up"], h["jump_omega"]["down"]
    ((1.1, 1.2), 1.25, 1.05)
    """
    w = np.asarray(omegas, dtype=float)
    branches = {"up": np.asarray(up, dtype=float), "down": np.asarray(down, dtype=float)}
    with np.errstate(invalid="ignore"):
        differ = np.abs(branches["up"] - branches["down"]) > rtol * np.fmax(branches["up"], branches["down"])
    out = {"band": (math.nan, math.nan), "jump_omega": {"up": math.nan, "down": math.nan},
           "jump_size": {"up": math.nan, "down": math.nan}}
    if not differ.any():
        return out
    idx = np.flatnonzero(differ)
    lo, hi = int(idx[0]), int(idx[-1])
    out["band"] = (float(w[lo]), float(w[hi]))
    steps = [(i, i + 1) for i in (lo - 1, hi) if 0 <= i and i + 1 < w.size]
    gap = np.abs(branches["up"] - branches["down"])
    for name, amp in branches.items():
        best = None
        for a, b in steps:
            before, after = (amp[a], amp[b]) if name == "up" else (amp[b], amp[a])
            size = after - before
            edge = gap[a] if a in (lo, hi) else gap[b]          # the branch gap at the band edge of this step
            if math.isfinite(size) and abs(size) > 0.5 * edge and (best is None or abs(size) > abs(best[1])):
                best = (0.5 * (w[a] + w[b]), size)
        if best is not None:
            out["jump_omega"][name], out["jump_size"][name] = float(best[0]), float(best[1])
    return out
