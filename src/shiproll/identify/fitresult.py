"""Fit results in the style of lmfit's ``ModelResult``: values, standard errors, covariance, statistics.

For developers
--------------
Every identification returns a :class:`FitResult` (or a subclass adding ``.model``, ``.excitation``,
``.law``, ...). Build one with :func:`from_least_squares` (nonlinear fits, covariance from the Jacobian
at the solution, ``cov = inv(J^T J) s^2`` with ``s^2 = chisqr / (ndata - nvarys)``) or
:func:`from_linear` (linear least squares, the same formula with the design matrix as ``J``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

__all__ = ["FitResult", "from_least_squares", "from_linear", "covariance"]


def covariance(jac: np.ndarray, residual: np.ndarray) -> np.ndarray:
    """``inv(J^T J) * chisqr / (ndata - nvarys)``; NaN where ``J^T J`` is singular or no degree of freedom is left.

    Parameters
    ----------
    jac : ndarray, shape (ndata, nvarys)
        Jacobian of the residuals with respect to the varied parameters (in their own units).
    residual : ndarray, shape (ndata,)
        Residuals at the solution.
    """
    jac = np.atleast_2d(np.asarray(jac, dtype=float))
    n, p = jac.shape
    dof = n - p
    if p == 0:
        return np.zeros((0, 0))
    if dof <= 0:
        return np.full((p, p), np.nan)
    s2 = float(np.dot(residual, residual)) / dof
    # column scaling keeps J^T J well conditioned when parameters differ by orders of magnitude
    norms = np.linalg.norm(jac, axis=0)
    if np.any(norms == 0) or not np.all(np.isfinite(jac)):
        return np.full((p, p), np.nan)
    js = jac / norms
    _, sv, vt = np.linalg.svd(js, full_matrices=False)
    if sv[-1] <= sv[0] * 1e-13:
        return np.full((p, p), np.nan)
    inv = (vt.T / sv**2) @ vt
    return inv / np.outer(norms, norms) * s2


@dataclass(kw_only=True)
class FitResult:
    """Outcome of a fit, shaped like lmfit's ``ModelResult``.

    Attributes
    ----------
    method : str
        What was fitted, e.g. ``"roll_decay"``.
    var_names : list of str
        Names of the varied parameters, in the order of ``covar``.
    params : dict
        Best-fit values of all parameters (varied and fixed), by name.
    stderr : dict
        Standard errors of the varied parameters (NaN when they cannot be estimated); 0 for fixed ones.
    init_params : dict
        Starting values of the varied parameters.
    units : dict
        Units of each parameter.
    covar : ndarray, shape (nvarys, nvarys)
        Covariance of the varied parameters.
    residual : ndarray
        Residuals (data minus fit) at the solution.
    ndata, nvarys, nfev : int
        Number of data points, varied parameters and function evaluations.
    chisqr, redchi, aic, bic : float
        Sum of squared residuals, reduced chi-square ``chisqr / (ndata - nvarys)`` and the Akaike and
        Bayesian information criteria as lmfit computes them (``ndata ln(chisqr / ndata) + 2 nvarys`` and
        ``... + ln(ndata) nvarys``).
    success : bool
        Whether the optimiser converged.
    message : str
        One sentence on the outcome.
    derived : tuple of str
        Names in ``params`` computed from the varied ones (their ``stderr`` propagated), e.g. ``omega_n``
        from a GZ slope.
    notes : list of str
        What the fit left out of the record and why, and warnings on the result (a structured residual);
        printed by :meth:`report` under ``[[Notes]]``.

    Examples
    --------
    Every identification returns one (here a restitution law fitted to noisy impacts):

    >>> import numpy as np, shiproll as sr
    >>> v = np.linspace(0.2, 2.0, 30)
    >>> e = np.exp(-0.209 * v - 0.0296 * v**2) + np.random.default_rng(0).normal(0.0, 0.01, v.size)
    >>> fit = sr.identify.restitution(v, e)
    >>> fit.var_names, fit.ndata, fit.nvarys
    (['z1', 'z2'], 30, 2)
    >>> round(fit["z1"], 4), round(fit.stderr["z1"], 4), fit.units["z1"]
    (-0.2141, 0.0064, 's/rad')
    >>> round(fit.correl[("z1", "z2")], 3)
    -0.959
    >>> print(fit.report().splitlines()[-4])
        z1   = -0.21410424 +/- 0.006364 (2.97%) [s/rad] (init = -0.213988)
    """

    method: str
    var_names: list
    params: dict
    stderr: dict
    init_params: dict
    units: dict
    covar: np.ndarray
    residual: np.ndarray = field(repr=False)
    ndata: int
    nvarys: int
    nfev: int
    success: bool
    message: str
    derived: tuple = ()
    notes: list = field(default_factory=list)

    # ------------------------------------------------------------------ statistics
    @property
    def chisqr(self) -> float:
        return float(np.dot(self.residual, self.residual))

    @property
    def nfree(self) -> int:
        return self.ndata - self.nvarys

    @property
    def redchi(self) -> float:
        return self.chisqr / self.nfree if self.nfree > 0 else math.nan

    @property
    def aic(self) -> float:
        return self._neg2_log_likelihood() + 2.0 * self.nvarys

    @property
    def bic(self) -> float:
        return self._neg2_log_likelihood() + math.log(max(self.ndata, 1)) * self.nvarys

    def _neg2_log_likelihood(self) -> float:
        chi = max(self.chisqr, 1e-300)
        return self.ndata * math.log(chi / max(self.ndata, 1))

    @property
    def correlation(self) -> np.ndarray:
        """Correlation matrix of the varied parameters, in the order of ``var_names``."""
        d = np.sqrt(np.diag(self.covar))
        with np.errstate(invalid="ignore", divide="ignore"):
            return self.covar / np.outer(d, d)

    @property
    def correl(self) -> dict:
        """Correlations by pair of names ``{(a, b): r}`` (``a`` before ``b`` in ``var_names``)."""
        c = self.correlation
        names = self.var_names
        return {(names[i], names[j]): float(c[i, j]) for i in range(len(names)) for j in range(i + 1, len(names))}

    def __getitem__(self, name: str) -> float:
        return self.params[name]

    # ------------------------------------------------------------------ presentation
    def report(self, min_correl: float = 0.1) -> str:
        """A text report like lmfit's ``fit_report()``: statistics, values with errors, correlations."""
        lines = [f"[[Fit: {self.method}]]",
                 f"    success            = {self.success}",
                 f"    message            = {self.message}",
                 f"    # data points      = {self.ndata}",
                 f"    # variables        = {self.nvarys}",
                 f"    # function evals   = {self.nfev}",
                 f"    chi-square         = {self.chisqr:.6g}",
                 f"    reduced chi-square = {self.redchi:.6g}",
                 f"    Akaike info crit   = {self.aic:.6g}",
                 f"    Bayesian info crit = {self.bic:.6g}",
                 "[[Variables]]"]
        width = max([len(n) for n in self.params] + [4])
        for name, value in self.params.items():
            unit = self.units.get(name, "")
            if name in self.var_names:
                err = self.stderr.get(name, math.nan)
                rel = f" ({100 * abs(err / value):.2f}%)" if value and math.isfinite(err) else ""
                init = self.init_params.get(name, math.nan)
                lines.append(f"    {name:<{width}} = {value: .8g} +/- {err:.4g}{rel} [{unit}] (init = {init:.6g})")
            elif name in self.derived:
                err = self.stderr.get(name, math.nan)
                lines.append(f"    {name:<{width}} = {value: .8g} +/- {err:.4g} [{unit}] (derived)")
            elif self.stderr.get(name, 0.0):
                lines.append(f"    {name:<{width}} = {value: .8g} +/- {self.stderr[name]:.4g} [{unit}] (given)")
            else:
                lines.append(f"    {name:<{width}} = {value: .8g} [{unit}] (fixed)")
        pairs = sorted(((abs(r), a, b, r) for (a, b), r in self.correl.items() if abs(r) >= min_correl),
                       reverse=True)
        if pairs:
            lines.append(f"[[Correlations]] (unreported correlations are < {min_correl:.3f})")
            lines += [f"    C({a}, {b}) = {r:+.4f}" for _, a, b, r in pairs]
        if self.notes:
            lines.append("[[Notes]]")
            lines += [f"    {note}" for note in self.notes]
        return "\n".join(lines)

    fit_report = report

    def to_dict(self) -> dict:
        """JSON-ready summary: values, errors, units, statistics and correlations."""
        def num(x):
            x = float(x)
            return x if math.isfinite(x) else None

        return {
            "method": self.method, "success": bool(self.success), "message": self.message,
            "ndata": int(self.ndata), "nvarys": int(self.nvarys), "nfev": int(self.nfev),
            "chisqr": num(self.chisqr), "redchi": num(self.redchi), "aic": num(self.aic), "bic": num(self.bic),
            "params": {k: {"value": num(v), "stderr": num(self.stderr.get(k, 0.0)), "units": self.units.get(k, ""),
                           "varied": k in self.var_names, "derived": k in self.derived}
                       for k, v in self.params.items()},
            "correlation": {f"{a},{b}": num(r) for (a, b), r in self.correl.items()},
            "notes": [str(n) for n in self.notes],
        }

    def __str__(self) -> str:
        return self.report()


