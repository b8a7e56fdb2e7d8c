"""Dead-ship statistics over a wave scatter diagram, sea state by sea state, resumable and distributable.

Each sea state with a non-zero probability is one task: :func:`shiproll.seaway.run` of its
realisations (seeded by the cell, so a task gives the same arrays wherever and whenever it runs).
Tasks run here one after the other, or on a ``dask.distributed`` cluster through
:func:`shiproll.stores.cluster.run_on_cluster` (lost workers' tasks are resubmitted); with
``store=`` every finished cell is written to a :class:`~.store.CellStore` and a rerun computes only
the cells missing or damaged there.
"""

from __future__ import annotations

import math

import numpy as np
import xarray as xr

from .._metadata import attrs
from .._validation import count
from .case import DeadShip
from .run import _angles, check_exposure, run
from .scatter import ScatterDiagram, long_term, probability_in
from .sea import SeaState
from .statistics import event_statistics
from .store import NAMES, CellStore

CELL_STATS = ("event_count", "event_probability", "event_probability_lower", "event_probability_upper",
              "event_rate", "event_rate_lower", "event_rate_upper", "rate_constancy_p_value")


def cell_seed(seed, k) -> int:
    """The seed of the realisations of cell ``k``."""
    return int(np.random.SeedSequence([int(seed), int(k)]).generate_state(1, np.uint32)[0])


def compute_cell(spec, k) -> dict:
    """The realisation arrays of cell ``k`` (``spec`` carries everything: it runs on any worker)."""
    d = spec["diagram"]
    i, j = divmod(k, d.shape[1])
    sea = SeaState(hs=float(d.hs[i]), tz=float(d.tz[j]), spectrum=d.spectrum, gamma=d.gamma)
    case = DeadShip(spec["ship"], sea, wind=spec["wind"], alpha0=spec["alpha0"], inertia=spec["inertia"])
    ds = run(case, exposure=spec["exposure"], realisations=spec["realisations"], seed=cell_seed(spec["seed"], k),
             angles=spec["angles"], capsize_angle=spec["capsize_angle"], n_components=spec["n_components"],
             **spec["run_options"])
    return {n: ds[n].values for n in NAMES}


def _wave_moment_digest(ship) -> str:
    """A digest of the hull's F4 table a model carries ('' for none), so a store knows the wave moment."""
    import hashlib

    table = getattr(ship, "wave_moment", None)
    if table is None or callable(table):
        return ""
    parts = (table.omega, table.heading, table.f4, np.array([table.total_inertia]))
    return hashlib.sha256(b"".join(np.ascontiguousarray(x).tobytes() for x in parts)).hexdigest()[:16]


def _config(spec):
    d = spec["diagram"]
    return {"hs": d.hs.tolist(), "tz": d.tz.tolist(), "probability": d.probability.tolist(), "spectrum": d.spectrum,
            "gamma": d.gamma, "ship": repr(getattr(spec["ship"], "model", spec["ship"])), "wind": repr(spec["wind"]),
            "wave_moment": _wave_moment_digest(spec["ship"]), "alpha0": spec["alpha0"], "inertia": spec["inertia"], "exposure": spec["exposure"],
            "realisations": spec["realisations"], "seed": spec["seed"], "angles": np.asarray(spec["angles"]).tolist(),
            "capsize_angle": repr(spec["capsize_angle"]), "n_components": spec["n_components"],
            "run_options": repr(sorted(spec["run_options"].items()))}


