"""``herm_sweep``: the harmonic excited roll motion (HERM) technique on the package's own model.

How a sweep runs
----------------
* Each frequency is integrated by :func:`shiproll.simulate` (the compiled engine) in whole forcing cycles of
  ``m0 sin(omega t)`` starting at ``t = 0``, so the forcing phase is 0 at the start of every block and of every
  frequency: where one frequency hands over to the next the moment is zero and rising on both sides, i.e. the
  forcing phase is continuous (the frequency changes, the phase does not jump).
* Steady state is reached when the half peak-to-peak amplitude and the mean of consecutive cycles agree within
  ``steady_rtol`` over the last ``cycles + 1`` cycles; a frequency that is not steady after ``max_cycles`` is
  still analysed and flagged ``steady_state = False``.
* The state is carried over: the end state of one frequency starts the next. The sweep up starts from ``y0`` at
  the lowest frequency; the sweep down starts at the highest frequency from the end state of the sweep up (from
  ``y0`` for ``direction="down"``). After a failed point (capsize, integrator failure) the next frequency
  starts again from ``y0``.
* The quantities are taken over the last ``cycles`` cycles sampled ``samples_per_cycle`` times per period.
"""

from __future__ import annotations

import math

import numpy as np
import xarray as xr

from .._metadata import attrs
from .._validation import finite_array, finite_float, pair, positive_float, tolerance, warn_if_degrees
from ..model import RollModel
from ._steady import QUANTITIES, analyse, is_coupled, roll_part, run_to_steady, start_state
from .branches import hysteresis

__all__ = ["herm_sweep"]

DIRECTIONS = ("up", "down", "both")
_PER_UNIT = {"N m": "1/s^2", "kg m^2": "1", "J": "1/s^2", "N m s": "1/s"}
_TRACES = ("trace_moment", "trace_roll_angle", "trace_roll_acceleration")


def _var_attrs(name: str, per_unit: bool) -> dict:
    out = attrs(name)
    if per_unit and out["units"] in _PER_UNIT:
        out = {"long_name": out["long_name"] + (" relative to the total inertia" if name == "total_inertia"
                                                else " per unit total inertia"),
               "units": _PER_UNIT[out["units"]]}
    return out


def _check_omegas(omegas) -> np.ndarray:
    w = finite_array("omegas", np.atleast_1d(omegas))
    if np.any(w <= 0.0):
        bad = float(w[np.flatnonzero(w <= 0.0)[0]])
        raise ValueError(f"omegas must be positive frequencies in rad/s, got {bad:g}; pass values > 0")
    if np.any(np.diff(w) <= 0.0):
        i = int(np.flatnonzero(np.diff(w) <= 0.0)[0])
        raise ValueError(f"omegas must increase strictly, but omegas[{i + 1}] = {w[i + 1]:g} follows {w[i]:g}; "
                         "pass them sorted (direction= chooses the order of the sweep)")
    return w


def _check_int(name, value, low) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < low:
        raise ValueError(f"{name} must be a whole number >= {low}, got {value!r}; pass e.g. {name}={max(low, 4)}")
    return int(value)


def _one_sweep(model, w_order, m0s, scale, y0, opts, trace_idx, cycles):
    """Run the frequencies in the order given (moment ``m0s[k]`` per unit inertia at ``w_order[k]``); return
    per-frequency values, notes and traces."""
    values = {q: np.full(w_order.size, math.nan) for q in QUANTITIES}
    flags = {"steady_state": np.zeros(w_order.size, bool), "cycles_run": np.zeros(w_order.size, np.int64),
             "status": np.zeros(w_order.size, np.int64), "reason": np.full(w_order.size, "", dtype=object)}
    traces = {}
    state = y0
    for k, omega in enumerate(w_order):
        m0 = float(m0s[k])
        run = run_to_steady(model, m0, float(omega), state, cycles=cycles, **opts)
        flags["cycles_run"][k], flags["status"][k], flags["steady_state"][k] = run.cycles_run, run.status, run.steady
        notes = [run.reason] if run.reason else []
        if run.t is None:
            state = y0
        else:
            state = run.end_state
            try:
                found, more = analyse(run, model, m0, float(omega), scale, cycles)
            except (ValueError, FloatingPointError) as err:          # kept as data, never aborts the sweep
                found, more = dict.fromkeys(QUANTITIES, math.nan), [f"analysis failed: {err}"]
            for q in found:
                values.setdefault(q, np.full(w_order.size, math.nan))[k] = found[q]
            notes += more
            if k in trace_idx:
                traces[k] = (scale * m0 * np.sin(omega * run.t), run.phi, run.acc)
        flags["reason"][k] = "; ".join(notes)
    return values, flags, traces, state


