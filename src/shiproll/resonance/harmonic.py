"""Signal primitives of the HERM analysis for any record, simulated or measured.

Phases are radians; the phase lags returned by :func:`phase_shift`, :func:`phase_difference` and
:func:`peak_lag` are degrees in ``[0, 360)``, as their names in the HERM dataset say (units ``"deg"``).
Nothing here knows about the simulator: pass sample times ``t`` [s] (strictly increasing) and sampled signals.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from scipy.interpolate import CubicSpline
from scipy.signal import find_peaks

from .._validation import finite_array, finite_float, positive_float

__all__ = [
    "Fundamental",
    "PeakInertia",
    "equivalent_damping",
    "fundamental",
    "inertia_at_peaks",
    "peak_lag",
    "peaks",
    "phase_difference",
    "phase_shift",
    "work_per_cycle",
]


class Fundamental(NamedTuple):
    """Least-squares fit ``x ~ mean + amplitude * sin(omega t + phase)``; ``rms`` is the residual rms.

    ``amplitude``, ``mean`` and ``rms`` are in the units of the signal, ``phase`` in rad (:func:`fundamental`).

    Examples
    --------
    >>> import numpy as np
    >>> from shiproll.resonance import fundamental
    >>> t = np.linspace(0.0, 10.0, 501)
    >>> fit = fundamental(t, 0.1 + 2.0 * np.sin(1.5 * t + 0.3), 1.5)
    >>> type(fit).__name__, fit._fields
    ('Fundamental', ('amplitude', 'phase', 'mean', 'rms'))
    >>> amplitude, phase, mean, rms = fit
    >>> round(amplitude, 9), round(phase, 9), round(mean, 9), rms < 1e-12
    (2.0, 0.3, 0.1, True)
    """

    amplitude: float
    phase: float
    mean: float
    rms: float


class PeakInertia(NamedTuple):
    """Total inertia estimated at roll extremes: ``mean`` and per-extreme ``values`` [kg m^2] at ``times`` [s].

    Examples
    --------
    >>> import numpy as np
    >>> from shiproll.resonance import inertia_at_peaks
    >>> t = np.linspace(0.0, 30.0, 3001)
    >>> phi = 0.2 * np.sin(1.2 * t)                      # undamped: M = (C - I w^2) phi, I = 2 kg m^2
    >>> est = inertia_at_peaks(t, (5.0 - 2.0 * 1.44) * phi, lambda p: 5.0 * p, -1.44 * phi, phi, omega=1.2)
    >>> round(est.mean, 6), len(est.values), round(float(est.times[0]), 4)   # first extreme at pi / (2 * 1.2) s
    (2.0, 11, 1.309)
    """

    mean: float
    values: np.ndarray
    times: np.ndarray


def _record(t, **signals) -> tuple[np.ndarray, list[np.ndarray]]:
    """Validate the time base and signals of equal length; return them as float arrays."""
    t = finite_array("t", t, min_size=4)
    if np.any(np.diff(t) <= 0.0):
        i = int(np.flatnonzero(np.diff(t) <= 0.0)[0])
        raise ValueError(
            f"t must be strictly increasing, but t[{i + 1}] = {t[i + 1]} <= t[{i}] = {t[i]}; sort the record"
        )
    out = []
    for name, x in signals.items():
        x = finite_array(name, x)
        if x.shape != t.shape:
            raise ValueError(f"{name} has {x.size} samples but t has {t.size}; pass one value per time")
        out.append(x)
    return t, out


def _wrap_deg(angle_rad: float) -> float:
    deg = math.degrees(angle_rad) % 360.0
    return 0.0 if deg >= 360.0 else deg


def fundamental(t, x, omega) -> Fundamental:
    """Fit the fundamental harmonic ``x ~ c0 + A sin(omega t + theta)`` by linear least squares.

    Parameters
    ----------
    t, x : array_like, shape (n,)
        Sample times [s], strictly increasing, and the signal (any units).
    omega : float
        Angular frequency [rad/s] > 0.

    Returns
    -------
    Fundamental
        ``amplitude`` A >= 0 and ``mean`` c0 (units of x), ``phase`` theta [rad] in (-pi, pi], residual ``rms``.

    Examples
    --------
    >>> t = np.linspace(0.0, 10.0, 501)
    >>> fit = fundamental(t, 0.1 + 2.0 * np.sin(1.5 * t + 0.3), 1.5)
    >>> round(fit.amplitude, 9), round(fit.phase, 9), round(fit.mean, 9)
    (2.0, 0.3, 0.1)
    """
    omega = positive_float("omega", omega)
    t, (x,) = _record(t, x=x)
    wt = omega * t
    basis = np.column_stack([np.ones_like(t), np.cos(wt), np.sin(wt)])
    (c0, a, b), *_ = np.linalg.lstsq(basis, x, rcond=None)
    rms = float(np.sqrt(np.mean((x - basis @ np.array([c0, a, b])) ** 2)))
    return Fundamental(float(math.hypot(a, b)), float(math.atan2(a, b)), float(c0), rms)


def _lag_deg(t, omega, **signals) -> float:
    t, (lead, lagging) = _record(t, **signals)    # validated under the caller's argument names
    return _wrap_deg(fundamental(t, lead, omega).phase - fundamental(t, lagging, omega).phase)


def phase_shift(t, moment, roll, omega) -> float:
    """Phase shift [deg] in ``[0, 360)``: the lag of roll behind the moment from their fundamental fits.

    For a linear oscillator it is ``atan2(B omega, C - I omega**2)``: near 90 deg at resonance, below 90 under
    resonance and above 90 over resonance.

    Parameters
    ----------
    t, moment, roll : array_like, shape (n,)
        Sample times [s], roll moment (any units) and roll angle [rad].
    omega : float
        Forcing angular frequency [rad/s] > 0.

    Examples
    --------
    >>> t = np.linspace(0.0, 20.0, 2001)
    >>> print(f"{phase_shift(t, np.sin(2.0 * t), 0.1 * np.sin(2.0 * t - 0.5), 2.0):.4f}")  # 0.5 rad
    28.6479
    """
    return _lag_deg(t, omega, moment=moment, roll=roll)


def phase_difference(t, roll, acceleration, omega) -> float:
    """Phase difference [deg] in ``[0, 360)``: the lag of roll acceleration behind roll angle (fundamental fits).

    It is 180 deg for a pure harmonic, where ``acceleration = -omega**2 roll``; nonlinear
    restoring or impacts move it away from 180.

    Parameters
    ----------
    t, roll, acceleration : array_like, shape (n,)
        Sample times [s], roll angle [rad] and roll acceleration [rad/s^2].
    omega : float
        Forcing angular frequency [rad/s] > 0.

    Examples
    --------
    >>> t = np.linspace(0.0, 20.0, 2001)
    >>> round(phase_difference(t, np.sin(2.0 * t), -4.0 * np.sin(2.0 * t), 2.0), 6)
    180.0
    """
    return _lag_deg(t, omega, roll=roll, acceleration=acceleration)


def _vertex(t3: np.ndarray, y3: np.ndarray) -> tuple[float, np.ndarray]:
    """Vertex time of the parabola through three points and the Lagrange weights there."""
    t0, t1, t2 = t3
    y0, y1, y2 = y3
    d0, d2 = t0 - t1, t2 - t1
    s0, s2 = (y0 - y1) / d0, (y2 - y1) / d2      # slopes from the middle point
    curv = (s2 - s0) / (d2 - d0)                 # y = y1 + s0 u + curv u (u - d0), u = t - t1
    u = 0.5 * (d0 - s0 / curv) if curv != 0.0 else 0.0
    u = min(max(u, d0), d2)
    weights = np.array([u * (u - d2) / (d0 * (d0 - d2)),
                        (u - d0) * (u - d2) / (d0 * d2),
                        u * (u - d0) / (d2 * (d2 - d0))])
    return t1 + u, weights


def peaks(t, x, omega=None, minima=False) -> tuple[np.ndarray, np.ndarray]:
    """Times and indices of the maxima (or minima) of an oscillating signal, one per forcing cycle.

    Peaks are local extrema beyond the record mean with a prominence of at least a quarter of the peak-to-peak
    range and, when ``omega`` is given, at least 0.75 periods apart; their times are refined by parabolic
    interpolation through the extreme sample and its neighbours, for sub-sample accuracy.

    Parameters
    ----------
    t, x : array_like, shape (n,)
        Sample times [s], strictly increasing, and the signal (any units).
    omega : float, optional
        Forcing angular frequency [rad/s]; None relies on the prominence alone.
    minima : bool, optional
        Return the minima instead of the maxima.

    Returns
    -------
    times : ndarray
        Interpolated peak times [s].
    index : ndarray of int
        Index of the extreme sample of each peak.

    Examples
    --------
    >>> t = np.linspace(0.0, 10.0, 1001)
    >>> times, _ = peaks(t, np.sin(np.pi * t), omega=np.pi)
    >>> np.round(times, 6).tolist()
    [0.5, 2.5, 4.5, 6.5, 8.5]
    """
    t, (x,) = _record(t, x=x)
    y = -x if minima else x
    distance = None
    if omega is not None:
        period = 2.0 * math.pi / positive_float("omega", omega)
        distance = max(1, int(0.75 * period / np.median(np.diff(t))))
    index, _ = find_peaks(y, height=float(np.mean(y)), prominence=0.25 * float(np.ptp(y)), distance=distance)
    index = index[(index > 0) & (index < t.size - 1)]
    times = np.array([_vertex(t[i - 1:i + 2], y[i - 1:i + 2])[0] for i in index])
    return times, index


def peak_lag(t, a, b, omega) -> float:
    """Phase lag [deg] in ``[0, 360)`` of the peaks of ``b`` behind the nearest preceding peaks of ``a``.

    Each peak of ``b`` is paired with the last peak of ``a`` at or before it; the time lags are turned into
    phases ``omega * lag`` and averaged on the circle, so lags straddling 0 / 360 deg do not average to 180.

    Parameters
    ----------
    t, a, b : array_like, shape (n,)
        Sample times [s], leading and lagging signals (any units).
    omega : float
        Forcing angular frequency [rad/s] > 0.

    Examples
    --------
    >>> t = np.linspace(0.0, 20.0, 4001)
    >>> print(f"{peak_lag(t, np.sin(2.0 * t), np.sin(2.0 * t - 0.5), 2.0):.3f}")  # 0.5 rad
    28.648
    """
    omega = positive_float("omega", omega)
    t, (a, b) = _record(t, a=a, b=b)
    ta, _ = peaks(t, a, omega)
    tb, _ = peaks(t, b, omega)
    k = np.searchsorted(ta, tb, side="right") - 1
    lags = tb[k >= 0] - ta[k[k >= 0]]
    if lags.size == 0:
        raise ValueError(
            f"found {ta.size} peaks of a and {tb.size} peaks of b but no peak of b after a peak of a; "
            "pass a record of several forcing cycles"
        )
    phases = omega * lags
    return _wrap_deg(math.atan2(np.mean(np.sin(phases)), np.mean(np.cos(phases))))


def inertia_at_peaks(t, moment, restoring, acceleration, roll, omega=None) -> PeakInertia:
    """Total roll inertia at the roll extremes: ``I_tot = (M(t_p) - C(phi_p)) / phi''(t_p)``.

    At a roll maximum or minimum the velocity, and with it the damping moment, vanishes. Extremes are located
    by :func:`peaks` (both maxima and minima are used) and every signal is interpolated there with the same
    three-point parabola.

    Parameters
    ----------
    t, moment : array_like, shape (n,)
        Sample times [s] and roll moment ``M(t)`` [N m].
    restoring : array_like, shape (n,), or callable
        Restoring moment ``C(phi(t))`` [N m] at the samples, or a function ``C(phi)`` of the roll angle [rad].
    acceleration, roll : array_like, shape (n,)
        Roll acceleration [rad/s^2] and roll angle [rad].
    omega : float, optional
        Forcing angular frequency [rad/s], used to keep one extreme per cycle; None relies on prominence.

    Returns
    -------
    PeakInertia
        ``mean`` [kg m^2], per-extreme ``values`` [kg m^2] and their ``times`` [s].

    Examples
    --------
    >>> t = np.linspace(0.0, 30.0, 3001)
    >>> phi = 0.2 * np.sin(1.2 * t)                      # undamped: M = (C - I w^2) phi
    >>> est = inertia_at_peaks(t, (5.0 - 2.0 * 1.44) * phi, lambda p: 5.0 * p, -1.44 * phi, phi, omega=1.2)
    >>> round(est.mean, 6)
    2.0
    """
    callable_restoring = callable(restoring)
    signals = dict(moment=moment, acceleration=acceleration, roll=roll)
    if not callable_restoring:
        signals["restoring"] = restoring
    t, arrays = _record(t, **signals)
    arrays = dict(zip(signals, arrays))
    phi = arrays["roll"]
    times, values = [], []
    for minima in (False, True):
        for i in peaks(t, phi, omega, minima=minima)[1]:
            sl = slice(i - 1, i + 2)
            tp, w = _vertex(t[sl], -phi[sl] if minima else phi[sl])
            at = {name: float(w @ x[sl]) for name, x in arrays.items()}
            c = float(restoring(at["roll"])) if callable_restoring else at["restoring"]
            times.append(tp)
            values.append((at["moment"] - c) / at["acceleration"])
    if not values:
        raise ValueError("found no roll extremes in the record; pass a record of several forcing cycles")
    order = np.argsort(times)
    values = np.asarray(values)[order]
    return PeakInertia(float(np.mean(values)), values, np.asarray(times)[order])


def _cycle_window(t: np.ndarray, omega: float, cycles) -> tuple[float, int]:
    period = 2.0 * math.pi / omega
    available = (t[-1] - t[0]) / period
    whole = int(math.floor(available * (1.0 + 1e-12)))
    n = whole if cycles is None else int(cycles)
    if n < 1 or n > whole:
        need = "at least one" if cycles is None else f"{n}"
        raise ValueError(
            f"the record spans {available:.3g} forcing cycles at omega = {omega:.4g} rad/s but {need} whole "
            "cycles are needed; pass a longer record or fewer cycles"
        )
    return max(t[-1] - n * period, t[0]), n


def work_per_cycle(t, moment, dphi, omega, cycles=None) -> float:
    """Work of the moment per forcing cycle, ``W = (1/n) * integral of M dphi/dt dt`` over the last ``n`` cycles.

    The integrand is interpolated by a cubic spline, so the window needs not start on a sample.

    Parameters
    ----------
    t, moment, dphi : array_like, shape (n,)
        Sample times [s], roll moment [N m] and roll velocity [rad/s].
    omega : float
        Forcing angular frequency [rad/s].
    cycles : int, optional
        Number of whole cycles ending at the last sample; None uses all whole cycles of the record.

    Returns
    -------
    float
        Work per cycle [J] (N m rad); positive when the moment feeds energy into the roll.

    Examples
    --------
    >>> t = np.linspace(0.0, 4.0 * np.pi, 2001)           # linear damper B = 0.5, A = 0.1, omega = 1
    >>> round(work_per_cycle(t, 0.5 * 0.1 * np.cos(t), 0.1 * np.cos(t), 1.0) / (np.pi * 0.5 * 0.1**2), 6)
    1.0
    """
    omega = positive_float("omega", omega)
    t, (moment, dphi) = _record(t, moment=moment, dphi=dphi)
    start, n = _cycle_window(t, omega, cycles)
    power = CubicSpline(t, moment * dphi)
    return float(power.integrate(start, t[-1]) / n)


def equivalent_damping(work, amplitude, omega) -> float:
    """Linear equivalent damping ``B_eq = W / (pi omega A**2)`` [N m s].

    A linear damper ``B phi'`` dissipates ``pi B omega A**2`` per cycle of ``phi = A sin(omega t)``.

    Parameters
    ----------
    work : float
        Work per cycle [J], e.g. from :func:`work_per_cycle`.
    amplitude : float
        Roll amplitude A [rad] > 0.
    omega : float
        Angular frequency [rad/s] > 0.

    Examples
    --------
    >>> round(equivalent_damping(np.pi * 0.5 * 1.0 * 0.1**2, 0.1, 1.0), 12)
    0.5
    """
    work = finite_float("work", work)
    return work / (math.pi * positive_float("omega", omega) * positive_float("amplitude", amplitude) ** 2)
