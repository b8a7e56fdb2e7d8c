"""Dormand-Prince 5(4) and 8(5,3) steps, error norms, dense outputs and the initial step, for the 2-state roll system.

The stages live in a caller-owned array ``k`` of shape (7, 2) so a run allocates nothing per step.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from .. import status as st
from . import tableau8 as T8
from .physics import rhs
from .tableau import (
    A21, A31, A32, A41, A42, A43, A51, A52, A53, A54, A61, A62, A63, A64, A65,
    B1, B3, B4, B5, B6, C2, C3, C4, C5, E1, E3, E4, E5, E6, E7, P,
)

_JIT = dict(cache=True, nogil=True)
_INNER = dict(_JIT, no_cpython_wrapper=True, no_cfunc_wrapper=True)


# --- step-size control, the same for every adaptive integrator of the package (the 1-dof engine, the coupled one);
# inlined into the step loops at numba's IR level, so the loops are the code they were when written out in them


@njit(inline="always", **_INNER)
def shrink(err, hstep, expo, t):
    """A rejected step (``err > 1``): ``(code, h_new)`` with code 0 (retry with ``h_new``) or ``STEP_UNDERFLOW``
    when the step has fallen to round-off of ``t``."""
    h_new = hstep * max(0.2, 0.9 * err ** -expo)
    return (st.STEP_UNDERFLOW if h_new < 2e-15 * max(abs(t), 1.0) else 0), h_new


@njit(inline="always", **_INNER)
def quarter(hstep, t):
    """A step whose result is not finite: ``(code, h_new)``, a quarter of the step, or ``NONFINITE`` when that
    falls to round-off of ``t`` (the motion diverged)."""
    h_new = 0.25 * hstep
    return (st.NONFINITE if h_new < 1e-14 * max(abs(t), 1.0) else 0), h_new


@njit(inline="always", **_INNER)
def grow(err, expo, rejected):
    """The factor of the next step after an accepted one: at most 10, at most 1 right after a rejection."""
    factor = 10.0 if err == 0.0 else min(10.0, 0.9 * err ** -expo)
    return min(factor, 1.0) if rejected else factor


@njit(inline="always", **_INNER)
def newton(g, dg, h, th, t):
    """One Newton correction of an event's step fraction ``th`` from the component's excursion ``g`` and its rate
    ``dg``: ``(th, more)``; ``more`` False where the correction is done (converged to round-off of ``t``) or not to
    be trusted (no rate, far from the dense output's root, before the step)."""
    if dg == 0.0 or not np.isfinite(dg):
        return th, False
    dth = -g / (dg * h)
    if abs(dth) > 0.05:  # Newton far from the dense root: keep the dense estimate
        return th, False
    new = th + dth
    if new <= 0.0:
        return th, False
    if abs(dth * h) <= 4e-16 * (abs(t) + abs(h)):
        return new, False
    return new, True


@njit(**_INNER)
def step(form, t, y0, y1, h, br0, br1, sys, kk, phib, k):
    """One step of size ``h`` from ``(t, y)``; ``k[0]`` must hold ``f(t, y)`` on entry.

    Returns the 5th-order solution ``(z0, z1)`` and the error estimate ``(e0, e1)``;
    ``k`` holds all seven stages afterwards (``k[6]`` is ``f`` at the new point).
    """
    k[1, 0], k[1, 1] = rhs(form, t + C2 * h, y0 + h * A21 * k[0, 0], y1 + h * A21 * k[0, 1], br0, br1, sys, kk, phib)
    k[2, 0], k[2, 1] = rhs(
        form, t + C3 * h,
        y0 + h * (A31 * k[0, 0] + A32 * k[1, 0]),
        y1 + h * (A31 * k[0, 1] + A32 * k[1, 1]), br0, br1, sys, kk, phib)
    k[3, 0], k[3, 1] = rhs(
        form, t + C4 * h,
        y0 + h * (A41 * k[0, 0] + A42 * k[1, 0] + A43 * k[2, 0]),
        y1 + h * (A41 * k[0, 1] + A42 * k[1, 1] + A43 * k[2, 1]), br0, br1, sys, kk, phib)
    k[4, 0], k[4, 1] = rhs(
        form, t + C5 * h,
        y0 + h * (A51 * k[0, 0] + A52 * k[1, 0] + A53 * k[2, 0] + A54 * k[3, 0]),
        y1 + h * (A51 * k[0, 1] + A52 * k[1, 1] + A53 * k[2, 1] + A54 * k[3, 1]), br0, br1, sys, kk, phib)
    k[5, 0], k[5, 1] = rhs(
        form, t + h,
        y0 + h * (A61 * k[0, 0] + A62 * k[1, 0] + A63 * k[2, 0] + A64 * k[3, 0] + A65 * k[4, 0]),
        y1 + h * (A61 * k[0, 1] + A62 * k[1, 1] + A63 * k[2, 1] + A64 * k[3, 1] + A65 * k[4, 1]),
        br0, br1, sys, kk, phib)
    z0 = y0 + h * (B1 * k[0, 0] + B3 * k[2, 0] + B4 * k[3, 0] + B5 * k[4, 0] + B6 * k[5, 0])
    z1 = y1 + h * (B1 * k[0, 1] + B3 * k[2, 1] + B4 * k[3, 1] + B5 * k[4, 1] + B6 * k[5, 1])
    k[6, 0], k[6, 1] = rhs(form, t + h, z0, z1, br0, br1, sys, kk, phib)
    e0 = h * (E1 * k[0, 0] + E3 * k[2, 0] + E4 * k[3, 0] + E5 * k[4, 0] + E6 * k[5, 0] + E7 * k[6, 0])
    e1 = h * (E1 * k[0, 1] + E3 * k[2, 1] + E4 * k[3, 1] + E5 * k[4, 1] + E6 * k[5, 1] + E7 * k[6, 1])
    return z0, z1, e0, e1


@njit(**_INNER)
def increment(k, h):
    """The first component's increment ``z0 - y0`` of the last :func:`step`, as that step formed it."""
    return h * (B1 * k[0, 0] + B3 * k[2, 0] + B4 * k[3, 0] + B5 * k[4, 0] + B6 * k[5, 0])


@njit(**_INNER)
def error_norm(y0, y1, z0, z1, e0, e1, rtol, atol):
    """RMS norm of the error estimate scaled by ``atol + rtol max(|y|, |z|)``."""
    s0 = atol + rtol * max(abs(y0), abs(z0))
    s1 = atol + rtol * max(abs(y1), abs(z1))
    return np.sqrt(0.5 * ((e0 / s0) ** 2 + (e1 / s1) ** 2))


@njit(**_INNER)
def dense(k, h, y0, y1, theta):
    """State at ``t + theta h`` (0 <= theta <= 1) from the stages of the last step (4th order)."""
    d0 = 0.0
    d1 = 0.0
    for i in range(7):
        w = theta * (P[i, 0] + theta * (P[i, 1] + theta * (P[i, 2] + theta * P[i, 3])))
        d0 += w * k[i, 0]
        d1 += w * k[i, 1]
    return y0 + h * d0, y1 + h * d1


@njit(**_INNER)
def initial_step(form, t, y0, y1, f0, f1, br0, br1, sys, kk, phib, rtol, atol, hmax, expo=0.2):
    """A first step size in the manner of Hairer, Norsett & Wanner (1993), section II.4; ``expo`` is
    1 / (order of the error estimate + 1): 0.2 for Dormand-Prince 5(4), 0.125 for 8(5,3)."""
    s0 = atol + rtol * abs(y0)
    s1 = atol + rtol * abs(y1)
    d0 = np.sqrt(0.5 * ((y0 / s0) ** 2 + (y1 / s1) ** 2))
    d1 = np.sqrt(0.5 * ((f0 / s0) ** 2 + (f1 / s1) ** 2))
    if d0 < 1e-5 or d1 < 1e-5:
        h0 = 1e-6
    else:
        h0 = 0.01 * d0 / d1
    h0 = min(h0, hmax)
    g0, g1 = rhs(form, t + h0, y0 + h0 * f0, y1 + h0 * f1, br0, br1, sys, kk, phib)
    d2 = np.sqrt(0.5 * (((g0 - f0) / s0) ** 2 + ((g1 - f1) / s1) ** 2)) / h0
    if d1 <= 1e-15 and d2 <= 1e-15:
        h1 = max(1e-6, h0 * 1e-3)
    else:
        h1 = (0.01 / max(d1, d2)) ** expo
    return min(100.0 * h0, h1, hmax)


# --- Dormand & Prince 8(5,3) (DOP853, Hairer, Norsett & Wanner 1993, II.10): for tight tolerances


@njit(**_INNER)
def step8(form, t, y0, y1, h, br0, br1, sys, kk, phib, k):
    """One DOP853 step of size ``h`` from ``(t, y)``; ``k`` (16, 2) holds ``f(t, y)`` in row 0 on entry.

    Returns the 8th-order solution ``(z0, z1)`` and the error estimates of orders 5 and 3,
    ``(e0, e1, g0, g1)`` (divided by ``h``); rows 0-12 of ``k`` hold the stages afterwards (row 12 is
    ``f`` at the new point).
    """
    for s in range(1, T8.STAGES):
        a0 = 0.0
        a1 = 0.0
        for j in range(s):
            a0 += T8.A[s, j] * k[j, 0]
            a1 += T8.A[s, j] * k[j, 1]
        k[s, 0], k[s, 1] = rhs(form, t + T8.C[s] * h, y0 + h * a0, y1 + h * a1, br0, br1, sys, kk, phib)
    b0 = 0.0
    b1 = 0.0
    for j in range(T8.STAGES):
        b0 += T8.B[j] * k[j, 0]
        b1 += T8.B[j] * k[j, 1]
    z0 = y0 + h * b0
    z1 = y1 + h * b1
    k[T8.STAGES, 0], k[T8.STAGES, 1] = rhs(form, t + h, z0, z1, br0, br1, sys, kk, phib)
    e0 = e1 = g0 = g1 = 0.0
    for j in range(T8.STAGES + 1):
        e0 += T8.E5[j] * k[j, 0]
        e1 += T8.E5[j] * k[j, 1]
        g0 += T8.E3[j] * k[j, 0]
        g1 += T8.E3[j] * k[j, 1]
    return z0, z1, e0, e1, g0, g1


@njit(**_INNER)
def increment8(k, h):
    """The first component's increment ``z0 - y0`` of the last :func:`step8`, as that step formed it."""
    b0 = 0.0
    for j in range(T8.STAGES):
        b0 += T8.B[j] * k[j, 0]
    return h * b0


@njit(**_INNER)
def error_norm8(y0, y1, z0, z1, e0, e1, g0, g1, h, rtol, atol):
    """DOP853's error norm: ``|h| E5^2 / sqrt(E5^2 + 0.01 E3^2)`` of the RMS norms of the two estimates
    scaled by ``atol + rtol max(|y|, |z|)`` (the 5th-order estimate, corrected by the 3rd-order one)."""
    s0 = atol + rtol * max(abs(y0), abs(z0))
    s1 = atol + rtol * max(abs(y1), abs(z1))
    n5 = (e0 / s0) ** 2 + (e1 / s1) ** 2
    n3 = (g0 / s0) ** 2 + (g1 / s1) ** 2
    if n5 == 0.0 and n3 == 0.0:
        return 0.0
    return abs(h) * n5 / np.sqrt(2.0 * (n5 + 0.01 * n3))


@njit(**_INNER)
def dense8_coefficients(form, t, y0, y1, z0, z1, h, br0, br1, sys, kk, phib, k, c, ws):
    """The three extra stages of DOP853's dense output (rows 13-15 of ``k``) and its interpolant as a
    polynomial in theta of degree 7, into ``c`` (2, 8).

    The continuous extension is ``y + x (F0 + (1 - x) (F1 + x (F2 + (1 - x) (F3 + x (F4 + (1 - x) (F5 +
    x F6))))))`` with ``F0 = z - y``, ``F1 = h f0 - F0``, ``F2 = 2 F0 - h (f1 + f0)``, ``F3.. = h D k``;
    ``ws`` (2, 8) is scratch.
    """
    for s in range(T8.STAGES + 1, T8.EXTENDED):
        a0 = 0.0
        a1 = 0.0
        for j in range(s):
            a0 += T8.A[s, j] * k[j, 0]
            a1 += T8.A[s, j] * k[j, 1]
        k[s, 0], k[s, 1] = rhs(form, t + T8.C[s] * h, y0 + h * a0, y1 + h * a1, br0, br1, sys, kk, phib)
    for comp in range(2):
        y = y0 if comp == 0 else y1
        z = z0 if comp == 0 else z1
        f0 = k[0, comp]
        f1 = k[T8.STAGES, comp]
        F = ws[0]
        F[0] = z - y
        F[1] = h * f0 - F[0]
        F[2] = 2.0 * F[0] - h * (f1 + f0)
        for i in range(4):
            d = 0.0
            for j in range(T8.EXTENDED):
                d += T8.D[i, j] * k[j, comp]
            F[3 + i] = h * d
        # expand the nested form into powers of x: P <- F[i] + (x or 1 - x) P, innermost first
        q = ws[1]
        for m in range(8):  # an element loop: a slice assignment compiles numba's broadcasting (cold start)
            q[m] = 0.0
        q[0] = F[6]
        for i in range(5, -1, -1):
            if i % 2 == 1:  # multiply by x
                for m in range(7, 0, -1):
                    q[m] = q[m - 1]
                q[0] = 0.0
            else:  # multiply by (1 - x)
                for m in range(7, 0, -1):
                    q[m] = q[m] - q[m - 1]
            q[0] += F[i]
        # the outermost factor x, and y itself
        c[comp, 0] = y
        for m in range(1, 8):
            c[comp, m] = q[m - 1]
