"""Vectorised evaluation of the compiled physics, so Python-side values come from the same code."""

from __future__ import annotations

import numpy as np
from numba import njit

from .physics import B3, C1, MF, QA, excitation, free_force, mean_restitution, modulation, restitution, restoring

_JIT = dict(cache=True, nogil=True)


@njit(**_JIT)
def _restoring_loop(x, sys):
    out = np.empty_like(x)
    for i in range(x.size):
        out[i] = restoring(x[i], sys)
    return out


@njit(**_JIT)
def excitation_loop(t, sys):
    out = np.empty_like(t)
    for i in range(t.size):
        out[i] = excitation(t[i], sys)
    return out


@njit(**_JIT)
def _modulation_loop(t, phi, sys):
    out = np.empty_like(t)
    for i in range(t.size):
        out[i] = modulation(t[i], phi[i], sys)
    return out


@njit(**_JIT)
def _restitution_loop(v, sys, random, start):
    out = np.empty_like(v)
    for i in range(v.size):
        out[i] = restitution(v[i], start + i, sys) if random else mean_restitution(v[i], sys)
    return out


@njit(**_JIT)
def _acceleration_loop(t, phi, v, sys):
    """Acceleration with Filippov's choice at ``v = 0``: zero inside the stick band."""
    out = np.empty_like(t)
    for i in range(t.size):
        f = free_force(t[i], phi[i], sys)
        if v[i] != 0.0:
            s = 1.0 if v[i] > 0 else -1.0
            out[i] = f - (sys[C1] * v[i] + sys[QA] * s * v[i] * v[i] + sys[B3] * v[i] ** 3 + sys[MF] * s)
        elif abs(f) <= sys[MF]:
            out[i] = 0.0
        else:
            out[i] = f - sys[MF] * (1.0 if f > 0 else -1.0)
    return out


def _flat(x):
    return np.ascontiguousarray(np.atleast_1d(x).ravel(), dtype=np.float64)


def _sys(model=None, excitation=None, law=None, random=False):
    """A parameter vector with only the parts asked for filled in."""
    from .pack import pack_system

    return pack_system(model, excitation, law, random=random)


def _shape_like(out, x):
    return out.reshape(np.shape(x)) if np.ndim(x) else float(out[0])


def restoring_array(phi, model):
    return _shape_like(_restoring_loop(_flat(phi), _sys(model=model)), phi)


def excitation_array(t, excitation, model=None):
    return _shape_like(excitation_loop(_flat(t), _sys(model=model, excitation=excitation)), t)


def modulation_array(t, phi, excitation):
    """The restoring modulation ``M(t, phi)`` of an excitation, broadcast over ``t`` and ``phi``."""
    t, phi = np.broadcast_arrays(np.asarray(t, dtype=float), np.asarray(phi, dtype=float))
    out = _modulation_loop(_flat(t), _flat(phi), _sys(excitation=excitation))
    return _shape_like(out, t)


def restitution_array(speed, law, random=False, start=0):
    sys = _sys(law=law, random=random)
    return _shape_like(_restitution_loop(_flat(speed), sys, random, int(start)), speed)


def acceleration_array(t, phi, v, sys):
    return _acceleration_loop(_flat(t), _flat(phi), _flat(v), sys)
