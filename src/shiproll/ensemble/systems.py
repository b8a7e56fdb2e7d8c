"""Pack one or several systems (model, excitation, barrier) for the ensemble kernels.

Each system becomes one row of a 2-D parameter array (the engine's vector of
:func:`shiproll.engine.pack.pack_system`, zero padded) and one row of a small table with its start
time, step, steps per period, capsize angles, velocity scale and whether its excitation is periodic.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .._validation import count, finite_float, phase_angle
from ..engine.pack import modulation_arrays, pack_system
from ..simulate import check_system
from . import kernel as kn


def _active_harmonics(model, excitation):
    """Harmonic rows that move, and whether there are tables; a restoring modulation adds a row
    ``(nan, omega, 0)`` (its terms repeat with its fundamental ``omega``)."""
    if excitation is None:
        return np.zeros((0, 3)), False
    h = np.asarray(excitation.harmonics(model), float).reshape(-1, 3)
    h = h[(h[:, 1] > 0) & (h[:, 0] != 0)]
    mod = modulation_arrays(excitation, model)
    if mod is not None:
        h = np.vstack([h, [[math.nan, mod[0], 0.0]]])
    return h, bool(excitation.tables(model))


def forcing_omega(model, excitation) -> float:
    """Frequency of the largest harmonic term [rad/s]; ``model.omega_n`` for an unforced system.

    With a restoring modulation (parametric excitation) it is the modulation's fundamental frequency.
    """
    h, _ = _active_harmonics(model, excitation)
    if len(h) == 0:
        return model.omega_n
    if np.isnan(h[-1, 0]):
        return float(h[-1, 1])
    return float(h[np.argmax(np.abs(h[:, 0])), 1])


def forcing_period(model, excitation, max_multiple: int = 64):
    """``(T, periodic)``: the common period of the harmonic terms [s] and whether ``xi`` repeats.

    The period is the smallest multiple ``m <= max_multiple`` of the main term's period over which
    every term repeats; without one (incommensurate terms, or tables) it is the main term's period and
    ``periodic`` is False. An unforced (or constant) excitation is periodic with the natural period.
    """
    h, tables = _active_harmonics(model, excitation)
    w = forcing_omega(model, excitation)
    if len(h) == 0:
        return 2.0 * math.pi / w, not tables
    for m in range(1, max_multiple + 1):
        cycles = h[:, 1] * m / w
        if np.all(np.abs(cycles - np.round(cycles)) <= 1e-9 * np.maximum(1.0, cycles)):
            return 2.0 * math.pi * m / w, not tables
    return 2.0 * math.pi / w, False


def _auto_steps(model, excitation, T):
    """128 steps per period of the fastest harmonic term (or of the natural frequency)."""
    h, _ = _active_harmonics(model, excitation)
    w = max([model.omega_n, *h[:, 1]])
    return int(128 * math.ceil(T * w / (2.0 * math.pi) - 1e-9))


MAX_AUTO_STEPS = 128 * 4096  # automatic steps per period beyond this are a practical hang


@dataclass
class Systems:
    """Packed systems: ``P`` (n_sys, len_p), ``info`` (n_sys, NSYSCOL) and the objects they came from."""

    P: np.ndarray
    info: np.ndarray
    items: list

    @property
    def n(self) -> int:
        return self.P.shape[0]

    @property
    def t0(self) -> np.ndarray:
        """Start time of each system's sections [s]."""
        return self.info[:, kn.T0]

    @property
    def period(self) -> np.ndarray:
        """Sampling (forcing) period of each system [s]."""
        return self.info[:, kn.DT] * self.info[:, kn.NSUB]

    @property
    def steps(self) -> np.ndarray:
        """RK4 steps per period of each system."""
        return self.info[:, kn.NSUB].astype(int)

    @property
    def vscale(self) -> np.ndarray:
        """Velocity scale of section distances [rad/s] of each system."""
        return self.info[:, kn.VSCALE]


def pack_systems(items, *, steps_per_period=None, period=None, phase=0.0, capsize_angle=None) -> Systems:
    """Pack ``[(model, excitation, barrier), ...]`` with a common sampling rule.

    ``period`` [s] overrides the forcing period of every system (its excitation then counts as
    periodic only if it repeats over that period); ``phase`` [rad] is the forcing phase of the
    stroboscopic section, ``t0 = phase / omega``.
    """
    from ..simulate import capsize_limits

    if steps_per_period is not None:
        if count("steps_per_period", steps_per_period, minimum=1) < 4:
            raise ValueError(f"steps_per_period={steps_per_period} is too small; use at least 4, or None for "
                             "128 steps per period of the fastest term")
    phase = phase_angle("phase", phase)
    rows, info = [], []
    for model, excitation, barrier in items:
        check_system(model, excitation, barrier)
        p = pack_system(model, excitation, barrier)
        T, periodic = forcing_period(model, excitation)
        w = forcing_omega(model, excitation)
        if period is not None:
            Tu = finite_float("period", period)
            if Tu <= 0:
                raise ValueError(f"period must be positive, got {Tu}; pass the sampling period in s")
            periodic = periodic and abs(Tu / T - round(Tu / T)) < 1e-9 * max(1.0, Tu / T)
            T = Tu
        hi, lo = capsize_limits(model, capsize_angle)
        steps = int(steps_per_period) if steps_per_period is not None else _auto_steps(model, excitation, T)
        if steps_per_period is None and steps > MAX_AUTO_STEPS:
            raise ValueError(f"one forcing period ({T:.4g} s) spans {steps // 128} periods of the fastest motion "
                             f"(omega_n={model.omega_n:.4g} rad/s), so it would take {steps:.3g} RK4 steps; use a "
                             "forcing frequency near the roll frequencies, or pass steps_per_period= if you mean it")
        row = np.zeros(kn.NSYSCOL)
        row[kn.T0] = phase / w if excitation is not None else 0.0
        row[kn.DT] = T / steps
        row[kn.NSUB] = steps
        row[kn.CAPHI], row[kn.CAPLO] = hi, lo
        row[kn.VSCALE] = w
        row[kn.PERIODIC_SYS] = 1.0 if periodic else 0.0
        rows.append(p)
        info.append(row)
    width = max(r.size for r in rows)
    P = np.zeros((len(rows), width))
    for k, r in enumerate(rows):
        P[k, :r.size] = r
    return Systems(np.ascontiguousarray(P), np.ascontiguousarray(np.array(info)), list(items))


