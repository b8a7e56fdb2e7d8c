"""Free-decay identification: release, offset, damped period, equivalent damping, simulation fit."""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field

import numpy as np
import xarray as xr
from scipy.optimize import lsq_linear

from .._metadata import attrs
from .._validation import finite_array, finite_float, tolerance, ShiprollWarning
from ..model import RollModel
from . import _peaks, _simfit
from .decay_start import _check_record, _locate, find_release
from .decay_window import LeftOut, ResidualCheck, free_decay_end, residual_structure
from .fitresult import FitResult, from_least_squares, from_linear

__all__ = ["roll_decay", "DecayFit", "PARTS"]

#: Damping parts of ``zeta_eq(A)``: name -> (model parameter, regressor given A and omega_n).
PARTS = {
    "linear": ("zeta", lambda a, w: np.ones_like(a)),
    "quadratic": ("quadratic_damping", lambda a, w: 4.0 * a / (3.0 * math.pi)),
    "cubic": ("cubic_damping", lambda a, w: 3.0 * w * a**2 / 8.0),
    "coulomb": ("coulomb", lambda a, w: 2.0 / (math.pi * w**2 * a)),
}
_NUISANCE_UNITS = {"offset": "rad", "release_angle": "rad", "release_time": "s"}


@dataclass(kw_only=True)
class DecayFit(FitResult):
    """Result of :func:`roll_decay`: a :class:`FitResult` plus the identified model and the record pieces.

    Attributes
    ----------
    model : RollModel
        The identified model, ready for :func:`shiproll.simulate`.
    t, data, best_fit : ndarray
        Times of the fitted samples [s], the measured roll there and the fitted roll [rad] (offset included).
    offset : float
        Equilibrium angle of the record [rad]; ``release_time`` [s] and ``release_angle`` [rad, from the
        offset] say where the free decay starts.
    peaks : xarray.Dataset
        Along ``half_cycle``: ``peak_time``, ``peak_angle``, ``roll_amplitude`` (mean of the two peaks
        bounding the half cycle) and ``equivalent_damping_ratio``.
    equivalent : FitResult
        The linear fit of ``zeta_eq(A)`` that started the simulation fit.
    left_out : tuple of LeftOut
        The parts of the record the fit did not use, each with ``start``, ``stop`` [s] and ``reason``: before
        the release, after the end of the free decay (a push, a disturbance, the noise floor; a further
        release is named), after ``t_end``. The same sentences are in ``notes`` and in :meth:`report`.
    free_end : float
        Last time of the free decay used [s].
    residual_check : ResidualCheck or None
        Runs test and lag-one autocorrelation of the residual; ``structured`` is True when the residual is
        not noise (a warning is issued then).

    Examples
    --------
    >>> import math, numpy as np, shiproll as sr
    >>> truth = sr.RollModel(2.5, zeta=0.01, quadratic_damping=0.1)
    >>> t = np.arange(0.0, 40.0, 0.01)
    >>> phi = sr.simulate(truth, y0=(0.17, 0.0), t_span=(0.0, 40.0), t_eval=t).phi
    >>> fit = sr.identify.roll_decay(t, phi, fit_offset=False)
    >>> fit.release_kind, round(fit.release_angle, 4), fit.peaks.sizes["half_cycle"]
    ('peak', 0.17, 31)
    >>> round(float(fit.equivalent_damping_ratio(math.radians(5))), 5)   # zeta + (4 / 3 pi) 0.1 (5 deg in rad)
    0.0137
    >>> res = sr.simulate(fit.model, y0=(0.17, 0.0), t_span=(0.0, 10.0))   # the model is ready to simulate
    """

    model: RollModel
    t: np.ndarray = field(repr=False)
    data: np.ndarray = field(repr=False)
    best_fit: np.ndarray = field(repr=False)
    offset: float
    release_time: float
    release_angle: float
    release_kind: str
    damped_omega: float
    peaks: xr.Dataset = field(repr=False)
    equivalent: FitResult = field(repr=False)
    left_out: tuple = ()
    free_end: float = math.nan
    residual_check: ResidualCheck | None = None

    def equivalent_damping_ratio(self, amplitude) -> np.ndarray:
        """Equivalent linear damping ratio of the identified model at roll amplitude(s) ``amplitude`` [rad]:
        ``zeta + (4 / (3 pi)) a A + (3/8) b3 omega_n A^2 + 2 M_f / (pi omega_n^2 A)``."""
        a = np.asarray(finite_array("amplitude", np.atleast_1d(amplitude)), dtype=float)
        if (a <= 0).any():
            raise ValueError("amplitude must be positive (a roll amplitude in rad)")
        m, w = self.model, self.model.omega_n
        out = (m.zeta + 4.0 * m.quadratic_damping * a / (3.0 * math.pi) + 3.0 * w * m.cubic_damping * a**2 / 8.0
               + 2.0 * m.coulomb / (math.pi * w**2 * a))
        return out if np.ndim(amplitude) else float(out[0])

    def predict(self, t, release_angle=None, release_time=None, offset=None) -> np.ndarray:
        """Roll [rad] of the identified model at times ``t`` [s], released at rest from ``release_angle``
        (from the offset) at ``release_time``; by default the fitted release and offset."""
        t = finite_array("t", t)
        t0 = self.release_time if release_time is None else finite_float("release_time", release_time)
        a0 = self.release_angle if release_angle is None else finite_float("release_angle", release_angle)
        off = self.offset if offset is None else finite_float("offset", offset)
        keep = t >= t0
        out = np.full(t.size, off + a0)
        if keep.any():
            out[keep] = off + _simfit.run(self.model, None, None, t[keep], t0, (a0, 0.0), 1e-10)
        return out

    def compare_with(self, t, phi, cycles=None, *, offset="peaks"):
        """Predict another decay record (a repeat run) from its own release and compare.

        The release and offset of ``(t, phi)`` are found as in :func:`find_release`; the identified model is
        released at rest from that angle at that time, and :func:`shiproll.identify.compare` scores the
        prediction from the release on, over ``cycles`` cycles when given (all the record otherwise).

        Returns
        -------
        Comparison
            With ``start`` (the :class:`DecayStart` of the record) added in its ``info``.
        """
        from .comparison import compare

        start = find_release(t, phi, offset=offset)
        t = np.asarray(t, dtype=float)
        phi = np.asarray(phi, dtype=float)
        keep = t >= start.time
        if cycles is not None:
            keep &= t <= start.time + (finite_float("cycles", cycles) + 0.25) * 2.0 * math.pi / self.damped_omega
        pred = self.predict(t[keep], release_angle=start.angle, release_time=start.time, offset=start.offset)
        out = compare(t[keep], phi[keep], pred, cycles=cycles, centre=start.offset)
        out.info["start"] = start
        return out

    def plot(self, ax=None, title=None):
        """Measured against fitted roll (see :func:`shiproll.plotting.records.overlay`); returns the figure."""
        from ..plotting.records import overlay

        return overlay(self.t, self.data, self.best_fit, ax=ax, labels=("measured", "identified model"),
                       title=title)


