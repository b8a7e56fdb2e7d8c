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

from ..parametric.damping import damping_law  # noqa: F401  (the reports describe it)
from .._validation import count, nonnegative_float, positive_float
from ..parametric import mathieu_chart, wave_frequency
from ..parametric.encounter import frequency_ratio, tongue_speeds  # noqa: F401  (check 2 takes them from here)

from ..constants import G, KNOT
MIN_RATIO = 0.25
STABLE_TOL = 1e-7  # the tolerance of mathieu_chart: stable where the largest multiplier is at most 1 + tol
HEADINGS = (0.0, math.pi)  # following, head seas


def damping_line(law, how, service_speed, knot=KNOT) -> str:
    """The damping ratio a report prints: one number, or its values at 0 and at the service speed.

    Examples
    --------
    >>> damping_line(lambda u: 0.01, "the same at every speed", 5.0)
    '0.01'
    """
    z0, zs = law(0.0), law(service_speed)
    if how == "the same at every speed":
        return f"{z0:g}"
    return f"{how}: {z0:.5g} at 0 kn, {zs:.5g} at {service_speed / knot:.2f} kn"


def band_arrays(bands):
    """``(lower, upper)`` arrays over ``(case, heading, band)`` [m/s] of per-case, per-heading band lists, NaN-padded."""
    k = len(bands)
    nb = max([1] + [len(per) for case in bands for per in case])
    lo = np.full((k, len(HEADINGS), nb), np.nan)
    hi = np.full((k, len(HEADINGS), nb), np.nan)
    for i, case in enumerate(bands):
        for b, per in enumerate(case):
            for j, (a, c) in enumerate(per):
                lo[i, b, j], hi[i, b, j] = a, c
    return lo, hi


def _bands(U, unstable, evaluated, margin):
    """Unstable speed intervals ``[(lower, upper), ...]`` of one heading, edges refined where ``margin`` changes
    sign (``margin(u) > 0`` unstable) between an evaluated stable and an unstable speed."""
    from scipy.optimize import brentq

    out = []
    n = U.size
    i = 0
    while i < n:
        if not unstable[i]:
            i += 1
            continue
        j = i
        while j + 1 < n and unstable[j + 1]:
            j += 1
        lo = U[i] if i == 0 or not evaluated[i - 1] else brentq(margin, U[i - 1], U[i], xtol=1e-6, rtol=1e-12)
        hi = U[j] if j == n - 1 or not evaluated[j + 1] else brentq(margin, U[j], U[j + 1], xtol=1e-6, rtol=1e-12)
        out.append((float(lo), float(hi)))
        i = j + 1
    return out


def describe_bands(bands, service_speed, knot=KNOT) -> str:
    """One heading's unstable speed bands in words.

    Examples
    --------
    >>> describe_bands([(15.87 * KNOT, 16.09 * KNOT)], 17.0 * KNOT)
    'unstable 15.87-16.09 kn (stable elsewhere from 0 to 17.00 kn)'
    >>> describe_bands([], 17.0 * KNOT)
    'stable from 0 to 17.00 kn'
    """
    top = service_speed / knot
    if not bands:
        return f"stable from 0 to {top:.2f} kn"
    if len(bands) == 1 and bands[0][0] <= 0.0 and bands[0][1] >= service_speed * (1 - 1e-12):
        return f"unstable at every speed from 0 to {top:.2f} kn"
    parts = [f"{lo / knot:.2f}-{hi / knot:.2f} kn" for lo, hi in bands]
    return "unstable " + ", ".join(parts) + f" (stable elsewhere from 0 to {top:.2f} kn)"


