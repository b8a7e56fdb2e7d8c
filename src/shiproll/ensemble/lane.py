"""One lane of the lockstep ensemble: the shared physics in ``xi``-given form and the fix-up pass.

The lockstep kernel (:mod:`shiproll.ensemble.kernel`) steps many lanes with the same time step and
evaluates the excitation once per stage for all of them, so its physics takes ``xi`` as a number.
:func:`accel_xi` is :func:`shiproll.engine.physics.acceleration` with the excitation value handed in
(the same expression, term for term; a test checks they agree bit for bit), and it calls the engine's
``restoring`` and ``restitution`` themselves.

A lane whose step crosses a switching surface (a velocity reversal where a term changes with
``sgn(phi')``, the barrier, a capsize angle), or whose stick ends inside the step, is handed to
:func:`fixup`: it locates the event on the cubic Hermite interpolant of the trial step, takes a
single-lane RK4 step to it (one Newton correction for angle levels), applies the engine's switching
rules (impact law, Filippov stick band, chattering summed in closed form, capsize) and integrates the
rest of the step, so the lane arrives at the common time with the others. A velocity reversal takes
its state from the interpolant itself (4th order, the order of the scheme's global error); the end of
a stick is located by the engine's own ``release_time`` and the angle levels watched are the engine's
``angle_level``.

The per-lane state is a float array ``S`` of shape (NS, lanes), one row per quantity below.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ..engine.physics import B3, C1, HASBAR, MF, PHIB, QA, excitation, restitution, restoring
from ..engine.events import angle_level, release_time
from .interp import hermite, hermite_root

_JIT = dict(cache=True, nogil=True)

(PHI, V, A, S_, QS, MS, FL, ST, HOLD, ATB, GST, TZ0, TZ1, TA1, FLAG, PIMP, PSTK, PCHAT, TOFF, NIMP,
 TCAP) = range(21)
NS = 21

OK, CAPSIZED, NONFINITE, BUDGET = 0, 1, -1, -2
_NONE, _REST, _IMPACT, _CAPSIZE = 0, 1, 2, 3


@njit(**_JIT)
def accel_xi(xi, phi, v, s, p):
    """Roll acceleration on branch ``s`` with the excitation value ``xi`` given [1/s^2]."""
    return xi - restoring(phi, p) - (p[C1] * v + p[QA] * s * v * v + p[B3] * v * v * v + p[MF] * s)


@njit(**_JIT)
def rk4_xi(y0, y1, k1, h, xm, xe, s, p):
    """Classical RK4 step of one lane; ``k1`` = acceleration at the start, ``xm``/``xe`` = xi at the
    midpoint and the end. Returns ``(phi, phi', acceleration at the end)``."""
    hh = 0.5 * h
    x2 = y0 + hh * y1
    v2 = y1 + hh * k1
    k2 = accel_xi(xm, x2, v2, s, p)
    x3 = y0 + hh * v2
    v3 = y1 + hh * k2
    k3 = accel_xi(xm, x3, v3, s, p)
    x4 = y0 + h * v3
    v4 = y1 + h * k3
    k4 = accel_xi(xe, x4, v4, s, p)
    h6 = h / 6.0
    z0 = y0 + h6 * (y1 + 2.0 * v2 + 2.0 * v3 + v4)
    z1 = y1 + h6 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
    return z0, z1, accel_xi(xe, z0, z1, s, p)


@njit(**_JIT)
def set_branch(j, S, s, p):
    S[S_, j] = s
    S[QS, j] = p[QA] * s
    S[MS, j] = p[MF] * s


@njit(**_JIT)
def rest(j, S, t, xt, p):
    """The engine's rule at ``phi' = 0``: leave on the side the free force points to, else stick."""
    phi = S[PHI, j]
    g = restoring(phi, p)
    f = xt - g
    mf = p[MF]
    S[V, j] = 0.0
    if f > mf:
        d = 1.0
    elif f < -mf and S[ATB, j] == 0.0:
        d = -1.0
    else:
        d = 0.0
    if d == 0.0:
        S[ST, j] = 1.0
        S[FL, j] = 0.0
        S[GST, j] = g
        return
    S[ATB, j] = 0.0
    S[ST, j] = 0.0
    S[FL, j] = 1.0
    set_branch(j, S, d, p)
    S[A, j] = accel_xi(xt, phi, 0.0, d, p)


@njit(**_JIT)
def _find_event(y0, y1, a0, z0, z1, a1, hs, s, nv, has_bar, phib, cap_hi, cap_lo):
    """Earliest event of a substep on its Hermite interpolant: ``(theta, kind, level)``."""
    th_ev = 2.0
    kind = _NONE
    m0 = hs * a0
    m1 = hs * a1
    if nv:  # the engine's test: sign of phi' at 1/4, 1/2, 3/4 and the end of the step
        prev = 0.0
        for th_s in (0.25, 0.5, 0.75, 1.0):
            g = s * z1 if th_s == 1.0 else s * hermite(y1, m0, z1, m1, th_s)
            if g < 0.0:
                th_ev = hermite_root(y1, m0, z1, m1, 0.0, s, prev, th_s)
                kind = _REST
                break
            prev = th_s
    th_end = min(th_ev, 1.0)
    level = 0.0
    for which in range(3):
        active, lev, sg = angle_level(which, has_bar, phib, cap_hi, cap_lo)
        if not active:
            continue
        g_end = sg * ((hermite(y0, hs * y1, z0, hs * z1, th_end) if th_end < 1.0 else z0) - lev)
        if g_end < 0.0:
            th = hermite_root(y0, hs * y1, z0, hs * z1, lev, sg, 0.0, th_end)
            if th < th_ev:
                th_ev = th
                th_end = th
                kind = _IMPACT if which == 0 else _CAPSIZE
                level = lev
    return th_ev, kind, level


@njit(**_JIT)
def _impact(j, S, t, xt, p, chatter_h):
    phib = p[PHIB]
    vminus = S[V, j]
    e = restitution(-vminus, np.int64(S[NIMP, j]), p)
    vplus = -e * vminus
    S[NIMP, j] += 1.0
    S[PIMP, j] += 1.0
    S[PHI, j] = phib
    accel = xt - restoring(phib, p) - p[MF]
    chatter = e < 1.0 and accel < 0.0 and vplus * vplus < -2.0 * accel * chatter_h
    if vplus <= 0.0 or chatter:
        S[V, j] = 0.0
        S[ATB, j] = 1.0
        if chatter:  # the rest of the geometric sequence of impacts, summed in closed form (SPEC 5)
            S[HOLD, j] = 2.0 * vplus / ((1.0 - e) * (-accel))
            S[PCHAT, j] += 1.0
            S[ST, j] = 1.0
            S[FL, j] = 0.0
        else:
            rest(j, S, t, xt, p)
        return
    S[V, j] = vplus
    S[FL, j] = 1.0
    S[ST, j] = 0.0
    set_branch(j, S, 1.0, p)
    S[A, j] = accel_xi(xt, phib, vplus, 1.0, p)


@njit(**_JIT)
def _stuck(j, S, t, te, xe, p):
    """A stuck lane over ``[t, te]``: returns the time it leaves the stick (``te`` if it does not)."""
    hold = S[HOLD, j]
    if hold > 0.0:
        if hold >= te - t:
            S[HOLD, j] = hold - (te - t)
            S[PSTK, j] += te - t
            return te
        S[HOLD, j] = 0.0
        S[PSTK, j] += hold
        t = t + hold
        rest(j, S, t, excitation(t, p), p)
        if S[FL, j] != 0.0:
            return t
    mf = p[MF]
    phi = S[PHI, j]
    f = xe - S[GST, j]
    up = f - mf > 0.0
    down = (-f - mf > 0.0) and S[ATB, j] == 0.0
    if not (up or down):
        S[PSTK, j] += te - t
        return te
    tu = release_time(p, phi, mf, 1.0, t, te) if up else te
    td = release_time(p, phi, mf, -1.0, t, te) if down else te
    d = 1.0 if up and (not down or tu <= td) else -1.0
    t_rel = tu if d > 0.0 else td
    S[PSTK, j] += t_rel - t
    S[ST, j] = 0.0
    S[FL, j] = 1.0
    S[ATB, j] = 0.0
    set_branch(j, S, d, p)
    S[A, j] = accel_xi(excitation(t_rel, p), phi, 0.0, d, p)
    return t_rel


@njit(**_JIT)
def fixup(j, S, t, te, xe, p, cap_hi, cap_lo, chatter_h, nv, max_events):
    """Advance lane ``j`` from ``t`` to ``te`` through its events; the trial step is in TZ0/TZ1/TA1.

    Returns OK, CAPSIZED (time in ``S[TCAP, j]``), NONFINITE or BUDGET.
    """
    has_bar = p[HASBAR] != 0.0
    phib = p[PHIB]
    trial = S[FL, j] != 0.0
    for _ in range(max_events):
        if S[ST, j] != 0.0:
            t = _stuck(j, S, t, te, xe, p)
            if t >= te:
                return OK
            trial = False
            continue
        y0 = S[PHI, j]
        y1 = S[V, j]
        a0 = S[A, j]
        s = S[S_, j]
        hs = te - t
        if hs <= 0.0:
            return OK
        if trial:
            z0, z1, a1 = S[TZ0, j], S[TZ1, j], S[TA1, j]
            trial = False
        else:
            z0, z1, a1 = rk4_xi(y0, y1, a0, hs, excitation(t + 0.5 * hs, p), xe, s, p)
        if not (np.isfinite(z0) and np.isfinite(z1)):
            S[FL, j] = 0.0
            return NONFINITE
        th, kind, level = _find_event(y0, y1, a0, z0, z1, a1, hs, s, nv, has_bar, phib, cap_hi, cap_lo)
        if kind == _NONE:
            S[PHI, j] = z0
            S[V, j] = z1
            S[A, j] = a1
            return OK
        he = th * hs
        xev = excitation(t + he, p)
        if kind == _REST:
            # velocity reversal: the state from the step's Hermite interpolant (4th order, like the
            # scheme's global error), then the engine's rule at phi' = 0
            t = t + he
            S[PHI, j] = hermite(y0, hs * y1, z0, hs * z1, th)
            rest(j, S, t, xev, p)
            continue
        w0, w1, aw = rk4_xi(y0, y1, a0, he, excitation(t + 0.5 * he, p), xev, s, p)
        if w1 != 0.0:  # one Newton correction of the crossing time
            dth = -(w0 - level) / (w1 * hs)
            if abs(dth) < 0.05 and 0.0 < th + dth <= 1.0:
                th = th + dth
                he = th * hs
                xev = excitation(t + he, p)
                w0, w1, aw = rk4_xi(y0, y1, a0, he, excitation(t + 0.5 * he, p), xev, s, p)
        t = t + he
        S[PHI, j] = w0
        S[V, j] = w1
        if kind == _CAPSIZE:
            S[FL, j] = 0.0
            S[TCAP, j] = t
            return CAPSIZED
        S[V, j] = w1 if w1 < 0.0 else 0.0
        _impact(j, S, t, xev, p, chatter_h)
    S[FL, j] = 0.0
    S[ST, j] = 0.0
    return BUDGET