def _check_parts(parts):
    if isinstance(parts, str):
        parts = (parts,)
    parts = tuple(parts)
    bad = [p for p in parts if p not in PARTS]
    if not parts or bad or len(set(parts)) != len(parts):
        raise ValueError(f"parts={parts!r} is not a choice of {', '.join(PARTS)} (each once); "
                         "e.g. parts=('linear', 'quadratic')")
    return parts


def _peaks_table(tp, vp, amean, zeq):
    n = amean.size
    return xr.Dataset(
        {"peak_time": ("half_cycle", tp[:n], attrs("peak_time")),
         "peak_angle": ("half_cycle", vp[:n], attrs("peak_angle")),
         "roll_amplitude": ("half_cycle", amean, attrs("roll_amplitude")),
         "equivalent_damping_ratio": ("half_cycle", zeq, attrs("equivalent_damping_ratio"))},
        coords={"half_cycle": ("half_cycle", np.arange(n), attrs("half_cycle"))},
    )


def _stage_one(amean, zeq, omega, parts):
    """Linear least squares of ``zeta_eq(A)`` on the chosen parts, coefficients kept >= 0."""
    names = [PARTS[p][0] for p in parts]
    design = np.column_stack([PARTS[p][1](amean, omega) for p in parts])
    coef = lsq_linear(design, zeq, bounds=(0.0, np.inf)).x
    units = {n: _simfit.MODEL_UNITS[n] for n in names}
    return from_linear(FitResult, design, zeq, coef, names, method="equivalent damping zeta_eq(A)", units=units,
                       message="linear least squares of the equivalent damping ratio per half cycle")


