"""Bifurcation diagrams: one parameter swept up and down with the state carried over."""

from __future__ import annotations

import numpy as np
import xarray as xr

from .._metadata import attrs
from ..ensemble.regimes import (CAPSIZE, CHAOTIC, MODULATED, PERIODIC_FREE, PERIODIC_IMPACT, UNDECIDED,
                                regime_attrs, tail_period)
from ..ensemble.systems import check_system, forcing_omega, forcing_period
from .sweep import PARAMETERS, with_parameter

_UNITS = {"amplitude": ("factor on the excitation amplitude", "1"),
          "omega": ("frequency of the largest excitation term", "rad/s"),
          "barrier": ("barrier angle", "rad"), "restitution": ("coefficient of restitution", "1")}


def _step(model, exc, bar, y, o):
    """One value of the sweep: the section and impacts after the transient, the regime, the final state."""
    from ..ensemble.lyapunov import lyapunov
    from ..simulate import simulate

    T, _ = forcing_period(model, exc)
    t0 = o["phase"] / forcing_omega(model, exc) if exc is not None else 0.0
    n_tr, n_rec = o["transient"], o["record"]
    t_eval = t0 + T * np.arange(n_tr, n_tr + n_rec + 1)
    res = simulate(model, exc, barrier=bar, y0=y, t_span=(t0, t_eval[-1]), t_eval=t_eval, rtol=o["rtol"],
                   atol=o["atol"], capsize_angle=o["capsize_angle"])
    if res.capsized or not res.success:
        return None
    sec = np.column_stack([res.phi[1:], res.dphi[1:]])
    imp = res.impacts[res.impacts["time"] >= t_eval[0]]
    q = int(tail_period(sec[None], forcing_omega(model, exc), o["tolerance"])[0])
    k = q if q > 0 else n_rec
    per_cycle = float(np.sum(imp["time"] > t_eval[-1] - k * T)) / (1 if q > 0 else k)
    lam = np.nan
    if q > 0:
        regime = PERIODIC_IMPACT if per_cycle > 0 else PERIODIC_FREE
    elif o["lyapunov"]:
        try:
            lam = lyapunov(model, exc, bar, y0=(res.phi[-1], res.dphi[-1]), t_span=(t_eval[-1], t_eval[-1] + n_rec * T),
                           transient=min(5, n_rec - 1) * T, rtol=o["rtol"], atol=o["atol"],
                           capsize_angle=o["capsize_angle"])
            regime = CHAOTIC if lam > o["chaos_threshold"] else MODULATED
        except ValueError:
            regime = UNDECIDED
    else:
        regime = UNDECIDED
    return sec, imp["velocity_before"], q, per_cycle, regime, lam, (res.phi[-1], res.dphi[-1])