def _stats(names, x, cov):
    err = np.sqrt(np.clip(np.diag(cov), 0.0, None)) if cov.size else np.zeros(0)
    err = np.where(np.isfinite(np.diag(cov)), err, np.nan) if cov.size else err
    return dict(zip(names, map(float, x))), dict(zip(names, map(float, err)))


def from_least_squares(cls, sol, names, x0, *, method, units, fixed=None, ndata=None, message=None,
                       **extra) -> FitResult:
    """Build ``cls`` (a FitResult subclass) from a :func:`scipy.optimize.least_squares` solution."""
    mask = np.asarray(getattr(sol, "active_mask", np.zeros(len(names))), dtype=int)
    active = mask != 0
    jac = np.asarray(sol.jac, dtype=float)
    cov = np.full((len(names), len(names)), np.nan)
    free = np.flatnonzero(~active)
    cov[np.ix_(free, free)] = covariance(jac[:, free], sol.fun)
    values, errs = _stats(names, sol.x, cov)
    if active.any():
        pinned = ", ".join(f"{names[i]} at its {'lower' if mask[i] < 0 else 'upper'} bound"
                           for i in np.flatnonzero(active))
        message = (message or str(sol.message)) + f"; {pinned} (the data do not call for it; no standard error)"
    fixed = dict(fixed or {})
    params = {**values, **fixed}
    stderr = {**errs, **{k: 0.0 for k in fixed}}
    return cls(method=method, var_names=list(names), params=params, stderr=stderr,
               init_params=dict(zip(names, map(float, x0))), units=dict(units), covar=cov,
               residual=-np.asarray(sol.fun, dtype=float), ndata=int(ndata or sol.fun.size), nvarys=len(names),
               nfev=int(sol.nfev), success=bool(sol.success) and sol.status > 0,
               message=message or str(sol.message), **extra)


def from_linear(cls, design, y, coef, names, *, method, units, fixed=None, message="linear least squares",
                **extra) -> FitResult:
    """Build ``cls`` from a linear least-squares solution ``y ~ design @ coef``."""
    design = np.asarray(design, dtype=float).reshape(len(y), -1)
    residual = np.asarray(y, dtype=float) - design @ coef
    cov = covariance(design, residual)
    values, errs = _stats(names, coef, cov)
    fixed = dict(fixed or {})
    return cls(method=method, var_names=list(names), params={**values, **fixed},
               stderr={**errs, **{k: 0.0 for k in fixed}}, init_params=dict(values), units=dict(units),
               covar=cov, residual=residual, ndata=len(y), nvarys=len(names), nfev=1, success=True,
               message=message, **extra)
