"""Event search inside a step, on the step's interpolant, for every integrator.

An integrator describes its step by the polynomial interpolant of its two integrated components,
``y_c(theta) = sum_m c[c, m] theta^m`` for ``0 <= theta <= 1`` (of degree ``c.shape[1] - 1``): the
engine's Dormand-Prince 5(4) dense output (:func:`dense_coefficients`, degree 4), its 8(5,3) dense output
(:func:`shiproll.engine.rk.dense8_coefficients`, degree 7), the ensemble lanes' cubic Hermite
(:func:`hermite_coefficients`, degree 4 with a zero top coefficient). :func:`find_event` then applies one rule to either: the velocity
component is tested for a reversal at 1/4, 1/2, 3/4 and the end of the step (so the angle is monotone
on the part before it and a shallow crossing cannot hide inside the step), then the watched angle levels
(the barrier, the capsize angles) are tested on that monotone part. An event is a crossing of
``g = sgn (y[comp] - level)`` from >= 0 to < 0; the earliest one wins.

The engine refines the located time with full steps of its scheme (:func:`refine`); the lanes with
one Newton correction of their own.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from .contact import CAPSIZE, IMPACT, NONE, REST
from .rk import increment, increment8, newton, step, step8
from .tableau import P
from .tableau8 import STAGES as STAGES8

_JIT = dict(cache=True, nogil=True)
_INNER = dict(_JIT, no_cpython_wrapper=True, no_cfunc_wrapper=True)
DEGREE = 4  # of the Dormand-Prince 5(4) and Hermite interpolants, c (2, 5); DOP853's is 7, c (2, 8)
# the interpolant's rows, as numpy integers: numba compiles a callee once for every distinct integer
# literal it is handed, a numpy scalar is a plain int64 to it (one compilation, a shorter cold start)
ANGLE = np.int64(0)
VELOCITY = np.int64(1)


@njit(**_INNER)
def dense_coefficients(k, h, y0, y1, c):
    """Fill ``c`` (2, 5) with the Dormand-Prince dense output of the last step as a polynomial in theta."""
    c[0, 0] = y0
    c[1, 0] = y1
    for m in range(4):
        s0 = 0.0
        s1 = 0.0
        for i in range(7):
            s0 += P[i, m] * k[i, 0]
            s1 += P[i, m] * k[i, 1]
        c[0, m + 1] = h * s0
        c[1, m + 1] = h * s1


@njit(**_INNER)
def hermite_coefficients(y0, y1, a0, z0, z1, a1, h, c):
    """Fill ``c`` (2, 5) with the cubic Hermite interpolants of angle and velocity over a step of size
    ``h`` from ``(y0, y1)`` (acceleration ``a0``) to ``(z0, z1)`` (acceleration ``a1``)."""
    _hermite_row(c, 0, y0, h * y1, z0, h * z1)
    _hermite_row(c, 1, y1, h * a0, z1, h * a1)


@njit(**_INNER)
def _hermite_row(c, r, y, m0, z, m1):
    c[r, 0] = y
    c[r, 1] = m0
    c[r, 2] = 3.0 * (z - y) - 2.0 * m0 - m1
    c[r, 3] = 2.0 * (y - z) + m0 + m1
    c[r, 4] = 0.0


@njit(**_INNER)
def value(c, comp, theta):
    """The interpolant of component ``comp`` at ``theta`` (its degree is ``c.shape[1] - 1``)."""
    if c.shape[1] == DEGREE + 1:  # a fixed trip count, unrolled: the lanes' and Dormand-Prince 5(4)'s case
        acc = c[comp, DEGREE]
        for m in range(DEGREE - 1, -1, -1):
            acc = acc * theta + c[comp, m]
        return acc
    deg = c.shape[1] - 1
    acc = c[comp, deg]
    for m in range(deg - 1, -1, -1):
        acc = acc * theta + c[comp, m]
    return acc


@njit(**_INNER)
def above(c, comp, theta, level):
    """``y[comp](theta) - level`` with ``level`` taken off the constant term first, so a step that starts on
    the level (a flight from the barrier) keeps the full precision of its small excursion from it."""
    if c.shape[1] == DEGREE + 1:
        acc = c[comp, DEGREE]
        for m in range(DEGREE - 1, 0, -1):
            acc = acc * theta + c[comp, m]
        return acc * theta + (c[comp, 0] - level)
    deg = c.shape[1] - 1
    acc = c[comp, deg]
    for m in range(deg - 1, 0, -1):
        acc = acc * theta + c[comp, m]
    return acc * theta + (c[comp, 0] - level)


@njit(**_INNER)
def slope(c, comp, theta):
    """``d/dtheta`` of the interpolant of component ``comp``."""
    if c.shape[1] == DEGREE + 1:
        acc = DEGREE * c[comp, DEGREE]
        for m in range(DEGREE - 1, 0, -1):
            acc = acc * theta + m * c[comp, m]
        return acc
    deg = c.shape[1] - 1
    acc = deg * c[comp, deg]
    for m in range(deg - 1, 0, -1):
        acc = acc * theta + m * c[comp, m]
    return acc


@njit(**_INNER)
def root(c, comp, level, sgn, ta, tb):
    """Bracketed root of ``sgn (y[comp](theta) - level)`` in ``[ta, tb]``, to about 1e-14 of the step.

    Needs ``g(ta) >= 0 > g(tb)``. Newton's method on the polynomial from the secant point, kept inside
    the bracket (a Newton step that would leave it is replaced by bisection, and every evaluated point
    narrows the bracket), so the result is always a sign change of the interpolant; it converges in a
    few iterations where the crossing is simple and falls back to bisection where it is not (grazing).
    """
    ga = sgn * above(c, comp, ta, level)
    gb = sgn * above(c, comp, tb, level)
    th = ta + ga * (tb - ta) / (ga - gb) if ga != gb else 0.5 * (ta + tb)
    if not (ta <= th <= tb):
        th = 0.5 * (ta + tb)
    for _ in range(100):
        g = sgn * above(c, comp, th, level)
        if g < 0.0:
            tb = th
        else:
            ta = th
        d = sgn * slope(c, comp, th)
        step = -g / d if d != 0.0 else 2.0
        if abs(step) <= 1e-14 or tb - ta <= 1e-14:
            return min(max(th + step, ta), tb) if abs(step) <= 1e-14 else tb
        tn = th + step
        if not (ta < tn < tb):
            tn = 0.5 * (ta + tb)
        th = tn
    return tb


@njit(**_INNER)
def angle_level(which, has_bar, phib, cap_hi, cap_lo):
    """The angle levels watched inside a step: 0 the barrier, 1 starboard capsize, 2 port capsize.

    Returns ``(active, level, sign)``; the allowed side is ``sign (phi - level) >= 0``.
    """
    if which == 0:
        return has_bar, phib, 1.0
    if which == 1:
        return np.isfinite(cap_hi), cap_hi, -1.0
    return np.isfinite(cap_lo), cap_lo, 1.0


@njit(**_INNER)
def find_event(c, z0, z1, watch_reversal, vsign, has_bar, phib, cap_hi, cap_lo, br0, transformed):
    """The earliest event of a step: ``(theta, action, comp, level)``; action NONE if there is none.

    ``c`` is the step's interpolant, ``(z0, z1)`` its exact end state, ``vsign`` the sign of the
    velocity component on the step's branch. ``transformed``: the components are Ivanov's ``(S, V)``
    on the branch ``br0 = sgn S`` (angle levels are mapped by ``S = br0 (phi - phi_b)``).
    ``level`` is in the integrated component's own coordinate.
    """
    th_ev = 2.0
    action = NONE
    comp = 0
    level = 0.0
    if watch_reversal:
        prev = 0.0
        for th_s in (0.25, 0.5, 0.75, 1.0):
            g = vsign * z1 if th_s == 1.0 else vsign * value(c, VELOCITY, th_s)
            if g < 0.0:
                th_ev = root(c, VELOCITY, 0.0, vsign, prev, th_s)
                action = REST
                comp = 1
                break
            prev = th_s
    th_end = min(th_ev, 1.0)
    for which in range(3):
        active, lev, sg = angle_level(which, has_bar, phib, cap_hi, cap_lo)
        if not active:
            continue
        if transformed:
            sg, lev = sg * br0, br0 * (lev - phib)
        g_end = sg * above(c, ANGLE, th_end, lev) if th_end < 1.0 else sg * (z0 - lev)
        if g_end < 0.0:
            th = root(c, ANGLE, lev, sg, 0.0, th_end)
            if th < th_ev:
                th_ev = th
                th_end = th
                action = IMPACT if which == 0 else CAPSIZE
                comp = 0
                level = lev
    return th_ev, action, comp, level


@njit(**_INNER)
def _trial(form, t, y0, y1, dt, br0, br1, sys, kk, phib, k2, scheme):
    """One step of the integrator's ``scheme`` over ``dt`` (stages into ``k2``): the end state and the angle's
    increment in full precision."""
    if scheme == 0:
        z0, z1, e0, e1 = step(form, t, y0, y1, dt, br0, br1, sys, kk, phib, k2)
        return z0, z1, increment(k2, dt)
    z0, z1, e0, e1, g0, g1 = step8(form, t, y0, y1, dt, br0, br1, sys, kk, phib, k2)
    return z0, z1, increment8(k2, dt)


@njit(**_INNER)
def refine(form, t, y0, y1, h, theta, comp, level, br0, br1, sys, kk, phib, k, k2, scheme=0):
    """Newton refinement of an event time with full steps of the integrator from ``(t, y)``.

    ``k[0]`` holds ``f(t, y)``. Each iteration takes one step of size ``theta h`` of the integrator's
    ``scheme`` (more accurate than its dense output) and corrects ``theta`` by the component's own
    derivative. Returns ``(theta, z0, z1, steps)``: the refined fraction of the step, the state there and
    the number of steps taken.
    """
    k2[0, 0] = k[0, 0]
    k2[0, 1] = k[0, 1]
    th = theta
    last = 6 if scheme == 0 else STAGES8  # the row of f at the end of a step
    z0, z1, d0 = _trial(form, t, y0, y1, th * h, br0, br1, sys, kk, phib, k2, scheme)
    n = 1
    for _ in range(4):
        g = ((y0 - level) + d0) if comp == 0 else z1 - level  # the angle's excursion in full precision
        th, more = newton(g, k2[last, comp], h, th, t)
        if not more:
            break
        z0, z1, d0 = _trial(form, t, y0, y1, th * h, br0, br1, sys, kk, phib, k2, scheme)
        n += 1
    z0, z1, d0 = _trial(form, t, y0, y1, th * h, br0, br1, sys, kk, phib, k2, scheme)
    return th, z0, z1, n + 1
