"""``sr.simulate``: validate the problem, run the compiled engine, wrap the result."""

from __future__ import annotations

import math
import warnings

import numpy as np

from ._validation import (LARGEST, angle_within, count, finite_array, fixed_step_value, max_step_value, pair,
                          positive_float, tolerance, ShiprollWarning)
from .barrier import Barrier, ConstantRestitution
from .engine import integrate as _eng
from .engine.pack import pack_system
from .excitation import Excitation
from .model import RollModel
from .result import SimulationResult

FORMULATIONS = ("event", "ivanov", "zhuravlev")


def capsize_limits(model, capsize_angle):
    """``(hi, lo)``: the roll angles [rad] beyond which a run capsizes, above and below upright; the model's angles
    of vanishing stability for None, none (infinite) for False, else the angle (or pair) given."""
    if capsize_angle is None:
        return model.vanishing_angle, model.vanishing_angle_port
    if capsize_angle is False:
        return math.inf, -math.inf
    if isinstance(capsize_angle, (str, bytes)):
        raise TypeError(f"capsize_angle must be an angle in rad, a (port, starboard) pair, None or False, "
                        f"got {type(capsize_angle).__name__}")
    if np.isscalar(capsize_angle) and math.isinf(capsize_angle):
        return math.inf, -math.inf
    if np.isscalar(capsize_angle):
        c = angle_within("capsize_angle", capsize_angle, math.pi)
        return c, -c
    lo, hi = pair("capsize_angle", capsize_angle, "port [rad] < 0 < starboard [rad], or one positive angle")
    if not lo < 0 < hi:
        raise ValueError(f"capsize_angle=(port, starboard) needs port < 0 < starboard, got ({lo}, {hi})")
    return hi, lo


def check_system(model, excitation, barrier) -> None:
    """Refuse anything but a RollModel, a shiproll excitation (or None) and a Barrier (or None)."""
    if not isinstance(model, RollModel):
        raise TypeError(f"model must be a shiproll.RollModel, got {type(model).__name__}")
    if excitation is not None and not isinstance(excitation, Excitation):
        raise TypeError(f"excitation must be a shiproll excitation (e.g. sr.HarmonicMoment) or None, got {type(excitation).__name__}")
    if barrier is not None and not isinstance(barrier, Barrier):
        raise TypeError(f"barrier must be a shiproll.Barrier or None, got {type(barrier).__name__}")


def _check_problem(model, excitation, barrier, y0, t_span, t_eval, rtol, atol, max_step, formulation):
    check_system(model, excitation, barrier)
    y0 = pair("y0", y0, "roll angle [rad], roll velocity [rad/s]")
    if abs(y0[1]) > LARGEST:
        raise ValueError(f"the initial roll velocity {y0[1]:g} rad/s is beyond {LARGEST:g} rad/s, where the equation "
                         "overflows in double precision; check the units")
    if abs(y0[0]) > 2 * math.pi:
        warnings.warn(f"initial roll angle {y0[0]} rad looks like degrees; the API takes radians", ShiprollWarning, stacklevel=3)
    ts = finite_array("t_span", t_span)
    if ts.shape != (2,) or not ts[1] > ts[0]:
        got = ", ".join(f"{float(v):g}" for v in np.atleast_1d(ts))
        raise ValueError(f"t_span must be (t0, t1) with t1 > t0 in seconds, got ({got})")
    if t_eval is not None:
        t_eval = finite_array("t_eval", t_eval)
        if np.any(np.diff(t_eval) < 0):
            raise ValueError("t_eval must be sorted in increasing order")
        if t_eval[0] < ts[0] or t_eval[-1] > ts[1]:
            raise ValueError(f"t_eval must lie within t_span={tuple(ts)}, got [{t_eval[0]}, {t_eval[-1]}]")
    rtol = tolerance("rtol", rtol)
    atol = tolerance("atol", atol)
    if rtol < 1e-14:
        raise ValueError(f"rtol={rtol} is below what double precision can deliver; use rtol >= 1e-14")
    max_step = max_step_value(max_step)
    if formulation not in FORMULATIONS:
        raise ValueError(f"formulation must be one of {FORMULATIONS}, got {formulation!r}")
    if barrier is not None and y0[0] < barrier.angle:
        raise ValueError(
            f"the initial roll angle {y0[0]:.6g} rad lies beyond the barrier at {barrier.angle:.6g} rad; "
            "start on the free side (roll angle >= barrier angle)"
        )
    return y0, ts, t_eval, rtol, atol, max_step


