"""Ikeda's component method: the equivalent linear roll damping of a hull from its sections."""

from __future__ import annotations

import math
import warnings

import numpy as np
import xarray as xr

from ..._validation import ShiprollWarning, positive_float, ship_speed
from . import simplified as _simp
from .bilge_keel import as_bilge_keels, bilge_keel_damping
from .eddy import IKEDA_1978, EddyVariant, eddy_damping, eddy_speed_factor
from .friction import friction_damping
from .lift import lift_damping
from .sections import Sections, as_sections
from .wave import wave_speed_factor
from .wave_strip import strip_wave_damping
from ...constants import G

COMPONENTS = ("friction", "eddy", "lift", "wave", "bilge_keel")
LONG_NAMES = {
    "friction": "skin-friction roll damping (Kato)",
    "eddy": "eddy-making roll damping of the naked hull (Ikeda 1978)",
    "lift": "hull lift roll damping at forward speed",
    "wave": "wave (radiation) roll damping with speed correction",
    "bilge_keel": "bilge-keel roll damping (normal force + hull pressure)",
    "total": "total equivalent linear roll damping",
}


def check_inputs(omega, phi_a, speed, length, g):
    """Validate the frequency, the amplitudes [rad] and the speed [m/s]; returns ``phi_a`` as an array."""
    if not (np.isscalar(omega) and math.isfinite(omega) and omega > 0):
        raise ValueError(f"omega must be one positive roll frequency in rad/s, got {omega!r}")
    phi = np.atleast_1d(np.asarray(phi_a, dtype=float))
    if phi.ndim != 1 or phi.size == 0 or np.any(~np.isfinite(phi)) or np.any(phi <= 0):
        raise ValueError(f"phi_a must be positive roll amplitudes in rad, got {phi_a!r}")
    if np.any(phi > math.pi / 2):
        raise ValueError(f"roll amplitude {phi.max():g} rad is above pi/2: amplitudes are in radians, "
                         f"not degrees (use numpy.radians({phi.max():g}))")
    if np.any(phi > math.radians(30.0)):
        warnings.warn(f"roll amplitude {math.degrees(phi.max()):.0f} deg: Ikeda's components were built from "
                      "tests below about 30 deg; treat the result as an extrapolation", ShiprollWarning, stacklevel=3)
    ship_speed(speed, length, g)
    return phi


def nondimensional_factor(volume, beam, rho, g):
    """``sqrt(B / (2 g)) / (rho V B^2)``: multiplies B44 [N m s] to give ``B_hat``."""
    return math.sqrt(beam / (2.0 * g)) / (rho * volume * beam ** 2)


def damping_dataset(components: dict, phi_a, omega, *, factor, attrs) -> xr.Dataset:
    """A Dataset of the components over ``roll_amplitude``, their sum, and the ``*_hat`` forms."""
    coords = {"roll_amplitude": ("roll_amplitude", np.asarray(phi_a, dtype=float),
                                 {"units": "rad", "long_name": "roll amplitude"})}
    data = {}
    total = np.zeros(len(phi_a))
    for name in COMPONENTS:
        v = np.asarray(components[name], dtype=float)
        total = total + v
        data[name] = v
    data["total"] = total
    variables = {}
    for name, v in data.items():
        variables[name] = ("roll_amplitude", v, {"units": "N m s",
                                                 "long_name": "equivalent linear " + LONG_NAMES[name]})
        variables[name + "_hat"] = ("roll_amplitude", v * factor, {
            "units": "1", "long_name": LONG_NAMES[name] + ", B44 / (rho V B^2) sqrt(B / (2 g))"})
    ds = xr.Dataset(variables, coords=coords, attrs=dict(attrs))
    ds.attrs["omega"] = float(omega)
    ds.attrs["omega_hat_factor"] = "omega_hat = omega sqrt(B / (2 g))"
    return ds


