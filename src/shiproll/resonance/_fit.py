"""Fit results of the resonance identification, shaped like lmfit's ``ModelResult``."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np


def covariance(jac, residual) -> np.ndarray:
    """``inv(J^T J) * chisqr / (ndata - nvarys)``; NaN when singular or without a degree of freedom."""
    jac = np.atleast_2d(np.asarray(jac, dtype=float))
    n, p = jac.shape
    if n <= p or not np.all(np.isfinite(jac)):
        return np.full((p, p), math.nan)
    norms = np.linalg.norm(jac, axis=0)
    if np.any(norms == 0.0):
        return np.full((p, p), math.nan)
    _, sv, vt = np.linalg.svd(jac / norms, full_matrices=False)
    if sv[-1] <= 1e-13 * sv[0]:
        return np.full((p, p), math.nan)
    s2 = float(np.dot(residual, residual)) / (n - p)
    return (vt.T / sv**2) @ vt / np.outer(norms, norms) * s2


@dataclass
class ResonanceFit:
    """Values, standard errors, covariance and statistics of a fit.

    Attributes
    ----------
    method : str
        What was fitted.
    var_names : list of str
        Varied parameters, in the order of ``covar``.
    params, stderr, init_params, units : dict
        Best-fit values of all parameters (varied, fixed and derived), their standard errors (0 when fixed),
        starting values and units.
    covar : ndarray, shape (nvarys, nvarys)
        Covariance of the varied parameters (NaN when it cannot be estimated).
    residual : ndarray
        Model minus data (weighted) at the solution.
    nfev : int
        Function evaluations.
    success : bool
        Whether the optimiser converged.
    message : str
        What the optimiser said.
    """

    method: str
    var_names: list
    params: dict
    stderr: dict
    init_params: dict
    units: dict
    covar: np.ndarray
    residual: np.ndarray = field(repr=False)
    nfev: int
    success: bool
    message: str

    @classmethod
    def build(cls, method, names, x, x0, cov, residual, units, fixed, nfev, success, message):
        err = np.sqrt(np.abs(np.diag(cov))) if cov.size else np.zeros(0)
        return cls(method=method, var_names=list(names), params={**dict(zip(names, map(float, x))), **fixed},
                   stderr={**dict(zip(names, map(float, err))), **dict.fromkeys(fixed, 0.0)},
                   init_params=dict(zip(names, map(float, x0))), units=dict(units), covar=cov,
                   residual=np.asarray(residual, float), nfev=nfev, success=success, message=message)

    @property
    def ndata(self) -> int:
        return int(self.residual.size)

    @property
    def nvarys(self) -> int:
        return len(self.var_names)

    @property
    def chisqr(self) -> float:
        return float(np.dot(self.residual, self.residual))

    @property
    def redchi(self) -> float:
        free = self.ndata - self.nvarys
        return self.chisqr / free if free > 0 else math.nan

    @property
    def aic(self) -> float:
        """Akaike information criterion as lmfit computes it, ``n ln(chisqr / n) + 2 nvarys``."""
        return self.ndata * math.log(max(self.chisqr, 1e-300) / self.ndata) + 2.0 * self.nvarys

    @property
    def bic(self) -> float:
        """Bayesian information criterion, ``n ln(chisqr / n) + ln(n) nvarys``."""
        return self.ndata * math.log(max(self.chisqr, 1e-300) / self.ndata) + math.log(self.ndata) * self.nvarys

    @property
    def correl(self) -> dict:
        """Correlations ``{(a, b): r}`` of the varied parameters."""
        d = np.sqrt(np.abs(np.diag(self.covar)))
        with np.errstate(invalid="ignore", divide="ignore"):
            c = self.covar / np.outer(d, d)
        n = self.var_names
        return {(n[i], n[j]): float(c[i, j]) for i in range(len(n)) for j in range(i + 1, len(n))}

    def report(self) -> str:
        """A text report like lmfit's ``fit_report()``."""
        lines = [f"[[Fit: {self.method}]]", f"    success = {self.success}; {self.message}",
                 f"    # data points = {self.ndata}, # variables = {self.nvarys}, # function evals = {self.nfev}",
                 f"    chi-square = {self.chisqr:.6g}, reduced chi-square = {self.redchi:.6g}",
                 f"    Akaike info crit = {self.aic:.6g}, Bayesian info crit = {self.bic:.6g}", "[[Variables]]"]
        width = max(len(k) for k in self.params)
        for name, value in self.params.items():
            unit = self.units.get(name, "")
            err = self.stderr.get(name, math.nan)
            if name in self.var_names or err:
                how = f"(init = {self.init_params[name]:.6g})" if name in self.init_params else "(derived)"
                lines.append(f"    {name:<{width}} = {value: .8g} +/- {err:.4g} [{unit}] {how}")
            else:
                lines.append(f"    {name:<{width}} = {value: .8g} [{unit}] (fixed)")
        pairs = [(a, b, r) for (a, b), r in self.correl.items() if math.isfinite(r) and abs(r) >= 0.1]
        if pairs:
            lines.append("[[Correlations]] (unreported correlations are < 0.100)")
            lines += [f"    C({a}, {b}) = {r:+.4f}" for a, b, r in sorted(pairs, key=lambda x: -abs(x[2]))]
        return "\n".join(lines)

    fit_report = report

    def __str__(self) -> str:
        return self.report()
