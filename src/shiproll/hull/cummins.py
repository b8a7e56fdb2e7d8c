"""Cummins' equations from a hull and its loading condition: the coupled time-domain model of the ship.

The boundary-element solver (Capytaine) gives ``A(w)``, ``B(w)`` and the wave excitation of the free dofs on a
frequency grid and ``A_inf`` at infinite frequency; the radiation memory is fitted as a state-space system
(:class:`shiproll.coupled.Memory`); the hydrostatics give the stiffness and the large-angle GZ curve; Ikeda's method
gives roll's viscous damping (linear and quadratic, no wave part: the memory carries it). The result is a
:class:`shiproll.coupled.CoupledModel` for :func:`shiproll.coupled.simulate`.
"""

from __future__ import annotations

import math

import numpy as np

from .._validation import positive_float
from ..constants import G
from .seakeeping import BEAM_SEA_DOFS, _matrix, check_dofs, hydrodynamics, hydrostatic_stiffness, mass_matrix

#: the default frequencies of the BEM solution: this many, evenly spaced over DEFAULT_BAND times sqrt(g / T)
DEFAULT_FREQUENCIES = 60
DEFAULT_BAND = (0.05, 3.0)


def infinite_frequency_added_mass(hull, *, kg, dofs, draught=None, lid=True, rho=1025.0, g=G, refine=None,
                                  omega_max=None):
    """``A_inf`` of the free dofs about G [kg, kg m, kg m^2], from Capytaine's radiation problems at infinite
    frequency (deep water), as a square array over ``dofs``.

    The matrix is symmetric in theory; a panel method's is not quite (on a coarse mesh the couplings differ by
    several per cent). It is returned as the solver gives it.

    Examples
    --------
    >>> from shiproll.hull import Hull
    >>> box = Hull.box(10.0, 4.0, 3.0, draught=1.0, n=(6, 4, 3))
    >>> a = infinite_frequency_added_mass(box, kg=1.0, dofs=("sway", "roll"), lid=False)
    >>> [f"{v:.4g}" for v in a.ravel()]          # kg, kg m, kg m, kg m^2
    ['1.008e+04', '430.1', '150.9', '3.898e+04']
    """
    from .bem import _capytaine, body

    cpt = _capytaine()
    dofs = check_dofs(dofs)
    T = hull._resolve_draught(draught, None, rho)
    b, _ = body(hull, kg=kg, draught=T, lid=lid, dofs=[d.capitalize() for d in dofs], refine=refine,
                omega_max=omega_max, g=g)
    solver = cpt.BEMSolver()
    out = np.zeros((len(dofs), len(dofs)))
    for j, d in enumerate(dofs):
        res = solver.solve(cpt.RadiationProblem(body=b, radiating_dof=d.capitalize(), omega=np.inf, rho=rho, g=g),
                           keep_details=False)
        for i, di in enumerate(dofs):
            out[i, j] = res.added_masses[di.capitalize()]
    return out


