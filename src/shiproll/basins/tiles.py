"""Tiles of a basin map: what one tile computes, where finished tiles go, and who runs them.

A tile is a block of cells integrated by the ensemble kernel against the fixed attractor table of
the seeds; its per-cell results depend only on the cell, so tiles may run in any order, on any
machine. Finished tiles go to a sink: memory, or a Zarr store (:mod:`.store`) where each tile is
written (with its digest and ``tile_done`` flag) as soon as it finishes, so a killed run resumes where
it stopped. Local runs use all cores through the kernel; ``scheduler=`` sends the same tile function
to a ``dask.distributed`` cluster (:mod:`shiproll.stores.cluster`) with a bounded number of tiles in flight.
"""

from __future__ import annotations

from contextlib import nullcontext
from dataclasses import dataclass

import numpy as np

from ..ensemble import driver
from ..ensemble.regimes import cycle_summary
from ..status import CAPSIZED

TAIL = 16
NOT_WRITTEN = -128  # fill of status and label: no status code and no outcome
# per-cell variables of the store: name -> (dtype, fill, attribute row); the kernel's stop time is kept
# only where it is a result, as capsize_time (nothing reads it otherwise)
CELL_VARS = {
    "status": ("i1", NOT_WRITTEN, "status"),
    "seed_attractor": ("i4", -1, "attractor"),
    "cell_period": ("i2", 0, "period"),
    "periods_run": ("i4", 0, "periods_run"),
    "convergence_time": ("f8", np.nan, "convergence_time"),
    "capsize_time": ("f8", np.nan, "capsize_time"),
    "impacts_tail": ("f4", np.nan, "impacts_tail"),
    "sticking_tail": ("i1", 0, "sticking_tail"),
    "chattering_tail": ("i1", 0, "chattering_tail"),
}
TAIL_VARS = ("tail_angle", "tail_velocity")
# the per-cell results of the merge, written tile by tile at the end
FINAL_VARS = {"label": ("i2", NOT_WRITTEN, "label"), "reference_safe": ("i1", 0, "reference_safe")}
DIMS = ("initial_velocity", "initial_angle")


@dataclass
class TileSpec:
    """Everything a worker needs to compute any tile (small and picklable)."""

    P: np.ndarray
    info: np.ndarray
    grid: object
    attractors: list
    options: dict


def compute_tile(spec: TileSpec, k: int) -> dict:
    """Per-cell results of tile ``k``: arrays shaped like the tile (tails with a trailing (TAIL,))."""
    return tile_arrays(*integrate_tile(spec, k))


def integrate_tile(spec: TileSpec, k: int):
    """The kernel's raw output for tile ``k`` and the tile's shape."""
    from ..ensemble.systems import Systems

    rows, cols = spec.grid.tile_slices(k)
    y0, _ = spec.grid.cells(rows, cols)
    o = spec.options
    early = o["early_termination"]
    res = driver.integrate(Systems(spec.P, spec.info, []), y0, periods=o["periods"], nrec=TAIL,
                           stop_periodic=early, stop_attractor=early and bool(spec.attractors),
                           tolerance=o["periodic_tolerance"], recurrence=o["recurrence"],
                           chatter_height=o["chatter_height"], attractors=spec.attractors, method=o["method"],
                           rtol=o["rtol"], atol=o["atol"])
    return res, (rows.stop - rows.start, cols.stop - cols.start)


def tile_arrays(res, shape):
    tail = driver.chronological(res["ring"], res["samples"])
    q = res["period"]
    imp, stk, cht = cycle_summary(driver.chronological(res["impacts"], res["samples"]),
                                  driver.chronological(res["stick_time"], res["samples"]),
                                  driver.chronological(res["chatter"], res["samples"]), q)
    out = {"status": res["status"], "seed_attractor": res["attractor"], "cell_period": res["period"],
           "periods_run": res["samples"], "convergence_time": res["convergence_time"],
           "capsize_time": np.where(res["status"] == CAPSIZED, res["stop_time"], np.nan), "impacts_tail": imp, "sticking_tail": stk,
           "chattering_tail": cht, "tail_angle": tail[..., 0], "tail_velocity": tail[..., 1]}
    typed = {}
    for name, arr in out.items():
        dtype = CELL_VARS[name][0] if name in CELL_VARS else "f4"
        typed[name] = np.asarray(arr).astype(dtype).reshape(shape + np.shape(arr)[1:])
    return typed


class MemorySink:
    """Finished tiles kept in memory."""

    def __init__(self, grid):
        self.grid = grid
        self.data = {n: np.full(grid.shape, f, dtype=d) for n, (d, f, _) in CELL_VARS.items()}
        for n in TAIL_VARS:
            self.data[n] = np.full(grid.shape + (TAIL,), np.nan, np.float32)
        self.done = np.zeros(grid.n_tiles, bool)
        self.meta = {}

    def write(self, k, arrays):
        rows, cols = self.grid.tile_slices(k)
        for n, a in arrays.items():
            self.data[n][rows, cols] = a
        self.done[k] = True

    def read(self, k, names):
        rows, cols = self.grid.tile_slices(k)
        return {n: self.data[n][rows, cols] for n in names}

    def write_final(self, k, arrays, final=True):
        rows, cols = self.grid.tile_slices(k)
        for n, a in arrays.items():
            if n not in self.data:
                d, f, _ = FINAL_VARS[n]
                self.data[n] = np.full(self.grid.shape, f, dtype=d)
            self.data[n][rows, cols] = a

    def put(self, name, array, dims, attr_row=None):
        self.data[name] = np.asarray(array)
        self.meta[name] = dims


def _progress(enabled, total, done):
    """``(context, task)`` of the tiles' progress (a bar on a terminal, plain lines in a log), or None."""
    if not enabled:
        return None
    from .._progress import progress

    context = progress("basin tiles", total)
    task = context.__enter__()
    if done:
        task.advance(done)
    return context, task


def run_tiles(spec, sink, *, scheduler=None, progress=False, callback=None, on_tile=None):
    """Compute every tile not done yet into ``sink``; ``on_tile(k, arrays)`` then ``callback(done, total)``
    after each tile."""
    todo = [k for k in range(spec.grid.n_tiles) if not sink.done[k]]
    total = spec.grid.n_tiles
    bar = _progress(progress, total, total - len(todo))
    n_done = total - len(todo)

    def finished(k, arrays):
        nonlocal n_done
        sink.write(k, arrays)
        if on_tile is not None:
            on_tile(k, arrays)
        n_done += 1
        if bar:
            bar[1].advance()
        if callback is not None:
            callback(n_done, total)

    try:
        if scheduler is None:
            quiet = getattr(sink, "quiet", None)     # a store's writer pauses while the kernel has the cores
            for k in todo:
                with quiet() if quiet is not None else nullcontext():
                    raw = integrate_tile(spec, k)
                finished(k, tile_arrays(*raw))
        else:
            from ..stores.cluster import run_on_cluster

            run_on_cluster(spec, todo, scheduler, finished, compute_tile)
    finally:
        if bar:
            bar[0].__exit__(None, None, None)