def roll_decay(t, phi, *, parts=("linear", "quadratic"), restoring="linear", offset="peaks", release=None,
               refine=True, fit_offset=True, min_amplitude=None, t_end=None, rtol=1e-10,
               max_nfev=None) -> DecayFit:
    """Identify the roll model from a free-decay record.

    1. The release is found (the model held at a heel and let go, or pushed and let go at its first peak;
       the part before is at rest) and the offset removed (``offset``).
    2. The extrema of each half cycle are refined by local fits; the damped period comes from their times,
       the natural frequency ``omega_n = omega_d / sqrt(1 - zeta^2)``.
    3. The equivalent damping ratio of each half cycle, ``zeta_eq = d / sqrt(pi^2 + d^2)`` with ``d`` the log
       decrement of successive peaks, is fitted at the mean amplitude ``A`` by linear least squares (coefficients
       >= 0) to ``zeta_eq(A) = zeta + (4 / (3 pi)) a A + (3/8) b3 omega_n A^2 + 2 M_f / (pi omega_n^2 A)``
       using the ``parts`` asked for.
    4. With ``refine`` the simulated decay (:func:`shiproll.simulate` at the record times) is fitted to the
       record by bounded least squares; the release time and angle and the offset are fitted along with the
       model. Standard errors come from the Jacobian, ``cov = inv(J^T J) s^2``.

    Parameters
    ----------
    t : array_like, shape (n,)
        Times [s], uniformly sampled.
    phi : array_like, shape (n,)
        Roll angle [rad].
    parts : sequence of {"linear", "quadratic", "cubic", "coulomb"}
        Damping terms fitted: ``zeta``, ``quadratic_damping`` [1/rad], ``cubic_damping`` [s/rad^2],
        ``coulomb`` [1/s^2]; the others stay 0.
    restoring : {"linear", "cubic"}
        ``"cubic"`` also fits ``restoring_3`` [1/(s^2 rad^2)] (the period changing with amplitude).
    offset : {"peaks", "tail"} or float
        Equilibrium angle: from the alternating peaks, the mean of the last tenth of the record, or given [rad].
    release : float, optional
        Release time [s]; found from the record when None.
    refine : bool
        Fit the simulated decay (step 4); False returns the result of step 3.
    fit_offset : bool
        Let the offset vary in step 4.
    min_amplitude : float, optional
        Peaks below this [rad] are not used in steps 2-3 (default ``max(0.02 A0, 10 noise)``).
    t_end : float, optional
        Last time used [s].
    rtol : float
        Relative tolerance of the simulations in step 4.
    max_nfev : int, optional
        Budget of simulations in step 4.

    Returns
    -------
    DecayFit
        ``params`` / ``stderr`` by name (``omega_n``, ``zeta``, ``quadratic_damping``, ... and ``offset``,
        ``release_angle``, ``release_time``), ``model``, ``report()``, ``peaks``, ``plot()``.

    Examples
    --------
    >>> import numpy as np, shiproll as sr
    >>> truth = sr.RollModel(2.5, zeta=0.01, quadratic_damping=0.1)
    >>> t = np.arange(0.0, 40.0, 0.01)
    >>> phi = sr.simulate(truth, y0=(0.17, 0.0), t_span=(0.0, 40.0), t_eval=t).phi
    >>> fit = sr.identify.roll_decay(t, phi, fit_offset=False)
    >>> round(fit.params["omega_n"], 4), round(fit.params["quadratic_damping"], 3)
    (2.5, 0.1)
    """
    t, phi = _check_record(t, phi)
    parts = _check_parts(parts)
    rtol = tolerance("rtol", rtol, smallest=1e-15)
    if restoring not in ("linear", "cubic"):
        raise ValueError(f"restoring={restoring!r} is not known; use 'linear' or 'cubic'")
    if isinstance(offset, str) and offset not in ("peaks", "tail"):
        raise ValueError(f"offset={offset!r} is not known; use 'peaks', 'tail' or an angle in rad")
    if t_end is not None:
        keep = t <= finite_float("t_end", t_end)
        if keep.sum() < 20:
            raise ValueError(f"t_end={t_end} s leaves {int(keep.sum())} samples; give a later t_end")
        t, phi = t[keep], phi[keep]
    t_record_end = float(t[-1])
    off, rel, tp, vp, sigma = _locate(t, phi, offset, release, min_amplitude)
    left_out, stop = _window(t, phi - off, rel, tp, vp, sigma, min_amplitude, t_end, t_record_end)
    tp, vp = tp[tp <= stop + 1e-12], vp[tp <= stop + 1e-12]
    if tp.size < 4:
        raise ValueError(f"the record holds {tp.size} peak(s) after the release at t={rel.time:.4g} s, a decay fit "
                         "needs at least 4; pass a longer record or a lower min_amplitude")
    slope = np.polyfit(np.arange(tp.size), tp, 1)[0]
    omega_d = math.pi / slope
    amean, zeq = _peaks.equivalent_damping(vp)
    omega_n = omega_d
    for _ in range(3):
        eq = _stage_one(amean, zeq, omega_n, parts)
        zeta_mean = float(np.mean([sum(eq.params[PARTS[p][0]] * PARTS[p][1](np.array([a]), omega_n)[0]
                                       for p in parts) for a in amean]))
        omega_n = omega_d / math.sqrt(max(1.0 - zeta_mean**2, 1e-6))
    start = {"omega_n": omega_n, **{PARTS[p][0]: eq.params[PARTS[p][0]] for p in parts}}
    if restoring == "cubic":
        w_half = math.pi / np.diff(tp) / math.sqrt(max(1.0 - zeta_mean**2, 1e-6))
        c = np.polyfit(amean**2, w_half**2, 1)
        start["restoring_3"] = float(c[0] / 0.75)
    peaks = _peaks_table(tp, vp, amean, zeq)
    i0 = rel.index
    i1 = int(np.searchsorted(t, stop, side="right"))
    tt, data = t[i0:i1], phi[i0:i1]
    common = dict(offset=off, release_time=rel.time, release_angle=rel.angle, release_kind=rel.kind,
                  damped_omega=omega_d, peaks=peaks, equivalent=eq, left_out=tuple(left_out),
                  free_end=float(tt[-1]), notes=[str(x) for x in left_out])
    if not refine:
        model = _simfit.apply(RollModel(omega_n), start)
        pred = off + _simfit.run(model, None, None, tt, rel.time, (rel.angle, 0.0), rtol)
        units = {**{n: _simfit.MODEL_UNITS[n] for n in start}, **_NUISANCE_UNITS}
        params = {**start, "offset": off, "release_angle": rel.angle, "release_time": rel.time}
        stderr = {k: eq.stderr.get(k, 0.0) for k in params}
        return DecayFit(method="roll_decay", var_names=list(eq.var_names), params=params, stderr=stderr,
                        init_params=dict(eq.init_params), units=units, covar=eq.covar, residual=eq.residual,
                        ndata=eq.ndata, nvarys=eq.nvarys, nfev=1, success=True,
                        message="equivalent-damping estimate from the peaks, not refined by simulation",
                        model=model, t=tt, data=data, best_fit=pred, **common)
    fit = _refine(tt, data, start, rel, off, fit_offset, rtol, max_nfev, omega_d, common)
    check = residual_structure(fit.data - fit.best_fit, sigma)
    fit.residual_check = check
    amp = np.abs(peaks.roll_amplitude.values)
    fit.notes.append(f"damping law fitted over roll amplitudes {math.degrees(amp.max()):.3g} to "
                     f"{math.degrees(amp.min()):.3g} deg ({amp.size} half cycles); outside them it is extrapolated")
    if check.structured:
        hint = ("try restoring='cubic' or other damping parts" if restoring == "linear"
                else "try other damping parts or a shorter record")
        fit.notes.append(check.sentence(hint))
        warnings.warn(check.sentence(hint), ShiprollWarning, stacklevel=2)
    return fit


