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
def hermite_root(y, m0, z, m1, level, sgn, ta, tb):
    """Root of ``sgn (H(th) - level)`` in ``[ta, tb]`` where it goes from >= 0 to < 0 (Illinois), to 1e-13 of the step."""
    ga = sgn * (hermite(y, m0, z, m1, ta) - level)
    gb = sgn * (hermite(y, m0, z, m1, tb) - level)
    side = 0
    for _ in range(100):
        if tb - ta <= 1e-13:
            break
        tm = tb - gb * (tb - ta) / (gb - ga) if ga != gb else 0.5 * (ta + tb)
        if not (ta < tm < tb):
            tm = 0.5 * (ta + tb)
        gm = sgn * (hermite(y, m0, z, m1, tm) - level)
        if gm < 0.0:
            tb, gb = tm, gm
            if side == -1:
                ga *= 0.5
            side = -1
        else:
            ta, ga = tm, gm
            if side == 1:
                gb *= 0.5
            side = 1
    return tb if ga == gb else min(max(ta + ga * (tb - ta) / (ga - gb), ta), tb)
