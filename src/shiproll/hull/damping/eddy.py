"""Eddy-making roll damping of the naked hull (Ikeda 1978), per section, with its forward-speed reduction.

Per unit length the equivalent linear eddy damping is ``B_E0' = (4 / (3 pi)) rho d^4 omega phi_a C_R`` with
(Ikeda 1978; Himeno 1981, eqs. 26-33)::

    C_R = (r_max / d)^2 [(1 - f1 R/d)(1 - g_depth/d - f1 R/d) + f2 (H0 - f1 R/d)^2] C_P
    C_P = (0.87 exp(-gamma) - 4 exp(-0.187 gamma) + 3) / 2
    gamma = sqrt(pi) f3 (r_max + 2 M / H sqrt(A^2 + B^2)) / (2 d (1 - g_depth/d) sqrt(H0' sigma'))
    f1 = (1 + tanh(20 (sigma - 0.7))) / 2
    f2 = (1 - cos(pi sigma)) / 2 - 1.5 (1 - exp(-5 (1 - sigma))) sin(pi sigma)^2
    f3 = 1 + 4 exp(-1.65e5 (1 - sigma)^2)

``g_depth = d - KG`` is the depth of the roll axis G below the waterline (positive downward; ``-OG`` with
``OG = KG - d`` as :mod:`shiproll.constants` defines it). ``r_max``, ``M``, ``A``, ``B`` and
``H`` belong to the Lewis form of the part of the section below G: ``H0' = H0 / (1 - g_depth/d)``,
``sigma' = (sigma - g_depth/d) / (1 - g_depth/d)``, its mapping centred at G. ``gamma`` is the ratio of the largest
velocity on the contour (rotation plus the relative flow) to the mean velocity. The relative-flow term
``2 M / H sqrt(A^2 + B^2)`` is the speed of the potential flow that the Lewis form, rotating about the origin of its
mapping, induces on its contour (:func:`lewis_flow_speed`, tested against the complex potential): the form must
be centred at the roll axis, as the one of the part below G is; the Lewis form of the whole section is centred
at the waterline and would describe a rotation about O, not G.

Forward speed (Ikeda, Himeno & Tanaka 1978): ``B_E / B_E0 = (0.04 K)^2 / (1 + (0.04 K)^2)``, ``K = omega L / U``
(the whole-ship reduced frequency). This is the reduction of the paper the forward-speed component method comes
from, fitted there to the eddy damping measured on ship models at speed; it is used as published.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..sections import lewis_points
from .sections import Sections, bilge_radius, g_depth_given, lewis_coefficients


def _lewis_extreme(a1, a3, scale):
    """``psi`` of the largest distance from the origin of a Lewis contour (grid search, then zoomed grids)."""
    lo = np.zeros(np.shape(a1))
    hi = np.full(np.shape(a1), math.pi / 2.0)
    for _ in range(6):
        psi = np.linspace(0.0, 1.0, 41) * (hi - lo)[..., None] + lo[..., None]
        y, z = lewis_points(scale[..., None], a1[..., None], a3[..., None], psi)
        i = np.argmax(np.hypot(y, z), axis=-1)
        best = np.take_along_axis(psi, i[..., None], axis=-1)[..., 0]
        step = (hi - lo) / 40.0
        lo, hi = np.maximum(best - step, 0.0), np.minimum(best + step, math.pi / 2.0)
    y, z = lewis_points(scale, a1, a3, best)
    return best, np.hypot(y, z)


def lewis_flow_speed(a1, a3, m, psi):
    """Ikeda's relative-flow term ``(2 M / H) sqrt(A^2 + B^2)`` of ``gamma`` per unit roll velocity [m].

    ``A``, ``B`` and ``H`` (Ikeda 1978; Himeno 1981) at the mapping angle ``psi`` (from the keel) of a Lewis form
    ``M (zeta + a1 / zeta + a3 / zeta^3)``. It is the speed of the potential flow that the form, rotating about
    the origin of its mapping (the roll axis), induces on its contour: ``|dW/dz|`` with
    ``W = i omega M^2 (a1 (1 + a3) / zeta^2 + a3 / zeta^4)`` for ``omega = 1``.

    Examples
    --------
    >>> round(float(lewis_flow_speed(0.0, 0.0, 1.0, 0.3)), 12)  # a circle rotating about its centre moves no water
    0.0
    """
    big_a = (-2.0 * a3 * np.cos(5 * psi) + a1 * (1 - a3) * np.cos(3 * psi)
             + ((6 - 3 * a1) * a3 ** 2 + (a1 ** 2 - 3 * a1) * a3 + a1 ** 2) * np.cos(psi))
    big_b = (-2.0 * a3 * np.sin(5 * psi) + a1 * (1 - a3) * np.sin(3 * psi)
             + ((6 + 3 * a1) * a3 ** 2 + (3 * a1 + a1 ** 2) * a3 + a1 ** 2) * np.sin(psi))
    big_h = 1 + a1 ** 2 + 9 * a3 ** 2 + 2 * a1 * (1 - 3 * a3) * np.cos(2 * psi) - 6 * a3 * np.cos(4 * psi)
    return 2.0 * m / big_h * np.hypot(big_a, big_b)


@dataclass(frozen=True)
class EddyVariant:
    """A variant of the sharpness factor ``f3`` of Ikeda's ``gamma`` and an overall factor on ``C_R``.

    ``on="sigma"``: ``f3 = 1 + amplitude exp(-width (1 - sigma)^2)`` (Ikeda 1978: amplitude 4, width 1.65e5).
    ``on="bilge_radius"``: ``f3 = 1 + amplitude exp(-width (R / d)^2)``, the same idea written with the bilge
    radius that makes a section sharp instead of its area coefficient. ``exponent`` replaces the power 2 of
    either (``|x|^exponent``); 2 is Ikeda's.
    """

    amplitude: float = 4.0
    width: float = 1.65e5
    on: str = "sigma"
    factor: float = 1.0
    name: str = "Ikeda (1978)"
    exponent: float = 2.0

    def f3(self, sigma, rd):
        x = (1.0 - sigma) if self.on == "sigma" else rd
        if self.exponent == 2.0:
            return 1.0 + self.amplitude * np.exp(-self.width * x ** 2)
        return 1.0 + self.amplitude * np.exp(-self.width * np.abs(x) ** self.exponent)


IKEDA_1978 = EddyVariant()


def eddy_coefficient(beam, draught, sigma, bilge_r, g_depth=None, variant: EddyVariant = IKEDA_1978, *, og=None):
    """Ikeda's eddy-making coefficient ``C_R`` of sections (arrays or scalars).

    Parameters
    ----------
    beam, draught : array_like
        Waterline beam and draught [m].
    sigma : array_like
        Area coefficient ``area / (beam draught)``.
    bilge_r : array_like
        Bilge radius [m].
    g_depth : float or array_like
        Depth of the roll axis below the waterline ``d - KG`` [m] (negative: G above the waterline).
    variant : EddyVariant
        The form of the sharpness factor ``f3`` (default Ikeda's).
    og : float or array_like, optional
        The old name of ``g_depth``, deprecated (it warns).

    Returns
    -------
    numpy.ndarray
        ``C_R`` [-]; 0 for a section whose keel is above (or within 5 % of its draught of) the roll axis, or whose
        area coefficient is at most ``g_depth/d`` (no area below G when counted wall sided above it).

    Examples
    --------
    >>> round(float(eddy_coefficient(0.28, 0.112, 1.0, 0.0, 0.0)[0]), 2)  # Ikeda's cylinder A (measured 6.8-7.3)
    7.11
    """
    b = np.atleast_1d(np.asarray(beam, dtype=float))
    d = np.atleast_1d(np.asarray(draught, dtype=float))
    sigma = np.atleast_1d(np.asarray(sigma, dtype=float))
    r_b = np.broadcast_to(np.asarray(bilge_r, dtype=float), b.shape)
    g_depth = g_depth_given(g_depth, og, "eddy_coefficient")
    ogd = np.broadcast_to(np.asarray(g_depth, dtype=float), b.shape) / d
    # a section whose keel lies above the roll axis (a shallow stern overhang) has no bilge below G, nor has one
    # whose area, counted wall sided above G, leaves nothing below it (sigma <= g_depth/d: a shallow V just below G):
    # Ikeda's construction does not apply there and its eddy damping is taken as zero
    below = (ogd < 0.95) & (sigma > ogd)
    ogd = np.where(below, ogd, 0.0)
    h0 = b / (2.0 * d)
    h0p = h0 / (1.0 - ogd)
    sigp = (sigma - ogd) / (1.0 - ogd)
    a1, a3 = lewis_coefficients(h0p, sigp)
    m = (b / 2.0) / (1.0 + a1 + a3)
    psi, r_max = _lewis_extreme(a1, a3, m)
    flow = lewis_flow_speed(a1, a3, m, psi)
    f1 = 0.5 * (1.0 + np.tanh(20.0 * (sigma - 0.7)))
    f2 = (0.5 * (1.0 - np.cos(math.pi * sigma))
          - 1.5 * (1.0 - np.exp(-5.0 * (1.0 - sigma))) * np.sin(math.pi * sigma) ** 2)
    f3 = variant.f3(sigma, r_b / d)
    gamma = (math.sqrt(math.pi) * f3 * (r_max + flow)
             / (2.0 * d * (1.0 - ogd) * np.sqrt(h0p * sigp)))
    c_p = 0.5 * (0.87 * np.exp(-gamma) - 4.0 * np.exp(-0.187 * gamma) + 3.0)
    rd = f1 * r_b / d
    bracket = (1.0 - rd) * (1.0 - ogd - rd) + f2 * (h0 - rd) ** 2
    return np.where(below, variant.factor * (r_max / d) ** 2 * bracket * c_p, 0.0)


def eddy_speed_factor(omega, speed, length):
    """``B_E / B_E0 = (0.04 K)^2 / (1 + (0.04 K)^2)``, ``K = omega L / U``; 1 at zero speed."""
    if speed == 0.0:
        return 1.0
    k = 0.04 * omega * length / speed
    return k * k / (1.0 + k * k)


def eddy_damping(sections: Sections, omega, phi_a, *, g_depth=None, speed=0.0, rho=1025.0, variant=IKEDA_1978,
                 og=None):
    """Equivalent linear eddy-making roll damping ``B_E`` [N m s] of the whole hull at amplitudes ``phi_a``.

    ``variant`` selects the eddy coefficient (Ikeda's, or one fitted to Ikeda's 16 measured cylinders, see
    :mod:`shiproll.hull.damping.cylinders`); ``g_depth`` is the depth of G below the waterline ``d - KG`` [m],
    ``og`` its old name, deprecated (it warns).
    """
    g_depth = g_depth_given(g_depth, og, "eddy_damping")
    phi_a = np.atleast_1d(np.asarray(phi_a, dtype=float))
    c_r = eddy_coefficient(sections.beam, sections.draught, sections.area_coefficient, bilge_radius(sections),
                           g_depth, variant)
    per_length_per_phi = 4.0 / (3.0 * math.pi) * rho * sections.draught ** 4 * omega * c_r
    b0 = sections.integrate(per_length_per_phi)
    return b0 * phi_a * eddy_speed_factor(omega, speed, sections.length)
