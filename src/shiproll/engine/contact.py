"""The switching rules of contact and friction, written once for every integrator.

The single-trajectory engine (:mod:`shiproll.engine.integrate`) and the ensemble lanes
(:mod:`shiproll.ensemble.lane`) both call these functions, and only these, to decide what happens at
a switching point, so a rule fixed here is fixed everywhere:

* :func:`start_action` — what the initial state means (an impact, a rest, a flight);
* :func:`bounce` — the impact law at the barrier and the end of a chattering sequence;
* :func:`rest_direction` — Filippov's rule at ``phi' = 0`` (leave on the side the free force points
  to, or stick while it lies inside the friction band; on the barrier only upward departures count);
* :func:`scan_release` / :func:`release_time` — when a stick, a rest on the barrier or a closed-form
  chattering tail ends.

Chattering. After an impact with ``v+`` under a free force ``f = xi - G(phi_b)`` pressing into
the barrier, the upward flight decelerates at ``|a_up| = M_f - f`` and the downward flight accelerates
at ``|a_down| = -M_f - f``: the bounce rises ``v+^2 / (2 |a_up|)`` and the next impact comes at
``v+ sqrt(|a_down| / |a_up|)``. When a bounce would rise less than ``chatter_height``:

* with a constant deterministic ``e < 1`` the remaining bounces form a geometric series of ratio
  ``q = e sqrt(|a_down| / |a_up|)`` and accumulate after
  ``v+ (1 / |a_up| + 1 / sqrt(|a_up| |a_down|)) / (1 - q)`` (``2 e v0 / ((1 - e)|A|)`` without friction):
  the engine jumps over them, but never past a moment at which the force turns away (checked by
  :func:`scan_release` over the tail);
* with a velocity-dependent or random ``e`` (``e -> 1`` as ``v -> 0`` for the measured law) there is no
  such series: the bounce is taken as rest on the barrier at once, reported as a barrier stick, and
  the ship leaves when the free force turns away, whatever the threshold.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from .physics import FRATE, HASBAR, LAW, MF, PHIB, SCATTER, STUCKDT, free_force, next_breakpoint, restitution

_JIT = dict(cache=True, nogil=True)
_INNER = dict(_JIT, no_cpython_wrapper=True, no_cfunc_wrapper=True)

# what to do at a switching point (the engine's and the lanes' actions)
NONE, REST, IMPACT, CAPSIZE = 0, 1, 2, 3
# outcomes of a bounce
FLY, STOP, TAIL = 0, 1, 2


@njit(**_INNER)
def start_action(phi0, v0, p):
    """``(action, at_barrier)`` of an initial state: an impact if it starts on the barrier moving into
    it, a rest (on the barrier where it starts there) if it starts at rest, a flight otherwise."""
    on_barrier = p[HASBAR] != 0.0 and phi0 == p[PHIB]
    if on_barrier and v0 < 0.0:
        return IMPACT, False
    if v0 == 0.0:
        return REST, on_barrier
    return NONE, False


@njit(**_INNER)
def rest_direction(f, mf, at_barrier):
    """Filippov's rule at ``phi' = 0`` under the free force ``f`` [1/s^2]: +1 or -1, the side the
    ship leaves to, or 0 while it sticks (``|f| <= M_f``, or on the barrier with ``f <= M_f``)."""
    if f > mf:
        return 1.0
    if f < -mf and not at_barrier:
        return -1.0
    return 0.0


@njit(**_INNER)
def tail_duration(v_plus, e, f, mf):
    """Closed-form time [s] to the accumulation of the impacts that follow a bounce ``v_plus`` under
    a constant free force ``f`` (``f + M_f < 0``) with constant ``e`` (asymmetric flights with friction)."""
    a_up = mf - f
    a_down = -mf - f
    q = e * np.sqrt(a_down / a_up)
    return v_plus * (1.0 / a_up + 1.0 / np.sqrt(a_up * a_down)) / (1.0 - q)


@njit(**_INNER)
def bounce(v_minus, index, f, p, chatter_height):
    """The impact law at the barrier: ``(v_plus, e, outcome, tail)``.

    ``v_minus < 0`` is the velocity before impact number ``index``, ``f`` the free force at the barrier.
    ``outcome`` is FLY (leave with ``v_plus``), STOP (rest on the barrier now) or TAIL (rest on the
    barrier after the closed-form chattering tail of ``tail`` seconds, constant ``e`` only).
    """
    e = restitution(-v_minus, index, p)
    v_plus = -e * v_minus
    if v_plus <= 0.0:
        return 0.0, e, STOP, 0.0
    mf = p[MF]
    a_up = f - mf
    if e >= 1.0 or a_up >= 0.0 or v_plus * v_plus >= -2.0 * a_up * chatter_height:
        return v_plus, e, FLY, 0.0
    if p[LAW] == 0.0 and p[SCATTER] == 0.0 and f + mf < 0.0:
        return v_plus, e, TAIL, tail_duration(v_plus, e, f, mf)
    return v_plus, e, STOP, 0.0


@njit(**_INNER)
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


@njit(**_INNER)
def scan_release(p, phi, at_barrier, t, t_end, dt, max_substeps):
    """Scan a rest at angle ``phi`` from ``t`` to ``t_end`` for the moment it ends.

    Sub-steps are at most ``dt`` (and ``p[STUCKDT]``) and never pass a breakpoint of a tabulated
    excitation; the first sub-step at whose end :func:`rest_direction` says "leave" is searched by
    :func:`release_time`. Where the excitation's rate is bounded (``p[FRATE]``: harmonic terms only),
    a sub-step is stretched to the time the free force needs, at that rate, to leave the friction band
    from its value at the sub-step's start: no release can lie inside such a sub-step, so the scan
    misses nothing the fixed sub-steps would find and skips the quiet part of a long stick.
    Returns ``(direction, t_stop, substeps)``: direction +1/-1 and the release
    time, or 0 and the time reached (``t_end``, or earlier when ``max_substeps`` ran out).
    """
    mf = p[MF]
    dt = min(dt, p[STUCKDT])
    rate = p[FRATE]
    bounded = rate < np.inf
    f = free_force(t, phi, p) if bounded else 0.0
    n = 0
    while t < t_end and n < max_substeps:
        step = dt
        if bounded:
            margin = mf - f if at_barrier else min(mf - f, mf + f)
            if margin > 0.0:
                # the band cannot be left sooner than margin / rate (0.999: round-off of f)
                step = np.inf if rate == 0.0 else max(dt, 0.999 * margin / rate)
        tn = min(t + step, next_breakpoint(t, p), t_end)
        n += 1
        f = free_force(tn, phi, p)
        up = f - mf > 0.0
        down = (-f - mf > 0.0) and not at_barrier
        if up or down:
            tu = release_time(p, phi, mf, 1.0, t, tn) if up else tn
            td = release_time(p, phi, mf, -1.0, t, tn) if down else tn
            if up and (not down or tu <= td):
                return 1.0, tu, n
            return -1.0, td, n
        t = tn
    return 0.0, t, n
