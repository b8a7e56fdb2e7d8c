"""Hull lift roll damping at forward speed (Ikeda, Himeno & Tanaka 1978).

The hull advancing at speed ``U`` and rolling about G is a low-aspect-ratio wing whose angle of attack comes
from the sway velocity of its lift point::

    B_L = (rho / 2) L d U k_N l_o l_R (1 - 1.4 g_depth / l_R + 0.7 g_depth^2 / (l_o l_R))
    k_N = 2 pi d / L + kappa (4.1 B / L - 0.045),   l_o = 0.3 d,   l_R = 0.5 d

Sign: ``g_depth = d - KG`` is the depth of G **below** the waterline, ``-OG`` (``OG = KG - d`` as
:mod:`shiproll.constants` defines it). The paper writes the bracket ``1 + 1.4 OG/l_R + 0.7 OG^2/(l_o l_R)``
with OG measured **upward** (G above the water raises both lever arms ``l_o`` and ``l_R`` measured from G, so
the damping must grow); transcriptions that keep the ``+`` with a downward OG get the trend backwards.
``kappa`` depends on the midship coefficient (Himeno 1981): 0 for
``C_M <= 0.92``, 0.1 up to 0.97, 0.3 above (held at 0.3 beyond the tabulated 0.99).
"""

from __future__ import annotations

import math

import numpy as np

from .sections import Sections, g_depth_given


def lift_kappa(c_m: float) -> float:
    """Himeno's ``kappa`` of the lift slope from the midship coefficient."""
    if c_m <= 0.92:
        return 0.0
    if c_m <= 0.97:
        return 0.1
    return 0.3


def lift_damping(sections: Sections, omega, phi_a, *, g_depth=None, speed=0.0, rho=1025.0, og=None):
    """Hull lift roll damping ``B_L`` [N m s]; independent of amplitude, proportional to the speed.

    ``g_depth`` is the depth of G below the waterline ``d - KG`` [m]; ``og`` its old name, deprecated (it warns).
    """
    g_depth = g_depth_given(g_depth, og, "lift_damping")
    phi_a = np.atleast_1d(np.asarray(phi_a, dtype=float))
    d = float(sections.draught.max())
    b = float(sections.beam.max())
    length = sections.length
    c_m = float(sections.area_coefficient[np.argmax(sections.area)])
    k_n = 2.0 * math.pi * d / length + lift_kappa(c_m) * (4.1 * b / length - 0.045)
    l_o, l_r = 0.3 * d, 0.5 * d
    bracket = 1.0 - 1.4 * g_depth / l_r + 0.7 * g_depth ** 2 / (l_o * l_r)
    value = 0.5 * rho * length * d * speed * k_n * l_o * l_r * bracket
    return np.full(phi_a.shape, value)
