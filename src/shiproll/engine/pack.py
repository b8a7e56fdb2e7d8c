"""Turn model, excitation and barrier objects into the parameter vector the compiled engine reads.

The layout is documented in :mod:`shiproll.engine.physics`; this is the only place that writes it.
The engine does not import the description classes: it reads what they offer (``model.polynomial()``,
``excitation.harmonics(model)``, ``excitation.modulation(model)``, ``law.packed()``, ``barrier.angle``),
so dependencies run one way.
"""

from __future__ import annotations

import math

import numpy as np

from . import physics as ph


def _restoring_parts(model):
    """Header entries and data blocks of the restoring law."""
    head = {}
    poly = model.polynomial()
    if poly is None:
        x, c, meta = model.restoring.packed()
        head.update({ph.RKIND: 1.0, ph.RSCALE: meta[1], ph.YL: meta[2], ph.SL: meta[3], ph.YR: meta[4],
                     ph.SR: meta[5], ph.NSEG: c.shape[1]})
        return head, [(ph.OX, np.asarray(x, float)), (ph.OC, np.asarray(c, float).ravel())], []
    head[ph.NPOLY] = poly.size
    return head, [(ph.OPOLY, poly)], []


def modulation_arrays(excitation, model):
    """``(omega [rad/s], cos (K, n), sin (K, n))`` of an excitation's restoring modulation, or None.

    Row ``k - 1`` holds the coefficients by power of ``phi`` of ``cos(k omega t)`` and ``sin(k omega t)``.
    """
    get = getattr(excitation, "modulation", None)
    mod = get(model) if get is not None else None
    if mod is None:
        return None
    w, pc, qs = mod
    pc = np.asarray(pc, dtype=np.float64)
    qs = np.asarray(qs, dtype=np.float64)
    if pc.ndim != 2 or pc.shape != qs.shape or pc.size == 0:
        raise ValueError(f"a restoring modulation needs cos and sin coefficients of one shape (K, n), got "
                         f"{pc.shape} and {qs.shape}")
    return float(w), pc, qs


def _modulation_parts(mod):
    """Header entries and data block of a restoring modulation (see engine.physics: NMOD, OMOD)."""
    if mod is None:
        return {}, []
    w, pc, qs = mod
    n_harm, n_pow = pc.shape
    pairs = np.stack([pc.T, qs.T], axis=-1)  # (power j, harmonic k, cos/sin)
    return {ph.NMOD: n_harm}, [(ph.OMOD, np.concatenate([[w, n_pow], pairs.ravel()]))]


def excitation_arrays(excitation, model):
    """``(harmonics (n, 3), tables [(t, v)], stuck_dt)`` of an excitation.

    ``stuck_dt`` [s] is the sub-step of the release scan at rest: 1/128 of the shortest harmonic
    period, the highest harmonic of a restoring modulation included (inf without harmonics; tables
    are scanned from breakpoint to breakpoint).
    """
    if excitation is None:
        harm, tables = np.zeros((0, 3)), []
    else:
        harm = np.asarray(excitation.harmonics(model), dtype=np.float64).reshape(-1, 3)
        tables = [(np.asarray(t, float), np.asarray(v, float)) for t, v in excitation.tables(model)]
    moving = harm[:, 1] != 0.0
    fastest = harm[moving, 1].max() if np.any(moving) else 0.0
    mod = modulation_arrays(excitation, model)
    if mod is not None:
        fastest = max(fastest, mod[0] * mod[1].shape[0])
    stuck_dt = 2.0 * math.pi / fastest / 128.0 if fastest > 0.0 else math.inf
    return harm, tables, stuck_dt


def force_rate(harm, tables, excitation, model) -> float:
    """A bound of ``|d xi / dt|`` [1/s^3] of the excitation at a fixed angle: ``sum |a w|`` over its harmonic
    rows ``(a, w, phase)``; inf where a table or a restoring modulation is present (no bound is kept for them)."""
    if tables or modulation_arrays(excitation, model) is not None:
        return math.inf
    return float(np.sum(np.abs(harm[:, 0] * harm[:, 1]))) if harm.size else 0.0


def _law_parts(barrier, random):
    """Header and table of a barrier (anything with ``angle`` and ``restitution``) or of a bare law."""
    if barrier is None:
        return {}, []
    is_barrier = hasattr(barrier, "restitution") and hasattr(barrier, "angle")
    law = barrier.restitution if is_barrier else barrier
    kind, p0, p1, v, e = law.packed()
    head = {ph.HASBAR: 1.0 if is_barrier else 0.0,
            ph.PHIB: float(barrier.angle) if is_barrier else 0.0,
            ph.LAW: kind, ph.LP0: p0, ph.LP1: p1,
            ph.SCATTER: float(getattr(law, "scatter", 0.0)) if random else 0.0,
            ph.SEED: float(getattr(law, "seed", 0)), ph.NBTAB: len(v)}
    return head, [(ph.OBTAB, np.concatenate([np.asarray(v, float), np.asarray(e, float)]))]


def assemble(head: dict, blocks: list, tables: list) -> np.ndarray:
    """Lay the header and the data blocks out in one vector."""
    parts = []
    pos = ph.HEADER
    header = np.zeros(ph.HEADER)
    for key, value in head.items():
        header[key] = value
    for key, block in blocks:
        header[key] = pos
        parts.append(np.asarray(block, float).ravel())
        pos += parts[-1].size
    header[ph.NTAB] = len(tables)
    header[ph.OTAB] = pos
    starts = np.zeros(len(tables))
    parts.append(starts)
    pos += len(tables)
    for j, (t, v) in enumerate(tables):
        starts[j] = pos
        parts.append(np.concatenate([[len(t)], t, v]))
        pos += parts[-1].size
    return np.ascontiguousarray(np.concatenate([header, *parts]))


def pack_system(model=None, excitation=None, barrier=None, random=True):
    """The parameter vector ``p`` of :mod:`shiproll.engine.physics`.

    Any of the three parts may be None (evaluating only a restoring law, an excitation or a law).
    """
    head, blocks = {}, []
    if model is not None:
        head.update({ph.C1: model.linear_damping, ph.QA: model.quadratic_damping,
                     ph.B3: model.cubic_damping, ph.MF: model.coulomb})
        h, b, _ = _restoring_parts(model)
        head.update(h)
        blocks += b
    harm, tables, stuck_dt = excitation_arrays(excitation, model)
    head[ph.NHARM] = harm.shape[0]
    head[ph.STUCKDT] = stuck_dt
    head[ph.FRATE] = force_rate(harm, tables, excitation, model)
    blocks.append((ph.OHARM, harm))
    h, b = _modulation_parts(modulation_arrays(excitation, model))
    head.update(h)
    blocks += b
    h, b = _law_parts(barrier, random)
    head.update(h)
    blocks += b
    return assemble(head, blocks, tables)
