"""One wave case on the Mathieu chart: is the upright roll stable at every speed and in head and following seas?

For a regular wave of length ``lambda`` (deep water, ``omega = sqrt(2 pi g / lambda)``) with the GM of the ship
swinging about its mean ``GM_m`` by the relative amplitude ``h``, ``m`` times per encounter
(:func:`shiproll.parametric.gm_modulation`), the linearised roll

    phi'' + 2 zeta omega_m phi' + omega_m^2 (1 + h cos(m omega_e t)) phi = 0,   omega_m = omega_n sqrt(GM_m / GM_C)

is integrated over one period for its Floquet multipliers (:func:`shiproll.parametric.mathieu_chart`) at speeds
from 0 to the service speed, in head seas (``omega_e = omega + omega^2 U / g``) and following seas
(``|omega - omega^2 U / g|``). The speeds where the ratio ``m omega_e / omega_m`` is exactly 2 or 1 (the
centres of the first two tongues) are added to the evenly spaced ones, so a narrow tongue is not stepped over.
Points with a ratio below :data:`MIN_RATIO` (the ship nearly riding with the wave) are not evaluated: the
tongues there are of order ``h^8`` and narrower.
"""

from __future__ import annotations

import math

import numpy as np

from .._validation import count, nonnegative_float, positive_float
from ..parametric import mathieu_chart, wave_frequency

from ..constants import G
MIN_RATIO = 0.25
HEADINGS = (0.0, math.pi)  # following, head seas


def tongue_speeds(omega, target, service_speed, g=G):
    """Speeds in ``[0, service_speed]`` where the encounter frequency is ``target`` [rad/s], head or following.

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
        if 0.0 <= u <= service_speed:
            out.append(float(u))
    return sorted(set(out))


def case_stability(*, gm_mean, modulation, harmonic, gm_calm, omega_n, wave_length, service_speed, zeta,
                   n_speeds=21, g=G):
    """Floquet stability of one wave case over speed and heading.

    Parameters
    ----------
    gm_mean, modulation, harmonic : float, float, int
        ``GM_m`` [m], ``h`` [1] and ``m`` from :func:`shiproll.parametric.gm_modulation`.
    gm_calm : float
        Calm-water GM ``GM_C`` [m] (``omega_n`` belongs to it).
    omega_n : float
        Natural roll frequency in calm water [rad/s].
    wave_length : float
        Wave length [m].
    service_speed : float
        Highest speed [m/s], >= 0.
    zeta : float
        Linear roll damping ratio [1].
    n_speeds : int
        Evenly spaced speeds from 0 to ``service_speed`` (the tongue centres are added).

    Returns
    -------
    dict
        ``speed`` [m/s], ``heading`` [rad], ``frequency_ratio`` and ``floquet_exponent`` over
        ``(speed, heading)`` (NaN below :data:`MIN_RATIO`), ``unstable`` (bool, same shape), ``c_i``
        (1 where any point is unstable), ``unstable_speed`` (lowest unstable speed, or NaN) and
        ``unstable_ratio`` (the frequency ratio there), ``max_exponent``.

    Examples
    --------
    >>> out = case_stability(gm_mean=1.0, modulation=0.3, harmonic=1, gm_calm=1.0, omega_n=0.5,
    ...                      wave_length=100.0, service_speed=10.0, zeta=0.01)
    >>> out["c_i"]
    1
    """
    gm_m = positive_float("gm_mean", gm_mean)
    h = nonnegative_float("modulation", modulation)
    w0 = positive_float("omega_n", omega_n)
    gmc = positive_float("gm_calm", gm_calm)
    Vs = nonnegative_float("service_speed", service_speed)
    zeta = nonnegative_float("zeta", zeta)
    n = count("n_speeds", n_speeds, minimum=2)
    m = int(harmonic)
    wm = w0 * math.sqrt(gm_m / gmc)
    omega = wave_frequency(wave_length, g)
    speeds = set(np.linspace(0.0, Vs, n).tolist())
    for target in (2.0, 1.0):
        speeds.update(tongue_speeds(omega, target * wm / m, Vs, g))
    U = np.array(sorted(speeds))
    mu = np.array(HEADINGS)
    we = np.abs(omega - omega**2 * U[:, None] * np.cos(mu[None, :]) / g)
    ratio = m * we / wm
    expo = np.full(ratio.shape, np.nan)
    ok = ratio >= MIN_RATIO
    if ok.any():
        chart = mathieu_chart(ratio[ok], [h], zeta)
        expo[ok] = chart.floquet_exponent.values[:, 0]
        unstable = np.zeros(ratio.shape, bool)
        unstable[ok] = chart.stable.values[:, 0] == 0
    else:
        unstable = np.zeros(ratio.shape, bool)
    any_u = unstable.any(axis=1)
    first = np.argwhere(unstable)
    return {"unstable_ratio": float(ratio[tuple(first[0])]) if first.size else float("nan"),"speed": U, "heading": mu, "frequency_ratio": ratio, "floquet_exponent": expo, "unstable": unstable,
            "c_i": int(unstable.any()), "unstable_speed": float(U[any_u].min()) if any_u.any() else float("nan"),
            "max_exponent": float(np.nanmax(expo)) if np.isfinite(expo).any() else float("nan"),
            "natural_omega_wave": wm, "wave_omega": omega}
