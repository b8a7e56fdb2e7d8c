"""Coupled linear seakeeping of a hull in the frequency domain: response amplitude operators about G.

A free-floating hull has six rigid-body degrees of freedom about its centre of gravity G,
``x = (surge, sway, heave, roll, pitch, yaw)``. In a regular wave of amplitude ``A`` and frequency ``omega``
the complex amplitudes ``X`` (Capytaine's convention: ``x(t) = Re(X exp(-i omega t))``, the wave crest at G at
``t = 0``) solve

    [-omega^2 (M + A(omega)) - i omega (B(omega) + B_d + B_visc) + C + K] X = A F(omega, beta)

with ``M`` the rigid-body mass matrix (displacement, radii of gyration), ``A``, ``B`` and ``F`` the added mass,
radiation damping and wave excitation of the boundary-element solver (Capytaine), ``C`` the hydrostatic
stiffness, ``K`` and ``B_d`` linear springs and dampers of the user (moorings, a flume's sway springs) and
``B_visc`` Ikeda's viscous roll damping made equivalent-linear at the roll amplitude of the response, found
for each wave by a bracketed root search. Dofs that are held are removed from the system.

References: Newman, J.N. (1977) *Marine Hydrodynamics*, MIT Press, ch. 6 (the equations of motion, Haskind's
relation); Ikeda, Himeno & Tanaka (1978), Report 00405, Univ. of Osaka Prefecture (viscous roll damping).
"""

from __future__ import annotations

import math
import warnings

import numpy as np

from .._metadata import attrs
from .._validation import nonnegative_float, positive_float
from ..constants import G

#: the six rigid-body dofs about G, in order
DOFS = ("surge", "sway", "heave", "roll", "pitch", "yaw")
#: the dofs of a ship in beam seas (surge, pitch and yaw decouple from them for a hull symmetric about y = 0)
BEAM_SEA_DOFS = ("sway", "heave", "roll")
#: wave slope ``k A`` of the waves whose roll amplitude sets the viscous damping where no amplitude is given
DEFAULT_WAVE_SLOPE = 0.05
_CPT = {d: d.capitalize() for d in DOFS}


def check_dofs(dofs, name="dofs") -> tuple:
    """Dof names in the order of :data:`DOFS` (lower case; Capytaine's capitalised names are accepted)."""
    if isinstance(dofs, str):
        dofs = (dofs,)
    out = []
    for d in dofs:
        key = str(d).lower()
        if key not in DOFS:
            raise ValueError(f"{name}: {d!r} is not a rigid-body dof; use some of {', '.join(DOFS)}")
        out.append(key)
    if not out:
        raise ValueError(f"{name} is empty; keep at least one of {', '.join(DOFS)} free")
    return tuple(d for d in DOFS if d in out)


def _free_system(hydro, free, mass, stiffness, springs, dampers):
    """The free dofs' ``A``, ``B`` (omega, dof, dof), ``F`` (omega, heading, dof) from the BEM and ``M``, ``C``
    (stiffness plus springs), ``D`` (dampers) as matrices over them."""
    sel = dict(influenced_dof=list(free), radiating_dof=list(free))
    A = hydro.added_mass.sel(**sel).transpose("omega", "influenced_dof", "radiating_dof").values
    B = hydro.radiation_damping.sel(**sel).transpose("omega", "influenced_dof", "radiating_dof").values
    F = hydro.excitation_force.sel(influenced_dof=list(free)).transpose("omega", "wave_heading", "influenced_dof").values
    C = _matrix(stiffness, free, "stiffness") + _matrix(springs, free, "springs")
    return A, B, F, _matrix(mass, free, "mass"), C, _matrix(dampers, free, "dampers")


def _matrix(values, dofs, name):
    """A (n, n) matrix over ``dofs`` from None, a {dof: value} dict (diagonal), or a square array / DataArray."""
    n = len(dofs)
    out = np.zeros((n, n))
    if values is None:
        return out
    if isinstance(values, dict):
        for d, v in values.items():
            key = check_dofs([d], name)[0]
            if key not in dofs:
                raise ValueError(f"{name} acts on {key}, which is not free here; free it or drop that entry")
            out[dofs.index(key), dofs.index(key)] = nonnegative_float(f"{name}[{key}]", v)
        return out
    if hasattr(values, "dims") and "influenced_dof" in values.dims:
        return values.sel(influenced_dof=list(dofs), radiating_dof=list(dofs)).values.astype(float)
    arr = np.asarray(values, float)
    if arr.shape != (n, n):
        raise ValueError(f"{name} must be a {{dof: value}} dict or a {n} x {n} matrix over {', '.join(dofs)}; "
                         f"got shape {arr.shape}")
    return arr


def _dof_array(mat, dofs, name):
    import xarray as xr

    return xr.DataArray(mat, dims=("influenced_dof", "radiating_dof"),
                        coords={"influenced_dof": list(dofs), "radiating_dof": list(dofs)}, name=name, attrs=attrs(name))


