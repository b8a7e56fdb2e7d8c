"""Input checks shared by the identification functions; each error is one sentence with the fix."""

from __future__ import annotations

import math

import numpy as np

from ..analysis.spectral import uniform_record


def record(t, x, name: str, *, min_size: int = 20, angle: bool = False, uniform: bool = True):
    """Validated ``(t, x)`` of one record: same length, strictly increasing and (by default) uniform times."""
    t, x, _ = uniform_record(t, x, name=name, min_size=min_size, uniform=uniform)
    if angle and np.max(np.abs(x)) > 2 * math.pi:
        raise ValueError(f"{name} reaches {np.max(np.abs(x)):.4g} rad, which looks like degrees; pass np.radians({name})")
    return t, x
