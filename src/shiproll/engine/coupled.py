"""The event-driven integrator of coupled motions: nonlinear roll among linear degrees of freedom with memory.

The state is ``y = (x, x', z)``: the positions ``x`` of the free degrees of freedom (roll among them, at index
``r``), their velocities, and the states ``z`` of a state-space approximation of the radiation memory. With the
inverse ``W`` of the mass matrix ``M + A_inf`` the equations are

    x'' = W (F(t) - C x - D x' - C_m z) + w * a_roll,        z' = A_m z + B_m x'

where everything but roll is linear and ``a_roll`` is the roll's own nonlinear acceleration, written by
:func:`shiproll.engine.physics.acceleration` from a packed roll system ``p`` per unit of the effective roll inertia
``1 / W[r, r]`` (restoring, viscous damping, dry friction, a roll moment), and ``w = W[:, r] / W[r, r]`` carries it
to the other degrees of freedom (``w[r] = 1``). The roll acceleration is then ``x_r'' = f_lin + a_roll``; at rest,
``f = f_lin + free_force`` is the free force that the contact rules of :mod:`shiproll.engine.contact` read, in the
same units as in the one-degree-of-freedom engine. So the rules (the impact law and chattering, Filippov's rule at
rest, the release from a stick) are the engine's own, called here as there.

An impact is an impulse on roll alone: roll's velocity jumps as the impact law says and every other velocity by
``w`` times that jump (``M`` times the jump of velocities is the roll impulse). While roll rests (held by friction
or on the barrier), the other degrees of freedom move under the constraint ``x_r'' = 0`` and the rest ends where
the free force leaves the friction band, located on the step's dense output.

Dormand-Prince 5(4) with its dense output, the events on roll found by :func:`shiproll.engine.events.find_event`
and refined with full steps, as in :mod:`shiproll.engine.integrate`. Options are its :class:`Options`.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from .. import status as st
from .contact import CAPSIZE, FLY, IMPACT, NONE, REST, TAIL, bounce, rest_direction, start_action
from .events import dense_coefficients, find_event
from .physics import HASBAR, MF, PHIB, QA, STUCKDT, acceleration, free_force, next_breakpoint
from .rk import grow, newton, quarter, shrink
from .tableau import (
    A21, A31, A32, A41, A42, A43, A51, A52, A53, A54, A61, A62, A63, A64, A65,
    B1, B3, B4, B5, B6, C2, C3, C4, C5, E1, E3, E4, E5, E6, E7, P,
)

_JIT = dict(cache=True, nogil=True)
_INNER = dict(_JIT, no_cpython_wrapper=True, no_cfunc_wrapper=True)

STICK_FRICTION, STICK_BARRIER = 0.0, 1.0


@njit(**_INNER)
def linear_row(i, t, y, lin, nd):
    """The acceleration of dof ``i`` from the linear terms alone, ``[W (F - C x - D x' - C_m z)]_i``: for roll
    ``f_lin`` [1/s^2] (see :func:`rhs`)."""
    Pm, Qm, Rm, ms, mw, mp, mb, mv, Wc, Ws, wq, wo = lin
    acc = 0.0
    for k in range(wo.shape[0]):
        acc += Wc[i, k] * np.cos(wo[k] * t) + Ws[i, k] * np.sin(wo[k] * t)
    for j in range(nd):
        acc -= Pm[i, j] * y[j] + Qm[i, j] * y[nd + j]
    for m in range(ms.shape[0]):
        acc -= Rm[i, m] * y[2 * nd + m]
    return acc


@njit(**_INNER)
def rhs(t, y, s, held, sys, lin, nd, r, out):
    """Write ``dy/dt`` into ``out`` on roll's branch ``s = sgn(x_r')``; ``held``: roll rests (``x_r'' = 0``)."""
    Pm, Qm, Rm, ms, mw, mp, mb, mv, Wc, Ws, wq, wo = lin
    nm = ms.shape[0]
    for i in range(nd):
        out[i] = y[nd + i]
        out[nd + i] = linear_row(i, t, y, lin, nd)
    if held:
        a_roll = -out[nd + r]
        out[r] = 0.0
    else:
        a_roll = acceleration(t, y[r], y[nd + r], s, sys)
    for i in range(nd):
        out[nd + i] += wq[i] * a_roll
    if held:
        out[nd + r] = 0.0
    # the memory's realisation is block-diagonal in 1x1 and 2x2 blocks, each driven by one velocity:
    # z_m' = s_m z_m + w_m z_(partner m) + b_m x'_(source m)
    for m in range(nm):
        out[2 * nd + m] = ms[m] * y[2 * nd + m] + mw[m] * y[2 * nd + mp[m]] + mb[m] * y[nd + mv[m]]


@njit(**_INNER)
def step(t, y, h, s, held, sys, lin, nd, r, k, w, z, e):
    """One Dormand-Prince 5(4) step; ``k[0]`` holds ``f(t, y)``. The 5th-order state into ``z``, the error
    estimate into ``e``; ``k`` holds all seven stages afterwards; ``w`` is scratch."""
    n = y.shape[0]
    for i in range(n):
        w[i] = y[i] + h * A21 * k[0, i]
    rhs(t + C2 * h, w, s, held, sys, lin, nd, r, k[1])
    for i in range(n):
        w[i] = y[i] + h * (A31 * k[0, i] + A32 * k[1, i])
    rhs(t + C3 * h, w, s, held, sys, lin, nd, r, k[2])
    for i in range(n):
        w[i] = y[i] + h * (A41 * k[0, i] + A42 * k[1, i] + A43 * k[2, i])
    rhs(t + C4 * h, w, s, held, sys, lin, nd, r, k[3])
    for i in range(n):
        w[i] = y[i] + h * (A51 * k[0, i] + A52 * k[1, i] + A53 * k[2, i] + A54 * k[3, i])
    rhs(t + C5 * h, w, s, held, sys, lin, nd, r, k[4])
    for i in range(n):
        w[i] = y[i] + h * (A61 * k[0, i] + A62 * k[1, i] + A63 * k[2, i] + A64 * k[3, i] + A65 * k[4, i])
    rhs(t + h, w, s, held, sys, lin, nd, r, k[5])
    for i in range(n):
        z[i] = y[i] + h * (B1 * k[0, i] + B3 * k[2, i] + B4 * k[3, i] + B5 * k[4, i] + B6 * k[5, i])
    rhs(t + h, z, s, held, sys, lin, nd, r, k[6])
    for i in range(n):
        e[i] = h * (E1 * k[0, i] + E3 * k[2, i] + E4 * k[3, i] + E5 * k[4, i] + E6 * k[5, i] + E7 * k[6, i])


@njit(**_INNER)
def error_norm(y, z, e, rtol, atol):
    """RMS norm of the error estimate scaled by ``atol + rtol max(|y|, |z|)`` over every component."""
    acc = 0.0
    n = y.shape[0]
    for i in range(n):
        sc = atol + rtol * max(abs(y[i]), abs(z[i]))
        acc += (e[i] / sc) ** 2
    return np.sqrt(acc / n)


@njit(**_INNER)
def dense(k, h, y, theta, out):
    """State at ``t + theta h`` from the stages of the last step, into ``out`` (4th order)."""
    n = y.shape[0]
    for i in range(n):
        d = 0.0
        for j in range(7):
            d += theta * (P[j, 0] + theta * (P[j, 1] + theta * (P[j, 2] + theta * P[j, 3]))) * k[j, i]
        out[i] = y[i] + h * d


@njit(**_INNER)
def initial_step(t, y, f0, s, held, sys, lin, nd, r, rtol, atol, hmax, w, f1):
    """A first step size in the manner of Hairer, Norsett & Wanner (1993), section II.4."""
    n = y.shape[0]
    d0 = 0.0
    d1 = 0.0
    for i in range(n):
        sc = atol + rtol * abs(y[i])
        d0 += (y[i] / sc) ** 2
        d1 += (f0[i] / sc) ** 2
    d0 = np.sqrt(d0 / n)
    d1 = np.sqrt(d1 / n)
    h0 = 1e-6 if (d0 < 1e-5 or d1 < 1e-5) else 0.01 * d0 / d1
    h0 = min(h0, hmax)
    for i in range(n):
        w[i] = y[i] + h0 * f0[i]
    rhs(t + h0, w, s, held, sys, lin, nd, r, f1)
    d2 = 0.0
    for i in range(n):
        sc = atol + rtol * abs(y[i])
        d2 += ((f1[i] - f0[i]) / sc) ** 2
    d2 = np.sqrt(d2 / n) / h0
    h1 = max(1e-6, h0 * 1e-3) if (d1 <= 1e-15 and d2 <= 1e-15) else (0.01 / max(d1, d2)) ** 0.2
    return min(100.0 * h0, h1, hmax)


@njit(**_INNER)
def _roll_coefficients(k, h, y, nd, r, k2, c):
    """The roll angle's and velocity's dense output of the last step as polynomials in theta, into ``c`` (2, 5)."""
    for j in range(7):
        k2[j, 0] = k[j, r]
        k2[j, 1] = k[j, nd + r]
    dense_coefficients(k2, h, y[r], y[nd + r], c)


@njit(**_INNER)
def _refine(t, y, h, theta, comp, level, s, sys, lin, nd, r, k, kt, w, z, e):
    """Newton refinement of an event time with full steps from ``(t, y)`` (``k[0]`` holds ``f(t, y)``).

    ``comp`` 0 is roll's angle (level ``level``), 1 its velocity (level 0). Returns the refined fraction of
    the step and the number of steps taken; the state there is in ``z``.
    """
    for i in range(y.shape[0]):
        kt[0, i] = k[0, i]
    idx = r if comp == 0 else nd + r
    th = theta
    step(t, y, th * h, s, False, sys, lin, nd, r, kt, w, z, e)
    n = 1
    for _ in range(4):
        g = (y[idx] - level) + (z[idx] - y[idx]) if comp == 0 else z[idx]
        th, more = newton(g, kt[6, idx], h, th, t)
        if not more:
            break
        step(t, y, th * h, s, False, sys, lin, nd, r, kt, w, z, e)
        n += 1
    step(t, y, th * h, s, False, sys, lin, nd, r, kt, w, z, e)
    return th, n + 1


@njit(**_INNER)
def _free(t, y, sys, lin, nd, r):
    """The free force on roll at rest [1/s^2]: the linear terms and the roll's own, friction left out."""
    return linear_row(r, t, y, lin, nd) + free_force(t, y[r], sys)


@njit(**_INNER)
def _release(t, y, h, k, sys, lin, nd, r, mf, at_barrier, w, ta, tb):
    """First ``theta`` in ``(ta, tb]`` of a held step at which the free force lets go (bisection on the dense
    output, to round-off of the step): needs the rest to end at ``tb``. Returns ``(theta, direction)``."""
    dense(k, h, y, tb, w)
    d_end = rest_direction(_free(t + tb * h, w, sys, lin, nd, r), mf, at_barrier)
    for _ in range(200):
        if (tb - ta) * abs(h) <= 2e-16 * max(abs(t), 1.0):
            break
        tm = 0.5 * (ta + tb)
        dense(k, h, y, tm, w)
        d = rest_direction(_free(t + tm * h, w, sys, lin, nd, r), mf, at_barrier)
        if d != 0.0:
            tb = tm
            d_end = d
        else:
            ta = tm
    return tb, d_end


@njit(**_INNER)
def _push(a, n, row):
    """Append a row to a growing table; returns the table and the new count."""
    if n >= a.shape[0]:
        b = np.empty((2 * a.shape[0], a.shape[1]))
        for i in range(n):
            for j in range(a.shape[1]):
                b[i, j] = a[i, j]
        a = b
    for j in range(a.shape[1]):
        a[n, j] = row[j]
    return a, n + 1


@njit(**_INNER)
def _emit(out, je, t_eval, t, t_end, h, y, k, w, nd):
    """Fill the requested output times in ``(t, t_end]`` from the dense output of the last step."""
    while je < t_eval.shape[0] and t_eval[je] <= t_end:
        th = min(max((t_eval[je] - t) / h, 0.0), 1.0) if h > 0.0 else 0.0
        dense(k, h, y, th, w)
        out[je, 0] = t_eval[je]
        for i in range(w.shape[0]):
            out[je, 1 + i] = w[i]
        je += 1
    return je


@njit(**_INNER)
def _emit_state(out, je, t_eval, t_end, y, nd):
    """Fill the requested output times up to ``t_end`` with the state ``y`` (a step of length zero)."""
    while je < t_eval.shape[0] and t_eval[je] <= t_end:
        out[je, 0] = t_eval[je]
        for i in range(y.shape[0]):
            out[je, 1 + i] = y[i]
        je += 1
    return je


@njit(**_INNER)
def _impulse(y, nd, r, wq, v_new):
    """Roll's velocity set to ``v_new`` by an impulse on roll alone: every other velocity moves by ``w`` times
    roll's jump."""
    dv = v_new - y[nd + r]
    for i in range(nd):
        if i != r:
            y[nd + i] += wq[i] * dv
    y[nd + r] = v_new


@njit(**_INNER)
def _log(out, n_out, t, y, row):
    """Append the state at ``t`` to the output of every step (``t_eval=None``)."""
    row[0] = t
    for i in range(y.shape[0]):
        row[1 + i] = y[i]
    return _push(out, n_out, row)


@njit(**_INNER)
def _advance(y, z, k, n):
    """Take the step: ``y <- z`` and the last stage as the next first one (first same as last)."""
    for i in range(n):
        y[i] = z[i]
        k[0, i] = k[6, i]


@njit(**_INNER)
def _impact(t, y, sys, lin, nd, r, index, chatter_height):
    """Impact number ``index`` at the barrier, applied to ``y`` (an impulse on roll alone): ``(v_minus, outcome,
    tail)`` as :func:`shiproll.engine.contact.bounce` decides them."""
    v_minus = y[nd + r]
    v_plus, e_imp, outcome, tail = bounce(v_minus, index, _free(t, y, sys, lin, nd, r), sys, chatter_height)
    y[r] = sys[PHIB]
    _impulse(y, nd, r, lin[10], v_plus if outcome == FLY else 0.0)
    return v_minus, outcome, tail


@njit(**_INNER)
def _attempt(t, y, hstep, s, held, sys, lin, nd, r, k, w, z, e, opt):
    """One step and its error control: ``(code, hstep, err)``, code 1 accepted, 0 retry with ``hstep``, < 0 a
    status (the step collapsed)."""
    step(t, y, hstep, s, held, sys, lin, nd, r, k, w, z, e)
    for i in range(y.shape[0]):
        if not (np.isfinite(z[i]) and np.isfinite(e[i])):
            code, hstep = quarter(hstep, t)
            return code, hstep, 0.0
    err = error_norm(y, z, e, opt.rtol, opt.atol)
    if err > 1.0 and opt.fixed_step <= 0.0:
        code, hstep = shrink(err, hstep, 0.2, t)
        return code, hstep, err
    return 1, hstep, err


@njit(**_INNER)
def _hold_ends(t, y, hstep, k, sys, lin, nd, r, mf, at_barrier, w):
    """Where in a held step the free force lets roll go: ``(theta, direction)``, theta 2 if it holds throughout
    (tested at the quarter points, then bisected)."""
    prev = 0.0
    for th_s in (0.25, 0.5, 0.75, 1.0):
        dense(k, hstep, y, th_s, w)
        if rest_direction(_free(t + th_s * hstep, w, sys, lin, nd, r), mf, at_barrier) != 0.0:
            return _release(t, y, hstep, k, sys, lin, nd, r, mf, at_barrier, w, prev, th_s)
        prev = th_s
    return 2.0, 0.0


@njit(**_INNER)
def _step_size(t, t1, h, held, sys, opt):
    """The next step ``(hstep, last)``: capped while roll rests (the release scan's sub-step, a table's breakpoint)
    and cut to end at ``t1``."""
    hmax = opt.max_step
    if held:
        hmax = min(hmax, sys[STUCKDT], max(next_breakpoint(t, sys) - t, 1e-12))
    hstep = opt.fixed_step if opt.fixed_step > 0.0 else min(h, hmax)
    if t + hstep * (1.0 + 1e-9) >= t1:
        return t1 - t, True
    return hstep, False


@njit(**_JIT)
def integrate(sys, lin, nd, r, y_init, t0, t1, t_eval, opt):
    """Integrate one coupled trajectory from ``t0`` to ``t1`` with the engine's :class:`Options` ``opt``.

    ``lin = (P, Q, R, s, w_m, partner, b, source, W_cos, W_sin, w, omega)``: ``W (C, D, C_m)``; the memory's
    block-diagonal realisation by state, ``z_m' = s_m z_m + w_m z_partner + b_m x'_source``; the accelerations
    ``W F`` of the harmonic forces as ``W_cos cos(omega t) + W_sin sin(omega t)``; the impulse direction ``w``;
    ``nd`` degrees of freedom, roll at ``r``; ``y_init`` the state ``(x, x', z)``.
    Returns ``(out, n_out, impacts, n_imp, sticks, n_stk, status, t_end, counters, y_end)``; ``out`` rows are
    ``(t, x..., x'..., z...)``, ``impacts`` rows ``(t, phi, v_before, v_after)``, ``sticks`` rows
    ``(start, end, phi, kind)``, ``counters`` = ``(nfev, n_accepted, n_rejected, work)``.
    """
    n = y_init.shape[0]
    y = y_init.copy()
    k, kt = np.empty((7, n)), np.empty((7, n))
    k2, coef = np.empty((7, 2)), np.empty((2, 5))
    w, z, e, row = np.empty(n), np.empty(n), np.empty(n), np.empty(1 + n)
    has_bar, phib, mf, dense_all = sys[HASBAR] != 0.0, sys[PHIB], sys[MF], opt.dense_all
    watch_v = has_bar or mf != 0.0 or sys[QA] != 0.0 or np.isfinite(opt.cap_hi) or np.isfinite(opt.cap_lo)
    out = np.empty((1024, 1 + n)) if dense_all else np.empty((t_eval.shape[0], 1 + n))
    imp, stk = np.empty((64, 4)), np.empty((16, 4))
    n_out = n_imp = n_stk = np.int64(0)
    nfev = nacc = nrej = work = 0
    status = st.DONE
    t = t0
    s = 1.0 if y[nd + r] >= 0.0 else -1.0
    action, at_barrier = start_action(y[r], y[nd + r], sys)
    if dense_all:
        out, n_out = _log(out, n_out, t, y, row)
    else:
        n_out = _emit_state(out, n_out, t_eval, t0, y, nd)
    held, hold_start, tail_end, need_f0, h, rejected = False, t, -np.inf, True, 0.0, False
    while True:
        if action == IMPACT:   # the contact rules at the barrier; the closed-form tail of impacts holds roll there
            v_minus, outcome, tail = _impact(t, y, sys, lin, nd, r, n_imp, opt.chatter_height)
            imp, n_imp = _push(imp, n_imp, np.array([t, phib, v_minus, y[nd + r]]))
            if dense_all:
                out, n_out = _log(out, n_out, t, y, row)
            action, need_f0, s = (NONE, True, 1.0) if outcome == FLY else (REST, True, s)
            at_barrier = at_barrier or outcome != FLY
            tail_end = t + tail if outcome == TAIL else tail_end
        if action == REST:     # Filippov's rule: leave, or hold (a stick counted from the end of a tail)
            action, need_f0 = NONE, True
            y[nd + r] = 0.0
            d = rest_direction(_free(t, y, sys, lin, nd, r), mf, at_barrier)
            held, hold_start = (True, max(t, tail_end)) if d == 0.0 else (held, hold_start)
            at_barrier, s = (at_barrier, s) if d == 0.0 else (False, d)
            tail_end = -np.inf
        if action == CAPSIZE or t >= t1 or work >= opt.max_work:
            status = st.CAPSIZED if action == CAPSIZE else (st.DONE if t >= t1 else st.BUDGET)
            break
        if need_f0:
            rhs(t, y, s, held, sys, lin, nd, r, k[0])
            nfev, need_f0 = nfev + 1, False
            if h == 0.0:
                h = initial_step(t, y, k[0], s, held, sys, lin, nd, r, opt.rtol, opt.atol, opt.max_step, w, k[1])
                nfev += 1
        hstep, last = _step_size(t, t1, h, held, sys, opt)
        code, hstep, err = _attempt(t, y, hstep, s, held, sys, lin, nd, r, k, w, z, e, opt)
        nfev, work = nfev + 6, work + 1
        if code < 0:
            status = code
            break
        if code == 0:
            nrej, h, rejected = nrej + 1, hstep, True
            continue
        nacc += 1
        t_new = t1 if last else t + hstep
        th_ev, ev_act, ev_comp, ev_level, d_rel = 2.0, NONE, 0, 0.0, 0.0
        if held:               # the rest ends where the free force leaves the friction band
            th_ev, d_rel = _hold_ends(t, y, hstep, k, sys, lin, nd, r, mf, at_barrier, w)
        else:                  # roll's events inside the step, on its dense output
            _roll_coefficients(k, hstep, y, nd, r, k2, coef)
            th_ev, ev_act, ev_comp, ev_level = find_event(coef, z[r], z[nd + r], watch_v, s, has_bar, phib,
                                                          opt.cap_hi, opt.cap_lo, s, False)
        if th_ev > 1.0:        # nothing happened: take the step
            if not dense_all:
                n_out = _emit(out, n_out, t_eval, t, t_new, hstep, y, k, w, nd)
            t = t_new
            _advance(y, z, k, n)
            h, rejected = hstep * grow(err, 0.2, rejected), False
        elif held:             # released inside the step: roll leaves from rest there
            if not dense_all:
                n_out = _emit(out, n_out, t_eval, t, t + th_ev * hstep, hstep, y, k, w, nd)
            dense(k, hstep, y, th_ev, w)
            y[:] = w
            t, need_f0, h, rejected = t + th_ev * hstep, True, hstep * grow(err, 0.2, rejected), False
        else:                  # an event: refined with full steps, acted on at the top of the loop
            th, n_ref = _refine(t, y, hstep, th_ev, ev_comp, ev_level, s, sys, lin, nd, r, k, kt, w, z, e)
            nfev, work = nfev + 6 * n_ref, work + 1
            if not dense_all:
                n_out = _emit(out, n_out, t_eval, t, t + th * hstep, hstep, y, k, w, nd)
            t = t + th * hstep
            y[:] = z
            if ev_comp == 0:
                y[r] = ev_level
            else:
                y[nd + r] = 0.0
            rejected, h, need_f0, action = False, hstep, True, ev_act
        if held:
            y[nd + r] = 0.0
            if th_ev <= 1.0 or t >= t1:    # the stick ends (released, or the run does)
                kind = STICK_BARRIER if at_barrier else STICK_FRICTION
                if t > hold_start and (mf > 0.0 or kind == STICK_BARRIER):
                    stk, n_stk = _push(stk, n_stk, np.array([hold_start, t, y[r], kind]))
                if th_ev <= 1.0:
                    held, at_barrier, s = False, False, d_rel
        if dense_all:
            out, n_out = _log(out, n_out, t, y, row)
    counters = np.array([nfev, nacc, nrej, work], dtype=np.int64)
    return out, n_out, imp, n_imp, stk, n_stk, status, t, counters, y


@njit(**_JIT)
def rates(sys, lin, nd, r, t, states, out):
    """``dy/dt`` at the rows of ``states`` (n_t, n) and times ``t`` into ``out``, roll on the branch of its
    velocity's sign (a rest, ``x_r' = 0``, is taken as held when the free force lies in the friction band)."""
    mf = sys[MF]
    for k in range(t.shape[0]):
        y = states[k]
        v = y[nd + r]
        held = v == 0.0 and rest_direction(_free(t[k], y, sys, lin, nd, r), mf, False) == 0.0
        rhs(t[k], y, 1.0 if v >= 0.0 else -1.0, held, sys, lin, nd, r, out[k])