# ---------------------------------------------------------------------------------------------- potential flow
def hydrodynamics(hull, omegas, *, kg, draught=None, heading=math.pi / 2, dofs=DOFS, lid=True, rho=1025.0,
                  g=G, water_depth=math.inf, refine=None, cache=True, cache_dir=None, n_threads=None,
                  progress=True):
    """Added mass, radiation damping and wave excitation of the hull's rigid-body dofs about G (Capytaine).

    Parameters
    ----------
    hull : Hull
    omegas : array_like
        Wave frequencies [rad/s].
    kg : float
        Height of G above the keel [m]; rotations are about G = (LCB, 0, KG).
    draught : float, optional
        [m]; default the hull's design draught.
    heading : float or array_like
        Wave headings [rad], the direction the waves travel to from +x towards +y (``pi/2``: beam seas from
        starboard).
    dofs : sequence of str
        Dofs that radiate (the excitation is computed on these): any of :data:`DOFS`.
    lid, rho, g, refine, cache, cache_dir, n_threads, progress
        As in :func:`shiproll.hull.radiation`.
    water_depth : float
        Water depth [m]; ``inf`` for deep water.

    Returns
    -------
    xarray.Dataset
        ``added_mass`` and ``radiation_damping`` over ``omega``, ``influenced_dof``, ``radiating_dof``;
        ``excitation_force`` and ``froude_krylov_force`` (complex) over ``omega``, ``wave_heading``,
        ``influenced_dof``. Attributes: panel counts (``panels`` solved, ``mesh_panels`` before refinement,
        ``lid_panels``), ``draught``, ``kg``, ``xg``, ``rho``, ``g``, ``water_depth``, ``from_cache``.

    Examples
    --------
    A coarse box (44 wetted panels):

    >>> from shiproll.hull import Hull
    >>> box = Hull.box(10.0, 4.0, 3.0, draught=1.0, n=(6, 4, 3))
    >>> ds = hydrodynamics(box, [1.0, 2.0], kg=1.0, dofs=("sway", "roll"), lid=False, cache=False, progress=False)
    >>> ds.added_mass.dims, ds.influenced_dof.values.tolist()
    (('omega', 'influenced_dof', 'radiating_dof'), ['sway', 'roll'])
    >>> [f"{x:.4g}" for x in ds.added_mass.sel(influenced_dof="roll", radiating_dof="roll").values]   # kg m^2
    ['3.97e+04', '3.867e+04']
    >>> [f"{x:.4g}" for x in ds.added_mass.sel(influenced_dof="sway", radiating_dof="roll").values]   # kg m
    ['-865.6', '2927']
    """
    import xarray as xr

    from .bem import _capytaine, body, cache_file, cache_key, check_frequencies, from_netcdf, solve, to_netcdf

    cpt = _capytaine()
    omegas, headings = check_frequencies(omegas, heading)
    dofs = check_dofs(dofs)
    kg = positive_float("kg", kg)
    depth = math.inf if water_depth is None or not math.isfinite(float(water_depth)) else positive_float(
        "water_depth", water_depth)
    T = hull._resolve_draught(draught, None, rho)
    if math.isfinite(depth) and depth <= T:
        raise ValueError(f"water_depth={depth:g} m is not below the keel (draught {T:g} m); give the depth of the water")
    from .refine import resolve

    refine = resolve(hull, refine)
    opts = [round(kg, 12), round(float(T), 12), bool(lid), float(rho), float(g), refine, list(dofs),
            str(depth)]
    key = cache_key(hull, "coupled", omegas, headings, opts)
    path = cache_file("coupled", key, cache_dir)
    if cache and path.is_file():
        return from_netcdf(path)
    b, info = body(hull, kg=kg, draught=T, lid=lid, dofs=[_CPT[d] for d in dofs], refine=refine,
                   omega_max=float(omegas.max()), water_depth=depth, g=g)
    raw, n_threads = solve(b, omegas, headings, rho=rho, g=g, water_depth=depth, n_threads=n_threads,
                           progress=progress, label="BEM " + "+".join(dofs))
    names = [_CPT[d] for d in dofs]
    am = raw["added_mass"].sel(influenced_dof=names, radiating_dof=names).transpose("omega", "influenced_dof",
                                                                                   "radiating_dof").values
    bd = raw["radiation_damping"].sel(influenced_dof=names, radiating_dof=names).transpose(
        "omega", "influenced_dof", "radiating_dof").values
    fx = raw["excitation_force"].sel(influenced_dof=names).transpose("omega", "wave_direction", "influenced_dof").values
    fk = raw["Froude_Krylov_force"].sel(influenced_dof=names).transpose("omega", "wave_direction",
                                                                       "influenced_dof").values
    three = ("omega", "influenced_dof", "radiating_dof")
    ds = xr.Dataset(
        {"added_mass": (three, am, attrs("added_mass_matrix")),
         "radiation_damping": (three, bd, attrs("radiation_damping_matrix")),
         "excitation_force": (("omega", "wave_heading", "influenced_dof"), fx, attrs("excitation_force")),
         "froude_krylov_force": (("omega", "wave_heading", "influenced_dof"), fk, attrs("froude_krylov_force"))},
        coords={"omega": ("omega", omegas, attrs("omega")),
                "wave_heading": ("wave_heading", headings, attrs("wave_heading")),
                "influenced_dof": ("influenced_dof", list(dofs), attrs("influenced_dof")),
                "radiating_dof": ("radiating_dof", list(dofs), attrs("radiating_dof"))},
    )
    ds.attrs.update(info, rho=rho, g=g, water_depth=depth if math.isfinite(depth) else -1.0, lid=int(lid),
                    hull=hull.name, capytaine_version=cpt.__version__, n_threads=n_threads, cache_key=key,
                    from_cache=0, phase_convention="exp(-i omega t), unit wave amplitude, Capytaine's")
    if cache:
        to_netcdf(ds, path)
    return ds