def case_stability(*, gm_mean, modulation, harmonic, gm_calm, omega_n, wave_length, service_speed, zeta,
                   n_speeds=21, g=G):
    """Floquet stability of one wave case over speed and heading, with the unstable speed bands.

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
    zeta : float, callable or HullRollModel
        Linear roll damping ratio [1]: one for every speed, a function of the speed [m/s], or a hull roll model
        whose damping is taken at each speed (:func:`damping_law`).
    n_speeds : int
        Evenly spaced speeds from 0 to ``service_speed`` (the tongue centres and the speeds half way to their
        undamped edges are added).

    Returns
    -------
    dict
        ``speed`` [m/s], ``heading`` [rad], ``damping_ratio`` over ``speed``, ``frequency_ratio`` and
        ``floquet_exponent`` over ``(speed, heading)`` (NaN below :data:`MIN_RATIO`), ``unstable`` (bool, same
        shape), ``bands`` (per heading a list of unstable ``(lower, upper)`` speeds [m/s], each edge found by
        root finding on the largest Floquet multiplier between the speeds evaluated), ``c_i`` (1 where any
        point is unstable), ``unstable_speed`` (the lowest band's lower edge, or NaN) and ``unstable_ratio``
        (the frequency ratio there), ``max_exponent``.

    Examples
    --------
    >>> out = case_stability(gm_mean=1.0, modulation=0.3, harmonic=1, gm_calm=1.0, omega_n=0.5,
    ...                      wave_length=100.0, service_speed=10.0, zeta=0.01)
    >>> out["c_i"], len(out["bands"][1])
    (1, 1)
    """
    gm_m = positive_float("gm_mean", gm_mean)
    h = nonnegative_float("modulation", modulation)
    w0 = positive_float("omega_n", omega_n)
    gmc = positive_float("gm_calm", gm_calm)
    Vs = nonnegative_float("service_speed", service_speed)
    law, _ = damping_law(zeta)
    n = count("n_speeds", n_speeds, minimum=2)
    m = int(harmonic)
    wm = w0 * math.sqrt(gm_m / gmc)
    omega = wave_frequency(wave_length, g)
    speeds = set(np.linspace(0.0, Vs, n).tolist())
    for target in (2.0, 2.0 - h / 4.0, 2.0 + h / 4.0, 1.0, 1.0 - h * h / 16.0, 1.0 + h * h / 16.0):
        speeds.update(tongue_speeds(omega, target * wm / m, Vs, g))
    U = np.array(sorted(speeds))
    mu = np.array(HEADINGS)
    z = np.array([law(u) for u in U])

    def ratio_at(u, heading):
        return float(frequency_ratio(omega, u, heading, wm, m, g))

    ratio = np.array([[ratio_at(u, b) for b in mu] for u in U])
    mult = np.full(ratio.shape, np.nan)
    expo = np.full(ratio.shape, np.nan)
    ok = ratio >= MIN_RATIO
    for zi in np.unique(z):  # one chart per damping ratio (one in all where it does not change with speed)
        rows = (z == zi)[:, None] & ok
        if rows.any():
            chart = mathieu_chart(ratio[rows], [h], float(zi))
            mult[rows] = chart.floquet_multiplier.values[:, 0]
            expo[rows] = chart.floquet_exponent.values[:, 0]
    unstable = ok & ~(np.nan_to_num(mult) <= 1.0 + STABLE_TOL)
    bands = []
    for b, heading in enumerate(mu):
        def margin(u, heading=heading):
            r = ratio_at(u, heading)
            if r < MIN_RATIO:
                return -1.0
            return float(mathieu_chart([r], [h], law(u)).floquet_multiplier.values[0, 0]) - (1.0 + STABLE_TOL)

        bands.append(_bands(U, unstable[:, b], ok[:, b], margin))
    lows = [(lo, b) for b, per in enumerate(bands) for lo, _ in per]
    low = min(lows) if lows else None
    return {"unstable_ratio": ratio_at(low[0], mu[low[1]]) if low else float("nan"), "speed": U,
            "heading": mu, "damping_ratio": z, "frequency_ratio": ratio, "floquet_exponent": expo,
            "unstable": unstable, "bands": bands, "c_i": int(unstable.any()),
            "unstable_speed": float(low[0]) if low else float("nan"),
            "max_exponent": float(np.nanmax(expo)) if np.isfinite(expo).any() else float("nan"),
            "natural_omega_wave": wm, "wave_omega": omega}
