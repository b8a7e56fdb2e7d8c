"""Read measured or exported records (CSV with a header line) into :class:`xarray.Dataset`.

Every check says in one sentence which file (and line) is wrong and how to fix it. Values come back in SI
units, angles in radians, on a ``time`` dimension with ``long_name`` and ``units`` on every variable.
"""

from __future__ import annotations

import csv
import gzip
import math
import os
import warnings
from collections.abc import Mapping
from pathlib import Path

import numpy as np
import xarray as xr

from ._validation import ShiprollWarning
from ._metadata import VARIABLES, attrs

__all__ = ["read_record", "UNITS"]

_D = math.pi / 180.0
#: Units understood by :func:`read_record`: name -> (factor to SI, SI unit). Keys are compared without
#: spaces and case-insensitively, so ``"N m"``, ``"Nm"`` and ``"n m"`` are the same unit.
UNITS: dict[str, tuple[float, str]] = {
    "rad": (1.0, "rad"), "deg": (_D, "rad"), "degree": (_D, "rad"), "degrees": (_D, "rad"),
    "rad/s": (1.0, "rad/s"), "deg/s": (_D, "rad/s"),
    "rad/s^2": (1.0, "rad/s^2"), "rad/s2": (1.0, "rad/s^2"), "deg/s^2": (_D, "rad/s^2"), "deg/s2": (_D, "rad/s^2"),
    "s": (1.0, "s"), "ms": (1e-3, "s"), "min": (60.0, "s"),
    "m": (1.0, "m"), "cm": (1e-2, "m"), "mm": (1e-3, "m"),
    "m/s": (1.0, "m/s"), "m/s^2": (1.0, "m/s^2"), "m/s2": (1.0, "m/s^2"),
    "nm": (1.0, "N m"), "knm": (1e3, "N m"), "n": (1.0, "N"), "kn": (1e3, "N"),
    "hz": (1.0, "Hz"), "1": (1.0, "1"), "-": (1.0, "1"),
}
_MISSING = {"", "nan", "na", "n/a", "null", "none"}
_NAN_POLICIES = ("raise", "drop", "interpolate")


def _unit(path: Path, key: str, unit: str) -> tuple[float, str]:
    try:
        return UNITS[str(unit).replace(" ", "").lower()]
    except KeyError:
        known = ", ".join(sorted({"deg", "rad", "deg/s", "rad/s", "s", "ms", "m", "mm", "N m", "kN m", "N"}))
        raise ValueError(
            f"{path}: unit {unit!r} given for {key!r} is not known; use one of {known} (see shiproll.io.UNITS)"
        ) from None


def _read_lines(path: Path, delimiter: str | None) -> tuple[list[str], list[tuple[int, list[str]]]]:
    """Return the header and the data rows ``(line number, fields)``; blank and ``#`` lines are skipped."""
    if not path.exists():
        raise FileNotFoundError(f"{path} does not exist; check the path (relative paths start at {Path.cwd()})")
    if path.is_dir():
        raise IsADirectoryError(f"{path} is a directory; pass the path of a CSV file inside it")
    try:
        if path.suffix.lower() == ".gz":
            with gzip.open(path, "rt", encoding="utf-8-sig") as fh:
                text = fh.read()
        else:
            text = path.read_text(encoding="utf-8-sig")
    except UnicodeDecodeError:
        raise ValueError(f"{path} is not a UTF-8 text file; export the record as a UTF-8 CSV file") from None
    except (OSError, EOFError) as exc:  # gzip.BadGzipFile is an OSError
        raise ValueError(f"{path} ends in .gz but is not a readable gzip file ({exc}); pass the plain CSV "
                         f"or compress it again with gzip") from None
    lines = [(n, s) for n, s in enumerate(text.splitlines(), 1) if s.strip() and not s.lstrip().startswith("#")]
    if not lines:
        raise ValueError(f"{path} is empty; pass a CSV file with a header line and data lines")
    head_no, head = lines[0]
    if delimiter is None:
        delimiter = next((d for d in (",", ";", "\t") if d in head), ",")
    header = [h.strip() for h in next(csv.reader([head], delimiter=delimiter))]
    twice = sorted({h for h in header if header.count(h) > 1})
    if twice:
        raise ValueError(
            f"{path}: the header on line {head_no} names {twice[0]!r} twice; give each column its own name"
        )
    if len(header) < 2:
        raise ValueError(
            f"{path} has only one column ({header[0]!r} on line {head_no}); a record needs a time column and at "
            f"least one data column, separated by {delimiter!r} (pass delimiter= if the file uses another one)"
        )
    rows = []
    for (n, _), fields in zip(lines[1:], csv.reader([s for _, s in lines[1:]], delimiter=delimiter)):
        if len(fields) == len(header) + 1 and not fields[-1].strip():
            fields = fields[:-1]  # trailing delimiter
        if len(fields) != len(header):
            raise ValueError(
                f"{path}: line {n} has {len(fields)} values but the header has {len(header)} columns; "
                f"fix or remove that line"
            )
        rows.append((n, fields))
    if len(rows) < 2:
        raise ValueError(f"{path} has {len(rows)} data line(s) below the header; a record needs at least two")
    return header, rows