def _depth(ds):
    d = float(ds.attrs.get("water_depth", -1.0))
    return d if d > 0 else math.inf


# ---------------------------------------------------------------------------------------------- rigid body
def mass_matrix(displacement, *, kxx, kyy=None, kzz=None, dofs=DOFS):
    """Rigid-body mass matrix about G [kg, kg m^2]: ``diag(m, m, m, m kxx^2, m kyy^2, m kzz^2)``.

    Parameters
    ----------
    displacement : float
        Mass [kg].
    kxx, kyy, kzz : float
        Radii of gyration about the axes through G [m]; ``kyy`` and ``kzz`` are needed only when pitch or yaw
        is among ``dofs``.
    dofs : sequence of str

    Returns
    -------
    xarray.DataArray over ``influenced_dof``, ``radiating_dof``.

    Examples
    --------
    >>> M = mass_matrix(1000.0, kxx=2.0, dofs=("sway", "roll"))
    >>> float(M.sel(influenced_dof="roll", radiating_dof="roll"))
    4000.0
    """
    dofs = check_dofs(dofs)
    m = positive_float("displacement", displacement)
    radii = {"roll": ("kxx", kxx), "pitch": ("kyy", kyy), "yaw": ("kzz", kzz)}
    diag = []
    for d in dofs:
        if d in radii:
            name, r = radii[d]
            if r is None:
                raise ValueError(f"{d} is free but {name} is not given; give the radius of gyration {name} [m]")
            diag.append(m * positive_float(name, r) ** 2)
        else:
            diag.append(m)
    return _dof_array(np.diag(diag), dofs, "mass_matrix")


def hydrostatic_stiffness(hull, *, kg, draught=None, rho=1025.0, g=G, dofs=DOFS):
    """Linear hydrostatic restoring matrix about G from the hull's exact waterplane and volume integrals.

    With ``x`` measured from G, the waterplane integrals ``S_y = int y dA``, ``S_x = int x dA``, ``I_xx = int x^2``,
    ``I_yy = int y^2``, ``I_xy = int x y dA`` and ``V`` the displaced volume (B and G on one vertical, the hull
    floating freely): ``C33 = rho g A_wp``, ``C34 = rho g S_y``, ``C35 = -rho g S_x``, ``C44 = rho g (I_yy + V (KB - KG))
    = rho g V GM``, ``C45 = -rho g I_xy``, ``C55 = rho g (I_xx + V (KB - KG)) = rho g V GM_L``; the rest are zero
    (Newman 1977, sec. 6.16).

    Returns
    -------
    xarray.DataArray over ``influenced_dof``, ``radiating_dof`` [N/m, N, N m/rad].

    Examples
    --------
    >>> from shiproll.hull import Hull
    >>> C = hydrostatic_stiffness(Hull.box(10.0, 4.0, 3.0, draught=1.0), kg=1.0, rho=1000.0, g=10.0)
    >>> round(float(C.sel(influenced_dof="roll", radiating_dof="roll")))   # rho g V GM = 1e4 * 40 * (0.5 + 4/3 - 1)
    333333
    """
    from . import hydrostatics as hs

    dofs = check_dofs(dofs)
    kg = positive_float("kg", kg)
    T = hull._resolve_draught(draught, None, rho)
    u = hs.upright(hull.triangle_vertices, T)
    vol = float(u["volume"])
    xg = float(u["centroid"][0])
    kb = float(u["centroid"][2])
    awp = float(u["area"])
    sx, sy = float(u["area_moment"][0]), float(u["area_moment"][1])
    s2 = u["area_second"]
    sx_g = sx - xg * awp                                   # int (x - xg) dA
    ixx = float(s2[0, 0]) - 2 * xg * sx + xg**2 * awp       # int (x - xg)^2 dA
    iyy = float(s2[1, 1])
    ixy = float(s2[0, 1]) - xg * sy                          # int (x - xg) y dA
    rg = rho * g
    full = np.zeros((6, 6))
    full[2, 2] = rg * awp
    full[2, 3] = full[3, 2] = rg * sy
    full[2, 4] = full[4, 2] = -rg * sx_g
    full[3, 3] = rg * (iyy + vol * (kb - kg))
    full[3, 4] = full[4, 3] = -rg * ixy
    full[4, 4] = rg * (ixx + vol * (kb - kg))
    idx = [DOFS.index(d) for d in dofs]
    return _dof_array(full[np.ix_(idx, idx)], dofs, "hydrostatic_stiffness")


