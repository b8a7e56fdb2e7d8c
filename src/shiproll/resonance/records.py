"""HERM quantities from an external record: CFD output or a tank measurement.

:func:`herm_record` takes sampled arrays, :func:`read_herm_csv` reads them from a CSV file first. Both report
over the last ``cycles`` forcing cycles and return an :class:`xarray.Dataset` of scalars with ``omega`` as a
scalar coordinate, so that records at several frequencies concatenate with ``xr.concat(..., dim="omega")``.
"""

from __future__ import annotations

import csv
import math
import os

import numpy as np
import xarray as xr
from scipy.optimize import minimize_scalar

from .._metadata import attrs
from .._validation import positive_float, warn_if_degrees
from .harmonic import (
    _cycle_window,
    _record,
    fundamental,
    equivalent_damping,
    inertia_at_peaks,
    peak_lag,
    phase_difference,
    phase_shift,
    work_per_cycle,
)

__all__ = ["dominant_omega", "herm_record", "read_herm_csv"]


def dominant_omega(t, x) -> float:
    """Angular frequency [rad/s] of the largest spectral peak of ``x`` (FFT, then refined).

    The record is resampled on a uniform grid when needed, the mean is removed, the highest FFT bin above zero
    is found and its frequency refined, within one bin on each side, to the one whose least-squares fit
    ``c0 + a cos(omega t) + b sin(omega t)`` explains most of the signal (exact for a pure sinusoid).

    Parameters
    ----------
    t, x : array_like, shape (n,)
        Sample times [s] and the signal, e.g. the roll moment of a HERM record.

    Examples
    --------
    >>> t = np.linspace(0.0, 50.0, 2001)
    >>> round(dominant_omega(t, np.sin(1.38 * t)), 6)
    1.38
    """
    t, (x,) = _record(t, x=x)
    dt = (t[-1] - t[0]) / (t.size - 1)
    if not np.allclose(np.diff(t), dt, rtol=1e-6, atol=0.0):
        grid = t[0] + dt * np.arange(t.size)
        x, t = np.interp(grid, t, x), grid
    size = float(np.max(np.abs(x)))
    x = x - np.mean(x)
    spectrum = np.abs(np.fft.rfft(x))
    if spectrum[1:].max() <= 1e-12 * size * x.size:
        raise ValueError("the signal is constant, so no forcing frequency can be estimated; pass omega=")
    k = 1 + int(np.argmax(spectrum[1:]))
    bin_w = 2.0 * math.pi / (t.size * dt)

    def neg_power(w: float) -> float:
        basis = np.column_stack([np.ones_like(t), np.cos(w * t), np.sin(w * t)])
        coef, *_ = np.linalg.lstsq(basis, x, rcond=None)
        return -float(np.sum((basis @ coef) ** 2))

    res = minimize_scalar(neg_power, bounds=(max(k - 1, 0.5) * bin_w, (k + 1) * bin_w), method="bounded",
                          options={"xatol": 1e-10 * bin_w})
    return float(res.x)


def _scalar(name: str, value: float, **extra) -> xr.DataArray:
    return xr.DataArray(float(value), attrs={**attrs(name), **extra})


