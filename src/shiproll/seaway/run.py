"""Many realisations of a ship in a seaway, integrated together by the ensemble engine.

Each realisation is one system of :func:`shiproll.ensemble.run_systems` (its own wave and gust phases),
sampled every ``sample_dt``: the lockstep RK4 kernel steps them on all cores, with the roll moment
tabulated at the RK4 stage times (:mod:`.tabulate`; ``benchmarks/bench_seaway.py`` measures it). The
samples are reduced batch by batch to what the statistics need: capsize time, first-passage time of
each angle, up-crossing counts and the peak roll angle, so long exposures stay in little memory.

The exposure clock starts after a warm-up from rest (default 20 natural periods) so that the roll is
stationary when it starts; a realisation that capsizes during the warm-up is flagged and left out of
the statistics.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import numpy as np
import xarray as xr

from .._metadata import attrs
from .._validation import count, finite_float, flag, nonnegative_float
from ..ensemble import run_systems
from ..simulate import capsize_limits
from .case import DeadShip
from .tabulate import harmonic_table


def check_exposure(exposure) -> float:
    """The exposure time [s], refused unless positive and finite."""
    t = finite_float("exposure", exposure)
    if t <= 0.0:
        raise ValueError(f"exposure={t} s is not positive; an event needs time to happen, pass the exposure time in "
                         "s (3600 for one hour)")
    return t


def _angles(angles, cap):
    if angles is None:
        top = min(cap, math.radians(80.0))
        a = np.radians(np.arange(5.0, 85.0, 5.0))
        return a[a < top * (1.0 - 1e-6)]
    a = np.atleast_1d(np.asarray(angles, dtype=float))
    if a.ndim != 1 or a.size == 0 or not np.all(np.isfinite(a)) or np.any(a <= 0) or np.any(np.diff(a) <= 0):
        raise ValueError(f"angles must be increasing positive roll angles in rad, got {angles!r}")
    if a[-1] > math.pi:
        raise ValueError(f"angles go up to {a[-1]} rad, beyond pi; they look like degrees: pass np.radians(...)")
    return a


def _crossings(phi, i0, angles, sample_dt, cap_time):
    """First passage of |phi| >= a after sample ``i0`` (interpolated), up/down-crossings of +a / -a."""
    b, ns = phi.shape
    x = phi[:, i0:]
    ax = np.abs(x)
    fpt = np.full((b, angles.size), np.nan)
    up = np.zeros((b, angles.size), np.int64)
    down = np.zeros((b, angles.size), np.int64)
    finite = np.isfinite(x)
    for j, a in enumerate(angles):
        hit = ax >= a
        first = np.where(hit.any(axis=1), hit.argmax(axis=1), -1)
        for r in np.flatnonzero(first >= 0):
            i = first[r]
            if i == 0:
                fpt[r, j] = 0.0
            else:
                lo, hi = ax[r, i - 1], ax[r, i]
                fpt[r, j] = sample_dt * (i - 1 + (a - lo) / (hi - lo))
        miss = (first < 0) & np.isfinite(cap_time)  # passed between the last sample and the capsize
        fpt[miss, j] = cap_time[miss]
        pair = finite[:, :-1] & finite[:, 1:]
        up[:, j] = ((x[:, :-1] < a) & (x[:, 1:] >= a) & pair).sum(axis=1)
        down[:, j] = ((x[:, :-1] > -a) & (x[:, 1:] <= -a) & pair).sum(axis=1)
    return fpt, up, down


def _reduce(ds, i0, dt, T, ang, ns, record) -> dict:
    """One batch's samples reduced to capsize, first passage, crossings and peak (and the record)."""
    phi = ds.roll_angle.values
    ct = ds.capsize_time.values - i0 * dt
    wcap = ct < 0.0
    ct = np.where(wcap | (ct > T), np.nan, ct)
    phi_exp = phi[:, i0:]
    finite = np.isfinite(phi_exp)
    peak = np.where(finite.any(axis=1), np.abs(np.where(finite, phi_exp, 0.0)).max(axis=1), np.nan)
    with warnings.catch_warnings(), np.errstate(all="ignore"):  # a realisation capsized early has no samples
        warnings.simplefilter("ignore", RuntimeWarning)
        var = np.where(np.isfinite(ct) | wcap, np.nan, np.nanvar(phi_exp[:, :ns - i0], axis=1))
    fpt, up, down = _crossings(phi, i0, ang, dt, ct)
    fpt = np.where(fpt <= T, fpt, np.nan)
    fpt[wcap] = np.nan
    peak[wcap] = np.nan
    out = {"cap": np.isfinite(ct), "capt": ct, "wcap": wcap, "peak": peak, "var": var, "fpt": fpt, "up": up, "down": down}
    if record:
        out["rec"] = phi_exp[:, :ns - i0]
    return out


