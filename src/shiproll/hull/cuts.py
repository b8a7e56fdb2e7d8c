"""Sections of a closed mesh cut at stations: beam, draught and area at a waterline."""

from __future__ import annotations

import numpy as np

from .clipping import clip_below
from .sections import Sections


def cut_sections(tri: np.ndarray, x: np.ndarray, draught: float) -> Sections:
    """Cut a closed mesh (keel at z = 0) at stations ``x`` [m] with the waterline at ``z = draught`` [m].

    The area is exact for the polyhedron: the part below the waterline and aft of the station is closed by
    two flat caps, and the station cap's area is minus the x-component of the clipped triangles' vector
    area (the waterplane cap has none). Bilge radii are not known from a mesh and are NaN.
    """
    x = np.asarray(x, float)
    up = np.array([[0.0, 0.0, 1.0]])
    p0, p1, p2, w = clip_below(tri, up, np.array([float(draught)]))
    keep = w[0] > 0
    wet = np.stack([p0[0, keep], p1[0, keep], p2[0, keep]], axis=1)
    ex = np.tile([1.0, 0.0, 0.0], (x.size, 1))
    q0, q1, q2, wq = clip_below(wet, ex, x)
    cr = np.cross(q1 - q0, q2 - q0)
    area = -0.5 * np.einsum("knj,kn->k", cr[..., :1], wq)
    beam = np.full(x.size, np.nan)
    depth = np.full(x.size, np.nan)
    sx = tri[:, :, 0]
    for k, xk in enumerate(x):
        s = sx - xk
        pts = []
        for i, j in ((0, 1), (1, 2), (2, 0)):
            cross = (s[:, i] <= 0) != (s[:, j] <= 0)
            if cross.any():
                a, b = tri[cross, i], tri[cross, j]
                t = s[cross, i] / (s[cross, i] - s[cross, j])
                pts.append(a + t[:, None] * (b - a))
        if not pts:
            continue
        # segment per triangle: the two crossing points of its edges; take the y of every segment at z = T
        p = np.concatenate(pts)
        below = p[:, 2] <= draught
        if below.any():
            depth[k] = draught - p[below, 2].min()
        ys = _waterline_y(tri, s, draught)
        if ys.size:
            beam[k] = ys.max() - ys.min()
    return Sections(x=x, beam=beam, draught=depth, area=area, bilge_radius=np.full(x.size, np.nan),
                    form=tuple(["mesh"] * x.size))


def _waterline_y(tri, s, draught):
    """y where the station plane, the waterplane and the mesh meet."""
    out = []
    for i, j, k in ((0, 1, 2), (1, 2, 0), (2, 0, 1)):
        # triangles where vertex i is alone on its side of the station plane: the segment joins edges ij and ik
        alone = ((s[:, i] <= 0) != (s[:, j] <= 0)) & ((s[:, i] <= 0) != (s[:, k] <= 0))
        if not alone.any():
            continue
        a, b, c = tri[alone, i], tri[alone, j], tri[alone, k]
        tb = s[alone, i] / (s[alone, i] - s[alone, j])
        tc = s[alone, i] / (s[alone, i] - s[alone, k])
        p = a + tb[:, None] * (b - a)
        q = a + tc[:, None] * (c - a)
        dz = q[:, 2] - p[:, 2]
        hit = ((p[:, 2] - draught) * (q[:, 2] - draught) <= 0) & (dz != 0)
        u = (draught - p[hit, 2]) / dz[hit]
        out.append(p[hit, 1] + u * (q[hit, 1] - p[hit, 1]))
    return np.concatenate(out) if out else np.array([])
