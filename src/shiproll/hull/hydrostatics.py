"""Upright hydrostatics and large-angle GZ of a closed hull mesh, exact on the polyhedron.

Hull axes: x forward, y to port, z up from the keel. A heel ``phi`` > 0 to starboard turns the upward
normal of the waterplane, seen in hull axes, into ``n = (0, sin phi, cos phi)``. The submerged part is
``n . p <= d``; ``d`` is found so that the displaced volume stays the same (free sinkage), trim held.
``GZ = (G - B) . (0, cos phi, -sin phi)``, the horizontal lever of the weight and the buoyancy, positive
when it rights the ship.
"""

from __future__ import annotations

import math
import warnings

import numpy as np

from .._validation import ShiprollWarning
from .clipping import solve_plane_offset, submerged_sums as submerged_integrals

from ..constants import G


def upright(tri, draught):
    """Integrals of the upright hull below ``z = draught``: volume, centroid, waterplane (dict)."""
    n = np.array([[0.0, 0.0, 1.0]])
    d = np.array([float(draught)])
    apex = np.array([[0.0, 0.0, float(draught)]])
    out = submerged_integrals(tri, n, d, apex)
    return {k: v[0] for k, v in out.items()}


def draught_for_volume(tri, volume):
    """Upright draught [m] (keel at 0) with the given displaced volume [m^3]."""
    return float(solve_plane_offset(tri, np.array([[0.0, 0.0, 1.0]]), float(volume))[0])


def hydrostatics_values(tri, draught, kg, rho=1025.0, g=G):
    """Plain numbers of the upright hydrostatics at a draught (see :meth:`Hull.hydrostatics`)."""
    u = upright(tri, draught)
    vol = float(u["volume"])
    awp = float(u["area"])
    with np.errstate(divide="ignore", invalid="ignore"):
        xf, yf = (u["area_moment"][:2] / awp) if awp > 0 else (math.nan, math.nan)
    # second moments about the centre of flotation (parallel-axis theorem)
    s = u["area_second"]
    it = float(s[1, 1] - awp * yf**2) if awp > 0 else 0.0
    il = float(s[0, 0] - awp * xf**2) if awp > 0 else 0.0
    kb = float(u["centroid"][2])
    bm = it / vol
    bml = il / vol
    gm = kb + bm - kg if kg is not None else math.nan
    return dict(
        draught=float(draught), displacement_volume=vol, displacement=rho * vol,
        lcb=float(u["centroid"][0]), tcb=float(u["centroid"][1]), kb=kb,
        waterplane_area=awp, lcf=float(xf), tcf=float(yf),
        waterplane_inertia_transverse=it, waterplane_inertia_longitudinal=il,
        bm=bm, bml=bml, km=kb + bm, kg=(math.nan if kg is None else float(kg)), gm=gm,
        gml=(kb + bml - kg if kg is not None else math.nan),
        roll_stiffness=(rho * g * vol * gm if kg is not None else math.nan),
        tonnes_per_cm=rho * awp * 0.01 / 1000.0,
    )


def heel_frames(phi, theta):
    """Upward normal ``n``, longitudinal ``t`` and transverse ``h`` earth-horizontal directions in hull axes.

    Heel ``phi`` to starboard, trim ``theta`` bow down: ``n = (-sin theta, sin phi cos theta, cos phi cos theta)``.
    """
    n = np.stack([-np.sin(theta), np.sin(phi) * np.cos(theta), np.cos(phi) * np.cos(theta)], axis=1)
    ex = np.array([1.0, 0.0, 0.0])
    t = ex[None, :] - n[:, :1] * n
    t /= np.linalg.norm(t, axis=1)[:, None]
    h = np.cross(n, t)
    return n, t, h


def _float_at(tri, phi, theta, volume):
    n, t, h = heel_frames(phi, theta)
    d = solve_plane_offset(tri, n, float(volume))
    out = submerged_integrals(tri, n, d, n * d[:, None])
    return n, t, h, d, out


def gz_values(tri, phi, volume, kg, free_trim=False, xg=None, tol=1e-12, max_iter=40):
    """GZ [m], the re-floated plane offsets and centres of buoyancy at heel angles ``phi`` [rad].

    With ``free_trim`` the trim is found at each heel so that B and G stay on one vertical in the
    longitudinal plane (G at ``x = xg``, default the upright LCB), by the secant method on the trim.

    Returns
    -------
    dict: ``gz`` (k,), ``offset`` (k,) plane offsets along the heeled upward normal [m], ``centre`` (k, 3),
    ``trim`` (k,) [rad, bow down], ``volume`` (k,).
    """
    phi = np.asarray(phi, float)
    theta = np.zeros_like(phi)
    n, t, h, d, out = _float_at(tri, phi, theta, volume)
    if free_trim:
        if xg is None:
            up = upright(tri, float(solve_plane_offset(tri, np.array([[0.0, 0.0, 1.0]]), float(volume))[0]))
            xg = float(up["centroid"][0])
        gpt = np.array([float(xg), 0.0, float(kg)])
        length = float(np.ptp(tri[..., 0]))

        def lever(out, t):
            return np.einsum("kj,kj->k", out["centroid"] - gpt[None, :], t)

        f0 = lever(out, t)
        th1 = np.full_like(phi, 1e-3)
        n, t, h, d, out = _float_at(tri, phi, th1, volume)
        f1 = lever(out, t)
        th0 = theta
        for _ in range(int(max_iter)):
            done = np.abs(f1) <= tol * length
            if done.all():
                break
            with np.errstate(divide="ignore", invalid="ignore"):
                step = np.where(done, 0.0, -f1 * (th1 - th0) / (f1 - f0))
            step = np.where(np.isfinite(step), np.clip(step, -0.2, 0.2), 0.0)
            th0, f0 = th1, f1
            th1 = th1 + step
            n, t, h, d, out = _float_at(tri, phi, th1, volume)
            f1 = lever(out, t)
        theta = th1
    b = out["centroid"]
    gpt = np.array([0.0, 0.0, float(kg)])
    gz = np.einsum("kj,kj->k", gpt[None, :] - b, h)
    return dict(gz=gz, offset=d, centre=b, volume=out["volume"], trim=theta)


def loll_angle(phi, gz):
    """First angle above 0 where a GZ that starts negative turns positive [rad] (NaN if none)."""
    for i in range(1, len(phi)):
        if gz[i - 1] <= 0 < gz[i]:
            return float(phi[i - 1] - gz[i - 1] * (phi[i] - phi[i - 1]) / (gz[i] - gz[i - 1]))
    return math.nan


def warn_negative_gm(gm, phi, gz):
    """Warn, with the angle of loll, when GM < 0."""
    loll = loll_angle(phi, gz)
    where = f"it lolls to {math.degrees(loll):.1f} deg" if math.isfinite(loll) else "no angle of loll was found up to 180 deg"
    warnings.warn(
        f"GM = {gm:.4g} m is negative (KG above the metacentre): the ship is unstable upright and {where}; "
        "lower KG if this is not intended",
        ShiprollWarning,
        stacklevel=3,
    )
    return loll
