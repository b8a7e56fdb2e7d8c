"""Input checks shared by the identification functions; each error is one sentence with the fix."""

from __future__ import annotations

import math

import numpy as np

from .._validation import finite_array


def record(t, x, name: str, *, min_size: int = 20, angle: bool = False, uniform: bool = True):
    """Validated ``(t, x)`` of one record: same length, strictly increasing and (by default) uniform times."""
    t = finite_array("t", t, min_size=min_size)
    x = finite_array(name, x, min_size=min_size)
    if t.shape != x.shape:
        raise ValueError(f"t and {name} must have the same length, got {t.size} and {x.size}; pass matching arrays")
    dt = np.diff(t)
    if (dt <= 0).any():
        i = int(np.flatnonzero(dt <= 0)[0]) + 1
        raise ValueError(f"t must increase strictly, but t[{i}]={t[i]} follows t[{i - 1}]={t[i - 1]}; sort the record")
    med = float(np.median(dt))
    if uniform and np.max(np.abs(dt - med)) > 0.01 * med:
        i = int(np.argmax(np.abs(dt - med) > 0.01 * med))
        raise ValueError(f"t is not uniformly sampled (t[{i + 1}] - t[{i}] = {dt[i]:g} s against a median of {med:g} s); "
                         "resample the record first (shiproll.io.read_record(..., resample=True))")
    if angle and np.max(np.abs(x)) > 2 * math.pi:
        raise ValueError(f"{name} reaches {np.max(np.abs(x)):.4g} rad, which looks like degrees; pass np.radians({name})")
    return t, x
