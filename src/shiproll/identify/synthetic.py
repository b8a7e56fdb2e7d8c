"""Synthetic test records: simulated roll or waves as a tank instrument would give them (noise, quantisation).

Used by the recovery tests and handy for planning a test: identify the model from a record made with known
coefficients and see how well the test would fix them.
"""

from __future__ import annotations

import numpy as np

from .._validation import finite_array, nonnegative_float, positive_float
from ..simulate import simulate

__all__ = ["measured", "decay_record", "wave_record"]


def measured(x, noise: float = 0.0, quantum: float = 0.0, seed: int = 0) -> np.ndarray:
    """``x`` plus white Gaussian noise of standard deviation ``noise``, rounded to multiples of ``quantum``.

    Examples
    --------
    >>> measured([0.1, 0.2], quantum=0.25).tolist()
    [0.0, 0.25]
    """
    x = finite_array("x", x, min_size=0)
    noise, quantum = nonnegative_float("noise", noise), nonnegative_float("quantum", quantum)
    out = x + np.random.default_rng(seed).normal(0.0, noise, x.size) if noise else x.copy()
    return np.round(out / quantum) * quantum if quantum else out


def decay_record(model, release_angle: float, *, release_time: float = 2.0, t_end: float = 40.0, dt: float = 0.01,
                 offset: float = 0.0, noise: float = 5e-5, quantum: float = 8.7e-5, seed: int = 0):
    """A free-decay record: held at ``release_angle`` [rad] until ``release_time`` [s], then free.

    Returns ``(t, phi)`` sampled every ``dt`` [s] from 0 to ``t_end``, with the equilibrium at ``offset`` [rad],
    noise [rad] and quantisation [rad] (defaults like the KVLCC2 encoder, 8.7e-5 rad).

    Examples
    --------
    >>> import shiproll as sr
    >>> t, phi = decay_record(sr.RollModel(2.5, zeta=0.02), 0.17, t_end=5.0, noise=0.0, quantum=0.0)
    >>> float(phi[0]), t.size
    (0.17, 500)
    """
    dt, t_end = positive_float("dt", dt), positive_float("t_end", t_end)
    t = dt * np.arange(int(round(t_end / dt)))
    phi = np.full(t.size, float(release_angle))
    free = t >= release_time
    if free.any():
        phi[free] = simulate(model, y0=(release_angle, 0.0), t_span=(release_time, float(t[free][-1])),
                             t_eval=t[free], rtol=1e-11, atol=1e-13, capsize_angle=False).phi
    return t, measured(phi + offset, noise, quantum, seed)


def wave_record(components, *, t_end: float = 60.0, dt: float = 0.01, mean: float = 0.0, noise: float = 0.003,
                quantum: float = 0.001, seed: int = 0):
    """A wave-gauge record ``mean + sum h cos(Omega t + eps)`` [m] of :class:`~shiproll.WaveComponent` s.

    Examples
    --------
    >>> import shiproll as sr
    >>> t, eta = wave_record([sr.WaveComponent(0.1, 4.8)], t_end=1.0, noise=0.0, quantum=0.0)
    >>> float(eta[0])
    0.1
    """
    dt, t_end = positive_float("dt", dt), positive_float("t_end", t_end)
    t = dt * np.arange(int(round(t_end / dt)))
    eta = mean + sum(c.amplitude * np.cos(c.omega * t + c.phase) for c in components)
    return t, measured(eta, noise, quantum, seed)
