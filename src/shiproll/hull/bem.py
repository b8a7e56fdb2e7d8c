"""Roll radiation and wave excitation by Capytaine (SPEC 13): A44, B44 and F4 about G, cached to NetCDF.

Conventions: Capytaine's, ``exp(-i omega t)`` in time, unit wave amplitude, deep water. The wave heading is
the direction the waves travel to, measured from +x (forward) towards +y (port): 0 following seas,
``pi/2`` beam seas coming from starboard. The roll axis is the x-axis through G = (LCB, 0, KG).
A lid in the waterplane (slightly below it) removes the irregular frequencies of the interior.
Zero forward speed: no speed correction is applied here (Ikeda's wave term carries its own).
"""

from __future__ import annotations

import hashlib
import json
import math
import os
from pathlib import Path

import numpy as np

from .._metadata import attrs
from .._validation import finite_array, positive_float
from ..constants import G

CACHE_VERSION = 1


def _capytaine():
    try:
        import capytaine as cpt
    except ImportError:
        raise ImportError("radiation needs Capytaine: pip install 'shiproll[hull]'") from None
    return cpt


def default_cache_dir() -> Path:
    """``$SHIPROLL_CACHE/bem`` or ``~/.cache/shiproll/bem``."""
    root = os.environ.get("SHIPROLL_CACHE")
    return Path(root) / "bem" if root else Path.home() / ".cache" / "shiproll" / "bem"


def default_threads() -> int:
    """Threads for the BEM: ``OMP_NUM_THREADS`` if set, else the cores this process may use."""
    env = os.environ.get("OMP_NUM_THREADS")
    if env and env.isdigit() and int(env) > 0:
        return int(env)
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # pragma: no cover - not Linux
        return max(1, os.cpu_count() or 1)


def body(hull, *, kg, draught=None, lid=True):
    """The immersed Capytaine body of the hull with its roll dof about G, waterline at z = 0.

    Returns
    -------
    (capytaine.FloatingBody, dict of the set-up: draught, G in hull axes, panel counts)
    """
    cpt = _capytaine()
    T = hull._resolve_draught(draught, None, 1025.0)
    from . import hydrostatics as hs

    up = hs.upright(hull.triangle_vertices, T)
    xg = float(up["centroid"][0])
    mesh = hull.to_capytaine().translated((0.0, 0.0, -T)).immersed_part()
    g_point = (xg, 0.0, float(kg) - T)
    lid_mesh = mesh.generate_lid(z=-0.01 * T) if lid else None
    b = cpt.FloatingBody(mesh=mesh, lid_mesh=lid_mesh, dofs=cpt.rigid_body_dofs(rotation_center=g_point),
                         center_of_mass=g_point, name=hull.name).with_only_dofs(["Roll"])
    info = dict(draught=T, xg=xg, kg=float(kg), panels=int(mesh.nb_faces),
                lid_panels=int(lid_mesh.nb_faces) if lid_mesh is not None else 0)
    return b, info


def _key(hull, omegas, headings, kg, draught, lid, rho, g):
    cpt = _capytaine()
    h = hashlib.sha256()
    h.update(hull.digest().encode())
    h.update(np.round(np.asarray(omegas, float), 12).tobytes())
    h.update(np.round(np.asarray(headings, float), 12).tobytes())
    h.update(json.dumps([CACHE_VERSION, round(float(kg), 12), round(float(draught), 12), bool(lid), float(rho),
                         float(g), cpt.__version__]).encode())
    return h.hexdigest()[:24]


def _to_file(ds, path):
    out = ds.copy()
    for name in [v for v in ds.data_vars if np.iscomplexobj(ds[v])]:
        out[name + "_real"] = ds[name].real.assign_attrs(ds[name].attrs)
        out[name + "_imag"] = ds[name].imag.assign_attrs(ds[name].attrs)
        out = out.drop_vars(name)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".tmp")
    out.to_netcdf(tmp, engine="h5netcdf")
    tmp.replace(path)


def _from_file(path):
    import xarray as xr

    with xr.open_dataset(path, engine="h5netcdf") as f:
        ds = f.load()
    for name in [v[:-5] for v in ds.data_vars if v.endswith("_real")]:
        ds[name] = (ds[name + "_real"] + 1j * ds[name + "_imag"]).assign_attrs(ds[name + "_real"].attrs)
        ds = ds.drop_vars([name + "_real", name + "_imag"])
    ds.attrs["from_cache"] = 1
    return ds


