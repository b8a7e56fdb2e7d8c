"""Measured against predicted records: time-domain, peak-envelope, period and spectral error figures."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import xarray as xr

from .._metadata import attrs
from .._validation import finite_array, finite_float
from ..analysis.spectral import spectrum
from . import _checks, _peaks

__all__ = ["compare", "Comparison"]


@dataclass(frozen=True)
class Comparison:
    """Error figures of a predicted record against a measured one (prediction minus measurement).

    Attributes
    ----------
    rms_error, max_error : float
        Root-mean-square and largest absolute difference over the record [units of the signal].
    nrms_error : float
        ``rms_error`` divided by the RMS of the measured signal about ``centre`` [1].
    peak_times, measured_peaks, predicted_peaks : ndarray
        Matched half-cycle extrema (absolute amplitudes from ``centre``) of both records, ``cycles`` cycles at most.
    envelope_rms_error, envelope_max_error : float
        RMS and largest absolute difference of the matched peak amplitudes [units of the signal].
    envelope_rms_relative, envelope_max_relative : float
        The same relative to the measured peak amplitudes [1].
    measured_period, predicted_period : float
        Mean periods from the matched peak times [s]; ``period_error`` their relative difference [1].
    measured_peak_omega, predicted_peak_omega : float
        Largest spectral peak of each [rad/s]; ``peak_omega_error`` their difference [rad/s] and
        ``peak_amplitude_error`` the difference of the peak amplitudes [units of the signal].
    info : dict
        Extra context set by the caller (e.g. the release of a predicted decay).

    Examples
    --------
    >>> import numpy as np, shiproll as sr
    >>> t = np.arange(0.0, 60.0, 0.01)
    >>> measured = 0.1 * np.exp(-0.02 * t) * np.cos(2.5 * t)
    >>> predicted = 0.1 * np.exp(-0.021 * t) * np.cos(2.5 * t)   # a little too much damping
    >>> c = sr.identify.compare(t, measured, predicted, cycles=20)
    >>> c.n_cycles, round(c.measured_period, 4), round(c.nrms_error, 4)   # 20 cycles of 2 pi / 2.5 s
    (20.0, 2.5133, 0.0238)
    >>> round(c.envelope_max_relative, 3), round(c.measured_peak_omega, 2)
    (0.049, 2.5)
    """

    t: np.ndarray = field(repr=False)
    measured: np.ndarray = field(repr=False)
    predicted: np.ndarray = field(repr=False)
    centre: float
    rms_error: float
    max_error: float
    nrms_error: float
    n_cycles: float
    peak_times: np.ndarray = field(repr=False)
    measured_peaks: np.ndarray = field(repr=False)
    predicted_peaks: np.ndarray = field(repr=False)
    envelope_rms_error: float
    envelope_max_error: float
    envelope_rms_relative: float
    envelope_max_relative: float
    measured_period: float
    predicted_period: float
    period_error: float
    measured_peak_omega: float
    predicted_peak_omega: float
    peak_omega_error: float
    peak_amplitude_error: float
    info: dict = field(default_factory=dict, repr=False, compare=False)

    def to_dict(self) -> dict:
        """The scalar figures, JSON-ready (NaN as None)."""
        out = {}
        for k, v in self.__dict__.items():
            if isinstance(v, (float, int)) and not isinstance(v, bool):
                out[k] = float(v) if math.isfinite(v) else None
        return out

    def peaks(self) -> xr.Dataset:
        """The matched peak amplitudes along ``half_cycle``."""
        return xr.Dataset(
            {"peak_time": ("half_cycle", self.peak_times, attrs("peak_time")),
             "measured_peak": ("half_cycle", self.measured_peaks, attrs("measured_peak")),
             "predicted_peak": ("half_cycle", self.predicted_peaks, attrs("predicted_peak"))},
            coords={"half_cycle": ("half_cycle", np.arange(self.peak_times.size), attrs("half_cycle"))},
        )

    def summary(self) -> str:
        """Three lines of the main figures (angles in the signal's units)."""
        return (f"time domain: rms {self.rms_error:.4g}, max {self.max_error:.4g}, normalised rms "
                f"{self.nrms_error:.2%}\n"
                f"peak envelope over {self.n_cycles:g} cycles: rms {self.envelope_rms_error:.4g} "
                f"({self.envelope_rms_relative:.2%}), max {self.envelope_max_error:.4g} ({self.envelope_max_relative:.2%})\n"
                f"period: measured {self.measured_period:.5g} s, predicted {self.predicted_period:.5g} s "
                f"({self.period_error:+.3%}); spectral peak {self.measured_peak_omega:.5g} vs "
                f"{self.predicted_peak_omega:.5g} rad/s")

    def plot(self, ax=None, title=None, degrees=True):
        """Overlay of measured and predicted records with the matched peaks (:mod:`shiproll.plotting.records`)."""
        from ..plotting.records import overlay

        return overlay(self.t, self.measured, self.predicted, ax=ax, title=title, degrees=degrees,
                       peaks=(self.peak_times, self.measured_peaks, self.predicted_peaks, self.centre))


def _match(tm, vm, tp, vp, tol):
    """Pairs of same-sign extrema closer than ``tol`` in time, in the order of the measured ones."""
    rows = []
    for t0, v0 in zip(tm, vm):
        same = np.flatnonzero(np.sign(vp) == np.sign(v0))
        if same.size == 0:
            continue
        j = same[np.argmin(np.abs(tp[same] - t0))]
        if abs(tp[j] - t0) <= tol:
            rows.append((t0, abs(v0), abs(vp[j]), tp[j]))
    return np.asarray(rows, dtype=float).reshape(-1, 4)


def _period(times):
    if times.size < 3:
        return math.nan
    return 2.0 * float(np.polyfit(np.arange(times.size), times, 1)[0])


def compare(t, measured, predicted, *, cycles=None, centre=None) -> Comparison:
    """Error figures of a predicted record against a measured one, sampled at the same times.

    Parameters
    ----------
    t : array_like, shape (n,)
        Times [s], uniformly sampled.
    measured, predicted : array_like, shape (n,)
        The two records (e.g. roll angle [rad]).
    cycles : float, optional
        Number of cycles (from the start) over which the peak envelope and the period are compared; all by default.
    centre : float, optional
        Angle the motion oscillates about (the offset) [units of the signal]; default the mean of ``measured``.

    Returns
    -------
    Comparison
        Time-domain errors, peak-envelope errors, periods and spectral peaks; ``.plot(ax=None)`` overlays both.

    Examples
    --------
    >>> import numpy as np, shiproll as sr
    >>> t = np.arange(0.0, 60.0, 0.01)
    >>> a = 0.1 * np.exp(-0.02 * t) * np.cos(2.5 * t)
    >>> b = 0.1 * np.exp(-0.021 * t) * np.cos(2.5 * t)
    >>> c = sr.identify.compare(t, a, b, cycles=20)
    >>> abs(c.period_error) < 1e-6, round(c.envelope_max_relative, 3)
    (True, 0.049)
    """
    t, m = _checks.record(t, measured, "measured", min_size=8)
    p = finite_array("predicted", predicted, min_size=8)
    if not t.shape == p.shape:
        raise ValueError(f"t, measured and predicted must have the same length, got {t.size}, {m.size} and "
                         f"{p.size}; sample the prediction at the record times (t_eval=t)")
    centre = float(np.mean(m)) if centre is None else finite_float("centre", centre)
    diff = p - m
    rms = float(np.sqrt(np.mean(diff**2)))
    ref = float(np.sqrt(np.mean((m - centre) ** 2)))
    sigma = _peaks.noise_level(m)
    tm, vm = _peaks.extrema(t, m - centre, sigma)
    tp, vp = _peaks.extrema(t, p - centre, max(sigma, _peaks.noise_level(p)))
    half = float(np.median(np.diff(tm))) if tm.size > 1 else math.inf
    pairs = _match(tm, vm, tp, vp, 0.5 * half)
    if cycles is not None:
        ncyc = finite_float("cycles", cycles)
        if ncyc <= 0:
            raise ValueError(f"cycles must be positive, got {cycles}; pass the number of cycles to compare")
        pairs = pairs[: int(round(2 * ncyc))]
    err = pairs[:, 2] - pairs[:, 1]
    rel = err / pairs[:, 1] if pairs.size else err
    nan = math.nan
    sm, sp = spectrum(t, m, n_peaks=1), spectrum(t, p, n_peaks=1)
    wm = float(sm.peak_omega[0]) if sm.sizes["peak"] else nan
    wp = float(sp.peak_omega[0]) if sp.sizes["peak"] else nan
    am = float(sm.peak_amplitude[0]) if sm.sizes["peak"] else nan
    ap = float(sp.peak_amplitude[0]) if sp.sizes["peak"] else nan
    tmeas, tpred = _period(pairs[:, 0]), _period(pairs[:, 3])
    return Comparison(
        t=t, measured=m, predicted=p, centre=centre, rms_error=rms, max_error=float(np.max(np.abs(diff))),
        nrms_error=rms / ref if ref > 0 else nan, n_cycles=pairs.shape[0] / 2.0,
        peak_times=pairs[:, 0], measured_peaks=pairs[:, 1], predicted_peaks=pairs[:, 2],
        envelope_rms_error=float(np.sqrt(np.mean(err**2))) if err.size else nan,
        envelope_max_error=float(np.max(np.abs(err))) if err.size else nan,
        envelope_rms_relative=float(np.sqrt(np.mean(rel**2))) if rel.size else nan,
        envelope_max_relative=float(np.max(np.abs(rel))) if rel.size else nan,
        measured_period=tmeas, predicted_period=tpred, period_error=tpred / tmeas - 1.0,
        measured_peak_omega=wm, predicted_peak_omega=wp, peak_omega_error=wp - wm, peak_amplitude_error=ap - am,
    )
