"""``sr.basins.compute``: the basin map of safe operation over initial roll angle and velocity.

1. **Seeds**: a regular sub-grid of about ``seeds x seeds`` cells runs for all ``periods`` (stopping
   only on capsize or a detected period); their final motions make the attractor table.
2. **Tiles**: every cell runs against that fixed table and stops early on capsize, on reaching a
   known attractor (recurrence test) or on a detected period of its own.
3. **Merge**: cells that settled on a cycle not in the table add attractors, in cell order; cells that
   neither settled nor reached an attractor are undecided (-2). Attractors are numbered by basin size.

Every cell's computation depends only on the cell, so the result is the same, bit for bit, however
the tiles are cut, scheduled or resumed.
"""

from __future__ import annotations

import json
import os

import numpy as np
import xarray as xr

from .._metadata import attrs
from .._validation import callback_or_none, count, flag, finite_float, positive_float, tolerance as _tol, work
from ..ensemble import driver
from ..ensemble.lyapunov import exponents
from ..ensemble.regimes import cycle_summary, tail_period
from ..ensemble.systems import check_system, pack_systems
from ..status import BUDGET
from ..status import DONE as END
from . import attractors as at
from . import merge
from ..stores.cluster import check_scheduler, connect
from .grid import make_grid, reference_safe, seed_cells
from .tiles import DIMS, MemorySink, TileSpec, run_tiles

OUTCOME_BEYOND = merge.OUTCOME_BEYOND
WORK_LIMIT = 5e11  # RK4 steps (about an hour or more on a workstation); raise with max_work=
UNDECIDED_STATUS = BUDGET  # a seed that is neither periodic nor a cloud attractor
_PUBLIC = ("label", "status", "capsize_time", "convergence_time", "periods_run", "reference_safe")


