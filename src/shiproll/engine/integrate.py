"""The event-driven integrator of one trajectory: flight, impacts, stick-slip, chattering, capsize.

One algorithm serves both formulations: ``form=0`` integrates ``(phi, phi')`` and applies the impact
law at the barrier; ``form=1`` integrates Ivanov's transformed state ``(S, V)``, where crossing the
barrier is a smooth change of branch. In both, the set-valued terms (``sgn phi'`` in friction
and quadratic damping, ``sgn S`` and ``sgn(SV)`` in the transform) are frozen on a branch inside a
step and every branch change is located as an event, so each step sees a smooth right-hand side and
keeps the full order of the scheme.

The loop of :func:`integrate` alternates four steps: :func:`_impact` (the contact rules of
:mod:`shiproll.engine.contact` at the barrier), :func:`_leave_rest` (Filippov's rule at ``phi' = 0``),
:func:`~shiproll.engine.contact.scan_release` (a rest held until the force lets go) and one Runge-Kutta step of flight with the
events of :mod:`shiproll.engine.events` located inside it: Dormand-Prince 5(4), or at tight tolerances
Dormand-Prince 8(5,3) (DOP853, whose three dense-output stages are taken only where an event is
watched or an output time falls in the step), with the same event search and the same contact rules. The flight step is written in the loop
itself: as a function of its own it cost about 5 % of a whole run (measured). Options come in one
:class:`Options` tuple made by :func:`make_options`; status codes are those of :mod:`shiproll.status`.
"""

from __future__ import annotations

import math
from collections import namedtuple

import numpy as np
from numba import njit

from .. import status as st
from .contact import CAPSIZE, FLY, IMPACT, NONE, REST, TAIL, bounce, rest_direction, scan_release, start_action
from .events import dense_coefficients, find_event, refine, value
from .physics import HASBAR, MF, PHIB, QA, free_force, rhs, to_physical
from .rk import dense, dense8_coefficients, error_norm, error_norm8, grow, initial_step, quarter, shrink, step, step8

_JIT = dict(cache=True, nogil=True)
_INNER = dict(_JIT, no_cpython_wrapper=True, no_cfunc_wrapper=True)

# stick kinds (the ``kind`` column of the stick table)
STICK_FRICTION, STICK_BARRIER = 0.0, 1.0

Options = namedtuple("Options", ["rtol", "atol", "max_step", "max_work", "cap_hi", "cap_lo", "chatter_height",
                                 "fixed_step", "dense_all", "scheme"])
Options.__doc__ = """Options of :func:`integrate` (make them with :func:`make_options`).

rtol, atol : tolerances of the error control; max_step : largest step [s]; max_work : budget of steps,
rest sub-steps and events; cap_hi, cap_lo : capsize angles [rad] (inf: none); chatter_height : bounce
height [rad] below which a chattering sequence ends in rest; fixed_step : step size [s] without error
control (0: adaptive); dense_all : output every step and event (else only the times of ``t_eval``);
scheme : 0 Dormand-Prince 5(4), 1 Dormand-Prince 8(5,3) (DOP853)."""

SCHEMES = ("auto", "dopri5", "dop853")
# at and below this rtol DOP853 takes fewer right-hand-side evaluations than Dormand-Prince 5(4) on the
# package's benchmark trajectories (tank case with impacts and dry friction: 44 % fewer at 1e-8, 12 % at
# 1e-7, 18 % more at 1e-6), so "auto" chooses it there
AUTO_DOP853_RTOL = 1e-7


