"""Exceedance and capsize statistics from realisations.

For each event (``|roll| >= angle``, and capsize) over ``n`` realisations of exposure ``T``:

* the **counted probability** ``k / n`` with its exact (Clopper-Pearson) confidence interval;
* the **Poisson rate** ``lambda = k / R`` fitted to the first-passage times censored at ``T``
  (``R`` the summed time at risk), its exact interval from the chi-square quantiles
  ``chi2(a/2; 2k) / 2R`` and ``chi2(1 - a/2; 2k + 2) / 2R``, the probability ``1 - exp(-lambda T)`` it
  implies, and the mean first-passage time ``1 / lambda``. The rate is the estimate to use where events
  are rare (it carries to other exposures), but only where it is constant: **the check** splits the
  exposure in halves and tests the events in the first half against ``Binomial(k, R1 / R)`` (exact,
  two-sided). A small p-value says the hazard changes with time (frequent events, or a warm-up
  that was too short) and the rate must not be extrapolated.
"""

from __future__ import annotations

import math

import numpy as np
import xarray as xr
from scipy import stats

from .._metadata import attrs
from .._validation import finite_float
from .run import check_exposure


def _level(level) -> float:
    c = finite_float("level", level)
    if not 0.0 < c < 1.0:
        raise ValueError(f"level={c} must be a confidence level between 0 and 1, e.g. 0.95")
    return c


def clopper_pearson(k, n, level=0.95):
    """Exact binomial confidence interval ``(lower, upper)`` of a probability from ``k`` events in ``n``.

    Examples
    --------
    >>> from shiproll.seaway import clopper_pearson
    >>> [round(x, 4) for x in clopper_pearson(0, 100)]   # the "rule of three" bound is 3/n
    [0.0, 0.0362]
    """
    k, n = np.asarray(k, dtype=float), np.asarray(n, dtype=float)
    if np.any(n < 1) or np.any(k < 0) or np.any(k > n):
        raise ValueError(f"need 0 <= k <= n and n >= 1 for a binomial interval, got k={k} and n={n}")
    a = 1.0 - _level(level)
    with np.errstate(invalid="ignore"):
        lo = np.where(k > 0, stats.beta.ppf(0.5 * a, k, n - k + 1), 0.0)
        hi = np.where(k < n, stats.beta.ppf(1.0 - 0.5 * a, k + 1, n - k), 1.0)
    return (float(lo), float(hi)) if lo.ndim == 0 else (lo, hi)


def poisson_rate(k, time_at_risk, level=0.95):
    """Rate ``k / R`` [1/s] and its exact Poisson interval ``(rate, lower, upper)``.

    Examples
    --------
    >>> from shiproll.seaway import poisson_rate
    >>> [round(x * 3600, 3) for x in poisson_rate(4, 3600.0)]   # per hour
    [4.0, 1.09, 10.242]
    """
    k = np.asarray(k, dtype=float)
    R = np.asarray(time_at_risk, dtype=float)
    if np.any(R <= 0):
        raise ValueError(f"time_at_risk must be positive, got {R}; the realisations ran no time")
    a = 1.0 - _level(level)
    lo = np.where(k > 0, stats.chi2.ppf(0.5 * a, 2.0 * np.maximum(k, 1e-300)) / (2.0 * R), 0.0)
    hi = stats.chi2.ppf(1.0 - 0.5 * a, 2.0 * k + 2.0) / (2.0 * R)
    out = (k / R, lo, hi)
    return tuple(float(x) for x in out) if k.ndim == 0 else out


def rate_constancy(times, exposure) -> float:
    """p-value of a constant hazard over ``[0, exposure]`` from first-passage ``times`` (NaN: censored).

    Events in the first half against ``Binomial(k, R1 / (R1 + R2))`` with ``R1, R2`` the times at risk in
    the halves (exact two-sided test); NaN when there is no event.

    Parameters
    ----------
    times : array_like
        First-passage time of each realisation [s]; NaN (or a time past ``exposure``) where the event did
        not happen.
    exposure : float
        Exposure of each realisation [s].

    Returns
    -------
    float
        The p-value [1]; small values say the hazard changes with time.

    Examples
    --------
    >>> import numpy as np
    >>> from shiproll.seaway import rate_constancy
    >>> rng = np.random.default_rng(2)
    >>> round(rate_constancy(rng.exponential(500.0, 200), 300.0), 3)   # a constant hazard
    0.522
    >>> early = np.r_[np.linspace(5.0, 60.0, 20), np.full(20, np.nan)]   # every event in the first minute
    >>> rate_constancy(early, 300.0) < 1e-4
    True
    """
    T = check_exposure(exposure)
    t = np.asarray(times, dtype=float)
    event = np.isfinite(t) & (t <= T)
    tau = np.where(event, t, T)
    r1 = np.minimum(tau, 0.5 * T).sum()
    r2 = np.clip(tau - 0.5 * T, 0.0, None).sum()
    k = int(event.sum())
    if k == 0 or r2 <= 0.0:
        return math.nan
    k1 = int((event & (t < 0.5 * T)).sum())
    return float(stats.binomtest(k1, k, r1 / (r1 + r2)).pvalue)


