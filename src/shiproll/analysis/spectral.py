"""One-sided amplitude spectrum of a uniformly sampled record, with refined peak frequencies."""

from __future__ import annotations

import math

import numpy as np
import xarray as xr
from scipy.optimize import minimize_scalar
from scipy.signal import find_peaks

from .._metadata import attrs
from .._validation import finite_array

__all__ = ["spectrum", "noise_floor"]


def uniform_record(t, x, *, name: str = "x", rtol: float = 0.01, min_size: int = 4,
                   uniform: bool = True) -> tuple[np.ndarray, np.ndarray, float]:
    """Validate a record ``(t, x)`` and return it as arrays with its (median) sampling interval ``dt`` [s].

    ``name`` is how messages call ``x``. With ``uniform`` the intervals must all lie within ``rtol``
    (relative) of their median, as for the KVLCC2 records whose clock jitters by about 1e-5 s at 100 Hz.
    """
    t = finite_array("t", t, min_size=min_size)
    x = finite_array(name, x, min_size=min_size)
    if t.shape != x.shape:
        raise ValueError(f"t and {name} must have the same length, got {t.size} and {x.size}; pass matching arrays")
    steps = np.diff(t)
    if (steps <= 0).any():
        i = int(np.flatnonzero(steps <= 0)[0]) + 1
        raise ValueError(f"t must increase strictly, but t[{i}]={t[i]} follows t[{i - 1}]={t[i - 1]}; sort the record")
    dt = float(np.median(steps))
    dev = np.abs(steps - dt) / dt
    if uniform and dev.max() > rtol:
        i = int(np.argmax(dev > rtol))
        raise ValueError(
            f"t is not uniformly sampled (t[{i + 1}] - t[{i}] = {steps[i]:g} s against a median of {dt:g} s); "
            f"resample the record first (shiproll.io.read_record(..., resample=True) or numpy.interp)"
        )
    return t, x, dt


def _dtft_amplitude(t: np.ndarray, x0: np.ndarray, omega: float) -> float:
    """Amplitude ``2 |sum x0 exp(-i omega t)| / N`` of the zero-mean record at any angular frequency."""
    return 2.0 * abs(np.dot(x0, np.exp(-1j * omega * (t - t[0])))) / x0.size


def noise_floor(amplitude) -> float:
    """Noise floor of an amplitude spectrum: the median of its bins above zero frequency.

    A record holds a few components and many bins of noise, so the median is set by the noise; for white
    noise of standard deviation ``s`` over ``N`` samples it is ``1.18 * 2 s / sqrt(2 N)`` (Rayleigh median).

    Parameters
    ----------
    amplitude : array_like
        One-sided amplitude spectrum, zero frequency first (``spectrum(...).amplitude``), in the signal's units.

    Returns
    -------
    float
        The noise floor, in the signal's units.

    Examples
    --------
    >>> import numpy as np
    >>> from shiproll.analysis import noise_floor, spectrum
    >>> t = np.arange(0.0, 100.0, 0.01)
    >>> x = 0.1 * np.sin(2 * np.pi * 0.43 * t) + np.random.default_rng(0).normal(0.0, 0.001, t.size)
    >>> floor = noise_floor(spectrum(t, x).amplitude.values)
    >>> round(floor / (1.18 * 2 * 0.001 / (2 * t.size) ** 0.5), 2)   # against the white-noise median
    1.0
    """
    a = np.asarray(amplitude, dtype=float)[1:]
    return float(np.median(a)) if a.size else 0.0


def _clear_of_leakage(amp, j: int, i: int) -> bool:
    """Whether the maximum at bin ``j`` rises above the leakage of the larger peak at bin ``i``: outside its
    main lobe (more than 1.5 bins away) and above four times the side-lobe envelope ``A_i / (pi |j - i|)`` of a
    record cut off by its ends (no window)."""
    gap = abs(int(j) - int(i))
    return gap > 1.5 and amp[j] > 4.0 * amp[i] / (math.pi * gap)


