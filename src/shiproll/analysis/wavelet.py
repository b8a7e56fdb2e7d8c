"""Morlet scalogram, the classic ``cwt(x, 1:128, 'morl')``, and the scale / pseudo-period relation."""

from __future__ import annotations

import numpy as np
import pywt
import xarray as xr

from .._metadata import attrs
from .._validation import positive_float
from .spectral import uniform_record

__all__ = ["scalogram", "scale_to_period", "period_to_scale", "record_scales"]


def _central_frequency(wavelet: str, precision: int) -> float:
    try:
        return float(pywt.central_frequency(wavelet, precision=precision))
    except ValueError:
        raise ValueError(
            f"wavelet {wavelet!r} is not a continuous wavelet of PyWavelets; use one of pywt.wavelist(kind="
            f"'continuous'), e.g. 'morl'"
        ) from None


def scale_to_period(scale, dt: float, wavelet: str = "morl", precision: int = 10):
    """Pseudo-period [s] of a wavelet scale: ``scale * dt / fc`` with ``fc`` the centre frequency (0.8125 for 'morl').

    Parameters
    ----------
    scale : float or array_like
        Wavelet scale(s) [1].
    dt : float
        Sampling interval [s].
    wavelet : str
        PyWavelets continuous wavelet name.
    precision : int
        Precision used by :func:`pywt.central_frequency`.

    Examples
    --------
    >>> float(scale_to_period(81.25, 0.01))
    1.0
    """
    dt = positive_float("dt", dt)
    return np.asarray(scale, dtype=float) * dt / _central_frequency(wavelet, precision)


def period_to_scale(period, dt: float, wavelet: str = "morl", precision: int = 10):
    """Wavelet scale of a pseudo-period [s]: ``fc * period / dt``, the inverse of :func:`scale_to_period`.

    Examples
    --------
    >>> float(period_to_scale(1.0, 0.01))
    81.25
    """
    dt = positive_float("dt", dt)
    return _central_frequency(wavelet, precision) * np.asarray(period, dtype=float) / dt


def record_scales(t, x, wavelet: str = "morl", precision: int = 10, *, periods: float = 2.0,
                  max_count: int = 256) -> np.ndarray:
    """Wavelet scales that follow the record: from 1 up to ``periods`` times its dominant period.

    The dominant period is that of the largest peak of the amplitude spectrum (:func:`shiproll.analysis.spectrum`);
    the largest scale is at least 128 (the classic ``1..128``), and at most ``max_count`` scales are spaced
    evenly from 1 to it (so the pseudo-period stays linear in scale).

    Examples
    --------
    >>> import numpy as np
    >>> t = np.arange(0.0, 60.0, 0.01)
    >>> s = record_scales(t, np.sin(2.47 * t))  # a 2.54 s roll period at 100 Hz
    >>> round(float(scale_to_period(s[-1], 0.01)), 1)  # covers twice the period
    5.1
    """
    from .spectral import spectrum

    t, x, dt = uniform_record(t, x)
    spec = spectrum(t, x, n_peaks=1)
    top = 128.0
    if spec.sizes["peak"] and float(spec.peak_omega[0]) > 0:
        period = 2.0 * np.pi / float(spec.peak_omega[0])
        top = max(top, float(np.ceil(period_to_scale(periods * period, dt, wavelet, precision))))
    count = int(min(top, max_count))
    return np.linspace(1.0, top, count)


def scalogram(
    t,
    x,
    scales=range(1, 129),
    wavelet: str = "morl",
    precision: int = 10,
    *,
    method: str = "conv",
    units: str | None = None,
) -> xr.Dataset:
    """Continuous wavelet transform of a uniformly sampled record, as MATLAB's classic ``cwt(x, 1:128, 'morl')``.

    Calls ``pywt.cwt(x, scales, wavelet, sampling_period=dt, method=method, precision=precision)`` with the
    precision set explicitly (PyWavelets' default differs between versions). The pseudo-frequency of a scale
    is ``fc / (scale * dt)`` with ``fc = pywt.central_frequency(wavelet)`` (0.8125 for the real Morlet
    wavelet), so the pseudo-period is linear in scale (:func:`scale_to_period`).

    Parameters
    ----------
    t : array_like, shape (n,)
        Times [s], uniformly sampled.
    x : array_like, shape (n,)
        Signal, e.g. roll angle [rad].
    scales : array_like of float or "auto"
        Positive wavelet scales [1]; default the classic 1..128. ``"auto"`` follows the record
        (:func:`record_scales`: up to twice the dominant period, so a 2.5 s roll period at 100 Hz is covered,
        which 1..128 is not: it stops at a 1.58 s pseudo-period).
    wavelet : str
        PyWavelets continuous wavelet; ``"morl"`` is the real Morlet wavelet.
    precision : int
        Number of points ``2**precision`` on which the wavelet is integrated.
    method : {"conv", "fft"}
        Convolution method passed to :func:`pywt.cwt`.
    units : str, optional
        Units of ``x``, written on ``coefficient`` and ``magnitude``.

    Returns
    -------
    xarray.Dataset
        ``coefficient`` (real for a real wavelet) and ``magnitude = |coefficient|`` on dims
        ``(scale, time)``; coordinates ``pseudo_frequency`` [Hz] and ``pseudo_period`` [s] along ``scale``.

    Examples
    --------
    >>> import numpy as np
    >>> t = np.arange(0.0, 20.0, 0.01)
    >>> ds = scalogram(t, np.sin(2 * np.pi * t))
    >>> int(ds.magnitude.mean("time").argmax("scale")) + 1  # ridge near 0.8125 / (1 Hz * 0.01 s) = 81
    81
    """
    if isinstance(scales, str):
        if scales != "auto":
            raise ValueError(f"scales={scales!r} is not known; pass 'auto' or a sequence of positive scales")
        scales = record_scales(t, x, wavelet, precision)
    t, x, dt = uniform_record(t, x)
    scales = np.asarray(scales, dtype=float)
    if scales.ndim != 1 or scales.size == 0 or not np.all(np.isfinite(scales)) or np.any(scales <= 0):
        raise ValueError(f"scales must be a 1-D sequence of positive numbers, got {scales!r}; e.g. range(1, 129)")
    if isinstance(precision, bool) or not isinstance(precision, (int, np.integer)) or not 4 <= precision <= 20:
        raise ValueError(f"precision must be an integer between 4 and 20, got {precision!r}; 10 is the classic choice")
    fc = _central_frequency(wavelet, precision)
    coef, _ = pywt.cwt(x, scales, wavelet, sampling_period=dt, method=method, precision=precision)
    unit = {"units": units} if units is not None else {}
    return xr.Dataset(
        {
            "coefficient": (("scale", "time"), coef, {**attrs("coefficient"), **unit}),
            "magnitude": (("scale", "time"), np.abs(coef), {**attrs("magnitude"), **unit}),
        },
        coords={
            "scale": ("scale", scales, attrs("scale")),
            "time": ("time", t, attrs("time")),
            "pseudo_frequency": ("scale", fc / (scales * dt), attrs("pseudo_frequency")),
            "pseudo_period": ("scale", scales * dt / fc, attrs("pseudo_period")),
        },
        attrs={"wavelet": wavelet, "precision": int(precision), "central_frequency": fc, "dt": dt, "method": method},
    )
