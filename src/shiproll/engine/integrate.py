"""The event-driven integrator of one trajectory: flight, impacts, stick-slip, chattering, capsize.

One algorithm serves both formulations: ``form=0`` integrates ``(phi, phi')`` and applies the impact
law at the barrier; ``form=1`` integrates Ivanov's transformed state ``(S, V)``, where crossing the
barrier is a smooth change of branch (SPEC 6). In both, the set-valued terms (``sgn phi'`` in friction
and quadratic damping, ``sgn S`` and ``sgn(SV)`` in the transform) are frozen on a branch inside a
step and every branch change is located as an event, so each step sees a smooth right-hand side and
keeps the full order of the scheme.

Status codes returned (``STATUS_*``) are turned into messages by :mod:`shiproll.simulate`.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from .events import angle_level, dense_root, g_dense, refine, release_time
from .physics import HASBAR, MF, PHIB, QA, free_force, restitution, rhs, to_physical
from .rk import dense, error_norm, initial_step, step

_JIT = dict(cache=True, nogil=True)

STATUS_DONE = 0
STATUS_CAPSIZED = 1
STATUS_STEP_UNDERFLOW = -1
STATUS_BUDGET = -2
STATUS_NONFINITE = -3
STATUS_ACCUMULATION = -4

# actions after a located event
_NONE, _REST, _IMPACT, _CAPSIZE = 0, 1, 2, 3
# stick kinds
STICK_FRICTION, STICK_BARRIER = 0.0, 1.0


@njit(**_JIT)
def _grow(a, n):
    if n < a.shape[0]:
        return a
    b = np.empty((2 * a.shape[0], a.shape[1]))
    b[:n] = a[:n]
    return b


@njit(**_JIT)
def _push3(a, n, c0, c1, c2):
    a = _grow(a, n)
    a[n, 0] = c0
    a[n, 1] = c1
    a[n, 2] = c2
    return a, n + 1


@njit(**_JIT)
def _push4(a, n, c0, c1, c2, c3):
    a = _grow(a, n)
    a[n, 0] = c0
    a[n, 1] = c1
    a[n, 2] = c2
    a[n, 3] = c3
    return a, n + 1


@njit(**_JIT)
def _emit_dense(out, je, t_eval, t, t_end, h, y0, y1, k, form, br0, br1, kk, phib):
    """Fill the requested output times in ``(t, t_end]`` from the dense output of the last step."""
    while je < t_eval.shape[0] and t_eval[je] <= t_end:
        th = (t_eval[je] - t) / h
        th = min(max(th, 0.0), 1.0)
        d0, d1 = dense(k, h, y0, y1, th)
        p, v = to_physical(form, d0, d1, br0, br1, kk, phib)
        out[je, 0] = t_eval[je]
        out[je, 1] = p
        out[je, 2] = v
        je += 1
    return je


@njit(**_JIT)
def _emit_const(out, je, t_eval, t_end, phi):
    while je < t_eval.shape[0] and t_eval[je] <= t_end:
        out[je, 0] = t_eval[je]
        out[je, 1] = phi
        out[je, 2] = 0.0
        je += 1
    return je


@njit(**_JIT)
def integrate(sys, form, kk, phi0, v0, t0, t1, rtol, atol, max_step, t_eval, dense_all,
              max_work, cap_hi, cap_lo, chatter_height, stuck_dt, time_varying, fixed_step):
    """Integrate one trajectory from ``t0`` to ``t1``.

    ``fixed_step > 0`` turns error control off: every step has that size (events still cut steps).
    Returns ``(out, n_out, impacts, n_imp, sticks, n_stk, status, t_end, counters)``; ``out`` rows are
    ``(t, phi, phi')``, ``impacts`` rows ``(t, phi, v_before, v_after)``, ``sticks`` rows
    ``(start, end, phi, kind)`` and ``counters`` = ``(nfev, n_accepted, n_rejected, work)``.
    """
    k = np.empty((7, 2))
    k2 = np.empty((7, 2))
    has_bar = sys[HASBAR] != 0.0
    phib = sys[PHIB]
    mf = sys[MF]
    # velocity reversals matter where a term switches with sgn(phi') and where the monotone-angle
    # argument of the barrier and capsize detection needs them; a smooth free-side run skips them
    need_v = form == 1 or has_bar or mf != 0.0 or sys[QA] != 0.0 or np.isfinite(cap_hi) or np.isfinite(cap_lo)

    if dense_all:
        out = np.empty((1024, 3))
    else:
        out = np.empty((t_eval.shape[0], 3))
    n_out = 0
    imp = np.empty((64, 4))
    n_imp = 0
    stk = np.empty((16, 4))
    n_stk = 0
    nfev = 0
    nacc = 0
    nrej = 0
    work = 0
    status = STATUS_DONE

    t = t0
    # integrated state and branches
    if form == 0:
        y0 = phi0
        y1 = v0
        br0 = 1.0 if v0 >= 0.0 else -1.0
        br1 = 1.0
    else:
        y0 = phi0 - phib
        br0 = 1.0
        if v0 >= 0.0:
            br1 = 1.0
            y1 = v0 / (1.0 - kk)
        else:
            br1 = -1.0
            y1 = v0 / (1.0 + kk)
    action = _NONE
    if has_bar and form == 0 and phi0 == phib and v0 < 0.0:
        action = _IMPACT
    elif v0 == 0.0:
        action = _REST

    if dense_all:
        out[0, 0] = t0
        out[0, 1] = phi0
        out[0, 2] = v0
        n_out = 1
    else:
        n_out = _emit_const(out, 0, t_eval, t0, phi0)
        if n_out > 0:
            out[:n_out, 2] = v0

    stuck = False
    at_barrier = False
    stick_start = t0
    need_f0 = True
    h = 0.0
    rejected = False

    while True:
        # ---------------------------------------------------------------- event actions
        if action == _IMPACT:
            action = _NONE
            if form == 0:
                vminus = y1
                y0 = phib
                br_new = 1.0
                e = restitution(-vminus, n_imp, sys)
                vplus = -e * vminus
            else:
                p, vminus = to_physical(form, y0, y1, br0, br1, kk, phib)
                y0 = 0.0
                br0 = -br0
                p, vplus = to_physical(form, y0, y1, br0, br1, kk, phib)
                e = 1.0 - 2.0 * kk / (1.0 + kk)
            imp, n_imp = _push4(imp, n_imp, t, phib, vminus, vplus)
            if dense_all:
                out, n_out = _push3(out, n_out, t, phib, vplus)
            accel = free_force(t, phib, sys) - mf
            chatter = e < 1.0 and accel < 0.0 and vplus * vplus < -2.0 * accel * chatter_height
            if form == 1:
                if chatter:
                    status = STATUS_ACCUMULATION
                    break
                need_f0 = True
            elif vplus <= 0.0:
                y1 = 0.0
                action = _REST
                at_barrier = True
            elif chatter:
                # the rest of the geometric sequence of impacts, summed in closed form (SPEC 5)
                t_acc = 2.0 * vplus / ((1.0 - e) * (-accel))
                t_new = min(t + t_acc, t1)
                if not dense_all:
                    je = _emit_const(out, n_out, t_eval, t_new, phib)
                    n_out = je
                t = t_new
                y1 = 0.0
                if dense_all:
                    out, n_out = _push3(out, n_out, t, phib, 0.0)
                if t >= t1:
                    break
                action = _REST
                at_barrier = True
            else:
                y1 = vplus
                br0 = br_new
                need_f0 = True

        if action == _REST:
            action = _NONE
            p, v = to_physical(form, y0, y1, br0, br1, kk, phib)
            f = free_force(t, p, sys)
            if f > mf:
                direction = 1.0
            elif f < -mf and not at_barrier:
                direction = -1.0
            else:
                direction = 0.0
            if direction == 0.0:
                stuck = True
                stick_start = t
            else:
                at_barrier = False
                if form == 0:
                    br0 = direction
                else:
                    br1 = direction * br0
                need_f0 = True
                if dense_all and n_out > 0 and out[n_out - 1, 0] != t:
                    out, n_out = _push3(out, n_out, t, p, 0.0)

        if action == _CAPSIZE:
            status = STATUS_CAPSIZED
            break

        if t >= t1:
            break
        if work >= max_work:
            status = STATUS_BUDGET
            break

        # ---------------------------------------------------------------- stuck (v = 0 held)
        if stuck:
            p, v = to_physical(form, y0, 0.0, br0, br1, kk, phib)
            kind = STICK_BARRIER if at_barrier else STICK_FRICTION
            released = 0.0
            t_rel = t1
            if time_varying:
                while t < t1 and work < max_work:
                    tn = min(t + stuck_dt, t1)
                    work += 1
                    f = free_force(tn, p, sys)
                    up = f - mf > 0.0
                    down = (-f - mf > 0.0) and not at_barrier
                    if up or down:
                        tu = release_time(sys, p, mf, 1.0, t, tn) if up else tn
                        td = release_time(sys, p, mf, -1.0, t, tn) if down else tn
                        if up and (not down or tu <= td):
                            released = 1.0
                            t_rel = tu
                        else:
                            released = -1.0
                            t_rel = td
                        break
                    if not dense_all:
                        n_out = _emit_const(out, n_out, t_eval, tn, p)
                    t = tn
            if released == 0.0 and time_varying and t < t1:  # budget exhausted while stuck
                status = STATUS_BUDGET
            t_stop = t_rel if released != 0.0 else (t1 if status == STATUS_DONE else t)
            if not dense_all:
                n_out = _emit_const(out, n_out, t_eval, t_stop, p)
            if t_stop > stick_start and (mf > 0.0 or kind == STICK_BARRIER):
                stk, n_stk = _push4(stk, n_stk, stick_start, t_stop, p, kind)
                if dense_all:
                    out, n_out = _push3(out, n_out, t_stop, p, 0.0)
            t = t_stop
            stuck = False
            if released == 0.0:
                break
            at_barrier = False
            y1 = 0.0
            if form == 0:
                br0 = released
            else:
                br1 = released * br0
            need_f0 = True
            continue

        # ---------------------------------------------------------------- one step of flight
        if need_f0:
            k[0, 0], k[0, 1] = rhs(form, t, y0, y1, br0, br1, sys, kk, phib)
            nfev += 1
            need_f0 = False
            if h == 0.0:
                h = initial_step(form, t, y0, y1, k[0, 0], k[0, 1], br0, br1, sys, kk, phib,
                                 rtol, atol, max_step)
                nfev += 1
        hstep = fixed_step if fixed_step > 0.0 else min(h, max_step)
        last = False
        if t + hstep * (1.0 + 1e-9) >= t1:  # no sliver of a step left at the end
            hstep = t1 - t
            last = True
        z0, z1, e0, e1 = step(form, t, y0, y1, hstep, br0, br1, sys, kk, phib, k)
        nfev += 6
        work += 1
        if not (np.isfinite(z0) and np.isfinite(z1) and np.isfinite(e0) and np.isfinite(e1)):
            nrej += 1
            h = 0.25 * hstep
            rejected = True
            if h < 1e-14 * max(abs(t), 1.0):
                status = STATUS_NONFINITE
                break
            continue
        err = error_norm(y0, y1, z0, z1, e0, e1, rtol, atol)
        if err > 1.0 and fixed_step <= 0.0:
            nrej += 1
            h = hstep * max(0.2, 0.9 * err ** -0.2)
            rejected = True
            if h < 2e-15 * max(abs(t), 1.0):
                status = STATUS_STEP_UNDERFLOW
                break
            continue
        nacc += 1

        # events inside the accepted step: velocity reversal first (it bounds the monotone part)
        th_ev = 2.0
        ev_comp = 0
        ev_level = 0.0
        ev_act = _NONE
        brv = br0 if form == 0 else br1
        th_prev = 0.0
        for th_s in (0.25, 0.5, 0.75, 1.0):
            if not need_v:
                break
            if th_s == 1.0:
                gs = brv * z1
            else:
                gs = g_dense(k, hstep, y0, y1, 1, 0.0, brv, th_s)
            if gs < 0.0:
                th_ev = dense_root(k, hstep, y0, y1, 1, 0.0, brv, th_prev, th_s)
                ev_comp = 1
                ev_level = 0.0
                ev_act = _REST
                break
            th_prev = th_s
        th_end = min(th_ev, 1.0)
        # angle levels: barrier (from above), capsize on either side; phi is monotone on [0, th_end]
        for which in range(3):
            active, lev, sg = angle_level(which, has_bar, phib, cap_hi, cap_lo)
            if not active:
                continue
            if form == 0:
                c_sgn, c_lev = sg, lev
            else:
                c_sgn, c_lev = sg * br0, br0 * (lev - phib)
            g_end = g_dense(k, hstep, y0, y1, 0, c_lev, c_sgn, th_end) if th_end < 1.0 else c_sgn * (z0 - c_lev)
            if g_end < 0.0:
                th = dense_root(k, hstep, y0, y1, 0, c_lev, c_sgn, 0.0, th_end)
                if th < th_ev:
                    th_ev = th
                    th_end = th
                    ev_comp = 0
                    ev_level = c_lev
                    ev_act = _IMPACT if which == 0 else _CAPSIZE

        if ev_act == _NONE:
            t_new = t1 if last else t + hstep
            if not dense_all:
                n_out = _emit_dense(out, n_out, t_eval, t, t_new, hstep, y0, y1, k, form, br0, br1, kk, phib)
            t = t_new
            y0 = z0
            y1 = z1
            k[0, 0] = k[6, 0]
            k[0, 1] = k[6, 1]
            if dense_all:
                p, v = to_physical(form, y0, y1, br0, br1, kk, phib)
                out, n_out = _push3(out, n_out, t, p, v)
            factor = 10.0 if err == 0.0 else min(10.0, 0.9 * err ** -0.2)
            if rejected:
                factor = min(factor, 1.0)
            rejected = False
            h = hstep * factor
            continue

        # an event at t + th_ev * hstep: refine with full steps, then act on it
        th, r0, r1 = refine(form, t, y0, y1, hstep, th_ev, ev_comp, ev_level, br0, br1, sys, kk, phib, k, k2)
        nfev += 21
        t_ev = t + th * hstep
        if not dense_all:
            n_out = _emit_dense(out, n_out, t_eval, t, t_ev, hstep, y0, y1, k, form, br0, br1, kk, phib)
        t = t_ev
        if ev_comp == 0:
            r0 = ev_level
        else:
            r1 = 0.0
        y0 = r0
        y1 = r1
        rejected = False
        h = hstep
        need_f0 = True
        work += 1
        if dense_all:
            p, v = to_physical(form, y0, y1, br0, br1, kk, phib)
            out, n_out = _push3(out, n_out, t, p, v)
        action = ev_act

    counters = np.array([nfev, nacc, nrej, work], dtype=np.int64)
    return out, n_out, imp, n_imp, stk, n_stk, status, t, counters
