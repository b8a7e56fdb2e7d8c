"""Section-based (strip-theory) wave damping in roll: a 2D source method on each section, deep water.

Each section (:func:`~shiproll.hull.damping.sections.section_contour`: a rounded rectangle where a round bilge fits
its area, otherwise its Lewis form) radiates waves
when it rolls about the axis through G. Its potential is a distribution of pulsating sources on the contour
(Frank's close-fit method) with the deep-water free-surface Green function (time factor ``exp(i omega t)``,
``k = omega^2 / g``, ``s = (z + zeta) + i |x - xi|``)::

    G = (ln r - ln r') / (2 pi) - Re[exp(k s) (E1(k s) + i pi)] / pi + i exp(k (z + zeta)) cos(k (x - xi))

which satisfies ``G_z = k G`` on ``z = 0`` and radiates outgoing waves. With ``d psi / dn = n_4`` (roll about G)
on the contour, ``B44' = rho omega Im int psi n_4 ds`` per unit length, and ``B44_W = int B44' dx`` along the
ship (zero speed, no interaction between sections, no end effects). The damping is also returned from the
energy of the radiated waves, ``rho omega (|C+|^2 + |C-|^2) / 2``, as a check of the solution.

Limits: a plain source method has irregular frequencies (the first near ``k B / 2 = (pi / 2) coth(pi d / B)``
for a rectangle, well above the roll frequency of a ship, ``omega_hat`` about 1.4 for B/d = 2.8); they are not
removed here. Strip theory ignores 3D end effects and forward speed (Ikeda's speed factor is applied outside).
"""

from __future__ import annotations

import math

import numpy as np
from scipy.special import exp1

from .sections import Sections, bilge_radius, g_depth_given, section_contour
from ...constants import G

_GAUSS_T, _GAUSS_W = np.polynomial.legendre.leggauss(6)


def _green_parts(px, pz, qx, qz, k):
    """G and its gradient with respect to the field point (px, pz), arrays broadcast."""
    dx, dz, dzi = px - qx, pz - qz, pz + qz
    r2, ri2 = dx * dx + dz * dz, dx * dx + dzi * dzi
    g = (0.5 * np.log(r2) - 0.5 * np.log(ri2)) / (2 * math.pi)
    gx = (dx / r2 - dx / ri2) / (2 * math.pi)
    gz = (dz / r2 - dzi / ri2) / (2 * math.pi)
    s = dzi + 1j * np.abs(dx)
    f = np.exp(k * s) * (exp1(k * s) + 1j * math.pi)
    df = k * f - 1.0 / s
    g = g - f.real / math.pi
    gz = gz - df.real / math.pi
    gx = gx - (df * 1j * np.sign(dx)).real / math.pi
    e = np.exp(k * dzi)
    g = g + 1j * e * np.cos(k * dx)
    gx = gx - 1j * k * e * np.sin(k * dx)
    gz = gz + 1j * k * e * np.cos(k * dx)
    return g, gx, gz


def radiation_2d(x, z, omega, mode, *, rho=1025.0, g=G):
    """2D radiation damping of a contour (points from one waterline to the other) for a normal velocity mode.

    ``mode(xm, zm, nx, nz)`` gives the normal velocity per unit velocity amplitude at panel midpoints.
    Returns ``(added_mass, damping, damping_from_waves)`` per unit length.
    """
    k = omega ** 2 / g
    x0, z0, x1, z1 = x[:-1], z[:-1], x[1:], z[1:]
    length = np.hypot(x1 - x0, z1 - z0)
    tx, tz = (x1 - x0) / length, (z1 - z0) / length
    nx, nz = tz, -tx  # into the fluid for points running port -> keel -> starboard
    xm, zm = 0.5 * (x0 + x1), 0.5 * (z0 + z1)
    if np.mean(nx * xm + nz * zm) < 0:
        nx, nz = -nx, -nz
    # quadrature points on every panel
    qx = 0.5 * (x0[:, None] + x1[:, None]) + 0.5 * _GAUSS_T[None, :] * (x1 - x0)[:, None]
    qz = 0.5 * (z0[:, None] + z1[:, None]) + 0.5 * _GAUSS_T[None, :] * (z1 - z0)[:, None]
    w = 0.5 * length[:, None] * _GAUSS_W[None, :]
    n = xm.size
    gval, gx, gz = _green_parts(xm[:, None, None], zm[:, None, None], qx[None], qz[None], k)
    dn = (gx * nx[:, None, None] + gz * nz[:, None, None])
    a = np.sum(dn * w[None], axis=2)
    p = np.sum(gval * w[None], axis=2)
    idx = np.arange(n)
    # self panels: the Rankine part is integrated exactly (normal derivative 0 on a straight panel, jump 1/2)
    h = 0.5 * length
    self_log = np.sum(0.5 * np.log((qx - xm[:, None]) ** 2 + (qz - zm[:, None]) ** 2) * w, axis=1) / (2 * math.pi)
    # (the Gauss points of a straight panel give exactly 0 for the Rankine normal derivative at its midpoint)
    a[idx, idx] = a[idx, idx] + 0.5
    p[idx, idx] = p[idx, idx] - self_log + 2 * h * (np.log(h) - 1.0) / (2 * math.pi)
    vn = mode(xm, zm, nx, nz)
    sigma = np.linalg.solve(a, vn.astype(complex))
    psi = p @ sigma
    force = np.sum(psi * vn * length)
    added, damping = -rho * force.real, rho * omega * force.imag
    # far field: psi -> C(+-) exp(k z) exp(-+ i k x)
    src = sigma * length
    c_plus = 1j * np.sum(src * np.exp(k * zm) * np.exp(1j * k * xm))
    c_minus = 1j * np.sum(src * np.exp(k * zm) * np.exp(-1j * k * xm))
    from_waves = rho * omega * (abs(c_plus) ** 2 + abs(c_minus) ** 2) / 2.0
    return added, damping, from_waves


def roll_mode(z_g):
    """Normal velocity of roll about (0, z_g) per unit angular velocity."""
    return lambda xm, zm, nx, nz: xm * nz - (zm - z_g) * nx


def strip_wave_damping(sections: Sections, omega, *, g_depth=None, rho=1025.0, g=G, n=32, return_sections=False,
                       og=None):
    """Zero-speed wave roll damping ``B44_W`` [N m s] about G by strip theory over the sections.

    ``g_depth`` is the depth of G below the waterline ``d - KG`` [m] (``og`` its old name, deprecated: it
    warns); ``n`` panels per side of each section (32 panels per side change the KVLCC2 result by under 1 %
    from 80).

    Examples
    --------
    >>> import numpy as np
    >>> from shiproll.hull.damping import Sections
    >>> s = Sections(x=[0.0, 10.0], beam=[2.0, 2.0], draught=[0.8, 0.8], area=[1.5, 1.5])
    >>> strip_wave_damping(s, 3.0, g_depth=0.0) > 0
    True
    """
    g_depth = g_depth_given(g_depth, og, "strip_wave_damping")
    r_b = bilge_radius(sections)
    per, check = [], []
    for b, d, area, r in zip(sections.beam, sections.draught, sections.area, r_b):
        x, z = section_contour(b, d, area, r, n=n)
        _, bw, bf = radiation_2d(x, z, omega, roll_mode(-g_depth), rho=rho, g=g)
        per.append(bw)
        check.append(bf)
    per, check = np.asarray(per), np.asarray(check)
    total = sections.integrate(per)
    if return_sections:
        return total, per, check
    return total