# ---------------------------------------------------------------------------------------------- motions
def viscous_roll_damping(hull, *, kg, speed=0.0, bilge_keels=None, eddy_variant=None, rho=1025.0, nu=1.14e-6,
                         g=G, scale=1.0):
    """Ikeda's viscous roll damping (friction, eddy, lift, bilge keels; no wave part) as ``f(omega, phi_a)`` [N m s].

    The wave part is left out: the radiation damping of the boundary-element solver carries it. ``scale``
    multiplies the result (e.g. ``1 / length`` for coefficients per unit length).

    Examples
    --------
    >>> import numpy as np
    >>> from shiproll.hull.damping import Sections
    >>> sec = Sections(x=np.linspace(0, 1, 5), beam=np.full(5, 0.4), draught=np.full(5, 0.2),
    ...                area=np.full(5, 0.0789), bilge_radius=np.full(5, 0.05), length=1.0)
    >>> f = viscous_roll_damping(sec, kg=0.1, rho=1000.0, nu=1e-6)
    >>> bool(f(5.0, 0.2) > f(5.0, 0.05) > 0)
    True
    """
    from .damping import ikeda

    extra = {}
    if eddy_variant is not None:
        from .rollmodel import _eddy_variant

        extra["eddy_variant"] = _eddy_variant(eddy_variant)

    def damping(omega, phi_a):
        ds = ikeda(hull, float(omega), np.atleast_1d(float(phi_a)), kg=kg, speed=speed, bilge_keels=bilge_keels,
                   wave_damping=0.0, rho=rho, nu=nu, g=g, **extra)
        return scale * float(ds["total"].values[0])

    return damping


def solve_motions(hydro, mass, stiffness, *, free=None, springs=None, dampers=None, viscous=None,
                  wave_amplitude=None, tol=1e-6):
    """Response amplitude operators from potential-flow coefficients, mass and stiffness (linear, per wave).

    Parameters
    ----------
    hydro : xarray.Dataset
        :func:`hydrodynamics` (or coefficients per unit length, :func:`per_unit_length`).
    mass, stiffness : xarray.DataArray
        :func:`mass_matrix`, :func:`hydrostatic_stiffness` over (at least) the free dofs.
    free : sequence of str, optional
        Dofs left free (default all of ``hydro``'s); the others are held and removed.
    springs, dampers : dict or matrix, optional
        Linear springs [N/m, N m/rad] and dampers [N s/m, N m s] added to the free dofs: ``{"sway": 59.5}`` or a
        square matrix over the free dofs.
    viscous : callable, optional
        ``viscous(omega, phi_a) -> B44`` [N m s], the equivalent linear viscous roll damping at the roll amplitude
        ``phi_a`` [rad] (:func:`viscous_roll_damping`); the amplitude is found for each wave by a root search so
        that the damping and the response agree.
    wave_amplitude : float or array_like, optional
        Wave amplitude [m], one or one per frequency; default waves of slope ``k A =`` :data:`DEFAULT_WAVE_SLOPE`.
        Only the viscous damping depends on it.
    tol : float
        Relative tolerance of the roll amplitude.

    Returns
    -------
    xarray.Dataset
        ``rao`` (complex), ``rao_amplitude``, ``rao_phase`` over ``omega``, ``wave_heading``, ``dof``;
        ``roll_rao_per_slope``, ``roll_amplitude``, ``viscous_roll_damping`` over ``omega``, ``wave_heading`` (when
        roll is free); ``wave_amplitude``, ``wavenumber`` over ``omega``.
    """
    import xarray as xr
    from scipy.optimize import brentq

    from .bem import wavenumber

    all_dofs = tuple(str(d) for d in hydro.influenced_dof.values)
    free = all_dofs if free is None else check_dofs(free, "free")
    missing = [d for d in free if d not in all_dofs]
    if missing:
        raise ValueError(f"{', '.join(missing)} free but not solved by the BEM; solve hydrodynamics with these dofs")
    omegas = hydro.omega.values
    heads = hydro.wave_heading.values
    if heads.size == 0:
        raise ValueError("the coefficients hold no wave heading; solve hydrodynamics with heading=...")
    A, B, F, M, C, D = _free_system(hydro, free, mass, stiffness, springs, dampers)
    k, _ = wavenumber(omegas, float(hydro.attrs.get("g", G)), _depth(hydro))
    if wave_amplitude is None:
        amp = DEFAULT_WAVE_SLOPE / k
    else:
        amp = np.broadcast_to(np.asarray(wave_amplitude, float), omegas.shape).copy()
        if np.any(~np.isfinite(amp)) or np.any(amp <= 0):
            raise ValueError("wave_amplitude must be positive [m], one value or one per frequency")
    r = free.index("roll") if "roll" in free else None
    if viscous is not None and r is None:
        raise ValueError("viscous roll damping needs roll among the free dofs")
    X = np.zeros((omegas.size, heads.size, len(free)), complex)
    phi = np.full((omegas.size, heads.size), np.nan)
    bv = np.zeros((omegas.size, heads.size))
    for i, w in enumerate(omegas):
        Z0 = -w**2 * (M + A[i]) - 1j * w * (B[i] + D) + C

        def response(b_visc, f):
            Z = Z0.copy()
            if r is not None:
                Z[r, r] -= 1j * w * b_visc
            return np.linalg.solve(Z, f)

        for j in range(heads.size):
            f = F[i, j]
            if viscous is None:
                X[i, j] = response(0.0, f)
            else:
                def excess(p):
                    return p - amp[i] * abs(response(viscous(w, p), f)[r])

                lo = 1e-6 * max(amp[i] * k[i], 1e-12)
                with warnings.catch_warnings():
                    # the search tries amplitudes the response never reaches: only the root's warnings count
                    warnings.simplefilter("ignore", UserWarning)
                    hi = amp[i] * abs(response(viscous(w, lo), f)[r])
                    hi = min(max(hi, 2 * lo), 0.5 * math.pi)
                    if excess(hi) < 0:   # the response passes 90 degrees: linear theory does not hold there
                        p = hi
                    elif excess(lo) >= 0:
                        p = lo
                    else:
                        p = brentq(excess, lo, hi, xtol=tol * hi * 1e-3, rtol=tol)
                bv[i, j] = viscous(w, p)
                X[i, j] = response(bv[i, j], f)
            if r is not None:
                phi[i, j] = amp[i] * abs(X[i, j, r])
    dims = ("omega", "wave_heading", "dof")
    out = xr.Dataset(
        {"rao": (dims, X, attrs("rao")),
         "rao_amplitude": (dims, np.abs(X), attrs("rao_amplitude")),
         "rao_phase": (dims, -np.angle(X), attrs("rao_phase")),
         "wave_amplitude": ("omega", amp, attrs("wave_amplitude")),
         "wavenumber": ("omega", k, attrs("wavenumber"))},
        coords={"omega": ("omega", omegas, attrs("omega")),
                "wave_heading": ("wave_heading", heads, attrs("wave_heading")),
                "dof": ("dof", list(free), attrs("dof"))},
    )
    if r is not None:
        out["roll_rao_per_slope"] = (("omega", "wave_heading"), np.abs(X[..., r]) / k[:, None],
                                     attrs("roll_rao_per_slope"))
        out["roll_amplitude"] = (("omega", "wave_heading"), phi, attrs("roll_amplitude"))
        out["viscous_roll_damping"] = (("omega", "wave_heading"), bv, attrs("viscous_roll_damping"))
    keep = {k_: hydro.attrs[k_] for k_ in ("panels", "mesh_panels", "lid_panels", "refined", "draught", "kg", "rho",
                                           "g", "water_depth", "hull", "from_cache") if k_ in hydro.attrs}
    out.attrs.update(keep, free_dofs=" ".join(free), held_dofs=" ".join(d for d in DOFS if d not in free),
                     viscous_damping="Ikeda, equivalent linear at the roll amplitude" if viscous is not None else "none",
                     phase_convention="rao_phase: response cos(omega t + phase) for the wave elevation cos(omega t) at G")
    return out


