"""Closed forms for a linear roll model in a Gaussian sea: the oracles of the seaway statistics.

For ``phi'' + 2 zeta omega_n phi' + omega_n^2 phi = xi(t)`` with ``xi`` Gaussian of one-sided density
``S_xi``: ``S_phi = |H|^2 S_xi``, ``H = 1 / (omega_n^2 - omega^2 + 2 i zeta omega_n omega)``; roll variance
``m0 = int S_phi``, velocity variance ``m2 = int omega^2 S_phi``; Rice's rate of up-crossings of ``a``,
``nu(a) = sqrt(m2 / m0) / (2 pi) exp(-a^2 / (2 m0))``; peaks of a narrow-band record Rayleigh with
scale ``sqrt(m0)``.
"""

from __future__ import annotations

import math

import numpy as np
from scipy import integrate

from .case import DeadShip
from .wind import GUST_BAND


def linear_response(case: DeadShip) -> dict:
    """``{"m0": roll variance [rad^2], "m2": roll-velocity variance [rad^2/s^2]}`` over the simulated bands.

    The model must be linear (``zeta`` only); the band is that of the realisations, so the result is
    what an ensemble of :func:`shiproll.seaway.run` converges to.

    Examples
    --------
    >>> import shiproll as sr
    >>> case = sr.seaway.DeadShip(sr.RollModel(0.6, zeta=0.05), sr.seaway.SeaState(hs=2.0, tp=10.0))
    >>> round(float(sr.seaway.linear_response(case)["m0"] ** 0.5), 4)   # roll standard deviation, rad
    0.0999
    """
    m = case.model
    if m.quadratic_damping or m.cubic_damping or m.coulomb or m.restoring:
        raise ValueError("linear_response needs a linear model (omega_n and zeta only); set quadratic_damping, "
                         "cubic_damping, coulomb and restoring to zero")
    wn, z = m.omega_n, m.zeta
    h2 = lambda w: 1.0 / ((wn**2 - w**2) ** 2 + (2.0 * z * wn * w) ** 2)  # noqa: E731
    dens = [(case.sea.band, case.moment_density)]
    if case.wind is not None and case.wind.gusts:
        dens.append((GUST_BAND, lambda w: case.wind.gust_moment_density(w) / case.total_inertia**2))
    out = {"m0": 0.0, "m2": 0.0}
    for (lo, hi), s in dens:
        pts = [w for w in (wn,) if lo < w < hi]
        for key, p in (("m0", 0), ("m2", 2)):
            f = lambda w, p=p: float(w**p * h2(w) * s(np.array([w]))[0])  # noqa: E731
            out[key] += integrate.quad(f, lo, hi, points=pts or None, limit=500, epsabs=0.0, epsrel=1e-10)[0]
    return out


def rice_rate(a, m0, m2):
    """Rice's rate of up-crossings of level ``a`` [rad] by a zero-mean Gaussian process [1/s].

    ``nu(a) = sqrt(m2 / m0) / (2 pi) exp(-a^2 / (2 m0))`` (Rice 1945).

    Parameters
    ----------
    a : float or array_like
        Level [rad].
    m0, m2 : float
        Variances of the roll angle [rad^2] and of the roll velocity [rad^2/s^2]
        (:func:`linear_response`).

    Examples
    --------
    >>> import numpy as np
    >>> from shiproll.seaway import rice_rate
    >>> m0, m2 = 0.01, 0.0036   # roll std 0.1 rad, mean zero-crossing frequency 0.6 rad/s
    >>> round(float(rice_rate(0.0, m0, m2)), 5)   # 0.6 / (2 pi) zero up-crossings per second
    0.09549
    >>> np.round(rice_rate([0.1, 0.2], m0, m2), 5)   # one and two standard deviations
    array([0.05792, 0.01292])
    """
    return math.sqrt(m2 / m0) / (2.0 * math.pi) * np.exp(-np.asarray(a, dtype=float) ** 2 / (2.0 * m0))


def peaks(x) -> np.ndarray:
    """The largest value between each pair of successive zero up-crossings of a (zero-mean) record.

    Parameters
    ----------
    x : array_like
        Samples of the record (NaNs are dropped), e.g. roll angle [rad].

    Returns
    -------
    ndarray
        One peak per complete cycle, in the record's units; the part before the first and after the last
        up-crossing is left out.

    Examples
    --------
    >>> import numpy as np
    >>> from shiproll.seaway import peaks
    >>> t = np.linspace(0.0, 2 * np.pi, 100, endpoint=False)
    >>> x = np.concatenate([a * np.sin(t - 0.1) for a in (1.0, 2.0, 3.0)])   # three cycles, the last open
    >>> np.round(peaks(x), 3)
    array([1.   , 1.999])
    """
    x = np.asarray(x, dtype=float)
    x = x[np.isfinite(x)]
    up = np.flatnonzero((x[:-1] < 0.0) & (x[1:] >= 0.0)) + 1
    if up.size < 2:
        return np.zeros(0)
    return np.maximum.reduceat(x[:up[-1]], up[:-1])[: up.size - 1] if up.size > 1 else np.zeros(0)
