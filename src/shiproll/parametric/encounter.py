"""Where a ship sits on the Mathieu chart: encounter frequency and GM modulation at a speed and heading.

A regular wave of frequency ``omega`` (deep water, ``k = omega^2 / g``) met at speed ``U`` and heading ``mu``
(the direction the waves travel to, relative to the ship's course: 0 following seas, ``pi`` head seas, as
``wave_heading`` elsewhere in the package) is encountered at

    omega_e = omega - k U cos(mu) = omega - omega^2 U cos(mu) / g,

its magnitude where the ship overtakes the waves (``omega_e < 0``). The GM of the ship balanced in the
wave (:func:`~shiproll.parametric.gz_in_waves`) swings between ``GM_min`` and ``GM_max`` once per
encounter period; its mean ``GM_m`` sets the natural frequency ``omega_m = omega_0 sqrt(GM_m / GM_0)`` (``omega_0`` at the
calm-water ``GM_0``) and the modulation ``h``, its relative swing (:func:`gm_modulation`: the largest
harmonic over the crest position, or ``(GM_max - GM_min) / (2 GM_m)``, the ``Delta GM / (2 GM)`` of the IMO
parametric-roll criteria).
"""

from __future__ import annotations

import math

import numpy as np

from .._metadata import attrs
from .._validation import finite_array, positive_float
from .mathieu import mathieu_chart

from ..constants import G


def speeds_and_headings(speed, heading):
    """Ship speeds [m/s] (>= 0) and headings [rad] as 1-D arrays, checked."""
    U = finite_array("speed", np.atleast_1d(speed))
    if (U < 0).any():
        raise ValueError(f"speed must be zero or positive, got {U.min():g} m/s; give the heading for the direction")
    return U, finite_array("heading", np.atleast_1d(heading))


def encounter_frequency(omega, speed, heading, g=G):
    """Encounter angular frequency ``omega - omega^2 U cos(mu) / g`` [rad/s] (signed; broadcast).

    Parameters
    ----------
    omega : array_like
        Wave angular frequency [rad/s].
    speed : array_like
        Ship speed [m/s].
    heading : array_like
        Direction the waves travel to relative to the course [rad]: 0 following, ``pi`` head seas.
    g : float
        Gravity [m/s^2].

    Examples
    --------
    >>> round(float(encounter_frequency(0.5, 5.0, math.pi)), 4)   # head seas: met more often
    0.6274
    """
    omega = np.asarray(omega, float)
    return omega - omega**2 * np.asarray(speed, float) * np.cos(np.asarray(heading, float)) / g


def frequency_ratio(omega, speed, heading, natural_omega, harmonic=1, g=G):
    """The Mathieu chart's abscissa ``m |omega_e| / omega_m`` of a wave ``omega`` [rad/s] met at ``speed`` [m/s]
    and ``heading`` [rad], for a GM swinging ``m = harmonic`` times per encounter around the natural frequency
    ``omega_m`` [rad/s] at its mean.

    Examples
    --------
    >>> round(float(frequency_ratio(0.5, 3.924, math.pi, 0.3)), 6)   # omega_e = 0.6 in head seas: twice 0.3
    2.0
    """
    return harmonic * np.abs(encounter_frequency(omega, speed, heading, g)) / natural_omega


def tongue_speeds(omega, target, max_speed, g=G):
    """Speeds in ``[0, max_speed]`` [m/s] where a wave ``omega`` [rad/s] is met at the encounter frequency
    ``target`` [rad/s], in head or following seas (the inverse of :func:`encounter_frequency`).

    Examples
    --------
    >>> w = 0.5
    >>> [round(u, 4) for u in tongue_speeds(w, 0.6, 20.0)]   # head seas: (0.6 - 0.5) g / 0.25
    [3.924]
    """
    out = []
    for u in ((target - omega) * g / omega**2,      # head seas: omega_e = omega + omega^2 U / g
              (omega - target) * g / omega**2,      # following, ship slower than the waves
              (omega + target) * g / omega**2):     # following, ship overtaking the waves
        if 0.0 <= u <= max_speed:
            out.append(float(u))
    return sorted(set(out))