def cummins_model(hull, *, kg, kxx, kyy=None, kzz=None, free=BEAM_SEA_DOFS, draught=None, omegas=None,
                  heading=math.pi / 2, springs=None, dampers=None, damping="ikeda", roll_amplitude=(0.05, 0.35),
                  speed=0.0, bilge_keels=None, tol=None, max_order=None, fit_inf=True, rho=1025.0, g=G, nu=1.14e-6,
                  lid=True,
                  refine=None, cache=True, cache_dir=None, n_threads=None, progress=True):
    """The coupled time-domain model of a hull: Cummins' equations with nonlinear roll.

    Parameters
    ----------
    hull : Hull
    kg : float
        Height of G above the keel [m].
    kxx, kyy, kzz : float
        Dry radii of gyration about G [m] (``kyy``, ``kzz`` where pitch, yaw are free).
    free : sequence of str
        The free dofs (default sway, heave and roll; ``shiproll.coupled.DOFS`` for all six).
    draught : float, optional
        [m]; default the hull's design draught.
    omegas : array_like, optional
        BEM frequencies [rad/s] for the memory and the wave excitation; default
        ``DEFAULT_FREQUENCIES`` evenly over ``DEFAULT_BAND`` times ``sqrt(g / T)``. They must reach where the damping
        has died away.
    heading : float or array_like
        Wave headings [rad] of the excitation table (``pi/2``: beam seas from starboard).
    springs, dampers : dict or matrix, optional
        Linear springs [N/m, N m/rad] and dampers [N s/m, N m s] on the free dofs (a flume's sway springs).
    damping : {"ikeda", "none"}
        Ikeda's viscous roll damping (friction, eddy, lift, bilge keels; linear and quadratic parts fitted over
        ``roll_amplitude`` [rad] at the natural roll frequency) or potential flow alone.
    speed, bilge_keels, nu
        As in :func:`shiproll.hull.ikeda`.
    tol, max_order
        The memory fit's error and highest order per kernel (:meth:`shiproll.coupled.Memory.fit`).
    fit_inf : bool
        Let each kernel's fit correct the BEM's ``A_inf`` to the value that makes the panel method's ``A(w)``, ``B(w)``
        best fit a causal memory (``estimate_inf`` of :func:`shiproll.coupled.fit_kernel`; the corrections are in
        ``memory.report()``). False keeps Capytaine's ``A_inf`` as it is.
    rho, g, lid, refine, cache, cache_dir, n_threads, progress
        As in :func:`shiproll.hull.seakeeping.hydrodynamics`.

    Returns
    -------
    shiproll.coupled.CoupledModel
        With ``excitation`` (per unit wave amplitude) and the large-angle GZ curve; ``memory.report()`` gives the
        fit's order and errors per kernel.

    Examples
    --------
    A coarse box barge free in sway, heave and roll (44 wetted panels, 20 frequencies):

    >>> import numpy as np
    >>> from shiproll.hull import Hull, cummins_model
    >>> box = Hull.box(10.0, 4.0, 3.0, draught=1.0, n=(6, 4, 3))
    >>> m = cummins_model(box, kg=1.0, kxx=1.6, omegas=np.linspace(0.2, 2.8, 20), lid=False, cache=False,
    ...                   progress=False)
    >>> m.dofs, m.memory.order > 0, round(m.natural_roll_frequency, 3)      # rad/s
    (('sway', 'heave', 'roll'), True, 1.525)
    """
    from .rollmodel import check_bilge_keels, check_speed

    free, kg = _check(free, damping, kg)
    T = hull._resolve_draught(draught, None, rho)
    hull = hull if hull.draught == T else hull.at_draught(T)
    hyd = hull.hydrostatics(draught=T, kg=kg, rho=rho, g=g)
    mass = float(hyd.displacement)
    if omegas is None:
        omegas = np.linspace(*DEFAULT_BAND, DEFAULT_FREQUENCIES) * math.sqrt(g / T)
    omegas = np.sort(np.asarray(omegas, float))
    M = mass_matrix(mass, kxx=kxx, kyy=kyy, kzz=kzz, dofs=free).values
    C = hydrostatic_stiffness(hull, kg=kg, draught=T, rho=rho, g=g, dofs=free).values + _matrix(springs, free, "springs")
    D = _matrix(dampers, free, "dampers")
    hydro = hydrodynamics(hull, omegas, kg=kg, draught=T, heading=heading, dofs=free, lid=lid, rho=rho, g=g,
                          refine=refine, cache=cache, cache_dir=cache_dir, n_threads=n_threads, progress=progress)
    bad = ~np.isfinite(hydro.added_mass.values).all(axis=(1, 2)) | ~np.isfinite(hydro.radiation_damping.values).all(
        axis=(1, 2))
    if bad.any():
        raise ValueError(f"the BEM gave no finite coefficients at {np.round(omegas[bad], 4).tolist()} rad/s; "
                         "leave those frequencies out (omegas=)")
    a_inf = infinite_frequency_added_mass(hull, kg=kg, dofs=free, draught=T, lid=lid, rho=rho, g=g, refine=refine,
                                          omega_max=float(omegas.max()))
    model, A = _assemble(hull, hydro, free, omegas, M=M, C=C, D=D, a_inf=a_inf, displacement=mass,
                         fit=dict(tol=tol, max_order=max_order, fit_inf=fit_inf), gz=dict(draught=T, kg=kg, rho=rho),
                         g=g, name=hull.name)
    if damping == "ikeda":
        model = _with_ikeda(model, hull, _roll_frequency(model, omegas, A), roll_amplitude, 1.0,
                            dict(speed=check_speed(speed, hull.length, g), kg=kg,
                                 bilge_keels=check_bilge_keels(bilge_keels), rho=rho, nu=nu, g=g))
    return model


