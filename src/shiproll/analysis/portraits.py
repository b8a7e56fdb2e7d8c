"""Phase portrait, amplitude-velocity diagram and stroboscopic (Poincare) section of a roll record."""

from __future__ import annotations

import math

import numpy as np
import xarray as xr
from scipy.interpolate import CubicHermiteSpline

from .._metadata import attrs
from .._validation import finite_array, finite_float, nonnegative_float, positive_float

__all__ = ["phase_portrait", "amplitude_velocity", "stroboscopic", "velocity"]


def velocity(t, phi, *, window=None, polyorder: int = 3) -> tuple[np.ndarray, str]:
    """Roll velocity [rad/s] of a sampled angle record by a Savitzky-Golay derivative, and what was used.

    :func:`scipy.signal.savgol_filter` with ``deriv=1``: a cubic (``polyorder``) fitted by least squares over
    ``window`` samples around each one. The default window is an eighth of the dominant period (zero
    crossings of the record about its median), odd, at least ``polyorder + 2`` samples: the roll itself
    passes almost unchanged (gain 0.99996 at the roll frequency) while the noise of a raw difference, which
    grows as ``1 / dt``, is averaged out. Non-uniform sampling falls back to :func:`numpy.gradient`.

    Returns
    -------
    (ndarray, str)
        The velocity and one sentence naming the differentiator, e.g. for ``attrs["velocity_method"]``.

    Examples
    --------
    >>> import numpy as np
    >>> t = np.arange(0.0, 20.0, 0.01)
    >>> v, how = velocity(t, np.sin(2.5 * t))
    >>> bool(np.abs(v - 2.5 * np.cos(2.5 * t))[50:-50].max() < 2e-4), how.split(",")[0]
    (True, 'Savitzky-Golay derivative (scipy.signal.savgol_filter)')
    """
    from scipy.signal import savgol_filter

    t = np.asarray(t, dtype=float)
    phi = np.asarray(phi, dtype=float)
    steps = np.diff(t)
    dt = float(np.median(steps))
    if t.size < 7 or np.abs(steps - dt).max() > 0.01 * dt:
        return np.gradient(phi, t, edge_order=2), "numpy.gradient of roll_angle (second order)"
    if window is None:
        y = phi - np.median(phi)
        cross = np.flatnonzero(np.diff(np.signbit(y)))
        period_samples = 2.0 * float(np.median(np.diff(cross))) if cross.size > 2 else t.size / 4.0
        window = int(period_samples / 8.0)
    window = max(int(window), polyorder + 2)
    window += 1 - window % 2
    if window > t.size:
        window = t.size if t.size % 2 else t.size - 1
    if window <= polyorder:
        return np.gradient(phi, t, edge_order=2), "numpy.gradient of roll_angle (second order)"
    v = savgol_filter(phi, window, polyorder, deriv=1, delta=dt, mode="interp")
    return v, (f"Savitzky-Golay derivative (scipy.signal.savgol_filter), polynomial order {polyorder} over "
               f"{window} samples ({window * dt:.3g} s)")


def _record(t, phi, dphi) -> tuple[np.ndarray, np.ndarray, np.ndarray, str]:
    """Validated ``t, phi, dphi``; ``dphi`` by :func:`velocity` (Savitzky-Golay) when not given."""
    t = finite_array("t", t, min_size=3)
    phi = finite_array("phi", phi, min_size=3)
    if phi.shape != t.shape:
        raise ValueError(f"t and phi must have the same length, got {t.size} and {phi.size}; pass matching arrays")
    steps = np.diff(t)
    if (steps <= 0).any():
        i = int(np.flatnonzero(steps <= 0)[0]) + 1
        raise ValueError(f"t must increase strictly, but t[{i}]={t[i]} follows t[{i - 1}]={t[i - 1]}; sort the record")
    if dphi is None:
        v, how = velocity(t, phi)
        return t, phi, v, how
    dphi = finite_array("dphi", dphi, min_size=3)
    if dphi.shape != t.shape:
        raise ValueError(f"t and dphi must have the same length, got {t.size} and {dphi.size}; pass matching arrays")
    return t, phi, dphi, "given"


