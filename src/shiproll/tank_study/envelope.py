"""The excitation level and mean that make the free (no-barrier) roll span a reported envelope.

Only the excitation is calibrated; the model stays as given. Per excitation family and motor speed the
principal moment amplitude ``F`` and a constant moment ``c`` are chosen so that the smallest and largest roll
angle of the settled response are the reported ones. The waves are built up in stages (half, three quarters,
nine tenths of the moment, one build-up unit each, as a tank's waves grow), then the response settles for two
units and is measured over four; a unit is the excitation's common period, at least ten principal periods.
Two numbers fix two parameters: the fit is exact, and the standard errors come from the Jacobian with each
reported angle read to :data:`~.paper.READING_SD` (``cov = sd^2 (J^T J)^-1``).

:func:`single_frequency_check` sets the simulation beside an independent harmonic balance
(:func:`shiproll.resonance.balance_moment`) for the single-frequency moment of a steady roll of given size.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import brentq, least_squares

from .._validation import positive_float
from ..ensemble import forcing_period
from ..resonance.balance import balance_moment, one_term_moment
from ..simulate import simulate
from . import paper
from .families import FAMILIES, family_excitation, second_component

__all__ = ["RAMP", "EnvelopeFit", "build_up_unit", "built_up_record", "settled_envelope", "calibrate", "single_frequency_check"]

#: the build-up of the waves: fraction of the moment in each stage (one build-up unit each), then the full moment
RAMP = (0.5, 0.75, 0.9)
SETTLE_UNITS, MEASURE_UNITS = 2, 4
_SIM = dict(rtol=1e-9, atol=1e-11, max_steps=2_000_000)


def build_up_unit(family, motor_speed) -> float:
    """Length of one build-up stage [s]: the family's common period, at least ten principal periods.

    Examples
    --------
    >>> from shiproll.tank_study.envelope import build_up_unit
    >>> round(build_up_unit("single", 2.4), 3), round(build_up_unit("calibrated", 2.4), 3)
    (13.09, 15.708)
    """
    model = paper.paper_model()
    T1 = 2.0 * math.pi / (2.0 * positive_float("motor_speed", motor_speed))
    T, periodic = forcing_period(model, family_excitation(family, motor_speed, 1.0))
    if not periodic:
        T = T1
    return T * math.ceil(10.0 * T1 / T - 1e-9)


def settled_run(model, family, motor_speed, level, constant=0.0, barrier=None, *, units=SETTLE_UNITS + MEASURE_UNITS,
                t_eval=None):
    """``(result, t_full)``: the run after the build-up (None on a capsize or failure) and when the full moment began."""
    unit = build_up_unit(family, motor_speed)
    t, y = 0.0, (0.0, 0.0)
    for s in RAMP:
        res = simulate(model, family_excitation(family, motor_speed, s * level, s * constant), barrier=barrier, y0=y,
                       t_span=(t, t + unit), **_SIM)
        if res.capsized or res.status != 0:
            return None, t
        t, y = t + unit, (float(res.phi[-1]), float(res.dphi[-1]))
    res = simulate(model, family_excitation(family, motor_speed, level, constant), barrier=barrier, y0=y,
                   t_span=(t, t + units * unit), t_eval=t_eval, **_SIM)
    return (None if res.capsized or res.status != 0 else res), t


def built_up_record(model, family, motor_speed, level, constant=0.0, barrier=None, *,
                    units=SETTLE_UNITS + MEASURE_UNITS):
    """``(t [s], phi [rad], capsize_time [s] or NaN)``: the whole run from rest, build-up included, to its end or
    its capsize (every step and event kept).

    Examples
    --------
    >>> import math
    >>> from shiproll.tank_study import paper_model
    >>> from shiproll.tank_study.envelope import built_up_record
    >>> from shiproll.tank_study.paper import barrier
    >>> t, phi, tc = built_up_record(paper_model(), "single", 2.4, 20.0, barrier=barrier(math.radians(-10)))
    >>> math.isfinite(tc), bool(tc <= t[-1] + 1e-9)
    (True, True)
    """
    unit = build_up_unit(family, motor_speed)
    t, y, ts, ps = 0.0, (0.0, 0.0), [], []
    for s, length in [(r, unit) for r in RAMP] + [(1.0, units * unit)]:
        res = simulate(model, family_excitation(family, motor_speed, s * level, s * constant), barrier=barrier, y0=y,
                       t_span=(t, t + length), **_SIM)
        ts.append(res.t)
        ps.append(res.phi)
        if res.capsized or res.status != 0:
            return np.concatenate(ts), np.concatenate(ps), float(res.capsize_time) if res.capsized else math.nan
        t, y = t + length, (float(res.phi[-1]), float(res.dphi[-1]))
    return np.concatenate(ts), np.concatenate(ps), math.nan


def settled_envelope(model, family, motor_speed, level, constant=0.0) -> np.ndarray:
    """Smallest and largest roll angle [rad] of the settled free response (NaN on a capsize).

    Every step and event is kept (``t_eval=None``), so the extremes are located turning points.

    Examples
    --------
    >>> from shiproll.tank_study import paper_model
    >>> from shiproll.tank_study.envelope import settled_envelope
    >>> import numpy as np
    >>> np.round(np.degrees(settled_envelope(paper_model(), "single", 2.4, 13.0)), 2)
    array([-52.69,  52.69])
    """
    res, t_full = settled_run(model, family, motor_speed, level, constant)
    if res is None:
        return np.full(2, np.nan)
    inside = res.t >= t_full + SETTLE_UNITS * build_up_unit(family, motor_speed)
    return np.array([res.phi[inside].min(), res.phi[inside].max()])


@dataclass
class EnvelopeFit:
    """The calibrated level and mean of one family at one motor speed (:func:`calibrate`).

    Attributes
    ----------
    family : str
    motor_speed : float
        [rad/s]
    level, level_sd : float
        Principal moment amplitude ``F`` and its standard error [1/s^2].
    constant, constant_sd : float
        Constant moment and its standard error [1/s^2].
    target, fitted : ndarray
        Reported and simulated (smallest, largest) roll [rad].
    success : bool
    message : str
    """

    family: str
    motor_speed: float
    level: float
    level_sd: float
    constant: float
    constant_sd: float
    target: np.ndarray
    fitted: np.ndarray
    success: bool
    message: str
    extra: dict = field(default_factory=dict)

    def excitation(self, scale=1.0):
        """The calibrated excitation, level and mean times ``scale``."""
        return family_excitation(self.family, self.motor_speed, scale * self.level, scale * self.constant)


def _jacobian(fun, x, steps):
    r0 = fun(x)
    cols = []
    for j, h in enumerate(steps):
        up, dn = np.array(x, float), np.array(x, float)
        up[j] += h
        dn[j] -= h
        ru, rd = fun(up), fun(dn)
        if np.all(np.isfinite(ru)) and np.all(np.isfinite(rd)):
            cols.append((ru - rd) / (2.0 * h))
        elif np.all(np.isfinite(rd)):     # next to the capsize boundary: the safe side only
            cols.append((r0 - rd) / h)
        else:
            cols.append((ru - r0) / h)
    return np.column_stack(cols)


def calibrate(model, family, motor_speed, target=None, *, sd=paper.READING_SD, guess=None) -> EnvelopeFit:
    """Fit the level ``F`` and constant ``c`` of ``family`` so that the settled free roll spans ``target``.

    Parameters
    ----------
    model : RollModel
        Held fixed.
    family : str
        A key of :data:`~.families.FAMILIES`.
    motor_speed : float
        [rad/s]; the reported envelope of :data:`~.paper.ENVELOPES` unless ``target`` is given.
    target : (float, float), optional
        Smallest and largest roll angle [rad].
    sd : float
        Reading error of each reported angle [rad] (standard errors scale with it).
    guess : (float, float), optional
        Starting ``(F, c)`` [1/s^2]; default from the harmonic balance of the single frequency.

    Returns
    -------
    EnvelopeFit

    Examples
    --------
    >>> import math
    >>> from shiproll.tank_study import paper_model, calibrate
    >>> fit = calibrate(paper_model(), "single", 2.4)     # doctest: +SKIP
    >>> round(fit.level, 2)                               # doctest: +SKIP
    14.46
    """
    if family not in FAMILIES:
        raise ValueError(f"family={family!r} is not an excitation family of the study; choose one of {list(FAMILIES)}")
    if target is None:
        if motor_speed not in paper.ENVELOPES:
            raise ValueError(f"motor_speed={motor_speed!r} has no reported envelope; choose one of "
                             f"{sorted(paper.ENVELOPES)} or pass target=(smallest, largest) in rad")
        target = paper.ENVELOPES[motor_speed]
    target = np.asarray(target, float)
    sd = positive_float("sd", sd)
    w1 = 2.0 * motor_speed
    if guess is None:
        half, mean = 0.5 * (target[1] - target[0]), 0.5 * (target[1] + target[0])
        f0 = one_term_moment(model, w1, half)
        second = second_component(family, motor_speed)
        if second is not None:
            f0 /= 1.0 + second[1]
        guess = (f0, model.omega_n**2 * mean)

    def residual(x):
        return (settled_envelope(model, family, motor_speed, x[0], x[1]) - target) / sd

    def finite(x):
        r = residual(x)
        return np.where(np.isfinite(r), r, 1e3)

    sol = least_squares(finite, np.asarray(guess, float), bounds=([0.1, -10.0], [100.0, 10.0]), diff_step=1e-5,
                        x_scale=[1.0, 0.1], xtol=1e-10, ftol=1e-10, max_nfev=60)
    jac = _jacobian(residual, sol.x, (1e-3 * sol.x[0], 1e-3))
    if np.all(np.isfinite(jac)) and np.linalg.matrix_rank(jac) == 2:
        cov = np.linalg.inv(jac.T @ jac)
        err = np.sqrt(np.clip(np.diag(cov), 0.0, None))
    else:
        err = np.full(2, np.nan)
    fitted = settled_envelope(model, family, motor_speed, sol.x[0], sol.x[1])
    reached = bool(np.all(np.abs(fitted - target) <= 0.01 * sd))
    msg = (f"{family} at motor speed {motor_speed:g} rad/s: the settled free roll spans "
           f"{math.degrees(fitted[0]):.2f} .. {math.degrees(fitted[1]):.2f} deg" +
           ("" if reached else f", not the reported {math.degrees(target[0]):g} .. {math.degrees(target[1]):g} deg"))
    return EnvelopeFit(family, motor_speed, float(sol.x[0]), float(err[0]), float(sol.x[1]), float(err[1]), target,
                       fitted, reached, msg, {"nfev": int(sol.nfev)})


def simulated_moment(model, omega, half_range, *, bracket=(1.0, 40.0)) -> float:
    """Single-frequency moment [1/s^2] whose settled simulated roll has the half range ``half_range`` [rad]."""

    def gap(m):
        lo, hi = settled_envelope(model, "single", omega / 2.0, m)
        return 0.5 * (hi - lo) - half_range if np.isfinite(hi) else 10.0

    return brentq(gap, *bracket, xtol=1e-6)


def single_frequency_check(model, motor_speed=2.4, half_range=None, harmonics=25) -> dict:
    """The single-frequency moment for a steady roll of ``half_range``: simulated and by harmonic balance.

    Parameters
    ----------
    model : RollModel
    motor_speed : float
        [rad/s]; the moment acts at ``2 motor_speed``.
    half_range : float, optional
        Half the peak-to-peak roll [rad]; default half the reported envelope (56 deg at 2.4 rad/s).
    harmonics : int
        Harmonics of the balance.

    Returns
    -------
    dict
        ``simulated``, ``balance`` (multi-harmonic, the same half range), ``one_term`` (describing function,
        fundamental amplitude ``half_range``) [1/s^2]; ``difference`` (simulated / balance - 1) [1];
        ``balance_sticks`` (whether the balanced motion would stick), ``backbone`` (free undamped roll
        frequency at ``half_range``) [rad/s].

    Examples
    --------
    >>> from shiproll.tank_study import paper_model
    >>> from shiproll.tank_study.envelope import single_frequency_check
    >>> c = single_frequency_check(paper_model())      # doctest: +SKIP
    >>> abs(c["difference"]) < 0.02                   # doctest: +SKIP
    True
    """
    from ..resonance.branches import backbone

    if half_range is None:
        lo, hi = paper.ENVELOPES[motor_speed]
        half_range = 0.5 * (hi - lo)
    w = 2.0 * positive_float("motor_speed", motor_speed)
    hb = balance_moment(model, w, half_range, harmonics=harmonics)
    one = one_term_moment(model, w, half_range)
    sim = simulated_moment(model, w, half_range, bracket=(0.5 * hb.moment, 1.5 * hb.moment))
    return {"simulated": sim, "balance": hb.moment, "one_term": one, "difference": sim / hb.moment - 1.0,
            "balance_sticks": hb.sticks, "balance_harmonics": harmonics, "half_range": half_range,
            "backbone": float(backbone(model, [half_range])[0]), "omega": w}