def raos(hull, omegas, *, kg, kxx, kyy=None, kzz=None, draught=None, displacement=None, heading=math.pi / 2,
         free=BEAM_SEA_DOFS, springs=None, dampers=None, wave_amplitude=None, damping="ikeda", bilge_keels=None,
         eddy_variant=None, rho=1025.0, g=G, nu=1.14e-6, water_depth=math.inf, lid=True, refine=None, cache=True,
         cache_dir=None, n_threads=None, progress=True):
    """Response amplitude operators of the hull in regular waves, from the hull and its loading condition.

    Parameters
    ----------
    hull : Hull
    omegas : array_like
        Wave frequencies [rad/s] (zero forward speed: the encounter frequency).
    kg : float
        Height of G above the keel [m].
    kxx, kyy, kzz : float
        Dry radii of gyration about G [m]; ``kyy`` and ``kzz`` only when pitch or yaw is free.
    draught, displacement : float, optional
        Loading condition: draught [m] or displacement mass [kg] (default the design draught).
    heading : float or array_like
        Wave headings [rad] (direction of travel from +x towards +y; ``pi/2`` beam seas from starboard).
    free : sequence of str
        Dofs left free, default sway, heave and roll (a ship in beam seas); :data:`DOFS` for all six.
    springs, dampers : dict or matrix, optional
        Linear springs and dampers on the free dofs (moorings; a flume's springs), as in :func:`solve_motions`.
    wave_amplitude : float or array_like, optional
        Wave amplitude [m] for the viscous damping (default slope ``k A = 0.05``).
    damping : {"ikeda", "none"}
        Ikeda's viscous roll damping on top of the radiation damping, or potential flow alone.
    bilge_keels, eddy_variant, nu
        As in :func:`shiproll.hull.ikeda`.
    rho, g, water_depth, lid, refine, cache, cache_dir, n_threads, progress
        As in :func:`hydrodynamics`.

    Returns
    -------
    xarray.Dataset
        As :func:`solve_motions`, with ``mass_matrix`` and ``hydrostatic_stiffness`` added and the panel counts
        (``panels``, ``mesh_panels``) in the attributes.

    Examples
    --------
    A coarse box free in sway, heave and roll in beam seas of 2 cm amplitude (for the viscous damping):

    >>> import numpy as np
    >>> from shiproll.hull import Hull
    >>> box = Hull.box(10.0, 4.0, 3.0, draught=1.0, n=(6, 4, 3))
    >>> ds = raos(box, [0.8, 1.5, 2.0], kg=1.0, kxx=1.6, wave_amplitude=0.02, lid=False, cache=False, progress=False)
    >>> ds.dof.values.tolist()
    ['sway', 'heave', 'roll']
    >>> np.round(ds.rao_amplitude.sel(dof="roll").values.ravel(), 4)   # rad/m, resonance near 1.52 rad/s
    array([0.0679, 2.183 , 0.1288])
    """
    if damping not in ("ikeda", "none"):
        raise ValueError(f"damping={damping!r} is not known; use 'ikeda' (viscous roll damping) or 'none'")
    free = check_dofs(free, "free")
    T = hull._resolve_draught(draught, displacement, rho)
    hull = hull if hull.draught == T else hull.at_draught(T)
    kg = positive_float("kg", kg)
    hyd = hull.hydrostatics(draught=T, kg=kg, rho=rho, g=g)
    mass = float(hyd.displacement)
    M = mass_matrix(mass, kxx=kxx, kyy=kyy, kzz=kzz, dofs=free)
    C = hydrostatic_stiffness(hull, kg=kg, draught=T, rho=rho, g=g, dofs=free)
    hydro = hydrodynamics(hull, omegas, kg=kg, draught=T, heading=heading, dofs=free, lid=lid, rho=rho, g=g,
                          water_depth=water_depth, refine=refine, cache=cache, cache_dir=cache_dir,
                          n_threads=n_threads, progress=progress)
    visc = None
    if damping == "ikeda" and "roll" in free:
        visc = viscous_roll_damping(hull, kg=kg, bilge_keels=bilge_keels, eddy_variant=eddy_variant, rho=rho, nu=nu,
                                    g=g)
    out = solve_motions(hydro, M, C, free=free, springs=springs, dampers=dampers, viscous=visc,
                        wave_amplitude=wave_amplitude)
    out["mass_matrix"] = M.rename(influenced_dof="dof", radiating_dof="dof_j").assign_coords(dof_j=list(free))
    out["hydrostatic_stiffness"] = C.rename(influenced_dof="dof", radiating_dof="dof_j").assign_coords(dof_j=list(free))
    out.attrs.update(displacement=mass, gm=float(hyd.gm))
    return out