def ikeda(hull, omega, phi_a, *, kg, speed=0.0, bilge_keels=None, wave_damping=None, rho=1025.0, nu=1.14e-6,
          g=G, eddy_variant: EddyVariant = IKEDA_1978, wave_estimate="strip") -> xr.Dataset:
    """Equivalent linear roll damping of a hull by Ikeda's component method.

    ``B44 = B_F + B_E + B_L + B_W + B_BK`` at the roll frequency ``omega`` for each amplitude ``phi_a``, about
    the roll axis through G (at height ``kg`` above the keel).

    Parameters
    ----------
    hull : Hull, Sections, mapping or path
        Anything with ``.sections`` (fields ``x``, ``beam``, ``draught``, ``area``, ``bilge_radius``) and
        ``.length`` (Lpp) [m]; or a :class:`Sections`, a dict / table of those fields plus ``length``, a CSV path.
    omega : float
        Roll frequency [rad/s].
    phi_a : float or array_like
        Roll amplitudes [rad].
    kg : float
        Height of G above the keel [m].
    speed : float
        Forward speed [m/s] at the scale of the hull.
    bilge_keels : BilgeKeels, dict or tuple, optional
        ``breadth`` and ``length`` [m] (and ``x_centre``); None: no bilge keels.
    wave_damping : float, optional
        Zero-speed wave damping ``B44_W`` [N m s] at ``omega`` from a BEM. When None it is estimated from the
        sections (``wave_estimate``) and the Dataset says which in ``attrs["wave_source"]``.
    rho, nu, g : float
        Water density [kg/m^3], kinematic viscosity [m^2/s], gravity [m/s^2].
    eddy_variant : EddyVariant
        Eddy coefficient used (default Ikeda's; :data:`shiproll.hull.damping.CYLINDER_FIT` is the refit on
        Ikeda's 16 measured cylinders).
    wave_estimate : {"strip", "kawahara"}
        Without ``wave_damping``: ``"strip"``, strip theory with a 2D source method on each section
        (:mod:`shiproll.hull.damping.wave_strip`); ``"kawahara"``, the regression of Kawahara, Maekawa & Ikeda
        (2009) of Ikeda's strip-theory wave damping (a warning outside its ranges).

    Returns
    -------
    xarray.Dataset
        ``friction``, ``eddy``, ``lift``, ``wave``, ``bilge_keel``, ``total`` [N m s] over ``roll_amplitude``
        [rad], and the same with ``_hat`` (``B44 / (rho V B^2) sqrt(B / (2 g))``).

    Examples
    --------
    >>> import numpy as np
    >>> from shiproll.hull.damping import Sections, ikeda
    >>> box = Sections(x=np.linspace(0, 10, 11), beam=np.full(11, 2.0), draught=np.full(11, 0.8),
    ...                area=np.full(11, 1.55), length=10.0)
    >>> ds = ikeda(box, 3.0, np.radians([5, 10]), kg=0.8, wave_damping=0.0)
    >>> bool((ds.total > 0).all())
    True
    """
    sec: Sections = as_sections(hull)
    phi = check_inputs(omega, phi_a, speed, sec.length, g)
    keels = as_bilge_keels(bilge_keels)
    d_max = float(sec.draught.max())
    kg = positive_float("kg", kg)  # G above the keel
    g_depth = d_max - kg  # depth of G below the waterline, -OG (OG = KG - d as shiproll.constants defines it)
    b_max = float(sec.beam.max())
    comps = {
        "friction": friction_damping(sec, omega, phi, g_depth=g_depth, speed=speed, rho=rho, nu=nu),
        "eddy": eddy_damping(sec, omega, phi, g_depth=g_depth, speed=speed, rho=rho, variant=eddy_variant),
        "lift": lift_damping(sec, omega, phi, g_depth=g_depth, speed=speed, rho=rho),
    }
    bn, bs = bilge_keel_damping(sec, omega, phi, keels, g_depth=g_depth, rho=rho)
    comps["bilge_keel"] = bn + bs
    factor = nondimensional_factor(sec.volume, b_max, rho, g)
    speed_factor = wave_speed_factor(omega, speed, d_max, g)
    if wave_damping is None and wave_estimate == "strip":
        w0 = strip_wave_damping(sec, omega, g_depth=g_depth, rho=rho, g=g)
        source = "strip theory, 2D source method on each section (no BEM), zero speed"
    elif wave_damping is None and wave_estimate == "kawahara":
        c_b = sec.volume / (sec.length * b_max * d_max)
        c_m = float(sec.area_coefficient[np.argmax(sec.area)])
        omega_hat = omega * math.sqrt(b_max / (2.0 * g))
        outside = _simp.check_ranges({"C_b": c_b, "B/d": b_max / d_max, "OG/d": g_depth / d_max, "C_m": c_m,
                                      "omega_hat": omega_hat})
        w0 = float(_simp.wave_hat(b_max / d_max, c_b, c_m, g_depth / d_max, omega_hat)) / factor
        source = "Kawahara, Maekawa & Ikeda (2009) regression of Ikeda's strip-theory wave damping (no BEM)"
        if outside:
            source += "; outside its ranges: " + "; ".join(outside)
    elif wave_damping is None:
        raise ValueError(f"wave_estimate must be 'strip' or 'kawahara', got {wave_estimate!r}")
    else:
        w0 = float(wave_damping)
        source = "wave_damping given (BEM, zero speed)"
    comps["wave"] = np.full(phi.shape, w0 * speed_factor)
    attrs = {"method": "Ikeda component method", "eddy_variant": eddy_variant.name, "speed": float(speed),
             "kg": float(kg), "OG_below_waterline": g_depth, "wave_source": source,
             "wave_speed_factor": speed_factor, "bilge_keel_normal": bn.tolist(), "bilge_keel_pressure": bs.tolist()}
    return damping_dataset(comps, phi, omega, factor=factor, attrs=attrs)


