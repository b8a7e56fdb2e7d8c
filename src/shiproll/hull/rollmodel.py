"""The roll model of a hull: inertia with A44 at the natural frequency, GZ restoring, damping.

``I_total = I_dry + A44(omega_n)`` and ``omega_n^2 = Delta g GM / I_total`` are solved together by fixed-point
iteration on the BEM (one radiation solve per iterate, cached). Damping from Ikeda's component method
(``damping="ikeda"``, :mod:`shiproll.hull.damping`) with the BEM wave damping ``B44(omega_n)`` as its wave
part, or the BEM wave damping alone (``damping="bem"``). The equivalent linear damping over the amplitude
range is split into ``B1 + (8 / (3 pi)) omega phi_a B2``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .._validation import finite_float, nonnegative_float, positive_float
from ..constants import G

DEFAULT_AMPLITUDE = (math.radians(2.0), math.radians(15.0))


def gz_angles() -> np.ndarray:
    """Heel angles of the GZ table [rad]: fine near upright (so the slope is GM), then every 2.5 deg to 180."""
    return np.radians(np.concatenate([[0.0, 0.25, 0.5, 1.0, 1.5, 2.0], np.arange(2.5, 180.01, 2.5)]))


def check_speed(speed, length, g=G) -> float:
    """Forward speed [m/s], refused when its Froude number is above 0.5 (a speed in knots, most likely)."""
    from .._validation import ship_speed

    return ship_speed(speed, length, g)


def check_bilge_keels(bilge_keels):
    """Refuse negative bilge-keel dimensions; the object itself goes to the damping method unchanged."""
    if bilge_keels is None:
        return None
    items = bilge_keels if isinstance(bilge_keels, dict) else {k: getattr(bilge_keels, k) for k in
                                                               ("breadth", "length", "height") if hasattr(bilge_keels, k)}
    for key in ("breadth", "height", "length"):
        if key in items and items[key] is not None:
            v = finite_float(f"bilge keel {key}", items[key])
            if v < 0:
                raise ValueError(f"bilge keel {key}={v:g} m is negative; give the {key} of one keel as a positive length")
    return bilge_keels


@dataclass(frozen=True)
class SpeedDamping:
    """The roll damping of a hull at one forward speed (:meth:`HullRollModel.damping_at`).

    Attributes
    ----------
    speed : float
        [m/s].
    linear_damping, quadratic_damping : float
        B1 [N m s], B2 [N m s^2].
    zeta : float
        ``B1 / (2 I_total omega_n)`` [1].
    a : float
        ``B2 / I_total`` [1/rad], the quadratic damping per unit inertia.
    components : xarray.Dataset or None
        Ikeda's components over the roll amplitude at that speed.
    """

    speed: float
    linear_damping: float
    quadratic_damping: float
    zeta: float
    a: float
    components: object = field(default=None, repr=False)


@dataclass(frozen=True)
class HullRollModel:
    """The roll model of a hull and every part it was built from.

    Attributes
    ----------
    model : RollModel
        Per unit total inertia, restoring from the GZ curve.
    displacement : float
        Mass [kg]. ``draught`` [m], ``kg`` [m], ``gm`` [m].
    dry_inertia, added_inertia, total_inertia : float
        [kg m^2]; the added inertia is A44 at ``omega_n``.
    omega_n : float
        [rad/s].
    wave_damping : float
        BEM B44 at ``omega_n`` [N m s].
    linear_damping, quadratic_damping : float
        B1 [N m s], B2 [N m s^2].
    damping : xarray.Dataset or None
        Ikeda's components over ``amplitude`` when ``damping="ikeda"``.
    hydrostatics : xarray.Dataset
    gz : xarray.Dataset
        The GZ table (with sinkage).
    iterations : list of (omega [rad/s], A44 [kg m^2])
    """

    model: object
    hull: object
    displacement: float
    draught: float
    kg: float
    gm: float
    dry_inertia: float
    added_inertia: float
    total_inertia: float
    omega_n: float
    wave_damping: float
    linear_damping: float
    quadratic_damping: float
    amplitude: np.ndarray
    damping: object
    hydrostatics: object
    gz: object
    iterations: list
    options: dict = field(default_factory=dict, repr=False)
    _at_speed: dict = field(default_factory=dict, repr=False, compare=False)

    # ------------------------------------------------------------------ speed
    @property
    def speed(self) -> float:
        """Forward speed [m/s] the damping of :attr:`model` belongs to."""
        return float(self.options.get("speed", 0.0))

    def damping_at(self, speed) -> "SpeedDamping":
        """The roll damping at a forward speed [m/s]: Ikeda's components at that speed (cached per speed).

        Ikeda's speed terms (friction, eddy, lift and the wave part's speed correction,
        :func:`shiproll.hull.damping.ikeda`) are evaluated at ``speed`` with the same zero-speed BEM wave
        damping ``B44(omega_n)`` and roll amplitudes as the model; the inertia, ``omega_n`` and the restoring do
        not change with speed. With ``damping="bem"`` the damping is the BEM wave damping at every speed (it has
        no speed terms).

        Parameters
        ----------
        speed : float
            Forward speed [m/s], >= 0, Froude number at most 0.5.

        Returns
        -------
        SpeedDamping
            ``speed`` [m/s], ``linear_damping`` B1 [N m s], ``quadratic_damping`` B2 [N m s^2], ``zeta`` [1],
            ``a`` [1/rad] (B2 / I_total) and ``components`` (Ikeda's Dataset, or None).

        Examples
        --------
        >>> from shiproll.hull import Hull
        >>> box = Hull.box(length=20.0, beam=4.0, depth=3.0, draught=1.5, n=(8, 4, 3))
        >>> r = roll_model(box, kg=1.5, kxx=1.4, cache=False)
        >>> r.damping_at(0.0).zeta == r.model.zeta, r.damping_at(2.0).zeta > r.model.zeta
        (True, True)
        """
        u = round(check_speed(speed, self.hull.length, self.options.get("g", G)), 12)
        if u not in self._at_speed:
            if u == round(self.speed, 12):
                d = SpeedDamping(u, self.linear_damping, self.quadratic_damping, self.model.zeta,
                                 self.model.quadratic_damping, self.damping)
            elif self.options.get("damping", "ikeda") == "bem":
                d = SpeedDamping(u, self.linear_damping, self.quadratic_damping, self.model.zeta,
                                 self.model.quadratic_damping, None)
            else:
                comp, b1, b2 = ikeda_damping(self.hull, self.omega_n, self.amplitude, self.wave_damping, speed=u,
                                             **self.options["viscous"])
                d = SpeedDamping(u, b1, b2, b1 / (2.0 * self.total_inertia * self.omega_n), b2 / self.total_inertia,
                                 comp)
            self._at_speed[u] = d
        return self._at_speed[u]

    def at_speed(self, speed) -> "HullRollModel":
        """The same hull roll model with the damping at ``speed`` [m/s] (:meth:`damping_at`); shares the caches.

        Examples
        --------
        >>> from shiproll.hull import Hull
        >>> box = Hull.box(length=20.0, beam=4.0, depth=3.0, draught=1.5, n=(8, 4, 3))
        >>> r = roll_model(box, kg=1.5, kxx=1.4, cache=False)
        >>> fast = r.at_speed(2.0)
        >>> fast.speed, fast.model.zeta == r.damping_at(2.0).zeta, fast.total_inertia == r.total_inertia
        (2.0, True, True)
        """
        d = self.damping_at(speed)
        if d.speed == round(self.speed, 12):
            return self
        from dataclasses import replace

        model = replace(self.model, zeta=d.zeta, quadratic_damping=d.a)
        return replace(self, model=model, linear_damping=d.linear_damping, quadratic_damping=d.quadratic_damping,
                       damping=d.components, options=dict(self.options, speed=d.speed), _at_speed=self._at_speed)

    # ------------------------------------------------------------------ waves
    def excitation_moment(self, omegas, heading=math.pi / 2):
        """Complex F4 [N m per m of wave amplitude] at the frequencies (BEM, cached)."""
        from .bem import radiation

        o = self.options
        ds = (o.get("potential_flow") or radiation)(self.hull, omegas, kg=self.kg, draught=self.draught, heading=heading, lid=o["lid"],
                       rho=o["rho"], g=o["g"], cache=o["cache"], cache_dir=o["cache_dir"], progress=o["progress"],
                       refine=o.get("refine"))
        return ds.excitation_moment.isel(wave_heading=0).values

    def regular_wave(self, amplitude, omega, heading=math.pi / 2, phase=0.0):
        """Roll moment per unit total inertia of a regular wave, as a :class:`~shiproll.HarmonicMoment`.

        ``amplitude`` [m] of the wave, ``omega`` [rad/s]; ``xi = amplitude |F4| / I_total sin(omega t + phase + pi/2 - arg F4)``
        (the wave crest passes G at ``t = 0`` when ``phase = 0``).
        """
        from ..excitation import HarmonicMoment

        f4 = complex(self.excitation_moment([omega], heading)[0])
        return HarmonicMoment(nonnegative_float("amplitude", amplitude) * abs(f4) / self.total_inertia,
                              positive_float("omega", omega), phase + 0.5 * math.pi - math.atan2(f4.imag, f4.real))

    def irregular_sea(self, hs, tp, *, gamma=3.3, n_components=100, seed=0, heading=math.pi / 2, n_bem=24):
        """Roll moment per unit inertia in a long-crested JONSWAP sea: a sum of :class:`~shiproll.HarmonicMoment`.

        Wave components as in :class:`~shiproll.IrregularSea` (same seed, same frequencies and phases), each
        multiplied by ``F4(omega_i) / I_total`` (:class:`shiproll.waves.HullMoment`: F4 solved at ``n_bem``
        frequencies over the sea's band and interpolated, real and imaginary parts).
        """
        from ..excitation import HarmonicMoment, SumExcitation
        from ..waves import HullMoment, band, draw_components

        moment = HullMoment.solve(self, *band(tp), n_bem, heading)
        rows = moment.harmonics(*draw_components(hs, tp, n_components, seed, "jonswap", gamma))
        return SumExcitation(tuple(HarmonicMoment(float(m), float(o), float(p)) for m, o, p in rows))

    def report(self) -> str:
        """Plain-text summary of the parts."""
        lines = [
            f"displacement {self.displacement:.6g} kg at draught {self.draught:.4g} m, KG {self.kg:.4g} m, GM {self.gm:.4g} m",
            f"inertia: dry {self.dry_inertia:.6g} + added A44 {self.added_inertia:.6g} = {self.total_inertia:.6g} kg m^2",
            f"natural frequency {self.omega_n:.5g} rad/s (period {2 * math.pi / self.omega_n:.5g} s)",
            f"damping: wave B44 {self.wave_damping:.5g} N m s; B1 {self.linear_damping:.5g} N m s, "
            f"B2 {self.quadratic_damping:.5g} N m s^2; zeta {self.model.zeta:.4g}, a {self.model.quadratic_damping:.4g} 1/rad",
            f"angle of vanishing stability {math.degrees(self.model.vanishing_angle):.1f} deg",
        ]
        return "\n".join(lines)


def roll_model(hull, *, kg, kxx=None, inertia=None, displacement=None, draught=None, speed=0.0, bilge_keels=None,
               amplitude=DEFAULT_AMPLITUDE, damping="ikeda", eddy_variant=None, rho=1025.0, g=G, nu=1.14e-6, lid=True,
               cache=True, cache_dir=None, progress=False, tol=1e-4, max_iter=20, potential_flow=None,
               refine=None) -> HullRollModel:
    """Build the roll model of a hull; see :meth:`shiproll.RollModel.from_hull` for the parameters.

    ``refine``: subdivide BEM panels coarser than the BEM needs (:func:`shiproll.hull.refine.resolve`; None: a mesh
    file's panels are refined, a hull paneled by the package is solved as built).

    ``potential_flow``: a function with the signature of :func:`shiproll.hull.radiation` giving A44, B44 and F4
    (default :func:`~shiproll.hull.radiation`, roll alone with sway and heave held;
    :func:`shiproll.hull.seakeeping.coupled_roll_model` passes the coupled ones).

    Returns
    -------
    HullRollModel

    Examples
    --------
    A coarse box barge (44 wetted panels; the BEM runs until ``omega_n`` settles):

    >>> from shiproll.hull import Hull, roll_model
    >>> box = Hull.box(10.0, 4.0, 3.0, draught=1.0, n=(6, 4, 3))
    >>> built = roll_model(box, kg=1.0, kxx=1.6, lid=False, cache=False)
    >>> round(built.gm, 4), round(built.omega_n, 4), len(built.iterations)   # m, rad/s, BEM solves
    (0.8333, 1.5233, 3)
    >>> f"{built.added_inertia:.4g} kg m^2, zeta {built.model.zeta:.4g}"
    '3.948e+04 kg m^2, zeta 0.003229'
    >>> built.model.restoring.scale > 0   # the hull's GZ curve, per unit inertia
    True
    """
    from ..model import GZCurve, RollModel
    from .bem import radiation

    if damping not in ("ikeda", "bem"):
        raise ValueError(f"damping={damping!r} is not known; use 'ikeda' (Ikeda's components + BEM wave) or 'bem'")
    if (kxx is None) == (inertia is None):
        raise ValueError(f"give exactly one of kxx [m] and inertia [kg m^2], got kxx={kxx!r} and inertia={inertia!r}")
    kg = positive_float("kg", kg)
    T = hull._resolve_draught(draught, displacement, rho)
    hull = hull if hull.draught == T else hull.at_draught(T)
    hyd = hull.hydrostatics(draught=T, kg=kg, rho=rho, g=g)
    gm = float(hyd.gm)
    if gm <= 0:
        raise ValueError(f"GM = {gm:.4g} m is not positive at KG = {kg:g} m: the upright ship has no roll natural "
                         "frequency; lower KG (see hull.gz for the angle of loll)")
    mass = float(hyd.displacement)
    speed = check_speed(speed, hull.length, g)
    bilge_keels = check_bilge_keels(bilge_keels)
    if damping == "bem" and bilge_keels is not None:
        raise ValueError("bilge keels are damped by Ikeda's method only; use damping='ikeda' or drop bilge_keels")
    if damping == "bem" and eddy_variant is not None:
        raise ValueError("eddy_variant belongs to Ikeda's method; use damping='ikeda' or drop eddy_variant")
    eddy_variant = None if eddy_variant is None else _eddy_variant(eddy_variant)
    amp = np.atleast_1d(np.asarray(amplitude, float))
    if amp.size == 2:
        amp = np.linspace(amp[0], amp[1], 8)
    if np.any(amp <= 0) or np.any(amp > math.pi / 2):
        hint = " (it looks like degrees: pass np.radians(...))" if np.any(amp > math.pi / 2) else ""
        raise ValueError(f"amplitude must lie in (0, pi/2] rad, got {amp.min():g} .. {amp.max():g}{hint}")
    i_dry = positive_float("inertia", inertia) if inertia is not None else mass * positive_float("kxx", kxx) ** 2
    c44 = mass * g * gm
    w = math.sqrt(c44 / i_dry)
    history = []
    opts = dict(kg=kg, draught=T, lid=lid, rho=rho, g=g, cache=cache, cache_dir=cache_dir, progress=progress,
                refine=refine)
    a44 = b44 = math.nan
    for _ in range(int(max_iter)):
        ds = (potential_flow or radiation)(hull, [w], excitation=False, **opts)
        a44 = float(ds.added_inertia.values[0])
        b44 = float(ds.radiation_damping.values[0])
        history.append((w, a44))
        w_new = math.sqrt(c44 / (i_dry + a44))
        converged = abs(w_new - w) <= tol * w_new
        w = w_new
        if converged:
            break  # A44 and B44 were solved at a frequency within tol of omega_n
    else:
        raise RuntimeError(f"omega_n did not settle in {max_iter} BEM iterations: {history}")
    i_tot = i_dry + a44
    comp = None
    viscous = dict(kg=kg, bilge_keels=bilge_keels, eddy_variant=eddy_variant, rho=rho, nu=nu, g=g)
    if damping == "ikeda":
        comp, b1, b2 = ikeda_damping(hull, w, amp, b44, speed=speed, **viscous)
    else:
        b1, b2 = b44, 0.0
    gzt = hull.gz_table(gz_angles(), draught=T, kg=kg, rho=rho)
    ang, gzv = gzt.heel_angle.values, gzt.gz.values.copy()
    gzv[0] = 0.0
    curve = GZCurve(ang, gzv, scale=mass * g / i_tot)
    model = RollModel(w, zeta=b1 / (2 * i_tot * w), quadratic_damping=b2 / i_tot, restoring=curve)
    return HullRollModel(model=model, hull=hull, displacement=mass, draught=T, kg=kg, gm=gm, dry_inertia=i_dry,
                         added_inertia=a44, total_inertia=i_tot, omega_n=w, wave_damping=b44, linear_damping=b1,
                         quadratic_damping=b2, amplitude=amp, damping=comp, hydrostatics=hyd, gz=gzt,
                         iterations=history, options=dict(opts, speed=speed, damping=damping, viscous=viscous,
                                                       potential_flow=potential_flow))


def ikeda_damping(hull, omega, amplitude, wave_damping, *, speed, kg, bilge_keels=None, eddy_variant=None, rho=1025.0,
                  nu=1.14e-6, g=G):
    """Ikeda's components at one speed with a given wave damping, and their split ``(dataset, B1, B2)``.

    ``B1`` [N m s] and ``B2`` [N m s^2] fit ``B_e(phi_a) = B1 + (8 / (3 pi)) omega phi_a B2`` over the amplitudes
    (:func:`shiproll.hull.damping.split_damping`); one amplitude gives ``B2 = 0``.
    """
    from .damping import ikeda, split_damping

    extra = {} if eddy_variant is None else {"eddy_variant": eddy_variant}
    comp = ikeda(hull, omega, amplitude, kg=kg, speed=speed, bilge_keels=bilge_keels, wave_damping=wave_damping,
                 rho=rho, nu=nu, g=g, **extra)
    total = np.atleast_1d(np.asarray(comp["total"], float))
    b1, b2 = ((float(total[0]), 0.0) if total.size == 1 else
              split_damping(omega, comp["roll_amplitude"].values, total))
    return comp, float(b1), float(b2)


def _eddy_variant(v):
    """An :class:`EddyVariant` from itself or its name: "ikeda" (1978) or "cylinder-fit" (the refit on the cylinders)."""
    from .damping import CYLINDER_FIT, IKEDA_1978, EddyVariant

    if isinstance(v, EddyVariant):
        return v
    names = {"ikeda": IKEDA_1978, "cylinder-fit": CYLINDER_FIT}
    if isinstance(v, str) and v.lower().replace("_", "-") in names:
        return names[v.lower().replace("_", "-")]
    raise ValueError(f"eddy_variant={v!r} is not known; use 'ikeda', 'cylinder-fit' or an EddyVariant")


def from_hull(hull, **kwargs):
    """The :class:`~shiproll.RollModel` of :func:`roll_model` (what ``RollModel.from_hull`` returns)."""
    return roll_model(hull, **kwargs).model