# ---------------------------------------------------------------------------------------------- 2-D and natural modes
def per_unit_length(short, long, length_short, length_long):
    """Coefficients per unit length of a long prism: the difference of two lengths over the length added.

    The ends of the two prisms contribute the same to both, so ``(long - short) / (L_long - L_short)`` is the
    coefficient of a 2-D section (a strip between the walls of a flume); accurate when both prisms are long
    against the beam and the wavelength.

    Parameters
    ----------
    short, long : xarray.Dataset
        :func:`hydrodynamics` of the same section at two lengths (same frequencies, headings, dofs).
    length_short, length_long : float
        Their lengths [m].

    Returns
    -------
    xarray.Dataset
        Same variables, per metre of length (``attrs["per_unit_length"] = 1``).
    """
    l1, l2 = positive_float("length_short", length_short), positive_float("length_long", length_long)
    if l2 <= l1:
        raise ValueError(f"length_long={l2:g} m must exceed length_short={l1:g} m")
    out = long.copy()
    for v in ("added_mass", "radiation_damping", "excitation_force", "froude_krylov_force"):
        out[v] = ((long[v] - short[v]) / (l2 - l1)).assign_attrs(long[v].attrs)
    out.attrs.update(per_unit_length=1, from_cache=int(short.attrs.get("from_cache", 0) and long.attrs.get("from_cache", 0)),
                     panels_short=short.attrs.get("panels"), panels=long.attrs.get("panels"))
    return out


