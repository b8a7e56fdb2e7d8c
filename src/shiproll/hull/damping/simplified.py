"""The simplified roll-damping formula of Kawahara, Maekawa & Ikeda (2009).

A regression, by its authors, of Ikeda's component method computed for a systematic series of conventional
cargo-ship forms. Non-dimensional components (``B_hat = B44 / (rho V B^2) sqrt(B / (2 g))``) from the main
particulars only; friction as Kato (laminar), wave, eddy and bilge keel as the published fits. Valid inside
the published ranges, outside which a :class:`UserWarning` is raised::

    0.5 <= C_b <= 0.85,  2.5 <= B/d <= 4.5,  -1.5 <= OG/d <= 0.2,  0.9 <= C_m <= 0.99,
    0.01 <= b_BK/B <= 0.06,  0.05 <= l_BK/L <= 0.4,  omega_hat <= 1.0

``OG/d`` in the ranges and the fits is the paper's, measured downward: the depth of G below the waterline over
the draught, ``(d - KG) / d``, that is ``-OG / d`` with ``OG = KG - d`` as :mod:`shiproll.constants` defines it.
Forward speed is added as in the full method: the
hull lift term and the speed corrections of friction, eddy and wave.
"""

from __future__ import annotations

import math
import warnings

import numpy as np
from ..._validation import ShiprollWarning

RANGES = {
    "C_b": (0.5, 0.85), "B/d": (2.5, 4.5), "OG/d": (-1.5, 0.2), "C_m": (0.9, 0.99),
    "b_BK/B": (0.01, 0.06), "l_BK/L": (0.05, 0.4), "omega_hat": (0.0, 1.0),
}


def _poly(x, *c):
    """``c[0] x^n + c[1] x^(n-1) + ... + c[n]``."""
    out = 0.0
    for k in c:
        out = out * x + k
    return out


def wave_hat(bd, cb, cm, ogd, omega_hat):
    """Kawahara et al.'s fit of Ikeda's (strip-theory) zero-speed wave damping ``B_W0_hat``."""
    x1, x2, x3, x4, x5 = bd, cb, cm, 1.0 - ogd, omega_hat
    a111 = _poly(x1, -0.002222, 0.040871, -0.286866, 0.599424)
    a112 = _poly(x1, 0.010185, -0.161176, 0.904989, -1.641389)
    a113 = _poly(x1, -0.015422, 0.220371, -1.084987, 1.834167)
    a121 = _poly(x1, -0.0628667, 0.4989259, 0.52735, -10.7918672, 16.616327)
    a122 = _poly(x1, 0.1140667, -0.8108963, -2.2186833, 25.1269741, -37.7729778)
    a123 = _poly(x1, -0.0589333, 0.2639704, 3.1949667, -21.8126569, 31.4113508)
    a124 = _poly(x1, 0.0107667, 0.0018704, -1.2494083, 6.9427931, -10.2018992)
    a131 = _poly(x1, 0.192207, -2.787462, 12.507855, -14.764856)
    a132 = _poly(x1, -0.350563, 5.222348, -23.974852, 29.007851)
    a133 = _poly(x1, 0.237096, -3.535062, 16.368376, -20.539908)
    a134 = _poly(x1, -0.067119, 0.966362, -4.407535, 5.894703)
    a11 = _poly(x2, a111, a112, a113)
    a12 = _poly(x2, a121, a122, a123, a124)
    a13 = _poly(x2, a131, a132, a133, a134)
    aa11 = _poly(x2, _poly(x1, 17.945, -166.294, 489.799, -493.142), _poly(x1, -25.507, 236.275, -698.683, 701.494),
                 _poly(x1, 9.077, -84.332, 249.983, -250.787))
    aa12 = _poly(x2, _poly(x1, -16.872, 156.399, -460.689, 463.848), _poly(x1, 24.015, -222.507, 658.027, -660.665),
                 _poly(x1, -8.56, 79.549, -235.827, 236.579))
    aa1 = (aa11 * x3 + aa12) * (1.0 - x4) + 1.0
    a1 = _poly(x4, a11, a12, a13) * aa1
    a2 = _poly(x4, -1.402, 7.189, -10.993, 9.45)
    a3x = [
        _poly(x2, -7686.0287, 30131.5678, -49048.9664, 42480.7709, -20665.147, 5355.2035, -577.8827),
        _poly(x2, 61639.9103, -241201.0598, 392579.5937, -340629.4699, 166348.6917, -43358.7938, 4714.7918),
        _poly(x2, -130677.4903, 507996.2604, -826728.7127, 722677.104, -358360.7392, 95501.4948, -10682.8619),
        _poly(x2, -110034.6584, 446051.22, -724186.4643, 599411.9264, -264294.7189, 58039.7328, -4774.6414),
        _poly(x2, 709672.0656, -2803850.2395, 4553780.5017, -3888378.9905, 1839829.259, -457313.6939, 46600.823),
        _poly(x2, -822735.9289, 3238899.7308, -5256636.5472, 4500543.147, -2143487.3508, 538548.1194, -55751.1528),
        _poly(x2, 299122.8727, -1175773.1606, 1907356.1357, -1634256.8172, 780020.9393, -196679.7143, 20467.0904),
    ]
    aa311 = _poly(x2, -17.102, 41.495, -33.234, 8.8007) * x4 + _poly(x2, 36.566, -89.203, 71.8, -18.108)
    aa31 = _poly(x1, -0.3767, 3.39, -10.356, 11.588) * aa311
    aa32 = _poly(x1, -0.0727, 0.7, -1.2818)
    xx4 = x4 - aa32
    aa3 = aa31 * (_poly(xx4, -1.05584, 12.688, -63.70534, 172.84571, -274.05701, 257.68705, -141.40915, 44.13177,
                        -7.1654, 0.0) - 0.0495 * x1 ** 2 + 0.4518 * x1 - 0.61655)
    a3 = _poly(x4, *a3x) + aa3
    return a1 / x5 * np.exp(-a2 * (np.log(x5) - a3) ** 2 / 1.44)