def _window(t, y, rel, tp, vp, sigma, min_amplitude, t_end, t_record_end):
    """The parts of the record left out of the fit and the last time of the free decay used [s]."""
    left = []
    if rel.time > t[0] + 1e-9:
        left.append(LeftOut(float(t[0]), float(rel.time), f"before the release ({rel.kind})"))
    k_end, why = free_decay_end(tp, vp, sigma)
    half = float(np.median(np.diff(tp))) if tp.size > 1 else float(t[-1] - t[0])
    stop = float(t[-1])
    if why is not None:
        stop = float(tp[k_end])
        after = np.flatnonzero(t > stop + half)
        if after.size > 10:
            rest = np.abs(y[after])
            if rest.max() > 0.5 * abs(rel.angle):
                j = after[int(np.argmax(rest))]
                why += (f"; a further release follows (up to {math.degrees(y[j]):+.3g} deg at t = {t[j]:.2f} s), "
                        "pass release= and t_end= to fit it on its own")
    elif tp[-1] + 1.5 * half < t[-1]:
        stop = float(tp[-1] + half)
        floor = max(0.02 * abs(rel.angle), 10.0 * sigma) if min_amplitude is None else float(min_amplitude)
        why = (f"the roll amplitude falls below {math.degrees(floor):.3g} deg (min_amplitude; by default 2 % of "
               "the release angle or 10 times the noise level)")
    if why is not None and stop < t[-1]:
        left.append(LeftOut(stop, float(t[-1]), why))
    if t_end is not None and t[-1] < t_record_end:
        left.append(LeftOut(float(t[-1]), t_record_end, f"after t_end = {float(t_end):g} s"))
    return left, stop