def make_options(*, rtol=1e-8, atol=1e-10, max_step=math.inf, max_work=2_000_000, cap_hi=math.inf,
                 cap_lo=-math.inf, chatter_height=1e-9, fixed_step=0.0, dense_all=False, scheme="auto") -> Options:
    """An :class:`Options` tuple with the types the compiled integrator expects.

    ``scheme``: "dopri5" (Dormand-Prince 5(4)), "dop853" (8(5,3)) or "auto": DOP853 for adaptive steps at
    ``rtol <= AUTO_DOP853_RTOL``, where it needs fewer evaluations, else Dormand-Prince 5(4); with
    ``dense_all`` (every step is an output point) "auto" keeps Dormand-Prince 5(4), whose shorter steps
    are the output's resolution.
    """
    if scheme not in SCHEMES:
        raise ValueError(f"scheme must be one of {SCHEMES} (Dormand-Prince 5(4), 8(5,3) or chosen by the "
                         f"tolerance), got {scheme!r}")
    if scheme == "auto":
        tight = float(fixed_step) <= 0.0 and float(rtol) <= AUTO_DOP853_RTOL and not dense_all
        scheme = "dop853" if tight else "dopri5"
    return Options(float(rtol), float(atol), float(max_step), np.int64(max_work), float(cap_hi), float(cap_lo),
                   float(chatter_height), float(fixed_step), bool(dense_all), np.int64(scheme == "dop853"))


@njit(**_INNER)
def with_capsize(opt, cap_hi, cap_lo):
    """``opt`` with other capsize angles [rad] (for the ensembles, whose systems each have their own)."""
    return Options(opt.rtol, opt.atol, opt.max_step, opt.max_work, cap_hi, cap_lo, opt.chatter_height,
                   opt.fixed_step, opt.dense_all, opt.scheme)


@njit(**_INNER)
def _push(a, n, c0, c1, c2, c3):
    """Append a row (of 3 or 4 columns) to a growing table; returns the table and the new count."""
    if n >= a.shape[0]:
        b = np.empty((2 * a.shape[0], a.shape[1]))
        for i in range(n):  # an element loop: a slice copy compiles numba's shape-mismatch message (~5 s cold)
            for j in range(a.shape[1]):
                b[i, j] = a[i, j]
        a = b
    a[n, 0] = c0
    a[n, 1] = c1
    a[n, 2] = c2
    if a.shape[1] > 3:
        a[n, 3] = c3
    return a, n + 1


@njit(**_INNER)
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


@njit(**_INNER)
def _emit_poly(out, je, t_eval, t, t_end, h, c, form, br0, br1, kk, phib):
    """Fill the requested output times in ``(t, t_end]`` from the interpolant ``c`` of the last step."""
    while je < t_eval.shape[0] and t_eval[je] <= t_end:
        th = (t_eval[je] - t) / h
        th = min(max(th, 0.0), 1.0)
        p, v = to_physical(form, value(c, 0, th), value(c, 1, th), br0, br1, kk, phib)
        out[je, 0] = t_eval[je]
        out[je, 1] = p
        out[je, 2] = v
        je += 1
    return je


@njit(**_INNER)
def _emit_const(out, je, t_eval, t_end, phi):
    """Fill the requested output times up to ``t_end`` with a state at rest at ``phi``."""
    while je < t_eval.shape[0] and t_eval[je] <= t_end:
        out[je, 0] = t_eval[je]
        out[je, 1] = phi
        out[je, 2] = 0.0
        je += 1
    return je


@njit(**_INNER)
def _initial_state(form, phi0, v0, kk, phib):
    """Integrated state and branches ``(y0, y1, br0, br1)`` of the physical state ``(phi0, v0)``."""
    if form == 0:
        return phi0, v0, (1.0 if v0 >= 0.0 else -1.0), 1.0
    if v0 >= 0.0:
        return phi0 - phib, v0 / (1.0 - kk), 1.0, 1.0
    return phi0 - phib, v0 / (1.0 + kk), 1.0, -1.0


@njit(**_INNER)
def _impact(form, t, y0, y1, br0, br1, kk, sys, index, chatter_height):
    """Impact number ``index`` at the barrier: ``(v_minus, v_plus, outcome, tail, y0, y1, br0)``.

    ``outcome`` is that of :func:`shiproll.engine.contact.bounce`; in the transformed formulation the
    state passes to the other branch of ``S`` and any outcome but FLY is an accumulation.
    """
    phib = sys[PHIB]
    f = free_force(t, phib, sys)
    if form == 0:
        v_plus, e, outcome, tail = bounce(y1, index, f, sys, chatter_height)
        return y1, v_plus, outcome, tail, phib, (v_plus if outcome == FLY else 0.0), 1.0
    p, v_minus = to_physical(form, y0, y1, br0, br1, kk, phib)
    v_plus, e, outcome, tail = bounce(v_minus, index, f, sys, chatter_height)
    p, v_plus = to_physical(form, 0.0, y1, -br0, br1, kk, phib)
    return v_minus, v_plus, outcome, tail, 0.0, y1, -br0