def lane_key(p):
    """What a lane of the lockstep kernel shares with the other lanes of its block, as bytes: the model, the
    restoring law and the barrier of a packed system ``p`` (not its excitation); None for a system with a
    restoring modulation (its coefficients are formed once per block)."""
    from ..engine import physics as ph

    if p[ph.NMOD] != 0.0:
        return None
    head = [ph.C1, ph.QA, ph.B3, ph.MF, ph.RKIND, ph.RSCALE, ph.YL, ph.SL, ph.YR, ph.SR, ph.HASBAR, ph.PHIB,
            ph.LAW, ph.LP0, ph.LP1, ph.SCATTER, ph.SEED, ph.NPOLY, ph.NSEG, ph.NBTAB]
    parts = [p[head]]
    if p[ph.RKIND] == 0.0:
        o = int(p[ph.OPOLY])
        parts.append(p[o:o + int(p[ph.NPOLY])])
    else:
        n = int(p[ph.NSEG])
        parts += [p[int(p[ph.OX]):int(p[ph.OX]) + n + 1], p[int(p[ph.OC]):int(p[ph.OC]) + 4 * n]]
    o = int(p[ph.OBTAB])
    parts.append(p[o:o + 2 * int(p[ph.NBTAB])])
    return np.concatenate(parts).tobytes()


def chunks(sys_index, info, threads, P=None):
    """Group trajectories by system into chunks for the kernel: ``(order, chunk_sys, lo, hi)``.

    A periodic system's trajectories go in chunks of whole blocks (about four per thread). A system whose
    excitation does not repeat runs one block of ``LANES`` trajectories per chunk; with ``P`` given,
    consecutive such systems that differ in their excitation only (the same :func:`lane_key` and the
    same row of ``info`` but the velocity scale: start, step, capsize angles) share a block, each lane with its own excitation
    (a block of sea realisations, one trajectory each, fills its lanes instead of one lane of a block), at most
    ``LANES`` of them and no more than spreads them over ``threads``.
    """
    order = np.argsort(sys_index, kind="stable").astype(np.int64)
    sorted_sys = sys_index[order]
    c_sys, c_lo, c_hi = [], [], []
    bounds = np.flatnonzero(np.diff(sorted_sys)) + 1
    starts = np.concatenate([[0], bounds])
    ends = np.concatenate([bounds, [len(order)]])
    L = kn.LANES
    # a block of realisations holds at most as many as spread them over the threads
    aperiodic = int(np.count_nonzero(info[sorted_sys, kn.PERIODIC_SYS] == 0))
    fill = int(min(L, max(1, math.ceil(aperiodic / max(int(threads), 1)))))
    open_key = None  # the block of realisations being filled: (key, chunk number)
    for a, b in zip(starts, ends):
        sid = int(sorted_sys[a])
        n = b - a
        if info[sid, kn.PERIODIC_SYS] != 0:
            open_key = None
            size = int(np.clip(math.ceil(n / (4 * threads) / L) * L, L, 16 * L))
            for lo in range(a, b, size):
                c_sys.append(sid)
                c_lo.append(lo)
                c_hi.append(min(lo + size, b))
            continue
        key = None if P is None else lane_key(P[sid])
        shared = np.delete(info[sid], kn.VSCALE)  # each lane measures its recurrences with its own scale
        key = None if key is None else (key, shared.tobytes())
        lo = a
        if key is not None and open_key is not None and open_key[0] == key and c_hi[-1] - c_lo[-1] < fill:
            take = min(fill - (c_hi[-1] - c_lo[-1]), b - a)
            c_hi[-1] += take
            lo = a + take
        for start in range(lo, b, L):
            c_sys.append(sid)
            c_lo.append(start)
            c_hi.append(min(start + L, b))
        open_key = (key, len(c_sys) - 1) if key is not None else None
    return order, np.array(c_sys, np.int64), np.array(c_lo, np.int64), np.array(c_hi, np.int64)
