"""Calibration of the tank excitation from the reported no-barrier roll envelope.

Grace, Ibrahim & Pilipchuk (2011, Part II) report the no-barrier roll of the tank model at two wave-maker
motor speeds; only the roll range is available here (the records are not):

* motor speed 2.4 rad/s (principal wave 4.8 rad/s plus a reflected component): roll between -54 and 58 deg;
* motor speed 2.8 rad/s (principal wave 5.6 rad/s): roll between -60 and 57 deg.

The model coefficients are the paper's and stay fixed (omega_n 4.2 rad/s, zeta 0.14, a 0.05 1/rad,
M_f 0.84 1/s^2, restoring from the 82 deg capsize angle). What is fitted, per motor speed, is

* ``alpha0``: the effective wave-slope coefficient of the tank's slope model, with the incident wave amplitude held at the
  nominal ``H1`` (only the product ``alpha0 * h`` enters the moment, so the two cannot be told apart);
* ``constant``: a constant moment per unit inertia [1/s^2] for the non-zero mean roll (the paper's
  zero-frequency FFT line).

Two numbers (the largest and the smallest roll angle of the settled, modulated response) determine two
parameters: the fit is exact, so the residual carries no information on the error. The standard errors
come from the Jacobian with the envelope taken as read to ``READING_SD_DEG`` (known variance,
``cov = sigma^2 inv(J^T J)``). The relative phase of the reflected wave hardly moves the envelope extremes,
and its amplitude ratio trades off against ``alpha0`` (two extremes cannot tell them apart), so both are held at
stated values and their influence is reported by :func:`sensitivity` instead of being fitted.

Assumed, because the paper's text was not available to this calibration: the reflected component is
``REFLECTED_OFFSET`` rad/s above the principal wave (the demo's 5.2 rad/s at motor speed 2.4 rad/s), its
amplitude is ``REFLECTION_RATIO`` times the incident one, its phase ``PHASE_DEG``.

Run ``python examples/tank_experiments/calibration.py`` to print the fits.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

import shiproll as sr
from shiproll.identify import _simfit
from shiproll.identify.fitresult import FitResult
from shiproll.model import G_STANDARD

#: the paper's model coefficients (fixed)
OMEGA_N, ZETA, QUADRATIC, COULOMB, CAPSIZE_DEG = 4.2, 0.14, 0.05, 0.84, 82.0
#: reported no-barrier roll ranges [deg]: motor speed [rad/s] -> (min, max)
ENVELOPE_DEG = {2.4: (-54.0, 58.0), 2.8: (-60.0, 57.0)}
#: assumed: the reflected component sits this far above the principal wave [rad/s]
REFLECTED_OFFSET = 0.4
#: assumed: reflected / incident wave amplitude (the demo's 0.05 m / 0.16 m)
REFLECTION_RATIO = 0.3125
#: assumed: phase of the reflected component relative to the incident one [deg]
PHASE_DEG = 60.0
#: nominal incident wave amplitude of the scenario files [m] (alpha0 is fitted against it)
H1 = 0.16
#: reading uncertainty of the reported envelope [deg] (one standard deviation)
READING_SD_DEG = 1.0
#: water depth of the tank [m]
TANK_DEPTH = 0.89
#: settling and measuring time after the build-up, in beat periods of the two wave frequencies
SETTLE_BEATS, MEASURE_BEATS = 2, 4
#: build-up of the waves: excitation scale over the first beats (one beat each), then full
RAMP = (0.5, 0.75, 0.9)
#: deep-water breaking limit of the wave steepness H / lambda (Michell)
BREAKING_STEEPNESS = 0.142


def tank_model() -> sr.RollModel:
    """The paper's tank model (restoring from the 82 deg capsize angle)."""
    return sr.RollModel.from_capsize_angle(OMEGA_N, math.radians(CAPSIZE_DEG), zeta=ZETA,
                                           quadratic_damping=QUADRATIC, coulomb=COULOMB)


