"""The lockstep ensemble kernel: lanes of trajectories stepped together by fixed-step RK4.

Layout for SIMD: a block holds ``LANES`` trajectories of one system; every step the excitation is
evaluated once (midpoint and end) for the whole block (for a periodic excitation, once per chunk for
the steps of one period), then one branch-free loop over the lanes takes
the RK4 step of each, commits it where nothing happened and flags the lanes that crossed a switching
surface; the flagged lanes go through :func:`shiproll.ensemble.lane.fixup`. For a polynomial restoring
law (up to degree 7) the lane loop evaluates it by the same Horner sequence as
:func:`shiproll.engine.physics.restoring`, inline, so the loop vectorises; other laws call the engine's
``restoring`` per lane.

A restoring modulation (parametric excitation, ``NMOD > 0``) is a polynomial in ``phi`` whose coefficients
depend on time only: they are formed once per stage time for the whole block by the engine's
:func:`~shiproll.engine.physics.mod_coefficients` (tabulated over the period for a periodic system) and
summed per lane in the Horner order of :func:`~shiproll.engine.physics.modulation`, so a lane computes
the engine's bits. Such systems run separately compiled variants of the lane loop (polynomial restoring
inline up to degree 9), so the loop of an unmodulated system is the one it was.

A block may also hold systems that differ in their excitation only (sea realisations, one trajectory
each; :func:`shiproll.ensemble.systems.chunks` groups them): each lane then evaluates its own
excitation at the midpoint and the end of the step, and its events use its own system, so a trajectory
computes the same bits as in a block of its own.

For a periodic excitation the step times are taken modulo the period, so every trajectory sees the
same sequence of excitation values whenever it starts: a lane that finishes (capsize, a known
attractor, a detected period) is refilled with the next trajectory of its chunk at the next period
boundary, and the result of a trajectory never depends on the block, chunk or tile it ran in.
Chunks run in parallel (``prange``) with dynamic scheduling.
"""

from __future__ import annotations

import numpy as np
from numba import njit, prange

from .. import status as st
from ..engine.contact import IMPACT, REST, rest_direction, start_action
from ..engine.physics import (B3, C1, HASBAR, MF, NMOD, NPOLY, OMOD, OPOLY, PHIB, QA, RKIND, excitation,
                               mod_coefficients, restoring)
from . import lane as ln
from . import recurrence as rc
from .recurrence import period_end

_JIT = dict(cache=True, nogil=True)
# multiply-adds may be fused, as in engine.physics: the lane loop computes the engine's physics to the bit
# (tested), and fused it runs about 20 % faster here
_FAST = dict(cache=True, nogil=True, fastmath={"contract"})
LANES = 64
# columns of the per-system table
T0, DT, NSUB, CAPHI, CAPLO, VSCALE, PERIODIC_SYS, NSYSCOL = 0, 1, 2, 3, 4, 5, 6, 7


@njit(inline="always")
def _g(x, poly, c0, c1, c2, c3, c4, c5, c6, c7, p):
    if poly:
        return ((((((c7 * x + c6) * x + c5) * x + c4) * x + c3) * x + c2) * x + c1) * x + c0
    return restoring(x, p)


@njit(inline="always")
def _accel_lane(xi, x, v, poly, c0, c1, c2, c3, c4, c5, c6, c7, p, cl, q, b3, m):
    # damping and friction cl v + q v^2 + b3 v^3 + m, in Horner form (fewer operations in the lane loop)
    return xi - _g(x, poly, c0, c1, c2, c3, c4, c5, c6, c7, p) - (((b3 * v + q) * v + cl) * v + m)


@njit(inline="always")
def _g10(x, poly, c0, c1, c2, c3, c4, c5, c6, c7, c8, c9, p):
    if poly:
        return ((((((((c9 * x + c8) * x + c7) * x + c6) * x + c5) * x + c4) * x + c3) * x + c2) * x + c1) * x + c0
    return restoring(x, p)


@njit(inline="always")
def _horner(x, mc, nm):
    """``sum_j mc[j] x^j`` in the order of engine.physics.modulation (0.0 for ``nm = 0``)."""
    acc = 0.0
    for j in range(nm - 1, -1, -1):
        acc = acc * x + mc[j]
    return acc


