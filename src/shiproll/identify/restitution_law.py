"""Coefficient of restitution from impacts: the exponential law, the mean and the scatter."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import least_squares, lsq_linear

from .._validation import finite_array
from ..barrier import ConstantRestitution, ExponentialRestitution, RandomRestitution
from .fitresult import FitResult, from_least_squares

__all__ = ["restitution", "RestitutionFit"]

_UNITS = {"z1": "s/rad", "z2": "s^2/rad^2"}


@dataclass(kw_only=True)
class RestitutionFit(FitResult):
    """A :class:`FitResult` of ``e(v) = exp(z1 |v| + z2 v^2)`` with the statistics of the measured ``e``.

    Attributes
    ----------
    speed, data, best_fit : ndarray
        Impact speeds ``|v-|`` [rad/s], measured ``e`` and the fitted law there [1].
    mean, std : float
        Mean and sample standard deviation of the measured ``e`` [1].
    scatter : float
        Standard deviation of the measured ``e`` about the fitted law, ``sqrt(redchi)`` [1].

    Examples
    --------
    >>> import numpy as np, shiproll as sr
    >>> v = np.linspace(0.2, 2.0, 30)
    >>> e = np.exp(-0.209 * v - 0.0296 * v**2) + np.random.default_rng(0).normal(0.0, 0.01, v.size)
    >>> fit = sr.identify.restitution(v, e)
    >>> round(fit.mean, 4), round(fit.scatter, 4)   # mean measured e, scatter about the law
    (0.7672, 0.0083)
    >>> barrier = sr.Barrier(-0.35, fit.random_law(seed=1))   # the law with its scatter, for a simulation
    >>> round(barrier.restitution.scatter, 4), round(barrier.restitution.law.z1, 4)
    (0.0083, -0.2141)
    """

    speed: np.ndarray = field(repr=False)
    data: np.ndarray = field(repr=False)
    best_fit: np.ndarray = field(repr=False)
    mean: float
    std: float
    scatter: float

    @property
    def law(self) -> ExponentialRestitution:
        """The fitted law, ready for :class:`~shiproll.Barrier`."""
        return ExponentialRestitution(min(self.params["z1"], 0.0), min(self.params["z2"], 0.0))

    @property
    def constant_law(self) -> ConstantRestitution:
        """A constant law at the mean measured ``e``."""
        return ConstantRestitution(min(max(self.mean, 0.0), 1.0))

    def random_law(self, seed: int = 0) -> RandomRestitution:
        """The fitted law with the measured scatter about it, drawn per impact from ``seed``."""
        return RandomRestitution(self.law, self.scatter, seed)

    def plot(self, ax=None, title=None):
        """Measured ``e`` against impact speed with the fitted law (:func:`shiproll.plotting.records.restitution`)."""
        from ..plotting.records import restitution as plot_restitution

        return plot_restitution(self.speed, self.data, law=self.law, ax=ax, title=title, scatter=self.scatter)


def _inputs(velocity_before, restitution_values):
    if restitution_values is None:
        table = velocity_before
        if not (hasattr(table, "data_vars") and "velocity_before" in table and "restitution" in table):
            raise TypeError("pass velocity_before and restitution arrays, or the table of "
                            "shiproll.analysis.detect_impacts (with velocity_before and restitution)")
        velocity_before, restitution_values = table["velocity_before"].values, table["restitution"].values
    v = finite_array("velocity_before", velocity_before, min_size=0)
    e = finite_array("restitution", restitution_values, min_size=0)
    if v.shape != e.shape:
        raise ValueError(f"velocity_before and restitution need the same length, got {v.size} and {e.size}; "
                         "pass one value of each per impact")
    if np.any(e < 0):
        raise ValueError(f"restitution holds a negative value ({e.min():g}); e = |v+ / v-| is never negative")
    if np.any(v == 0):
        raise ValueError("velocity_before holds a zero impact speed; drop impacts that arrive at rest")
    return np.abs(v), e


def restitution(velocity_before, restitution=None, *, terms=("z1", "z2"), max_e: float = 1.5,
                min_velocity=None) -> RestitutionFit:
    """Fit the exponential law ``e(v) = exp(z1 |v| + z2 v^2)``, ``z1, z2 <= 0``, to measured impacts.

    Bounded linear least squares of ``ln e`` starts a bounded nonlinear least-squares fit of ``e`` itself, so
    that every impact weighs by its error in ``e``. Standard errors come from the Jacobian.

    Parameters
    ----------
    velocity_before : array_like or xarray.Dataset
        Roll velocity just before each impact [rad/s] (its sign is ignored), or the table of
        :func:`shiproll.analysis.detect_impacts` (then leave ``restitution`` out).
    restitution : array_like, optional
        Measured ``e = |v+ / v-|`` of each impact [1].
    terms : sequence of {"z1", "z2"}
        Coefficients fitted; the other stays 0 (e.g. ``("z1",)`` for ``e = exp(z1 |v|)``).
    max_e : float
        Impacts with ``e`` above this are refused as detection errors (an impact cannot gain energy).
    min_velocity : float, optional
        Impacts slower than this [rad/s] are left out (and counted in ``notes``): their ``e`` is the ratio of
        two velocities within the noise, as in the chattering tail of a record. Given the table of
        :func:`shiproll.analysis.detect_impacts`, the default is 10 times its ``velocity_noise``; given arrays,
        every impact is used.

    Returns
    -------
    RestitutionFit
        ``params`` ``z1`` [s/rad], ``z2`` [s^2/rad^2] with ``stderr``; ``law``, ``random_law(seed)``,
        ``constant_law``, ``mean``, ``std``, ``scatter``.

    Examples
    --------
    >>> import numpy as np, shiproll as sr
    >>> v = np.linspace(0.2, 2.0, 30)
    >>> fit = sr.identify.restitution(v, np.exp(-0.209 * v - 0.0296 * v**2))
    >>> round(fit.params["z1"], 4), round(fit.params["z2"], 4)
    (-0.209, -0.0296)
    """
    notes = []
    table = velocity_before if restitution is None else None
    speed, e = _inputs(velocity_before, restitution)
    if min_velocity is None and table is not None and "velocity_noise" in table.attrs:
        min_velocity = 10.0 * float(table.attrs["velocity_noise"])
        why = "10 times the velocity noise of the detection"
    else:
        why = "min_velocity"
    if table is not None and int(table.attrs.get("n_rejected", 0)):
        notes.append(f"{int(table.attrs['n_rejected'])} candidate impact(s) were rejected by the detection (too "
                     "close to the record ends or to the next impact for the one-sided fits, or no velocity reversal)")
    if min_velocity is not None:
        slow = speed < float(min_velocity)
        if slow.any():
            notes.append(f"{int(slow.sum())} impact(s) slower than {float(min_velocity):.3g} rad/s ({why}) left "
                         "out: their e is a ratio of velocities within the noise (chattering, the record's tail)")
            speed, e = speed[~slow], e[~slow]
    if isinstance(terms, str):
        terms = (terms,)
    terms = tuple(terms)
    if not terms or any(k not in _UNITS for k in terms) or len(set(terms)) != len(terms):
        raise ValueError(f"terms={terms!r} must name z1 and/or z2 once each; e.g. terms=('z1', 'z2')")
    if e.size <= len(terms):
        raise ValueError(f"{e.size} impact(s) cannot fix {len(terms)} coefficient(s); record more impacts"
                         + (f" ({notes[-1]})" if notes else ""))
    if np.any(e > max_e):
        raise ValueError(f"restitution holds e={e.max():.3g} > max_e={max_e:g}, which no impact can give; check "
                         "the detected impacts (barrier angle, window) or raise max_e")
    powers = {"z1": 1, "z2": 2}
    design = np.column_stack([speed ** powers[k] for k in terms])
    pos = e > 0
    start = lsq_linear(design[pos], np.log(e[pos]), bounds=(-np.inf, 0.0)).x if pos.sum() > len(terms) else \
        np.full(len(terms), -0.1)
    start = np.minimum(start, -1e-9)
    sol = least_squares(lambda z: np.exp(design @ z) - e, start, jac=lambda z: design * np.exp(design @ z)[:, None],
                        bounds=(-np.inf, 0.0), method="trf", xtol=1e-12, ftol=1e-12, gtol=1e-12)
    fixed = {k: 0.0 for k in _UNITS if k not in terms}
    fit_e = np.exp(design @ sol.x)
    dof = e.size - len(terms)
    out = from_least_squares(
        RestitutionFit, sol, list(terms), start, method="restitution law exp(z1 |v| + z2 v^2)", units=_UNITS,
        fixed=fixed, message=f"bounded least squares of e over {e.size} impacts: {sol.message.rstrip('.')}",
        speed=speed, data=e, best_fit=fit_e, mean=float(e.mean()),
        std=float(e.std(ddof=1)) if e.size > 1 else math.nan,
        scatter=float(math.sqrt(np.dot(sol.fun, sol.fun) / dof)),
    )
    out.notes = notes
    return out
