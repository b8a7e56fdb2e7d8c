"""Skin-friction roll damping (Kato 1958), with the forward-speed correction of Tamiya & Komura.

Kato's friction moment on the hull is ``M_F = 0.5 rho C_f S_f r_f^3 |phi'| phi'``; its equivalent linear
damping at amplitude ``phi_a`` is::

    B_F0 = (4 / (3 pi)) rho S_f r_f^3 phi_a omega C_f
    C_f = 1.328 Re^(-1/2) + 0.014 Re^(-0.114),  Re = 0.512 (r_f phi_a)^2 omega / nu
    r_f = ((0.887 + 0.145 C_b) S_f / L - 2 g_depth) / pi
    B_F = B_F0 (1 + 4.1 U / (omega L))

``g_depth = d - KG`` is the depth of G below the waterline (``-OG``, OG as :mod:`shiproll.constants` defines
it): lowering G shortens the mean lever arm of the wetted surface (a half-immersed circle gives exactly
``-2 g_depth / pi``). The wetted surface ``S_f`` is the integral over the
stations of the girth of each section (rounded rectangle or Lewis form; not the ``L (1.7 d + C_b B)`` estimate).
"""

from __future__ import annotations

import math

import numpy as np

from .sections import Sections, bilge_radius, g_depth_given, section_contour


def section_girth(sections: Sections) -> np.ndarray:
    """Wetted girth of each section (both sides) [m], arc length of its contour (:func:`section_contour`)."""
    out = []
    for b, d, a, r in zip(sections.beam, sections.draught, sections.area, bilge_radius(sections)):
        x, z = section_contour(b, d, a, r, n=360)
        out.append(np.sum(np.hypot(np.diff(x), np.diff(z))))
    return np.asarray(out)


def friction_coefficient(r_f, phi_a, omega, nu):
    """Kato's friction coefficient of the rolling hull."""
    re = 0.512 * (r_f * phi_a) ** 2 * omega / nu
    return 1.328 * re ** -0.5 + 0.014 * re ** -0.114


def friction_lever(sections: Sections, g_depth, wetted_surface, block_coefficient):
    """Kato's mean lever arm ``r_f`` [m] of the wetted surface about the roll axis, G ``g_depth`` [m] below the
    waterline."""
    return ((0.887 + 0.145 * block_coefficient) * wetted_surface / sections.length - 2.0 * g_depth) / math.pi


def friction_damping(sections: Sections, omega, phi_a, *, g_depth=None, speed=0.0, rho=1025.0, nu=1.14e-6,
                     og=None):
    """Equivalent linear skin-friction roll damping ``B_F`` [N m s] at amplitudes ``phi_a`` [rad].

    ``g_depth`` is the depth of G below the waterline ``d - KG`` [m]; ``og`` its old name, deprecated (it warns).
    """
    g_depth = g_depth_given(g_depth, og, "friction_damping")
    phi_a = np.atleast_1d(np.asarray(phi_a, dtype=float))
    s_f = sections.integrate(section_girth(sections))
    c_b = sections.volume / (sections.length * sections.beam.max() * sections.draught.max())
    r_f = friction_lever(sections, g_depth, s_f, c_b)
    c_f = friction_coefficient(r_f, phi_a, omega, nu)
    b0 = 4.0 / (3.0 * math.pi) * rho * s_f * r_f ** 3 * phi_a * omega * c_f
    return b0 * (1.0 + 4.1 * speed / (omega * sections.length))