def herm_sweep(model, omegas, moment, direction="both", cycles=4, inertia=None, *, y0=(0.0, 0.0),
               samples_per_cycle=200, steady_rtol=1e-6, steady_atol=1e-10, max_cycles=400, rtol=1e-10,
               atol=1e-12, barrier=None, capsize_angle=None, trace_omegas=None, hysteresis_rtol=0.01,
               wave_moment=None) -> xr.Dataset:
    """Frequency sweep of a harmonic roll moment, each frequency run to steady state.

    The moment is either given (``moment``, the same at every frequency) or made by regular waves of amplitude
    ``moment`` [m] through ``wave_moment`` (the hull's F4, or a wave-slope formula): ``m0(omega) = a |H(omega)|``.

    Parameters
    ----------
    model : RollModel or shiproll.coupled.CoupledModel
        The roll model (per unit total inertia), or a coupled model (Cummins' equations with nonlinear roll), whose
        moments are then per unit effective roll inertia (``model.effective_roll_inertia``; give it as
        ``inertia`` for moments in N m) and whose other dofs' fundamentals are reported as ``<dof>_amplitude`` [m,
        rad] and ``<dof>_phase_shift`` [deg] behind the moment.
    omegas : array_like, shape (n,)
        Forcing frequencies [rad/s], positive and strictly increasing.
    moment : float or array_like
        Moment amplitude per unit total inertia ``m0`` [1/s^2]; with ``inertia`` a physical moment ``M0`` [N m]
        (``m0 = M0 / inertia``). Several values give a ``moment`` dimension (one independent sweep each).
        With ``wave_moment``: the wave amplitude ``a`` [m] (a ``wave_amplitude`` dimension for several).
    direction : {"both", "up", "down"}
        Sweep up, down, or up then down (a ``direction`` dimension).
    cycles : int
        Number N of last forcing cycles analysed (default 4).
    inertia : float, optional
        Total roll inertia [kg m^2]; then moments, work, damping and the inertia estimate are physical
        (N m, J, N m s, kg m^2); None reports them per unit inertia (1/s^2, 1/s^2, 1/s, 1).
    y0 : (float, float)
        Initial roll angle [rad] and velocity [rad/s] of the first frequency.
    samples_per_cycle : int
        Sampling of the analysed cycles (default 200 per period; output times of the dense output).
    steady_rtol, steady_atol : float
        Steady state: amplitude and mean of consecutive cycles agree within ``max(steady_rtol * A, steady_atol)``.
    max_cycles : int
        Cap on the cycles run at one frequency.
    rtol, atol : float
        Tolerances of the integrator.
    barrier : Barrier, optional
        Passed to :func:`shiproll.simulate`.
    capsize_angle : optional
        Passed to :func:`shiproll.simulate`; a capsized point is NaN with the reason kept.
    trace_omegas : sequence of float, optional
        Keep the time traces of moment, roll and roll acceleration over the analysed cycles at the grid
        frequencies nearest to these [rad/s] (variables ``trace_*`` over ``trace_omega`` and ``sample``).
    hysteresis_rtol : float
        Relative difference of the up and down amplitudes that counts as two branches (``direction="both"``).
    wave_moment : shiproll.waves.WaveMoment or shiproll.waves.ModelWithWaveMoment, optional
        How a wave of unit amplitude becomes a moment per unit total inertia, ``H(omega)`` [1/(s^2 m)]:
        :class:`~shiproll.waves.HullMoment` (the hull's F4 / I_total at one heading), a model that carries its
        hull's wave moment (the beam-sea row of its table), :class:`~shiproll.waves.TankSlope` or
        :class:`~shiproll.waves.TrueSlope`. The moment then varies with frequency; ``moment_amplitude`` holds it.

    Returns
    -------
    xarray.Dataset
        Over ``omega`` (and ``direction``, ``moment``): ``roll_amplitude`` (fundamental), ``roll_mean``,
        ``roll_peak_amplitude`` [rad], ``moment_amplitude``, ``phase_shift``, ``phase_shift_peaks``,
        ``phase_difference``, ``phase_difference_peaks`` [deg], ``total_inertia``, ``work_per_cycle``,
        ``equivalent_damping``, ``steady_state``, ``cycles_run``, ``status`` (0 ran, 1 capsized, < 0 failed) and
        ``reason`` (why a value is NaN or not steady; '' otherwise). With ``direction="both"``: ``jump_omega``,
        ``jump_size`` per direction and ``hysteresis_low``, ``hysteresis_high`` (NaN without hysteresis).

    Examples
    --------
    >>> import shiproll as sr
    >>> ds = herm_sweep(sr.RollModel(1.0, zeta=0.1), [0.8, 1.0, 1.2], 0.01, direction="up")
    >>> print(f"{float(ds.phase_shift.sel(omega=1.0)):.3f} deg, A = {float(ds.roll_amplitude.sel(omega=1.0)):.4f}")
    90.000 deg, A = 0.0500

    In regular waves of 0.1 m through the true wave slope (``alpha0 = 1``):

    >>> from shiproll.waves import TrueSlope
    >>> ds = herm_sweep(sr.RollModel(1.0, zeta=0.1), [0.9, 1.0], 0.1, direction="up", wave_moment=TrueSlope(1.0, 1.0))
    >>> print(f"{float(ds.moment_amplitude.sel(omega=1.0)):.5f} 1/s^2")
    0.01019 1/s^2
    """
    transfer = _transfer(wave_moment)
    hysteresis_rtol = float(hysteresis_rtol)
    if not (math.isfinite(hysteresis_rtol) and 0.0 < hysteresis_rtol < 1.0):
        raise ValueError(f"hysteresis_rtol must be a fraction between 0 and 1 (the relative difference of the up and "
                         f"down amplitudes that counts as two branches), got {hysteresis_rtol!r}; pass e.g. 0.01")
    coupled = is_coupled(model)
    if not (isinstance(model, RollModel) or coupled):
        raise TypeError(f"model must be a shiproll.RollModel or a shiproll.coupled.CoupledModel, got "
                        f"{type(model).__name__}")
    if coupled and transfer is not None:
        raise ValueError("a coupled model meets waves on every dof: sweep it with a roll moment (no wave_moment), or "
                         "run regular waves with shiproll.coupled.simulate and CoupledModel.regular_wave")
    w = _check_omegas(omegas)
    if direction not in DIRECTIONS:
        raise ValueError(f"direction must be one of {DIRECTIONS}, got {direction!r}; pass direction='both'")
    cycles = _check_int("cycles", cycles, 1)
    spc = _check_int("samples_per_cycle", samples_per_cycle, 16)
    max_cycles = _check_int("max_cycles", max_cycles, cycles + 1)
    scale = 1.0 if inertia is None else positive_float("inertia", inertia)
    what = "moment" if transfer is None else "wave amplitude"
    levels = finite_array(what, np.atleast_1d(moment))
    if np.any(levels == 0.0):
        raise ValueError(f"{what} must be non-zero, got 0; pass the amplitude of the harmonic "
                         f"{'moment' if transfer is None else 'wave [m]'}")
    gain = np.ones(w.size) if transfer is None else np.abs(transfer.transfer(w)) * scale
    several = np.ndim(moment) > 0 and levels.size > 1
    opts = dict(samples_per_cycle=spc, steady_rtol=positive_float("steady_rtol", steady_rtol),
                steady_atol=positive_float("steady_atol", steady_atol), max_cycles=max_cycles,
                rtol=tolerance("rtol", rtol), atol=tolerance("atol", atol),
                barrier=barrier, capsize_angle=capsize_angle)
    y0 = tuple(float(x) for x in pair("y0", y0, "roll angle [rad], roll velocity [rad/s]"))
    warn_if_degrees("y0[0]", y0[0])  # the user's angle, once; the states carried over are the sweep's own
    y0 = start_state(model, y0)
    trace_idx = [] if trace_omegas is None else sorted({int(np.argmin(np.abs(w - finite_float("trace_omegas", x))))
                                                        for x in np.atleast_1d(trace_omegas)})
    dirs = ["up", "down"] if direction == "both" else [direction]
    per_unit = inertia is None

    extra = [f"{d}_{q}" for d in model.dofs if d != "roll" for q in ("amplitude", "phase_shift")] if coupled else []
    data = {name: np.full((len(dirs), levels.size, w.size), math.nan) for name in (*QUANTITIES, *extra)}
    flag_dtypes = {"steady_state": bool, "cycles_run": np.int64, "status": np.int64, "reason": object}
    flags = {name: np.zeros((len(dirs), levels.size, w.size), dt) for name, dt in flag_dtypes.items()}
    trace = {name: np.full((len(dirs), levels.size, len(trace_idx), cycles * spc + 1), math.nan) for name in _TRACES}
    for j, level in enumerate(levels):
        m0 = float(level) * gain / scale
        state = y0
        for d, name in enumerate(dirs):
            order = np.arange(w.size) if name == "up" else np.arange(w.size)[::-1]
            slots = {int(np.flatnonzero(order == i)[0]): s for s, i in enumerate(trace_idx)}
            vals, fl, tr, state = _one_sweep(model, w[order], m0[order], scale, state, opts, slots, cycles)
            for q in data:
                data[q][d, j, order] = vals[q]
            for q in flags:
                flags[q][d, j, order] = fl[q]
            for k_sweep, series in tr.items():
                for q, x in zip(_TRACES, series):
                    trace[q][d, j, slots[k_sweep]] = x
    ds = _dataset(w, levels, dirs, data, flags, trace, trace_idx, per_unit, cycles, opts, several,
                  hysteresis_rtol, model, inertia)
    if transfer is None:
        return ds
    ds = ds.rename({"moment": "wave_amplitude"})  # a dimension, or a scalar coordinate for one level
    ds["wave_amplitude"].attrs.update(attrs("wave_amplitude"))
    ds.attrs["wave_moment"] = getattr(transfer, "name", type(transfer).__name__)
    return ds


