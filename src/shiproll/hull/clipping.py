"""Exact integrals over a closed triangle mesh clipped by planes (the engine of the hydrostatics).

For a closed surface with outward normals the divergence theorem turns volume integrals into sums over
faces. The body below a plane ``n . p <= d`` is bounded by the clipped hull triangles and by a flat cap in
the plane. Taking the apex of every signed tetrahedron on that plane makes the cap's tetrahedra flat, so
the cap never has to be built: volume and first moments come from the clipped triangles alone, exactly
for the polyhedron. The cap's area and second moments follow from the zero sums of a closed surface.

All functions are vectorised over a leading axis of planes (one per heel angle).

For developers
--------------
The one clipping module of the package: the hull's hydrostatics, its cuts and the parametric-roll wave
integrals (:mod:`shiproll.parametric.wave_clip`) clip through it. The compiled kernels live in
``_kernels`` (private to the hull package); :func:`wet_vertices` is the kernel primitive other compiled
code shares, re-exported here.
"""

from __future__ import annotations

import numpy as np

from ._kernels import wet_vertices  # noqa: F401  (the shared compiled primitive)


def _cut(a, b, sa, sb):
    """Point on segment a-b where the signed distance goes through 0 (sa <= 0 < sb or the reverse)."""
    w = sa / (sa - sb)
    return a + w[..., None] * (b - a)


def clip_below(tri: np.ndarray, normal: np.ndarray, d: np.ndarray):
    """Split triangles into the pieces with ``normal . p <= d``.

    Parameters
    ----------
    tri : ndarray, shape (m, 3, 3)
        Triangle vertices [m], counter-clockwise seen from outside.
    normal : ndarray, shape (k, 3)
        Unit normals of k planes (pointing out of the kept side).
    d : ndarray, shape (k,)
        Plane offsets [m].

    Returns
    -------
    (p0, p1, p2, w) : arrays of shape (k, 2m, 3) and (k, 2m)
        Up to two sub-triangles per triangle; ``w`` is 1 for a real piece and 0 for an empty slot.
    """
    k = normal.shape[0]
    s = np.einsum("kj,mvj->kmv", normal, tri) - d[:, None, None]  # (k, m, 3)
    below = s <= 0.0
    nb = below.sum(axis=2)
    # rotate the vertex order so that: one below -> it is first; two below -> the one above is last
    first = np.where(nb == 1, np.argmax(below, axis=2), np.where(nb == 2, (np.argmin(below, axis=2) + 1) % 3, 0))
    idx = (first[..., None] + np.arange(3)) % 3  # (k, m, 3)
    t = np.broadcast_to(tri, (k,) + tri.shape)
    v = np.take_along_axis(t, idx[..., None], axis=2)  # (k, m, 3, 3)
    sv = np.take_along_axis(s, idx, axis=2)
    a, b, c = v[:, :, 0], v[:, :, 1], v[:, :, 2]
    sa, sb, sc = sv[..., 0], sv[..., 1], sv[..., 2]
    one = nb == 1
    two = nb == 2
    full = nb == 3
    with np.errstate(divide="ignore", invalid="ignore"):
        ab = _cut(a, b, sa, sb)
        ac = _cut(a, c, sa, sc)
        bc = _cut(b, c, sb, sc)
    # piece 1: full -> (a, b, c); one below -> (a, ab, ac); two below -> (a, b, bc)
    q0 = a
    q1 = np.where(one[..., None], ab, b)
    q2 = np.where(full[..., None], c, np.where(one[..., None], ac, bc))
    w1 = (nb > 0).astype(float)
    # piece 2 (two below only): (a, bc, ca)
    r0 = a
    r1 = bc
    r2 = ac
    w2 = two.astype(float)
    p0 = np.concatenate([q0, r0], axis=1)
    p1 = np.concatenate([q1, r1], axis=1)
    p2 = np.concatenate([q2, r2], axis=1)
    w = np.concatenate([w1, w2], axis=1)
    p0 = np.where(w[..., None] > 0, p0, 0.0)
    p1 = np.where(w[..., None] > 0, p1, 0.0)
    p2 = np.where(w[..., None] > 0, p2, 0.0)
    return p0, p1, p2, w


