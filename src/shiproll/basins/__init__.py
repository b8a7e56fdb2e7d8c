"""Basins of safe operation, their integrity and erosion, basin entropy, bifurcation diagrams.

``compute`` maps the outcome of every initial condition of a grid (attractor, capsize, undecided)
with the ensemble engine, locally on all cores or on a ``dask.distributed`` cluster, optionally into
a resumable Zarr store; ``integrity`` measures the safe basin (GIM, LIM, integrity factor);
``erosion`` sweeps the excitation amplitude; ``entropy`` is the basin entropy of Daza et al. (2016);
``bifurcation`` sweeps a parameter up and down with the state carried over; :mod:`shiproll.plotting.basins` draws them.

For developers
--------------
:mod:`.grid` and :mod:`.tiles` split a map into tiles and run them (locally or through
:mod:`shiproll.stores.cluster`), :mod:`.store` keeps them in a Zarr store with the lock and digests of
:mod:`shiproll.stores`, :mod:`.attractors` and :mod:`.merge` label the outcomes, :mod:`.sweep` scales an
excitation for erosion and bifurcation.
"""

from .bifurcation import bifurcation
from .compute import compute
from .entropy import entropy
from .integrity import erosion, integrity
from .store import verify
from .sweep import ScaledExcitation, with_parameter

__all__ = ["compute", "verify", "integrity", "erosion", "entropy", "bifurcation", "ScaledExcitation", "with_parameter"]
