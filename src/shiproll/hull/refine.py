"""Panel refinement for the boundary-element solver: a mesh coarser than the BEM needs is subdivided.

A constant-panel BEM needs panels small against the shortest wavelength solved and against the hull's
own dimensions (draught, beam): Capytaine's rule of thumb is a wavelength of at least 8 panel radii.
CAD exports often hold a few large flat faces (a box as 12 triangles); those are split here into
``n x n`` similar faces until every panel meets the target size. Subdividing flat faces keeps the
surface exactly as it is, so the hydrostatics (computed on the hull's own surface) do not change.
Subdivided faces need not match their neighbours vertex for vertex: a constant-panel method only needs the
panels to tile the surface.
"""

from __future__ import annotations

import math

import numpy as np

from ..constants import G
from ..waves import wavelength  # noqa: F401  (the dispersion relation the size rule uses)

#: panels per shortest wavelength (Capytaine's ``minimal_computable_wavelength`` is 8 face radii)
PANELS_PER_WAVELENGTH = 8.0
#: panel radii per smallest wetted dimension (the draught or the half-beam)
PANELS_PER_DIMENSION = 4.0
#: the most faces refinement makes of the whole surface: a dense BEM costs O(n^2) memory and up to O(n^3) time,
#: so beyond it the panels stay larger and the highest frequencies are resolved less (said in a warning)
MAX_FACES = 4000


def resolve(hull, refine) -> bool:
    """Whether the BEM refines the hull's panels: ``refine`` where given, else for a file's panels only.

    A hull read from a mesh file (:meth:`~shiproll.hull.Hull.from_mesh`) carries the panels CAD made, so by
    default (``refine=None``) they are refined where coarser than :func:`target_radius`; a hull from a section
    table, a box or a cylinder is paneled for the BEM by its own ``n_girth`` / ``n`` and solved as built.

    Examples
    --------
    >>> from shiproll.hull import Hull
    >>> resolve(Hull.box(10.0, 4.0, 3.0, draught=1.0), None), resolve(Hull.box(10.0, 4.0, 3.0), True)
    (False, True)
    """
    if refine is None:
        return bool(getattr(hull, "cad_panels", False))
    if not isinstance(refine, (bool, np.bool_)):
        raise TypeError(f"refine must be True, False or None (refine a mesh file's panels), got {refine!r}")
    return bool(refine)


def face_radii(vertices, faces) -> np.ndarray:
    """Largest distance from each face's centre to its corners [m] (Capytaine's face radius).

    ``faces`` of shape (n, 4), triangles repeating their last vertex.
    """
    p = np.asarray(vertices, float)[np.asarray(faces)]
    tri = np.asarray(faces)[:, 3] == np.asarray(faces)[:, 2]
    centre = np.where(tri[:, None], p[:, :3].mean(axis=1), p.mean(axis=1))
    return np.linalg.norm(p - centre[:, None, :], axis=2).max(axis=1)


def target_radius(*, omega_max=None, draught, beam, g=G, water_depth=math.inf) -> float:
    """The largest panel radius [m] the BEM is given: the smaller of ``wavelength / 8`` at the highest
    frequency and ``min(draught, beam / 2) / 4``."""
    size = min(float(draught), 0.5 * float(beam)) / PANELS_PER_DIMENSION
    if omega_max is not None:
        size = min(size, wavelength(omega_max, g, water_depth) / PANELS_PER_WAVELENGTH)
    return size


def refine_capped(vertices, faces, radius, max_faces=MAX_FACES):
    """:func:`subdivide` to ``radius`` [m], or to the smallest radius that keeps ``max_faces`` faces.

    Returns
    -------
    (vertices, faces, radius) : the refined panels and the target radius used [m].
    """
    v, f = subdivide(vertices, faces, radius)
    while len(f) > max_faces:
        radius *= max(1.05, math.sqrt(len(f) / max_faces))
        v, f = subdivide(vertices, faces, radius)
    return v, f, radius


def _templates(n):
    """Parametric points and sub-faces of one triangle and one quad split ``n x n``."""
    tri_pts = [(i / n, j / n) for i in range(n + 1) for j in range(n + 1 - i)]
    index = {p: k for k, p in enumerate((i, j) for i in range(n + 1) for j in range(n + 1 - i))}
    tri_faces = []
    for i in range(n):
        for j in range(n - i):
            a, b, c = index[(i, j)], index[(i + 1, j)], index[(i, j + 1)]
            tri_faces.append((a, b, c, c))
            if i + j <= n - 2:
                d = index[(i + 1, j + 1)]
                tri_faces.append((b, d, c, c))
    s = np.linspace(0.0, 1.0, n + 1)
    quad_pts = [(si, tj) for si in s for tj in s]
    q = np.arange((n + 1) ** 2).reshape(n + 1, n + 1)
    quad_faces = np.stack([q[:-1, :-1], q[1:, :-1], q[1:, 1:], q[:-1, 1:]], axis=-1).reshape(-1, 4)
    u, v = np.array(tri_pts).T
    w_tri = np.stack([1 - u - v, u, v], axis=1)                      # weights of corners a, b, c
    s, t = np.array(quad_pts).T
    w_quad = np.stack([(1 - s) * (1 - t), s * (1 - t), s * t, (1 - s) * t], axis=1)
    return w_tri, np.asarray(tri_faces), w_quad, quad_faces


def subdivide(vertices, faces, max_radius):
    """Split every face larger than ``max_radius`` [m] into ``n x n`` similar faces.

    Parameters
    ----------
    vertices : ndarray, shape (m, 3)
    faces : ndarray of int, shape (n, 4)
        Quads, or triangles repeating their last vertex; orientation is kept.
    max_radius : float
        Largest face radius wanted [m].

    Returns
    -------
    (vertices, faces) : the refined panels (faces of shape (k, 4)).

    Examples
    --------
    >>> import numpy as np
    >>> v = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0.0]])
    >>> v2, f2 = subdivide(v, np.array([[0, 1, 2, 3]]), 0.2)
    >>> len(f2), bool(face_radii(v2, f2).max() <= 0.2)
    (16, True)
    """
    max_radius = float(max_radius)
    if not max_radius > 0:
        raise ValueError(f"max_radius={max_radius:g} m must be positive")
    v = np.asarray(vertices, float)
    f = np.asarray(faces, dtype=np.int64)
    n_split = np.maximum(1, np.ceil(face_radii(v, f) / max_radius - 1e-9)).astype(int)
    if np.all(n_split == 1):
        return v, f
    out_v, out_f = [v], [f[n_split == 1]]
    offset = len(v)
    tri = f[:, 3] == f[:, 2]
    for n in np.unique(n_split[n_split > 1]):
        w_tri, sub_tri, w_quad, sub_quad = _templates(int(n))
        for mask, w, sub, corners in ((tri, w_tri, sub_tri, 3), (~tri, w_quad, sub_quad, 4)):
            group = f[(n_split == n) & mask]
            if not len(group):
                continue
            pts = np.einsum("pc,fcx->fpx", w, v[group[:, :corners]])  # (faces, points, 3)
            k = pts.shape[1]
            out_v.append(pts.reshape(-1, 3))
            out_f.append((sub[None, :, :] + offset + k * np.arange(len(group))[:, None, None]).reshape(-1, 4))
            offset += pts.shape[0] * k
    return np.concatenate(out_v), np.concatenate(out_f)
