"""Checks applied where input enters the package.

Each check raises ``ValueError`` (or ``TypeError``) with one sentence that repeats the input and says the fix.
"""

from __future__ import annotations

import math
import warnings

import numpy as np


def finite_float(name: str, value) -> float:
    """Return ``value`` as a finite float, or raise saying which argument is wrong."""
    try:
        out = float(value)
    except (TypeError, ValueError):
        raise TypeError(f"{name} must be a real number, got {value!r}") from None
    if not math.isfinite(out):
        raise ValueError(f"{name} must be finite, got {out}; pass a finite number")
    return out


def positive_float(name: str, value) -> float:
    """Return ``value`` as a finite float > 0."""
    out = finite_float(name, value)
    if out <= 0.0:
        raise ValueError(f"{name} must be positive, got {out}; pass a value > 0")
    return out


def nonnegative_float(name: str, value) -> float:
    """Return ``value`` as a finite float >= 0."""
    out = finite_float(name, value)
    if out < 0.0:
        raise ValueError(f"{name} must be zero or positive, got {out}; pass a value >= 0")
    return out


def finite_array(name: str, value, ndim: int = 1, min_size: int = 1) -> np.ndarray:
    """Return ``value`` as a float64 array of the given dimension with finite entries only."""
    try:
        arr = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise TypeError(f"{name} must be an array of real numbers, got {type(value).__name__}") from None
    if arr.ndim != ndim:
        raise ValueError(f"{name} must be {ndim}-dimensional, got shape {arr.shape}")
    if arr.size < min_size:
        raise ValueError(f"{name} needs at least {min_size} values, got {arr.size}")
    bad = ~np.isfinite(arr)
    if bad.any():
        idx = int(np.flatnonzero(bad.ravel())[0])
        raise ValueError(
            f"{name} has a non-finite value ({arr.ravel()[idx]}) at index {idx}; remove or fill NaN/inf first"
        )
    return arr


def warn_if_degrees(name: str, angle: float, limit: float = 2.0 * math.pi) -> None:
    """Warn when an angle passed in radians looks like degrees."""
    if abs(angle) > limit:
        warnings.warn(
            f"{name}={angle} rad looks like degrees ({math.degrees(angle):.0f} deg as radians); "
            f"the API takes radians: pass math.radians({angle}) if you meant degrees",
            UserWarning,
            stacklevel=3,
        )