@njit(inline="always")
def _accel(mod, xi, mc, nm, x, v, poly, c0, c1, c2, c3, c4, c5, c6, c7, c8, c9, p, cl, q, b3, m):
    """The lane acceleration; with ``mod`` the restoring modulation of coefficients ``mc`` is added, in
    the order of engine.physics.acceleration."""
    if mod:
        return (xi - _g10(x, poly, c0, c1, c2, c3, c4, c5, c6, c7, c8, c9, p) - _horner(x, mc, nm)
                - (((b3 * v + q) * v + cl) * v + m))
    return _accel_lane(xi, x, v, poly, c0, c1, c2, c3, c4, c5, c6, c7, p, cl, q, b3, m)


@njit(inline="always")
def _step_lanes(S, W, poly, mod, c, mm, me, nm, p, h, xm, xe, thr_on, hb, phib, cap_hi, cap_lo):
    """One RK4 step of every lane, branch-free: commits the flying lanes where nothing happened and
    flags those that crossed a switching surface (stuck lanes are looked at by :func:`_stuck_lanes`).

    The stages run as separate loops over the lanes (stage velocities and accelerations kept in the
    scratch rows ``W``): one lane's step is a long chain of dependent operations, and with the stages
    split the processor overlaps many lanes of one stage instead of being held up by that chain.
    With ``mod`` the modulation's coefficients at the midpoint and the end are ``mm`` and ``me``; ``xm`` and
    ``xe`` hold each lane's excitation at the midpoint and the end (one value for a block of one system,
    each lane its own for a block of realisations)."""
    c0, c1, c2, c3, c4, c5, c6, c7 = c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7]
    c8 = c[8] if mod else 0.0
    c9 = c[9] if mod else 0.0
    cl, b3 = p[C1], p[B3]
    hh = 0.5 * h
    h6 = h / 6.0
    rev_on = thr_on > 0.0
    phi, v, a, s, qs, ms, fl = S[ln.PHI], S[ln.V], S[ln.A], S[ln.S_], S[ln.QS], S[ln.MS], S[ln.FL]
    tz0, tz1, ta1, flag = S[ln.TZ0], S[ln.TZ1], S[ln.TA1], S[ln.FLAG]
    v2s, k2s, v3s, k3s, v4s, k4s = W[0], W[1], W[2], W[3], W[4], W[5]
    for j in range(LANES):
        v2 = v[j] + hh * a[j]
        v2s[j] = v2
        k2s[j] = _accel(mod, xm[j], mm, nm, phi[j] + hh * v[j], v2, poly, c0, c1, c2, c3, c4, c5, c6, c7, c8, c9, p,
                        cl, qs[j], b3, ms[j])
    for j in range(LANES):
        v3 = v[j] + hh * k2s[j]
        v3s[j] = v3
        k3s[j] = _accel(mod, xm[j], mm, nm, phi[j] + hh * v2s[j], v3, poly, c0, c1, c2, c3, c4, c5, c6, c7, c8, c9, p,
                        cl, qs[j], b3, ms[j])
    for j in range(LANES):
        v4 = v[j] + h * k3s[j]
        v4s[j] = v4
        k4s[j] = _accel(mod, xe[j], me, nm, phi[j] + h * v3s[j], v4, poly, c0, c1, c2, c3, c4, c5, c6, c7, c8, c9, p,
                        cl, qs[j], b3, ms[j])
    for j in range(LANES):
        y0 = phi[j]
        y1 = v[j]
        k1 = a[j]
        z0 = y0 + h6 * (y1 + 2.0 * v2s[j] + 2.0 * v3s[j] + v4s[j])
        z1 = y1 + h6 * (k1 + 2.0 * k2s[j] + 2.0 * k3s[j] + k4s[j])
        a1 = _accel(mod, xe[j], me, nm, z0, z1, poly, c0, c1, c2, c3, c4, c5, c6, c7, c8, c9, p, cl, qs[j], b3, ms[j])
        # velocity reversal: the engine's test, sign of phi' at 1/4, 1/2, 3/4 and the end of the step
        sj = s[j]
        m0 = h * k1
        m1 = h * a1
        w1 = sj * (0.84375 * y1 + 0.140625 * m0 + 0.15625 * z1 - 0.046875 * m1)
        w2 = sj * (0.5 * (y1 + z1) + 0.125 * (m0 - m1))
        w3 = sj * (0.15625 * y1 + 0.046875 * m0 + 0.84375 * z1 - 0.140625 * m1)
        rev = rev_on & ((sj * z1 < 0.0) | (w1 < 0.0) | (w2 < 0.0) | (w3 < 0.0))
        bad = rev | (hb & (z0 < phib)) | (z0 >= cap_hi) | (z0 <= cap_lo) | (not (abs(z0) + abs(z1) < np.inf))
        fly = fl[j] != 0.0
        ok = fly & (not bad)
        phi[j] = z0 if ok else y0
        v[j] = z1 if ok else y1
        a[j] = a1 if ok else k1
        tz0[j] = z0
        tz1[j] = z1
        ta1[j] = a1
        flag[j] = 1.0 if (fly & bad) else 0.0