def _column(path: Path, header: list[str], rows, name: str) -> np.ndarray:
    j = header.index(name)
    out = np.empty(len(rows))
    for k, (n, fields) in enumerate(rows):
        cell = fields[j].strip()
        if cell.lower() in _MISSING:
            out[k] = np.nan
            continue
        try:
            out[k] = float(cell)
        except ValueError:
            raise ValueError(
                f"{path}: line {n}, column {name!r} holds {cell!r}, which is not a number; correct the cell, "
                f"or leave it empty to mark a missing value"
            ) from None
        if math.isinf(out[k]):
            raise ValueError(f"{path}: line {n}, column {name!r} holds an infinite value; correct or empty the cell")
    return out


def read_record(
    path,
    columns: Mapping[str, str] | None = None,
    units: Mapping[str, str] | None = None,
    time: str = "time",
    nan_policy: str = "raise",
    resample: bool | float | None = None,
    *,
    sampling_rtol: float = 0.01,
    delimiter: str | None = None,
) -> xr.Dataset:
    """Read a CSV record with a header line into a Dataset on a uniform ``time`` dimension.

    Parameters
    ----------
    path : str or path-like
        CSV file, plain or gzip-compressed (``.csv.gz``); the first line that is neither blank nor a ``#``
        comment is the header.
    columns : mapping, optional
        Package variable name -> CSV column name, e.g. ``{"roll_angle": "phi"}``; only these columns are
        read. ``None`` reads every column but the time column, each under its CSV name.
    units : mapping, optional
        CSV column name (or variable name) -> unit of the values in the file, e.g. ``{"phi": "deg"}``.
        Values are converted to SI with angles in rad (:data:`UNITS` lists what is understood). A column
        without an entry is taken as already in SI (``rad`` for angles).
    time : str
        Name of the time column (seconds unless ``units`` says e.g. ``"ms"``).
    nan_policy : {"raise", "drop", "interpolate"}
        What to do with empty or ``nan`` cells: raise, drop those lines, or interpolate linearly in time.
    resample : bool or float, optional
        ``None``: the sampling must be uniform within ``sampling_rtol`` (else an error says to pass
        ``resample=True``); measured times are kept. ``True``: interpolate linearly onto a uniform grid with
        the median interval. A float: onto a grid with that interval [s]. ``False``: keep the times unchecked.
    sampling_rtol : float
        Relative tolerance on each sampling interval against the median one.
    delimiter : str, optional
        Field separator; ``None`` picks ``,``, ``;`` or tab from the header line.

    Returns
    -------
    xarray.Dataset
        Dimension ``time`` [s]; one variable per column with ``units`` and ``long_name``; ``attrs`` hold
        ``source`` (the file), ``sampling_interval`` [s], ``columns`` and ``resampled``.

    Raises
    ------
    FileNotFoundError, ValueError
        With one sentence naming the file, the line where relevant, and the fix.

    Examples
    --------
    A record in degrees, written here and read back in rad:

    >>> from pathlib import Path
    >>> _ = Path("decay.csv").write_text("time,phi\\n0.00,5.0\\n0.01,4.9\\n0.02,4.7\\n0.03,4.4\\n")
    >>> ds = read_record("decay.csv", columns={"roll_angle": "phi"}, units={"phi": "deg"})
    >>> ds.roll_angle.attrs["units"], round(float(ds.roll_angle[0]), 6), ds.attrs["sampling_interval"]
    ('rad', 0.087266, 0.01)
    """
    if not isinstance(path, (str, os.PathLike)):
        raise TypeError(f"path must be a file name (str or pathlib.Path), got {type(path).__name__}")
    path = Path(path)
    if nan_policy not in _NAN_POLICIES:
        raise ValueError(f"nan_policy must be one of {_NAN_POLICIES}, got {nan_policy!r}")
    header, rows = _read_lines(path, delimiter)
    units = dict(units or {})
    columns = _requested_columns(path, header, columns, units, time)
    lines = np.array([n for n, _ in rows])
    t = _time_column(path, header, rows, time, units)
    data = {var: _column(path, header, rows, col) for var, col in columns.items()}
    t, lines, data = _missing_values(path, t, lines, data, columns, time, nan_policy)
    t, data, step, resampled = _sampling(path, t, lines, data, resample, sampling_rtol)
    ds = xr.Dataset(coords={"time": ("time", t, attrs("time"))})
    for var, col in columns.items():
        ds[var] = _variable(path, var, col, data[var], units)
    ds.attrs.update(
        source=str(path),
        sampling_interval=step,
        columns=", ".join(f"{v}={c}" for v, c in columns.items()),
        nan_policy=nan_policy,
        resampled=int(resampled),
    )
    return ds