@njit(**_INNER)
def _leave_rest(form, t, phi, br0, at_barrier, sys):
    """Filippov's rule at rest: ``(direction, br0, br1)``; direction 0 means the ship sticks."""
    d = rest_direction(free_force(t, phi, sys), sys[MF], at_barrier)
    if form == 0:
        return d, (d if d != 0.0 else br0), 1.0
    return d, br0, d * br0


@njit(**_JIT)
def integrate(sys, form, kk, phi0, v0, t0, t1, t_eval, opt):
    """Integrate one trajectory from ``t0`` to ``t1`` with the :class:`Options` ``opt``.

    ``form`` 0 is the physical state, 1 Ivanov's transformed state with ``kk = (1 - e)/(1 + e)``.
    Returns ``(out, n_out, impacts, n_imp, sticks, n_stk, status, t_end, counters)``; ``out`` rows are
    ``(t, phi, phi')``, ``impacts`` rows ``(t, phi, v_before, v_after)``, ``sticks`` rows
    ``(start, end, phi, kind)`` and ``counters`` = ``(nfev, n_accepted, n_rejected, work)``.
    """
    high = opt.scheme == 1
    recent = False  # events close together: the next step is Dormand-Prince 5(4) (see below)
    t_prev_ev = -np.inf
    k = np.empty((16, 2))  # the stages (7 rows for Dormand-Prince 5(4), 16 for 8(5,3))
    k2 = np.empty((16, 2))
    coef = np.empty((2, 5))
    coef8 = np.empty((2, 8))
    ws = np.empty((2, 8))
    scheme = 0
    fsal = 6  # the row of f at the new point
    expo = 0.2  # 1 / (order of the error estimate + 1)
    has_bar = sys[HASBAR] != 0.0
    phib = sys[PHIB]
    mf = sys[MF]
    dense_all = opt.dense_all
    # velocity reversals matter where a term switches with sgn(phi') and where the monotone-angle
    # argument of the barrier and capsize detection needs them; a smooth free-side run skips them
    watch_v = (form == 1 or has_bar or mf != 0.0 or sys[QA] != 0.0 or np.isfinite(opt.cap_hi)
               or np.isfinite(opt.cap_lo))
    watch_any = watch_v or has_bar or np.isfinite(opt.cap_hi) or np.isfinite(opt.cap_lo)

    out = np.empty((1024, 3)) if dense_all else np.empty((t_eval.shape[0], 3))
    imp = np.empty((64, 4))
    stk = np.empty((16, 4))
    n_out = n_imp = n_stk = np.int64(0)  # not a literal: one compilation of the callees (see events.ANGLE)
    nfev = nacc = nrej = work = 0
    status = st.DONE

    t = t0
    y0, y1, br0, br1 = _initial_state(form, phi0, v0, kk, phib)
    action, at_barrier = start_action(phi0, v0, sys)
    if form == 1 and action == IMPACT:  # the caller applies an initial impact of the transformed form
        action = NONE
    if dense_all:
        out, n_out = _push(out, n_out, t0, phi0, v0, 0.0)
    else:
        n_out = _emit_const(out, n_out, t_eval, t0, phi0)
        out[:n_out, 2] = v0

    stuck = False
    need_f0 = True
    h = 0.0
    rejected = False

    while True:
        # ------------------------------------------------------------ impact at the barrier
        if action == IMPACT:
            action = NONE
            vminus, vplus, outcome, tail, y0, y1, br0 = _impact(form, t, y0, y1, br0, br1, kk, sys, n_imp,
                                                                opt.chatter_height)
            imp, n_imp = _push(imp, n_imp, t, phib, vminus, vplus)
            if dense_all:
                out, n_out = _push(out, n_out, t, phib, vplus, 0.0)
            if form == 1:
                if outcome != FLY:
                    status = st.ACCUMULATION
                    break
                need_f0 = True
            elif outcome == FLY:
                need_f0 = True
            else:
                at_barrier = True
                action = REST
                if outcome == TAIL:
                    # the rest of the geometric sequence of impacts in closed form, unless the force
                    # turns away before it accumulates
                    d, t_stop, n = scan_release(sys, phib, outcome != FLY, t, min(t + tail, t1), np.inf, opt.max_work - work)
                    work += n
                    if not dense_all:
                        n_out = _emit_const(out, n_out, t_eval, t_stop, phib)
                    t = t_stop
                    if dense_all:
                        out, n_out = _push(out, n_out, t, phib, 0.0, 0.0)
                    if t >= t1:
                        break

        # ------------------------------------------------------------ at rest: leave or stick
        if action == REST:
            action = NONE
            p, v = to_physical(form, y0, y1, br0, br1, kk, phib)
            d, br0, br1 = _leave_rest(form, t, p, br0, at_barrier, sys)
            if d == 0.0:
                stuck = True
            else:
                at_barrier = False
                y1 = 0.0
                need_f0 = True
                if dense_all and out[n_out - 1, 0] != t:
                    out, n_out = _push(out, n_out, t, p, 0.0, 0.0)

        if action == CAPSIZE:
            status = st.CAPSIZED
            break
        if t >= t1:
            break
        if work >= opt.max_work:
            status = st.BUDGET
            break

        # ------------------------------------------------------------ stuck (v = 0 held)
        if stuck:
            stuck = False
            p, v = to_physical(form, y0, 0.0, br0, br1, kk, phib)
            d, t_stop, n = scan_release(sys, p, at_barrier, t, t1, np.inf, opt.max_work - work)
            work += n
            if d == 0.0 and t_stop < t1:
                status = st.BUDGET
            if not dense_all:
                n_out = _emit_const(out, n_out, t_eval, t_stop, p)
            kind = STICK_BARRIER if at_barrier else STICK_FRICTION
            if t_stop > t and (mf > 0.0 or kind == STICK_BARRIER):
                stk, n_stk = _push(stk, n_stk, t, t_stop, p, kind)
                if dense_all:
                    out, n_out = _push(out, n_out, t_stop, p, 0.0, 0.0)
            t = t_stop
            if d == 0.0:
                break
            at_barrier = False
            y1 = 0.0
            if form == 0:
                br0 = d
            else:
                br1 = d * br0
            need_f0 = True
            continue

        # ------------------------------------------------------------ one step of flight
        if need_f0:
            k[0, 0], k[0, 1] = rhs(form, t, y0, y1, br0, br1, sys, kk, phib)
            nfev += 1
            need_f0 = False
            if h == 0.0:
                h = initial_step(form, t, y0, y1, k[0, 0], k[0, 1], br0, br1, sys, kk, phib,
                                 opt.rtol, opt.atol, opt.max_step, expo)
                nfev += 1
        # with DOP853 chosen, a step after an event that came less than a step after the one before is taken
        # by Dormand-Prince 5(4): between close events (a chattering sequence) the flights are short, where
        # eight orders do not pay for fifteen evaluations; DOP853 takes over as soon as a step ends
        # without an event
        scheme = 1 if (high and not recent) else 0
        fsal = 6 if scheme == 0 else 12
        expo = 0.2 if scheme == 0 else 0.125
        hstep = opt.fixed_step if opt.fixed_step > 0.0 else min(h, opt.max_step)
        last = False
        if t + hstep * (1.0 + 1e-9) >= t1:  # no sliver of a step left at the end
            hstep = t1 - t
            last = True
        if scheme == 0:
            z0, z1, e0, e1 = step(form, t, y0, y1, hstep, br0, br1, sys, kk, phib, k)
            g0 = g1 = 0.0
            nfev += 6
        else:
            z0, z1, e0, e1, g0, g1 = step8(form, t, y0, y1, hstep, br0, br1, sys, kk, phib, k)
            nfev += 12
        code = 1  # accepted; 0 rejected (retry with hstep); < 0 a status: the step size collapsed
        err = 0.0
        if not (np.isfinite(z0) and np.isfinite(z1) and np.isfinite(e0) and np.isfinite(e1) and np.isfinite(g0)
                and np.isfinite(g1)):
            code, hstep = quarter(hstep, t)
        else:
            if scheme == 0:
                err = error_norm(y0, y1, z0, z1, e0, e1, opt.rtol, opt.atol)
            else:
                err = error_norm8(y0, y1, z0, z1, e0, e1, g0, g1, hstep, opt.rtol, opt.atol)
            if err > 1.0 and opt.fixed_step <= 0.0:
                code, hstep = shrink(err, hstep, expo, t)
        work += 1
        if code < 0:
            status = code
            break
        if code == 0:
            nrej += 1
            h = hstep
            rejected = True
            continue
        nacc += 1

        # events inside the accepted step, on its dense output (DOP853's three extra stages only where an
        # event is watched or an output time falls inside the step)
        t_new = t1 if last else t + hstep
        has_dense = True
        if scheme == 0:
            dense_coefficients(k, hstep, y0, y1, coef)
            cf = coef
        else:
            cf = coef8
            has_dense = watch_any or (not dense_all and n_out < t_eval.shape[0] and t_eval[n_out] <= t_new)
            if has_dense:
                dense8_coefficients(form, t, y0, y1, z0, z1, hstep, br0, br1, sys, kk, phib, k, coef8, ws)
                nfev += 3
        ev_act = NONE
        th_ev = 2.0
        ev_comp = 0
        ev_level = 0.0
        if has_dense:
            th_ev, ev_act, ev_comp, ev_level = find_event(cf, z0, z1, watch_v, br0 if form == 0 else br1, has_bar,
                                                          phib, opt.cap_hi, opt.cap_lo, br0, form == 1)
        if ev_act == NONE:
            if not dense_all:
                if scheme == 0:
                    n_out = _emit_dense(out, n_out, t_eval, t, t_new, hstep, y0, y1, k, form, br0, br1, kk, phib)
                elif has_dense:
                    n_out = _emit_poly(out, n_out, t_eval, t, t_new, hstep, cf, form, br0, br1, kk, phib)
            t = t_new
            y0 = z0
            y1 = z1
            k[0, 0] = k[fsal, 0]
            k[0, 1] = k[fsal, 1]
            recent = False
            if dense_all:
                p, v = to_physical(form, y0, y1, br0, br1, kk, phib)
                out, n_out = _push(out, n_out, t, p, v, 0.0)
            h = hstep * grow(err, expo, rejected)
            rejected = False
            continue

        # an event at t + th_ev * hstep: refine with full steps, then act on it
        th, r0, r1, n_ref = refine(form, t, y0, y1, hstep, th_ev, ev_comp, ev_level, br0, br1, sys, kk, phib, k, k2,
                                   scheme)
        nfev += 21 if scheme == 0 else 12 * n_ref
        t_ev = t + th * hstep
        if not dense_all:
            if scheme == 0:
                n_out = _emit_dense(out, n_out, t_eval, t, t_ev, hstep, y0, y1, k, form, br0, br1, kk, phib)
            else:
                n_out = _emit_poly(out, n_out, t_eval, t, t_ev, hstep, cf, form, br0, br1, kk, phib)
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
        recent = t_ev - t_prev_ev < hstep
        t_prev_ev = t_ev
        work += 1
        if dense_all:
            p, v = to_physical(form, y0, y1, br0, br1, kk, phib)
            out, n_out = _push(out, n_out, t, p, v, 0.0)
        action = ev_act

    counters = np.array([nfev, nacc, nrej, work], dtype=np.int64)
    return out, n_out, imp, n_imp, stk, n_stk, status, t, counters