def phase_portrait(t, phi, dphi=None) -> xr.Dataset:
    """Roll angle against roll velocity along the record.

    Parameters
    ----------
    t : array_like, shape (n,)
        Times [s], strictly increasing.
    phi : array_like, shape (n,)
        Roll angle [rad].
    dphi : array_like, shape (n,), optional
        Roll velocity [rad/s]; by :func:`velocity` (Savitzky-Golay derivative) when not given.

    Returns
    -------
    xarray.Dataset
        ``roll_angle`` [rad] and ``roll_velocity`` [rad/s] along ``time`` [s];
        ``attrs["velocity_source"]`` says where the velocity came from.

    Examples
    --------
    >>> import numpy as np
    >>> t = np.linspace(0.0, 10.0, 1001)
    >>> ds = phase_portrait(t, 0.2 * np.sin(t))
    >>> round(float(ds.roll_velocity[0]), 3)
    0.2
    """
    t, phi, dphi, source = _record(t, phi, dphi)
    return xr.Dataset(
        {"roll_angle": ("time", phi, attrs("roll_angle")), "roll_velocity": ("time", dphi, attrs("roll_velocity"))},
        coords={"time": ("time", t, attrs("time"))},
        attrs={"velocity_source": source},
    )


def amplitude_velocity(t, phi, dphi=None, *, centre: float = 0.0, hysteresis: float = 0.0) -> xr.Dataset:
    """Amplitude against peak velocity, one point per half cycle.

    A half cycle is the stretch between two successive crossings of ``centre``; its amplitude is the
    largest ``|phi - centre|`` in it and its peak velocity the largest ``|dphi|``. A crossing counts only
    once the signal has gone more than ``hysteresis`` past the centre, so noise near the centre does not
    split half cycles. The partial half cycles at both ends of the record are dropped.

    Parameters
    ----------
    t, phi, dphi : array_like, shape (n,)
        Times [s], roll angle [rad], roll velocity [rad/s] (by :func:`velocity` when ``None``).
    centre : float
        Angle the motion oscillates about [rad], e.g. a mean heel.
    hysteresis : float
        Half-width of the dead band about ``centre`` [rad].

    Returns
    -------
    xarray.Dataset
        Along ``half_cycle``: ``roll_amplitude`` [rad], ``amplitude_time`` [s], ``peak_velocity`` [rad/s]
        and ``half_cycle_side`` (+1 above the centre, -1 below).

    Examples
    --------
    >>> import numpy as np
    >>> t = np.linspace(0.0, 20.0, 4001)
    >>> ds = amplitude_velocity(t, 0.3 * np.sin(2.0 * t + 0.1))
    >>> round(float(ds.roll_amplitude[0]), 3), round(float(ds.peak_velocity[0]), 3)
    (0.3, 0.6)
    """
    t, phi, dphi, source = _record(t, phi, dphi)
    centre = finite_float("centre", centre)
    hysteresis = nonnegative_float("hysteresis", hysteresis)
    y = phi - centre
    state = np.where(y > hysteresis, 1, np.where(y < -hysteresis, -1, 0))
    if hysteresis == 0.0:
        state[state == 0] = 1
    known = np.flatnonzero(state)
    if known.size == 0:
        raise ValueError(f"phi never leaves centre={centre} by more than hysteresis={hysteresis}; lower hysteresis")
    filled = state[known][np.maximum(np.searchsorted(known, np.arange(y.size), side="right") - 1, 0)]
    cuts = np.flatnonzero(np.diff(filled)) + 1
    amp, when, vel, side = [], [], [], []
    for a, b in zip(cuts[:-1], cuts[1:]):
        k = a + int(np.argmax(np.abs(y[a:b])))
        amp.append(abs(y[k]))
        when.append(t[k])
        vel.append(float(np.max(np.abs(dphi[a:b]))))
        side.append(int(filled[a]))
    return xr.Dataset(
        {
            "roll_amplitude": (
                "half_cycle",
                np.asarray(amp, dtype=float),
                {**attrs("roll_amplitude"), "long_name": "roll amplitude of the half cycle, from the centre"},
            ),
            "amplitude_time": ("half_cycle", np.asarray(when, dtype=float), attrs("amplitude_time")),
            "peak_velocity": ("half_cycle", np.asarray(vel, dtype=float), attrs("peak_velocity")),
            "half_cycle_side": ("half_cycle", np.asarray(side, dtype=int), attrs("half_cycle_side")),
        },
        coords={"half_cycle": ("half_cycle", np.arange(len(amp)), attrs("half_cycle"))},
        attrs={"centre": centre, "hysteresis": hysteresis, "velocity_source": source},
    )


