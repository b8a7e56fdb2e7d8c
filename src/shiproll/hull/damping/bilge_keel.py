"""Bilge-keel roll damping (Ikeda, Komatsu, Himeno & Tanaka 1976; Himeno 1981): normal force and hull pressure.

For each section along the bilge keels (two keels, breadth ``b_BK``), with ``r`` the distance from G to the
keel (on the bilge circle at 45 degrees) and ``f = 1 + 0.3 exp(-160 (1 - sigma))`` the local flow speed-up::

    normal force:   B_N' = (8 / (3 pi)) rho r^3 omega phi_a b_BK f^2 C_D,
                    C_D = 22.5 b_BK / (pi r phi_a f) + 2.4
    hull pressure:  B_S' = (4 / (3 pi)) rho r^2 d^2 omega phi_a f^2 (-A0 Cp_minus + B0 Cp_plus),
                    Cp_plus = 1.2,  Cp_minus = -22.5 b_BK / (pi r f phi_a) - 1.2

The normal force is the drag ``0.5 rho C_D b_BK (f r phi')|f r phi'|`` on each keel times its lever arm ``r``
(hence ``f^2``, and two keels). ``A0``, ``B0`` integrate the assumed pressure distributions over the section
(rounded rectangle of bilge radius ``R``; ``m1 = R/d``, ``m2 = g_depth/d``, with ``g_depth = d - KG`` the
depth of G below the waterline, ``-OG``)::

    m3 = 1 - m1 - m2,  m4 = H0 - m1
    m5 = (0.414 H0 + 0.0651 m1^2 - (0.382 H0 + 0.0106) m1) / ((H0 - 0.215 m1)(1 - 0.215 m1))
    m6 = (0.414 H0 + 0.0651 m1^2 - (0.382 + 0.0106 H0) m1) / ((H0 - 0.215 m1)(1 - 0.215 m1))
    S0 = 0.3 pi f r phi_a + 1.95 b_BK   (length of the negative-pressure region)
    m7 = S0 / d - 0.25 pi m1  and  m8 = m7 + 0.414 m1          if S0 > 0.25 pi R,
    m7 = 0                    and  m8 = 1.414 m1 (1 - cos(S0/R)) otherwise
    A0 = (m3 + m4) m8 - m7^2
    B0 = m4^3 / (3 (H0 - 0.215 m1)) + (1 - m1)^2 (2 m3 - m2) / (6 (1 - 0.215 m1)) + m1 (m3 m5 + m4 m6)

Two well-known transcription slips are avoided: ``m7^2`` (not ``m7^3``) and ``0.215 m1`` (not ``0.215 / m1``)
— both are fixed by the dimensions. The first two terms of ``B0`` are the moments of a pressure rising linearly
along the girth on the flat bottom and side (exact, checked by quadrature in the tests); the bilge terms ``m5``,
``m6`` are Ikeda's fit of the same integral over the two bilge arcs (within 7 % of quadrature in the tests) and
``A0`` is taken as published. The bilge-keel component is taken as independent of forward
speed (Ikeda, Himeno & Tanaka 1978 measured it nearly unchanged with speed); the keels' own wave damping is
neglected.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .sections import Sections, bilge_radius, g_depth_given


@dataclass(frozen=True)
class BilgeKeels:
    """A pair of bilge keels.

    Parameters
    ----------
    breadth : float
        Breadth (height) of each keel [m], > 0.
    length : float
        Length of each keel [m], > 0.
    x_centre : float, optional
        Longitudinal position of the keels' middle [m]; default the middle of the stations of largest area.

    Examples
    --------
    >>> BilgeKeels(breadth=0.4, length=60.0).breadth
    0.4
    """

    breadth: float
    length: float
    x_centre: float | None = None

    def __post_init__(self):
        for name in ("breadth", "length"):
            v = getattr(self, name)
            if not (isinstance(v, (int, float)) and math.isfinite(v)) or v <= 0:
                raise ValueError(f"bilge keel {name} must be a positive number of metres, got {v!r}; "
                                 "pass bilge_keels=None for a hull without bilge keels")


def as_bilge_keels(value) -> BilgeKeels | None:
    """A :class:`BilgeKeels` from ``None``, a BilgeKeels, a dict ``{breadth, length[, x_centre]}`` or a tuple."""
    if value is None or isinstance(value, BilgeKeels):
        return value
    if isinstance(value, dict):
        return BilgeKeels(**value)
    if isinstance(value, (tuple, list)):
        return BilgeKeels(*value)
    raise TypeError(f"bilge_keels must be None, BilgeKeels, a dict or a (breadth, length) tuple, got {value!r}")


def keel_stations(sections: Sections, keels: BilgeKeels) -> np.ndarray:
    """Positions [m] along the keels at which the per-length damping is evaluated (401 points)."""
    x = sections.x
    full = sections.area >= 0.995 * sections.area.max()
    xc = float(np.mean(x[full])) if keels.x_centre is None else keels.x_centre
    lo, hi = xc - keels.length / 2.0, xc + keels.length / 2.0
    fine = np.linspace(lo, hi, 401)
    # the per-length damping is interpolated between stations and integrated over the keel span
    return fine


def section_normal_force(r, f, b_bk, omega, phi_a, rho):
    c_d = 22.5 * b_bk / (math.pi * r * phi_a * f) + 2.4
    return 8.0 / (3.0 * math.pi) * rho * r ** 3 * omega * phi_a * b_bk * f ** 2 * c_d


def pressure_integrals(h0, m1, m2, s0_over_d):
    """``(A0, B0)`` of the hull-pressure component (see the module docstring)."""
    m3 = 1.0 - m1 - m2
    m4 = h0 - m1
    den = (h0 - 0.215 * m1) * (1.0 - 0.215 * m1)
    m5 = (0.414 * h0 + 0.0651 * m1 ** 2 - (0.382 * h0 + 0.0106) * m1) / den
    m6 = (0.414 * h0 + 0.0651 * m1 ** 2 - (0.382 + 0.0106 * h0) * m1) / den
    big = s0_over_d > 0.25 * math.pi * m1
    m7 = np.where(big, s0_over_d - 0.25 * math.pi * m1, 0.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        small_m8 = 1.414 * m1 * (1.0 - np.cos(np.where(m1 > 0, s0_over_d / np.where(m1 > 0, m1, 1.0), 0.0)))
    m8 = np.where(big, m7 + 0.414 * m1, small_m8)
    a0 = (m3 + m4) * m8 - m7 ** 2
    b0 = (m4 ** 3 / (3.0 * (h0 - 0.215 * m1)) + (1.0 - m1) ** 2 * (2.0 * m3 - m2) / (6.0 * (1.0 - 0.215 * m1))
          + m1 * (m3 * m5 + m4 * m6))
    return a0, b0


def bilge_keel_damping(sections: Sections, omega, phi_a, keels: BilgeKeels | None, *, g_depth=None, rho=1025.0,
                       og=None):
    """Equivalent linear bilge-keel roll damping ``(B_N, B_S)`` [N m s] at amplitudes ``phi_a`` [rad].

    ``g_depth`` is the depth of G below the waterline ``d - KG`` [m]; ``og`` its old name, deprecated (it warns).
    """
    g_depth = g_depth_given(g_depth, og, "bilge_keel_damping")
    phi_a = np.atleast_1d(np.asarray(phi_a, dtype=float))
    if keels is None:
        return np.zeros_like(phi_a), np.zeros_like(phi_a)
    xs = keel_stations(sections, keels)
    if xs[0] < sections.x[0] or xs[-1] > sections.x[-1]:
        raise ValueError(f"bilge keels from x = {xs[0]:.3f} to {xs[-1]:.3f} m run beyond the stations "
                         f"({sections.x[0]:.3f} to {sections.x[-1]:.3f} m); shorten them or move x_centre")
    b = np.interp(xs, sections.x, sections.beam)
    d = np.interp(xs, sections.x, sections.draught)
    sigma = np.interp(xs, sections.x, sections.area_coefficient)
    r_b = np.interp(xs, sections.x, bilge_radius(sections))
    h0 = b / (2.0 * d)
    r = d * np.hypot(h0 - 0.293 * r_b / d, 1.0 - g_depth / d - 0.293 * r_b / d)
    f = 1.0 + 0.3 * np.exp(-160.0 * (1.0 - sigma))
    bn, bs = [], []
    for pa in phi_a:
        bn.append(np.trapezoid(section_normal_force(r, f, keels.breadth, omega, pa, rho), xs))
        s0 = 0.3 * math.pi * f * r * pa + 1.95 * keels.breadth
        a0, b0 = pressure_integrals(h0, r_b / d, g_depth / d, s0 / d)
        cp_minus = -22.5 * keels.breadth / (math.pi * r * f * pa) - 1.2
        per = 4.0 / (3.0 * math.pi) * rho * r ** 2 * d ** 2 * omega * pa * f ** 2 * (-a0 * cp_minus + b0 * 1.2)
        bs.append(np.trapezoid(per, xs))
    return np.asarray(bn), np.asarray(bs)