@njit(**_FAST)  # the modulation's Horner sum fused as in the engine (nothing else here multiplies)
def _stuck_lanes(S, h, xe, mf, me, nm):
    """Stuck lanes: flag those whose stick ends in the step (or that hold after chattering); ``xe`` is each
    lane's excitation at the end of the step, ``me`` are the coefficients of the restoring modulation there
    (``nm = 0``: none)."""
    stk, hold, atb, gst, flag, pstk = S[ln.ST], S[ln.HOLD], S[ln.ATB], S[ln.GST], S[ln.FLAG], S[ln.PSTK]
    phi = S[ln.PHI]
    for j in range(LANES):
        if stk[j] == 0.0:
            continue
        if hold[j] > 0.0 or rest_direction(xe[j] - gst[j] - _horner(phi[j], me, nm), mf, atb[j] != 0.0) != 0.0:
            flag[j] = 1.0
        else:
            pstk[j] += h


@njit(**_FAST)
def _steps_poly(S, W, c, p, h, xm, xe, thr_on, hb, phib, cap_hi, cap_lo):
    _step_lanes(S, W, True, False, c, c, c, 0, p, h, xm, xe, thr_on, hb, phib, cap_hi, cap_lo)


@njit(**_FAST)
def _steps_generic(S, W, c, p, h, xm, xe, thr_on, hb, phib, cap_hi, cap_lo):
    _step_lanes(S, W, False, False, c, c, c, 0, p, h, xm, xe, thr_on, hb, phib, cap_hi, cap_lo)


@njit(**_FAST)
def _steps_mod_poly(S, W, c, mm, me, nm, p, h, xm, xe, thr_on, hb, phib, cap_hi, cap_lo):
    _step_lanes(S, W, True, True, c, mm, me, nm, p, h, xm, xe, thr_on, hb, phib, cap_hi, cap_lo)


@njit(**_FAST)
def _steps_mod_generic(S, W, c, mm, me, nm, p, h, xm, xe, thr_on, hb, phib, cap_hi, cap_lo):
    _step_lanes(S, W, False, True, c, mm, me, nm, p, h, xm, xe, thr_on, hb, phib, cap_hi, cap_lo)


@njit(**_JIT)
def _count_stuck(S):
    n = 0
    for j in range(LANES):
        if S[ln.ST, j] != 0.0:
            n += 1
    return n


@njit(**_JIT)
def _start_lane(j, S, y, t0, p, cap_hi, cap_lo, chatter_h):
    """Put a trajectory with initial state ``y`` into lane ``j`` at time ``t0``; returns its status."""
    for r in range(ln.NS):
        S[r, j] = 0.0
    phi, v = y[0], y[1]
    S[ln.PHI, j] = phi
    S[ln.V, j] = v
    if not (cap_lo < phi < cap_hi):
        return st.CAPSIZED
    if p[HASBAR] != 0.0 and phi < p[PHIB]:
        return st.OUTSIDE
    xt = excitation(t0, p)
    action, at_barrier = start_action(phi, v, p)
    S[ln.ATB, j] = 1.0 if at_barrier else 0.0
    if action == IMPACT:
        ln._impact(j, S, t0, xt, p, chatter_h)
    elif action == REST:
        ln.rest(j, S, t0, xt, p)
    else:
        s = 1.0 if v > 0.0 else -1.0
        S[ln.FL, j] = 1.0
        ln.set_branch(j, S, s, p)
        S[ln.A, j] = ln.accel_xi(xt, t0, phi, v, s, p)
    return st.RUNNING