def _transfer(wave_moment):
    """The :class:`~shiproll.waves.WaveMoment` of ``wave_moment`` (None stays None)."""
    if wave_moment is None:
        return None
    from ..waves import ModelWithWaveMoment, WaveMoment

    if isinstance(wave_moment, ModelWithWaveMoment):
        return wave_moment.wave_moment.at(math.pi / 2)
    if not isinstance(wave_moment, WaveMoment):
        raise TypeError("wave_moment must be a shiproll.waves.WaveMoment (HullMoment, TankSlope, TrueSlope) or a "
                        f"model carrying its hull's wave moment, got {type(wave_moment).__name__}")
    return wave_moment


def _coords(w, levels, dirs, per_unit) -> dict:
    return {"omega": ("omega", w, attrs("omega")),
            "direction": ("direction", np.array(dirs), attrs("direction")),
            "moment": ("moment", levels, _var_attrs("forcing_moment", per_unit))}


def _jumps(ds, w, levels, dirs, data, rtol) -> None:
    jump = np.full((2, levels.size), math.nan)
    size = np.full((2, levels.size), math.nan)
    band = np.full((2, levels.size), math.nan)
    for j in range(levels.size):
        h = hysteresis(w, data["roll_amplitude"][0, j], data["roll_amplitude"][1, j], rtol=rtol)
        band[:, j] = h["band"]
        for d, name in enumerate(dirs):
            jump[d, j], size[d, j] = h["jump_omega"][name], h["jump_size"][name]
    ds["jump_omega"] = (("direction", "moment"), jump, attrs("jump_omega"))
    ds["jump_size"] = (("direction", "moment"), size, attrs("jump_size"))
    ds["hysteresis_low"] = (("moment",), band[0], attrs("hysteresis_low"))
    ds["hysteresis_high"] = (("moment",), band[1], attrs("hysteresis_high"))


