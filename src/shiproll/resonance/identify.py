"""Identification from resonance data: an equivalent 1-DOF model from a response curve, damping from sweeps.

The equivalent-linearised roll oscillator per unit inertia under ``m0 sin(omega t)`` has the steady amplitude

    A = m0 / sqrt((omega_n**2 - omega**2)**2 + (B_eq omega)**2),   B_eq = 2 zeta omega_n + (8 / (3 pi)) a omega A,

where ``B_eq`` [1/s] is the linear damping dissipating per cycle what the linear and quadratic damping
``2 zeta omega_n phi' + a phi'|phi'|`` dissipate over ``phi = A sin(omega t)`` (dry friction adds
``4 M_f / (pi omega A)``). :func:`response_amplitude` solves it for ``A``; :func:`fit_response_curve` fits it
to a measured curve; :func:`fit_damping` fits ``B_eq`` against amplitude.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.optimize import least_squares

from .._validation import finite_array, positive_float
from ..model import RollModel
from ..identify.fitresult import FitResult, from_least_squares, from_linear

__all__ = ["DampingFit", "ResponseCurveFit", "fit_damping", "fit_response_curve", "response_amplitude"]

K_QUAD = 8.0 / (3.0 * math.pi)        # B_eq of a phi'|phi'| over A sin(omega t) is K_QUAD a omega A


def response_amplitude(omegas, moment, omega_n, zeta=0.0, quadratic_damping=0.0) -> np.ndarray:
    """Steady amplitude [rad] of the equivalent-linearised oscillator (module docstring) at each frequency.

    ``A**2 ((omega_n**2 - omega**2)**2 + (b + c A)**2) = m0**2`` with ``b = 2 zeta omega_n omega`` and
    ``c = (8 / (3 pi)) a omega**2`` is increasing and convex in ``A > 0``, so Newton's method started from an
    upper bound converges monotonically to its single positive root.

    Parameters
    ----------
    omegas : array_like
        Frequencies [rad/s].
    moment : float
        Moment amplitude per unit inertia ``m0`` [1/s^2].
    omega_n, zeta, quadratic_damping : float
        Natural frequency [rad/s], linear damping ratio [1] and quadratic damping ``a`` [1/rad].

    Returns
    -------
    ndarray
        Amplitude [rad] (inf at resonance without damping).

    Examples
    --------
    >>> round(float(response_amplitude(1.0, 0.01, 1.0, zeta=0.05)), 12)    # m0 / (2 zeta omega_n**2)
    0.1
    """
    w = np.asarray(omegas, dtype=float)
    m = abs(float(moment))
    detuning = (omega_n**2 - w**2) ** 2
    b = 2.0 * zeta * omega_n * w
    c = K_QUAD * quadratic_damping * w**2
    with np.errstate(divide="ignore", invalid="ignore"):
        bound_lin = np.where(detuning + b * b > 0.0, m / np.sqrt(detuning + b * b), np.inf)
        bound_quad = np.where(c > 0.0, np.sqrt(m / np.where(c > 0.0, c, 1.0)), np.inf)
    amp = np.minimum(bound_lin, bound_quad)
    finite = np.isfinite(amp)
    a = np.where(finite, amp, 0.0)
    for _ in range(100):
        g = detuning + (b + c * a) ** 2
        f = a * a * g - m * m
        df = 2.0 * a * g + 2.0 * a * a * c * (b + c * a)
        with np.errstate(divide="ignore", invalid="ignore"):
            step = np.where(df > 0.0, f / df, 0.0)
        a = a - step
        if np.all(np.abs(step) <= 1e-15 * np.abs(a)):
            break
    return np.where(finite, a, np.inf) if w.ndim else float(a if finite else np.inf)


class ResponseCurveFit(FitResult):
    """Equivalent 1-DOF roll model fitted to a response curve (:func:`fit_response_curve`).

    Parameters ``omega_n`` [rad/s], ``zeta`` [1], ``quadratic_damping`` [1/rad] and ``moment`` [1/s^2] (fixed
    when it was given); ``.model`` is the fitted :class:`~shiproll.RollModel`.

    Examples
    --------
    >>> import numpy as np
    >>> from shiproll.resonance import fit_response_curve, response_amplitude
    >>> w = np.linspace(0.8, 1.2, 9)
    >>> fit = fit_response_curve(w, response_amplitude(w, 0.01, 1.0, 0.03, 0.2))   # the moment fitted too
    >>> fit.var_names
    ['omega_n', 'zeta', 'quadratic_damping', 'moment']
    >>> round(fit.model.zeta, 6), round(fit.model.quadratic_damping, 6), round(fit.moment, 6)
    (0.03, 0.2, 0.01)
    >>> round(float(fit.amplitude([1.0])[0]), 5)   # the fitted curve at resonance, rad
    0.12351
    """

    @property
    def model(self) -> RollModel:
        p = self.params
        return RollModel(p["omega_n"], zeta=p["zeta"], quadratic_damping=p["quadratic_damping"])

    @property
    def moment(self) -> float:
        """Effective moment amplitude per unit inertia [1/s^2] (fitted or given)."""
        return self.params["moment"]

    def amplitude(self, omegas) -> np.ndarray:
        """Fitted response amplitude [rad] at ``omegas`` [rad/s]."""
        p = self.params
        return response_amplitude(omegas, p["moment"], p["omega_n"], p["zeta"], p["quadratic_damping"])


class DampingFit(FitResult):
    """Linear (+ quadratic, + dry-friction) damping fitted to equivalent damping (:func:`fit_damping`).

    Parameters ``linear_damping`` ``2 zeta omega_n`` [1/s], ``quadratic_damping`` [1/rad], optionally
    ``coulomb`` [1/s^2]; ``zeta`` [1] is added when ``omega_n`` was given.

    Examples
    --------
    >>> import math, numpy as np
    >>> from shiproll.resonance import fit_damping
    >>> A = np.array([0.05, 0.1, 0.2, 0.3])                      # roll amplitudes, rad
    >>> b_eq = 0.1 + 8 / (3 * math.pi) * 1.0 * A * 0.4          # B1 = 0.1 1/s, a = 0.4 1/rad at 1 rad/s
    >>> fit = fit_damping(A, b_eq, omega=1.0, omega_n=1.0)
    >>> fit.var_names, fit.derived, round(fit.params["zeta"], 9)
    (['linear_damping', 'quadratic_damping'], ('zeta',), 0.05)
    >>> np.round(fit.equivalent_damping([0.15, 0.25], 1.0), 6)   # B_eq at 0.15 and 0.25 rad, 1/s
    array([0.15093 , 0.184883])
    """

    def equivalent_damping(self, amplitude, omega) -> np.ndarray:
        """Fitted ``B_eq`` [1/s] at roll amplitude [rad] and frequency [rad/s]."""
        amplitude, omega = np.broadcast_arrays(np.asarray(amplitude, float), np.asarray(omega, float))
        return _damping_design(amplitude, omega, "coulomb" in self.var_names) @ self._coef()

    def _coef(self):
        return np.array([self.params[n] for n in self.var_names])


def _pairs(name_x, x, name_y, y) -> tuple[np.ndarray, np.ndarray]:
    x = finite_array(name_x, np.ravel(x))
    y = finite_array(name_y, np.ravel(y))
    if x.size != y.size:
        raise ValueError(f"{name_x} has {x.size} values but {name_y} has {y.size}; pass one {name_y} per {name_x}")
    return x, y


def _guess(w, amp, moment, quadratic):
    i = int(np.argmax(amp))
    wn = float(w[i])
    far = np.abs(w**2 - wn**2) > 0.15 * wn**2
    if moment is None:
        pts = amp[far] * np.abs(wn**2 - w[far] ** 2) if far.any() else amp * wn**2
        moment = float(np.median(pts)) if pts.size else float(amp[i] * wn**2)
    zeta = max(moment / (2.0 * wn**2 * amp[i]), 1e-4)
    a = 0.0
    if quadratic:
        a = zeta * wn / (K_QUAD * wn * amp[i])     # half of the damping at the peak
        zeta *= 0.5
    return {"omega_n": wn, "zeta": zeta, "quadratic_damping": a, "moment": moment}


def fit_response_curve(omegas, amplitudes, moment=None, *, quadratic=True, sigma=None,
                       moment_nm=None) -> ResponseCurveFit:
    """Fit an equivalent 1-DOF roll model to a response curve (amplitude against frequency at one moment).

    Least squares of the measured amplitudes against :func:`response_amplitude`; standard errors from the
    Jacobian at the solution, scaled by the reduced chi-square.

    Parameters
    ----------
    omegas, amplitudes : array_like, shape (n,)
        Forcing frequencies [rad/s] and steady roll amplitudes [rad], a handful of points around the peak.
    moment : float or None
        Moment amplitude per unit inertia [1/s^2]; None fits it as the effective moment.
    moment_nm : float, optional
        The moment amplitude in N m, as a HERM set-up or a CFD run knows it (instead of ``moment``). The moment
        per unit inertia is then fitted, and the fit adds the total roll inertia it implies,
        ``total_inertia = moment_nm / moment`` [kg m^2], and the restoring stiffness
        ``restoring_stiffness = total_inertia omega_n^2`` [N m/rad], with standard errors (``derived``).
    quadratic : bool, optional
        Fit the quadratic damping ``a`` too (default); False holds it at 0 (linear damping only).
    sigma : array_like, optional
        Standard deviation of each amplitude [rad] (weights ``1 / sigma``; e.g. ``0.01 * amplitudes`` for a 1 %
        relative noise); None weighs all points equally. Standard errors are scaled by the reduced chi-square
        (as lmfit does by default), so only the relative sizes of ``sigma`` matter.

    Returns
    -------
    ResponseCurveFit
        ``params``, ``stderr``, ``covar``, ``chisqr``, ``redchi``, ``aic``, ``bic``, ``report()``, ``.model``.

    Examples
    --------
    >>> w = np.linspace(0.8, 1.2, 7)
    >>> fit = fit_response_curve(w, response_amplitude(w, 0.01, 1.0, 0.05), 0.01, quadratic=False)
    >>> round(fit.params["omega_n"], 6), round(fit.params["zeta"], 6)
    (1.0, 0.05)
    """
    if moment is not None and moment_nm is not None:
        raise ValueError("give moment (per unit inertia, 1/s^2) or moment_nm (N m), not both")
    if moment_nm is not None:
        moment_nm = positive_float("moment_nm", moment_nm)
    w, amp = _pairs("omegas", omegas, "amplitudes", amplitudes)
    if np.any(w <= 0.0):
        raise ValueError(f"omegas must be positive frequencies in rad/s, got {w.min():g}; pass values > 0")
    if np.any(amp <= 0.0):
        raise ValueError(f"amplitudes must be positive roll amplitudes in rad, got {amp.min():g}; pass values > 0")
    names = ["omega_n", "zeta"] + (["quadratic_damping"] if quadratic else []) + (["moment"] if moment is None else [])
    if w.size <= len(names):
        raise ValueError(f"a response-curve fit of {len(names)} parameters needs more than {len(names)} points, "
                         f"got {w.size}; measure more frequencies or pass the moment")
    if moment is not None:
        moment = positive_float("moment", moment)
    weight = np.ones_like(amp)
    if sigma is not None:
        sigma = _pairs("omegas", w, "sigma", sigma)[1]
        if np.any(sigma <= 0.0):
            raise ValueError(f"sigma must be positive standard deviations in rad, got {sigma.min():g}; pass values > 0")
        weight = 1.0 / sigma
    guess = _guess(w, amp, moment, quadratic)
    fixed = {k: v for k, v in guess.items() if k not in names}

    def residual(x):
        p = {**fixed, **dict(zip(names, x))}
        model = response_amplitude(w, p["moment"], p["omega_n"], p["zeta"], p["quadratic_damping"])
        return weight * (np.where(np.isfinite(model), model, 1e3 * amp.max()) - amp)

    x0 = np.array([guess[n] for n in names])
    sol = least_squares(residual, x0, bounds=(np.zeros(len(names)), np.full(len(names), np.inf)), x_scale=x0,
                        method="trf", xtol=1e-14, ftol=1e-14, gtol=1e-14, max_nfev=2000)
    units = {"omega_n": "rad/s", "zeta": "1", "quadratic_damping": "1/rad", "moment": "1/s^2"}
    fit = from_least_squares(ResponseCurveFit, sol, names, x0, method="response_curve", units=units, fixed=fixed)
    if moment_nm is not None:
        _add_physical(fit, moment_nm)
    return fit


def _add_physical(fit, moment_nm: float) -> None:
    """Total inertia ``M0 / m`` and stiffness ``I omega_n^2`` implied by a moment ``M0`` [N m], errors propagated."""
    m, wn = fit.params["moment"], fit.params["omega_n"]
    i_w, i_m = fit.var_names.index("omega_n"), fit.var_names.index("moment")
    cov = fit.covar[np.ix_([i_w, i_m], [i_w, i_m])]
    inertia = moment_nm / m
    stiffness = inertia * wn**2
    g_i = np.array([0.0, -moment_nm / m**2])
    g_c = np.array([2.0 * moment_nm * wn / m, -moment_nm * wn**2 / m**2])
    fit.params.update(total_inertia=inertia, restoring_stiffness=stiffness, moment_nm=moment_nm)
    fit.stderr.update(total_inertia=float(np.sqrt(max(g_i @ cov @ g_i, 0.0))),
                      restoring_stiffness=float(np.sqrt(max(g_c @ cov @ g_c, 0.0))), moment_nm=0.0)
    fit.units.update(total_inertia="kg m^2", restoring_stiffness="N m/rad", moment_nm="N m")
    fit.derived = tuple(fit.derived) + ("total_inertia", "restoring_stiffness")
    fit.message += (f"; a moment of {moment_nm:g} N m implies a total roll inertia of {inertia:.4g} kg m^2 and a "
                    f"restoring stiffness of {stiffness:.4g} N m/rad")


def _damping_design(amp, w, coulomb):
    cols = [np.ones_like(amp), K_QUAD * w * amp]
    if coulomb:
        cols.append(4.0 / (math.pi * w * amp))
    return np.column_stack(cols)


def fit_damping(amplitudes, equivalent_damping, omega, *, coulomb=False, omega_n=None, inertia=None) -> DampingFit:
    """Linear and quadratic (and optionally dry-friction) damping from equivalent damping against amplitude.

    Fits ``B_eq = B1 + (8 / (3 pi)) omega A a [+ 4 M_f / (pi omega A)]`` by linear least squares, e.g. to the
    ``equivalent_damping`` and ``roll_amplitude`` of :func:`herm_sweep` runs at several moments.

    Parameters
    ----------
    amplitudes : array_like
        Roll amplitudes ``A`` [rad] > 0; any shape, NaN entries (failed sweep points) are dropped.
    equivalent_damping : array_like
        ``B_eq`` at those amplitudes, per unit inertia [1/s] (or [N m s] with ``inertia``); same shape.
    omega : float or array_like
        Forcing frequency [rad/s] of each point (broadcast against ``amplitudes``).
    coulomb : bool, optional
        Fit the dry-friction moment ``M_f`` [1/s^2] too.
    omega_n : float, optional
        Natural frequency [rad/s]; adds ``zeta = B1 / (2 omega_n)`` with its standard error.
    inertia : float, optional
        Total inertia [kg m^2] when ``equivalent_damping`` is physical [N m s]; the fit is reported per unit inertia.

    Returns
    -------
    DampingFit
        ``params`` ``linear_damping`` [1/s], ``quadratic_damping`` [1/rad] (``coulomb`` [1/s^2], ``zeta`` [1]),
        with ``stderr``, ``covar`` and statistics.

    Examples
    --------
    >>> A = np.array([0.05, 0.1, 0.2, 0.3])
    >>> fit = fit_damping(A, 0.1 + K_QUAD * 1.0 * A * 0.4, omega=1.0, omega_n=1.0)
    >>> round(fit.params["linear_damping"], 9), round(fit.params["quadratic_damping"], 9), round(fit.params["zeta"], 9)
    (0.1, 0.4, 0.05)
    """
    amp, beq, w = np.broadcast_arrays(np.asarray(amplitudes, float), np.asarray(equivalent_damping, float),
                                      np.asarray(omega, float))
    keep = np.isfinite(amp) & np.isfinite(beq) & np.isfinite(w)
    amp, beq, w = amp[keep], beq[keep], w[keep]
    if np.any(amp <= 0.0) or np.any(w <= 0.0):
        raise ValueError("amplitudes and omega must be positive (rad, rad/s); drop points where the ship did not roll")
    names = ["linear_damping", "quadratic_damping"] + (["coulomb"] if coulomb else [])
    if amp.size <= len(names):
        raise ValueError(f"fitting {len(names)} damping terms needs more than {len(names)} points, got {amp.size}; "
                         "sweep at more moments or frequencies")
    if inertia is not None:
        beq = beq / positive_float("inertia", inertia)
    design = _damping_design(amp, w, coulomb)
    coef, *_ = np.linalg.lstsq(design, beq, rcond=None)
    units = {"linear_damping": "1/s", "quadratic_damping": "1/rad", "coulomb": "1/s^2", "zeta": "1"}
    fit = from_linear(DampingFit, design, beq, coef, names, method="damping", units=units)
    if omega_n is not None:
        omega_n = positive_float("omega_n", omega_n)
        fit.params["zeta"] = fit.params["linear_damping"] / (2.0 * omega_n)
        fit.stderr["zeta"] = fit.stderr["linear_damping"] / (2.0 * omega_n)
        fit.derived = ("zeta",)
    return fit
