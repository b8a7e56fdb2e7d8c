"""Turn model, excitation and barrier objects into the array tuple the compiled engine reads."""

from __future__ import annotations

import math

import numpy as np

_NO_SPLINE = (np.zeros(2), np.zeros((4, 1)))


def pack_restoring(model):
    """``(poly, x, c, meta)`` arrays of the restoring law."""
    poly = model.polynomial()
    if poly is None:
        x, c, meta = model.restoring.packed()
        return np.zeros(2), x, np.ascontiguousarray(c), meta
    return np.ascontiguousarray(poly, dtype=np.float64), *_NO_SPLINE, np.zeros(6)


def pack_excitation(excitation, model):
    """``(harm, tab_t, tab_v, tab_off)`` arrays and ``(time_varying, stuck_dt)``."""
    if excitation is None:
        harm = np.zeros((0, 3))
        tables = []
    else:
        harm = np.ascontiguousarray(np.asarray(excitation.harmonics(model), dtype=np.float64).reshape(-1, 3))
        tables = excitation.tables(model)
    if tables:
        tab_t = np.ascontiguousarray(np.concatenate([np.asarray(t, float) for t, _ in tables]))
        tab_v = np.ascontiguousarray(np.concatenate([np.asarray(v, float) for _, v in tables]))
        off = np.cumsum([0] + [len(t) for t, _ in tables]).astype(np.int64)
    else:
        tab_t = np.zeros(1)
        tab_v = np.zeros(1)
        off = np.zeros(1, dtype=np.int64)
    moving = harm[:, 1] != 0.0
    time_varying = bool(np.any(moving & (harm[:, 0] != 0.0))) or bool(tables)
    dts = [2.0 * math.pi / harm[moving, 1].max() / 128.0] if np.any(moving) else []
    for t, _ in tables:
        dts.append(float(np.min(np.diff(t))))
    stuck_dt = min(dts) if dts else math.inf
    return (harm, tab_t, tab_v, off), time_varying, stuck_dt


def pack_barrier(barrier, random=True):
    """``(bar, speeds, values)`` arrays of the barrier; a zero row when there is none."""
    if barrier is None:
        return np.zeros(7), *(np.zeros(1), np.ones(1))
    from ..barrier import Barrier

    law = barrier.restitution if isinstance(barrier, Barrier) else barrier
    kind, p0, p1, v, e = law.packed()
    scatter = float(getattr(law, "scatter", 0.0)) if random else 0.0
    seed = float(getattr(law, "seed", 0))
    angle = float(getattr(barrier, "angle", 0.0))
    bar = np.array([1.0, angle, kind, p0, p1, scatter, seed])
    return bar, np.ascontiguousarray(v, dtype=np.float64), np.ascontiguousarray(e, dtype=np.float64)


def pack_system(model, excitation=None, barrier=None):
    """The ``sys`` tuple of :mod:`shiproll.engine.physics` and ``(time_varying, stuck_dt)``."""
    dyn = np.array([model.linear_damping, model.quadratic_damping, model.cubic_damping, model.coulomb])
    poly, rx, rc, meta = pack_restoring(model)
    (harm, tab_t, tab_v, off), time_varying, stuck_dt = pack_excitation(excitation, model)
    bar, bv, be = pack_barrier(barrier)
    sys = (dyn, poly, rx, rc, meta, harm, tab_t, tab_v, off, bar, bv, be)
    return sys, time_varying, stuck_dt
