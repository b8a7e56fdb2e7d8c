"""Tank helpers: free-surface natural frequencies of a rectangular tank."""

from __future__ import annotations

import math

import numpy as np

from ._validation import positive_float
from .constants import G


def sloshing_frequency(length, depth, mode=1, g=G):
    """Natural frequency of free-surface mode ``m`` of a rectangular tank [rad/s].

    ``omega_m^2 = (2 m pi / L) g tanh(2 m pi H / L)`` (surface tension neglected): the formula the experiments of
    the seed paper quote, which holds the even modes ``n = 2 m`` of :func:`free_surface_frequency` only.

    Parameters
    ----------
    length : float
        Inside length of the tank ``L`` [m].
    depth : float
        Water depth ``H`` [m].
    mode : int or array of int
        Mode number(s) ``m = 1, 2, ...``.
    g : float
        Gravity [m/s^2].

    Examples
    --------
    >>> round(sloshing_frequency(10.0, 1.0), 4)
    1.8527
    """
    L = positive_float("length", length)
    H = positive_float("depth", depth)
    try:
        m = np.asarray(mode, dtype=float)
    except (TypeError, ValueError):
        raise TypeError(f"mode must be a whole number >= 1 (or an array of them), got {mode!r}") from None
    if np.any(m < 1) or not np.all(np.equal(np.mod(m, 1), 0)):
        raise ValueError(f"mode must be a whole number >= 1, got {mode!r}")
    k = 2.0 * m * math.pi / L
    w = np.sqrt(k * g * np.tanh(k * H))
    return float(w) if np.ndim(w) == 0 else w


def free_surface_frequency(length, depth, n=1, g=G):
    """Natural frequency of free-surface mode ``n`` of a rectangular tank [rad/s], every mode.

    ``omega_n^2 = k_n g tanh(k_n H)`` with ``k_n = n pi / L``, ``n = 1, 2, ...`` (surface tension neglected).
    Odd ``n`` are the antisymmetric modes (the surface rises at one end and falls at the other: the ones a
    rolling body or a wave maker at one end excites most); even ``n = 2 m`` are the symmetric ones, which
    :func:`sloshing_frequency` gives as its mode ``m``.

    Examples
    --------
    >>> round(free_surface_frequency(10.0, 1.0, 2), 4) == round(sloshing_frequency(10.0, 1.0, 1), 4)
    True
    >>> round(free_surface_frequency(10.0, 1.0, 1), 4)
    0.9683
    """
    L = positive_float("length", length)
    H = positive_float("depth", depth)
    m = np.asarray(n)
    if np.any(m < 1) or not np.all(np.equal(np.mod(m, 1), 0)):
        raise ValueError(f"n must be a whole number >= 1, got {n!r}")
    k = m * math.pi / L
    w = np.sqrt(k * g * np.tanh(k * H))
    return float(w) if np.ndim(w) == 0 else w