def submerged_integrals(tri, normal, d, apex):
    """Volume, centroid and waterplane properties of the part of a closed mesh below planes.

    Parameters
    ----------
    tri : ndarray, shape (m, 3, 3)
    normal : ndarray, shape (k, 3)
        Upward unit normals of the waterplanes in hull axes.
    d : ndarray, shape (k,)
        Offsets: a point ``p`` is submerged when ``normal . p <= d``.
    apex : ndarray, shape (k, 3)
        A point on each plane (``normal . apex == d``).

    Returns
    -------
    dict of arrays of shape (k,) or (k, 3): ``volume`` [m^3], ``centroid`` [m], ``area`` (waterplane area
    [m^2]), ``area_moment`` (first moment of the waterplane area about ``apex`` [m^3], a vector),
    ``area_second`` (second-moment tensor of the waterplane about ``apex`` [m^4], (k, 3, 3)).
    """
    p0, p1, p2, w = clip_below(tri, normal, d)
    e0 = p0 - apex[:, None, :]
    e1 = p1 - apex[:, None, :]
    e2 = p2 - apex[:, None, :]
    cr = np.cross(e1 - e0, e2 - e0)  # twice the vector area of each piece (k, n, 3)
    vol6 = np.einsum("knj,knj->kn", e0, np.cross(e1, e2)) * w
    volume = vol6.sum(axis=1) / 6.0
    # tetra (apex, p0, p1, p2): centroid offset (e0 + e1 + e2) / 4
    mom = np.einsum("kn,knj->kj", vol6, e0 + e1 + e2) / 24.0
    with np.errstate(divide="ignore", invalid="ignore"):
        centroid = apex + mom / volume[:, None]
    # the cap closes the clipped surface: its vector area is minus the sum over the pieces
    vec_area = 0.5 * np.einsum("knj,kn->kj", cr, w)
    area = -np.einsum("kj,kj->k", vec_area, normal)
    # int over a flat triangle of e dS = A (e0+e1+e2)/3 ; of e e^T dS = A/12 (sum ei ei^T + s s^T)
    an = 0.5 * np.einsum("knj,kj->kn", cr, normal) * w  # projected signed area of each piece
    ssum = e0 + e1 + e2
    area_moment = -np.einsum("kn,knj->kj", an, ssum) / 3.0
    second = (np.einsum("kni,knj->knij", e0, e0) + np.einsum("kni,knj->knij", e1, e1)
              + np.einsum("kni,knj->knij", e2, e2) + np.einsum("kni,knj->knij", ssum, ssum))
    area_second = -np.einsum("kn,knij->kij", an, second) / 12.0
    return dict(volume=volume, centroid=centroid, area=area, area_moment=area_moment, area_second=area_second)


def closed_volume(tri):
    """Signed volume [m^3] enclosed by a closed triangle mesh (negative when the normals point inward)."""
    return float(np.einsum("mj,mj->m", tri[:, 0], np.cross(tri[:, 1], tri[:, 2])).sum() / 6.0)


def solve_plane_offset(tri, normal, volume, tol=1e-14, max_iter=100):
    """Offsets ``d`` so that the mesh below ``normal . p <= d`` has the given volume, one per plane.

    Safeguarded Newton (the derivative of the volume is the waterplane area) with bisection inside the
    bracket of the mesh's extent along each normal; compiled (:mod:`._kernels`). Exact to rounding on a
    polyhedron.

    Returns
    -------
    d : ndarray, shape (k,)
    """
    from ._kernels import solve_offsets

    tri = np.ascontiguousarray(tri, dtype=np.float64)
    normal = np.ascontiguousarray(normal, dtype=np.float64)
    proj = np.einsum("kj,mvj->kmv", normal, tri)
    lo = proj.min(axis=(1, 2)).astype(float)
    hi = proj.max(axis=(1, 2)).astype(float)
    total = closed_volume(tri)
    d = lo + (volume / total) * (hi - lo)
    solve_offsets(tri, normal, float(volume), lo, hi, d, tol, max_iter)
    return d


def submerged_sums(tri, normal, d, apex):
    """Compiled version of :func:`submerged_integrals` (same returned dict)."""
    from ._kernels import NOUT, clipped_sums

    tri = np.ascontiguousarray(tri, dtype=np.float64)
    k = normal.shape[0]
    volume = np.empty(k)
    centroid = np.empty((k, 3))
    area = np.empty(k)
    area_moment = np.empty((k, 3))
    area_second = np.empty((k, 3, 3))
    out = np.empty(NOUT)
    for i in range(k):
        n = normal[i]
        clipped_sums(tri, n[0], n[1], n[2], float(d[i]), apex[i, 0], apex[i, 1], apex[i, 2], out)
        volume[i] = out[0] / 6.0
        centroid[i] = apex[i] + out[1:4] / 24.0 / volume[i] if volume[i] != 0 else np.nan
        area[i] = -out[4]
        area_moment[i] = -out[5:8] / 3.0
        area_second[i] = -out[8:17].reshape(3, 3) / 12.0
    return dict(volume=volume, centroid=centroid, area=area, area_moment=area_moment, area_second=area_second)
