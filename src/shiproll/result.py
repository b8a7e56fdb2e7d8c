"""The result of one simulation, shaped like ``solve_ivp``'s, with impacts and stick intervals."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ._metadata import attrs
from .status import CAPSIZED, MESSAGES

IMPACT_DTYPE = np.dtype([("time", "f8"), ("angle", "f8"), ("velocity_before", "f8"), ("velocity_after", "f8")])
STICK_DTYPE = np.dtype([("start", "f8"), ("end", "f8"), ("angle", "f8"), ("kind", "U8")])
STICK_KINDS = ("friction", "barrier")

_MESSAGES = MESSAGES


@dataclass
class SimulationResult:
    """Trajectory, events and bookkeeping of :func:`shiproll.simulate`.

    Attributes
    ----------
    t, phi, dphi : ndarray
        Output times [s], roll angle [rad] and roll velocity [rad/s].
    impacts : structured ndarray
        One row per impact: ``time`` [s], ``angle`` [rad], ``velocity_before``, ``velocity_after`` [rad/s].
    sticks : structured ndarray
        One row per stick interval: ``start``, ``end`` [s], ``angle`` [rad], ``kind``
        (``"friction"``: held by dry friction; ``"barrier"``: resting on the barrier after chattering).
    status : int
        0 end of t_span reached, 1 capsized; negative: failure (see ``message``).

    Examples
    --------
    >>> import math, shiproll as sr
    >>> model = sr.RollModel(omega_n=1.0, zeta=0.05)
    >>> res = sr.simulate(model, sr.HarmonicMoment(0.3, 1.0), y0=(0.0, 0.0), t_span=(0.0, 30.0),
    ...                   barrier=sr.Barrier(math.radians(-5), 0.73))
    >>> res
    SimulationResult(status=0, message='reached the end of t_span at t=30 s', points=402, impacts=5, sticks=0)
    >>> res.y.shape, round(float(res.impacts["time"][0]), 3), round(math.degrees(res.impacts["angle"][0]), 3)
    ((2, 402), 4.64, -5.0)
    >>> res.to_xarray().impact_time.attrs["units"]
    's'
    """

    t: np.ndarray
    phi: np.ndarray
    dphi: np.ndarray
    impact_rows: np.ndarray = field(repr=False)
    stick_rows: np.ndarray = field(repr=False)
    status: int
    t_end: float
    counters: np.ndarray = field(repr=False)
    model: object = field(repr=False)
    excitation: object = field(repr=False)
    barrier: object = field(repr=False)
    formulation: str
    capsize_limits: tuple = field(repr=False)
    sys: tuple = field(repr=False)

    def __post_init__(self):
        imp = np.zeros(len(self.impact_rows), IMPACT_DTYPE)
        for j, name in enumerate(IMPACT_DTYPE.names):
            imp[name] = self.impact_rows[:, j] if len(self.impact_rows) else []
        stk = np.zeros(len(self.stick_rows), STICK_DTYPE)
        if len(self.stick_rows):
            stk["start"], stk["end"], stk["angle"] = self.stick_rows[:, 0], self.stick_rows[:, 1], self.stick_rows[:, 2]
            stk["kind"] = [STICK_KINDS[int(k)] for k in self.stick_rows[:, 3]]
        self.impacts = imp
        self.sticks = stk

    # ---------------------------------------------------------------- solve_ivp-like views
    @property
    def y(self) -> np.ndarray:
        """State as an array of shape (2, n): roll angle [rad] and velocity [rad/s]."""
        return np.vstack([self.phi, self.dphi])

    @property
    def success(self) -> bool:
        return self.status >= 0

    @property
    def capsized(self) -> bool:
        return self.status == CAPSIZED

    @property
    def capsize_time(self) -> float:
        """Time of capsize [s], NaN if the ship did not capsize."""
        return self.t_end if self.capsized else math.nan

    @property
    def message(self) -> str:
        cap = ", ".join(f"{c:.4g} rad = {math.degrees(c):.4g} deg" for c in self.capsize_limits if math.isfinite(c)) or "none"
        budget = int(self.counters[3])
        return _MESSAGES[self.status].format(t=self.t_end, cap=cap, budget=budget)

    @property
    def nfev(self) -> int:
        return int(self.counters[0])

    @property
    def n_accepted(self) -> int:
        return int(self.counters[1])

    @property
    def n_rejected(self) -> int:
        return int(self.counters[2])

    @property
    def stick_time(self) -> float:
        """Total time spent stuck [s]."""
        return float(np.sum(self.sticks["end"] - self.sticks["start"])) if len(self.sticks) else 0.0

    def excitation_values(self) -> np.ndarray:
        """``xi(t)`` at the output times [1/s^2]."""
        from .engine.evaluate import excitation_loop

        return excitation_loop(np.ascontiguousarray(self.t), self.sys)

    def roll_acceleration(self) -> np.ndarray:
        """Roll acceleration at the output times [rad/s^2] (zero while stuck)."""
        from .engine.evaluate import acceleration_array

        return acceleration_array(self.t, self.phi, self.dphi, self.sys)

    def __repr__(self):
        return (f"SimulationResult(status={self.status}, message={self.message!r}, points={self.t.size}, "
                f"impacts={len(self.impacts)}, sticks={len(self.sticks)})")

    def summary(self, forcing_period=None) -> dict:
        """Key figures of the run as plain numbers (angles in rad and deg, times in s).

        ``forcing_period`` [s] gives impacts per forcing period; None leaves that out.
        """
        duration = float(self.t_end - self.t[0]) if self.t.size else 0.0
        # extremes over the output points and the events (t_eval may step over an impact)
        angles = np.concatenate([self.phi, self.impacts["angle"], self.sticks["angle"]])
        out = {
            "status": self.status,
            "message": self.message,
            "duration_s": duration,
            "max_roll_angle_rad": float(angles.max()),
            "min_roll_angle_rad": float(angles.min()),
            "max_roll_angle_deg": math.degrees(angles.max()),
            "min_roll_angle_deg": math.degrees(angles.min()),
            "max_roll_velocity_rad_s": float(np.abs(self.dphi).max()),
            "impacts": int(len(self.impacts)),
            "max_impact_speed_rad_s": float(-self.impacts["velocity_before"].min()) if len(self.impacts) else 0.0,
            "stick_intervals": int(len(self.sticks)),
            "stick_time_s": self.stick_time,
            "capsized": self.capsized,
            "capsize_time_s": None if not self.capsized else self.capsize_time,
            "steps_accepted": self.n_accepted,
            "steps_rejected": self.n_rejected,
            "rhs_evaluations": self.nfev,
        }
        if forcing_period is not None and math.isfinite(forcing_period) and duration > 0:
            out["forcing_period_s"] = float(forcing_period)
            out["impacts_per_forcing_period"] = len(self.impacts) * forcing_period / duration
        return out

    # ---------------------------------------------------------------- xarray / NetCDF
    def to_xarray(self):
        """An ``xarray.Dataset`` with CF ``units``/``long_name`` on every variable.

        Dimensions ``time`` (may repeat at impacts: before and after), ``impact`` and ``stick``.
        """
        import xarray as xr

        time = xr.Variable("time", self.t, attrs(("time")))
        data = {
            "roll_angle": ("time", self.phi, attrs("roll_angle")),
            "roll_velocity": ("time", self.dphi, attrs("roll_velocity")),
            "roll_acceleration": ("time", self.roll_acceleration(), attrs("roll_acceleration")),
            "excitation": ("time", self.excitation_values(), attrs("excitation")),
            "impact_time": ("impact", self.impacts["time"], attrs("impact_time")),
            "impact_angle": ("impact", self.impacts["angle"], attrs("impact_angle")),
            "velocity_before": ("impact", self.impacts["velocity_before"], attrs("velocity_before")),
            "velocity_after": ("impact", self.impacts["velocity_after"], attrs("velocity_after")),
            "stick_start": ("stick", self.sticks["start"], attrs("stick_start")),
            "stick_end": ("stick", self.sticks["end"], attrs("stick_end")),
            "stick_angle": ("stick", self.sticks["angle"], attrs("stick_angle")),
            "stick_kind": ("stick", self.sticks["kind"].astype(str), attrs("stick_kind")),
        }
        with np.errstate(divide="ignore", invalid="ignore"):
            e = np.abs(self.impacts["velocity_after"] / self.impacts["velocity_before"])
        data["restitution"] = ("impact", e, attrs("restitution"))
        ds = xr.Dataset(data, coords={"time": time})
        m = self.model
        ds.attrs.update({
            "title": "shiproll simulation",
            "status": self.status,
            "message": self.message,
            "formulation": self.formulation,
            "capsized": int(self.capsized),
            "capsize_time": self.capsize_time,
            "omega_n": m.omega_n, "zeta": m.zeta, "quadratic_damping": m.quadratic_damping,
            "cubic_damping": m.cubic_damping, "coulomb": m.coulomb,
            "barrier_angle": self.barrier.angle if self.barrier is not None else math.nan,
            "Conventions": "CF-1.8",
        })
        return ds

    def to_netcdf(self, path) -> None:
        """Write :meth:`to_xarray` to a NetCDF-4 file (h5netcdf engine)."""
        self.to_xarray().to_netcdf(path, engine="h5netcdf")