def herm_record(t, moment, roll, omega=None, acceleration=None, restoring=None, cycles=4) -> xr.Dataset:
    """HERM quantities of a record over its last ``cycles`` forcing cycles.

    Parameters
    ----------
    t, moment, roll : array_like, shape (n,)
        Sample times [s] (strictly increasing), roll moment [N m] and roll angle [rad].
    omega : float, optional
        Forcing angular frequency [rad/s]; None estimates it from the moment spectrum.
    acceleration : array_like, shape (n,), optional
        Roll acceleration [rad/s^2]; None differentiates the roll twice with ``np.gradient``.
    restoring : array_like, shape (n,), or callable, optional
        Restoring moment ``C(phi(t))`` [N m], or ``C(phi)``; needed for ``total_inertia`` (NaN without it).
    cycles : int, optional
        Number of last forcing cycles analysed (default 4); the record must span at least that many.

    Returns
    -------
    xarray.Dataset
        Scalars ``roll_amplitude``, ``roll_mean`` [rad], ``moment_amplitude`` [N m], ``phase_shift`` and
        ``phase_difference`` [deg] from fundamental fits, ``phase_shift_peaks`` and ``phase_difference_peaks``
        [deg] from peak lags, ``total_inertia`` [kg m^2], ``work_per_cycle`` [J] and ``equivalent_damping``
        [N m s], with coordinate ``omega`` [rad/s]. A quantity that cannot be formed is NaN and the reason is in
        ``attrs["notes"]``.

    Examples
    --------
    >>> t = np.linspace(0.0, 60.0, 6001)
    >>> ds = herm_record(t, 10.0 * np.sin(1.4 * t), 0.1 * np.sin(1.4 * t - 1.2), omega=1.4)
    >>> print(f"{float(ds.phase_shift):.4f} {float(ds.phase_shift_peaks):.2f}")  # 1.2 rad = 68.7549 deg
    68.7549 68.75
    """
    signals = dict(moment=moment, roll=roll)
    if acceleration is not None:
        signals["acceleration"] = acceleration
    if restoring is not None and not callable(restoring):
        signals["restoring"] = restoring
    t, arrays = _record(t, **signals)
    arrays = dict(zip(signals, arrays))
    phi, mom = arrays["roll"], arrays["moment"]
    warn_if_degrees("roll", float(np.max(np.abs(phi))))
    if isinstance(cycles, bool) or not isinstance(cycles, (int, np.integer)) or cycles < 1:
        raise ValueError(f"cycles must be a whole number >= 1, got {cycles!r}; pass e.g. cycles=4")
    omega_source = "given"
    if omega is None:
        omega, omega_source = dominant_omega(t, mom), "estimated from the moment spectrum"
    omega = positive_float("omega", omega)
    start, n = _cycle_window(t, omega, cycles)

    dphi = np.gradient(phi, t, edge_order=2)
    acc_source = "record"
    if "acceleration" not in arrays:
        arrays["acceleration"] = np.gradient(dphi, t, edge_order=2)
        acc_source = "roll differentiated twice (np.gradient)"
    win = t >= start
    tw = t[win]
    w = {name: x[win] for name, x in arrays.items()}

    notes = []

    def attempt(label, fn, *args):
        try:
            return fn(*args)
        except ValueError as err:
            notes.append(f"{label}: {err}")
            return math.nan

    roll_fit = fundamental(tw, w["roll"], omega)
    moment_fit = fundamental(tw, w["moment"], omega)
    work = work_per_cycle(t, mom, dphi, omega, cycles=n)
    if restoring is None:
        inertia = math.nan
        notes.append("total_inertia: no restoring moment given; pass restoring=")
    else:
        c = restoring if callable(restoring) else w["restoring"]
        inertia = attempt("total_inertia", lambda: inertia_at_peaks(tw, w["moment"], c, w["acceleration"],
                                                                   w["roll"], omega).mean)
    damping = attempt("equivalent_damping", equivalent_damping, work, roll_fit.amplitude, omega)

    data = {
        "roll_amplitude": _scalar("roll_amplitude", roll_fit.amplitude,
                                  long_name="roll amplitude of the fundamental harmonic"),
        "roll_mean": _scalar("roll_mean", roll_fit.mean),
        "moment_amplitude": _scalar("moment_amplitude", moment_fit.amplitude),
        "phase_shift": _scalar("phase_shift", phase_shift(tw, w["moment"], w["roll"], omega)),
        "phase_shift_peaks": _scalar("phase_shift_peaks", attempt("phase_shift_peaks", peak_lag, tw, w["moment"],
                                                                  w["roll"], omega)),
        "phase_difference": _scalar("phase_difference",
                                    phase_difference(tw, w["roll"], w["acceleration"], omega)),
        "phase_difference_peaks": _scalar("phase_difference_peaks", attempt(
            "phase_difference_peaks", peak_lag, tw, w["roll"], w["acceleration"], omega)),
        "total_inertia": _scalar("total_inertia", inertia),
        "work_per_cycle": _scalar("work_per_cycle", work),
        "equivalent_damping": _scalar("equivalent_damping", damping),
    }
    coords = {"omega": xr.DataArray(omega, attrs=attrs("omega"))}
    return xr.Dataset(data, coords=coords, attrs={
        "cycles": n,
        "window_start": float(start),
        "omega_source": omega_source,
        "acceleration_source": acc_source,
        "notes": "; ".join(notes),
    })


