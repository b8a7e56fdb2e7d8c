"""Forced roll: chosen coefficients fitted between simulated roll under the identified waves and the record."""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field, replace

import numpy as np

from .._validation import finite_array, ShiprollWarning
from ..barrier import Barrier
from ..excitation import Excitation, WaveComponent, WaveExcitation
from ..model import RollModel
from . import _checks, _simfit
from ._peaks import noise_level
from .decay_window import LeftOut, residual_structure
from .fitresult import FitResult, from_least_squares
from .waves import WaveFit

__all__ = ["forced", "ForcedFit", "FORCED_PARAMS"]

#: What :func:`forced` can fit: model parameters, the wave-slope coefficient and the initial state.
FORCED_PARAMS = {**_simfit.MODEL_UNITS, "alpha0": "1"}
_STATE_UNITS = {"initial_angle": "rad", "initial_velocity": "rad/s"}


@dataclass(kw_only=True)
class ForcedFit(FitResult):
    """A :class:`FitResult` of a forced-roll record with the fitted ``model`` and ``excitation``.

    Attributes
    ----------
    model : RollModel
        The model with the fitted coefficients.
    excitation : Excitation
        The excitation used (``alpha0`` replaced when fitted).
    barrier : Barrier or None
    t, data, best_fit : ndarray
        Times [s], measured and simulated roll angle [rad].
    y0 : tuple
        Initial angle [rad] and velocity [rad/s] of the simulation (fitted unless given).
    stderr_roll, stderr_waves : dict
        The parts of ``stderr`` due to the noise of the roll record and, when the excitation came as a
        :class:`WaveFit`, to the uncertainty of the wave components (``stderr`` combines both).

    Examples
    --------
    >>> import numpy as np, shiproll as sr
    >>> truth = sr.RollModel(4.2, zeta=0.05, quadratic_damping=0.3)
    >>> waves = sr.WaveExcitation([sr.WaveComponent(0.05, 4.0)])
    >>> t = np.arange(0.0, 10.0, 0.01)
    >>> phi = sr.simulate(truth, waves, y0=(0.0, 0.0), t_span=(0.0, 10.0), t_eval=t).phi
    >>> fit = sr.identify.forced(t, phi, waves, truth.with_params(quadratic_damping=0.1),
    ...                          params=("quadratic_damping",), y0=(0.0, 0.0))
    >>> fit.var_names, round(fit.model.quadratic_damping, 4), fit.y0, fit.barrier
    (['quadratic_damping'], 0.3, (0.0, 0.0), None)
    >>> bool(np.max(np.abs(fit.best_fit - fit.data)) < 1e-8)   # rad
    True
    """

    model: RollModel
    excitation: Excitation
    barrier: Barrier | None
    t: np.ndarray = field(repr=False)
    data: np.ndarray = field(repr=False)
    best_fit: np.ndarray = field(repr=False)
    y0: tuple
    stderr_roll: dict = field(default_factory=dict)
    stderr_waves: dict = field(default_factory=dict)
    left_out: tuple = ()
    residual_check: object = None

    def plot(self, ax=None, title=None):
        """Measured against simulated roll (:func:`shiproll.plotting.records.overlay`); returns the figure."""
        from ..plotting.records import overlay

        return overlay(self.t, self.data, self.best_fit, ax=ax, labels=("measured", "fitted model"), title=title)


def _bounds(names, bounds):
    bounds = dict(bounds or {})
    stray = [k for k in bounds if k not in names]
    if stray:
        raise ValueError(f"bounds names {stray[0]!r}, which is not fitted here ({', '.join(names)}); "
                         "give bounds only for the fitted parameters")
    lower, upper = [], []
    for n in names:
        lo_default = 0.0 if n in _simfit.NONNEGATIVE or n in ("omega_n", "alpha0") else -np.inf
        lo, hi = bounds.get(n, (lo_default, np.inf))
        lo, hi = float(lo), float(hi)
        if not lo < hi:
            raise ValueError(f"bounds for {n} must be (lower, upper) with lower < upper, got ({lo}, {hi})")
        lower.append(lo)
        upper.append(hi)
    return np.array(lower), np.array(upper)