def run(case: DeadShip, *, exposure, realisations, seed=0, angles=None, warmup=None, sample_dt=None,
        steps_per_sample=4, n_components=None, capsize_angle=None, record=False, batch=64, forcing="table",
        max_work=None) -> xr.Dataset:
    """Simulate ``realisations`` of ``exposure`` seconds of a ship in a seaway.

    Parameters
    ----------
    case : DeadShip
        The ship, the sea state and the wind.
    exposure : float
        Exposure time [s] after the warm-up, > 0.
    realisations : int
        Independent realisations (wave and gust phases).
    seed : int
        Seed of all realisations; realisation ``k`` is the same whatever ``batch``.
    angles : array_like, optional
        Roll angles [rad] whose first passage (``|phi| >= angle``) and crossings are recorded; default
        5, 10, ... degrees below the capsize angle (and 80 degrees).
    warmup : float, optional
        Time from rest before the exposure starts [s]; default 20 natural periods.
    sample_dt : float, optional
        Sampling interval [s]; default a tenth of the shortest period present (natural, wave, gust).
    steps_per_sample : int
        RK4 steps per sample.
    n_components : int, optional
        Wave components per realisation, in equal bins of the sea's band. Their frequencies are jittered
        inside the bins, so the record does not repeat after ``2 pi / dw`` as one of equally spaced
        components would. None (default): bins placed where the roll responds, as many as make the roll
        hold ``shiproll.waves.EFFECTIVE_COMPONENTS`` effective components (:meth:`DeadShip.wave_bins`);
        the counts used and the effective components of waves and gusts are in the attributes.
    capsize_angle : None, float, (port, starboard) or False
        As for :func:`shiproll.simulate` (default: the angles of vanishing stability).
    record : bool
        Keep the sampled roll angle of the exposure (``roll_angle`` over ``realisation, time``).
    batch : int
        Realisations integrated at once (memory: ``batch`` x samples x 16 bytes).
    forcing : {"table", "harmonics"}
        How the kernel gets the roll moment: ``"table"`` tabulated at every RK4 stage time
        (:mod:`.tabulate`, the same RK4 solution at a fraction of the cost; 16 bytes per half step per
        realisation of a batch), ``"harmonics"`` the sum of sines evaluated at each stage.
    max_work : float, optional
        RK4 step budget per batch (see :func:`shiproll.ensemble.run_systems`).

    Returns
    -------
    xarray.Dataset
        Over ``realisation`` (and ``angle``): ``capsized``, ``capsize_time`` (from the start of the
        exposure), ``warmup_capsized``, ``peak_roll_angle``, ``roll_variance``, ``first_passage_time``,
        ``upcrossing_count`` (of ``+angle``), ``downcrossing_count`` (of ``-angle``); the case in attrs.

    Examples
    --------
    >>> import shiproll as sr
    >>> case = sr.seaway.DeadShip(sr.RollModel(0.6, zeta=0.05), sr.seaway.SeaState(hs=2.0, tp=10.0))
    >>> ds = sr.seaway.run(case, exposure=300.0, realisations=4, seed=1, angles=[0.05, 0.1])
    >>> ds.first_passage_time.dims
    ('realisation', 'angle')
    """
    if not isinstance(case, DeadShip):
        raise TypeError(f"case must be a shiproll.seaway.DeadShip, got {type(case).__name__}")
    T = check_exposure(exposure)
    n = count("realisations", realisations)
    batch = count("batch", batch)
    record = flag("record", record)
    if forcing not in ("table", "harmonics"):
        raise ValueError(f"forcing must be 'table' (tabulated at the RK4 stage times) or 'harmonics', got {forcing!r}")
    hi_cap, lo_cap = capsize_limits(case.model, capsize_angle)
    ang = _angles(angles, min(hi_cap, -lo_cap))
    clock = _clock(case, T, sample_dt, warmup, steps_per_sample)
    ncomp = None if n_components is None else count("n_components", n_components)
    used = case.components_used(ncomp)
    batches = [_reduce(ds, clock.i0, clock.dt, T, ang, clock.ns, record)
               for ds in _batches(case, clock, n, batch, seed, ncomp, forcing, capsize_angle, max_work)]
    cat = {k: np.concatenate([r[k] for r in batches]) for k in batches[0]}
    data, coords = _variables(cat, n, ang, clock, record)
    meta = _attributes(case, clock, seed, used, forcing, (hi_cap, lo_cap))
    return xr.Dataset(data, coords=coords, attrs=meta)


@dataclass(frozen=True)
class _Clock:
    """The time grid of a run: sampling interval ``dt`` [s], ``i0`` samples of warm-up, ``ns`` samples in all
    (warm-up and exposure), ``steps`` RK4 steps per sample, the ``exposure`` [s]."""

    dt: float
    i0: int
    ns: int
    steps: int
    exposure: float