def _requested_columns(path: Path, header: list[str], columns, units: dict, time: str) -> dict[str, str]:
    """The ``variable -> CSV column`` map to read, checked against the header and against ``units``."""
    if time not in header:
        raise ValueError(f"{path} has no time column {time!r} (columns: {', '.join(header)}); pass time='...'")
    if columns is None:
        columns = {h: h for h in header if h != time}
    columns = dict(columns)
    if not columns:
        raise ValueError(f"{path}: columns is empty; map at least one variable, e.g. {{'roll_angle': 'phi'}}")
    for var, col in columns.items():
        if col not in header:
            raise ValueError(
                f"{path} has no column {col!r} (asked for {var!r}); the columns are {', '.join(header)}"
            )
    known = {time, "time", *columns, *columns.values()}
    stray = [k for k in units if k not in known]
    if stray:
        raise ValueError(
            f"{path}: units names {stray[0]!r}, which is neither a column read nor a variable (read: {time}, "
            f"{', '.join(columns.values())}); correct the name or remove it from units"
        )
    if "time" in columns:
        raise ValueError(
            f"{path}: 'time' is the dimension of the record, not a variable; name the time column with time="
        )
    return columns


def _time_column(path: Path, header: list[str], rows, time: str, units: dict) -> np.ndarray:
    """The time column in s."""
    time_unit = units.get(time, units.get("time", "s"))
    tf, tunit = _unit(path, time, time_unit)
    if tunit != "s":
        raise ValueError(f"{path}: unit {time_unit!r} for the time column {time!r} is not a time; use 's' or 'ms'")
    return _column(path, header, rows, time) * tf