def natural_frequencies(hydro, mass, stiffness, *, free=None, springs=None, tol=1e-8, max_iter=50):
    """Undamped natural frequencies of the free dofs, ``det(C + K - omega^2 (M + A(omega))) = 0``.

    ``A(omega)`` is interpolated linearly in ``hydro``'s frequencies and each mode's frequency is iterated to
    its own ``A`` (fixed point). Dofs without stiffness have no natural frequency and are left out.

    Returns
    -------
    xarray.Dataset
        ``natural_frequency`` [rad/s] and ``natural_period`` [s] per ``mode``, with the mode shapes ``mode_shape``
        over ``mode``, ``dof`` (unit largest component) and ``dominant_dof`` per mode.
    """
    import xarray as xr

    all_dofs = tuple(str(d) for d in hydro.influenced_dof.values)
    free = all_dofs if free is None else check_dofs(free, "free")
    sel = dict(influenced_dof=list(free), radiating_dof=list(free))
    A = hydro.added_mass.sel(**sel).transpose("omega", "influenced_dof", "radiating_dof").values
    w_grid = hydro.omega.values
    order = np.argsort(w_grid)
    M = _matrix(mass, free, "mass")
    C = _matrix(stiffness, free, "stiffness") + _matrix(springs, free, "springs")

    def a_at(w):
        return np.array([[np.interp(w, w_grid[order], A[order, p, q]) for q in range(len(free))]
                         for p in range(len(free))])

    import scipy.linalg

    w0 = scipy.linalg.eigh(C, M + a_at(w_grid.mean()), eigvals_only=True)
    freqs, shapes = [], []
    for mode in range(len(free)):
        if w0[mode] <= 0:
            continue
        w = math.sqrt(w0[mode])
        for _ in range(int(max_iter)):
            vals, vecs = scipy.linalg.eigh(C, M + a_at(w))
            w_new = math.sqrt(max(vals[mode], 0.0))
            done = abs(w_new - w) <= tol * max(w_new, 1e-12)
            w = w_new
            if done:
                break
        if w > 0:
            v = vecs[:, mode]
            freqs.append(w)
            shapes.append(v / v[np.argmax(np.abs(v))])
    shapes = np.array(shapes).reshape(len(freqs), len(free))
    dominant = [free[int(np.argmax(np.abs(s) * np.sqrt(np.diag(M))))] for s in shapes]
    ds = xr.Dataset({"natural_frequency": ("mode", np.array(freqs), attrs("natural_frequency")),
                     "natural_period": ("mode", 2 * math.pi / np.array(freqs), attrs("mode_natural_period")),
                     "mode_shape": (("mode", "dof"), shapes, attrs("mode_shape")),
                     "dominant_dof": ("mode", dominant, attrs("dominant_dof"))},
                    coords={"mode": ("mode", np.arange(len(freqs)), attrs("mode")),
                            "dof": ("dof", list(free), attrs("dof"))})
    return ds


# ---------------------------------------------------------------------------------------------- the roll model
def effective_roll(hydro, mass, stiffness, *, free=None, springs=None, dampers=None):
    """Roll with the other free dofs eliminated: effective added inertia, wave damping and wave moment.

    Splitting the impedance ``Z(omega)`` of the free dofs into roll ``r`` and the others ``o``, the roll response
    obeys ``(Z_rr - Z_ro Z_oo^-1 Z_or) X_r = F_r - Z_ro Z_oo^-1 F_o``: a one-dof roll equation whose added
    inertia, damping and moment carry the coupling to sway, heave, ... at each frequency. Exact in the linear
    frequency domain; the roll's own viscous damping adds to it unchanged.

    Returns
    -------
    xarray.Dataset
        ``effective_added_inertia`` [kg m^2], ``effective_radiation_damping`` [N m s] over ``omega``;
        ``effective_excitation_moment`` (complex) over ``omega``, ``wave_heading``.
    """
    import xarray as xr

    all_dofs = tuple(str(d) for d in hydro.influenced_dof.values)
    free = all_dofs if free is None else check_dofs(free, "free")
    if "roll" not in free:
        raise ValueError("the effective roll model needs roll among the free dofs")
    A, B, F, M, K, D = _free_system(hydro, free, mass, stiffness, springs, dampers)
    r = free.index("roll")
    o = [i for i in range(len(free)) if i != r]
    omegas = hydro.omega.values
    a_eff = np.empty(omegas.size)
    b_eff = np.empty(omegas.size)
    f_eff = np.empty(F.shape[:2], complex)
    for i, w in enumerate(omegas):
        Mr = M.copy()
        Mr[r, r] = 0.0                                  # the roll's own dry inertia stays out of the effective part
        Z = -w**2 * (Mr + A[i]) - 1j * w * (B[i] + D) + K
        zrr, fr = Z[r, r], F[i, :, r]
        if o:
            zoo, zro, zor = Z[np.ix_(o, o)], Z[r, o], Z[o, r]
            zrr = zrr - zro @ np.linalg.solve(zoo, zor)
            fr = fr - (zro @ np.linalg.solve(zoo, F[i][:, o].T))
        a_eff[i] = -(zrr.real - K[r, r]) / w**2
        b_eff[i] = -zrr.imag / w
        f_eff[i] = fr
    return xr.Dataset(
        {"effective_added_inertia": ("omega", a_eff, attrs("effective_added_inertia")),
         "effective_radiation_damping": ("omega", b_eff, attrs("effective_radiation_damping")),
         "effective_excitation_moment": (("omega", "wave_heading"), f_eff, attrs("effective_excitation_moment"))},
        coords={"omega": hydro.omega, "wave_heading": hydro.wave_heading},
        attrs=dict(hydro.attrs, free_dofs=" ".join(free)))