def wave_omegas(motor_speed: float, offset: float = REFLECTED_OFFSET) -> tuple[float, float]:
    """Principal wave (twice the motor speed: two strokes a revolution) and reflected-component frequencies [rad/s]."""
    return 2.0 * motor_speed, 2.0 * motor_speed + offset


def beat_period(motor_speed: float, offset: float = REFLECTED_OFFSET) -> float:
    """Modulation (beat) period of the two wave frequencies [s]."""
    w1, w2 = wave_omegas(motor_speed, offset)
    return 2.0 * math.pi / abs(w2 - w1)


def tank_excitation(motor_speed, alpha0, constant=0.0, *, ratio=REFLECTION_RATIO, phase_deg=PHASE_DEG,
                    offset=REFLECTED_OFFSET, h1=H1):
    """Incident + reflected waves plus a constant moment [1/s^2]."""
    w1, w2 = wave_omegas(motor_speed, offset)
    waves = sr.WaveExcitation([sr.WaveComponent(h1, w1), sr.WaveComponent(ratio * h1, w2, math.radians(phase_deg))],
                              alpha0=alpha0)
    return waves + sr.ConstantMoment(constant) if constant else waves


def scaled(excitation_args: dict, scale: float):
    """The excitation of ``excitation_args`` with its wave moment and constant moment scaled by ``scale``."""
    a = dict(excitation_args)
    a["alpha0"] *= scale
    a["constant"] *= scale
    return tank_excitation(**a)


def settled_start(model, excitation_args: dict, ramp=RAMP):
    """Time [s] and state (angle [rad], velocity [rad/s]) after the waves have been built up beat by beat.

    A tank's waves grow over several wave periods; switching the full excitation on at once adds a transient
    that capsizes the model near the largest envelopes (at motor speed 2.8 rad/s within the first second).
    The excitation is therefore raised in stages (``ramp``, one beat each) from rest; each stage starts from
    the state the previous one ended in. ``(t, NaN)`` on a capsize.
    """
    tb = beat_period(excitation_args["motor_speed"], excitation_args.get("offset", REFLECTED_OFFSET))
    t, y = 0.0, (0.0, 0.0)
    for k, scale in enumerate(ramp):
        res = sr.simulate(model, scaled(excitation_args, scale), y0=y, t_span=(t, t + tb), rtol=1e-9, atol=1e-11,
                          max_steps=2_000_000)
        if res.capsized or res.status != 0:
            return t, (math.nan, math.nan)
        t, y = t + tb, (float(res.phi[-1]), float(res.dphi[-1]))
    return t, y


def settled_run(model, excitation_args: dict, beats=SETTLE_BEATS + MEASURE_BEATS, rtol=1e-9):
    """The response over ``beats`` beat periods after the build-up (:func:`settled_start`); None on a capsize."""
    t0, y0 = settled_start(model, excitation_args)
    if not np.isfinite(y0[0]):
        return None
    tb = beat_period(excitation_args["motor_speed"], excitation_args.get("offset", REFLECTED_OFFSET))
    res = sr.simulate(model, tank_excitation(**excitation_args), y0=y0, t_span=(t0, t0 + beats * tb), rtol=rtol,
                      atol=rtol * 1e-2, max_steps=2_000_000)
    return None if res.capsized or res.status != 0 else res


def roll_extremes(model, excitation_args: dict) -> np.ndarray:
    """Smallest and largest roll angle [deg] over the measuring beats of the settled response (NaN on capsize).

    ``t_eval=None`` keeps every step and every event, velocity reversals included, so the extremes are the
    located turning points, not samples. The first ``SETTLE_BEATS`` beats after the build-up are skipped.
    """
    res = settled_run(model, excitation_args)
    if res is None:
        return np.full(2, np.nan)
    tb = beat_period(excitation_args["motor_speed"], excitation_args.get("offset", REFLECTED_OFFSET))
    inside = res.t >= res.t[0] + SETTLE_BEATS * tb
    phi = np.degrees(res.phi[inside])
    return np.array([phi.min(), phi.max()])


