"""The physics as small compiled functions: restoring, excitation, acceleration, restitution.

Every compiled routine of the package (the single-trajectory integrator here, the ensemble kernels
elsewhere) calls these and nothing else for the physics, so a model is defined in one place.

For developers
--------------
A system is packed by :func:`shiproll.engine.pack.pack_system` into a tuple ``sys`` of contiguous
arrays, indexed by the constants below:

``DYN``      float64[4]: ``c1 = 2 zeta omega_n`` [1/s], ``a`` [1/rad], ``b3`` [s/rad^2], ``M_f`` [1/s^2]
``RPOLY``    float64[m]: restoring coefficients by power, ``G = sum_k RPOLY[k] phi^k`` [1/s^2]
``RX``       float64[n+1]: breakpoints of the tabulated restoring (monotone cubic) [rad]
``RC``       float64[4, n]: its piecewise-cubic coefficients (scipy ``PPoly`` layout), per unit inertia
``RMETA``    float64[6]: ``kind`` (0 polynomial, 1 table), scale, left value, left slope, right value,
             right slope (linear extrapolation of the table)
``HARM``     float64[h, 3]: harmonic terms ``amplitude sin(omega t + phase)`` [1/s^2, rad/s, rad]
``TAB_T``, ``TAB_V`` float64: concatenated tabulated excitations (time [s], value [1/s^2]);
``TAB_OFF``  int64[k+1]: start of each table in the concatenation
``BAR``      float64[7]: has barrier, angle [rad], law kind (0 constant, 1 exponential, 2 table),
             p0, p1, scatter (0: deterministic), seed
``BTAB_V``, ``BTAB_E`` float64: the tabulated restitution law (impact speed [rad/s], e [1])
"""

from __future__ import annotations

import numpy as np
from numba import njit

DYN, RPOLY, RX, RC, RMETA, HARM, TAB_T, TAB_V, TAB_OFF, BAR, BTAB_V, BTAB_E = range(12)

_JIT = dict(cache=True, nogil=True)


@njit(**_JIT)
def restoring(phi, sys):
    """Restoring moment per unit inertia ``G(phi)`` [1/s^2 * rad]."""
    meta = sys[RMETA]
    if meta[0] == 0.0:
        c = sys[RPOLY]
        acc = 0.0
        for k in range(c.shape[0] - 1, -1, -1):
            acc = acc * phi + c[k]
        return acc
    x = sys[RX]
    if phi <= x[0]:
        return meta[2] + meta[3] * (phi - x[0])
    if phi >= x[x.shape[0] - 1]:
        return meta[4] + meta[5] * (phi - x[x.shape[0] - 1])
    i = np.searchsorted(x, phi, side="right") - 1
    cc = sys[RC]
    dx = phi - x[i]
    return meta[1] * (((cc[0, i] * dx + cc[1, i]) * dx + cc[2, i]) * dx + cc[3, i])


@njit(**_JIT)
def restoring_slope(phi, sys):
    """Derivative ``dG/dphi`` [1/s^2]."""
    meta = sys[RMETA]
    if meta[0] == 0.0:
        c = sys[RPOLY]
        acc = 0.0
        for k in range(c.shape[0] - 1, 0, -1):
            acc = acc * phi + k * c[k]
        return acc
    x = sys[RX]
    if phi <= x[0]:
        return meta[3]
    if phi >= x[x.shape[0] - 1]:
        return meta[5]
    i = np.searchsorted(x, phi, side="right") - 1
    cc = sys[RC]
    dx = phi - x[i]
    return meta[1] * ((3.0 * cc[0, i] * dx + 2.0 * cc[1, i]) * dx + cc[2, i])


@njit(**_JIT)
def excitation(t, sys):
    """Excitation per unit inertia ``xi(t)`` [1/s^2]: harmonic terms plus tables (linear, ends held)."""
    h = sys[HARM]
    acc = 0.0
    for j in range(h.shape[0]):
        acc += h[j, 0] * np.sin(h[j, 1] * t + h[j, 2])
    off = sys[TAB_OFF]
    tt = sys[TAB_T]
    vv = sys[TAB_V]
    for j in range(off.shape[0] - 1):
        lo = off[j]
        hi = off[j + 1]
        if t <= tt[lo]:
            acc += vv[lo]
        elif t >= tt[hi - 1]:
            acc += vv[hi - 1]
        else:
            i = lo + np.searchsorted(tt[lo:hi], t, side="right") - 1
            w = (t - tt[i]) / (tt[i + 1] - tt[i])
            acc += (1.0 - w) * vv[i] + w * vv[i + 1]
    return acc