def coupled_radiation(hull, omegas, *, kg, draught=None, heading=math.pi / 2, lid=True, rho=1025.0, g=G,
                      excitation=True, cache=True, cache_dir=None, progress=True, free=BEAM_SEA_DOFS, springs=None,
                      dampers=None, kyy=None, kzz=None, water_depth=math.inf, refine=None):
    """:func:`shiproll.hull.radiation`'s Dataset with the coupling to the other free dofs folded into roll.

    ``added_inertia``, ``radiation_damping`` and ``excitation_moment`` are :func:`effective_roll`'s: the roll of a
    hull free in ``free`` (default sway, heave and roll), with ``springs`` and ``dampers`` on those dofs. The
    signature is :func:`shiproll.hull.radiation`'s, so it can stand in for it (``potential_flow`` of
    :func:`shiproll.hull.roll_model`).
    """
    import xarray as xr

    free = check_dofs(free, "free")
    if "roll" not in free:
        raise ValueError("the coupled roll model needs roll among the free dofs")
    if springs is not None and isinstance(springs, dict) and any(str(k).lower() == "roll" for k in springs):
        raise ValueError("a roll spring does not fit the one-dof roll model (its restoring is GZ); drop it")
    T = hull._resolve_draught(draught, None, rho)
    heads = heading if excitation else math.pi / 2
    hydro = hydrodynamics(hull, omegas, kg=kg, draught=T, heading=heads, dofs=free, lid=lid, rho=rho, g=g,
                          water_depth=water_depth, refine=refine, cache=cache, cache_dir=cache_dir, progress=progress)
    mass = float(hull.hydrostatics(draught=T, kg=kg, rho=rho, g=g).displacement)
    M = mass_matrix(mass, kxx=1.0, kyy=kyy, kzz=kzz, dofs=free)      # the roll inertia is not used by effective_roll
    C = hydrostatic_stiffness(hull, kg=kg, draught=T, rho=rho, g=g, dofs=free)
    eff = effective_roll(hydro, M, C, free=free, springs=springs, dampers=dampers)
    f4 = eff.effective_excitation_moment.values if excitation else np.zeros((hydro.omega.size, 0), complex)
    heads = hydro.wave_heading.values if excitation else np.array([])
    ds = xr.Dataset(
        {"added_inertia": ("omega", eff.effective_added_inertia.values, attrs("effective_added_inertia")),
         "radiation_damping": ("omega", eff.effective_radiation_damping.values, attrs("effective_radiation_damping")),
         "excitation_moment": (("omega", "wave_heading"), f4, attrs("effective_excitation_moment")),
         "excitation_moment_amplitude": (("omega", "wave_heading"), np.abs(f4), attrs("excitation_moment_amplitude")),
         "excitation_moment_phase": (("omega", "wave_heading"), np.angle(f4), attrs("excitation_moment_phase"))},
        coords={"omega": ("omega", hydro.omega.values, attrs("omega")),
                "wave_heading": ("wave_heading", heads, attrs("wave_heading"))},
        attrs=dict(hydro.attrs, free_dofs=" ".join(free)))
    return ds


def coupled_roll_model(hull, *, kg, free=BEAM_SEA_DOFS, springs=None, dampers=None, kyy=None, kzz=None,
                       water_depth=math.inf, **kwargs):
    """The roll model of a hull free in sway and heave (beam seas): a :class:`~shiproll.hull.rollmodel.HullRollModel`.

    What it approximates: the one-dof roll equation of :func:`shiproll.hull.roll_model` with the coupling to the
    other free dofs (default sway and heave; springs and dampers on them as given) folded into roll by
    :func:`effective_roll`. Its added inertia and wave damping are the coupled system's at the natural roll
    frequency, so the linear roll response equals the coupled one there; away from it the frequency dependence
    of the coupling is held at its value at ``omega_n`` (the wave moment, :meth:`HullRollModel.excitation_moment`,
    keeps its own per frequency). Sway and heave themselves are not simulated, the GZ restoring and Ikeda's
    viscous damping act on roll alone, and the effective wave moment is the linear one of a small wave.

    Parameters
    ----------
    hull : Hull
    kg : float
        [m]
    free, springs, dampers, kyy, kzz, water_depth
        As in :func:`raos`.
    **kwargs
        Everything else of :func:`shiproll.hull.roll_model` (``kxx`` or ``inertia``, ``draught``, ``damping``, ...).

    Examples
    --------
    >>> from shiproll.hull import Hull
    >>> box = Hull.box(10.0, 4.0, 3.0, draught=1.0, n=(6, 4, 3))
    >>> r = coupled_roll_model(box, kg=1.0, kxx=1.6, lid=False, cache=False)
    >>> round(r.model.omega_n, 4), f"{r.added_inertia:.4g}"   # rad/s, kg m^2 (roll alone: 1.5233, 3.948e+04)
    (1.5227, '3.959e+04')
    """
    import functools

    from .rollmodel import roll_model

    source = functools.partial(coupled_radiation, free=check_dofs(free, "free"), springs=springs, dampers=dampers,
                               kyy=kyy, kzz=kzz, water_depth=water_depth)
    return roll_model(hull, kg=kg, potential_flow=source, **kwargs)