def floquet_points(ratio, modulation, zeta):
    """Floquet exponent and stability of the damped Mathieu equation at many chart points.

    Parameters
    ----------
    ratio, modulation, zeta : array_like, broadcast together
        Frequency ratios [1] (NaN or <= 1e-9: no point, left NaN), modulations ``h`` [1] and damping ratios [1].

    Returns
    -------
    (exponent, stable) : ndarrays of the broadcast shape, NaN where there is no point.

    Examples
    --------
    >>> e, s = floquet_points([2.0, 1.5], 0.3, 0.02)
    >>> s.tolist()
    [0.0, 1.0]
    """
    r, h, z = np.broadcast_arrays(*(np.asarray(x, float) for x in (ratio, modulation, zeta)))
    shape = r.shape
    r, h, z = (np.atleast_1d(x).ravel() for x in (r, h, z))
    expo = np.full(r.shape, np.nan)
    stable = np.full(r.shape, np.nan)
    for i in np.flatnonzero(r > 1e-9):
        ds = mathieu_chart([r[i]], [h[i]], float(z[i]))
        expo[i] = float(ds.floquet_exponent[0, 0])
        stable[i] = float(ds.stable[0, 0])
    return expo.reshape(shape), stable.reshape(shape)


def wave_frequency(wave_length, g=G):
    """Deep-water angular frequency ``sqrt(2 pi g / lambda)`` [rad/s] of a wave of length ``lambda`` [m].

    Examples
    --------
    >>> round(wave_frequency(320.0), 4)   # a wave as long as a VLCC
    0.4389
    """
    return math.sqrt(2.0 * math.pi * g / positive_float("wave_length", wave_length))


def gm_modulation(gm_wave, crest_positions=None, wave_length=None):
    """``(GM_m, h, m)``: mean GM [m], relative amplitude of its swing [1], swings per encounter period.

    With the crest positions evenly spaced over one wave length the swing is the largest harmonic of GM
    over the crest position: ``GM = GM_m (1 + h cos(m k x_c + ...)) + ...``, so the restoring varies at
    ``m omega_e`` (``m = 1`` for a ship whose GM differs between crest and trough amidships; a wall-sided
    ship in a wave of its own length swings twice). Otherwise the half swing over the mean,
    ``h = (GM_max - GM_min) / (GM_max + GM_min)``, with ``m = 1``.

    Examples
    --------
    >>> gm_modulation([1.0, 1.5, 2.0, 1.5])
    (1.5, 0.3333333333333333, 1)
    >>> mean, h, m = gm_modulation([2.0, 1.0, 2.0, 1.0], [0.0, 25.0, 50.0, 75.0], 100.0)
    >>> float(mean), float(h), m
    (1.5, 0.3333333333333333, 2)
    """
    gm = finite_array("gm_wave", np.atleast_1d(gm_wave))
    m = 1
    if crest_positions is not None and wave_length is not None:
        xc = np.asarray(crest_positions, float)
        lam = float(wave_length)
        if xc.size >= 2 and abs((xc[-1] - xc[0]) - lam) < 1e-9 * lam:
            xc, gm = xc[:-1], gm[:-1]
        even = xc.size >= 4 and np.allclose(np.diff(xc), lam / xc.size, rtol=1e-6, atol=1e-9 * lam)
    else:
        even = False
    if even:
        spec = np.fft.rfft(gm) / gm.size
        mean = float(spec[0].real)
        amps = 2.0 * np.abs(spec[1:])
        if gm.size % 2 == 0:
            amps[-1] /= 2.0
        m = int(np.argmax(amps)) + 1
        swing = float(amps[m - 1])
    else:
        lo, hi = float(gm.min()), float(gm.max())
        mean = 0.5 * (lo + hi)
        swing = 0.5 * (hi - lo)
    if mean <= 0:
        raise ValueError(f"the mean GM in the wave is {mean:g} m, not positive; the upright ship is unstable in "
                         "this wave on average and the Mathieu chart does not apply (lower KG or the wave)")
    return mean, swing / mean, m


