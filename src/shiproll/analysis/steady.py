"""Steady-state detection: when the amplitude and mean over a forcing period stop changing."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import xarray as xr

from .._metadata import attrs
from .._validation import finite_array, nonnegative_float, positive_float

__all__ = ["SteadyState", "steady_state"]


@dataclass(frozen=True)
class SteadyState:
    """Result of :func:`steady_state`.

    Attributes
    ----------
    steady : bool
        Whether the record ends in a steady state (its last ``ncycles`` cycles agree within the tolerance).
    start_time : float
        Start of the first cycle from which every later cycle agrees with the final state [s]; NaN if not steady.
    amplitude : float
        Mean over the steady cycles of half the peak-to-peak excursion per cycle [units of x]; when not
        steady, over the last ``ncycles`` cycles.
    mean : float
        Mean offset over the same cycles [units of x].
    n_steady : int
        Number of cycles found steady (0 if not steady).
    message : str
        One sentence on the outcome.
    cycles : xarray.Dataset
        Per cycle: ``cycle_start`` [s], ``cycle_amplitude`` and ``cycle_mean`` along ``cycle``.

    Examples
    --------
    >>> import numpy as np
    >>> from shiproll.analysis import steady_state
    >>> t = np.arange(0.0, 100.0, 0.01)
    >>> res = steady_state(t, 0.1 + (1 - np.exp(-t / 5.0)) * np.sin(2 * np.pi * t / 2.0), period=2.0)
    >>> res.message
    'steady from t=24 s over 37 cycles of 2 s'
    >>> res.start_time, res.n_steady, res.cycles.sizes["cycle"]
    (24.0, 37, 49)
    """

    steady: bool
    start_time: float
    amplitude: float
    mean: float
    n_steady: int
    message: str
    cycles: xr.Dataset

    def to_xarray(self) -> xr.Dataset:
        """The per-cycle table with the result in its ``attrs``."""
        out = self.cycles.copy()
        out.attrs.update(steady=int(self.steady), start_time=self.start_time, amplitude=self.amplitude,
                         mean=self.mean, n_steady=self.n_steady, message=self.message)
        return out


def steady_state(t, x, period: float, ncycles: int = 4, rtol: float = 0.01, *, atol: float = 0.0) -> SteadyState:
    """Find when a forced response has settled: cycle amplitude and mean no longer change.

    The record is cut into whole cycles of ``period`` from ``t[0]``. Each cycle gives an amplitude (half its
    peak-to-peak excursion) and a mean (time average). The final state is the average over the last
    ``ncycles`` cycles; a cycle agrees with it when both its amplitude and its mean differ from the final
    ones by at most ``rtol * scale + atol``, with ``scale = max(final amplitude, |final mean|)``. The record is
    steady when its last ``ncycles`` cycles agree, and the steady state starts at the first cycle from which
    all later cycles agree. For a subharmonic response pass the response period (n forcing periods).

    Parameters
    ----------
    t : array_like, shape (n,)
        Times [s], strictly increasing.
    x : array_like, shape (n,)
        Signal, e.g. roll angle [rad].
    period : float
        Forcing (or response) period [s].
    ncycles : int
        Number of final cycles that define, and must agree with, the steady state (>= 2).
    rtol : float
        Relative tolerance on the cycle amplitude and mean.
    atol : float
        Absolute tolerance added to the relative one [units of x], for responses that die out.

    Returns
    -------
    SteadyState

    Examples
    --------
    >>> import numpy as np
    >>> t = np.arange(0.0, 100.0, 0.01)
    >>> res = steady_state(t, 0.1 + (1 - np.exp(-t / 5.0)) * np.sin(2 * np.pi * t / 2.0), period=2.0)
    >>> bool(res.steady), round(res.amplitude, 2), round(res.mean, 2)
    (True, 1.0, 0.1)
    """
    t = finite_array("t", t, min_size=3)
    x = finite_array("x", x, min_size=3)
    if t.shape != x.shape:
        raise ValueError(f"t and x must have the same length, got {t.size} and {x.size}; pass matching arrays")
    if (np.diff(t) <= 0).any():
        raise ValueError("t must increase strictly; sort the record by time first")
    period = positive_float("period", period)
    rtol = positive_float("rtol", rtol)
    atol = nonnegative_float("atol", atol)
    if isinstance(ncycles, bool) or not isinstance(ncycles, (int, np.integer)) or ncycles < 2:
        raise ValueError(f"ncycles must be an integer >= 2, got {ncycles!r}")
    n = int(math.floor((t[-1] - t[0]) / period + 1e-9))
    if n < ncycles:
        raise ValueError(
            f"the record spans {n} whole period(s) of {period:g} s but ncycles={ncycles} are needed; "
            f"pass a longer record or a smaller ncycles"
        )
    starts = t[0] + period * np.arange(n)
    edges = np.searchsorted(t, np.append(starts, starts[-1] + period) - 1e-9 * period)
    amp, mean = np.empty(n), np.empty(n)
    for j in range(n):
        seg_t, seg_x = t[edges[j]:edges[j + 1] + 1], x[edges[j]:edges[j + 1] + 1]
        if seg_t.size < 3:
            raise ValueError(
                f"cycle {j} holds {seg_t.size} samples; sample at least a few points per period of {period:g} s"
            )
        amp[j] = 0.5 * (seg_x.max() - seg_x.min())
        mean[j] = np.trapezoid(seg_x, seg_t) / (seg_t[-1] - seg_t[0])
    amp_ref, mean_ref = amp[-ncycles:].mean(), mean[-ncycles:].mean()
    tol = rtol * max(amp_ref, abs(mean_ref)) + atol
    ok = (np.abs(amp - amp_ref) <= tol) & (np.abs(mean - mean_ref) <= tol)
    cycles = xr.Dataset(
        {
            "cycle_start": ("cycle", starts, attrs("cycle_start")),
            "cycle_amplitude": ("cycle", amp, attrs("cycle_amplitude")),
            "cycle_mean": ("cycle", mean, attrs("cycle_mean")),
        },
        coords={"cycle": ("cycle", np.arange(n), attrs("cycle"))},
        attrs={"period": period, "ncycles": int(ncycles), "rtol": rtol, "atol": atol},
    )
    if not ok[-ncycles:].all():
        spread = float(np.max(np.abs(amp[-ncycles:] - amp_ref)) / max(amp_ref, 1e-300))
        return SteadyState(
            False, math.nan, float(amp_ref), float(mean_ref), 0,
            f"not steady: the amplitude over the last {ncycles} cycles still varies by {spread:.2%} "
            f"(rtol={rtol:g}); pass a longer record",
            cycles,
        )
    k = int(n - np.argmin(ok[::-1])) if not ok.all() else 0
    return SteadyState(
        True, float(starts[k]), float(amp[k:].mean()), float(mean[k:].mean()), n - k,
        f"steady from t={starts[k]:g} s over {n - k} cycles of {period:g} s",
        cycles,
    )
