"""Location of switching events on the dense output, refined by Newton steps of the integrator.

An event is a level crossing of one integrated component, written ``g = sgn (y[comp] - level)`` and
detected when ``g`` goes from >= 0 to < 0 inside a step.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from .physics import free_force
from .rk import dense, step

_JIT = dict(cache=True, nogil=True)


@njit(**_JIT)
def g_dense(k, h, y0, y1, comp, level, sgn, theta):
    """Event function on the dense output of the last step."""
    d0, d1 = dense(k, h, y0, y1, theta)
    return sgn * ((d0 if comp == 0 else d1) - level)


@njit(**_JIT)
def dense_root(k, h, y0, y1, comp, level, sgn, ta, tb):
    """Bracketed root of the event function in ``[ta, tb]`` (Illinois method); returns theta.

    Needs ``g(ta) >= 0 > g(tb)``; the result is resolved to about 1e-15 of the step.
    """
    ga = g_dense(k, h, y0, y1, comp, level, sgn, ta)
    gb = g_dense(k, h, y0, y1, comp, level, sgn, tb)
    side = 0
    for _ in range(200):
        if tb - ta <= 1e-15:
            break
        denom = ga - gb
        tm = tb - gb * (tb - ta) / (gb - ga) if denom != 0.0 else 0.5 * (ta + tb)
        if not (ta < tm < tb):
            tm = 0.5 * (ta + tb)
        gm = g_dense(k, h, y0, y1, comp, level, sgn, tm)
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
    if ga == gb:
        return tb
    th = ta + ga * (tb - ta) / (ga - gb)
    return min(max(th, ta), tb)


@njit(**_JIT)
def refine(form, t, y0, y1, h, theta, comp, level, br0, br1, sys, kk, phib, k, k2):
    """Newton refinement of an event time with full steps of the integrator from ``(t, y)``.

    ``k[0]`` holds ``f(t, y)``. Each iteration takes one step of size ``theta h`` (5th-order accurate,
    unlike the 4th-order dense output) and corrects ``theta`` by the component's own derivative.
    Returns ``(theta, z0, z1)``: the refined fraction of the step and the state there.
    """
    k2[0, 0] = k[0, 0]
    k2[0, 1] = k[0, 1]
    th = theta
    z0, z1, e0, e1 = step(form, t, y0, y1, th * h, br0, br1, sys, kk, phib, k2)
    for _ in range(4):
        g = (z0 if comp == 0 else z1) - level
        dg = k2[6, comp]
        if dg == 0.0 or not np.isfinite(dg):
            break
        dth = -g / (dg * h)
        if abs(dth) > 0.05:  # Newton far from the dense root: keep the dense estimate
            break
        new = th + dth
        if new <= 0.0:
            break
        if abs(dth * h) <= 4e-16 * (abs(t) + abs(h)):
            th = new
            break
        th = new
        z0, z1, e0, e1 = step(form, t, y0, y1, th * h, br0, br1, sys, kk, phib, k2)
    z0, z1, e0, e1 = step(form, t, y0, y1, th * h, br0, br1, sys, kk, phib, k2)
    return th, z0, z1


@njit(**_JIT)
def angle_level(which, has_bar, phib, cap_hi, cap_lo):
    """The angle levels watched inside a step: 0 the barrier, 1 starboard capsize, 2 port capsize.

    Returns ``(active, level, sign)``; the allowed side is ``sign (phi - level) >= 0``.
    """
    if which == 0:
        return has_bar, phib, 1.0
    if which == 1:
        return np.isfinite(cap_hi), cap_hi, -1.0
    return np.isfinite(cap_lo), cap_lo, 1.0


@njit(**_JIT)
def release_time(p, phi, mf, sgn, ta, tb):
    """First time in ``(ta, tb]`` the at-rest force ``sgn (xi - G(phi)) - M_f`` turns positive.

    Bisection on the exact force (it is cheap and known everywhere), to round-off of ``t``; needs the
    force to be positive at ``tb``. The result lies on the positive side, so the motion that starts
    there accelerates away from rest.
    """
    if sgn * free_force(ta, phi, p) - mf > 0.0:
        return ta
    for _ in range(200):
        if tb - ta <= 2e-16 * max(abs(ta), abs(tb), 1.0):
            break
        tm = 0.5 * (ta + tb)
        if sgn * free_force(tm, phi, p) - mf > 0.0:
            tb = tm
        else:
            ta = tm
    return tb
