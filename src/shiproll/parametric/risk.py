"""Parametric-roll risk of a hull over speed and heading: the Mathieu chart read at each operating point.

For each heading ``mu`` the ship sees the wave length ``lambda / |cos(mu)|`` along it; the hull is balanced
in that longitudinal wave (:func:`~shiproll.parametric.gz_in_waves`, upright only) to get its GM swing, and
the point ``(m omega_e / omega_m, h)`` is read off the damped Mathieu chart
(:func:`~shiproll.parametric.operating_points`). This is the quasi-static, longitudinal-wave approximation
(the transverse slope of an oblique wave is left out); near beam seas the wave along the ship becomes very
long and the swing vanishes.
"""

from __future__ import annotations

import math

import numpy as np

from .._metadata import attrs
from .._validation import positive_float
from .encounter import (encounter_frequency, floquet_points, frequency_ratio, gm_modulation, speeds_and_headings,
                        wave_frequency)
from .wave import gz_in_waves
from ..constants import G

N_CRESTS = 16
LONGEST = 20.0  # headings whose wave along the ship is longer than 20 wave lengths are left out (NaN)


def risk_over_headings(hull, omega_n, *, wave_length, wave_height, speed, heading, kg, zeta=0.0,
                       displacement=None, draught=None, rho=1025.0, g=G):
    """Floquet growth rate and stability of the upright ship over speeds and headings in a regular wave.

    Parameters
    ----------
    hull : shiproll.hull.Hull
    omega_n : float
        Natural roll frequency in calm water [rad/s].
    wave_length, wave_height : float
        The regular wave [m].
    speed, heading : array_like
        Ship speeds [m/s] and wave headings [rad] (0 following, ``pi`` head seas).
    kg : float
        Height of G above the keel [m].
    zeta : float, HullRollModel or callable
        Linear roll damping ratio [1]: one number for every speed, a hull roll model (its damping at each
        speed, Ikeda's speed terms) or a function of the speed [m/s].

    Returns
    -------
    xarray.Dataset
        Over ``ship_speed``: ``damping_ratio_at_speed``. Over ``ship_speed`` and ``wave_heading``: ``encounter_omega``, ``frequency_ratio``, ``modulation``,
        ``floquet_exponent``, ``stable`` (NaN where the wave along the ship is longer than 20 wave lengths
        or the ship rides with the waves).

    Examples
    --------
    >>> import math, numpy as np
    >>> from shiproll.hull import Hull
    >>> box = Hull.box(length=10.0, beam=4.0, depth=3.0, n=(4, 2, 2))
    >>> ds = risk_over_headings(box, 1.0, wave_length=10.0, wave_height=0.6, speed=[0.0], heading=[math.pi],
    ...                         kg=1.0, draught=1.0)
    >>> int(ds.modulation_harmonic[0, 0])   # a box in a wave of its own length: GM swings twice
    2
    """
    import xarray as xr

    from .damping import damping_law

    lam = positive_float("wave_length", wave_length)
    law, how = damping_law(zeta)
    U, mu = speeds_and_headings(speed, heading)
    z_at = np.array([law(u) for u in U])
    shape = (U.size, mu.size)
    out = {k: np.full(shape, np.nan) for k in ("encounter_omega", "frequency_ratio", "modulation",
                                               "modulation_harmonic", "floquet_exponent", "stable")}
    omega = wave_frequency(lam, g)
    w0 = positive_float("omega_n", omega_n)
    cache = {}
    for j, m in enumerate(mu):
        we = np.abs(encounter_frequency(omega, U, float(m), g))
        out["encounter_omega"][:, j] = we
        c = abs(math.cos(float(m)))
        if c < 1.0 / LONGEST:
            continue
        key = round(c, 12)
        if key not in cache:
            lam_x = lam / c
            crests = np.arange(N_CRESTS) * lam_x / N_CRESTS
            wave = gz_in_waves(hull, wave_length=lam_x, wave_height=wave_height, crest_positions=crests,
                               heel_angles=[0.0], displacement=displacement, draught=draught, kg=kg, rho=rho)
            gm_m, h, harmonic = gm_modulation(wave.gm_wave.values, crests, lam_x)
            cache[key] = (h, harmonic, w0 * math.sqrt(gm_m / float(wave.gm)))
        h, harmonic, wm = cache[key]
        out["frequency_ratio"][:, j] = frequency_ratio(omega, U, float(m), wm, harmonic, g)
        out["modulation"][:, j] = h
        out["modulation_harmonic"][:, j] = harmonic
    out["floquet_exponent"], out["stable"] = floquet_points(out["frequency_ratio"], out["modulation"], z_at[:, None])
    dims = ("ship_speed", "wave_heading")
    res = xr.Dataset({k: (dims, v, attrs(k)) for k, v in out.items()},
                     coords={"ship_speed": ("ship_speed", U, attrs("ship_speed")),
                             "wave_heading": ("wave_heading", mu, attrs("wave_heading"))})
    res["damping_ratio_at_speed"] = (("ship_speed",), z_at, attrs("damping_ratio_at_speed"))
    res.attrs.update(zeta=float(z_at[0]) if np.all(z_at == z_at[0]) else "at each speed: damping_ratio_at_speed",
                     damping=how, wave_length=lam, wave_height=float(wave_height), omega_n=float(omega_n))
    return res
