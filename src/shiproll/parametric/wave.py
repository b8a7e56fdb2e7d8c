"""GZ and GM of a hull balanced in a longitudinal regular wave, against the crest position.

The wave ``eta = (H / 2) cos(2 pi (X - x_c) / lambda)`` runs along the ship (head or following seas; the
hydrostatics are quasi-static: hydrostatic pressure up to the wave surface, without the Smith effect, the
decay of the wave pressure with depth). For each crest position
``x_c`` and heel ``phi`` the hull is balanced: the mean water level ``d`` (heave) and the trim ``theta`` are
found by Newton's method so that the displaced volume is the calm-water one and the centre of buoyancy lies
on the vertical through G in the longitudinal plane. Then

* ``GZ = (G - B) . h``, the horizontal lever across the waves, as in calm water
  (:meth:`shiproll.hull.Hull.gz`);
* upright, ``GM = (B - G) . n + I_T / V`` with ``I_T`` the transverse second moment of the wave waterplane
  (the waterline of each section stays straight across the ship, so the metacentric argument holds
  section by section). It is the metacentric height for a heel about the horizontal; the slope of
  ``gz_wave`` at 0 (heel about the hull's own x axis, inclined by the trim) differs from it by O(trim^2).

Head and following seas give the same quasi-static restoring at a crest position: the heading enters
through the encounter frequency only (:mod:`.encounter`).
"""

from __future__ import annotations

import math
import warnings

import numpy as np

from .._metadata import attrs
from .._validation import finite_array, nonnegative_float, positive_float, ShiprollWarning
from .._validation import heel_angles as heel_angles_checked
from ..hull.clipping import solve_plane_offset
from ..hull.hydrostatics import heel_frames, upright
from .wave_clip import refine_along_x, wave_integrals

DX_PER_WAVE_LENGTH = 40  # triangles span at most lambda / 40 along x
MAX_ITER = 40


class _Balance:
    """Newton on (d, theta) so that volume and longitudinal lever vanish, for one hull and wave."""

    def __init__(self, tri, volume, g_point, amplitude, wavenumber, length, free_trim, tol):
        self.tri, self.volume, self.g, self.a, self.k = tri, volume, g_point, amplitude, wavenumber
        self.length, self.free_trim, self.tol = length, free_trim, tol

    def state(self, phi, theta, d, crest):
        n, t, h = (v[0] for v in heel_frames(np.array([phi]), np.array([theta])))
        out = wave_integrals(self.tri, n, t, h, d, self.a, self.k, crest)
        return n, t, h, out

    def residual(self, phi, theta, d, crest):
        n, t, h, out = self.state(phi, theta, d, crest)
        r1 = (out["volume"] - self.volume) / out["area"]
        r2 = out["centre"][0] - float(self.g @ t)
        return np.array([r1, r2]), (n, t, h, out)

    def solve(self, phi, crest, d, theta):
        """``(d, theta, (n, t, h, integrals), converged)`` for one heel and crest position."""
        for _ in range(MAX_ITER):
            r, st = self.residual(phi, theta, d, crest)
            if not self.free_trim:
                r[1] = 0.0
            if np.all(np.abs(r) <= self.tol * self.length):
                return d, theta, st, True
            out = st[3]
            # d-derivatives in closed form: dV/dd = A_w, dM_u/dd = S_u
            vol, area = out["volume"], out["area"]
            j = np.empty((2, 2))
            j[0, 0] = 1.0  # r1 is the volume error over the waterplane area
            j[1, 0] = (out["area_moment"][0] - out["centre"][0] * area) / vol
            if self.free_trim:
                eps = 1e-6
                rt, _ = self.residual(phi, theta + eps, d, crest)
                j[:, 1] = (rt - r) / eps
                try:
                    step = np.linalg.solve(j, -r)
                except np.linalg.LinAlgError:
                    break
            else:
                step = np.array([-r[0], 0.0])
            if not np.all(np.isfinite(step)):
                break
            d += step[0]
            theta += float(np.clip(step[1], -0.1, 0.1))
        r, st = self.residual(phi, theta, d, crest)
        return d, theta, st, bool(np.all(np.abs(r[: 1 + self.free_trim]) <= 1e3 * self.tol * self.length))