def _refine(tt, data, start, rel, off, fit_offset, rtol, max_nfev, omega_d, common):
    names = list(start) + (["offset"] if fit_offset else []) + ["release_angle", "release_time"]
    x0 = [*start.values(), *([off] if fit_offset else []), rel.angle, rel.time]
    period = 2.0 * math.pi / omega_d
    lower = np.array([0.0 if n in _simfit.NONNEGATIVE or n == "omega_n" else -np.inf for n in names])
    upper = np.full(len(names), np.inf)
    lower[-1], upper[-1] = rel.time - 0.1 * period, rel.latest
    base = RollModel(start["omega_n"])

    def residual(x):
        v = dict(zip(names, x))
        model = _simfit.apply(base, {k: v[k] for k in start})
        o = v.get("offset", off)
        return o + _simfit.run(model, None, None, tt, v["release_time"], (v["release_angle"], 0.0), rtol) - data

    sol = _simfit.least_squares_fit(residual, x0, lower, upper, max_nfev=max_nfev)
    values = dict(zip(names, map(float, sol.x)))
    model = _simfit.apply(base, {k: values[k] for k in start})
    units = {**{n: _simfit.MODEL_UNITS[n] for n in start}, **_NUISANCE_UNITS}
    fixed = {} if fit_offset else {"offset": off}
    common = {**common, "offset": values.get("offset", off), "release_time": values["release_time"],
              "release_angle": values["release_angle"]}
    msg = f"simulation fit of the free decay: {sol.message.rstrip('.')}"
    return from_least_squares(DecayFit, sol, names, x0, method="roll_decay", units=units, fixed=fixed, message=msg,
                              model=model, t=tt, data=data, best_fit=data + sol.fun, **common)