def _quiet_ends(t, phi, y0_given):
    """Index range of the record where the roll responds, and the quiet lead-in and tail left out.

    The envelope is the running largest excursion from the median over one dominant period (trailing for
    the lead-in, leading for the tail); the lead-in ends where it first reaches 10 % of its median over the
    middle half of the record, the tail starts where it last does. Parts shorter than a period are kept.
    """
    y = phi - np.median(phi)
    n = y.size
    spec = np.abs(np.fft.rfft((y - y.mean()) * np.hanning(n)))
    freq = np.fft.rfftfreq(n, float(np.median(np.diff(t))))
    k = int(np.argmax(spec[1:])) + 1
    w = int(min(max(round(1.0 / freq[k] / np.median(np.diff(t))), 3), n // 4 or 1))
    a = np.abs(y)
    pad = np.concatenate([np.zeros(w - 1), a])
    trailing = np.lib.stride_tricks.sliding_window_view(pad, w).max(axis=1)
    leading = np.lib.stride_tricks.sliding_window_view(np.concatenate([a, np.zeros(w - 1)]), w).max(axis=1)
    ref = float(np.median(trailing[n // 4: 3 * n // 4]))
    level = max(0.1 * ref, 10.0 * noise_level(phi))
    on = np.flatnonzero(trailing >= level)
    off = np.flatnonzero(leading >= level)
    i0 = int(on[0]) if on.size and not y0_given else 0
    i1 = int(off[-1]) + 1 if off.size else n
    left = []
    if i0 < w:
        i0 = 0
    elif i0 > 0:
        left.append(LeftOut(float(t[0]), float(t[i0]), f"a quiet lead-in (the roll below {math.degrees(level):.3g} "
                                                          "deg, 10 % of its steady level: the waves had not come)"))
    if n - i1 < w:
        i1 = n
    else:
        left.append(LeftOut(float(t[i1 - 1]), float(t[-1]), f"a quiet tail (the roll below {math.degrees(level):.3g} "
                                                             "deg, 10 % of its steady level: the waves had stopped)"))
    return i0, i1, left


def forced(t, phi, excitation, model, params=("quadratic_damping", "coulomb"), *, bounds=None, barrier=None,
           y0=None, rtol=1e-8, max_nfev=None, window="auto") -> ForcedFit:
    """Fit chosen coefficients so that the simulated roll under ``excitation`` matches a measured record.

    Each trial simulates ``model`` (with the trial coefficients) under ``excitation`` (e.g. the waves of
    :func:`wave_components`) from ``t[0]`` at the record times, and the roll-angle differences are
    minimised by bounded least squares. Standard errors come from the Jacobian, ``cov = inv(J^T J) s^2``.

    Parameters
    ----------
    t : array_like, shape (n,)
        Times [s] (strictly increasing), on the clock of the excitation.
    phi : array_like, shape (n,)
        Measured roll angle [rad].
    excitation : Excitation or WaveFit
        The roll excitation, e.g. ``sr.identify.wave_components(t, eta).excitation()``. Given the
        :class:`WaveFit` itself, its waves are used (``alpha0 = 1`` unless fitted) and the uncertainty of the
        wave components is propagated into ``stderr`` (``stderr_waves``) besides that of the roll noise.
    model : RollModel
        Starting model; the coefficients not in ``params`` stay as they are.
    params : sequence of str
        Fitted names: ``omega_n``, ``zeta``, ``quadratic_damping``, ``cubic_damping``, ``coulomb``,
        ``restoring_k``, and ``alpha0`` (the wave-slope coefficient of a :class:`~shiproll.WaveExcitation`).
    bounds : dict, optional
        ``{name: (lower, upper)}``; damping, ``omega_n`` and ``alpha0`` default to ``(0, inf)``.
    barrier : Barrier, optional
        A barrier present during the test.
    y0 : (float, float), optional
        Initial angle [rad] and velocity [rad/s]; by default they are fitted too (``initial_angle``,
        ``initial_velocity``), starting from the first sample and a one-sided local velocity.
    rtol : float
        Relative tolerance of the simulations.
    max_nfev : int, optional
        Budget of simulations.
    window : "auto", None or (float, float)
        Part of the record fitted. ``"auto"`` leaves out a quiet lead-in (before the waves reach the model;
        not when ``y0`` is given, which belongs to ``t[0]``) and a quiet tail (after they stop), each when
        longer than a period; ``None`` fits the whole record; ``(start, stop)`` [s] fits that span.
        What was left out is in ``left_out`` and ``notes``; a structured residual gives a warning.

    Returns
    -------
    ForcedFit
        ``params``, ``stderr``, ``model``, ``excitation``, ``best_fit``, ``report()``, ``plot()``.

    Examples
    --------
    >>> import numpy as np, shiproll as sr
    >>> truth = sr.RollModel(4.2, zeta=0.05, quadratic_damping=0.3)
    >>> waves = sr.WaveExcitation([sr.WaveComponent(0.05, 4.0)])
    >>> t = np.arange(0.0, 10.0, 0.01)
    >>> phi = sr.simulate(truth, waves, y0=(0.0, 0.0), t_span=(0.0, 10.0), t_eval=t).phi
    >>> fit = sr.identify.forced(t, phi, waves, truth.with_params(quadratic_damping=0.1),
    ...                          params=("quadratic_damping",), y0=(0.0, 0.0))
    >>> round(fit.params["quadratic_damping"], 4)
    0.3
    """
    t, phi = _checks.record(t, phi, "phi", angle=True, uniform=False)
    t, phi, left_out = _window(t, phi, window, y0 is not None)
    wavefit = excitation if isinstance(excitation, WaveFit) else None
    if wavefit is not None:
        excitation = wavefit.excitation()
    if not isinstance(excitation, Excitation):
        raise TypeError(f"excitation must be a shiproll excitation (e.g. from wave_components(...).excitation()), "
                        f"got {type(excitation).__name__}")
    if not isinstance(model, RollModel):
        raise TypeError(f"model must be a shiproll.RollModel (the starting model), got {type(model).__name__}")
    if barrier is not None and not isinstance(barrier, Barrier):
        raise TypeError(f"barrier must be a shiproll.Barrier or None, got {type(barrier).__name__}")
    names = list(_simfit.check_names(params, tuple(FORCED_PARAMS), "params"))
    if "alpha0" in names and not isinstance(excitation, WaveExcitation):
        raise ValueError(f"alpha0 can be fitted only with a WaveExcitation, got {type(excitation).__name__}; "
                         "drop 'alpha0' from params")
    if barrier is not None and phi.min() < barrier.angle - 0.01:
        raise ValueError(f"the record passes the barrier at {barrier.angle:g} rad (phi down to {phi.min():.4g} rad); "
                         "check the barrier angle and its sign")
    lower, upper = _bounds(names, bounds)
    x0 = [excitation.alpha0 if n == "alpha0" else _simfit.model_value(model, n) for n in names]
    fit_state = y0 is None
    if fit_state:
        state0 = [float(phi[0]), _simfit.velocity_at_start(t, phi)]
        names_all = names + list(_STATE_UNITS)
        lower = np.append(lower, [-np.inf, -np.inf])
        upper = np.append(upper, [np.inf, np.inf])
        if barrier is not None:
            lower[-2] = barrier.angle
            state0[0] = max(state0[0], barrier.angle)
    else:
        y0 = finite_array("y0", y0)
        if y0.shape != (2,):
            raise ValueError(f"y0 must be (roll angle [rad], roll velocity [rad/s]), got {y0.size} values")
        state0, names_all = [], names
    t0 = float(t[0])

    def build(x):
        v = dict(zip(names_all, x))
        m = _simfit.apply(model, {k: v[k] for k in names if k != "alpha0"})
        exc = replace(excitation, alpha0=v["alpha0"]) if "alpha0" in v else excitation
        start = (v["initial_angle"], v["initial_velocity"]) if fit_state else tuple(y0)
        return m, exc, start

    def residual(x):
        m, exc, start = build(x)
        return _simfit.run(m, exc, barrier, t, t0, start, rtol) - phi

    sol = _simfit.least_squares_fit(residual, [*x0, *state0], lower, upper, max_nfev=max_nfev)
    m, exc, start = build(sol.x)
    units = {**{n: FORCED_PARAMS[n] for n in names}, **(_STATE_UNITS if fit_state else {})}
    out = from_least_squares(ForcedFit, sol, names_all, [*x0, *state0], method="forced roll", units=units,
                             message=f"simulation fit of the forced roll: {sol.message.rstrip('.')}", model=m, excitation=exc,
                             barrier=barrier, t=t, data=phi, best_fit=phi + sol.fun,
                             y0=(float(start[0]), float(start[1])))
    out.stderr_roll = {k: out.stderr[k] for k in names_all}
    if wavefit is not None:
        _add_wave_uncertainty(out, sol, wavefit, barrier, t, t0, rtol)
    out.left_out = tuple(left_out)
    out.notes = [str(x) for x in left_out]
    check = residual_structure(out.data - out.best_fit, noise_level(phi))
    out.residual_check = check
    if check.structured:
        sentence = check.sentence("fit other coefficients, check the waves, or pass window=(start, stop)")
        out.notes.append(sentence)
        warnings.warn(sentence, ShiprollWarning, stacklevel=2)
    return out


def _window(t, phi, window, y0_given):
    if window is None:
        return t, phi, []
    if isinstance(window, str):
        if window != "auto":
            raise ValueError(f"window={window!r} is not known; use 'auto', None or (start, stop) in s")
        if t.size < 40:
            return t, phi, []
        i0, i1, left = _quiet_ends(t, phi, y0_given)
    else:
        try:
            lo, hi = (float(v) for v in window)
        except (TypeError, ValueError):
            raise ValueError(f"window must be 'auto', None or (start, stop) in s, got {window!r}") from None
        if not (math.isfinite(lo) and math.isfinite(hi) and lo < hi):
            raise ValueError(f"window=({lo:g}, {hi:g}) must be two finite times with start < stop")
        if y0_given and lo > t[0]:
            raise ValueError("y0 is the state at the first sample, so the window cannot start later; "
                             "leave y0 out (it is then fitted) or start the window at t[0]")
        i0, i1 = int(np.searchsorted(t, lo)), int(np.searchsorted(t, hi, side="right"))
        left = ([LeftOut(float(t[0]), float(t[i0]), "before the window given")] if i0 > 0 else []) + (
            [LeftOut(float(t[i1 - 1]), float(t[-1]), "after the window given")] if i1 < t.size else [])
    if i1 - i0 < 20:
        raise ValueError(f"the window keeps {i1 - i0} samples; a forced fit needs at least 20, give a wider window")
    return t[i0:i1], phi[i0:i1], left


def _add_wave_uncertainty(out, sol, wavefit, barrier, t, t0, rtol):
    """``cov += A S_w A^T``, ``A = -(J^T J)^-1 J^T J_w``: the wave-parameter covariance carried to the fit."""
    wnames = [n for n in wavefit.var_names if n != "mean"]
    idx = [wavefit.var_names.index(n) for n in wnames]
    s_w = wavefit.covar[np.ix_(idx, idx)]
    base = np.array([wavefit.params[n] for n in wnames])
    alpha0 = out.excitation.alpha0

    def roll(wv):
        comps = [WaveComponent(wv[3 * i], wv[3 * i + 1], wv[3 * i + 2]) for i in range(len(wv) // 3)]
        return _simfit.run(out.model, WaveExcitation(comps, alpha0=alpha0), barrier, t, t0, out.y0, rtol)

    jw = np.empty((t.size, base.size))
    for j in range(base.size):
        h = max(0.1 * float(np.sqrt(s_w[j, j])), 1e-9 * max(abs(base[j]), 1.0))
        up, dn = base.copy(), base.copy()
        up[j] += h
        dn[j] -= h
        jw[:, j] = (roll(up) - roll(dn)) / (2.0 * h)
    if not np.all(np.isfinite(jw)):
        out.message += "; the wave uncertainty could not be propagated (a perturbed simulation failed)"
        return
    jac = np.asarray(sol.jac, dtype=float)
    a = -np.linalg.lstsq(jac, jw, rcond=None)[0]
    extra = a @ s_w @ a.T
    out.covar = out.covar + extra
    err_w = np.sqrt(np.clip(np.diag(extra), 0.0, None))
    out.stderr_waves = dict(zip(out.var_names, map(float, err_w)))
    total = np.sqrt(np.clip(np.diag(out.covar), 0.0, None))
    out.stderr.update(dict(zip(out.var_names, map(float, total))))
    out.message += "; stderr includes the uncertainty of the wave components"