def spectrum(t, x, n_peaks: int = 3, *, units: str | None = None, prominence="auto") -> xr.Dataset:
    """One-sided amplitude spectrum by FFT with the largest peaks, their frequency refined between bins.

    The amplitude at zero frequency is ``|mean(x)|`` (the mean is kept); at the other bins it is
    ``2 |X_k| / N``, so a sine of amplitude ``A`` on a bin reads ``A``. Each peak (a local maximum of the
    spectrum, zero frequency excluded) is refined by maximising the discrete-time Fourier transform of the
    zero-mean record between its neighbouring bins, which is zero padding carried to the limit: the
    frequency of a pure sine is found to a small fraction of a bin even when it falls between bins.

    Parameters
    ----------
    t : array_like, shape (n,)
        Times [s], uniformly sampled (relative jitter under 1 %).
    x : array_like, shape (n,)
        Signal, e.g. roll angle [rad].
    n_peaks : int
        Most peaks kept, largest first; fewer when fewer stand out.
    prominence : "auto", float or None
        Which local maxima count as peaks. ``"auto"``: those whose prominence (height above the higher of the
        two troughs that separate them from larger maxima, as :func:`scipy.signal.find_peaks` measures it)
        exceeds 6 times the noise floor (:func:`noise_floor`, in ``attrs["noise_floor"]``) and that rise above
        the leakage of every larger peak (outside its main lobe and above four times its side-lobe envelope
        ``A / (pi * bins apart)``, the leakage of a record cut off at its ends); the largest maximum always
        counts.
        A float: that prominence in the units of ``x``. ``None``: every local maximum, as before.
    units : str, optional
        Units of ``x``, written on ``amplitude`` and ``peak_amplitude`` (default "same as signal").

    Returns
    -------
    xarray.Dataset
        ``amplitude`` along ``omega`` [rad/s] with coordinate ``freq_hz`` [Hz]; ``peak_omega`` [rad/s],
        ``peak_freq_hz`` [Hz], ``peak_amplitude`` and ``peak_prominence`` along ``peak``; ``attrs["dt"]`` [s]
        and ``attrs["noise_floor"]``.

    Examples
    --------
    >>> import numpy as np
    >>> t = np.arange(0.0, 60.0, 0.01)
    >>> ds = spectrum(t, 0.1 * np.sin(2.7 * t))
    >>> round(float(ds.peak_omega[0]), 3), round(float(ds.peak_amplitude[0]), 3)
    (2.7, 0.1)
    """
    t, x, dt = uniform_record(t, x)
    if isinstance(n_peaks, bool) or not isinstance(n_peaks, (int, np.integer)) or n_peaks < 1:
        raise ValueError(f"n_peaks must be a positive integer, got {n_peaks!r}")
    n = x.size
    amp = 2.0 * np.abs(np.fft.rfft(x)) / n
    amp[0] = abs(x.mean())
    if n % 2 == 0:
        amp[-1] /= 2.0  # the Nyquist bin has no mirror image
    freq = np.fft.rfftfreq(n, dt)
    omega = 2.0 * math.pi * freq
    dw = omega[1]

    floor = noise_floor(amp)
    body = amp.copy()
    body[0] = 0.0  # the mean is no peak
    idx, props = find_peaks(body, prominence=0.0)
    prom = props["prominences"]
    order = np.argsort(amp[idx])[::-1]
    idx, prom = idx[order], prom[order]
    if prominence is not None and idx.size:
        if isinstance(prominence, str):
            if prominence != "auto":
                raise ValueError(f"prominence={prominence!r} is not known; use 'auto', a number or None")
            keep = [0]
            for j in range(1, idx.size):
                if prom[j] > 6.0 * floor and all(_clear_of_leakage(amp, idx[j], idx[i]) for i in keep):
                    keep.append(j)
        else:
            limit = float(prominence)
            if not math.isfinite(limit) or limit < 0:
                raise ValueError(f"prominence must be 'auto', a non-negative number or None, got {prominence!r}")
            keep = [j for j in range(idx.size) if j == 0 or prom[j] > limit]
        idx, prom = idx[keep], prom[keep]
    idx, prom = idx[:n_peaks], prom[:n_peaks]
    x0 = x - x.mean()
    p_omega, p_amp = [], []
    for k in idx:
        res = minimize_scalar(
            lambda w: -_dtft_amplitude(t, x0, w),
            bounds=(omega[k] - dw, omega[k] + dw),
            method="bounded",
            options={"xatol": 1e-7 * dw},
        )
        better = -res.fun >= amp[k]
        p_omega.append(res.x if better else omega[k])
        p_amp.append(-res.fun if better else amp[k])
    p_omega = np.asarray(p_omega, dtype=float)
    unit = {"units": units} if units is not None else {}
    return xr.Dataset(
        {
            "amplitude": ("omega", amp, {**attrs("amplitude"), **unit}),
            "peak_omega": ("peak", p_omega, attrs("peak_omega")),
            "peak_freq_hz": ("peak", p_omega / (2.0 * math.pi), attrs("peak_freq_hz")),
            "peak_amplitude": ("peak", np.asarray(p_amp, dtype=float), {**attrs("peak_amplitude"), **unit}),
            "peak_prominence": ("peak", np.asarray(prom, dtype=float),
                                {"long_name": "prominence of the peak in the amplitude spectrum",
                                 "units": units or attrs("peak_amplitude").get("units", "")}),
        },
        coords={
            "omega": ("omega", omega, attrs("omega")),
            "freq_hz": ("omega", freq, attrs("freq_hz")),
            "peak": ("peak", np.arange(p_omega.size), attrs("peak")),
        },
        attrs={"dt": dt, "n_samples": n, "noise_floor": floor},
    )
