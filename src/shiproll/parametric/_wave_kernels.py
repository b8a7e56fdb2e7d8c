"""Compiled integrals of a closed hull mesh below a longitudinal wave surface (see :mod:`.wave_clip`).

Earth-aligned coordinates of a hull point ``p``: ``u = t . p`` (horizontal, along the waves), ``v = h . p``
(horizontal, across), ``w = n . p - d`` (up, from the mean water level). The wave surface is
``w = eta(u) = a cos(k (u - u_c))``. Every volume integral of the submerged body is written as a flux of a
field ``F = (0, 0, f)`` with ``f = 0`` on the wave surface and ``n_w = 0`` on vertical walls, so only the
wetted hull panels contribute and the free-surface cap never has to be built:

* volume: ``f = w - eta(u)``; first moments ``u (w - eta)``, ``v (w - eta)``, ``(w^2 - eta^2) / 2``;
* waterplane (projection of the cap on the horizontal, by the zero flux of a divergence-free field
  ``(0, 0, g(u, v))`` through the closed surface): area ``-int n_w dS``, moments ``-int u n_w``,
  ``-int v n_w``, ``-int v^2 n_w``, ``-int u^2 n_w``.

On each clipped flat piece ``n_w dS`` is constant; the integrands are integrated by the 7-point degree-5
rule of Dunavant (1985). The waterline points on the edges are the exact roots of ``w - eta(u)`` on the
edge (Newton from the linear guess), so only the chords of the waterline between them are approximate.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ..hull.clipping import wet_vertices

NOUT = 9  # volume, u, v, w moments, waterplane area, u and v moments, v^2 and u^2 moments

_A1, _B1, _W1 = 0.059715871789770, 0.470142064105115, 0.132394152788506
_A2, _B2, _W2 = 0.797426985353087, 0.101286507323456, 0.125939180544827
_W0 = 0.225


@njit(cache=True, nogil=True, inline="always")
def _eta(u, amp, k, uc):
    return amp * math.cos(k * (u - uc))


@njit(cache=True, nogil=True)
def _point(f, l0, l1, l2, p0, p1, p2, amp, k, uc):
    u = l0 * p0[0] + l1 * p1[0] + l2 * p2[0]
    v = l0 * p0[1] + l1 * p1[1] + l2 * p2[1]
    w = l0 * p0[2] + l1 * p1[2] + l2 * p2[2]
    e = _eta(u, amp, k, uc)
    dw = w - e
    f[0] += dw
    f[1] += u * dw
    f[2] += v * dw
    f[3] += 0.5 * (w * w - e * e)
    f[4] += 1.0
    f[5] += u
    f[6] += v
    f[7] += v * v
    f[8] += u * u


@njit(cache=True, nogil=True)
def _piece(p0, p1, p2, amp, k, uc, f, out):
    # projected (earth-vertical) vector area of the outward-oriented piece
    an = 0.5 * ((p1[0] - p0[0]) * (p2[1] - p0[1]) - (p1[1] - p0[1]) * (p2[0] - p0[0]))
    if an == 0.0:
        return
    for i in range(NOUT):
        f[i] = 0.0
    _point(f, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0, p0, p1, p2, amp, k, uc)
    for i in range(NOUT):
        out[i] += an * _W0 * f[i]
        f[i] = 0.0
    _point(f, _A1, _B1, _B1, p0, p1, p2, amp, k, uc)
    _point(f, _B1, _A1, _B1, p0, p1, p2, amp, k, uc)
    _point(f, _B1, _B1, _A1, p0, p1, p2, amp, k, uc)
    for i in range(NOUT):
        out[i] += an * _W1 * f[i]
        f[i] = 0.0
    _point(f, _A2, _B2, _B2, p0, p1, p2, amp, k, uc)
    _point(f, _B2, _A2, _B2, p0, p1, p2, amp, k, uc)
    _point(f, _B2, _B2, _A2, p0, p1, p2, amp, k, uc)
    for i in range(NOUT):
        out[i] += an * _W2 * f[i]


@njit(cache=True, nogil=True)
def _root(a, b, sa, sb, amp, k, uc, q):
    """Point ``q`` on segment a-b where ``w - eta(u)`` vanishes (sa <= 0 < sb or the reverse)."""
    lam = sa / (sa - sb)
    du = b[0] - a[0]
    dw = b[2] - a[2]
    for _ in range(4):
        u = a[0] + lam * du
        s = a[2] + lam * dw - _eta(u, amp, k, uc)
        ds = dw + amp * k * math.sin(k * (u - uc)) * du
        if ds == 0.0:
            break
        nxt = lam - s / ds
        if not (nxt >= 0.0 and nxt <= 1.0):
            break
        lam = nxt
    for j in range(3):
        q[j] = a[j] + lam * (b[j] - a[j])


@njit(cache=True, nogil=True)
def wave_sums(tri, n, t, h, d, amp, k, uc, out):
    """Sums of :data:`NOUT` integrals over the hull below the wave surface into ``out`` (see the module)."""
    for i in range(NOUT):
        out[i] = 0.0
    f = np.empty(NOUT)
    e = np.empty((3, 3))
    sv = np.empty(3)
    a = np.empty(3)
    b = np.empty(3)
    c = np.empty(3)
    p = np.empty(3)
    q = np.empty(3)
    for m in range(tri.shape[0]):
        for vtx in range(3):
            x, y, z = tri[m, vtx, 0], tri[m, vtx, 1], tri[m, vtx, 2]
            e[vtx, 0] = t[0] * x + t[1] * y + t[2] * z
            e[vtx, 1] = h[0] * x + h[1] * y + h[2] * z
            e[vtx, 2] = n[0] * x + n[1] * y + n[2] * z - d
            sv[vtx] = e[vtx, 2] - _eta(e[vtx, 0], amp, k, uc)
        nb, first = wet_vertices(sv)
        if nb == 0:
            continue
        i0, i1, i2 = first, (first + 1) % 3, (first + 2) % 3
        for j in range(3):
            a[j] = e[i0, j]
            b[j] = e[i1, j]
            c[j] = e[i2, j]
        if nb == 3:
            _piece(a, b, c, amp, k, uc, f, out)
        elif nb == 1:
            _root(a, b, sv[i0], sv[i1], amp, k, uc, p)
            _root(a, c, sv[i0], sv[i2], amp, k, uc, q)
            _piece(a, p, q, amp, k, uc, f, out)
        else:
            _root(b, c, sv[i1], sv[i2], amp, k, uc, p)
            _root(a, c, sv[i0], sv[i2], amp, k, uc, q)
            _piece(a, b, p, amp, k, uc, f, out)
            _piece(a, p, q, amp, k, uc, f, out)
