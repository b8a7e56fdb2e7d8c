"""Checks applied where input enters the package.

Each check raises ``ValueError`` (or ``TypeError``) with one sentence that repeats the input and says the fix.
"""

from __future__ import annotations

import math
import warnings

import numpy as np


class ShiprollWarning(UserWarning):
    """The package's own warnings (a result to read with care, an input that looks like another unit, a store
    repaired): filter them with ``warnings.simplefilter("ignore", shiproll.ShiprollWarning)`` or turn them into
    errors with ``"error"``.

    Examples
    --------
    >>> import warnings
    >>> with warnings.catch_warnings(record=True) as caught:
    ...     warnings.simplefilter("always")
    ...     warn_if_degrees("y0[0]", 30.0)
    >>> caught[0].category.__name__
    'ShiprollWarning'
    """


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


def heel_angles(name: str, value) -> np.ndarray:
    """Heel angles [rad] in ``[0, pi]`` as a 1-D array; a hint where they look like degrees."""
    phi = finite_array(name, np.atleast_1d(value))
    if phi.min() < 0 or phi.max() > math.pi + 1e-12:
        hint = " (it looks like degrees: pass np.radians(...))" if phi.max() > 2 * math.pi else ""
        raise ValueError(f"{name} must lie in [0, pi] rad, got {phi.min():g} .. {phi.max():g}{hint}")
    return phi


def warn_if_degrees(name: str, angle: float, limit: float = 2.0 * math.pi) -> None:
    """Warn when an angle passed in radians looks like degrees."""
    if abs(angle) > limit:
        warnings.warn(
            f"{name}={angle} rad looks like degrees ({math.degrees(angle):.0f} deg as radians); "
            f"the API takes radians: pass math.radians({angle}) if you meant degrees",
            ShiprollWarning,
            stacklevel=3,
        )


MAX_COUNT = 10**12  # counts (periods, steps, cells) beyond this are a practical hang, not a request


def count(name: str, value, minimum: int = 1, maximum: int = MAX_COUNT) -> int:
    """Return ``value`` as an int in ``[minimum, maximum]``; refuse NaN, text, fractions and bools."""
    if isinstance(value, (bool, np.bool_)):
        raise TypeError(f"{name} must be a whole number, got {value!r}")
    try:
        out = float(value)
    except (TypeError, ValueError):
        raise TypeError(f"{name} must be a whole number, got {value!r}") from None
    if not math.isfinite(out) or out != int(out):
        raise ValueError(f"{name} must be a whole number, got {value!r}; pass an integer such as {minimum}")
    out = int(out)
    if out < minimum:
        raise ValueError(f"{name}={out:.6g} must be at least {minimum}" if abs(out) > 1e9 else
                         f"{name}={out} must be at least {minimum}")
    if out > maximum:
        raise ValueError(f"{name}={out:.3g} is beyond {maximum:.0e}; that much work would not finish, pass a smaller value")
    return out


def tolerance(name: str, value, largest: float = 0.1, smallest: float = 1e-100) -> float:
    """A finite tolerance in ``[smallest, largest]``: above 0.1 an integrator's result is no longer a solution,
    below 1e-100 the scaled error of a step overflows."""
    out = finite_float(name, value)
    if not out > 0.0:
        raise ValueError(f"{name}={out} must be positive; typical values are 1e-8 to 1e-6")
    if out < smallest:
        raise ValueError(f"{name}={out:g} is too small to scale a step's error (at least {smallest:g}); typical values "
                         "are 1e-8 to 1e-6")
    if out > largest:
        raise ValueError(f"{name}={out:g} is too loose to give a solution (at most {largest:g}); typical values are 1e-8 to 1e-6")
    return out


def flag(name: str, value) -> bool:
    """``True``/``False`` only (``'no'`` is not False)."""
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, (int, np.integer)) and value in (0, 1):
        return bool(value)
    raise TypeError(f"{name} must be True or False, got {value!r}")


def callback_or_none(name: str, value):
    """A callable or None."""
    if value is not None and not callable(value):
        raise TypeError(f"{name} must be a function (or None), got {type(value).__name__}")
    return value


def phase_angle(name: str, value, limit: float = 1e6) -> float:
    """A phase [rad] below ``limit`` in size (phases such as ``omega t0`` are fine; beyond that the start
    time ``phase / omega`` loses its precision)."""
    out = finite_float(name, value)
    if abs(out) > limit:
        raise ValueError(f"{name}={out:g} rad is so large that the start time phase/omega loses its precision; "
                         "pass the phase modulo 2 pi")
    return out