def gz_in_waves(hull, *, wave_length, wave_height, crest_positions, heel_angles=None, displacement=None,
                draught=None, kg, lcg=None, rho=1025.0, free_trim=True, max_dx=None, tol=1e-11):
    """GM and GZ of a hull in a longitudinal regular wave, over crest positions and heel angles.

    Parameters
    ----------
    hull : shiproll.hull.Hull
        A closed hull (keel at z = 0, x forward).
    wave_length, wave_height : float
        Wave length ``lambda`` [m] and height ``H`` (crest to trough) [m]; ``H = 0`` gives calm water.
    crest_positions : array_like
        Positions ``x_c`` of a wave crest along the ship, in hull x [m] (one wave length covers a cycle).
    heel_angles : array_like, optional
        Heel angles [rad] in ``[0, pi]``; default 0 to 60 degrees in steps of 5.
    displacement, draught : float, optional
        Displacement mass [kg] or upright calm-water draught [m] (default the hull's design draught).
    kg : float
        Height of G above the keel [m].
    lcg : float, optional
        Longitudinal position of G [m]; default the calm upright LCB (no trim in calm water).
    rho : float
        Water density [kg/m^3].
    free_trim : bool
        Balance the trim as well as the heave (default); ``False`` holds the calm trim.
    max_dx : float, optional
        Longest extent along x of a mesh triangle [m]; default ``lambda / 40`` (or the hull length / 40).
    tol : float
        Balance tolerance relative to the hull length.

    Returns
    -------
    xarray.Dataset
        Over ``crest_position`` (and ``heel_angle``): ``gm_wave``, ``waterplane_inertia_wave``, ``kb_wave``
        (upright), ``gz_wave``, ``heave_wave`` (rise of the mean water level along the upward normal above
        its calm-water height at the same heel, untrimmed), ``trim_wave``; scalars ``wave_length``, ``wave_height``, ``gm`` (calm water).

    Examples
    --------
    >>> import numpy as np
    >>> from shiproll.hull import Hull
    >>> box = Hull.box(length=10.0, beam=4.0, depth=3.0, n=(4, 2, 2))
    >>> ds = gz_in_waves(box, wave_length=10.0, wave_height=0.6, crest_positions=[0.0], heel_angles=[0.0],
    ...                  draught=1.0, kg=1.0)
    >>> round(float(ds.gm_wave[0]) - float(ds.gm), 4)   # a wall-sided box gains H^2 / (16 T)
    0.0225
    """
    import xarray as xr

    lam = positive_float("wave_length", wave_length)
    height = nonnegative_float("wave_height", wave_height)
    if height > lam / 7.0:
        raise ValueError(f"wave_height={height:g} m is steeper than the breaking limit lambda / 7 = {lam / 7:g} m; "
                         "give a lower wave or a longer one")
    xc = finite_array("crest_positions", np.atleast_1d(crest_positions))
    if heel_angles is None:
        heel_angles = np.radians(np.arange(0.0, 61.0, 5.0))
    phi = heel_angles_checked("heel_angles", heel_angles)
    if kg is None:
        raise ValueError("gz_in_waves needs kg=... [m], the height of G above the keel")
    T = hull._resolve_draught(draught, displacement, rho)
    base = hull.triangle_vertices
    length = float(np.ptp(base[..., 0]))
    dx = positive_float("max_dx", max_dx) if max_dx is not None else min(lam, length) / DX_PER_WAVE_LENGTH
    tri = refine_along_x(base, dx)
    calm = upright(base, T)
    vol = float(calm["volume"])
    xg = float(calm["centroid"][0]) if lcg is None else float(lcg)
    gpt = np.array([xg, 0.0, float(kg)])
    bal = _Balance(tri, vol, gpt, 0.5 * height, 2.0 * math.pi / lam, length, bool(free_trim), float(tol))

    shape = (xc.size, phi.size)
    gz, heave, trim = np.full(shape, np.nan), np.full(shape, np.nan), np.full(shape, np.nan)
    gm, it, kb = np.full(xc.size, np.nan), np.full(xc.size, np.nan), np.full(xc.size, np.nan)
    failed = 0
    angles = np.concatenate([[0.0], phi])
    starts = solve_plane_offset(base, heel_frames(angles, np.zeros_like(angles))[0], vol)
    up = np.full((3, xc.size), np.nan)  # the upright gz, heave, trim, reused for a heel of 0
    for j, ang in enumerate(angles):
        if j > 0 and ang == 0.0:
            gz[:, j - 1], heave[:, j - 1], trim[:, j - 1] = up
            continue
        d, theta = float(starts[j]), 0.0
        for i, c in enumerate(xc):
            d, theta, (n, t, h, out), ok = bal.solve(float(ang), float(c), d, theta)
            if not ok:
                failed += 1
                d, theta = float(starts[j]), 0.0
                continue
            b = out["centre"][0] * t + out["centre"][1] * h + (out["centre"][2] + d) * n
            row = (float((gpt - b) @ h), d - float(starts[j]), theta)
            if j == 0:
                itr = out["area_vv"] - out["area_moment"][1] ** 2 / out["area"]
                gm[i] = float((b - gpt) @ n) + itr / out["volume"]
                it[i] = itr
                kb[i] = b[2]
                up[:, i] = row
            else:
                gz[i, j - 1], heave[i, j - 1], trim[i, j - 1] = row
    if failed:
        warnings.warn(f"the hull could not be balanced in the wave at {failed} of {angles.size * xc.size} "
                      "(heel, crest) points, left NaN; the wave may lift the hull out or submerge the deck",
                      ShiprollWarning, stacklevel=2)
    calm_gm = float(calm["centroid"][2]) + _calm_bm(calm, vol) - float(kg)
    cp, ha = ("crest_position",), ("crest_position", "heel_angle")
    ds = xr.Dataset(
        {"gm_wave": (cp, gm, attrs("gm_wave")),
         "waterplane_inertia_wave": (cp, it, attrs("waterplane_inertia_wave")),
         "kb_wave": (cp, kb, attrs("kb_wave")),
         "gz_wave": (ha, gz, attrs("gz_wave")),
         "heave_wave": (ha, heave, attrs("heave_wave")),
         "trim_wave": (ha, trim, attrs("trim_wave")),
         "wave_length": ((), lam, attrs("wave_length")),
         "wave_height": ((), height, attrs("wave_height")),
         "gm": ((), calm_gm, attrs("gm"))},
        coords={"crest_position": ("crest_position", xc, attrs("crest_position")),
                "heel_angle": ("heel_angle", phi, attrs("heel_angle"))},
    )
    ds.attrs.update(hull=hull.name, draught=T, kg=float(kg), lcg=xg, displacement=rho * vol, rho=rho,
                    free_trim=int(bool(free_trim)), max_dx=dx, panels=int(len(tri)))
    return ds


def _calm_bm(calm, vol):
    awp = float(calm["area"])
    yf = float(calm["area_moment"][1]) / awp
    return float(calm["area_second"][1, 1] - awp * yf**2) / vol
