"""Integrity of the safe basin (Soliman & Thompson 1989; Lenci & Rega 2003) and its erosion.

The safe basin is every admissible cell that does not capsize within the time given. With distances in
``(phi [rad], phi' / omega [rad])`` and the reference safe region of the unforced, undamped system
(inside the separatrix through the angle of vanishing stability, centred at the upright):

* **GIM** (global integrity measure): safe cells over reference safe cells;
* **integrity factor** (IF): radius of the largest circle centred at the attractor that lies inside
  the safe basin, over the same radius of the reference region centred at the upright;
* **LIM** (local integrity measure): the same radius inside the attractor's own basin, normalised alike.

Radii are measured on the grid (Euclidean distance transform, cells beyond the grid count as unsafe).

Which reference? With the default (the undamped separatrix) the measures are cheap but not bounded by 1:
damping lets trajectories that start outside the undamped separatrix settle safely, so the safe basin of
a damped system can be larger than the reference (GIM and IF above 1; an output ``note`` says so).
Normalised by the safe basin of the unforced damped system on the
same grid (``reference=`` that map; :func:`erosion` does so by default) they start at 1 without forcing
and fall as the forcing erodes the basin. Every result names its reference in ``attrs["reference"]``.
Undecided cells (label -2) count as safe for GIM and IF; for LIM they are not the attractor's basin, so
when they border the circle LIM depends on the time given, and a warning says so.
"""

from __future__ import annotations

import warnings

import numpy as np
import xarray as xr

from .._validation import ShiprollWarning
from .._metadata import attrs


def _radius(mask, hp, hv, points_ij):
    """Smallest, over the given cells, distance to the nearest cell outside ``mask`` (or the grid)."""
    from scipy.ndimage import distance_transform_edt

    padded = np.pad(mask, 1, constant_values=False)
    dist = distance_transform_edt(padded, sampling=(hv, hp))[1:-1, 1:-1]
    return float(min(dist[i, j] for i, j in points_ij)) if points_ij else 0.0


def _nearest_ij(ds, angles, velocities):
    phi = ds.initial_angle.values
    dphi = ds.initial_velocity.values
    return [(int(np.abs(dphi - v).argmin()), int(np.abs(phi - a).argmin())) for a, v in zip(angles, velocities)
            if np.isfinite(a)]


def _safe(label):
    return (label != -3) & (label != -1)


REFERENCE_SEPARATRIX = ("the safe region inside the separatrix of the unforced, undamped system, centred at the "
                        "upright (a damped safe basin can be larger: values above 1 are possible)")
REFERENCE_MAP = "the safe basin of the reference map given (e.g. the unforced damped system), centred at its attractor"
DEFINITIONS = {
    "gim": "safe cells over the safe cells of the reference",
    "integrity_factor": "radius of the largest circle about the attractor inside the safe basin, over the radius "
                        "of the largest circle inside the reference",
    "lim": "radius of the largest circle about the attractor inside its own basin, over the reference radius",
    "lim_with_undecided": "LIM with the undecided cells counted as the attractor's basin (equal to lim when none "
                          "borders the circle)",
}


def integrity(ds, attractor=0, reference=None) -> xr.Dataset:
    """GIM, LIM and integrity factor of a basin map from :func:`shiproll.basins.compute`.

    Parameters
    ----------
    ds : xarray.Dataset
        A basin map.
    attractor : int
        Label of the attractor the local measures are centred at (0: the largest basin).
    reference : xarray.Dataset, optional
        Basin map on the same grid whose safe basin (centred at its attractor 0) normalises the
        measures, e.g. the unforced damped system; default the separatrix of the unforced undamped
        system (``ds.reference_safe``) centred at the upright.

    Returns
    -------
    xarray.Dataset
        Scalars ``gim``, ``lim``, ``integrity_factor``, ``safe_fraction``, ``lim_with_undecided`` (NaN for
        the local measures when the map has no such attractor), each with a ``definition``; ``attrs`` hold
        ``reference`` (a sentence naming what normalises them) and ``note`` when a measure exceeds 1 (why).

    Warns
    -----
    UserWarning
        When undecided cells (label -2) decide LIM: counting them in would give a larger LIM.

    Examples
    --------
    >>> import shiproll as sr
    >>> m = sr.RollModel.from_capsize_angle(1.0, 1.2, zeta=0.1)
    >>> ds = sr.basins.compute(m, sr.HarmonicMoment(0.05, 0.9), phi=(-1.2, 1.2, 16), dphi=(-1.2, 1.2, 16),
    ...                        periods=40)
    >>> float(sr.basins.integrity(ds).gim) > 0.8
    True
    """
    label = np.asarray(ds.label.values)
    safe = _safe(label)
    if reference is None:
        ref = np.asarray(ds.reference_safe.values).astype(bool)
        centre = _nearest_ij(ds, [0.0], [0.0])
    else:
        ref_label = np.asarray(reference.label.values)
        if ref_label.shape != label.shape:
            raise ValueError(f"reference has a {ref_label.shape} grid and ds a {label.shape} one; compute both on the same grid")
        ref = _safe(ref_label)
        centre = (_nearest_ij(reference, reference.attractor_angle.values[0], reference.attractor_velocity.values[0])
                  if reference.sizes.get("attractor", 0) else _nearest_ij(ds, [0.0], [0.0]))
    hp = float(np.diff(ds.initial_angle.values).mean())
    hv = float(np.diff(ds.initial_velocity.values).mean()) / float(ds.attrs["velocity_scale"])
    gim = safe.sum() / ref.sum() if ref.sum() else np.nan
    lim = itg = lim_u = np.nan
    if 0 <= attractor < ds.sizes.get("attractor", 0):
        pts = _nearest_ij(ds, ds.attractor_angle.values[attractor], ds.attractor_velocity.values[attractor])
        r_ref = _radius(ref, hp, hv, centre)
        if r_ref > 0:
            itg = _radius(safe, hp, hv, pts) / r_ref
            lim = _radius(label == attractor, hp, hv, pts) / r_ref
            lim_u = _radius((label == attractor) | (label == -2), hp, hv, pts) / r_ref
            if lim_u > lim * (1 + 1e-9):
                warnings.warn(f"LIM = {lim:.3g} is set by undecided cells (label -2) next to the basin of attractor "
                              f"{attractor}; counted in it would be {lim_u:.3g}: give the cells more periods",
                              ShiprollWarning, stacklevel=2)
    out = xr.Dataset({
        "gim": ((), float(gim), {**attrs("gim"), "definition": DEFINITIONS["gim"]}),
        "lim": ((), float(lim), {**attrs("lim"), "definition": DEFINITIONS["lim"]}),
        "integrity_factor": ((), float(itg), {**attrs("integrity_factor"), "definition": DEFINITIONS["integrity_factor"]}),
        "safe_fraction": ((), float(safe.sum() / max((label != -3).sum(), 1)), attrs("safe_fraction")),
        "lim_with_undecided": ((), float(lim_u), {"long_name": "LIM counting undecided cells in", "units": "1",
                                                  "definition": DEFINITIONS["lim_with_undecided"]}),
    }, attrs={"attractor": int(attractor), "reference": REFERENCE_SEPARATRIX if reference is None else REFERENCE_MAP})
    above = [n for n, v in (("GIM", gim), ("IF", itg), ("LIM", lim)) if np.isfinite(v) and v > 1.0]
    if above:
        out.attrs["note"] = (f"{' and '.join(above)} above 1: the safe basin reaches beyond the reference ("
                             + ("damping lets starts outside the undamped separatrix settle safely; normalise by "
                                "the unforced damped basin, as erosion does, for measures that start at 1)"
                                if reference is None else "the forcing enlarged it)"))
    return out