def stroboscopic(
    t, phi, dphi=None, period: float | None = None, phase: float = 0.0, skip: int = 0, *, t0: float | None = None,
    method: str = "linear",
) -> xr.Dataset:
    """Stroboscopic (Poincare) section: the state sampled once per forcing period.

    Samples are taken at ``t0 + phase / omega + k * period`` (``omega = 2 pi / period``) for every integer
    ``k`` whose time lies inside the record, then the first ``skip`` are dropped (a transient).

    Parameters
    ----------
    t, phi, dphi : array_like, shape (n,)
        Times [s], roll angle [rad], roll velocity [rad/s] (by :func:`velocity` when ``None``).
    period : float
        Forcing period [s].
    phase : float
        Forcing phase of the section [rad].
    skip : int
        Number of leading samples dropped.
    t0 : float, optional
        Time at which the forcing phase is zero [s]; default ``t[0]``.
    method : {"linear", "hermite"}
        Interpolation of the angle between samples; "hermite" uses ``dphi`` as the derivative (cubic,
        more accurate on smooth motion); the velocity is always interpolated linearly.

    Returns
    -------
    xarray.Dataset
        Along ``section`` (the ``k`` above): ``section_time`` [s], ``roll_angle`` [rad], ``roll_velocity`` [rad/s].

    Examples
    --------
    >>> import numpy as np
    >>> t = np.linspace(0.0, 30.0, 3001)
    >>> ds = stroboscopic(t, np.sin(t), np.cos(t), period=2 * np.pi)
    >>> np.round(ds.roll_velocity.values, 3).tolist()
    [1.0, 1.0, 1.0, 1.0, 1.0]
    """
    t, phi, dphi, source = _record(t, phi, dphi)
    if period is None:
        raise TypeError("stroboscopic() needs the forcing period [s]; pass period=2 * math.pi / omega")
    period = positive_float("period", period)
    phase = finite_float("phase", phase)
    if isinstance(skip, bool) or not isinstance(skip, (int, np.integer)) or skip < 0:
        raise ValueError(f"skip must be a non-negative integer, got {skip!r}")
    if method not in ("linear", "hermite"):
        raise ValueError(f"method must be 'linear' or 'hermite', got {method!r}")
    t0 = float(t[0]) if t0 is None else finite_float("t0", t0)
    first = t0 + phase * period / (2.0 * math.pi)
    k = np.arange(math.ceil((t[0] - first) / period - 1e-9), math.floor((t[-1] - first) / period + 1e-9) + 1)
    k = k[skip:]
    times = np.clip(first + k * period, t[0], t[-1])
    if method == "hermite":
        angle = CubicHermiteSpline(t, phi, dphi)(times)
    else:
        angle = np.interp(times, t, phi)
    return xr.Dataset(
        {
            "section_time": ("section", times, attrs("section_time")),
            "roll_angle": ("section", angle, attrs("roll_angle")),
            "roll_velocity": ("section", np.interp(times, t, dphi), attrs("roll_velocity")),
        },
        coords={"section": ("section", k.astype(int), attrs("section"))},
        attrs={"period": period, "phase": phase, "t0": t0, "skip": int(skip), "velocity_source": source},
    )