def ikeda_simplified(omega, phi_a, *, length, beam, draught, block_coefficient, midship_coefficient, kg,
                     speed=0.0, bilge_keels=None, rho=1025.0, nu=1.14e-6, g=G) -> xr.Dataset:
    """Roll damping by the simplified method of Kawahara, Maekawa & Ikeda (2009).

    Parameters are the main particulars (Lpp, beam, draught [m], ``C_b``, ``C_m``, KG [m]); ``bilge_keels``
    as in :func:`ikeda` (breadth, length). A :class:`UserWarning` names each input outside the published
    ranges (:data:`shiproll.hull.damping.simplified.RANGES`). Returns the same Dataset as :func:`ikeda`.

    Examples
    --------
    >>> import numpy as np
    >>> ds = ikeda_simplified(0.5, np.radians([5.0]), length=100.0, beam=16.0, draught=5.0,
    ...                       block_coefficient=0.6, midship_coefficient=0.98, kg=6.0)
    >>> float(ds.total_hat[0]) > 0
    True
    """
    phi = check_inputs(omega, phi_a, speed, length, g)
    keels = as_bilge_keels(bilge_keels)
    g_depth = draught - kg  # depth of G below the waterline, -OG (OG = KG - d as shiproll.constants defines it)
    bd, ogd = beam / draught, g_depth / draught
    omega_hat = omega * math.sqrt(beam / (2.0 * g))
    ranges = {"C_b": block_coefficient, "B/d": bd, "OG/d": ogd, "C_m": midship_coefficient,
              "omega_hat": omega_hat}
    bbkb = lbkl = 0.0
    if keels is not None:
        bbkb, lbkl = keels.breadth / beam, keels.length / length
        ranges.update({"b_BK/B": bbkb, "l_BK/L": lbkl})
    outside = _simp.check_ranges(ranges)
    volume = length * beam * draught * block_coefficient
    factor = nondimensional_factor(volume, beam, rho, g)
    cb, cm = block_coefficient, midship_coefficient
    hat = {
        "friction": _simp.friction_hat(length, beam, draught, cb, ogd, omega, phi, nu, g)
        * (1.0 + 4.1 * speed / (omega * length)),
        "wave": np.full(phi.shape, float(_simp.wave_hat(bd, cb, cm, ogd, omega_hat))
                        * wave_speed_factor(omega, speed, draught, g)),
        "eddy": _simp.eddy_hat(bd, cb, cm, ogd, omega_hat, phi) * eddy_speed_factor(omega, speed, length),
        "bilge_keel": _simp.bilge_keel_hat(bd, cb, cm, ogd, omega_hat, phi, bbkb, lbkl),
    }
    sec = Sections(x=[0.0, length], beam=[beam, beam], draught=[draught, draught],
                   area=[cm * beam * draught] * 2, length=length)
    lift = lift_damping(sec, omega, phi, g_depth=g_depth, speed=speed, rho=rho)
    comps = {k: v / factor for k, v in hat.items()}
    comps["lift"] = lift
    attrs = {"method": "simplified Ikeda (Kawahara, Maekawa & Ikeda 2009)", "speed": float(speed), "kg": float(kg),
             "OG_below_waterline": g_depth, "outside_ranges": "; ".join(outside) if outside else "none"}
    return damping_dataset(comps, phi, omega, factor=factor, attrs=attrs)


def split_damping(omega, phi_a, b_e):
    """Linear and quadratic coefficients from equivalent linear damping over amplitudes.

    Least-squares fit of ``B_e(phi_a) = B1 + (8 / (3 pi)) omega phi_a B2`` with ``B1, B2 >= 0`` (a damping
    that grows with amplitude at a rate the data cannot support goes to zero rather than negative).

    Parameters
    ----------
    omega : float
        Roll frequency [rad/s].
    phi_a : array_like
        Roll amplitudes [rad] (at least two distinct).
    b_e : array_like
        Equivalent linear damping at those amplitudes [N m s] (or per unit inertia [1/s]).

    Returns
    -------
    (float, float)
        ``B1`` [N m s] and ``B2`` [N m s^2] (same units as ``b_e`` times s for ``B2``).

    Examples
    --------
    >>> import numpy as np
    >>> phi = np.radians([2, 5, 10])
    >>> b1, b2 = split_damping(1.0, phi, 3.0 + 8 / (3 * np.pi) * phi * 7.0)
    >>> round(b1, 9), round(b2, 9)
    (3.0, 7.0)
    """
    phi = np.atleast_1d(np.asarray(phi_a, dtype=float))
    b = np.atleast_1d(np.asarray(b_e, dtype=float))
    if phi.shape != b.shape:
        raise ValueError(f"phi_a has {phi.size} amplitudes but B_e has {b.size} values; give one B_e per amplitude")
    if np.unique(phi).size < 2:
        raise ValueError("split_damping needs at least two different amplitudes to separate B1 from B2")
    from scipy.optimize import nnls

    a = np.column_stack([np.ones_like(phi), 8.0 / (3.0 * math.pi) * omega * phi])
    scale = max(float(np.abs(b).max()), 1e-300)
    (b1, b2), _ = nnls(a, b / scale)
    return float(b1 * scale), float(b2 * scale)