def erosion(model, excitation, barrier=None, *, scales, phi, dphi, periods=100, store=None, attractor=0,
            reference="unforced", progress=False, **options) -> xr.Dataset:
    """Integrity of the safe basin against a factor on the excitation amplitude (erosion profile).

    Parameters
    ----------
    model, excitation, barrier
        The system; the excitation's amplitudes are multiplied by each scale.
    scales : array_like
        Amplitude factors [1].
    phi, dphi, periods
        The grid and time of each basin map (see :func:`shiproll.basins.compute`).
    store : str or path, optional
        Folder for one Zarr store per scale (``scale_000.zarr``, ...), so a sweep resumes.
    attractor : int
        Attractor label the local measures are centred at.
    reference : {"unforced", "separatrix"}
        Normalise by the safe basin of the unforced (damped) system on the same grid, so the profile
        starts at 1 (Rega & Lenci), or by the separatrix of the unforced undamped system.
    **options
        Further arguments of :func:`shiproll.basins.compute` (``scheduler``, ``tile``, ...).

    Returns
    -------
    xarray.Dataset
        Over ``amplitude_scale``: ``gim``, ``lim``, ``integrity_factor``, ``safe_fraction``, and
        ``fraction`` over (``amplitude_scale``, ``outcome``).

    Examples
    --------
    >>> import shiproll as sr
    >>> m = sr.RollModel.from_capsize_angle(1.0, 1.2, zeta=0.1)
    >>> ero = sr.basins.erosion(m, sr.HarmonicMoment(0.05, 0.9), scales=[0.5, 4.0],
    ...                         phi=(-1.2, 1.2, 12), dphi=(-1.2, 1.2, 12), periods=30)
    >>> bool(ero.gim[0] >= ero.gim[1])
    True
    """
    from pathlib import Path

    from .compute import compute
    from .sweep import ScaledExcitation

    scales = np.atleast_1d(np.asarray(scales, float))
    if scales.ndim != 1 or scales.size == 0 or not np.all(np.isfinite(scales)) or np.any(scales < 0):
        raise ValueError(f"scales must be a 1-D list of amplitude factors >= 0, got {scales!r}")
    if reference not in ("unforced", "separatrix"):
        raise ValueError(f"reference must be 'unforced' or 'separatrix', got {reference!r}")

    def basin(factor, name):
        where = None if store is None else Path(store) / f"{name}.zarr"
        if where is not None:
            where.parent.mkdir(parents=True, exist_ok=True)
        return compute(model, ScaledExcitation(excitation, float(factor)), barrier, phi=phi, dphi=dphi,
                       periods=periods, store=where, progress=progress, **options)

    ref = basin(0.0, "reference_unforced") if reference == "unforced" else None
    rows, fracs = [], []
    for k, s in enumerate(scales):
        ds = basin(s, f"scale_{k:03d}")
        rows.append(integrity(ds, attractor, reference=ref))
        fracs.append(ds.fraction.load())
    out = xr.concat(rows, dim="amplitude_scale")
    frac = xr.concat(fracs, dim="amplitude_scale", join="outer", fill_value=0.0)
    out["fraction"] = frac
    out = out.assign_coords(amplitude_scale=("amplitude_scale", scales, attrs("amplitude_scale")))
    out.attrs = {"attractor": int(attractor), "periods": int(periods),
                 "reference": REFERENCE_SEPARATRIX if reference == "separatrix" else
                 "the safe basin of the unforced, damped system on the same grid, centred at its attractor"}
    return out
