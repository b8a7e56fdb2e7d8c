"""Basin entropy (Daza et al. 2016) against closed forms for straight two-colour boundaries."""

import math

import numpy as np
import pytest

from shiproll import basins


def _gibbs(p):
    return -sum(x * math.log(x) for x in p if x > 0)


def test_straight_vertical_boundary_inside_a_column_of_boxes():
    box, n, c = 5, 40, 17                     # boundary after column 17: boxes of column 3 hold 2/5 vs 3/5
    lab = np.zeros((n, n), int)
    lab[:, c:] = 1
    s = basins.entropy(lab, box=box)
    per_box = _gibbs([2 / 5, 3 / 5])
    n_cols = n // box
    assert float(s.basin_entropy) == pytest.approx(per_box / n_cols, rel=1e-12)
    assert float(s.boundary_basin_entropy) == pytest.approx(per_box, rel=1e-12)
    assert s.attrs["boxes"] == n_cols**2 and s.attrs["boundary_boxes"] == n_cols


def test_straight_diagonal_boundary():
    box, n = 4, 32
    i, j = np.indices((n, n))
    lab = (j > i).astype(int)                 # boxes on the diagonal hold 6 of 16 cells above it
    s = basins.entropy(lab, box=box)
    per_box = _gibbs([6 / 16, 10 / 16])
    assert float(s.basin_entropy) == pytest.approx(per_box * (n // box) / (n // box) ** 2, rel=1e-12)
    assert float(s.boundary_basin_entropy) == pytest.approx(per_box, rel=1e-12)


def test_aligned_boundary_has_no_entropy_and_cells_beyond_the_barrier_are_left_out():
    lab = np.zeros((10, 10), int)
    lab[:, 5:] = 1
    assert float(basins.entropy(lab, box=5).basin_entropy) == 0.0
    lab[:, :2] = -3
    s = basins.entropy(lab, box=5)
    assert float(s.basin_entropy) == 0.0 and s.attrs["boxes"] == 4


def test_messages():
    with pytest.raises(ValueError, match="labels must be a 2-D map"):
        basins.entropy(np.zeros(5), box=2)
    with pytest.raises(ValueError, match="box=20 must be between 1 and the smaller side"):
        basins.entropy(np.zeros((10, 12)), box=20)