def operating_points(wave, omega_n, *, speed, heading, zeta=0.0, g=G):
    """The ship's points on the Mathieu chart over speeds and headings, with their stability.

    Parameters
    ----------
    wave : xarray.Dataset
        From :func:`~shiproll.parametric.gz_in_waves` over crest positions covering one wave length
        (``gm_wave``, ``gm``, ``wave_length`` are read).
    omega_n : float
        Natural roll frequency in calm water [rad/s] (at the calm-water GM).
    speed : array_like
        Ship speeds [m/s], >= 0.
    heading : array_like
        Wave headings [rad] (0 following, ``pi`` head seas). The GM swing is the one of the longitudinal wave
        of ``wave``; at an oblique heading the ship sees the wave length ``lambda / |cos(mu)|`` along it, so
        compute ``wave`` for that length to place oblique points properly.
    zeta : float, HullRollModel or callable
        Linear roll damping ratio [1]: one number for every speed, a hull roll model (its damping at each
        speed, Ikeda's speed terms) or a function of the speed [m/s].
    g : float
        Gravity [m/s^2].

    Returns
    -------
    xarray.Dataset
        Over ``ship_speed``: ``damping_ratio_at_speed``. Over ``ship_speed`` and ``wave_heading``:
        ``encounter_omega`` [rad/s, magnitude], ``frequency_ratio``
        ``m omega_e / omega_m`` (the chart's abscissa; ``m`` = ``modulation_harmonic``, see :func:`gm_modulation`), ``floquet_exponent``, ``stable`` (NaN where the ship rides with the waves,
        ``omega_e = 0``); scalars ``modulation`` ``h`` and ``natural_omega_wave``, the natural frequency at the mean GM.

    Examples
    --------
    A GM of 2 m swinging by 20 % once per 200 m wave, met head on at the speed where the encounter frequency is
    twice the natural one (the principal tongue):

    >>> import math, numpy as np, xarray as xr
    >>> wave = xr.Dataset({"gm_wave": ("crest_position", [1.6, 2.0, 2.4, 2.0]), "gm": ((), 2.0),
    ...                    "wave_length": ((), 200.0)}, coords={"crest_position": [0.0, 50.0, 100.0, 150.0]})
    >>> w = wave_frequency(200.0)
    >>> u = (0.8 - w) * 9.81 / w**2
    >>> pts = operating_points(wave, 0.4, speed=[u], heading=[math.pi], zeta=0.02)
    >>> round(float(pts.frequency_ratio[0, 0]), 6), int(pts.stable[0, 0])
    (2.0, 0)
    """
    import xarray as xr

    from .damping import damping_law

    w0 = positive_float("omega_n", omega_n)
    law, how = damping_law(zeta)
    U, mu = speeds_and_headings(speed, heading)
    z_at = np.array([law(u) for u in U])
    gm_m, h, harmonic = gm_modulation(wave["gm_wave"].values, wave["crest_position"].values,
                                      float(wave["wave_length"]))
    gm0 = float(wave["gm"])
    if gm0 <= 0:
        raise ValueError(f"the calm-water GM is {gm0:g} m; omega_n needs a positive GM")
    wm = w0 * math.sqrt(gm_m / gm0)
    omega = wave_frequency(float(wave["wave_length"]), g)
    we = np.abs(encounter_frequency(omega, U[:, None], mu[None, :], g))
    ratio = frequency_ratio(omega, U[:, None], mu[None, :], wm, harmonic, g)
    expo, stable = floquet_points(ratio, h, z_at[:, None])
    dims = ("ship_speed", "wave_heading")
    out = xr.Dataset(
        {"encounter_omega": (dims, we, attrs("encounter_omega")),
         "frequency_ratio": (dims, ratio, attrs("frequency_ratio")),
         "floquet_exponent": (dims, expo, attrs("floquet_exponent")),
         "stable": (dims, stable, attrs("stable")),
         "damping_ratio_at_speed": (("ship_speed",), z_at, attrs("damping_ratio_at_speed")),
         "modulation": ((), h, attrs("modulation")),
         "natural_omega_wave": ((), wm, attrs("natural_omega_wave")),
         "modulation_harmonic": ((), harmonic, attrs("modulation_harmonic"))},
        coords={"ship_speed": ("ship_speed", U, attrs("ship_speed")),
                "wave_heading": ("wave_heading", mu, attrs("wave_heading"))},
    )
    out.attrs.update(zeta=float(z_at[0]) if np.all(z_at == z_at[0]) else "at each speed: damping_ratio_at_speed",
                     damping=how, gm_mean=gm_m, wave_omega=omega)
    return out