@njit(**_JIT)
def acceleration(t, phi, v, s, sys):
    """Roll acceleration on the smooth branch ``s = sgn(phi')`` (+1 or -1) [1/s^2].

    On a branch the set-valued terms are smooth: ``a v|v| = a s v^2`` and ``M_f sgn(v) = M_f s``.
    """
    d = sys[DYN]
    return excitation(t, sys) - restoring(phi, sys) - (d[0] * v + d[1] * s * v * v + d[2] * v * v * v + d[3] * s)


@njit(**_JIT)
def free_force(t, phi, sys):
    """``xi(t) - G(phi)``: the acceleration at rest, before friction [1/s^2]."""
    return excitation(t, sys) - restoring(phi, sys)


# --- random numbers: counter based, so impact k of a trajectory draws the same number however it is run


@njit(**_JIT)
def _splitmix64(x):
    z = x + np.uint64(0x9E3779B97F4A7C15)
    z = (z ^ (z >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
    z = (z ^ (z >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
    return z ^ (z >> np.uint64(31))


@njit(**_JIT)
def uniform(seed, counter):
    """A uniform number in (0, 1) from ``(seed, counter)``."""
    z = _splitmix64(_splitmix64(np.uint64(seed)) ^ np.uint64(counter))
    return (np.float64(z >> np.uint64(11)) + 0.5) * (1.0 / 9007199254740992.0)


@njit(**_JIT)
def normal(seed, counter):
    """A standard normal number from ``(seed, counter)`` (Box-Muller on two uniforms)."""
    u1 = uniform(seed, 2 * counter)
    u2 = uniform(seed, 2 * counter + 1)
    return np.sqrt(-2.0 * np.log(u1)) * np.cos(2.0 * np.pi * u2)


@njit(**_JIT)
def mean_restitution(speed, sys):
    """The deterministic law ``e(|v|)`` of the barrier [1]."""
    b = sys[BAR]
    kind = b[2]
    if kind == 0.0:
        return b[3]
    if kind == 1.0:
        return np.exp(b[3] * speed + b[4] * speed * speed)
    vv = sys[BTAB_V]
    ee = sys[BTAB_E]
    n = vv.shape[0]
    if speed <= vv[0]:
        return ee[0]
    if speed >= vv[n - 1]:
        return ee[n - 1]
    i = np.searchsorted(vv, speed, side="right") - 1
    w = (speed - vv[i]) / (vv[i + 1] - vv[i])
    return (1.0 - w) * ee[i] + w * ee[i + 1]


@njit(**_JIT)
def restitution(speed, index, sys):
    """Coefficient of restitution of impact number ``index`` at impact speed ``speed`` [1].

    With a scatter, ``e`` is the law plus a normal deviate of that standard deviation, redrawn
    (up to 32 times) until it lies in [0, 1] and clipped after that.
    """
    b = sys[BAR]
    e = mean_restitution(speed, sys)
    if b[5] > 0.0:
        seed = np.int64(b[6])
        for attempt in range(32):
            trial = e + b[5] * normal(seed, index * 32 + attempt)
            if 0.0 <= trial <= 1.0:
                return trial
        return min(max(e, 0.0), 1.0)
    return e


@njit(**_JIT)
def rhs(form, t, y0, y1, br0, br1, sys, kk, phib):
    """Right-hand side of the integrated system on a smooth branch.

    ``form`` 0: physical state ``(phi, phi')``, branch ``br0 = sgn(phi')``.
    ``form`` 1: Ivanov's state ``(S, V)`` (SPEC 6) with ``br0 = sgn S``, ``br1 = sgn V`` and
    ``kk = (1 - e)/(1 + e)``; ``phi = |S| + phi_b``.
    """
    if form == 0:
        return y1, acceleration(t, y0, y1, br0, sys)
    q = br0 * br1
    phi = br0 * y0 + phib
    dphi = br0 * (1.0 - kk * q) * y1
    f = acceleration(t, phi, dphi, q, sys)
    return (1.0 - kk * q) * y1, br0 * (1.0 + kk * q) / (1.0 - kk * kk) * f


@njit(**_JIT)
def to_physical(form, y0, y1, br0, br1, kk, phib):
    """Map an integrated state back to ``(phi, phi')``."""
    if form == 0:
        return y0, y1
    q = br0 * br1
    return br0 * y0 + phib, br0 * (1.0 - kk * q) * y1
