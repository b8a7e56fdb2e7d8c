"""Roll radiation and wave excitation by Capytaine: A44, B44 and F4 about G, cached to NetCDF.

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
from .._validation import finite_array, positive_float, ShiprollWarning
from ..constants import G

CACHE_VERSION = 2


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


def body(hull, *, kg, draught=None, lid=True, dofs=("Roll",), refine=None, omega_max=None, water_depth=math.inf,
         g=G):
    """The immersed Capytaine body of the hull with rigid-body dofs about G, waterline at z = 0.

    Parameters
    ----------
    hull : Hull
    kg : float
        Height of G above the keel [m]; rotations are about G = (LCB, 0, KG).
    draught : float, optional
        Draught [m]; default the hull's design draught.
    lid : bool
        A lid slightly below the waterplane against irregular frequencies.
    dofs : sequence of str
        Capytaine's names of the dofs kept: ``"Surge"``, ``"Sway"``, ``"Heave"``, ``"Roll"``, ``"Pitch"``, ``"Yaw"``.
    refine : bool or None
        Subdivide wetted panels larger than :func:`shiproll.hull.refine.target_radius` (against the shortest
        wavelength at ``omega_max`` and the draught and beam); the hull itself is not changed. None (default):
        a mesh file's panels are refined, generated ones not (:func:`shiproll.hull.refine.resolve`).
    omega_max : float, optional
        Highest frequency to be solved [rad/s] (for the wavelength criterion).
    water_depth : float
        [m]; ``inf`` for deep water.

    Returns
    -------
    (capytaine.FloatingBody, dict of the set-up: draught, G in hull axes, panel counts before and after refinement)

    Examples
    --------
    >>> from shiproll.hull import Hull
    >>> b, info = body(Hull.box(10, 4, 3, draught=1.0), kg=1.0)
    >>> list(b.dofs), info["panels"], info["lid_panels"], info["refined"]   # wetted panels, lid panels
    (['Roll'], 152, 20, 0)
    """
    cpt = _capytaine()
    T = hull._resolve_draught(draught, None, 1025.0)
    from . import hydrostatics as hs
    from .refine import MAX_FACES, refine_capped, resolve, target_radius

    up = hs.upright(hull.triangle_vertices, T)
    xg = float(up["centroid"][0])

    def immersed(m):
        m = m.translated((0.0, 0.0, -T))
        return m.immersed_part(water_depth=water_depth) if math.isfinite(water_depth) else m.immersed_part()

    full = hull.to_capytaine()
    mesh = immersed(full)
    n_wet = int(mesh.nb_faces)
    radius = math.nan
    if resolve(hull, refine):
        # the whole surface is split before the waterline cut, so that the cut leaves small pieces only
        beam = float(np.ptp(mesh.vertices[:, 1])) if n_wet else 2 * T
        radius = target_radius(omega_max=omega_max, draught=T, beam=beam, g=g, water_depth=water_depth)
        wanted = radius
        v, f, radius = refine_capped(full.vertices, full.faces, radius, max_faces=MAX_FACES)
        if radius > wanted * (1 + 1e-9):
            import warnings

            lam = 8.0 * radius
            w_ok = math.sqrt(2 * math.pi * g / lam)
            warnings.warn(f"{hull.name}: BEM panels refined to at most {MAX_FACES} faces (radius {radius:.3g} m "
                          f"against the {wanted:.3g} m wanted); frequencies above about {w_ok:.3g} rad/s are "
                          "resolved with fewer than 8 panels per wavelength", ShiprollWarning, stacklevel=3)
        if len(f) != full.nb_faces:
            mesh = immersed(cpt.Mesh(v, f, name=hull.name, auto_check=False))
    g_point = (xg, 0.0, float(kg) - T)
    lid_mesh = None
    if lid:
        # lid panels as large as the hull's typical (median) panel
        lid_radius = float(np.median(mesh.faces_radiuses)) if mesh.nb_faces else None
        lid_mesh = mesh.generate_lid(z=-0.01 * T, faces_max_radius=lid_radius)
    b = cpt.FloatingBody(mesh=mesh, lid_mesh=lid_mesh, dofs=cpt.rigid_body_dofs(rotation_center=g_point),
                         center_of_mass=g_point, name=hull.name).with_only_dofs(list(dofs))
    info = dict(draught=T, xg=xg, kg=float(kg), panels=int(mesh.nb_faces), mesh_panels=n_wet,
                lid_panels=int(lid_mesh.nb_faces) if lid_mesh is not None else 0, refined=int(mesh.nb_faces != n_wet),
                target_panel_radius=radius)
    return b, info


def cache_key(hull, kind, omegas, headings, options) -> str:
    """A hash of the mesh, the frequencies and headings and every option that changes a BEM result."""
    cpt = _capytaine()
    h = hashlib.sha256()
    h.update(hull.digest().encode())
    h.update(np.round(np.asarray(omegas, float), 12).tobytes())
    h.update(np.round(np.asarray(headings, float), 12).tobytes())
    h.update(json.dumps([CACHE_VERSION, kind, cpt.__version__, options], sort_keys=True, default=str).encode())
    return h.hexdigest()[:24]


def cache_file(kind, key, cache_dir=None) -> Path:
    """The NetCDF file of a cached BEM result (``kind`` names the problem: roll, coupled)."""
    path = Path(cache_dir) if cache_dir is not None else default_cache_dir()
    return path / f"{kind}_{key}.nc"


def to_netcdf(ds, path):
    """Write a Dataset holding complex variables (as ``_real`` and ``_imag`` pairs) to NetCDF, atomically."""
    path = Path(path)
    out = ds.copy()
    for name in [v for v in ds.data_vars if np.iscomplexobj(ds[v])]:
        out[name + "_real"] = ds[name].real.assign_attrs(ds[name].attrs)
        out[name + "_imag"] = ds[name].imag.assign_attrs(ds[name].attrs)
        out = out.drop_vars(name)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".tmp")
    out.to_netcdf(tmp, engine="h5netcdf")
    tmp.replace(path)


def from_netcdf(path):
    """Read back a Dataset written by :func:`to_netcdf`; ``attrs["from_cache"]`` is set to 1."""
    import xarray as xr

    with xr.open_dataset(path, engine="h5netcdf") as f:
        ds = f.load()
    for name in [v[:-5] for v in ds.data_vars if v.endswith("_real")]:
        ds[name] = (ds[name + "_real"] + 1j * ds[name + "_imag"]).assign_attrs(ds[name + "_real"].attrs)
        ds = ds.drop_vars([name + "_real", name + "_imag"])
    ds.attrs["from_cache"] = 1
    return ds


_to_file, _from_file = to_netcdf, from_netcdf


def check_frequencies(omegas, heading):
    """Validated ``(omegas, headings)`` arrays [rad/s], [rad]."""
    omegas = finite_array("omegas", np.atleast_1d(omegas))
    if np.any(omegas <= 0):
        raise ValueError(f"omegas must be positive [rad/s], got {omegas.min():g}; drop zero and negative frequencies")
    if np.unique(omegas).size != omegas.size:
        raise ValueError("omegas has repeated frequencies; give each frequency once")
    headings = finite_array("heading", np.atleast_1d(heading))
    if np.any(np.abs(headings) > 2 * math.pi + 1e-9):
        raise ValueError(f"heading {headings.max():g} looks like degrees; pass it in radians (np.radians(...))")
    return omegas, headings


def solve(b, omegas, headings, *, rho=1025.0, g=G, water_depth=math.inf, n_threads=None, progress=True,
          label="BEM"):
    """Radiation problems of every dof of ``b`` and diffraction at each heading, frequency by frequency.

    Returns
    -------
    (xarray.Dataset, int)
        Capytaine's assembled dataset with ``omega`` in the order given and ``wave_direction`` in the order of
        ``headings``; the number of threads used.
    """
    cpt = _capytaine()
    solver = cpt.BEMSolver()
    n_threads = default_threads() if n_threads is None else int(n_threads)
    try:
        import threadpoolctl  # noqa: F401 - Capytaine needs it to honour n_threads

        thread_kw = dict(n_threads=n_threads)
    except ImportError:
        thread_kw = {}
    depth = dict(water_depth=water_depth) if math.isfinite(water_depth) else {}
    results = []
    from .._progress import progress as progress_of

    with progress_of(label, len(omegas), enabled=progress, transient=True) as bar:
        for w in omegas:
            bar.describe(f"{label} {float(w):7.3f} rad/s")
            problems = [cpt.RadiationProblem(body=b, radiating_dof=d, omega=float(w), rho=rho, g=g, **depth)
                        for d in b.dofs]
            problems += [cpt.DiffractionProblem(body=b, wave_direction=float(h), omega=float(w), rho=rho, g=g, **depth)
                         for h in headings]
            results += solver.solve_all(problems, progress_bar=False, **thread_kw)
            bar.advance()
    raw = cpt.assemble_dataset(results)
    order = np.argsort(omegas)
    if not np.allclose(raw.omega.values, omegas[order]):
        raise RuntimeError("Capytaine returned other frequencies than asked; report this")
    raw = raw.isel(omega=np.argsort(order))
    if len(headings):
        dirs = raw.wave_direction.values
        raw = raw.isel(wave_direction=[int(np.argmin(np.abs(dirs - h))) for h in headings])
    return raw, n_threads


def radiation(hull, omegas, *, kg, draught=None, heading=math.pi / 2, lid=True, rho=1025.0, g=G,
              excitation=True, refine=None, cache=True, cache_dir=None, n_threads=None, progress=True):
    """Roll added inertia, radiation damping and wave excitation moment about G by Capytaine.

    Roll alone: the hull is held in sway, heave and the other dofs while it rolls (see
    :func:`shiproll.hull.seakeeping.hydrodynamics` for the coupled dofs).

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
    refine : bool or None
        Subdivide panels too large for the highest frequency or the hull's draught and beam
        (:mod:`shiproll.hull.refine`); the counts before and after are in the attributes. None (default): a
        mesh file's panels are refined where too coarse, a hull paneled by the package is solved as built.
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
        ``froude_krylov_moment``. Attributes: ``panels`` (solved), ``mesh_panels`` (wetted panels of the hull
        before refinement), ``lid_panels``, ``draught``, ``kg``, ``from_cache``.

    Examples
    --------
    A coarse box (44 wetted panels, a second's work; a real hull needs far more):

    >>> from shiproll.hull import Hull, radiation
    >>> box = Hull.box(10.0, 4.0, 3.0, draught=1.0, n=(6, 4, 3))
    >>> ds = radiation(box, [0.5, 1.0], kg=1.0, lid=False, cache=False, progress=False)
    >>> ds.attrs["panels"], ds.added_inertia.attrs["units"]
    (44, 'kg m^2')
    >>> [f"{x:.4g}" for x in ds.added_inertia.values], [f"{x:.4g}" for x in ds.radiation_damping.values]
    (['3.951e+04', '3.97e+04'], ['1.858', '161.6'])
    >>> [f"{x:.4g}" for x in ds.excitation_moment_amplitude.sel(wave_heading=ds.wave_heading[0]).values]  # N m/m
    ['7123', '2.346e+04']
    """
    import xarray as xr

    cpt = _capytaine()
    omegas, headings = check_frequencies(omegas, heading)
    kg = positive_float("kg", kg)
    T = hull._resolve_draught(draught, None, rho)
    if not excitation:
        headings = np.array([])
    from .refine import resolve

    refine = resolve(hull, refine)
    opts = [round(float(kg), 12), round(float(T), 12), bool(lid), float(rho), float(g), refine]
    key = cache_key(hull, "roll", omegas, headings, opts)
    path = cache_file("roll", key, cache_dir)
    if cache and path.is_file():
        return from_netcdf(path)
    b, info = body(hull, kg=kg, draught=T, lid=lid, refine=refine, omega_max=float(omegas.max()), g=g)
    raw, n_threads = solve(b, omegas, headings, rho=rho, g=g, n_threads=n_threads, progress=progress,
                           label="BEM roll")
    a44 = raw["added_mass"].sel(influenced_dof="Roll", radiating_dof="Roll").values
    b44 = raw["radiation_damping"].sel(influenced_dof="Roll", radiating_dof="Roll").values
    if headings.size:
        f4 = raw["excitation_force"].sel(influenced_dof="Roll").transpose("omega", "wave_direction").values
        fk = raw["Froude_Krylov_force"].sel(influenced_dof="Roll").transpose("omega", "wave_direction").values
    else:
        f4 = fk = np.zeros((omegas.size, 0), complex)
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
        to_netcdf(ds, path)
    return ds


def wavenumber(omega, g=G, water_depth=math.inf):
    """Wavenumber ``k`` [1/m] and group velocity ``c_g`` [m/s] of linear waves (finite depth where given)."""
    from ..waves import wavelength

    w = np.atleast_1d(np.asarray(omega, float))
    k = np.array([2 * math.pi / wavelength(wi, g, water_depth) for wi in w])
    if math.isfinite(water_depth):
        kh = k * water_depth
        cg = 0.5 * w / k * (1 + np.where(kh < 20, 2 * kh / np.sinh(np.minimum(2 * kh, 700)), 0.0))
    else:
        cg = 0.5 * w / k
    return k, cg


def haskind_damping(ds, rho=None, g=None, water_depth=None):
    """Radiation damping from the excitation over all headings by the Haskind relation.

    ``B_ij = k / (8 pi rho g c_g) Re int_0^{2 pi} F_i(beta) conj(F_j(beta)) d beta`` (Newman 1962), which is
    ``omega^3 / (4 pi rho g^3) int |F4|^2 d beta`` on the diagonal in deep water. ``ds`` must hold headings evenly
    spread over the full circle (the integral is the periodic trapezoidal rule).

    Parameters
    ----------
    ds : xarray.Dataset
        :func:`radiation` (roll only: returns B44 over ``omega`` [N m s]) or
        :func:`shiproll.hull.seakeeping.hydrodynamics` (returns the matrix over ``omega``, ``influenced_dof``,
        ``radiating_dof`` as a DataArray, in N s/m, N s and N m s as the dofs are).
    rho, g, water_depth : float, optional
        Default the dataset's attributes.

    Examples
    --------
    >>> import numpy as np
    >>> from shiproll.hull import Hull, radiation
    >>> box = Hull.box(10.0, 4.0, 3.0, draught=1.0, n=(16, 8, 6))
    >>> ds = radiation(box, [1.5], kg=1.0, heading=np.linspace(0, 2 * np.pi, 24, endpoint=False), lid=False,
    ...                cache=False, progress=False)
    >>> [f"{x:.4g}" for x in haskind_damping(ds)], [f"{x:.4g}" for x in ds.radiation_damping.values]  # N m s
    (['1556'], ['1686'])

    The two agree as the mesh is refined (8 % apart on these 224 panels, 18 % on 44).
    """
    rho = ds.attrs["rho"] if rho is None else rho
    g = ds.attrs["g"] if g is None else g
    depth = ds.attrs.get("water_depth", math.inf) if water_depth is None else water_depth
    depth = math.inf if depth is None or (isinstance(depth, float) and math.isnan(depth)) or depth <= 0 else depth
    w = ds.omega.values
    if ds.wave_heading.size <= 2:
        raise ValueError("the Haskind relation needs the excitation at headings spread over the whole circle; "
                         "solve with heading=np.linspace(0, 2 * np.pi, 24, endpoint=False)")
    k, cg = wavenumber(w, g, float(depth))
    factor = k / (8 * math.pi * rho * g * cg) * 2 * math.pi
    if "excitation_moment" in ds:
        f = ds.excitation_moment.values
        return factor * (np.abs(f) ** 2).mean(axis=1)
    f = ds.excitation_force.transpose("omega", "wave_heading", "influenced_dof").values
    mat = np.einsum("whi,whj->wij", f, f.conj()).real / f.shape[1]
    import xarray as xr

    dofs = ds.influenced_dof.values
    return xr.DataArray(factor[:, None, None] * mat, dims=("omega", "influenced_dof", "radiating_dof"),
                        coords={"omega": w, "influenced_dof": dofs, "radiating_dof": dofs},
                        name="haskind_damping", attrs=attrs("radiation_damping_matrix"))


def convergence_study(hulls, omega, *, kg, ratio, draught=None, lid=True, rho=1025.0, g=G, cache=True,
                      cache_dir=None, progress=False):
    """Stern et al. (2001) mesh convergence of A44 and B44 at one frequency over three hulls.

    Parameters
    ----------
    hulls : sequence of three Hull
        Fine, medium, coarse meshes of the same hull (solved as given, without refinement).
    omega : float
        Frequency [rad/s].
    ratio : float
        Refinement ratio of the panel size between consecutive meshes.

    Returns
    -------
    dict
        ``added_inertia``, ``radiation_damping`` -> :class:`shiproll.verification.SternResult`;
        ``panels`` -> panel counts (fine first).

    Examples
    --------
    Three boxes, each with twice the panel size of the one before (coarse, a few seconds' work):

    >>> import warnings
    >>> from shiproll.hull import Hull, convergence_study
    >>> hulls = [Hull.box(10.0, 4.0, 3.0, draught=1.0, n=(4 * k, 2 * k, 2 * k)) for k in (4, 2, 1)]
    >>> with warnings.catch_warnings():   # no formal order of the BEM is given, so stern warns on U
    ...     warnings.simplefilter("ignore")
    ...     study = convergence_study(hulls, 1.0, kg=1.0, ratio=2.0, lid=False, cache=False)
    >>> study["panels"]
    [320, 104, 32]
    >>> study["added_inertia"].kind, study["radiation_damping"].kind
    ('oscillatory', 'monotonic')
    >>> round(study["radiation_damping"].order, 2)   # observed order of the damping
    1.6
    """
    from ..verification import stern

    if len(hulls) != 3:
        raise ValueError(f"a convergence study needs three meshes (fine, medium, coarse), got {len(hulls)}")
    runs = [radiation(h, [omega], kg=kg, draught=draught, lid=lid, rho=rho, g=g, refine=False, cache=cache,
                      cache_dir=cache_dir, progress=progress) for h in hulls]
    out = {name: stern(*[float(r[name].values[0]) for r in runs], ratio)
           for name in ("added_inertia", "radiation_damping")}
    out["panels"] = [int(r.attrs["panels"]) for r in runs]
    return out
