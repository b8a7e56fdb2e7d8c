"""Cubic Hermite interpolation over one step and the bracketed root of a level crossing on it."""

from __future__ import annotations

from numba import njit

_JIT = dict(cache=True, nogil=True)


@njit(**_JIT)
def hermite(y, m0, z, m1, th):
    """Cubic Hermite interpolant with end values ``y, z`` and end slopes ``m0, m1`` (times the step)."""
    t2 = th * th
    t3 = t2 * th
    return (2.0 * t3 - 3.0 * t2 + 1.0) * y + (t3 - 2.0 * t2 + th) * m0 + (3.0 * t2 - 2.0 * t3) * z + (t3 - t2) * m1


@njit(**_JIT)
def hermite_slope(y, m0, z, m1, th):
    """``d/dth`` of :func:`hermite`."""
    return 6.0 * th * (th - 1.0) * (y - z) + ((3.0 * th - 4.0) * th + 1.0) * m0 + (3.0 * th - 2.0) * th * m1


@njit(**_JIT)
def hermite_root(y, m0, z, m1, level, sgn, ta, tb):
    """Root of ``sgn (H(th) - level)`` in ``[ta, tb]`` where it goes from >= 0 to < 0, to 1e-13 of the step.

    Newton's method on the cubic, kept inside the bracket: a Newton step that would leave it is
    replaced by bisection, and every evaluated point narrows the bracket, so the result is always a
    sign change of the interpolant. Starts from the secant point of the bracket.
    """
    ga = sgn * (hermite(y, m0, z, m1, ta) - level)
    gb = sgn * (hermite(y, m0, z, m1, tb) - level)
    th = ta + ga * (tb - ta) / (ga - gb) if ga != gb else 0.5 * (ta + tb)
    if not (ta <= th <= tb):
        th = 0.5 * (ta + tb)
    for _ in range(100):
        g = sgn * (hermite(y, m0, z, m1, th) - level)
        if g < 0.0:
            tb = th
        else:
            ta = th
        d = sgn * hermite_slope(y, m0, z, m1, th)
        step = -g / d if d != 0.0 else 2.0
        if abs(step) <= 1e-13:
            return min(max(th + step, ta), tb)
        tn = th + step
        if not (ta < tn < tb):
            tn = 0.5 * (ta + tb)
        if tb - ta <= 1e-13:
            return tn
        th = tn
    return th