def _clock(case: DeadShip, exposure: float, sample_dt, warmup, steps_per_sample) -> _Clock:
    """The sampling of a run: a tenth of the shortest period present by default, 20 natural periods of warm-up."""
    model = case.model
    tn = 2.0 * math.pi / model.omega_n
    w_hi = max(model.omega_n, case.sea.band[1], 2.0 if case.wind is not None and case.wind.gusts else 0.0)
    dt = (2.0 * math.pi / w_hi) / 10.0 if sample_dt is None else finite_float("sample_dt", sample_dt)
    if dt <= 0.0:
        raise ValueError(f"sample_dt={dt} s is not positive; pass a sampling interval in s")
    wu = 20.0 * tn if warmup is None else nonnegative_float("warmup", warmup)
    i0 = int(round(wu / dt))
    ns = i0 + int(math.ceil(exposure / dt))
    steps = count("steps_per_sample", steps_per_sample, minimum=4)
    return _Clock(dt, i0, ns, steps, exposure)


def _batches(case: DeadShip, clock: _Clock, n: int, batch: int, seed, ncomp, forcing: str, capsize_angle, max_work):
    """The sampled runs of realisations ``0 .. n-1``, ``batch`` at a time (one Dataset of
    :func:`shiproll.ensemble.run_systems` per batch, in order)."""
    # the next batch's moments are built while the compiled kernel (which releases the GIL) runs this one,
    # on as many threads as numba's (numpy releases the GIL in the tables' products)
    from concurrent.futures import ThreadPoolExecutor

    import numba

    model, dt, ns = case.model, clock.dt, clock.ns
    seeds = case.seeds(seed, n)

    def one(k):
        xi = case.excitation(seed=seed, realisation=k, n_components=ncomp, _seeds=seeds)
        if forcing == "table":
            xi = harmonic_table(xi.harmonics(model), 0.0, ns * dt, dt / clock.steps)
        return (model, xi, None)

    builders = ThreadPoolExecutor(max(1, numba.get_num_threads()), thread_name_prefix="shiproll-seaway-build")

    def build(lo):
        return list(builders.map(one, range(lo, min(lo + batch, n))))

    starts = list(range(0, n, batch))
    with builders, ThreadPoolExecutor(1, thread_name_prefix="shiproll-seaway") as pool:
        nxt = pool.submit(build, starts[0])
        for b, lo in enumerate(starts):
            items = nxt.result()
            if b + 1 < len(starts):
                nxt = pool.submit(build, starts[b + 1])
            yield run_systems(items, y0=np.zeros((len(items), 2)), system=np.arange(len(items)), periods=ns,
                              period=dt, steps_per_period=clock.steps, capsize_angle=capsize_angle, max_work=max_work)


def _variables(cat: dict, n: int, ang, clock: _Clock, record: bool):
    """``(data_vars, coords)`` of the run's Dataset from the batches' reductions joined."""
    data = {
        "capsized": ("realisation", cat["cap"].astype(np.int8), attrs("capsized")),
        "capsize_time": ("realisation", cat["capt"], attrs("capsize_time_exposure")),
        "warmup_capsized": ("realisation", cat["wcap"].astype(np.int8), attrs("warmup_capsized")),
        "peak_roll_angle": ("realisation", cat["peak"], attrs("peak_roll_angle")),
        "roll_variance": ("realisation", cat["var"], attrs("roll_variance")),
        "first_passage_time": (("realisation", "angle"), cat["fpt"], attrs("first_passage_time")),
        "upcrossing_count": (("realisation", "angle"), cat["up"], attrs("upcrossing_count")),
        "downcrossing_count": (("realisation", "angle"), cat["down"], attrs("downcrossing_count")),
    }
    coords = {"realisation": ("realisation", np.arange(n), attrs("realisation")),
              "angle": ("angle", ang, attrs("exceedance_angle"))}
    if record:
        data["roll_angle"] = (("realisation", "time"), cat["rec"], attrs("roll_angle"))
        coords["time"] = ("time", clock.dt * np.arange(clock.ns - clock.i0), attrs("time"))
    return data, coords


def _attributes(case: DeadShip, clock: _Clock, seed, used: dict, forcing: str, caps) -> dict:
    """The run's attributes: its clock, the components used, the sea, the wind and the capsize angles
    ``caps = (starboard, port)``."""
    sea, wind = case.sea, case.wind
    return {"exposure": clock.exposure, "warmup": clock.i0 * clock.dt, "sample_dt": clock.dt,
            "steps_per_sample": clock.steps, "seed": int(seed),
            "n_components": used["wave"], "effective_wave_components": used["wave_effective"],
            "gust_components": used["gust"], "effective_gust_components": used["gust_effective"],
            "hs": sea.hs, "tp": sea.tp, "tz": sea.tz, "spectrum": sea.spectrum,
            "gamma": sea.gamma, "alpha0": case.alpha0, "roll_moment": case.wave_moment().name,
            "capsize_angle_starboard": caps[0], "capsize_angle_port": caps[1],
            "wind_speed": wind.speed if wind else 0.0,
            "wind_gusts": "Davenport (1961)" if wind and wind.gusts else "none",
            "method": "ensemble lockstep RK4, one system per realisation", "forcing": forcing,
            "note": "times from the start of the exposure, after the warm-up from rest; realisations that capsize "
                    "during the warm-up are flagged and left out of the statistics"}
