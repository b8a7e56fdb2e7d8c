"""Impacts against a barrier (an ice floe, a fender) in irregular seas.

Each realisation is simulated by :func:`shiproll.simulate` (events located exactly, chattering and
sticking handled by the engine) with its own seeded wave phases and, for a
:class:`~shiproll.RandomRestitution`, its own restitution seed, so the scatter of ``e`` measured in
the tank enters impact by impact. Reported per impact after the warm-up: time, velocity before and
after, restitution ``e = |v+ / v-|`` and the angular impulse ``I_total (1 + e) |v-|`` (per unit inertia
where ``I_total`` is not known); per realisation the number of impacts; and the rate of impacts per
hour with its exact Poisson interval.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import xarray as xr

from .._metadata import attrs
from .._validation import count, nonnegative_float
from ..barrier import Barrier, RandomRestitution
from ..simulate import simulate
from .case import DeadShip
from .run import check_exposure
from .statistics import poisson_rate


def impacts(case: DeadShip, barrier: Barrier, *, exposure, realisations, seed=0, warmup=None, n_components=None,
            capsize_angle=None, level=0.95, rtol=1e-8, atol=1e-10) -> xr.Dataset:
    """Impacts of ``realisations`` of ``exposure`` seconds against ``barrier``.

    Parameters
    ----------
    case : DeadShip
    barrier : Barrier
        Its restitution may be random (:class:`~shiproll.RandomRestitution`): realisation ``k`` then
        draws with a seed of its own, derived from ``seed``.
    exposure, realisations, seed, warmup, n_components, capsize_angle
        As for :func:`shiproll.seaway.run` (warm-up default 20 natural periods).
    level : float
        Confidence level of the impact rate.
    rtol, atol : float
        Tolerances of :func:`shiproll.simulate`.

    Returns
    -------
    xarray.Dataset
        Over ``impact``: ``impact_realisation``, ``impact_time`` (from the start of the exposure),
        ``velocity_before``, ``velocity_after``, ``restitution``, ``impulse``; over ``realisation``:
        ``impact_total``, ``capsized``; scalars ``impact_rate`` [1/h] with ``impact_rate_lower`` and
        ``impact_rate_upper``.

    Examples
    --------
    >>> import math, shiproll as sr
    >>> case = sr.seaway.DeadShip(sr.RollModel(1.0, zeta=0.05), sr.seaway.SeaState(hs=2.0, tp=7.0))
    >>> ds = sr.seaway.impacts(case, sr.Barrier(math.radians(-5), 0.73), exposure=300.0, realisations=2,
    ...                        n_components=32)
    >>> bool((ds.restitution.round(12) == 0.73).all()) and int(ds.impact_total.sum()) > 0
    True
    """
    if not isinstance(case, DeadShip):
        raise TypeError(f"case must be a shiproll.seaway.DeadShip, got {type(case).__name__}")
    if not isinstance(barrier, Barrier):
        raise TypeError(f"barrier must be a shiproll.Barrier, got {type(barrier).__name__}")
    T = check_exposure(exposure)
    n = count("realisations", realisations)
    model = case.model
    wu = 20.0 * 2.0 * math.pi / model.omega_n if warmup is None else nonnegative_float("warmup", warmup)
    seeds = case.seeds(seed, n)
    e_seeds = np.random.SeedSequence([int(seed), 1]).generate_state(n, np.uint32)
    rows, totals, capsized = [], np.zeros(n, np.int64), np.zeros(n, np.int8)
    for k in range(n):
        xi = case.excitation(seed=seed, realisation=k, n_components=n_components, _seeds=seeds)
        b = barrier
        if isinstance(barrier.restitution, RandomRestitution):
            b = Barrier(barrier.angle, dataclasses.replace(barrier.restitution, seed=int(e_seeds[k])))
        r = simulate(model, xi, barrier=b, y0=(max(0.0, barrier.angle), 0.0), t_span=(0.0, wu + T),
                     t_eval=np.array([0.0]), rtol=rtol, atol=atol, capsize_angle=capsize_angle)
        imp = r.impacts
        keep = imp["time"] >= wu
        for t, vb, va in zip(imp["time"][keep], imp["velocity_before"][keep], imp["velocity_after"][keep]):
            rows.append((k, t - wu, vb, va))
        totals[k] = int(keep.sum())
        capsized[k] = 1 if r.capsized and r.capsize_time >= wu else 0
    tab = np.array(rows, dtype=float).reshape(-1, 4)
    vb, va = tab[:, 2], tab[:, 3]
    e = np.abs(va) / np.abs(vb)
    inertia = case.total_inertia
    impulse = (1.0 if inertia is None else inertia) * (1.0 + e) * np.abs(vb)
    imp_attrs = ({"long_name": "angular impulse of the impact I_total (1 + e) |v-|", "units": "N m s"}
                 if inertia is not None else
                 {"long_name": "impulse of the impact per unit inertia (1 + e) |v-|", "units": "rad/s"})
    rate, lo, hi = poisson_rate(int(totals.sum()), n * T, level)
    return xr.Dataset(
        {"impact_realisation": ("impact", tab[:, 0].astype(np.int64), attrs("realisation")),
         "impact_time": ("impact", tab[:, 1], attrs("impact_time_exposure")),
         "velocity_before": ("impact", vb, attrs("velocity_before")),
         "velocity_after": ("impact", va, attrs("velocity_after")),
         "restitution": ("impact", e, attrs("restitution")),
         "impulse": ("impact", impulse, imp_attrs),
         "impact_total": ("realisation", totals, attrs("impact_total")),
         "capsized": ("realisation", capsized, attrs("capsized")),
         "impact_rate": ((), 3600.0 * rate, attrs("impact_rate")),
         "impact_rate_lower": ((), 3600.0 * lo, attrs("impact_rate_lower")),
         "impact_rate_upper": ((), 3600.0 * hi, attrs("impact_rate_upper"))},
        coords={"impact": ("impact", np.arange(len(tab)), attrs("impact")),
                "realisation": ("realisation", np.arange(n), attrs("realisation"))},
        attrs={"exposure": T, "warmup": wu, "seed": int(seed), "barrier_angle": barrier.angle,
               "restitution": repr(barrier.restitution), "confidence_level": level,
               "note": "impacts after the warm-up; a capsized realisation counts the impacts before its capsize"})
