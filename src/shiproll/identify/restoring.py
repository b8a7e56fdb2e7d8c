"""Restoring from a measured capsize angle or from a GZ table, with standard errors."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .._validation import finite_array, nonnegative_float, positive_float
from ..model import RollModel
from .fitresult import FitResult, covariance

__all__ = ["restoring_from_capsize", "restoring_from_gz", "RestoringFit"]


@dataclass(kw_only=True)
class RestoringFit(FitResult):
    """A :class:`FitResult` with the restoring as a ready ``model`` (:class:`~shiproll.RollModel`, or None when
    a GZ fit was given no ``scale``).

    Examples
    --------
    >>> import math, numpy as np, shiproll as sr
    >>> fit = sr.identify.restoring_from_capsize(4.2, math.radians(82), capsize_angle_stderr=math.radians(1))
    >>> fit.derived, round(fit.params["restoring_3"], 4), round(fit.stderr["restoring_3"], 4)
    (('restoring_3', 'restoring_5'), -10.3995, 0.2101)
    >>> fit.model.restoring == {3: fit.params["restoring_3"], 5: fit.params["restoring_5"]}
    True
    >>> ang = np.radians(np.arange(0, 61, 5))
    >>> gz_only = sr.identify.restoring_from_gz(ang, 2.0 * ang - 1.5 * ang**3, powers=(1, 3))
    >>> gz_only.model is None, round(gz_only.params["gz_3"], 6)   # no scale: the GZ fit alone, in m
    (True, -1.5)
    """

    model: RollModel | None


def _capsize_coefficients(omega_n, phic):
    x1, x2 = phic**2, math.pi**2
    c5 = omega_n**2 / (x1 * x2)
    return -c5 * (x1 + x2), c5


def restoring_from_capsize(omega_n, capsize_angle, *, omega_n_stderr=0.0, capsize_angle_stderr=0.0,
                           **damping) -> RestoringFit:
    """Quintic restoring that vanishes at the measured capsize angle and at the inverted position.

    Wraps :meth:`shiproll.RollModel.from_capsize_angle`: ``omega_n^2 + c3 x + c5 x^2 = 0`` at
    ``x = capsize_angle^2`` and ``x = pi^2``. Standard errors of ``omega_n`` and of the capsize angle are
    propagated linearly to ``restoring_3 = c3`` and ``restoring_5 = c5``.

    Parameters
    ----------
    omega_n : float
        Natural frequency [rad/s], e.g. from :func:`roll_decay`.
    capsize_angle : float
        Measured capsize angle [rad], between 0 and pi.
    omega_n_stderr, capsize_angle_stderr : float
        Their standard errors [rad/s], [rad] (independent).
    **damping
        ``zeta``, ``quadratic_damping``, ``cubic_damping``, ``coulomb`` passed to the model.

    Returns
    -------
    RestoringFit
        ``params`` ``omega_n``, ``capsize_angle`` (given) and ``restoring_3`` [1/(s^2 rad^2)],
        ``restoring_5`` [1/(s^2 rad^4)] (derived); ``model``.

    Examples
    --------
    >>> import math, shiproll as sr
    >>> fit = sr.identify.restoring_from_capsize(4.2, math.radians(82), capsize_angle_stderr=math.radians(1))
    >>> round(math.degrees(fit.model.vanishing_angle), 6)
    82.0
    """
    model = RollModel.from_capsize_angle(omega_n, capsize_angle, **damping)
    w, phic = model.omega_n, float(capsize_angle)
    sw = nonnegative_float("omega_n_stderr", omega_n_stderr)
    sp = nonnegative_float("capsize_angle_stderr", capsize_angle_stderr)
    c3, c5 = model.restoring[3], model.restoring[5]
    h = 1e-7
    jac = np.empty((2, 2))
    for j, (dw, dp) in enumerate(((h * w, 0.0), (0.0, h * phic))):
        a = np.array(_capsize_coefficients(w + dw, phic + dp))
        b = np.array(_capsize_coefficients(w - dw, phic - dp))
        jac[:, j] = (a - b) / (2.0 * (dw + dp))
    cov_in = np.diag([sw**2, sp**2])
    cov = jac @ cov_in @ jac.T
    params = {"omega_n": w, "capsize_angle": phic, "restoring_3": c3, "restoring_5": c5}
    stderr = {"omega_n": sw, "capsize_angle": sp, "restoring_3": math.sqrt(cov[0, 0]), "restoring_5": math.sqrt(cov[1, 1])}
    return RestoringFit(method="restoring from the capsize angle", var_names=[], params=params,
                        stderr=stderr, init_params={},
                        units={"omega_n": "rad/s", "capsize_angle": "rad", "restoring_3": "1/(s^2 rad^2)",
                               "restoring_5": "1/(s^2 rad^4)"},
                        covar=np.zeros((0, 0)), residual=np.zeros(0), ndata=0, nvarys=0, nfev=0, success=True,
                        message="exact: the restoring vanishes at the capsize angle and at pi; errors propagated",
                        derived=("restoring_3", "restoring_5"), model=model)


def restoring_from_gz(angle, gz, powers=(1, 3, 5), scale=None, *, max_angle=None, **damping) -> RestoringFit:
    """Polynomial ``GZ(phi) = sum_k g_k phi^k`` fitted to a GZ table by linear least squares.

    Parameters
    ----------
    angle : array_like, shape (n,)
        Heel angles [rad].
    gz : array_like, shape (n,)
        Righting arms [m].
    powers : sequence of int
        Powers fitted; must include 1 (the initial slope, GM [m/rad]); odd powers keep the curve antisymmetric.
    scale : float, optional
        ``displacement * g / I_total`` [1/(m s^2)]; with it the fit also gives ``omega_n = sqrt(scale g_1)``,
        ``restoring_k = scale g_k`` and a ready ``model``.
    max_angle : float, optional
        Only table rows with ``|angle| <= max_angle`` [rad] are fitted.
    **damping
        Damping passed to the model.

    Returns
    -------
    RestoringFit
        ``params`` ``gz_1`` [m/rad], ``gz_3`` [m/rad^3], ... with standard errors (and, with ``scale``, derived
        ``omega_n`` and ``restoring_k``); ``model``.

    Examples
    --------
    >>> import numpy as np, shiproll as sr
    >>> ang = np.radians(np.arange(0, 61, 5))
    >>> fit = sr.identify.restoring_from_gz(ang, 2.0 * ang - 1.5 * ang**3, powers=(1, 3), scale=5.0)
    >>> round(fit.params["gz_1"], 6), round(fit.params["omega_n"], 6)
    (2.0, 3.162278)
    """
    ang = finite_array("angle", angle, min_size=2)
    arm = finite_array("gz", gz, min_size=2)
    if ang.shape != arm.shape:
        raise ValueError(f"angle and gz need the same length, got {ang.size} and {arm.size}; pass matching tables")
    if np.max(np.abs(ang)) > 2 * math.pi:
        raise ValueError(f"angle reaches {np.max(np.abs(ang)):g} rad, which looks like degrees; pass np.radians(angle)")
    try:
        pw = sorted({int(p) for p in powers})
    except (TypeError, ValueError):
        raise TypeError(f"powers must be a sequence of integers, got {powers!r}; e.g. powers=(1, 3, 5)") from None
    if 1 not in pw or pw[0] < 1:
        raise ValueError(f"powers={tuple(powers)} must include 1 (the slope GM) and only powers >= 1; e.g. (1, 3, 5)")
    if max_angle is not None:
        keep = np.abs(ang) <= positive_float("max_angle", max_angle)
        ang, arm = ang[keep], arm[keep]
    if ang.size <= len(pw):
        raise ValueError(f"the table has {ang.size} rows for {len(pw)} powers; give more rows than fitted powers")
    design = np.column_stack([ang**k for k in pw])
    coef, *_ = np.linalg.lstsq(design, arm, rcond=None)
    residual = arm - design @ coef
    cov = covariance(design, residual)
    names = [f"gz_{k}" for k in pw]
    units = {f"gz_{k}": "m/rad" if k == 1 else f"m/rad^{k}" for k in pw}
    err = np.sqrt(np.clip(np.diag(cov), 0.0, None))
    params, stderr = dict(zip(names, map(float, coef))), dict(zip(names, map(float, err)))
    derived, model = (), None
    if scale is not None:
        scale = positive_float("scale", scale)
        g1 = params["gz_1"]
        if g1 <= 0:
            raise ValueError(f"the fitted initial slope gz_1={g1:.4g} m/rad is not positive, so the ship is unstable "
                             "upright; check the sign of the GZ table")
        omega_n = math.sqrt(scale * g1)
        params["omega_n"] = omega_n
        stderr["omega_n"] = 0.5 * omega_n * stderr["gz_1"] / g1
        units["omega_n"] = "rad/s"
        rest = {}
        for k in pw[1:]:
            params[f"restoring_{k}"] = rest[k] = scale * params[f"gz_{k}"]
            stderr[f"restoring_{k}"] = scale * stderr[f"gz_{k}"]
            units[f"restoring_{k}"] = f"1/(s^2 rad^{k - 1})"
        derived = tuple(n for n in params if n not in names)
        model = RollModel(omega_n, restoring=rest or None, **damping)
    return RestoringFit(method="GZ polynomial", var_names=names, params=params, stderr=stderr,
                        init_params=dict(zip(names, map(float, coef))), units=units, covar=cov, residual=residual,
                        ndata=int(ang.size), nvarys=len(names), nfev=1, success=True,
                        message="linear least squares of the GZ table", derived=derived, model=model)
