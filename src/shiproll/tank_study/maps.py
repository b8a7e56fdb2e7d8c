"""Outcome maps: capsize, impacts per period and peak roll against the excitation level, by the ensemble.

For one excitation family and motor speed, every barrier angle (and no barrier) and every level ``F`` of a
grid is one system of :func:`shiproll.ensemble.run_systems`; all of them run together in the lockstep kernel.
Two groups of trajectories:

* **from rest, waves built up** - the tank's protocol: the ship at rest at the upright, the barrier in place,
  the moment raised in the stages of :data:`~.envelope.RAMP` (one build-up unit each), then the full moment
  for :data:`~.envelope.SETTLE_UNITS` units of settling and :data:`~.envelope.MEASURE_UNITS` of measuring,
  sampled 16 times per principal period. This is the protocol of the calibration, so the free row of the map
  at the calibrated level is the reported envelope;
* **initial conditions** - a grid of starts over the accessible range (from the barrier, or -50 deg without
  one, to 50 deg; -3 to 3 rad/s), released into the full moment at once and run as long: which fraction
  capsizes is the uncertainty that a finite tank record (which of the coexisting motions it shows) leaves.

Per system: whether the built-up run capsizes (and when), impacts per principal period and the largest and
smallest roll over the measuring window (turning points refined between samples by the cubic through the
sampled angles and velocities), whether the motion repeats with the excitation's period (its period in those
periods, 0 when it does not within eight), and the fraction of the initial conditions that capsize.
:func:`simulated_point` runs one point of the map with :func:`shiproll.simulate` for checks.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import xarray as xr

from .._metadata import attrs
from .._validation import finite_array, count
from ..ensemble import forcing_period, run_systems
from ..status import CAPSIZED, DONE
from . import paper
from .envelope import MEASURE_UNITS, RAMP, SETTLE_UNITS, build_up_unit, settled_run
from .families import family_excitation

__all__ = ["outcome_maps", "simulated_point", "band", "band_mask", "band_edges", "map_row", "SAMPLES_PER_PERIOD"]

SAMPLES_PER_PERIOD = 16   #: samples of the built-up runs per principal period
STEPS_PER_SAMPLE = 8      #: RK4 steps per sample (128 per principal period)
IC_ANGLES, IC_VELOCITIES = 4, 3
IC_TOP = math.radians(50.0)
IC_VELOCITY = 3.0


def _rows(barriers):
    return [None if (b is None or not np.isfinite(b)) else float(b) for b in barriers]


def initial_conditions(barrier_angle, n_angles=IC_ANGLES, n_velocities=IC_VELOCITIES) -> np.ndarray:
    """The grid of starts (angle [rad], velocity [rad/s]) for one barrier angle (None: no barrier).

    Examples
    --------
    >>> import math
    >>> from shiproll.tank_study.maps import initial_conditions
    >>> y = initial_conditions(math.radians(-10))
    >>> y.shape, bool(y[:, 0].min() > math.radians(-10))
    ((12, 2), True)
    """
    lo = -IC_TOP if barrier_angle is None else barrier_angle
    phi = lo + (IC_TOP - lo) * (np.arange(n_angles) + 0.5) / n_angles
    vel = np.linspace(-IC_VELOCITY, IC_VELOCITY, n_velocities)
    return np.array([(p, v) for p in phi for v in vel])


def _turning_maxima(t, y, v):
    """Largest value of the cubic through (t_j, y_j, v_j), (t_j+1, y_j+1, v_j+1) on each interval where the
    velocity turns from positive to not positive (vectorised); -inf elsewhere."""
    h = np.diff(t)
    y0, y1, v0, v1 = y[:-1], y[1:], v[:-1], v[1:]
    turn = (v0 > 0.0) & (v1 <= 0.0)
    # y(s) = y0 + c1 s + c2 s^2 + c3 s^3, s in [0, 1]; y'(s) = 0 at the root of 3 c3 s^2 + 2 c2 s + c1 in (0, 1)
    c1 = v0 * h
    c2 = 3.0 * (y1 - y0) - (2.0 * v0 + v1) * h
    c3 = 2.0 * (y0 - y1) + (v0 + v1) * h
    A, B, C = 3.0 * c3, 2.0 * c2, c1
    # y' > 0 at s = 0 and <= 0 at s = 1: exactly one root in (0, 1]; the two roots in their stable form
    q = -0.5 * (B + np.where(B >= 0.0, 1.0, -1.0) * np.sqrt(np.maximum(B * B - 4.0 * A * C, 0.0)))
    with np.errstate(divide="ignore", invalid="ignore"):
        r1, r2 = q / A, C / q
    s = np.where((r1 >= 0.0) & (r1 <= 1.0), r1, r2)
    s = np.clip(np.nan_to_num(s, nan=1.0, posinf=1.0, neginf=0.0), 0.0, 1.0)
    val = y0 + s * (c1 + s * (c2 + s * c3))
    return np.where(turn, np.maximum(val, np.maximum(y0, y1)), -np.inf)


def _extremes(t, phi, v, impacts):
    """Largest and smallest angle of a sampled record; turning points refined between samples without an impact."""
    out = []
    quiet = impacts[1:] == 0
    for sign in (1.0, -1.0):
        x, dx = sign * phi, sign * v
        best = np.nanmax(x)
        refined = np.where(quiet, _turning_maxima(t, x, dx), -np.inf)
        out.append(sign * max(best, float(np.max(refined, initial=-np.inf))))
    return out[0], out[1]


def _period_of(sections, omega, tol=1e-3, qmax=8):
    """Smallest q <= qmax with which the section points (angle, velocity / omega) repeat; 0 if none."""
    z = np.column_stack([sections[:, 0], sections[:, 1] / omega])
    n = len(z)
    for q in range(1, qmax + 1):
        if n <= 2 * q:
            break
        d = np.max(np.abs(z[q:] - z[:-q]))
        if d < tol:
            return q
    return 0


def outcome_maps(model, family, motor_speed, levels, *, barriers=(None, *paper.BARRIER_ANGLES),
                 restitution=paper.RESTITUTION, constant_ratio=0.0, n_angles=IC_ANGLES, n_velocities=IC_VELOCITIES,
                 initial=True) -> xr.Dataset:
    """Outcome maps of one excitation family at one motor speed over barrier angles and excitation levels.

    Parameters
    ----------
    model : RollModel
    family : str
        A key of :data:`~.families.FAMILIES`.
    motor_speed : float
        [rad/s].
    levels : array_like
        Principal moment amplitudes ``F`` [1/s^2].
    barriers : sequence of float or None
        Barrier angles [rad]; None (or NaN) for no barrier.
    restitution : float or RestitutionLaw
        Restitution of every barrier.
    constant_ratio : float
        Constant moment per unit level [1] (the calibrated ``c / F``, so the excitation scales as a whole).
    n_angles, n_velocities : int
        Grid of initial conditions per barrier angle.
    initial : bool
        Run the initial-condition group too.

    Returns
    -------
    xarray.Dataset
        Over ``barrier_angle`` (NaN: none) and ``level``: ``capsized``, ``capsize_time``,
        ``impacts_per_period``, ``peak_angle``, ``lowest_angle``, ``response_period``; with ``initial``,
        ``capsize_fraction`` over the initial conditions.

    Examples
    --------
    >>> import math
    >>> from shiproll.tank_study import paper_model
    >>> from shiproll.tank_study.maps import outcome_maps
    >>> ds = outcome_maps(paper_model(), "single", 2.4, [8.0], barriers=[math.radians(-10)], initial=False)
    >>> float(ds.impacts_per_period[0, 0])
    1.0
    """
    levels = finite_array("levels", np.atleast_1d(levels))
    rows = _rows(barriers)
    n_angles, n_velocities = count("n_angles", n_angles), count("n_velocities", n_velocities)
    w1 = 2.0 * motor_speed
    T1 = 2.0 * math.pi / w1
    unit = build_up_unit(family, motor_speed)
    T_common, periodic = forcing_period(model, family_excitation(family, motor_speed, 1.0))
    q_common = int(round(T_common / T1)) if periodic else 1
    items, grid = [], []
    for b in rows:
        for F in levels:
            items.append((model, family_excitation(family, motor_speed, F, constant_ratio * F), paper.barrier(b, restitution)))
            grid.append((b, F))
    plan = _MapRuns(items, grid, family, motor_speed, constant_ratio, unit)
    built = _from_rest(plan)
    measured = _settle_and_measure(plan, built, q_common)
    out = _map_dataset(plan, rows, levels, built, measured)
    out.attrs["excitation_period"] = T_common if periodic else T1
    out.attrs["measured_periods"] = measured["n_meas"] / SAMPLES_PER_PERIOD
    out.attrs["method"] = "sr.ensemble.run_systems, lockstep RK4 at 128 steps per principal period"
    if initial:
        frac, n_ic = _initial_fraction(plan, rows, n_angles, n_velocities)
        out["capsize_fraction"] = (("barrier_angle", "level"), frac.reshape(out.capsized.shape),
                                   {"long_name": f"fraction of {n_ic} initial conditions that capsize", "units": "1"})
    return out


@dataclass(frozen=True)
class _MapRuns:
    """The systems of one map (``items`` for :func:`run_systems`, ``grid`` their ``(barrier, level)``) and the
    excitation they share."""

    items: list
    grid: list
    family: str
    motor_speed: float
    constant_ratio: float
    unit: float  #: build-up unit [s]

    @property
    def w1(self) -> float:
        """Principal wave frequency [rad/s]."""
        return 2.0 * self.motor_speed

    @property
    def T1(self) -> float:
        """Principal wave period [s]."""
        return 2.0 * math.pi / self.w1


def _stopped(ds, alive, t, cap_time, failed):
    """Record the capsizes (their times) and the failed runs of one ensemble run; return the two masks."""
    st = ds.status.values
    cap = st == CAPSIZED
    cap_time[alive[cap]] = t + ds.stop_time.values[cap]
    bad = (st != DONE) & ~cap
    failed[alive[bad]] = st[bad]
    return cap, bad


def _from_rest(plan: _MapRuns) -> dict:
    """Run every system from rest through the build-up stages of :data:`RAMP`."""
    n_sys = len(plan.items)
    alive = np.arange(n_sys)
    y = np.zeros((n_sys, 2))
    cap_time = np.full(n_sys, np.nan)
    failed = np.zeros(n_sys, np.int64)   # the status of a run that neither finished nor capsized
    t = 0.0
    steps_unit = int(round(plan.unit / plan.T1)) * SAMPLES_PER_PERIOD * STEPS_PER_SAMPLE
    for s in RAMP:
        stage = [(m, family_excitation(plan.family, plan.motor_speed, s * F, s * plan.constant_ratio * F), bar)
                 for (m, _, bar), (_, F) in zip(plan.items, plan.grid)]
        ds = run_systems(stage, y0=y[alive], system=alive, periods=1, period=plan.unit, steps_per_period=steps_unit,
                         phase=plan.w1 * t)
        cap, bad = _stopped(ds, alive, t, cap_time, failed)
        keep = ~cap & ~bad
        y[alive[keep]] = np.column_stack([ds.roll_angle.values[keep, -1], ds.roll_velocity.values[keep, -1]])
        alive = alive[keep]
        t += plan.unit
    return {"alive": alive, "y": y, "cap_time": cap_time, "failed": failed, "t": t}


def _settle_and_measure(plan: _MapRuns, built: dict, q_common: int) -> dict:
    """Run the survivors of the build-up under the full moment; the measures of the measuring window."""
    T1, alive, t = plan.T1, built["alive"], built["t"]
    n_sys = len(plan.items)
    n_samples = int(round((SETTLE_UNITS + MEASURE_UNITS) * plan.unit / T1)) * SAMPLES_PER_PERIOD
    ds = run_systems(plan.items, y0=built["y"][alive], system=alive, periods=n_samples,
                     period=T1 / SAMPLES_PER_PERIOD, steps_per_period=STEPS_PER_SAMPLE, phase=plan.w1 * t)
    cap, bad = _stopped(ds, alive, t, built["cap_time"], built["failed"])
    ipp = np.full(n_sys, np.nan)
    peak = np.full(n_sys, np.nan)
    low = np.full(n_sys, np.nan)
    rper = np.full(n_sys, -1, np.int64)
    start = int(round(SETTLE_UNITS * plan.unit / T1)) * SAMPLES_PER_PERIOD
    n_meas = n_samples - start
    tt = T1 / SAMPLES_PER_PERIOD * np.arange(n_samples + 1)
    phi_all, v_all, imp_all = ds.roll_angle.values, ds.roll_velocity.values, ds.impact_count.values
    for k, i in enumerate(alive):
        if cap[k] or bad[k]:
            continue
        ph, v, imp = phi_all[k, start:], v_all[k, start:], imp_all[k, start:]
        ipp[i] = imp[1:].sum() / (n_meas / SAMPLES_PER_PERIOD)
        peak[i], low[i] = _extremes(tt[start:], ph, v, imp)
        if imp[1:].any():   # an impact is the ship at the barrier: that is the smallest angle
            low[i] = min(low[i], plan.grid[i][0])
        sec = np.column_stack([ph[::SAMPLES_PER_PERIOD * q_common], v[::SAMPLES_PER_PERIOD * q_common]])
        rper[i] = _period_of(sec, plan.w1)
    return {"ipp": ipp, "peak": peak, "low": low, "rper": rper, "n_meas": n_meas}


def _map_dataset(plan: _MapRuns, rows, levels, built: dict, measured: dict) -> xr.Dataset:
    """The maps of the runs from rest over ``barrier_angle`` and ``level``."""
    shape = (len(rows), len(levels))

    def grid_of(x):
        return x.reshape(shape)

    dims = ("barrier_angle", "level")
    angle = np.array([np.nan if b is None else b for b in rows])
    return xr.Dataset(
        {
            "capsized": (dims, grid_of(np.isfinite(built["cap_time"])),
                         {"long_name": "capsized from rest with the waves built up", "units": "1"}),
            "capsize_time": (dims, grid_of(built["cap_time"]), attrs("capsize_time")),
            "impacts_per_period": (dims, grid_of(measured["ipp"]),
                                   {"long_name": "impacts per principal wave period over the measuring window",
                                    "units": "1"}),
            "peak_angle": (dims, grid_of(measured["peak"]),
                           {"long_name": "largest roll angle over the measuring window", "units": "rad"}),
            "lowest_angle": (dims, grid_of(measured["low"]),
                             {"long_name": "smallest roll angle over the measuring window", "units": "rad"}),
            "failed": (dims, grid_of(built["failed"]),
                       {"long_name": "status of a run from rest that neither finished nor capsized (0: none)",
                        "units": "1", "flag_meanings": "see shiproll.ensemble.STATUS_MEANINGS"}),
            "response_period": (dims, grid_of(measured["rper"]),
                                {"long_name": "period of the settled motion in periods of the excitation "
                                              "(0: not periodic within 8; -1: capsized)", "units": "1"}),
        },
        coords={"barrier_angle": ("barrier_angle", angle, {"long_name": "barrier angle (NaN: no barrier)",
                                                           "units": "rad"}),
                "level": ("level", levels, {"long_name": "principal moment amplitude per unit inertia",
                                            "units": "1/s^2"})},
        attrs={"family": plan.family, "motor_speed": plan.motor_speed, "constant_ratio": plan.constant_ratio,
               "build_up_unit": plan.unit},
    )


def _initial_fraction(plan: _MapRuns, rows, n_angles: int, n_velocities: int):
    """Fraction of the grid of initial conditions that capsizes under the full moment, per system; and the
    number of initial conditions."""
    n_sys = len(plan.items)
    n_levels = n_sys // len(rows)
    ics = [initial_conditions(b, n_angles, n_velocities) for b in rows]
    n_ic = len(ics[0])
    y0 = np.concatenate([np.tile(ics[r], (n_levels, 1)) for r in range(len(rows))])
    system = np.repeat(np.arange(n_sys), n_ic)
    total = int(round((len(RAMP) + SETTLE_UNITS + MEASURE_UNITS) * plan.unit / plan.T1))
    di = run_systems(plan.items, y0=y0, system=system, periods=total, period=plan.T1,
                     steps_per_period=SAMPLES_PER_PERIOD * STEPS_PER_SAMPLE)
    return (di.status.values == CAPSIZED).reshape(n_sys, n_ic).mean(axis=1), n_ic


def simulated_point(model, family, motor_speed, level, barrier_angle=None, *, restitution=paper.RESTITUTION,
                    constant_ratio=0.0) -> dict:
    """One point of the map (from rest, waves built up) by :func:`shiproll.simulate`, for checking the ensemble.

    Returns
    -------
    dict
        ``capsized``, ``impacts_per_period``, ``peak_angle`` [rad], ``lowest_angle`` [rad].

    Examples
    --------
    >>> import math
    >>> from shiproll.tank_study import paper_model
    >>> from shiproll.tank_study.maps import simulated_point
    >>> p = simulated_point(paper_model(), "single", 2.4, 8.0, math.radians(-10))
    >>> p["capsized"], p["impacts_per_period"]
    (False, 1.0)
    """
    bar = paper.barrier(barrier_angle, restitution)
    res, t_full = settled_run(model, family, motor_speed, level, constant_ratio * level, bar)
    if res is None:
        return {"capsized": True, "impacts_per_period": math.nan, "peak_angle": math.nan, "lowest_angle": math.nan}
    unit = build_up_unit(family, motor_speed)
    T1 = math.pi / motor_speed
    t_meas = t_full + SETTLE_UNITS * unit
    inside = res.t >= t_meas
    times = np.asarray(res.impacts["time"]) if len(res.impacts) else np.empty(0)
    n_imp = int(np.count_nonzero(times > t_meas))
    periods = round((res.t[-1] - t_meas) / T1)
    return {"capsized": False, "impacts_per_period": n_imp / periods,
            "peak_angle": float(res.phi[inside].max()), "lowest_angle": float(res.phi[inside].min())}


def map_row(ds, barrier_angle):
    """The row of an outcome map at ``barrier_angle`` [rad] (None: the free row).

    Examples
    --------
    >>> import math
    >>> from shiproll.tank_study.maps import map_row, outcome_maps  # doctest: +SKIP
    """
    angles = ds.barrier_angle.values
    if barrier_angle is None or not np.isfinite(barrier_angle):
        hit = np.flatnonzero(np.isnan(angles))
    else:
        hit = np.flatnonzero(np.abs(angles - barrier_angle) < 1e-9)
    if hit.size == 0:
        what = "no barrier" if barrier_angle is None else f"barrier angle {math.degrees(barrier_angle):g} deg"
        raise ValueError(f"the map has no row for {what}; its rows are {np.degrees(angles).round(6).tolist()} deg")
    return ds.isel(barrier_angle=int(hit[0]))


def band_mask(ds, barrier_angle, *, free=None) -> np.ndarray:
    """Per level of the map: whether the built-up run at ``barrier_angle`` survives with one impact per period
    (within 0.05) and a smaller peak than the free roll (``free``: the free row's peak, default the map's).

    Examples
    --------
    >>> import math
    >>> from shiproll.tank_study.maps import band_mask   # doctest: +SKIP
    """
    row = map_row(ds, barrier_angle)
    if free is None:
        free_row = map_row(ds, None)
        free = free_row.peak_angle.values
        free_cap = free_row.capsized.values
    else:
        free_cap = np.zeros(ds.sizes["level"], bool)
    return ((~row.capsized.values) & (np.abs(row.impacts_per_period.values - 1.0) < 0.05)
            & ((row.peak_angle.values < free) | free_cap))


def band(ds, barrier_angle, *, free=None) -> list[tuple[float, float]]:
    """Level intervals [1/s^2] where the built-up run at ``barrier_angle`` survives with one impact per period
    and a smaller peak than the free roll at the same level: ``[(first level, last level), ...]``.

    ``free`` is the no-barrier row's peak (default: the map's NaN row).

    Examples
    --------
    >>> import math
    >>> from shiproll.tank_study import paper_model
    >>> from shiproll.tank_study.maps import band, outcome_maps
    >>> ds = outcome_maps(paper_model(), "single", 2.4, [4.0, 8.0, 16.0], initial=False,
    ...                   barriers=[None, math.radians(-10)])
    >>> band(ds, math.radians(-10))
    [(4.0, 8.0)]
    """
    ok = band_mask(ds, barrier_angle, free=free)
    levels = ds.level.values
    out, start = [], None
    for k, flag in enumerate(ok):
        if flag and start is None:
            start = k
        if (not flag or k == len(ok) - 1) and start is not None:
            end = k if flag else k - 1
            out.append((float(levels[start]), float(levels[end])))
            start = None
    return out


def band_edges(model, family, motor_speed, barrier_angle, coarse, *, restitution=paper.RESTITUTION,
               constant_ratio=0.0, refine=16) -> list[dict]:
    """Edges of each band of :func:`band` at ``barrier_angle``, refined on a finer grid of levels.

    Between the last coarse level inside a band and the first outside, ``refine`` levels are run again (with the
    free row, by the ensemble); the edge is the outermost fine level inside and its resolution the fine step.

    Parameters
    ----------
    coarse : xarray.Dataset
        A map of :func:`outcome_maps` with the free row and the ``barrier_angle`` row.
    Other parameters
        As for :func:`outcome_maps`.

    Returns
    -------
    list of dict
        Per band: ``lower``, ``upper`` [1/s^2], ``lower_resolution``, ``upper_resolution`` [1/s^2] (NaN where
        the band reaches the end of the grid), ``ended_by`` (what the first level above the band shows:
        ``"capsize"``, ``"impacts"``, ``"peak above the free roll"`` or ``"end of grid"``).

    Examples
    --------
    >>> import math
    >>> from shiproll.tank_study import paper_model
    >>> from shiproll.tank_study.maps import band_edges, outcome_maps
    >>> b = math.radians(-10)
    >>> ds = outcome_maps(paper_model(), "single", 2.4, [4.0, 8.0, 16.0], barriers=[None, b], initial=False)
    >>> e = band_edges(paper_model(), "single", 2.4, b, ds, refine=4)[0]
    >>> e["ended_by"], round(e["upper_resolution"], 3)
    ('capsize', 1.6)
    """
    levels = coarse.level.values
    out = []
    for lo, hi in band(coarse, barrier_angle):
        i_lo, i_hi = int(np.flatnonzero(levels == lo)[0]), int(np.flatnonzero(levels == hi)[0])
        edge = {"lower": lo, "upper": hi, "lower_resolution": math.nan, "upper_resolution": math.nan,
                "ended_by": "end of grid"}
        for side, i_in, i_out in (("lower", i_lo, i_lo - 1), ("upper", i_hi, i_hi + 1)):
            if not 0 <= i_out < len(levels):
                continue
            fine = np.linspace(levels[i_in], levels[i_out], refine + 2)
            ds = outcome_maps(model, family, motor_speed, fine, barriers=[None, barrier_angle],
                              restitution=restitution, constant_ratio=constant_ratio, initial=False)
            inside = band_mask(ds, barrier_angle)
            k = int(np.flatnonzero(~inside)[0]) - 1 if not inside.all() else len(fine) - 1
            edge[side] = float(fine[max(k, 0)])
            edge[f"{side}_resolution"] = float(abs(fine[1] - fine[0]))
            if side == "upper":
                j = min(k + 1, len(fine) - 1)
                row, free = map_row(ds, barrier_angle), map_row(ds, None)
                if bool(row.capsized[j]):
                    edge["ended_by"] = "capsize"
                elif abs(float(row.impacts_per_period[j]) - 1.0) >= 0.05:
                    edge["ended_by"] = "impacts"
                else:
                    edge["ended_by"] = "peak above the free roll"
                edge["upper_peak"] = float(row.peak_angle[max(k, 0)])
                edge["upper_free_peak"] = float(free.peak_angle[max(k, 0)])
                edge["upper_free_lowest"] = float(free.lowest_angle[max(k, 0)])
        out.append(edge)
    return out