def _seed_table(systems, grid, o, seeds, vscale):
    """Attractors of the seed cells, run for ``seed_periods``; a motion that is still contracting
    (exponent below ``-chaos_threshold``) at the end is a transient, not a cloud attractor."""
    cells = seed_cells(grid, seeds)
    nphi = grid.phi.size
    y0 = np.column_stack([grid.phi[cells % nphi], grid.dphi[cells // nphi]])
    res = driver.integrate(systems, y0, periods=o["seed_periods"], nrec=64, stop_periodic=True,
                           stop_attractor=False, tolerance=o["periodic_tolerance"],
                           chatter_height=o["chatter_height"], method=o["method"], rtol=o["rtol"], atol=o["atol"])
    res["tail"] = driver.chronological(res["ring"], res["samples"])
    q = res["period"].copy()
    late = np.flatnonzero((res["status"] == END) & (q == 0))
    if late.size:
        loose = tail_period(res["tail"][late], vscale, 100 * o["periodic_tolerance"])
        res["status"][late[loose > 0]] = UNDECIDED_STATUS  # still converging: neither settled nor a cloud
        other = late[loose == 0]
        if other.size:
            T = systems.period[0]
            lam = exponents(systems, res["tail"][other, -1, :], systems.t0[0] + res["samples"][other] * T,
                            o["lyapunov_periods"], 5, rtol=o["rtol"], atol=o["atol"], chatter_height=o["chatter_height"])
            res["status"][other[~(lam > -o["chaos_threshold"])]] = UNDECIDED_STATUS
    imp, stk, cht = cycle_summary(driver.chronological(res["impacts"], res["samples"]),
                                  driver.chronological(res["stick_time"], res["samples"]),
                                  driver.chronological(res["chatter"], res["samples"]), q)
    return at.from_seeds(res, cells, vscale, o["tolerance"], o["periodic_tolerance"], imp, stk, cht)


def _table_json(table):
    return json.dumps([{"points": a.points.tolist(), "tol": a.tol, "period": a.period, "impacts": a.impacts,
                        "sticking": a.sticking, "chattering": a.chattering, "cell": a.cell} for a in table])


def _digest_text(text):
    import hashlib

    return hashlib.blake2b(text.encode(), digest_size=16).hexdigest()


def _table_from_json(text):
    return [at.Attractor(np.array(d["points"], float).reshape(-1, 2), d["tol"], d["period"], d["impacts"],
                         d["sticking"], d["chattering"], d["cell"]) for d in json.loads(text)]


def compute(model, excitation=None, barrier=None, *, phi, dphi, periods=100, phase=0.0, scheduler=None, store=None,
            tile=64, seeds=10, seed_periods=None, method="rk4", steps_per_period=None, tolerance=1e-3,
            periodic_tolerance=1e-5,
            recurrence=5, early_termination=True, capsize_angle=None, chatter_height=1e-9, rtol=1e-8, atol=1e-10,
            lyapunov_periods=50, chaos_threshold=0.02, progress=False, callback=None, overwrite=False, dask=False,
            max_work=None) -> xr.Dataset:
    """Basins of attraction over initial roll angle and velocity at a forcing phase.

    Parameters
    ----------
    model, excitation, barrier
        As for :func:`shiproll.simulate`; the excitation should repeat (harmonic terms with a common
        period) so that a stroboscopic section exists.
    phi : (float, float, int)
        Initial roll angles [rad]: ``(lo, hi, n)`` grid points, both ends included.
    dphi : (float, float, int)
        Initial roll velocities [rad/s].
    periods : int
        Forcing periods each cell may take to settle (at most).
    phase : float
        Forcing phase of the section [rad]: cells start at ``t0 = phase / omega``.
    scheduler : str or distributed.Client, optional
        Address of a ``dask.distributed`` scheduler (or a client) to run the tiles on; None: locally.
    store : str or path, optional
        Zarr store the tiles are written to as they finish; a run with the same settings resumes there,
        and a finished store is returned as it is. Each tile is checked against its digest on opening
        and a damaged one computed again (see :mod:`shiproll.basins.store`); one run at a time may
        write a store (a second is refused while the first holds its lock).
    tile : int or (int, int)
        Tile size in cells (rows of velocity, columns of angle).
    seeds : int
        About ``seeds x seeds`` seed cells find the attractors first.
    seed_periods : int, optional
        Periods the seeds may take to settle; default ``4 * periods``.
    method, steps_per_period, capsize_angle, chatter_height, rtol, atol
        As for :func:`shiproll.ensemble.run`.
    tolerance : float
        Radius of the recurrence test around a known attractor's points [rad, in (phi, phi'/omega)].
    periodic_tolerance : float
        Tolerance of the periodicity test of a cell's own section [rad].
    recurrence : int
        Consecutive periods near a known attractor that decide the cell.
    early_termination : bool
        Stop cells on reaching a known attractor or a detected period (False: all run ``periods``).
    lyapunov_periods, chaos_threshold
        Periods of the exponent of each attractor and the exponent [1/s] above which a non-periodic
        attractor is chaotic.
    progress : bool
        Show a progress bar of the tiles.
    callback : callable, optional
        ``callback(tiles_done, tiles_total)`` after each tile (an exception raised there stops the run;
        the store keeps the finished tiles).
    overwrite : bool
        Start again in a store that holds a run with other settings.
    dask : bool
        Return dask arrays chunked by tile (opened lazily from the store when there is one).
    max_work : float, optional
        Budget of integration steps (cells x periods x steps per period, seeds included); the work
        is estimated up front and a map beyond the budget is refused. Default ``WORK_LIMIT``.

    Returns
    -------
    xarray.Dataset
        ``label`` (initial_velocity, initial_angle): attractor 0, 1, ... (largest basin first), -1
        capsize, -2 undecided, -3 beyond the barrier; ``capsize_time``, ``convergence_time``,
        ``status``, ``periods_run``, ``reference_safe`` (inside the unforced separatrix); the attractor
        table over ``attractor`` (``attractor_angle``/``attractor_velocity`` points, ``period``,
        ``impacts_per_cycle``, ``regime``, ``lyapunov_exponent``, ``sticking``, ``chattering``);
        ``fraction`` over ``outcome`` (-2, -1, 0, 1, ...) of the admissible cells.

    Examples
    --------
    >>> import shiproll as sr
    >>> m = sr.RollModel.from_capsize_angle(1.0, 1.2, zeta=0.05)
    >>> ds = sr.basins.compute(m, sr.HarmonicMoment(0.05, 0.9), phi=(-1.0, 1.0, 12), dphi=(-1.0, 1.0, 12),
    ...                        periods=30)
    >>> round(float(ds.fraction.sum()), 12)
    1.0
    """
    check_system(model, excitation, barrier)
    if method not in ("rk4", "adaptive"):
        raise ValueError(f"method must be 'rk4' or 'adaptive', got {method!r}")
    check_scheduler(scheduler)
    callback_or_none("callback", callback)
    periods = count("periods", periods)
    seed_periods = 4 * periods if seed_periods is None else count("seed_periods", seed_periods)
    o = dict(periods=periods, seed_periods=max(seed_periods, periods), tolerance=positive_float("tolerance", tolerance),
             periodic_tolerance=positive_float("periodic_tolerance", periodic_tolerance),
             recurrence=count("recurrence", recurrence), chatter_height=positive_float("chatter_height", chatter_height),
             method=method, rtol=_tol("rtol", rtol, smallest=1e-15), atol=_tol("atol", atol),
             early_termination=flag("early_termination", early_termination),
             lyapunov_periods=count("lyapunov_periods", lyapunov_periods),
             chaos_threshold=finite_float("chaos_threshold", chaos_threshold))
    seeds = count("seeds", seeds)
    flag("progress", progress)
    flag("overwrite", overwrite)
    flag("dask", dask)
    systems = pack_systems([(model, excitation, barrier)], steps_per_period=steps_per_period, phase=phase,
                           capsize_angle=capsize_angle)
    grid = make_grid(phi, dphi, tile)
    _check_periodic(model, excitation, systems)
    steps = float(systems.steps[0])
    limit = WORK_LIMIT if max_work is None else positive_float("max_work", max_work)
    work(f"a {grid.shape[1]}x{grid.shape[0]} basin map of {periods} periods at {steps:.0f} steps per period",
         (grid.shape[0] * grid.shape[1] * periods + seeds**2 * (o["seed_periods"] + o["lyapunov_periods"])) * steps,
         limit,
         "use fewer cells or periods, or pass max_work= (steps) if you mean it")
    vscale = float(systems.vscale[0])
    config = {"P": systems.P.tolist(), "info": systems.info.tolist(), "phi": grid.phi.tolist(),
              "dphi": grid.dphi.tolist(), "tile": list(grid.tile), "seeds": int(seeds), "options": o}
    client = None
    if isinstance(scheduler, str):
        client, _ = connect(scheduler)      # before any work: an unreachable cluster costs one sentence
    elif scheduler is not None:
        connect(scheduler)
    try:
        if store is not None and not isinstance(store, (str, os.PathLike)):
            raise TypeError(f"store must be the path of a Zarr store (str or pathlib.Path), got "
                            f"{type(store).__name__}: {store!r}")
        if store is None:
            return _run(MemorySink(grid), model, barrier, systems, grid, o, seeds, vscale, phase, method,
                        client or scheduler, progress, callback, dask)
        from .store import ZarrSink

        sink = ZarrSink(grid, store, config, overwrite=overwrite)
        try:
            if sink.finished:
                return sink.dataset(_PUBLIC, dask)
            return _run(sink, model, barrier, systems, grid, o, seeds, vscale, phase, method,
                        client or scheduler, progress, callback, dask)
        finally:
            sink.close()
    finally:
        if client is not None:
            client.close()


def _check_periodic(model, excitation, systems):
    from ..ensemble import kernel as kn

    if systems.info[0, kn.PERIODIC_SYS] != 0:
        return
    if excitation is not None and excitation.tables(model):
        raise ValueError("a basin map needs an excitation that repeats, but a tabulated excitation does not; "
                         "use harmonic terms (sr.HarmonicMoment, sr.WaveExcitation) for basins")
    h = np.asarray(excitation.harmonics(model), float).reshape(-1, 3)
    w = ", ".join(f"{x:.6g}" for x in h[(h[:, 0] != 0) & (h[:, 1] > 0), 1])
    raise ValueError(f"the excitation's frequencies ({w} rad/s) have no common period within 64 periods of the "
                     "main term, so the stroboscopic map of a basin does not exist; use commensurate frequencies")


def _run(sink, model, barrier, systems, grid, o, seeds, vscale, phase, method, scheduler, progress, callback, dask):
    """Seeds, tiles and merge into ``sink``; the result Dataset."""
    saved = getattr(sink, "root", None)
    if saved is not None:
        from .store import set_attrs
    if saved is not None and "seed_table" in saved.attrs:
        text = saved.attrs["seed_table"]
        if saved.attrs.get("seed_table_digest") != _digest_text(text):
            raise ValueError(f"the seed attractor table in the basin store {sink.path} does not match its digest, so "
                             "its tiles cannot be trusted; start again with overwrite=True (--overwrite)")
        table = _table_from_json(text)
    else:
        table = _seed_table(systems, grid, o, seeds, vscale)
        if saved is not None:
            text = _table_json(table)
            set_attrs(saved, {"seed_table": text, "seed_table_digest": _digest_text(text)})
    n_seed = len(table)
    spec = TileSpec(systems.P, systems.info, grid, [a.as_tuple() for a in table], o)
    labels = merge.Labels(grid, table, vscale, o["periodic_tolerance"], o["tolerance"])
    run_tiles(spec, sink, scheduler=scheduler, progress=progress, callback=callback,
              on_tile=lambda k, arrays: labels.add(k, arrays, sink))
    counts = labels.finish(sink)                    # one tile at a time: memory stays bounded
    rank = np.lexsort((np.arange(len(table)), -counts))
    perm = np.empty(len(table), np.int64)
    perm[rank] = np.arange(len(table))
    outcomes = np.arange(-2, len(table))
    tally = np.zeros(outcomes.size + 1, np.int64)    # -3, -2, -1, 0, 1, ...
    n_ref = 0
    for k in range(grid.n_tiles):
        rows, cols = grid.tile_slices(k)
        lab = labels.labels.pop(k).astype(np.int64)
        lab = np.where(lab >= 0, perm[np.maximum(lab, 0)], lab) if len(table) else lab
        ref = reference_safe(model, barrier, grid.phi[cols], grid.dphi[rows]).astype(np.int8)
        sink.write_final(k, {"label": lab.astype(np.int16), "reference_safe": ref})
        tally += np.bincount((lab + 3).ravel(), minlength=tally.size)[:tally.size]
        n_ref += int(ref.sum())
    frac = tally[1:] / max(int(tally[1:].sum()), 1)
    table_vars = at.table_variables(table, perm, systems, o)
    meta = {"forcing_period": float(systems.period[0]), "phase": float(phase),
            "start_time": float(systems.t0[0]), "periods": o["periods"], "method": method,
            "steps_per_period": int(systems.steps[0]), "velocity_scale": vscale, "tolerance": o["tolerance"],
            "attractors_from_seeds": n_seed, "reference_safe_cells": n_ref,
            "barrier_angle": float(barrier.angle) if barrier is not None else float("nan"),
            "early_termination": int(o["early_termination"])}
    extra = {"fraction": ("outcome", frac, attrs("fraction")), **table_vars}
    coords = {"initial_angle": ("initial_angle", grid.phi, attrs("initial_angle")),
              "initial_velocity": ("initial_velocity", grid.dphi, attrs("initial_velocity")),
              "outcome": ("outcome", outcomes, attrs("outcome"))}
    if saved is None:
        data = {n: (DIMS, sink.data[n], attrs(n)) for n in _PUBLIC}
        data["status"][2].update(_status_flags())
        ds = xr.Dataset({**data, **extra}, coords=coords, attrs=meta)
        return ds.chunk(dict(zip(DIMS, grid.tile))) if dask else ds
    for name, (dims, arr, a) in extra.items():
        sink.put(name, arr, dims, extra=a)
    sink.put("outcome", outcomes, ("outcome",))
    set_attrs(sink.root["status"], _status_flags())
    sink.finish(list(extra) + ["outcome"], meta)
    return sink.dataset(_PUBLIC, dask)


def _status_flags():
    from .._metadata import attrs as _attrs
    from ..status import flag_attrs

    a = {**_attrs("status"), **flag_attrs()}
    return {"flag_values": a["flag_values"], "flag_meanings": a["flag_meanings"]}