def _periods(model, excitation):
    """Natural period and the shortest period of the excitation's harmonic terms [s]."""
    out = {"natural period": 2 * math.pi / model.omega_n}
    if excitation is not None:
        h = np.asarray(excitation.harmonics(model), float).reshape(-1, 3)
        w = h[(h[:, 0] != 0) & (h[:, 1] > 0), 1]
        if w.size:
            out["forcing period"] = 2 * math.pi / float(w.max())
        mod = excitation.modulation(model)
        if mod is not None:  # the highest harmonic of a restoring modulation
            out["modulation period"] = 2 * math.pi / (float(mod[0]) * np.shape(mod[1])[0])
    return out


def _transform_constant(barrier, formulation):
    """``K = (1 - e)/(1 + e)`` of the transformed formulation, or an error saying what it cannot do."""
    if barrier is None:
        raise ValueError(f"formulation={formulation!r} transforms the barrier away; it needs a barrier")
    law = barrier.restitution
    if not isinstance(law, ConstantRestitution):
        raise ValueError(
            f"formulation={formulation!r} needs a constant coefficient of restitution, got "
            f"{type(law).__name__}; use formulation='event' for velocity-dependent or random laws"
        )
    e = law.e
    if formulation == "zhuravlev" and e != 1.0:
        raise ValueError(f"formulation='zhuravlev' is the elastic case e = 1, got e={e}; use formulation='ivanov'")
    if e == 0.0:
        raise ValueError("formulation='ivanov' cannot represent a plastic impact (e = 0); use formulation='event'")
    return (1.0 - e) / (1.0 + e)