def _missing_values(path: Path, t, lines, data: dict, columns: dict, time: str, nan_policy: str):
    """Apply ``nan_policy`` and check that time increases; return ``(t, lines, data)``."""
    bad_t = np.isnan(t)
    if bad_t.any() and nan_policy != "drop":
        raise ValueError(
            f"{path}: the time column {time!r} is empty or nan at line {lines[bad_t][0]}; fill it, or pass "
            f"nan_policy='drop' to drop such lines"
        )
    bad = bad_t.copy()
    for var, col in columns.items():
        nan = np.isnan(data[var])
        if nan.all():
            raise ValueError(f"{path}: column {col!r} holds no numbers; check the column name and the file")
        if nan.any() and nan_policy == "raise":
            raise ValueError(
                f"{path}: column {col!r} has a missing value (nan) at line {lines[nan][0]}; fill it, or pass "
                f"nan_policy='drop' or nan_policy='interpolate'"
            )
        if nan_policy == "drop":
            bad |= nan
    keep = ~bad
    t, lines = t[keep], lines[keep]
    data = {var: v[keep] for var, v in data.items()}
    if t.size < 2:
        raise ValueError(f"{path} keeps {t.size} line(s) after dropping missing values; a record needs two")
    dt = np.diff(t)
    if (dt <= 0).any():
        i = int(np.flatnonzero(dt <= 0)[0]) + 1
        raise ValueError(
            f"{path}: time does not increase at line {lines[i]} ({t[i]:g} s after {t[i - 1]:g} s on line "
            f"{lines[i - 1]}); sort the lines by time and remove duplicated times"
        )
    if nan_policy == "interpolate":
        for var, v in data.items():
            nan = np.isnan(v)
            if nan.any():
                data[var] = np.where(nan, np.interp(t, t[~nan], v[~nan]), v)
    return t, lines, data


def _sampling(path: Path, t, lines, data: dict, resample, sampling_rtol):
    """Check the sampling or resample (see :func:`read_record`); return ``(t, data, step, resampled)``."""
    if not (isinstance(sampling_rtol, (int, float)) and math.isfinite(sampling_rtol) and sampling_rtol > 0):
        raise ValueError(f"sampling_rtol must be a positive fraction of the median interval, got {sampling_rtol!r}; "
                         "pass e.g. sampling_rtol=0.01")
    dt = np.diff(t)
    step = float(np.median(dt))
    resampled = resample is not None and resample is not False
    if resample is None:
        dev = np.abs(dt - step) / step
        if dev.max() > sampling_rtol:
            i = int(np.argmax(dev > sampling_rtol)) + 1
            raise ValueError(
                f"{path}: the sampling is not uniform: the interval ending at line {lines[i]} is {dt[i - 1]:g} s "
                f"against a median of {step:g} s (more than sampling_rtol={sampling_rtol:g} apart); pass "
                f"resample=True to interpolate onto a uniform time grid"
            )
    elif resampled:
        if resample is not True:
            step = float(resample)
            if not (math.isfinite(step) and step > 0):
                raise ValueError(f"resample must be True, False, None or a positive interval in s, got {resample!r}")
            if (t[-1] - t[0]) / step < 2.0:
                raise ValueError(f"resample={step:g} s leaves fewer than 3 samples of the {t[-1] - t[0]:g} s record; "
                                 "pass an interval in s well below the record's length (or True for its median)")
        n = int(math.floor((t[-1] - t[0]) / step * (1 + 1e-12))) + 1
        grid = t[0] + step * np.arange(n)
        data = {var: np.interp(grid, t, v) for var, v in data.items()}
        t = grid
    return t, data, step, resampled


def _variable(path: Path, var: str, col: str, values: np.ndarray, units: dict):
    """``(dims, SI values, attrs)`` of one variable read from column ``col``; warns when rad looks like deg."""
    given = units.get(var, units.get(col))
    factor, si = _unit(path, col, given) if given is not None else (1.0, None)
    if var in VARIABLES:
        meta = attrs(var)
        if si is not None and si != meta["units"]:
            raise ValueError(
                f"{path}: unit {given!r} given for column {col!r} converts to {si!r}, but {var} is in "
                f"{meta['units']!r}; give a unit of that kind"
            )
        if given is None and meta["units"] == "rad" and np.nanmax(np.abs(values)) > 2 * math.pi:
            warnings.warn(
                f"{path}: column {col!r} read as {var} reaches {np.nanmax(np.abs(values)):.3g} rad, which "
                f"looks like degrees; pass units={{{col!r}: 'deg'}} if it is in degrees",
                ShiprollWarning,
                stacklevel=3,  # the caller of read_record
            )
    else:
        meta = {"long_name": f"column {col!r} of {path.name}", "units": si or "unknown"}
    return ("time", values * factor, {**meta, "column": col})
