"""Call the ensemble kernels: validate the options, allocate the outputs, hand back numpy arrays."""

from __future__ import annotations

import numba
import numpy as np

from . import kernel as kn
from . import recurrence as rc
from ..engine.integrate import make_options
from ..status import RUNNING
from .systems import chunks


def attractor_arrays(attractors):
    """``(offsets, points, tolerances, systems)`` from ``[(points (m, 2), tol, system), ...]``."""
    if not attractors:
        return np.zeros(1, np.int64), np.zeros((0, 2)), np.zeros(0), np.zeros(0, np.int64)
    pts = [np.asarray(a[0], float).reshape(-1, 2) for a in attractors]
    off = np.concatenate([[0], np.cumsum([len(x) for x in pts])]).astype(np.int64)
    return (off, np.ascontiguousarray(np.concatenate(pts)), np.array([a[1] for a in attractors], float),
            np.array([a[2] for a in attractors], np.int64))


def integrate(systems, y0, sys_index=None, *, periods, nrec, qmax=8, reps=2, recurrence=5,
              stop_periodic=True, stop_attractor=True, tolerance=1e-6, chatter_height=1e-9,
              attractors=None, max_events=10_000, method="rk4", rtol=1e-8, atol=1e-10):
    """Integrate trajectories ``y0`` (n, 2) of the packed ``systems``; returns a dict of arrays.

    ``nrec`` samples are kept per trajectory in a ring (sample k at ``k % nrec``); ``attractors`` is
    a list of ``(points, tolerance, system)`` for the recurrence test.
    """
    y0 = np.ascontiguousarray(np.asarray(y0, float).reshape(-1, 2))
    n = y0.shape[0]
    sys_index = np.zeros(n, np.int64) if sys_index is None else np.asarray(sys_index, np.int64)
    periods = int(periods)
    if periods < 1:
        raise ValueError(f"periods={periods} must be at least 1 forcing period")
    nrec = max(int(nrec), qmax + 1)
    iset = np.zeros(rc.NISET, np.int64)
    iset[rc.PERIODS], iset[rc.QMAX], iset[rc.REPS], iset[rc.RECURRENCE] = periods, qmax, reps, recurrence
    iset[rc.STOP_PERIODIC], iset[rc.STOP_ATTRACTOR], iset[rc.MAX_EVENTS] = stop_periodic, stop_attractor, max_events
    fset = np.zeros(rc.NFSET)
    fset[rc.TOLERANCE], fset[rc.CHATTER_HEIGHT] = tolerance, chatter_height
    att = attractor_arrays(attractors)
    out = dict(status=np.full(n, RUNNING, np.int64), samples=np.zeros(n, np.int64),
               stop_time=np.full(n, np.nan), attractor=np.full(n, -1, np.int64),
               period=np.zeros(n, np.int64), convergence_time=np.full(n, np.nan),
               ring=np.full((n, nrec, 2), np.nan), impacts=np.zeros((n, nrec), np.int64),
               stick_time=np.zeros((n, nrec)), chatter=np.zeros((n, nrec), np.int64))
    if n == 0:
        return out
    args = (out["status"], out["samples"], out["stop_time"], out["attractor"], out["period"],
            out["convergence_time"], out["ring"], out["impacts"], out["stick_time"], out["chatter"])
    if method == "rk4":
        order, c_sys, c_lo, c_hi = chunks(sys_index, systems.info, numba.get_num_threads(), systems.P)
        with numba.parallel_chunksize(1):
            kn.run_lockstep(systems.P, systems.info, c_sys, c_lo, c_hi, order, sys_index, y0, iset, fset, *att,
                            *args)
    elif method == "adaptive":
        from .adaptive import run_adaptive

        opt = make_options(rtol=rtol, atol=atol, chatter_height=chatter_height)
        run_adaptive(systems.P, systems.info, sys_index, y0, iset, fset, *att, opt, *args)
    else:
        raise ValueError(f"method must be 'rk4' (lockstep, fixed step) or 'adaptive' (the core simulator), got {method!r}")
    return out


@numba.njit(cache=True, nogil=True)
def _chronological(ring, samples, out):
    n, nrec, m = ring.shape
    for i in range(n):
        first = samples[i] - (nrec - 1)          # sample number that goes to column 0
        for k in range(nrec):
            j = first + k
            for c in range(m):
                out[i, k, c] = np.nan if j < 0 else ring[i, j % nrec, c]


def chronological(ring, samples):
    """Reorder ring buffers so that the last sample of each trajectory comes last (NaN-padded).

    ``ring`` (n, nrec) or (n, nrec, m) holds sample ``j`` at ``j % nrec``; ``samples`` (n,) is the
    number of the last sample. Returns float64 of the shape of ``ring`` (one compiled pass).
    """
    ring = np.asarray(ring)
    n, nrec = ring.shape[:2]
    out = np.empty(ring.shape, float)
    m = ring.shape[2] if ring.ndim == 3 else 1
    if ring.dtype not in (np.float64, np.int64):
        ring = ring.astype(float)
    _chronological(np.ascontiguousarray(ring).reshape(n, nrec, m), np.ascontiguousarray(samples, np.int64),
                   out.reshape(n, nrec, m))
    return out