def radiation(hull, omegas, *, kg, draught=None, heading=math.pi / 2, lid=True, rho=1025.0, g=G,
              excitation=True, cache=True, cache_dir=None, n_threads=None, progress=True):
    """Roll added inertia, radiation damping and wave excitation moment about G by Capytaine.

    Parameters
    ----------
    hull : Hull
    omegas : array_like
        Wave frequencies [rad/s], positive.
    kg : float
        Height of G above the keel [m]; the roll axis passes through G = (LCB, 0, KG).
    draught : float, optional
        Draught [m]; default the hull's design draught.
    heading : float or array_like
        Wave heading(s) [rad]: direction of travel from +x towards +y (``pi/2``: beam seas from starboard).
    lid : bool
        Add a lid in the waterplane against irregular frequencies.
    excitation : bool
        Also solve the diffraction problems for F4 (False: radiation only, about half the work).
    rho, g : float
        Water density [kg/m^3] and gravity [m/s^2].
    cache : bool
        Keep the result in a NetCDF file keyed by a hash of mesh, frequencies and options; a second
        call with the same inputs reads it back and solves nothing.
    cache_dir : path, optional
        Default :func:`default_cache_dir`.
    n_threads : int, optional
        Threads of the BEM solver; default :func:`default_threads`.
    progress : bool
        A progress bar over the frequencies.

    Returns
    -------
    xarray.Dataset
        Over ``omega`` (and ``wave_heading``): ``added_inertia`` A44 [kg m^2], ``radiation_damping`` B44
        [N m s], ``excitation_moment`` F4 (complex, [N m/m]), its ``_amplitude`` and ``_phase``,
        ``froude_krylov_moment``. Attributes: ``panels``, ``lid_panels``, ``draught``, ``kg``, ``from_cache``.

    Examples
    --------
    >>> from shiproll.hull import Hull, radiation  # doctest: +SKIP
    >>> ds = radiation(Hull.box(10, 4, 3, draught=1.0), [0.5, 1.0, 2.0], kg=1.0)  # doctest: +SKIP
    """
    import xarray as xr

    cpt = _capytaine()
    omegas = finite_array("omegas", np.atleast_1d(omegas))
    if np.any(omegas <= 0):
        raise ValueError(f"omegas must be positive [rad/s], got {omegas.min():g}; drop zero and negative frequencies")
    if np.unique(omegas).size != omegas.size:
        raise ValueError("omegas has repeated frequencies; give each frequency once")
    headings = finite_array("heading", np.atleast_1d(heading))
    if np.any(np.abs(headings) > 2 * math.pi + 1e-9):
        raise ValueError(f"heading {headings.max():g} looks like degrees; pass it in radians (np.radians(...))")
    kg = positive_float("kg", kg)
    T = hull._resolve_draught(draught, None, rho)
    if not excitation:
        headings = np.array([])
    key = _key(hull, omegas, headings, kg, T, lid, rho, g)
    path = Path(cache_dir) if cache_dir is not None else default_cache_dir()
    path = path / f"roll_{key}.nc"
    if cache and path.is_file():
        return _from_file(path)
    b, info = body(hull, kg=kg, draught=T, lid=lid)
    solver = cpt.BEMSolver()
    n_threads = default_threads() if n_threads is None else int(n_threads)
    try:
        import threadpoolctl  # noqa: F401 - Capytaine needs it to honour n_threads

        thread_kw = dict(n_threads=n_threads)
    except ImportError:
        thread_kw = {}
    results = []
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn

    with Progress(TextColumn("BEM roll {task.fields[omega]:>7.3f} rad/s"), BarColumn(), MofNCompleteColumn(),
                  TimeRemainingColumn(), disable=not progress, transient=True) as bar:
        task = bar.add_task("bem", total=omegas.size, omega=omegas[0])
        for w in omegas:
            bar.update(task, omega=w)
            problems = [cpt.RadiationProblem(body=b, radiating_dof="Roll", omega=float(w), rho=rho, g=g)]
            problems += [cpt.DiffractionProblem(body=b, wave_direction=float(h), omega=float(w), rho=rho, g=g)
                         for h in headings]
            results += solver.solve_all(problems, progress_bar=False, **thread_kw)
            bar.advance(task)
    raw = cpt.assemble_dataset(results)
    a44 = raw["added_mass"].sel(influenced_dof="Roll", radiating_dof="Roll").values
    b44 = raw["radiation_damping"].sel(influenced_dof="Roll", radiating_dof="Roll").values
    if headings.size:
        f4 = raw["excitation_force"].sel(influenced_dof="Roll").values  # (omega, wave_direction)
        fk = raw["Froude_Krylov_force"].sel(influenced_dof="Roll").values
    else:
        f4 = fk = np.zeros((omegas.size, 0), complex)
    order = np.argsort(omegas)
    if not np.allclose(raw.omega.values, omegas[order]):
        raise RuntimeError("Capytaine returned other frequencies than asked; report this")
    inv = np.argsort(order)
    a44, b44, f4, fk = a44[inv], b44[inv], f4[inv], fk[inv]
    dirs = raw.wave_direction.values if headings.size else np.array([])
    pick = [int(np.argmin(np.abs(dirs - h))) for h in headings]
    f4, fk = f4[:, pick], fk[:, pick]
    ds = xr.Dataset(
        {"added_inertia": ("omega", a44, attrs("added_inertia")),
         "radiation_damping": ("omega", b44, attrs("radiation_damping")),
         "excitation_moment": (("omega", "wave_heading"), f4, attrs("excitation_moment")),
         "excitation_moment_amplitude": (("omega", "wave_heading"), np.abs(f4), attrs("excitation_moment_amplitude")),
         "excitation_moment_phase": (("omega", "wave_heading"), np.angle(f4), attrs("excitation_moment_phase")),
         "froude_krylov_moment": (("omega", "wave_heading"), fk, attrs("froude_krylov_moment"))},
        coords={"omega": ("omega", omegas, attrs("omega")),
                "wave_heading": ("wave_heading", headings, attrs("wave_heading"))},
    )
    ds.attrs.update(info, rho=rho, g=g, lid=int(lid), hull=hull.name, capytaine_version=cpt.__version__,
                    n_threads=n_threads, cache_key=key, from_cache=0,
                    phase_convention="exp(-i omega t), unit wave amplitude, Capytaine's")
    if cache:
        _to_file(ds, path)
    return ds