def eddy_hat(bd, cb, cm, ogd, omega_hat, phi_a):
    """Kawahara et al.'s eddy component ``B_E0_hat`` (``phi_a`` in rad)."""
    fe1 = (-0.0182 * cb + 0.0155) * (bd - 1.8) ** 3
    fe2 = _poly(cb, -79.414, 215.695, -215.883, 93.894, -14.848)
    ae = fe1 + fe2
    be1 = ((3.98 * cb - 5.1525) * (-0.2 * bd + 1.6) * ogd
           * ((0.9717 * cb ** 2 - 1.55 * cb + 0.723) * ogd + 0.04567 * cb + 0.9408))
    be2 = (0.25 * ogd + 0.95) * ogd + _poly(cb, -219.2, 443.7, -283.3, 59.6)
    be3 = -15.0 * cb * bd + 46.5 * cb + 11.2 * bd - 28.6
    c_r = ae * np.exp(be1 + be2 * cm ** be3)
    return 4.0 * omega_hat * phi_a / (3.0 * math.pi * cb * bd ** 3) * c_r


def bilge_keel_hat(bd, cb, cm, ogd, omega_hat, phi_a, bbkb, lbkl):
    """Kawahara et al.'s bilge-keel component (their fit uses the amplitude in degrees)."""
    if lbkl == 0.0:
        return np.zeros_like(np.asarray(phi_a, dtype=float))
    deg = np.degrees(phi_a)
    fbk1 = (-0.3651 * cb + 0.3907) * (bd - 2.83) ** 2 - 2.21 * cb + 2.632
    fbk2 = 0.00255 * deg ** 2 + 0.122 * deg + 0.4794
    fbk3 = ((-0.8913 * bbkb ** 2 - 0.0733 * bbkb) * lbkl ** 2
            + (5.2857 * bbkb ** 2 - 0.01185 * bbkb + 0.00189) * lbkl)
    abk = fbk1 * fbk2 * fbk3
    bbk1 = (5.0 * bbkb + 0.3 * bd - 0.2 * lbkl + 0.00125 * deg ** 2 - 0.0425 * deg - 1.86) * ogd
    bbk2 = -15.0 * bbkb + 1.2 * cb - 0.1 * bd - 0.0657 * ogd ** 2 + 0.0586 * ogd + 1.6164
    bbk3 = 2.5 * ogd + 15.75
    return abk * np.exp(bbk1 + bbk2 * cm ** bbk3) * omega_hat


def friction_hat(length, beam, draught, cb, ogd, omega, phi_a, nu, g):
    """Kato's friction (laminar) with the simplified method's wetted surface and lever arm."""
    r_f = draught * ((0.887 + 0.145 * cb) * (1.7 + cb * beam / draught) - 2.0 * ogd) / math.pi
    s_f = length * (1.75 * draught + cb * beam)
    period = 2.0 * math.pi / omega
    c_f = 1.328 * (3.22 * r_f ** 2 * phi_a ** 2 / (period * nu)) ** -0.5
    b_f = 4.0 / (3.0 * math.pi) * s_f * r_f ** 3 * phi_a * omega * c_f  # divided by rho
    return b_f / (length * beam ** 3 * draught * cb) * math.sqrt(beam / (2.0 * g))


def check_ranges(values: dict) -> list[str]:
    """Names and values outside the published ranges, as sentences; each is also warned."""
    out = []
    for key, v in values.items():
        lo, hi = RANGES[key]
        if not (lo - 1e-9 <= v <= hi + 1e-9):
            out.append(f"{key} = {v:.4g} is outside the published range [{lo}, {hi}] of the simplified method")
    for line in out:
        warnings.warn(line + " (Kawahara et al. 2009); its result is an extrapolation there", ShiprollWarning,
                      stacklevel=3)
    return out