def bifurcation(model, excitation=None, barrier=None, *, parameter, values, y0=(0.0, 0.0), transient=100, record=20,
                direction="both", phase=0.0, tolerance=1e-5, lyapunov=True, chaos_threshold=0.02, max_impacts=None,
                capsize_angle=None, rtol=1e-9, atol=1e-11) -> xr.Dataset:
    """Sweep a parameter up and down, carrying the state over, and record the motion after a transient.

    Parameters
    ----------
    model, excitation, barrier
        The system at the start of the sweep.
    parameter : {"amplitude", "omega", "barrier", "restitution"}
        ``amplitude``: factor on the excitation amplitudes [1]; ``omega``: frequency of the largest
        harmonic term [rad/s]; ``barrier``: barrier angle [rad]; ``restitution``: constant ``e`` [1].
    values : array_like
        Parameter values in sweep-up order.
    y0 : (float, float)
        Initial state [rad, rad/s] of the first step (and after a capsize).
    transient, record : int
        Forcing periods left out, then recorded, at each step.
    direction : {"both", "up", "down"}
    phase : float
        Forcing phase of the section [rad].
    tolerance : float
        Periodicity tolerance of the section [rad].
    lyapunov : bool
        Compute the largest exponent of non-periodic steps (chaotic above ``chaos_threshold`` [1/s]).
    max_impacts : int, optional
        Impact velocities kept per step (default ``8 * record``).
    capsize_angle, rtol, atol
        As for :func:`shiproll.simulate`.

    Returns
    -------
    xarray.Dataset
        Over (``direction``, ``parameter``): ``section_angle``, ``section_velocity`` (``sample``),
        ``impact_velocity`` (``impact``, NaN padded), ``regime``, ``period``, ``impacts_per_cycle``,
        ``lyapunov_exponent``; a step that capsizes has regime -1 and the next starts from ``y0``.

    Examples
    --------
    >>> import shiproll as sr
    >>> m = sr.RollModel(2.0, zeta=0.1)
    >>> ds = sr.basins.bifurcation(m, sr.HarmonicMoment(3.0, 1.5), sr.Barrier(-0.3, 0.8), parameter="amplitude",
    ...                            values=[0.5, 1.0], transient=30, record=8)
    >>> ds.section_angle.dims
    ('direction', 'parameter', 'sample')
    """
    check_system(model, excitation, barrier)
    if parameter not in PARAMETERS:
        raise ValueError(f"parameter must be one of {PARAMETERS}, got {parameter!r}")
    values = np.atleast_1d(np.asarray(values, float))
    if values.ndim != 1 or values.size == 0 or not np.all(np.isfinite(values)):
        raise ValueError(f"values must be a 1-D list of finite numbers, got {values!r}")
    dirs = {"both": ("up", "down"), "up": ("up",), "down": ("down",)}.get(direction)
    if dirs is None:
        raise ValueError(f"direction must be 'both', 'up' or 'down', got {direction!r}")
    transient, record = int(transient), int(record)
    if transient < 0 or record < 3:
        raise ValueError(f"transient must be >= 0 and record >= 3 periods, got {transient} and {record}")
    o = dict(phase=float(phase), transient=transient, record=record, rtol=rtol, atol=atol, tolerance=tolerance,
             lyapunov=bool(lyapunov), chaos_threshold=chaos_threshold, capsize_angle=capsize_angle)
    n, nd = values.size, len(dirs)
    mi = 8 * record if max_impacts is None else int(max_impacts)
    sec = np.full((nd, n, record, 2), np.nan)
    impv = np.full((nd, n, mi), np.nan)
    per = np.zeros((nd, n), np.int64)
    ipc = np.full((nd, n), np.nan)
    reg = np.full((nd, n), UNDECIDED, np.int8)
    lam = np.full((nd, n), np.nan)
    y_start = tuple(float(x) for x in y0)
    for d, name in enumerate(dirs):
        y = y_start
        for idx in (range(n) if name == "up" else range(n - 1, -1, -1)):
            m, e, b = with_parameter(model, excitation, barrier, parameter, values[idx])
            if b is not None and y[0] < b.angle:
                y = (b.angle, max(y[1], 0.0))
            out = _step(m, e, b, y, o)
            if out is None:
                reg[d, idx] = CAPSIZE
                y = y_start
                continue
            s, iv, q, k, r, lm, y = out
            sec[d, idx] = s[-record:]
            impv[d, idx, :min(mi, len(iv))] = np.asarray(iv)[:mi]
            per[d, idx], ipc[d, idx], reg[d, idx], lam[d, idx] = q, k, r, lm
    long_name, units = _UNITS[parameter]
    dims = ("direction", "parameter")
    return xr.Dataset(
        {
            "section_angle": (dims + ("sample",), sec[..., 0], attrs("section_angle")),
            "section_velocity": (dims + ("sample",), sec[..., 1], attrs("section_velocity")),
            "impact_velocity": (dims + ("impact",), impv, attrs("impact_velocity")),
            "regime": (dims, reg, regime_attrs()),
            "period": (dims, per, attrs("period")),
            "impacts_per_cycle": (dims, ipc, attrs("impacts_per_cycle")),
            "lyapunov_exponent": (dims, lam, attrs("lyapunov_exponent")),
        },
        coords={"direction": ("direction", list(dirs), attrs("direction")),
                "parameter": ("parameter", values, {"long_name": long_name, "units": units}),
                "sample": ("sample", np.arange(record), attrs("section")),
                "impact": ("impact", np.arange(mi), attrs("impact"))},
        attrs={"parameter_name": parameter, "transient_periods": transient, "record_periods": record,
               "phase": float(phase)},
    )


__all__ = ["bifurcation"]