def _dataset(w, levels, dirs, data, flags, trace, trace_idx, per_unit, cycles, opts, several, hyst_rtol,
             model, inertia) -> xr.Dataset:
    dims = ("direction", "moment", "omega")
    ds = xr.Dataset(coords=_coords(w, levels, dirs, per_unit))
    for q in data:
        ds[q] = (dims, data[q], _var_attrs(q, per_unit))
    for q, x in flags.items():
        ds[q] = (dims, x.astype(str) if q == "reason" else x, attrs(q))
    if trace_idx:
        spc = opts["samples_per_cycle"]
        tw = w[trace_idx]
        ds = ds.assign_coords(trace_omega=("trace_omega", tw, attrs("trace_omega")),
                              sample=("sample", np.arange(cycles * spc + 1), attrs("sample")))
        ds["trace_time"] = (("trace_omega", "sample"),
                            (2.0 * math.pi / tw)[:, None] * np.arange(cycles * spc + 1)[None, :] / spc,
                            attrs("trace_time"))
        for q, x in trace.items():
            ds[q] = (("direction", "moment", "trace_omega", "sample"), x, _var_attrs(q, per_unit))
    if len(dirs) == 2:
        _jumps(ds, w, levels, dirs, data, hyst_rtol)
    if not several:
        ds = ds.isel(moment=0)
    if len(dirs) == 1:
        ds = ds.isel(direction=0)
    ds.attrs.update({
        "title": "shiproll HERM sweep (harmonic excited roll motion)",
        "cycles": cycles, "samples_per_cycle": opts["samples_per_cycle"], "steady_rtol": opts["steady_rtol"],
        "steady_atol": opts["steady_atol"], "max_cycles": opts["max_cycles"], "rtol": opts["rtol"],
        "atol": opts["atol"], "hysteresis_rtol": hyst_rtol,
        "inertia": math.nan if inertia is None else float(inertia),
        "moments": "per unit total inertia" if per_unit else "physical (N m), divided by the inertia attribute",
        "state_carried": "the end state of a frequency starts the next; the sweep down continues from the end of "
                         "the sweep up; every frequency starts at forcing phase 0 (moment zero and rising); "
                         "after a failed point the next starts from y0",
        "failed_points": int((ds["status"] != 0).sum()),
        "unsteady_points": int(((ds["status"] == 0) & ~ds["steady_state"]).sum()),
        "omega_n": roll_part(model).omega_n, "zeta": roll_part(model).zeta,
        "quadratic_damping": roll_part(model).quadratic_damping, "cubic_damping": roll_part(model).cubic_damping,
        "coulomb": roll_part(model).coulomb,
    })
    if is_coupled(model):
        ds.attrs.update(model="coupled: " + " ".join(model.dofs), effective_roll_inertia=model.effective_roll_inertia,
                        moments="per unit effective roll inertia" if per_unit else ds.attrs["moments"])
    return ds