def _jacobian(residual, x, steps):
    """Finite-difference Jacobian: central where both sides simulate, else one-sided from the side that does.

    At the capsize boundary a step outward capsizes (NaN); the derivative is then taken on the safe side.
    """
    r0 = residual(x)
    cols = []
    for j, h in enumerate(steps):
        up, dn = np.array(x, dtype=float), np.array(x, dtype=float)
        up[j] += h
        dn[j] -= h
        ru, rd = residual(up), residual(dn)
        if np.all(np.isfinite(ru)) and np.all(np.isfinite(rd)):
            cols.append((ru - rd) / (2.0 * h))
        elif np.all(np.isfinite(rd)):
            cols.append((r0 - rd) / h)
        else:
            cols.append((ru - r0) / h)
    return np.column_stack(cols)


@dataclass(kw_only=True)
class CalibrationFit(FitResult):
    """A :class:`~shiproll.identify.FitResult` of the envelope calibration, with what it stands for physically.

    Attributes
    ----------
    motor_speed : float
        Wave-maker motor speed [rad/s].
    excitation : Excitation
        The calibrated excitation (waves + constant moment).
    excitation_args : dict
        The keyword arguments of :func:`tank_excitation` that build it.
    target_deg, fitted_deg : ndarray
        Reported and simulated (min, max) roll [deg].
    physical : dict
        Incident moment amplitude [1/s^2], the wave slope and wave height it stands for with ``alpha0 = 1``
        (deep water and the 0.89 m deep tank), with standard errors.
    """

    motor_speed: float
    excitation: object = field(repr=False)
    excitation_args: dict = field(default_factory=dict)
    target_deg: np.ndarray
    fitted_deg: np.ndarray
    physical: dict = field(default_factory=dict)


def _finite_depth_wavenumber(omega, depth, g=G_STANDARD):
    """``omega^2 = g k tanh(k d)`` solved for ``k`` [1/m] (Newton from the deep-water value)."""
    k = omega**2 / g
    for _ in range(50):
        f = g * k * math.tanh(k * depth) - omega**2
        df = g * math.tanh(k * depth) + g * k * depth / math.cosh(k * depth) ** 2
        k -= f / df
    return k


def physical_meaning(motor_speed, alpha0, alpha0_err, h1=H1, offset=REFLECTED_OFFSET, ratio=REFLECTION_RATIO) -> dict:
    """What the fitted ``alpha0 * h1`` stands for: moment amplitude, wave slope, wave height, steepness.

    The tank's slope moment is ``alpha0 omega_n^2 (pi h / lambda)``; ``pi h / lambda`` is the largest slope of a
    deep-water wave of height ``h``. With ``alpha0 = 1`` (the wave slope acting in full) the fitted product
    is therefore a wave of height ``alpha0 * h1`` [m] and slope amplitude ``alpha0 pi h1 / lambda`` [rad]; in
    the 0.89 m deep tank the wave of that slope is ``H = slope * lambda_d / pi`` high.
    """
    g = G_STANDARD
    w1, _ = wave_omegas(motor_speed, offset)
    lam = 2.0 * math.pi * g / w1**2
    k_d = _finite_depth_wavenumber(w1, TANK_DEPTH, g)
    lam_d = 2.0 * math.pi / k_d
    rel = alpha0_err / alpha0
    slope = alpha0 * math.pi * h1 / lam
    moment = OMEGA_N**2 * slope
    height_d = slope * lam_d / math.pi
    limit = BREAKING_STEEPNESS * math.tanh(k_d * TANK_DEPTH)
    w2 = wave_omegas(motor_speed, offset)[1]
    reflected = moment * ratio * (w2 / w1) ** 2
    return {
        "incident_moment": (moment, rel * moment, "1/s^2"),
        "reflected_moment": (reflected, rel * reflected, "1/s^2"),
        "wave_slope": (slope, rel * slope, "rad"),
        "wave_slope_deg": (math.degrees(slope), rel * math.degrees(slope), "deg"),
        "wave_height_deep": (alpha0 * h1, rel * alpha0 * h1, "m"),
        "wave_height_tank": (height_d, rel * height_d, "m"),
        "wavelength_tank": (lam_d, 0.0, "m"),
        "steepness": (height_d / lam_d, rel * height_d / lam_d, "1"),
        "breaking_steepness": (limit, 0.0, "1"),
        "breaking_slope_deg": (math.degrees(math.pi * limit), 0.0, "deg"),
        # the alpha0 that the steepest (breaking) wave of the tank would need for the same moment
        "alpha0_at_breaking": ((height_d / lam_d) / limit, rel * (height_d / lam_d) / limit, "1"),
    }