def simulate(model, excitation=None, *, barrier=None, y0, t_span, t_eval=None, rtol=1e-8, atol=1e-10,
             max_step=np.inf, formulation="event", capsize_angle=None, max_steps=2_000_000,
             chatter_height=None, fixed_step=None, scheme="auto") -> SimulationResult:
    """Simulate the roll of a ship, with impacts, sticking and capsize.

    Parameters
    ----------
    model : RollModel
    excitation : Excitation, optional
        Roll excitation per unit inertia; None for free motion.
    barrier : Barrier, optional
        One-sided barrier; the motion stays on ``phi >= barrier.angle``.
    y0 : (float, float)
        Initial roll angle [rad] and velocity [rad/s].
    t_span : (float, float)
        Start and end time [s].
    t_eval : array_like, optional
        Output times [s]; None gives every accepted step plus every event (an impact appears twice,
        with the velocity before and after).
    rtol, atol : float
        Tolerances of the embedded Runge-Kutta scheme.
    max_step : float
        Largest step [s].
    formulation : {"event", "ivanov", "zhuravlev"}
        ``"event"`` applies the impact law at located barrier crossings; ``"ivanov"`` integrates the
        transformed system of Ivanov's non-smooth transformation (constant ``e`` only); ``"zhuravlev"`` is its elastic case.
    capsize_angle : None, float, (port, starboard) or False
        Capsize thresholds [rad]: None uses the angles of vanishing stability of the model, a float
        ``c`` means ``|phi| > c``, False disables capsize.
    max_steps : int
        Work budget (steps, stuck sub-steps and events); a run that needs more stops with status -2.
    chatter_height : float, optional
        When the next bounce would rise less than this above the barrier [rad], a chattering
        sequence ends: with a constant ``e`` the remaining geometric sequence of impacts is summed in
        closed form (never past a moment at which the force turns away); with a velocity-dependent
        or random ``e`` the ship rests on the barrier from that bounce on. Either way the rest is
        reported as a barrier stick and ends when the free force turns away. Default ``10 * atol``.
    fixed_step : float, optional
        Take steps of this size [s] without error control (events still cut steps), e.g. for
        time-step convergence studies; None (default) is the adaptive scheme.
    scheme : {"auto", "dopri5", "dop853"}
        The Runge-Kutta pair: Dormand-Prince 5(4) or 8(5,3) (DOP853, Hairer, Norsett & Wanner 1993), both
        with their dense output for the events. "auto" (default) takes DOP853 for adaptive steps at
        ``rtol <= 1e-7`` with ``t_eval`` given, where it needs fewer evaluations (after an event that follows
        the one before within a step, as in chattering, the next step is Dormand-Prince 5(4)), and
        Dormand-Prince 5(4) otherwise (``t_eval=None`` outputs every step, and keeps its shorter steps).

    Returns
    -------
    SimulationResult
        ``t``, ``phi``, ``dphi``, ``impacts``, ``sticks``, ``capsized``, ``capsize_time``, ``status``,
        ``message``, ``to_xarray()``.

    Examples
    --------
    >>> import math, shiproll as sr
    >>> model = sr.RollModel.from_capsize_angle(4.2, math.radians(82), zeta=0.14,
    ...                                         quadratic_damping=0.05, coulomb=0.84)
    >>> waves = sr.WaveExcitation([sr.WaveComponent(0.2, 4.8)])
    >>> res = sr.simulate(model, waves, barrier=sr.Barrier(math.radians(-10), 0.73),
    ...                   y0=(0.0, 0.0), t_span=(0.0, 30.0))
    >>> res.status, len(res.impacts) > 10
    (0, True)
    """
    y0, ts, t_eval, rtol, atol, max_step = _check_problem(
        model, excitation, barrier, y0, t_span, t_eval, rtol, atol, max_step, formulation)
    max_steps = count("max_steps", max_steps)
    cap_hi, cap_lo = capsize_limits(model, capsize_angle)
    if not cap_lo < y0[0] < cap_hi:
        raise ValueError(
            f"the initial roll angle {y0[0]:.6g} rad is beyond the capsize angle ({cap_lo:.4g}, {cap_hi:.4g}) rad; "
            "start inside the range of positive stability or pass capsize_angle=False"
        )
    if chatter_height is None:
        chatter_height = 10.0 * atol
    chatter_height = positive_float("chatter_height", chatter_height)

    fixed = 0.0 if fixed_step is None else fixed_step_value(fixed_step, _periods(model, excitation))
    form, kk = 0, 0.0
    pre_impact = None
    if formulation != "event":
        form, kk = 1, _transform_constant(barrier, formulation)
        if y0[0] == barrier.angle and y0[1] < 0:
            e = barrier.restitution.e
            pre_impact = (ts[0], barrier.angle, y0[1], -e * y0[1])
            y0 = np.array([y0[0], -e * y0[1]])

    sys = pack_system(model, excitation, barrier)
    dense_all = t_eval is None
    te = np.zeros(0) if dense_all else np.ascontiguousarray(t_eval)
    opt = _eng.make_options(rtol=rtol, atol=atol, max_step=max_step, max_work=max_steps, cap_hi=cap_hi,
                            cap_lo=cap_lo, chatter_height=chatter_height, fixed_step=fixed, dense_all=dense_all,
                            scheme=scheme)
    out, n_out, imp, n_imp, stk, n_stk, status, t_end, counters = _eng.integrate(
        sys, form, kk, float(y0[0]), float(y0[1]), float(ts[0]), float(ts[1]), te, opt)
    impacts = imp[:n_imp]
    if pre_impact is not None:
        impacts = np.vstack([np.array([pre_impact]), impacts])
    return SimulationResult(
        t=out[:n_out, 0].copy(), phi=out[:n_out, 1].copy(), dphi=out[:n_out, 2].copy(),
        impact_rows=impacts.copy(), stick_rows=stk[:n_stk].copy(), status=int(status), t_end=float(t_end),
        counters=counters, model=model, excitation=excitation, barrier=barrier, formulation=formulation,
        capsize_limits=(cap_lo, cap_hi), sys=sys,
    )
