"""``sr.coupled.simulate``: pack a coupled model, run the compiled coupled integrator, wrap the result."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .._metadata import attrs
from .._validation import count, finite_array, max_step_value, positive_float, tolerance
from ..barrier import Barrier
from ..engine import coupled as _cpl
from ..engine import integrate as _eng
from ..engine.pack import pack_system
from ..excitation import RestoringModulation
from ..model import RollModel
from ..result import IMPACT_DTYPE, STICK_DTYPE, STICK_KINDS
from ..simulate import capsize_limits
from ..status import CAPSIZED, MESSAGES
from .model import CoupledModel, HarmonicForces

#: the unit of each dof's position and velocity
UNITS = {"surge": "m", "sway": "m", "heave": "m", "roll": "rad", "pitch": "rad", "yaw": "rad"}


def pack(model, forces=None, barrier=None, roll=None, modulation=None):
    """``(sys, lin)``: the roll's packed system per unit effective roll inertia (``roll``, default the model's
    :meth:`~shiproll.coupled.CoupledModel.roll_model`, with a restoring ``modulation``) and the linear arrays of
    :func:`shiproll.engine.coupled.integrate`."""
    n = len(model.dofs)
    r = model.roll_index
    W = np.linalg.inv(model.inertia)
    C = model.stiffness.copy()
    D = model.damping.copy()
    C[r, r] = 0.0   # roll's own restoring and damping are the roll model's (per unit effective inertia)
    D[r, r] = 0.0
    if model.memory is not None:
        ms, mw, mp, mb, mv, mc, mt = model.memory.blocks(model.dofs)
    else:
        ms, mw, mb, mc = (np.zeros(0) for _ in range(4))
        mp, mv, mt = (np.zeros(0, np.int64) for _ in range(3))
    cm = np.zeros((n, ms.size))
    cm[mt, np.arange(ms.size)] = mc      # mu = C_m z: each state feeds one force
    if forces is None:
        wo, fc, fs = np.zeros(0), np.zeros((n, 0)), np.zeros((n, 0))
    else:
        wo = forces.omega
        fc = W @ forces.amplitude.real.T
        fs = W @ forces.amplitude.imag.T
    wq = W[:, r] / W[r, r]
    c = np.ascontiguousarray
    lin = (c(W @ C), c(W @ D), c(W @ cm), c(ms), c(mw), c(mp), c(mb), c(mv), c(fc), c(fs), c(wq),
           c(np.asarray(wo, float)))
    sys = pack_system(model.roll_model() if roll is None else roll, modulation, barrier)
    return sys, lin


def _state(name, value, dofs):
    """A vector over ``dofs`` from None (zeros), a {dof: value} dict or a sequence."""
    out = np.zeros(len(dofs))
    if value is None:
        return out
    if isinstance(value, dict):
        for d, v in value.items():
            if str(d).lower() not in dofs:
                raise ValueError(f"{name} names {d!r}, which is not a free dof ({', '.join(dofs)})")
            out[dofs.index(str(d).lower())] = float(v)
        return out
    arr = finite_array(name, value)
    if arr.shape != (len(dofs),):
        raise ValueError(f"{name} must give one value per free dof ({', '.join(dofs)}), got {arr.size}")
    return arr


@dataclass
class CoupledResult:
    """Trajectory, impacts and sticks of :func:`simulate`.

    Attributes
    ----------
    t : ndarray
        Output times [s].
    x, v : ndarray
        Positions and velocities of the free dofs, shape (n_dof, n_t) [m, rad; m/s, rad/s].
    dofs : tuple of str
    impacts, sticks : structured ndarray
        As :class:`shiproll.SimulationResult` (of roll).
    status : int
        0 end of t_span, 1 capsized, negative a failure (see ``message``).

    Examples
    --------
    >>> import numpy as np
    >>> from shiproll.coupled import CoupledModel, simulate
    >>> m = CoupledModel(("heave", "roll"), mass=np.diag([1e3, 800.0]), added_mass=np.diag([500.0, 100.0]),
    ...                  stiffness=np.diag([2e4, 4000.0]), displacement=1e3)
    >>> res = simulate(m, x0={"roll": 0.1, "heave": 0.02}, t_span=(0.0, 10.0), t_eval=[0.0, 10.0])
    >>> res.dofs, res.x.shape, list(res.to_xarray().data_vars)[:3]
    (('heave', 'roll'), (2, 2), ['heave', 'heave_velocity', 'roll_angle'])
    """

    t: np.ndarray
    x: np.ndarray
    v: np.ndarray
    dofs: tuple
    impacts: np.ndarray
    sticks: np.ndarray
    status: int
    t_end: float
    counters: np.ndarray = field(repr=False)
    model: CoupledModel = field(repr=False)
    forces: HarmonicForces = field(repr=False)
    budget: int = field(default=0, repr=False)
    z: np.ndarray = field(default=None, repr=False)
    end_state: np.ndarray = field(default=None, repr=False)
    packed: tuple = field(default=None, repr=False)

    @property
    def phi(self) -> np.ndarray:
        """The roll angle [rad]."""
        return self.x[self.dofs.index("roll")]

    @property
    def dphi(self) -> np.ndarray:
        """The roll velocity [rad/s]."""
        return self.v[self.dofs.index("roll")]

    @property
    def capsized(self) -> bool:
        return self.status == CAPSIZED

    @property
    def message(self) -> str:
        cap = "the GZ curve's angle of vanishing stability or the one given"
        return MESSAGES.get(self.status, "status {t}").format(t=self.t_end, cap=cap, budget=self.budget)

    def accelerations(self) -> np.ndarray:
        """Accelerations of the free dofs at the output times, shape (n_dof, n_t) [m/s^2, rad/s^2]."""
        sys, lin = self.packed
        n = len(self.dofs)
        states = np.ascontiguousarray(np.vstack([self.x, self.v, self.z]).T)
        out = np.empty_like(states)
        _cpl.rates(sys, lin, n, self.dofs.index("roll"), np.ascontiguousarray(self.t, float), states, out)
        return out[:, n:2 * n].T.copy()

    @property
    def capsize_time(self) -> float:
        """Time of capsize [s] (NaN if it did not capsize)."""
        return self.t_end if self.capsized else math.nan

    @property
    def stick_time(self) -> float:
        """Total time roll rested (friction or barrier) [s]."""
        return float(np.sum(self.sticks["end"] - self.sticks["start"])) if len(self.sticks) else 0.0

    @property
    def success(self) -> bool:
        return self.status >= 0

    def summary(self, forcing_period=None) -> dict:
        """Key figures of the run as plain numbers, with the keys of :meth:`shiproll.SimulationResult.summary` for
        roll and the largest excursion of every other dof (``max_abs_<dof>`` [m or rad]).

        Examples
        --------
        >>> import numpy as np
        >>> from shiproll.coupled import CoupledModel, simulate
        >>> m = CoupledModel(("heave", "roll"), mass=np.diag([1e3, 800.0]), added_mass=np.diag([500.0, 100.0]),
        ...                  stiffness=np.diag([2e4, 4000.0]), displacement=1e3)
        >>> s = simulate(m, x0={"roll": 0.1, "heave": 0.02}, t_span=(0.0, 10.0)).summary()
        >>> round(s["max_roll_angle_deg"], 3), s["max_abs_heave"], s["impacts"]
        (5.73, 0.02, 0)
        """
        duration = float(self.t_end - self.t[0]) if self.t.size else 0.0
        angles = np.concatenate([self.phi, self.impacts["angle"], self.sticks["angle"]])
        out = {
            "status": self.status, "message": self.message, "duration_s": duration,
            "dofs": " ".join(self.dofs),
            "max_roll_angle_rad": float(angles.max()), "min_roll_angle_rad": float(angles.min()),
            "max_roll_angle_deg": math.degrees(angles.max()), "min_roll_angle_deg": math.degrees(angles.min()),
            "max_roll_velocity_rad_s": float(np.abs(self.dphi).max()),
            "impacts": int(len(self.impacts)),
            "max_impact_speed_rad_s": float(-self.impacts["velocity_before"].min()) if len(self.impacts) else 0.0,
            "stick_intervals": int(len(self.sticks)), "stick_time_s": self.stick_time,
            "capsized": self.capsized, "capsize_time_s": None if not self.capsized else self.capsize_time,
            "steps_accepted": int(self.counters[1]), "steps_rejected": int(self.counters[2]),
            "rhs_evaluations": int(self.counters[0]),
        }
        for i, d in enumerate(self.dofs):
            if d != "roll":
                out[f"max_abs_{d}"] = float(np.abs(self.x[i]).max())
        if forcing_period is not None and math.isfinite(forcing_period) and duration > 0:
            out["forcing_period_s"] = float(forcing_period)
            out["impacts_per_forcing_period"] = len(self.impacts) * forcing_period / duration
        return out

    def to_netcdf(self, path) -> None:
        """Write :meth:`to_xarray` to a NetCDF-4 file (h5netcdf engine)."""
        self.to_xarray().to_netcdf(path, engine="h5netcdf")

    def position(self, dof) -> np.ndarray:
        """The time history of one dof [m or rad]."""
        return self.x[self.dofs.index(dof)]

    def __repr__(self):
        return (f"CoupledResult(status={self.status}, message={self.message!r}, dofs={self.dofs}, "
                f"points={self.t.size}, impacts={len(self.impacts)}, sticks={len(self.sticks)})")

    def to_xarray(self):
        """Every dof's position and velocity over ``time`` (roll as ``roll_angle``, ``roll_velocity``), the wave
        elevation at G and the impacts and sticks, each with units."""
        import xarray as xr

        data = {}
        for i, d in enumerate(self.dofs):
            name = "roll_angle" if d == "roll" else d
            data[name] = ("time", self.x[i], attrs(name))
            data[f"{d}_velocity"] = ("time", self.v[i], attrs(f"{d}_velocity"))
        if self.forces is not None and np.any(self.forces.elevation != 0):
            data["wave_elevation"] = ("time", self.forces.wave_elevation(self.t), attrs("wave_elevation"))
        data["impact_time"] = ("impact", self.impacts["time"], attrs("impact_time"))
        data["impact_velocity_before"] = ("impact", self.impacts["velocity_before"], attrs("impact_velocity_before"))
        data["stick_start"] = ("stick", self.sticks["start"], attrs("stick_start"))
        data["stick_end"] = ("stick", self.sticks["end"], attrs("stick_end"))
        ds = xr.Dataset(data, coords={"time": ("time", self.t, attrs("time"))})
        ds.attrs.update(status=int(self.status), message=self.message, dofs=" ".join(self.dofs),
                        memory_states=int(self.model.memory.order) if self.model.memory is not None else 0)
        return ds

    def plot(self, **kwargs):
        """The motions side by side (:func:`shiproll.plotting.coupled.motions`)."""
        from ..plotting.coupled import motions

        return motions(self, **kwargs)


def simulate(model, forces=None, *, barrier=None, x0=None, v0=None, z0=None, roll=None, modulation=None, t_span, t_eval=None, rtol=1e-8, atol=1e-10,
             max_step=np.inf, capsize_angle=None, max_steps=2_000_000, chatter_height=None) -> CoupledResult:
    """Simulate the coupled motions of a floating body with nonlinear roll, impacts, sticking and capsize.

    Parameters
    ----------
    model : CoupledModel
    forces : HarmonicForces, optional
        Wave forces and roll moments (:meth:`CoupledModel.regular_wave`, :meth:`~CoupledModel.irregular_sea`,
        :meth:`~CoupledModel.roll_moment`, added with ``+``); None for free motion.
    barrier : Barrier, optional
        One-sided barrier on roll; roll stays on ``phi >= barrier.angle``. Its impacts, chattering and rests follow
        the contact rules of the one-degree-of-freedom engine; an impact is an impulse on roll alone.
    x0, v0 : dict or array_like, optional
        Initial positions and velocities, ``{"roll": 0.1}`` or one value per free dof [m, rad; m/s, rad/s].
    roll, modulation : RollModel, RestoringModulation, optional
        Roll's own terms in a longitudinal wave: the restoring averaged over the wave and its modulation at the
        encounter frequency, per unit effective roll inertia, as
        ``shiproll.parametric.wave_modulation(wave, model.roll_model(), omega_e)`` returns them (parametric roll in
        head or following seas); default the model's calm-water roll and no modulation.
    z0 : array_like, optional
        Initial state of the memory (``CoupledResult.end_state`` of a run to continue from carries it); None: the
        memory starts at rest (no motion before ``t0``).
    t_span, t_eval, rtol, atol, max_step, max_steps, chatter_height
        As in :func:`shiproll.simulate` (Dormand-Prince 5(4); the error is measured over every state).
    capsize_angle : None, float, (port, starboard) or False
        As in :func:`shiproll.simulate`: None takes the GZ curve's angles of vanishing stability.

    Returns
    -------
    CoupledResult

    Examples
    --------
    Roll and sway of a body under a roll moment at the roll resonance, the sway following through the inertia:

    >>> import numpy as np
    >>> from shiproll.coupled import CoupledModel, simulate
    >>> m = CoupledModel(("sway", "roll"), mass=np.diag([1000.0, 800.0]), added_mass=[[400.0, -50.0], [-50.0, 100.0]],
    ...                  stiffness=np.diag([0.0, 4000.0]), damping=np.diag([50.0, 150.0]), displacement=1000.0)
    >>> res = simulate(m, m.roll_moment(100.0, m.natural_roll_frequency), t_span=(0.0, 60.0),
    ...                t_eval=np.linspace(0.0, 60.0, 601), capsize_angle=False)
    >>> res.status, round(float(np.abs(res.phi[-100:]).max()), 3)     # rad, still growing at 60 s
    (0, 0.312)
    >>> round(float(np.ptp(res.position("sway")[-100:]) / 2), 4)        # m
    0.0112
    """
    if not isinstance(model, CoupledModel):
        raise TypeError(f"model must be a shiproll.coupled.CoupledModel, got {type(model).__name__}")
    if forces is not None and not isinstance(forces, HarmonicForces):
        raise TypeError(f"forces must be shiproll.coupled.HarmonicForces or None, got {type(forces).__name__}")
    if forces is not None and forces.dofs != model.dofs:
        raise ValueError(f"the forces act on {forces.dofs}, the model's free dofs are {model.dofs}; build the "
                         "forces from this model")
    if barrier is not None and not isinstance(barrier, Barrier):
        raise TypeError(f"barrier must be a shiproll.Barrier or None, got {type(barrier).__name__}")
    if roll is not None and not isinstance(roll, RollModel):
        raise TypeError(f"roll must be a shiproll.RollModel (per unit effective roll inertia) or None, got "
                        f"{type(roll).__name__}")
    if modulation is not None and not isinstance(modulation, RestoringModulation):
        raise TypeError(f"modulation must be a shiproll.RestoringModulation or None, got {type(modulation).__name__}")
    dofs = model.dofs
    x = _state("x0", x0, dofs)
    v = _state("v0", v0, dofs)
    r = model.roll_index
    ts = finite_array("t_span", t_span)
    if ts.shape != (2,) or not ts[1] > ts[0]:
        raise ValueError("t_span must be (t0, t1) with t1 > t0 in seconds")
    if t_eval is not None:
        t_eval = finite_array("t_eval", t_eval)
        if np.any(np.diff(t_eval) < 0) or t_eval[0] < ts[0] or t_eval[-1] > ts[1]:
            raise ValueError(f"t_eval must be sorted and lie within t_span={tuple(ts)}")
    rtol = tolerance("rtol", rtol)
    atol = tolerance("atol", atol)
    roll = model.roll_model() if roll is None else roll
    cap_hi, cap_lo = capsize_limits(roll, capsize_angle)
    if not cap_lo < x[r] < cap_hi:
        raise ValueError(f"the initial roll angle {x[r]:.6g} rad is beyond the capsize angle; start inside "
                         "the range of positive stability or pass capsize_angle=False")
    if barrier is not None and x[r] < barrier.angle:
        raise ValueError(f"the initial roll angle {x[r]:.6g} rad lies beyond the barrier at {barrier.angle:.6g} rad; "
                         "start on the free side")
    chatter_height = positive_float("chatter_height", 10.0 * atol if chatter_height is None else chatter_height)
    sys, lin = pack(model, forces, barrier, roll, modulation)
    m = lin[3].shape[0]
    z = np.zeros(m) if z0 is None else finite_array("z0", z0, min_size=0)
    if z.shape != (m,):
        raise ValueError(f"z0 must hold the memory's {m} states (a run's end_state[2 * n_dof:]), got {z.size}")
    y0 = np.concatenate([x, v, z])
    dense_all = t_eval is None
    te = np.zeros(0) if dense_all else np.ascontiguousarray(t_eval)
    max_steps = count("max_steps", max_steps)
    opt = _eng.make_options(rtol=rtol, atol=atol, max_step=max_step_value(max_step), max_work=max_steps,
                            cap_hi=cap_hi, cap_lo=cap_lo, chatter_height=chatter_height, dense_all=dense_all,
                            scheme="dopri5")
    out, n_out, imp, n_imp, stk, n_stk, status, t_end, counters, y_end = _cpl.integrate(
        sys, lin, len(dofs), r, y0, float(ts[0]), float(ts[1]), te, opt)
    n = len(dofs)
    out = out[:n_out]
    impacts = np.zeros(n_imp, dtype=IMPACT_DTYPE)
    for j, name in enumerate(IMPACT_DTYPE.names):
        impacts[name] = imp[:n_imp, j]
    sticks = np.zeros(n_stk, dtype=STICK_DTYPE)
    for j, name in enumerate(("start", "end", "angle")):
        sticks[name] = stk[:n_stk, j]
    sticks["kind"] = [STICK_KINDS[int(k)] for k in stk[:n_stk, 3]]
    return CoupledResult(t=out[:, 0].copy(), x=out[:, 1:1 + n].T.copy(), v=out[:, 1 + n:1 + 2 * n].T.copy(), dofs=dofs,
                         impacts=impacts, sticks=sticks, status=int(status), t_end=float(t_end), counters=counters,
                         model=model, forces=forces, budget=int(max_steps), z=out[:, 1 + 2 * n:].T.copy(),
                         end_state=y_end.copy(), packed=(sys, lin))