def event_statistics(times, exposure, level=0.95) -> dict:
    """All statistics of one event from first-passage ``times`` [s] (NaN: no event), as a dict of floats.

    Parameters
    ----------
    times : array_like
        First-passage time of each realisation [s]; NaN (or a time past ``exposure``) where the event did
        not happen.
    exposure : float
        Exposure of each realisation [s].
    level : float
        Confidence level of the intervals.

    Returns
    -------
    dict
        ``event_count``, ``realisations_used``; the counted ``event_probability`` [1] with its
        Clopper-Pearson ``_lower`` and ``_upper``; ``time_at_risk`` [s]; the Poisson ``event_rate`` [1/s]
        with its interval; the ``rate_probability`` ``1 - exp(-rate exposure)`` [1] with its interval;
        ``rate_constancy_p_value`` (:func:`rate_constancy`); ``mean_first_passage_time`` [s].

    Examples
    --------
    >>> import numpy as np
    >>> from shiproll.seaway import event_statistics
    >>> times = [12.0, 250.0, np.nan, 40.0, np.nan, np.nan, np.nan, np.nan]   # 3 events in 8 runs of 300 s
    >>> st = event_statistics(times, exposure=300.0)
    >>> st["event_probability"], round(st["event_probability_lower"], 4), round(st["event_probability_upper"], 4)
    (0.375, 0.0852, 0.7551)
    >>> st["time_at_risk"], round(st["mean_first_passage_time"], 1)   # 302 s + 5 x 300 s at risk, / 3 events
    (1802.0, 600.7)
    """
    T = check_exposure(exposure)
    t = np.asarray(times, dtype=float).ravel()
    n = t.size
    if n == 0:
        raise ValueError("no realisations to count; run at least one")
    event = np.isfinite(t) & (t <= T)
    k = int(event.sum())
    R = float(np.where(event, t, T).sum())
    lo, hi = clopper_pearson(k, n, level)
    rate, rlo, rhi = poisson_rate(k, R, level) if R > 0 else (math.inf, math.inf, math.inf)
    prob = lambda r: -math.expm1(-r * T)  # noqa: E731
    return {"event_count": k, "realisations_used": n, "event_probability": k / n, "event_probability_lower": lo,
            "event_probability_upper": hi, "time_at_risk": R, "event_rate": rate, "event_rate_lower": rlo,
            "event_rate_upper": rhi, "rate_probability": prob(rate), "rate_probability_lower": prob(rlo),
            "rate_probability_upper": prob(rhi), "rate_constancy_p_value": rate_constancy(t, T),
            "mean_first_passage_time": 1.0 / rate if rate > 0 else math.inf}


def exceedance(ds: xr.Dataset, *, exposure=None, level=0.95) -> xr.Dataset:
    """Probability of exceeding each angle, and of capsize, within the exposure, with confidence intervals.

    Parameters
    ----------
    ds : xarray.Dataset
        From :func:`shiproll.seaway.run`.
    exposure : float, optional
        Exposure [s] the probabilities refer to, at most the simulated one (default).
    level : float
        Confidence level of the intervals.

    Returns
    -------
    xarray.Dataset
        Over ``angle``: the variables of :func:`event_statistics`; the same with the prefix
        ``capsize_`` for capsize (scalars); ``upcrossing_rate`` of ``+angle`` per time at risk (each
        realisation's time until it capsizes, or the whole exposure), with that time as
        ``upcrossing_time_at_risk``.

    Examples
    --------
    >>> import shiproll as sr
    >>> case = sr.seaway.DeadShip(sr.RollModel(0.6, zeta=0.05), sr.seaway.SeaState(hs=2.0, tp=10.0))
    >>> ds = sr.seaway.run(case, exposure=300.0, realisations=8, seed=1, angles=[0.02, 0.5])
    >>> st = sr.seaway.exceedance(ds)
    >>> st.event_probability.values.tolist()
    [1.0, 0.0]
    """
    T_sim = float(ds.attrs["exposure"])
    T = T_sim if exposure is None else check_exposure(exposure)
    if T > T_sim * (1 + 1e-12):
        raise ValueError(f"exposure={T} s is longer than the {T_sim} s simulated; use the rate (event_rate) to carry "
                         "the probability further, or simulate longer")
    keep = ds.warmup_capsized.values == 0
    fpt = ds.first_passage_time.values[keep]
    rows = [event_statistics(fpt[:, j], T, level) for j in range(ds.angle.size)]
    names = list(rows[0])
    data = {name: ("angle", np.array([r[name] for r in rows]), attrs(name)) for name in names}
    cap = event_statistics(ds.capsize_time.values[keep], T, level)
    for name, value in cap.items():
        a = attrs(name)
        data[f"capsize_{name}"] = ((), value, {**a, "long_name": "capsize: " + a["long_name"]})
    if T == T_sim:  # per time at risk: a realisation counts until it capsizes, or to the end of the exposure
        ct = ds.capsize_time.values[keep]
        at_risk = float(np.where(np.isfinite(ct) & (ct <= T_sim), ct, T_sim).sum())
        data["upcrossing_rate"] = ("angle", ds.upcrossing_count.values[keep].sum(axis=0) / max(at_risk, 1e-300),
                                   attrs("upcrossing_rate"))
        data["upcrossing_time_at_risk"] = ((), at_risk, attrs("upcrossing_time_at_risk"))
    data["exposure"] = ((), T, attrs("exposure_time"))
    return xr.Dataset(data, coords={"angle": ds.angle}, attrs={**ds.attrs, "confidence_level": level,
                      "exposure": T, "statistics": "Clopper-Pearson for counts; exact Poisson for rates"})