def work(what: str, steps: float, limit: float, fix: str) -> None:
    """Refuse a computation whose estimated step count exceeds ``limit``, saying how to proceed."""
    if not steps <= limit:
        raise ValueError(f"{what} needs about {steps:.2g} integration steps, more than the budget of {limit:.2g}; {fix}")


LARGEST = 1e30  # coefficients, frequencies and velocities beyond this overflow the integrators' error norms


def bounded(name: str, value, unit: str, limit: float = LARGEST) -> float:
    """A finite float with ``|value| <= limit``; larger values overflow in double precision."""
    out = finite_float(name, value)
    if abs(out) > limit:
        raise ValueError(f"{name}={out:g}{' ' + unit if unit else ''} is beyond {limit:g}, where the equation of motion overflows in "
                         "double precision; check the units")
    return out


def pair(name: str, value, what: str) -> np.ndarray:
    """Two finite numbers (``what`` names them, e.g. 'roll angle [rad], roll velocity [rad/s]')."""
    try:
        ok = not isinstance(value, (str, bytes)) and np.ndim(value) == 1 and np.size(value) == 2
        plain = isinstance(value, (str, bytes)) or np.ndim(value) != 1 or np.size(value) > 6
        shown = value if ok or plain else tuple(np.ravel(value).tolist())
    except (TypeError, ValueError):      # ragged sequences
        ok, shown = False, value
    if not ok:
        raise ValueError(f"{name} must be two numbers ({what}), got {shown!r}")
    return finite_array(name, value)


def max_step_value(value) -> float:
    """``max_step`` [s]: positive, may be inf."""
    try:
        out = float(value)
    except (TypeError, ValueError):
        raise TypeError(f"max_step must be a number of seconds (or inf), got {value!r}") from None
    if not out > 0:
        raise ValueError(f"max_step must be positive (or inf), got {value!r}")
    return out


def fixed_step_value(value, periods) -> float:
    """``fixed_step`` [s] shorter than every period of the motion (``periods``: {name: seconds})."""
    out = positive_float("fixed_step", value)
    name, shortest = min(periods.items(), key=lambda kv: kv[1])
    if out > shortest:
        raise ValueError(f"fixed_step={out:g} s is longer than the {name} ({shortest:.4g} s); a fixed-step result "
                         f"would be meaningless, use a step of at most {shortest / 20:.3g} s")
    return out


def ship_speed(speed, length, g=None) -> float:
    """Forward speed [m/s] of a hull ``length`` [m] long, refused when its Froude number is above 0.5 (beyond any
    displacement ship: a speed in knots, most likely; the message gives it in m/s).

    Examples
    --------
    >>> ship_speed(7.974, 320.0)
    7.974
    """
    from .constants import G, KNOT

    g = G if g is None else g
    u = nonnegative_float("speed", speed)
    fn = u / math.sqrt(g * length)
    if fn > 0.5:
        raise ValueError(
            f"speed={u:g} m/s gives a Froude number of {fn:.2f} for a hull {length:.4g} m long, beyond any displacement "
            f"ship: give the speed in m/s; if it is in knots, pass speed={u * KNOT:.4g} (m/s)"
        )
    return u


_LIMIT_WORDS = {math.pi / 2: "pi/2", math.pi: "pi", 2 * math.pi: "2 pi"}


def angle_within(name: str, value: float, limit: float, *, positive=True, hint="math.radians(...)") -> float:
    """An angle [rad] of magnitude at most ``limit`` (pi/2, pi or 2 pi); beyond it refused as looking like degrees.

    Examples
    --------
    >>> angle_within("failure_angle", 0.5, math.pi)
    0.5
    >>> angle_within("failure_angle", 30.0, math.pi)
    Traceback (most recent call last):
    ...
    ValueError: failure_angle=30 rad is beyond pi and looks like degrees; pass math.radians(...)
    """
    a = positive_float(name, value) if positive else finite_float(name, value)
    if abs(a) > limit + 1e-12:
        words = _LIMIT_WORDS.get(limit, f"{limit:g} rad")
        raise ValueError(f"{name}={a:g} rad is beyond {words} and looks like degrees; pass {hint}")
    return a
