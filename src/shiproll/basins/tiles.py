"""Tiles of a basin map: what one tile computes, where finished tiles go, and who runs them.

A tile is a block of cells integrated by the ensemble kernel against the fixed attractor table of
the seeds; its per-cell results depend only on the cell, so tiles may run in any order, on any
machine. Finished tiles go to a sink: memory, or a Zarr store where each tile is written (with its
``tile_done`` flag) as soon as it finishes, so a killed run resumes where it stopped. Local runs use
all cores through the kernel; ``scheduler=`` sends the same tile function to a ``dask.distributed``
cluster with a bounded number of tiles in flight.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .._metadata import attrs
from ..ensemble import driver
from ..ensemble.regimes import cycle_summary

TAIL = 16
# per-cell variables of the store: name -> (dtype, fill, attribute row)
CELL_VARS = {
    "status": ("i1", 0, "status"),
    "seed_attractor": ("i4", -1, "attractor"),
    "period": ("i2", 0, "period"),
    "periods_run": ("i4", 0, "periods_run"),
    "stop_time": ("f8", np.nan, "stop_time"),
    "convergence_time": ("f8", np.nan, "convergence_time"),
    "impacts_tail": ("f4", np.nan, "impacts_tail"),
    "sticking_tail": ("i1", 0, "sticking_tail"),
    "chattering_tail": ("i1", 0, "chattering_tail"),
}
TAIL_VARS = ("tail_angle", "tail_velocity")
# the per-cell results of the merge, written tile by tile at the end
FINAL_VARS = {"label": ("i2", -9, "label"), "capsize_time": ("f8", np.nan, "capsize_time"),
              "reference_safe": ("i1", 0, "reference_safe")}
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
    return tile_arrays(res, (rows.stop - rows.start, cols.stop - cols.start))


def tile_arrays(res, shape):
    tail = driver.chronological(res["ring"], res["samples"])
    q = res["period"]
    imp, stk, cht = cycle_summary(driver.chronological(res["impacts"], res["samples"]),
                                  driver.chronological(res["stick_time"], res["samples"]),
                                  driver.chronological(res["chatter"], res["samples"]), q)
    out = {"status": res["status"], "seed_attractor": res["attractor"], "period": res["period"],
           "periods_run": res["samples"], "stop_time": res["stop_time"],
           "convergence_time": res["convergence_time"], "impacts_tail": imp, "sticking_tail": stk,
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

    def write_final(self, k, arrays):
        rows, cols = self.grid.tile_slices(k)
        for n, a in arrays.items():
            if n not in self.data:
                d, f, _ = FINAL_VARS[n]
                self.data[n] = np.full(self.grid.shape, f, dtype=d)
            self.data[n][rows, cols] = a

    def put(self, name, array, dims, attr_row=None):
        self.data[name] = np.asarray(array)
        self.meta[name] = dims


class ZarrSink(MemorySink):
    """Finished tiles written to a Zarr store, one chunk per tile, with a done flag per tile."""

    def __init__(self, grid, path, config: dict, overwrite=False):
        import zarr

        self.grid = grid
        self.path = str(path)
        text = json.dumps(config, sort_keys=True)
        old = None
        if Path(self.path).exists():
            try:
                old = zarr.open_group(self.path, mode="r").attrs.get("shiproll_config")
            except Exception:  # noqa: BLE001 - a folder that is not a store: refuse below unless overwrite
                old = "unreadable"
        if old is not None and old != text and not overwrite:
            raise ValueError(f"the store {self.path} holds a run with other settings; pass overwrite=True "
                             "(or --overwrite) to start again, or choose a new store path")
        self.fresh = old is None or overwrite
        self.root = zarr.open_group(self.path, mode="w" if self.fresh else "r+")
        if self.fresh:
            self._create(text)
        self.done = self.root["tile_done"][:].astype(bool).ravel()

    def _array(self, name, shape, chunks, dtype, fill, dims, row):
        arr = self.root.create_array(name, shape=shape, chunks=chunks, dtype=dtype, fill_value=fill,
                                     dimension_names=list(dims), overwrite=True)
        arr.attrs.update(attrs(row))
        return arr

    def _create(self, text):
        g = self.grid
        for n, (d, f, row) in {**CELL_VARS, **FINAL_VARS}.items():
            self._array(n, g.shape, g.tile, d, f, DIMS, row)
        for n in TAIL_VARS:
            self._array(n, g.shape + (TAIL,), g.tile + (TAIL,), "f4", np.nan, DIMS + ("tail",), n)
        self._array("tile_done", g.tiles_shape, g.tiles_shape, "i1", 0, ("tile_row", "tile_col"), "tile_done")
        for n, vals in (("initial_angle", g.phi), ("initial_velocity", g.dphi)):
            self._array(n, vals.shape, vals.shape, "f8", np.nan, (n,), n)[:] = vals
        self._array("tail", (TAIL,), (TAIL,), "i4", 0, ("tail",), "tail")[:] = np.arange(TAIL)
        self.root.attrs["shiproll_config"] = text

    def write(self, k, arrays):
        rows, cols = self.grid.tile_slices(k)
        for n, a in arrays.items():
            self.root[n][rows, cols] = a
        a, b = divmod(k, self.grid.tiles_shape[1])
        self.root["tile_done"][a, b] = 1
        self.done[k] = True

    def read(self, k, names):
        rows, cols = self.grid.tile_slices(k)
        return {n: self.root[n][rows, cols] for n in names}

    def write_final(self, k, arrays):
        rows, cols = self.grid.tile_slices(k)
        for n, a in arrays.items():
            self.root[n][rows, cols] = a

    def put(self, name, array, dims, attr_row=None):
        array = np.asarray(array)
        dims = (dims,) if isinstance(dims, str) else tuple(dims)
        chunks = self.grid.tile if dims == DIMS else array.shape
        if array.dtype.kind == "U":
            arr = self.root.create_array(name, shape=array.shape, dtype=str, dimension_names=list(dims), overwrite=True)
            arr.attrs.update(attrs(attr_row or name))
        else:
            arr = self._array(name, array.shape, chunks if array.ndim else (), array.dtype, 0, dims, attr_row or name)
        arr[...] = array


def _progress(enabled, total, done):
    if not enabled:
        return None
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn

    bar = Progress(TextColumn("basin tiles"), BarColumn(), MofNCompleteColumn(), TimeRemainingColumn())
    bar.start()
    task = bar.add_task("tiles", total=total, completed=done)
    return bar, task


def run_tiles(spec, sink, *, scheduler=None, progress=False, callback=None):
    """Compute every tile not done yet into ``sink``; ``callback(done, total)`` after each tile."""
    todo = [k for k in range(spec.grid.n_tiles) if not sink.done[k]]
    total = spec.grid.n_tiles
    bar = _progress(progress, total, total - len(todo))
    n_done = total - len(todo)

    def finished(k, arrays):
        nonlocal n_done
        sink.write(k, arrays)
        n_done += 1
        if bar:
            bar[0].advance(bar[1])
        if callback is not None:
            callback(n_done, total)

    try:
        if scheduler is None:
            for k in todo:
                finished(k, compute_tile(spec, k))
        else:
            _run_dask(spec, todo, scheduler, finished)
    finally:
        if bar:
            bar[0].stop()


def _run_dask(spec, todo, scheduler, finished):
    try:
        from distributed import Client, as_completed
    except ImportError:
        raise ImportError("scheduler= needs dask.distributed; install it with: pip install shiproll[distributed]") from None
    own = isinstance(scheduler, str)
    client = Client(scheduler) if own else scheduler
    try:
        threads = max(1, sum(client.nthreads().values()))
        spec_f = client.scatter(spec, broadcast=True)
        window = 2 * threads
        pending = list(todo)
        futures = {}
        ac = as_completed()
        while pending and len(futures) < window:
            k = pending.pop(0)
            f = client.submit(compute_tile, spec_f, k, pure=False)
            futures[f] = k
            ac.add(f)
        for f in ac:
            k = futures.pop(f)
            finished(k, f.result())
            f.release()
            if pending:
                k2 = pending.pop(0)
                g = client.submit(compute_tile, spec_f, k2, pure=False)
                futures[g] = k2
                ac.add(g)
    finally:
        if own:
            client.close()