@njit(**_JIT)
def _run_chunk(c, P, sysinfo, chunk_sys, chunk_lo, chunk_hi, order, traj_sys, y0, iset, fset, att_off, att_pts,
               att_tol, att_sys, status, nsamp, tstop, match, period, tconv, ring, imp_ring, stk_ring,
               chat_ring):
    sid = chunk_sys[c]
    p = P[sid]
    t0, dt, nsub = sysinfo[sid, T0], sysinfo[sid, DT], np.int64(sysinfo[sid, NSUB])
    cap_hi, cap_lo = sysinfo[sid, CAPHI], sysinfo[sid, CAPLO]
    periodic = sysinfo[sid, PERIODIC_SYS] != 0.0
    T = nsub * dt
    n_periods, max_events = iset[rc.PERIODS], iset[rc.MAX_EVENTS]
    tol2, chatter_h = fset[rc.TOLERANCE] ** 2, fset[rc.CHATTER_HEIGHT]
    hb = p[HASBAR] != 0.0
    phib = p[PHIB]
    thr_on = 1.0 if (hb or p[MF] != 0.0 or p[QA] != 0.0) else 0.0
    mod = p[NMOD] != 0.0
    nm = int(p[int(p[OMOD]) + 1]) if mod else 0
    coef = np.zeros(10)
    poly = p[RKIND] == 0.0 and p[NPOLY] <= (10 if mod else 8)
    if poly:
        for k in range(int(p[NPOLY])):
            coef[k] = p[int(p[OPOLY]) + k]
    # a periodic excitation repeats every period: its values at the step ends and midpoints, once
    xe_tab = np.empty(nsub)
    xm_tab = np.empty(nsub)
    if periodic:
        for n in range(nsub):
            xm_tab[n] = excitation(t0 + n * dt + 0.5 * dt, p)
            xe_tab[n] = excitation(t0 + (n + 1) * dt, p)
    # the modulation's coefficients at the midpoints and ends of the steps (tabulated for a periodic system)
    mm = np.zeros(max(nm, 1))
    me = np.zeros(max(nm, 1))
    mm_tab = np.zeros((nsub if (mod and periodic) else 0, max(nm, 1)))
    me_tab = np.zeros((nsub if (mod and periodic) else 0, max(nm, 1)))
    if mod and periodic:
        for n in range(nsub):
            mod_coefficients(t0 + n * dt + 0.5 * dt, p, mm_tab[n])
            mod_coefficients(t0 + (n + 1) * dt, p, me_tab[n])
    S = np.zeros((ln.NS, LANES))
    W = np.empty((6, LANES))  # scratch rows of the lane loop's stages
    C = np.empty((2, 5))  # scratch for the interpolant of a lane's step in fixup
    traj = np.full(LANES, -1, np.int64)
    # a block of realisations: lanes of systems that differ in their excitation only (see systems.chunks)
    multi = False
    for q in range(chunk_lo[c], chunk_hi[c]):
        if traj_sys[order[q]] != sid:
            multi = True
    lsys = np.full(LANES, sid, np.int64)  # the system of each lane
    XM = np.empty(LANES)  # each lane's excitation at the midpoint and the end of the step
    XE = np.empty(LANES)
    kk = np.zeros(LANES, np.int64)
    streak = np.zeros((LANES, max(iset[rc.QMAX], 1)), np.int64)
    cand = np.zeros((LANES, 3))
    nxt = chunk_lo[c]
    hi = chunk_hi[c]
    kp = 0
    while True:
        # ---- fill idle lanes at the period boundary (time t0 modulo the period)
        n_act = 0
        for j in range(LANES):
            while traj[j] < 0 and nxt < hi and (periodic or kp == 0):
                i = order[nxt]
                nxt += 1
                lsys[j] = traj_sys[i]
                kk[j] = 0
                streak[j, :] = 0
                cand[j, 0] = -1.0
                cand[j, 1] = 0.0
                r = _start_lane(j, S, y0[i], t0 if periodic else t0 + kp * T, P[lsys[j]], cap_hi, cap_lo, chatter_h)
                ring[i, 0, 0] = y0[i, 0]
                ring[i, 0, 1] = y0[i, 1]
                if r != st.RUNNING:
                    status[i] = r
                    tstop[i] = 0.0
                    S[ln.FL, j] = 0.0
                    S[ln.ST, j] = 0.0
                    continue
                traj[j] = i
            if traj[j] >= 0:
                n_act += 1
        if n_act == 0:
            return
        n_stuck = _count_stuck(S)
        # ---- one forcing period in lockstep
        for n in range(nsub):
            base = n if periodic else kp * nsub + n
            t = t0 + base * dt
            te = t0 + (base + 1) * dt
            if multi:
                for j in range(LANES):
                    if traj[j] >= 0:
                        XM[j] = excitation(t + 0.5 * dt, P[lsys[j]])
                        XE[j] = excitation(te, P[lsys[j]])
                    else:
                        XM[j] = 0.0
                        XE[j] = 0.0
            else:
                if periodic:
                    xm = xm_tab[n]
                    xe = xe_tab[n]
                else:
                    xm = excitation(t + 0.5 * dt, p)
                    xe = excitation(te, p)
                for j in range(LANES):
                    XM[j] = xm
                    XE[j] = xe
            mmv = mm
            mev = me
            if mod:
                if periodic:
                    mmv = mm_tab[n]
                    mev = me_tab[n]
                else:
                    mod_coefficients(t + 0.5 * dt, p, mm)
                    mod_coefficients(te, p, me)
                if poly:
                    _steps_mod_poly(S, W, coef, mmv, mev, nm, p, dt, XM, XE, thr_on, hb, phib, cap_hi, cap_lo)
                else:
                    _steps_mod_generic(S, W, coef, mmv, mev, nm, p, dt, XM, XE, thr_on, hb, phib, cap_hi, cap_lo)
            elif poly:
                _steps_poly(S, W, coef, p, dt, XM, XE, thr_on, hb, phib, cap_hi, cap_lo)
            else:
                _steps_generic(S, W, coef, p, dt, XM, XE, thr_on, hb, phib, cap_hi, cap_lo)
            if n_stuck > 0:
                _stuck_lanes(S, dt, XE, p[MF], mev, nm)
            fixed = False
            for j in range(LANES):
                if S[ln.FLAG, j] == 0.0 or traj[j] < 0:
                    continue
                fixed = True
                r = ln.fixup(j, S, t, te, XE[j], P[lsys[j]], cap_hi, cap_lo, chatter_h, thr_on > 0.0, max_events, C)
                if r != st.DONE:
                    i = traj[j]
                    status[i] = r
                    tstop[i] = (S[ln.TCAP, j] if r == st.CAPSIZED else te) + (kk[j] * T if periodic else 0.0) - t0
                    nsamp[i] = kk[j]
                    traj[j] = -1
                    S[ln.FL, j] = 0.0
                    S[ln.ST, j] = 0.0
                    n_act -= 1
            if fixed:
                n_stuck = _count_stuck(S)
            if n_act == 0:
                break
        # ---- the period's stroboscopic sample and the recurrence tests
        for j in range(LANES):
            i = traj[j]
            if i < 0:
                continue
            kk[j] += 1
            r = period_end(i, kk[j], S[ln.PHI, j], S[ln.V, j], S[ln.PIMP, j], S[ln.PSTK, j], S[ln.PCHAT, j],
                           lsys[j], sysinfo[lsys[j], VSCALE], T, iset, tol2, att_off, att_pts, att_tol, att_sys, ring, imp_ring,
                           stk_ring, chat_ring, streak[j], cand[j], match, period, tconv)
            S[ln.PIMP, j] = 0.0
            S[ln.PSTK, j] = 0.0
            S[ln.PCHAT, j] = 0.0
            if r != st.RUNNING or kk[j] >= n_periods:
                status[i] = st.DONE if r == st.RUNNING else r
                tstop[i] = kk[j] * T
                nsamp[i] = kk[j]
                traj[j] = -1
                S[ln.FL, j] = 0.0
                S[ln.ST, j] = 0.0
        kp += 1


@njit(parallel=True, **_JIT)
def run_lockstep(P, sysinfo, chunk_sys, chunk_lo, chunk_hi, order, traj_sys, y0, iset, fset, att_off, att_pts,
                 att_tol, att_sys, status, nsamp, tstop, match, period, tconv, ring, imp_ring, stk_ring, chat_ring):
    """Integrate every chunk of trajectories; outputs are written by trajectory index, ``traj_sys`` is the
    system of each trajectory (a chunk may hold several systems that differ in their excitation only)."""
    for c in prange(chunk_sys.shape[0]):
        _run_chunk(c, P, sysinfo, chunk_sys, chunk_lo, chunk_hi, order, traj_sys, y0, iset, fset, att_off, att_pts,
                   att_tol, att_sys, status, nsamp, tstop, match, period, tconv, ring, imp_ring, stk_ring,
                   chat_ring)