def _check(free, damping, kg):
    """``(free, kg)`` checked: the damping's name, each free dof once (a dof named twice is refused, not merged),
    roll among them, KG positive."""
    from ..coupled.model import check_dofs as check_free

    if damping not in ("ikeda", "none"):
        raise ValueError(f"damping={damping!r} is not known; use 'ikeda' (viscous roll damping) or 'none'")
    free = check_free(free)
    if "roll" not in free:
        raise ValueError("the coupled model carries nonlinear roll: keep roll among the free dofs")
    return free, positive_float("kg", kg)


def _assemble(hull, hydro, free, omegas, *, M, C, D, a_inf, displacement, fit, gz, g, name):
    """The coupled model of the BEM's coefficients ``hydro`` and the matrices given, its memory fitted and the hull's
    large-angle GZ curve (``gz``: the keywords of ``hull.gz_table``); returns ``(model, A)``, ``A(omega)`` the
    added mass the memory was fitted to."""
    from ..coupled import CoupledModel, Memory
    from ..coupled.memory import DEFAULT_MAX_ORDER, DEFAULT_TOLERANCE
    from ..model import GZCurve
    from .rollmodel import gz_angles

    sel = dict(influenced_dof=list(free), radiating_dof=list(free))
    # as the panel method gives them: reciprocity makes A and B symmetric only as the mesh converges, and the time
    # domain is to answer as the frequency domain on the same coefficients does
    A = hydro.added_mass.sel(**sel).transpose("omega", "influenced_dof", "radiating_dof").values
    B = hydro.radiation_damping.sel(**sel).transpose("omega", "influenced_dof", "radiating_dof").values
    memory = Memory.fit(omegas, A, B, a_inf, free, tol=DEFAULT_TOLERANCE if fit["tol"] is None else fit["tol"],
                        max_order=DEFAULT_MAX_ORDER if fit["max_order"] is None else fit["max_order"],
                        estimate_inf=bool(fit["fit_inf"]))
    gzt = hull.gz_table(gz_angles(), **gz)
    ang, gzv = gzt.heel_angle.values, gzt.gz.values.copy()
    gzv[0] = 0.0
    model = CoupledModel(free, mass=M, added_mass=a_inf + memory.correction, stiffness=C, displacement=displacement,
                         damping=D, memory=memory, gz=GZCurve(ang, gzv), excitation=hydro.excitation_force, g=g,
                         name=name)
    return model, A


def _with_ikeda(model, hull, omega, roll_amplitude, scale, ikeda):
    """The model with Ikeda's viscous roll damping at ``omega`` [rad/s]: ``B1`` added on roll-roll, ``B2`` as the
    quadratic damping (both times ``scale``: ``1 / length`` per unit length); ``ikeda`` the method's keywords."""
    from dataclasses import replace

    from .rollmodel import ikeda_damping

    amp = np.linspace(*roll_amplitude, 8) if np.size(roll_amplitude) == 2 else np.atleast_1d(roll_amplitude)
    _, b1, b2 = ikeda_damping(hull, omega, amp, 0.0, **ikeda)
    D = model.damping.copy()
    r = model.roll_index
    D[r, r] += scale * b1
    return replace(model, damping=D, roll_quadratic_damping=scale * b2)


def _roll_frequency(model, omegas, A):
    """The natural roll frequency with the added inertia at that frequency, ``I_eff`` iterated [rad/s]."""
    r = model.roll_index
    w = model.natural_roll_frequency
    for _ in range(50):
        a = np.array([[np.interp(w, omegas, A[:, i, j]) for j in range(A.shape[2])] for i in range(A.shape[1])])
        i_eff = 1.0 / np.linalg.inv(model.mass + a)[r, r]
        w_new = math.sqrt(model.displacement * model.g * model.gm / i_eff)
        if abs(w_new - w) <= 1e-8 * w_new:
            return w_new
        w = w_new
    return w