def calibrate(motor_speed: float, *, ratio=REFLECTION_RATIO, phase_deg=PHASE_DEG, offset=REFLECTED_OFFSET,
              x0=(3.5, 0.0), max_nfev=60) -> CalibrationFit:
    """Fit ``alpha0`` and the constant moment so that the settled no-barrier roll spans the reported range.

    Parameters
    ----------
    motor_speed : float
        Wave-maker motor speed [rad/s]; 2.4 or 2.8 (the keys of :data:`ENVELOPE_DEG`).
    ratio, phase_deg, offset : float
        Reflected / incident amplitude, phase [deg] and frequency offset [rad/s] of the reflected wave (held).
    x0 : (float, float)
        Starting ``alpha0`` [1] and constant moment [1/s^2].
    max_nfev : int
        Budget of simulations of the least-squares solver.

    Returns
    -------
    CalibrationFit
    """
    if motor_speed not in ENVELOPE_DEG:
        raise ValueError(f"motor_speed={motor_speed!r} has no reported envelope; choose one of {sorted(ENVELOPE_DEG)}")
    model = tank_model()
    target = np.array(ENVELOPE_DEG[motor_speed])
    held = dict(motor_speed=motor_speed, ratio=ratio, phase_deg=phase_deg, offset=offset)

    def residual(x):
        return (roll_extremes(model, {**held, "alpha0": x[0], "constant": x[1]}) - target) / READING_SD_DEG

    names = ["alpha0", "constant"]
    lower, upper = np.array([0.1, -5.0]), np.array([20.0, 5.0])
    sol = _simfit.least_squares_fit(residual, x0, lower, upper, max_nfev=max_nfev, diff_step=1e-5)
    jac = _jacobian(residual, sol.x, steps=(1e-3 * sol.x[0], 1e-3))
    # known variance: the residuals are already in units of the reading uncertainty
    cov = np.linalg.inv(jac.T @ jac) if np.linalg.matrix_rank(jac) == jac.shape[1] else np.full((2, 2), np.nan)
    err = np.sqrt(np.clip(np.diag(cov), 0.0, None))
    args = {**held, "alpha0": float(sol.x[0]), "constant": float(sol.x[1])}
    exc = tank_excitation(**args)
    fitted = roll_extremes(model, args)
    reached = bool(np.all(np.abs(fitted - target) <= 0.5))
    note = ("" if reached else
            f"; the reported range is not reached: a larger excitation capsizes the model, so the fit stops at the "
            f"capsize boundary with ({fitted[0]:.2f}, {fitted[1]:.2f}) deg and its errors are one-sided estimates")
    w1, w2 = wave_omegas(motor_speed, offset)
    fixed = {"h1": H1, "reflection_ratio": ratio, "reflected_phase_deg": phase_deg, "omega_1": w1, "omega_2": w2}
    units = {"alpha0": "1", "constant": "1/s^2", "h1": "m", "reflection_ratio": "1", "reflected_phase_deg": "deg",
             "omega_1": "rad/s", "omega_2": "rad/s"}
    return CalibrationFit(
        method=f"tank envelope, motor speed {motor_speed:g} rad/s", var_names=names,
        params={**dict(zip(names, map(float, sol.x))), **fixed},
        stderr={**dict(zip(names, map(float, err))), **{k: 0.0 for k in fixed}},
        init_params=dict(zip(names, map(float, x0))), units=units, covar=cov,
        residual=-np.asarray(sol.fun, dtype=float) * READING_SD_DEG, ndata=2, nvarys=2, nfev=int(sol.nfev),
        success=bool(sol.success) and bool(np.all(np.isfinite(fitted))),
        message=(f"{sol.message.rstrip('.')}; two envelope values, two parameters: standard errors from the "
                 f"Jacobian with the envelope read to {READING_SD_DEG:g} deg{note}"),
        motor_speed=motor_speed, excitation=exc, excitation_args=args, target_deg=target, fitted_deg=fitted,
        physical=physical_meaning(motor_speed, float(sol.x[0]), float(err[0]), offset=offset, ratio=ratio),
    )