def _read_columns(path, delimiter: str) -> tuple[list[str], dict[str, np.ndarray]]:
    """Read a CSV with one header line (lines starting with '#' and blank lines skipped)."""
    with open(path, newline="", encoding="utf-8") as fh:
        rows = [(n, r) for n, r in enumerate(csv.reader(fh, delimiter=delimiter), start=1)
                if r and not r[0].lstrip().startswith("#") and any(c.strip() for c in r)]
    if len(rows) < 2:
        raise ValueError(f"record {os.fspath(path)!r} has no data rows; pass a CSV with a header line and samples")
    header = [c.strip() for c in rows[0][1]]
    values = np.empty((len(rows) - 1, len(header)))
    for k, (line, row) in enumerate(rows[1:]):
        if len(row) != len(header):
            raise ValueError(f"record {os.fspath(path)!r} line {line} has {len(row)} fields but the header has "
                             f"{len(header)}; fix the file or pass delimiter=")
        try:
            values[k] = [float(c) for c in row]
        except ValueError:
            raise ValueError(f"record {os.fspath(path)!r} line {line} has a non-numeric value; "
                             "clean the file (missing values as nan) and read it again") from None
    return header, {name: values[:, i] for i, name in enumerate(header)}


def read_herm_csv(path, time="time", moment="moment", roll="roll", acceleration=None, roll_units="rad", *,
                  omega=None, restoring=None, cycles=4, delimiter=",") -> xr.Dataset:
    """Read a HERM record from a CSV file and analyse it with :func:`herm_record`.

    Parameters
    ----------
    path : str or path-like
        CSV file with one header line of column names; lines starting with ``#`` are skipped.
    time, moment, roll : str, optional
        Column names of the time [s], roll moment [N m] and roll angle (``roll_units``).
    acceleration : str, optional
        Column name of the roll acceleration (``roll_units`` per s^2); None differentiates the roll.
    roll_units : {"rad", "deg"}, optional
        Units of the roll and acceleration columns; degrees are converted to radians.
    omega, restoring, cycles
        As in :func:`herm_record`; ``restoring`` may also name a column of restoring moment [N m].
    delimiter : str, optional
        Field delimiter (default ``","``).

    Returns
    -------
    xarray.Dataset
        As :func:`herm_record`, with ``attrs["source"]`` the path.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> t = np.linspace(0.0, 60.0, 3001)
    >>> path = pathlib.Path(tempfile.mkdtemp()) / "herm.csv"
    >>> rows = np.column_stack([t, 10.0 * np.sin(1.4 * t), 5.0 * np.sin(1.4 * t - 1.2)])
    >>> np.savetxt(path, rows, delimiter=",", header="time,moment,roll_deg", comments="")
    >>> ds = read_herm_csv(path, roll="roll_deg", roll_units="deg")
    >>> print(f"{float(ds.omega):.6f} {np.degrees(float(ds.roll_amplitude)):.6f}")
    1.400000 5.000000
    """
    if roll_units not in ("rad", "deg"):
        raise ValueError(f"roll_units must be 'rad' or 'deg', got {roll_units!r}; pass roll_units='deg' for degrees")
    header, columns = _read_columns(path, delimiter)
    found = ", ".join(header)
    wanted = {"time": time, "moment": moment, "roll": roll, "acceleration": acceleration}
    if isinstance(restoring, str):
        wanted["restoring"] = restoring
    for role, name in wanted.items():
        if name is not None and name not in columns:
            raise ValueError(f"record {os.fspath(path)!r} has no {role} column {name!r}; pass {role}=<column name> "
                             f"(columns found: {found})")
    scale = math.pi / 180.0 if roll_units == "deg" else 1.0
    acc = None if acceleration is None else columns[acceleration] * scale
    rest = columns[restoring] if isinstance(restoring, str) else restoring
    ds = herm_record(columns[time], columns[moment], columns[roll] * scale, omega=omega, acceleration=acc,
                     restoring=rest, cycles=cycles)
    ds.attrs["source"] = os.fspath(path)
    return ds