def haskind_damping(ds, rho=None, g=None):
    """B44 from the excitation moment over all headings by the Haskind relation (deep water) [N m s].

    ``B44 = omega^3 / (4 pi rho g^3) int_0^{2 pi} |F4(beta)|^2 d beta``; ``ds`` must hold headings evenly
    spread over the full circle (the integral is the periodic trapezoidal rule).
    """
    rho = ds.attrs["rho"] if rho is None else rho
    g = ds.attrs["g"] if g is None else g
    beta = ds.wave_heading.values
    w = ds.omega.values
    f2 = np.abs(ds.excitation_moment.values) ** 2
    integral = f2.mean(axis=1) * 2 * math.pi
    return w**3 / (4 * math.pi * rho * g**3) * integral if beta.size > 2 else np.full(w.shape, np.nan)


def convergence_study(hulls, omega, *, kg, ratio, draught=None, lid=True, rho=1025.0, g=G, cache=True,
                      cache_dir=None, progress=False):
    """Stern et al. (2001) mesh convergence of A44 and B44 at one frequency over three hulls.

    Parameters
    ----------
    hulls : sequence of three Hull
        Fine, medium, coarse meshes of the same hull.
    omega : float
        Frequency [rad/s].
    ratio : float
        Refinement ratio of the panel size between consecutive meshes.

    Returns
    -------
    dict: ``added_inertia``, ``radiation_damping`` -> :class:`shiproll.verification.SternResult`;
    ``panels`` -> panel counts (fine first).
    """
    from ..verification import stern

    if len(hulls) != 3:
        raise ValueError(f"a convergence study needs three meshes (fine, medium, coarse), got {len(hulls)}")
    runs = [radiation(h, [omega], kg=kg, draught=draught, lid=lid, rho=rho, g=g, cache=cache,
                      cache_dir=cache_dir, progress=progress) for h in hulls]
    out = {name: stern(*[float(r[name].values[0]) for r in runs], ratio)
           for name in ("added_inertia", "radiation_damping")}
    out["panels"] = [int(r.attrs["panels"]) for r in runs]
    return out