def single_frequency_moment(motor_speed: float, amplitude_deg: float = 55.0) -> float:
    """Harmonic moment amplitude [1/s^2] at the principal wave frequency alone giving ``amplitude_deg`` of roll.

    The rough harmonic-balance check (about 13-15 1/s^2 at 4.8 rad/s for 55 deg), by bisection on the settled
    half range of the response.
    """
    from scipy.optimize import brentq

    model = tank_model()
    w = 2.0 * motor_speed
    T = 2.0 * math.pi / w

    def half_range(m0):
        # built up like the waves: half, three quarters, then the full moment
        t, y = 0.0, (0.0, 0.0)
        for scale in (0.5, 0.75, 1.0):
            res = sr.simulate(model, sr.HarmonicMoment(scale * m0, w), y0=y, t_span=(t, t + 20 * T), rtol=1e-9,
                              atol=1e-11)
            if res.capsized:
                return 180.0  # a capsize counts as too much
            t, y = t + 20 * T, (res.phi[-1], res.dphi[-1])
        late = res.t >= t - 8 * T
        return 0.5 * float(np.degrees(np.ptp(res.phi[late]))) - amplitude_deg

    return brentq(half_range, 1.0, 25.0, xtol=1e-4)


def sensitivity(motor_speed: float, ratios=(0.2, 0.3125, 0.4), phases_deg=(0.0, 15.0, 60.0)) -> list[dict]:
    """Fitted ``alpha0`` and constant when the held reflected-wave ratio and phase take other values."""
    rows = []
    for r in ratios:
        for p in phases_deg:
            fit = calibrate(motor_speed, ratio=r, phase_deg=p)
            rows.append({"ratio": r, "phase_deg": p, "alpha0": fit.params["alpha0"],
                         "constant": fit.params["constant"], "success": fit.success})
    return rows


def main():
    for speed in sorted(ENVELOPE_DEG):
        fit = calibrate(speed)
        print(fit.report())
        print(f"    target (min, max) = {fit.target_deg} deg, fitted = {np.round(fit.fitted_deg, 2)} deg")
        for key, (v, e, unit) in fit.physical.items():
            print(f"    {key:20s} = {v:.4g} +/- {e:.2g} [{unit}]")
        print(f"    single {2 * speed:g} rad/s moment for 55 deg: {single_frequency_moment(speed):.2f} 1/s^2")
        sudden = sr.simulate(tank_model(), fit.excitation, y0=(0.0, 0.0), t_span=(0.0, 60.0))
        print(f"    the fitted waves switched on at once from rest: {sudden.message}")
        print()


if __name__ == "__main__":
    main()