def cummins_section(short, long, *, kg, kxx, mass=None, free=BEAM_SEA_DOFS, omegas, water_depth=math.inf,
                    springs=None, dampers=None, damping="ikeda", damping_frequency=None, roll_amplitude=(0.05, 0.35),
                    tol=None, max_order=None, fit_inf=True, rho=1025.0, g=G, nu=1.14e-6, lid=False, cache=True,
                    cache_dir=None, n_threads=None, progress=True):
    """The coupled time-domain model of a 2-D section per unit length, from two prisms of it.

    Capytaine solves both prisms (``short`` and ``long``, the same section at two lengths); the difference over the
    length added is the section's (:func:`shiproll.hull.seakeeping.per_unit_length`: the ends cancel), for
    ``A(w)``, ``B(w)``, the wave excitation and ``A_inf`` alike. The memory is fitted to the coefficients per unit
    length (:meth:`shiproll.coupled.Memory.fit`); stiffness, GZ curve, displacement and Ikeda's viscous roll damping
    are the section's, per metre. A section spanning a flume (a 2-D experiment) is modelled this way.

    Parameters
    ----------
    short, long : Hull
        Prisms of the section, ``long`` the longer [m].
    kg, kxx : float
        Height of G above the keel and the dry roll radius of gyration about G [m].
    mass : array_like, optional
        Rigid-body mass matrix per unit length over ``free`` [kg/m, kg m/m, kg m^2/m] (a model's own mass, extra
        mass moving in one dof); default the section's displacement with ``kxx``.
    free : sequence of str
        The free dofs (default sway, heave and roll).
    omegas : array_like
        BEM frequencies [rad/s] for the memory and the wave excitation.
    water_depth : float
        [m]; ``inf`` for deep water (``A_inf`` is taken in deep water).
    springs, dampers : dict or matrix, optional
        Linear springs [N/m/m, N m/rad/m] and dampers [N s/m/m, N m s/m] per unit length on the free dofs.
    damping : {"ikeda", "none"}
        Ikeda's viscous roll damping of the section (friction and eddy making, no wave part: the memory carries
        it), ``B1`` and ``B2`` fitted over ``roll_amplitude`` [rad] at ``damping_frequency`` [rad/s] (default the
        natural roll frequency), or potential flow alone.
    tol, max_order, fit_inf, rho, g, nu, lid, cache, cache_dir, n_threads, progress
        As in :func:`cummins_model`.

    Returns
    -------
    shiproll.coupled.CoupledModel
        Per unit length, with ``excitation`` (per unit wave amplitude and length).

    Examples
    --------
    A rectangle 4 m wide, 1 m deep, from prisms 4 m and 8 m long (a coarse mesh, 14 frequencies):

    >>> import numpy as np
    >>> from shiproll.hull import Hull
    >>> from shiproll.hull.cummins import cummins_section
    >>> a, b = (Hull.box(L, 4.0, 3.0, draught=1.0, n=(int(L), 4, 3)) for L in (4.0, 8.0))
    >>> m = cummins_section(a, b, kg=1.0, kxx=1.6, omegas=np.linspace(0.3, 3.0, 14), cache=False, progress=False)
    >>> m.dofs, round(m.displacement, 1), round(m.natural_roll_frequency, 3)     # kg/m, rad/s
    (('sway', 'heave', 'roll'), 4100.0, 1.515)
    """
    from .seakeeping import per_unit_length

    free, kg = _check(free, damping, kg)
    l1, l2 = float(short.length), float(long.length)
    if not l2 > l1:
        raise ValueError(f"the long prism ({l2:g} m) must be longer than the short one ({l1:g} m)")
    omegas = np.sort(np.asarray(omegas, float))
    common = dict(kg=kg, dofs=free, lid=lid, rho=rho, g=g, water_depth=water_depth, cache=cache, cache_dir=cache_dir,
                  n_threads=n_threads, progress=progress)
    hydro = per_unit_length(hydrodynamics(short, omegas, **common), hydrodynamics(long, omegas, **common), l1, l2)
    inf = [infinite_frequency_added_mass(h, kg=kg, dofs=free, lid=lid, rho=rho, g=g, omega_max=float(omegas.max()))
           for h in (short, long)]
    a_inf = (inf[1] - inf[0]) / (l2 - l1)
    hyd = short.hydrostatics(kg=kg, rho=rho, g=g)
    displacement = float(hyd.displacement) / l1
    M = (mass_matrix(displacement, kxx=kxx, dofs=free).values if mass is None
         else _matrix(mass, free, "mass"))
    C = hydrostatic_stiffness(short, kg=kg, rho=rho, g=g, dofs=free).values / l1 + _matrix(springs, free, "springs")
    D = _matrix(dampers, free, "dampers")
    model, A = _assemble(short, hydro, free, omegas, M=M, C=C, D=D, a_inf=a_inf, displacement=displacement,
                         fit=dict(tol=tol, max_order=max_order, fit_inf=fit_inf), gz=dict(kg=kg, rho=rho), g=g,
                         name=f"{short.name} per unit length")
    if damping == "ikeda":
        w = _roll_frequency(model, omegas, A) if damping_frequency is None else positive_float(
            "damping_frequency", damping_frequency)
        model = _with_ikeda(model, short, w, roll_amplitude, 1.0 / l1, dict(speed=0.0, kg=kg, rho=rho, nu=nu, g=g))
    return model
