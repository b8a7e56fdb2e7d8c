"""Closed meshes of simple hulls: a box barge and a horizontal circular cylinder (keel at z = 0)."""

from __future__ import annotations

import numpy as np


def _grid(origin, u, v, nu, nv):
    """Quads of a flat rectangle ``origin + s u + t v``, counter-clockwise seen along ``u x v``."""
    s = np.linspace(0.0, 1.0, nu + 1)
    t = np.linspace(0.0, 1.0, nv + 1)
    pts = origin + s[:, None, None] * u + t[None, :, None] * v
    idx = np.arange((nu + 1) * (nv + 1)).reshape(nu + 1, nv + 1)
    quads = np.stack([idx[:-1, :-1], idx[1:, :-1], idx[1:, 1:], idx[:-1, 1:]], axis=-1).reshape(-1, 4)
    return pts.reshape(-1, 3), quads


def box_mesh(length, beam, depth, n=(10, 8, 6)):
    """Vertices and quads of a box ``[-L/2, L/2] x [-B/2, B/2] x [0, D]``, outward normals.

    ``n = (nx, ny, nz)`` panels along each edge; shared vertices are welded by the caller.
    """
    nx, ny, nz = (int(k) for k in n)
    L, B, D = float(length), float(beam), float(depth)
    o = np.array([-L / 2, -B / 2, 0.0])
    ex, ey, ez = np.array([L, 0, 0.0]), np.array([0, B, 0.0]), np.array([0, 0, D])
    faces = [
        (o, ey, ex, ny, nx),            # bottom, normal -z
        (o + ez, ex, ey, nx, ny),       # deck, normal +z
        (o, ex, ez, nx, nz),            # starboard side y = -B/2, normal -y
        (o + ey, ez, ex, nz, nx),       # port side, normal +y
        (o, ez, ey, nz, ny),            # aft end, normal -x
        (o + ex, ey, ez, ny, nz),       # fore end, normal +x
    ]
    verts, tris, off = [], [], 0
    for origin, u, v, nu, nv in faces:
        p, q = _grid(origin, u, v, nu, nv)
        verts.append(p)
        tris.append(q + off)
        off += len(p)
    return np.concatenate(verts), np.concatenate(tris)


def cylinder_mesh(length, radius, n_theta=64, n_length=10):
    """A circular cylinder of radius ``R`` along x, axis at ``z = R``, flat ends, outward normals.

    The circle is a regular polygon with ``n_theta`` sides whose vertices lie on the circle.
    """
    L, R = float(length), float(radius)
    th = np.linspace(0.0, 2 * np.pi, n_theta, endpoint=False)
    x = np.linspace(-L / 2, L / 2, n_length + 1)
    ring = np.stack([R * np.cos(th), R + R * np.sin(th)], axis=1)  # (y, z), counter-clockwise seen from +x
    verts = np.concatenate([np.column_stack([np.full(n_theta, xi), ring]) for xi in x])
    idx = np.arange(len(verts)).reshape(n_length + 1, n_theta)
    tris = []
    for i in range(n_length):
        a, b = idx[i], idx[i + 1]
        a1, b1 = np.roll(a, -1), np.roll(b, -1)
        tris.append(np.stack([a, a1, b1, b], axis=1))
    c0, c1 = len(verts), len(verts) + 1
    verts = np.vstack([verts, [x[0], 0.0, R], [x[-1], 0.0, R]])
    a, b = idx[0], idx[-1]
    tris.append(np.stack([np.full(n_theta, c0), np.roll(a, -1), a, a], axis=1))
    tris.append(np.stack([np.full(n_theta, c1), b, np.roll(b, -1), np.roll(b, -1)], axis=1))
    tris = np.concatenate(tris)
    from .clipping import closed_volume
    from .mesh import triangulate

    if closed_volume(verts[triangulate(tris)]) < 0:
        tris = tris[:, ::-1]
    return verts, tris