def assess(ship, diagram: ScatterDiagram, *, exposure, realisations, seed=0, wind=None, alpha0=1.0, inertia=None,
           angles=None, capsize_angle=None, n_components=None, level=0.95, store=None, overwrite=False,
           scheduler=None, on_cell=None, **run_options) -> xr.Dataset:
    """Probabilities of capsize and of exceeding each angle within ``exposure``, per sea state and long-term.

    Parameters
    ----------
    ship : RollModel or HullRollModel
    diagram : ScatterDiagram
    exposure : float
        Exposure time [s] in each sea state.
    realisations : int
        Realisations per sea state.
    seed : int
    wind, alpha0, inertia
        As for :class:`DeadShip` (the same wind in every sea state).
    angles, capsize_angle, n_components, run_options
        As for :func:`shiproll.seaway.run`.
    level : float
        Confidence level.
    store : str or Path, optional
        A Zarr folder that keeps every finished sea state; a rerun resumes.
    overwrite : bool
        Start the store again.
    scheduler : str or distributed.Client, optional
        Run the sea states on a dask cluster.
    on_cell : callable, optional
        Called with the index of each cell as it finishes (progress; an exception stops the run, the
        store keeps what was finished).

    Returns
    -------
    xarray.Dataset
        Over ``hs, tz`` (``angle``): the per-sea-state statistics of :func:`event_statistics` (``capsize_``
        prefixed for capsize) and ``long_term_*``: ``sum p_c x_c`` of probability, bounds and rate.

    Examples
    --------
    >>> import shiproll as sr
    >>> d = sr.seaway.ScatterDiagram(hs=[1.0, 2.0], tz=[6.0], probability=[[0.7], [0.3]])
    >>> ds = sr.seaway.assess(sr.RollModel(1.0, zeta=0.1), d, exposure=120.0, realisations=4, angles=[0.05],
    ...                       n_components=16)
    >>> ds.long_term_probability.dims
    ('angle',)
    """
    from ..stores.cluster import check_scheduler, run_on_cluster

    if not isinstance(diagram, ScatterDiagram):
        raise TypeError(f"diagram must be a shiproll.seaway.ScatterDiagram, got {type(diagram).__name__}")
    T = check_exposure(exposure)
    R = count("realisations", realisations)
    check_scheduler(scheduler)
    model = getattr(ship, "model", ship)
    from ..simulate import capsize_limits

    hi, lo = capsize_limits(model, capsize_angle)
    ang = _angles(angles, min(hi, -lo))
    spec = dict(diagram=diagram, ship=ship, wind=wind, alpha0=float(alpha0), inertia=inertia, exposure=T,
                realisations=R, seed=int(seed), angles=ang, capsize_angle=capsize_angle,
                n_components=None if n_components is None else int(n_components), run_options=dict(run_options))
    DeadShip(ship, SeaState(hs=float(diagram.hs[0]), tz=float(diagram.tz[0])), wind=wind, alpha0=alpha0,
             inertia=inertia)  # refuse bad ship or wind input before any work
    cells = [k for k, (_, _, p) in enumerate(diagram.cells()) if p > 0.0]
    results = {}
    sink = None if store is None else CellStore(store, diagram.shape, R, ang.size, _config(spec), overwrite)
    try:
        todo = []
        for k in cells:
            if sink is not None and sink.cell_ok(k):
                results[k] = sink.read(k)
            else:
                todo.append(k)

        def finished(k, arrays):
            results[k] = arrays
            if sink is not None:
                sink.write(k, arrays)
            if on_cell is not None:
                on_cell(k)

        if scheduler is not None and todo:
            run_on_cluster(spec, todo, scheduler, finished, compute_cell)
        else:
            for k in todo:
                finished(k, compute_cell(spec, k))
    finally:
        if sink is not None:
            sink.close()
    return _dataset(diagram, ang, results, T, level, spec)


def _dataset(diagram, ang, results, T, level, spec):
    m, n = diagram.shape
    A = ang.size
    names = ("event_count", "realisations_used", "event_probability", "event_probability_lower",
             "event_probability_upper", "event_rate", "event_rate_lower", "event_rate_upper", "rate_constancy_p_value",
             "mean_first_passage_time")
    per = {nm: np.full((m, n, A), np.nan) for nm in names}
    cap = {nm: np.full((m, n), np.nan) for nm in names}
    for k, arr in results.items():
        i, j = divmod(k, n)
        keep = np.asarray(arr["warmup_capsized"]) == 0
        for a in range(A):
            st = event_statistics(np.asarray(arr["first_passage_time"])[keep, a], T, level)
            for nm in names:
                per[nm][i, j, a] = st[nm]
        st = event_statistics(np.asarray(arr["capsize_time"])[keep], T, level)
        for nm in names:
            cap[nm][i, j] = st[nm]
    p = diagram.probability
    data = {}
    for nm in names:
        data[nm] = (("hs", "tz", "angle"), per[nm], attrs(nm))
        a = attrs(nm)
        data[f"capsize_{nm}"] = (("hs", "tz"), cap[nm], {**a, "long_name": "capsize: " + a["long_name"]})
    for prefix, src, dims in (("", per, ("angle",)), ("capsize_", cap, ())):
        lt = long_term({k: src[k] for k in ("event_probability", "event_probability_lower", "event_probability_upper",
                                            "event_rate")}, p)
        for key, row in (("event_probability", "long_term_probability"),
                         ("event_probability_lower", "long_term_probability_lower"),
                         ("event_probability_upper", "long_term_probability_upper"),
                         ("event_rate", "long_term_rate")):
            a = attrs(row)
            data[f"{prefix}{row}"] = (dims, lt[key], {**a, "long_name": ("capsize: " if prefix else "") + a["long_name"]})
        rate = data[f"{prefix}long_term_rate"][1]
        a = attrs("long_term_rate_probability")
        data[f"{prefix}long_term_rate_probability"] = (dims, probability_in(rate, T),
                                                       {**a, "long_name": ("capsize: " if prefix else "") + a["long_name"]})
    data["sea_state_probability"] = (("hs", "tz"), p, attrs("sea_state_probability"))
    coords = {"hs": ("hs", diagram.hs, attrs("significant_wave_height")),
              "tz": ("tz", diagram.tz, attrs("zero_crossing_period")),
              "angle": ("angle", ang, attrs("exceedance_angle"))}
    return xr.Dataset(data, coords=coords, attrs={
        "exposure": T, "realisations": spec["realisations"], "seed": spec["seed"], "confidence_level": level,
        "spectrum": diagram.spectrum, "gamma": diagram.gamma,
        "n_components": "converged for each sea state" if spec["n_components"] is None else spec["n_components"],
        "note": "long_term_* = sum over sea states of probability x short-term value; the bounds are sums of the "
                "sea states' exact bounds (conservative, not a joint interval); sea states of probability 0 are "
                "not simulated (NaN)"})
