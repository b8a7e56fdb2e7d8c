"""Basin entropy and boundary basin entropy (Daza, Wagemakers, Georgeot, Guery-Odelin, Sanjuan 2016).

The map is covered by non-overlapping boxes of ``box x box`` cells (a remainder at the edges is left
out). In box ``i`` with colour proportions ``p_ij`` the Gibbs entropy is ``S_i = -sum_j p_ij ln p_ij``;
the basin entropy ``S_b`` is the mean of ``S_i`` over all boxes, the boundary basin entropy ``S_bb``
its mean over the boxes that hold more than one colour. Every distinct label is a colour, capsize
included; cells beyond the barrier (-3) are left out of the proportions.
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from .._metadata import attrs


def entropy(labels, box=5) -> xr.Dataset:
    """Basin entropy ``S_b`` and boundary basin entropy ``S_bb`` of a label map.

    Parameters
    ----------
    labels : array_like or xarray.DataArray, shape (rows, cols)
        Integer labels (e.g. ``ds.label`` of :func:`shiproll.basins.compute`).
    box : int
        Box side in cells.

    Returns
    -------
    xarray.Dataset
        Scalars ``basin_entropy`` and ``boundary_basin_entropy`` (natural logarithm); attributes
        ``boxes`` and ``boundary_boxes``.

    Examples
    --------
    >>> import numpy as np, shiproll as sr
    >>> lab = np.zeros((10, 10), int); lab[:, 5:] = 1
    >>> float(sr.basins.entropy(lab, box=5).basin_entropy)
    0.0
    """
    lab = np.asarray(getattr(labels, "values", labels))
    if lab.ndim != 2:
        raise ValueError(f"labels must be a 2-D map, got shape {lab.shape}")
    box = int(box)
    if box < 1 or box > min(lab.shape):
        raise ValueError(f"box={box} must be between 1 and the smaller side of the map ({min(lab.shape)} cells)")
    nr, nc = lab.shape[0] // box, lab.shape[1] // box
    blocks = lab[:nr * box, :nc * box].reshape(nr, box, nc, box).transpose(0, 2, 1, 3).reshape(nr * nc, box * box)
    values = np.unique(blocks[blocks != -3])
    s = []
    for b in blocks:
        b = b[b != -3]
        if b.size == 0:
            continue
        p = np.array([(b == v).sum() for v in values], float) / b.size
        p = p[p > 0]
        s.append(float(-(p * np.log(p)).sum()))
    s = np.array(s)
    boundary = s[s > 0]
    return xr.Dataset({
        "basin_entropy": ((), float(s.mean()) if s.size else np.nan, attrs("basin_entropy")),
        "boundary_basin_entropy": ((), float(boundary.mean()) if boundary.size else 0.0,
                                   attrs("boundary_basin_entropy")),
    }, attrs={"boxes": int(s.size), "boundary_boxes": int(boundary.size), "box": box})
