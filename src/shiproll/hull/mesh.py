"""Reading and checking a closed hull surface: triangles, welded vertices, units, closedness, normals."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .clipping import closed_volume

UNITS = {"m": 1.0, "cm": 0.01, "mm": 0.001, "ft": 0.3048, "in": 0.0254}
LONGEST_SHIP = 500.0  # m; a hull longer than this is taken to be in millimetres or centimetres


def triangulate(faces, vertices=None) -> np.ndarray:
    """Split faces (triangles, quads, or quads with a repeated last vertex) into triangles.

    Parameters
    ----------
    faces : sequence of sequences of vertex indices
    vertices : ndarray, optional
        With the coordinates, a quad is split along its shorter diagonal: a rule a mirror image keeps, so a
        symmetric hull of non-planar quads stays exactly symmetric.

    Returns
    -------
    ndarray of int, shape (m, 3)
    """
    arr = None
    try:
        arr = np.asarray(faces, dtype=np.int64)
    except (ValueError, TypeError):
        arr = None
    if arr is not None and arr.ndim == 2 and arr.shape[1] in (3, 4):
        if arr.shape[1] == 3:
            return arr.copy()
        tri_like = arr[:, 3] == arr[:, 2]
        a, b, c, d = arr.T
        if vertices is not None:
            v = np.asarray(vertices, float)
            swap = np.sum((v[b] - v[d]) ** 2, axis=1) < np.sum((v[a] - v[c]) ** 2, axis=1)
        else:
            swap = np.zeros(len(arr), bool)
        swap &= ~tri_like
        t1 = np.where(swap[:, None], np.stack([a, b, d], 1), np.stack([a, b, c], 1))
        t2 = np.where(swap[:, None], np.stack([b, c, d], 1), np.stack([a, c, d], 1))
        return np.concatenate([t1, t2[~tri_like]])
    out = []
    for f in faces:
        f = list(dict.fromkeys(int(i) for i in f))  # a quad (a, b, c, c) is a triangle
        for k in range(1, len(f) - 1):
            out.append((f[0], f[k], f[k + 1]))
    return np.asarray(out, dtype=np.int64).reshape(-1, 3)


def as_panels(faces) -> np.ndarray:
    """Faces as an ``(n, 4)`` index array; a triangle repeats its last vertex. Larger polygons are fanned."""
    out = []
    for f in faces:
        f = [int(i) for i in f]
        if len(f) == 3:
            out.append(f + [f[2]])
        elif len(f) == 4:
            out.append(f)
        else:
            out += [[f[0], f[k], f[k + 1], f[k + 1]] for k in range(1, len(f) - 1)]
    return np.asarray(out, dtype=np.int64).reshape(-1, 4)


def weld(vertices: np.ndarray, panels: np.ndarray, tol: float | None = None):
    """Merge vertices closer than ``tol`` (default 1e-9 of the mesh size); drop degenerate faces.

    Returns ``(vertices, triangles, panels)`` with ``panels`` of shape (n, 4) (quads kept for the BEM).
    """
    v = np.asarray(vertices, float)
    size = float(np.ptp(v, axis=0).max()) if v.size else 1.0
    tol = 1e-9 * size if tol is None else tol
    key = np.round(v / tol).astype(np.int64)
    _, first, inverse = np.unique(key, axis=0, return_index=True, return_inverse=True)
    pan = inverse.reshape(-1)[panels]
    clean = []
    for f in pan:
        g = list(dict.fromkeys(f.tolist()))
        if len(g) == 3:
            clean.append(g + [g[2]])
        elif len(g) == 4:
            clean.append(g)
    pan = np.asarray(clean, dtype=np.int64).reshape(-1, 4)
    v = v[first]
    return v, triangulate(pan, v), pan


def open_edges(triangles: np.ndarray) -> tuple[int, int]:
    """Count the edges not shared by exactly two faces, and the shared edges walked the same way twice.

    Returns
    -------
    (open, misoriented) : ints; both zero for a closed, consistently oriented surface.
    """
    e = np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]])
    und = np.sort(e, axis=1)
    _, inv, counts = np.unique(und, axis=0, return_inverse=True, return_counts=True)
    n_open = int(np.sum(counts != 2))
    # directed edges: a closed oriented surface uses every directed edge exactly once
    _, dcounts = np.unique(e, axis=0, return_counts=True)
    n_mis = int(np.sum(dcounts > 1))
    return n_open, n_mis


def read(path_or_mesh):
    """``(vertices, faces)`` from a file or a mesh object (Capytaine, meshio, trimesh or a pair of arrays).

    Files go through Capytaine's reader when it is installed (GDF, MAR, PNL, HST, STL, OBJ, ... ),
    otherwise through meshio.
    """
    obj = path_or_mesh
    if isinstance(obj, tuple) and len(obj) == 2:
        return np.asarray(obj[0], float), as_panels(obj[1])
    if isinstance(obj, (str, Path)):
        path = Path(obj)
        if not path.is_file():
            raise FileNotFoundError(f"no mesh file {path}; give the path of an STL, OBJ, GDF, ... file")
        try:
            import capytaine as cpt
        except ImportError:
            cpt = None
        if cpt is not None and path.suffix.lower() in (".gdf", ".mar", ".pnl", ".hst", ".nem", ".msh", ".dat"):
            obj = cpt.load_mesh(str(path))
        else:
            try:
                import meshio
            except ImportError:
                raise ImportError(
                    "reading mesh files needs meshio or capytaine: pip install 'shiproll[hull]'"
                ) from None
            m = meshio.read(path)
            faces = [f for block in m.cells if block.type in ("triangle", "quad") for f in block.data]
            if not faces:
                raise ValueError(f"{path} holds no triangles or quads; export the hull as a surface mesh")
            return np.asarray(m.points, float)[:, :3], as_panels(faces)
    if hasattr(obj, "merged") and hasattr(obj, "vertices") and hasattr(obj, "faces"):  # capytaine
        try:
            obj = obj.merged()
        except Exception:  # noqa: BLE001 - a plain Mesh merges to itself
            pass
        return np.asarray(obj.vertices, float), as_panels(np.asarray(obj.faces))
    if hasattr(obj, "points") and hasattr(obj, "cells"):  # meshio
        faces = [f for block in obj.cells if block.type in ("triangle", "quad") for f in block.data]
        return np.asarray(obj.points, float)[:, :3], as_panels(faces)
    if hasattr(obj, "vertices") and hasattr(obj, "faces"):  # trimesh
        return np.asarray(obj.vertices, float), as_panels(np.asarray(obj.faces))
    raise TypeError(
        f"cannot read a hull from a {type(obj).__name__}; pass a file path, a Capytaine/meshio/trimesh mesh "
        "or a (vertices, faces) pair"
    )


def checked_surface(vertices, faces, *, units="m", source="mesh"):
    """Weld, scale to metres and check a hull surface; ``(vertices, triangles, panels)`` with keel at z = 0.

    Raises
    ------
    ValueError
        Not closed, inward normals, or a size that looks like millimetres.
    """
    if units not in UNITS:
        raise ValueError(f"units={units!r} is not known; use one of {', '.join(UNITS)}")
    v = np.asarray(vertices, float) * UNITS[units]
    pan = as_panels(faces)
    if v.ndim != 2 or v.shape[1] != 3 or len(pan) < 4:
        raise ValueError(f"{source}: need vertices of shape (n, 3) and at least 4 faces, got {v.shape} and {len(pan)}")
    if not np.all(np.isfinite(v)):
        raise ValueError(f"{source}: the mesh has non-finite vertex coordinates; repair the file")
    v, tri, pan = weld(v, pan)
    extent = np.ptp(v, axis=0)
    if extent.max() > LONGEST_SHIP:
        guess = "mm" if extent.max() > 1000 * 1.0 else "cm"
        raise ValueError(
            f"{source}: the hull is {extent.max():.4g} m long, longer than any ship; the file is probably in "
            f"{'millimetres' if guess == 'mm' else 'centimetres'}: pass units={guess!r}"
        )
    n_open, n_mis = open_edges(tri)
    if n_open:
        raise ValueError(
            f"{source}: the mesh is not closed ({n_open} edges belong to one face only or to more than two); "
            "large-angle hydrostatics need the whole watertight hull with its deck: close the holes, "
            "or pass mirror=True for a half hull open along the centre plane"
        )
    if n_mis:
        raise ValueError(
            f"{source}: the faces are not oriented consistently ({n_mis} edges are walked the same way by two "
            "faces); fix the orientation so that all normals point out of the hull"
        )
    vol = closed_volume(v[tri])
    if vol < 0:
        raise ValueError(
            f"{source}: the mesh encloses a negative volume ({vol:.4g} m^3), so its normals point inward; "
            "pass flip_normals=True or reverse the vertex order of the faces"
        )
    v = v - np.array([0.0, 0.0, v[:, 2].min()])
    return v, tri, pan
