"""The physics as small compiled functions: restoring, excitation, acceleration, restitution.

Every compiled routine of the package (the single-trajectory integrator here, the ensemble kernels
elsewhere) calls these and nothing else for the physics, so a model is defined in one place.

For developers
--------------
A system is packed by :func:`shiproll.engine.pack.pack_system` into ONE contiguous float64 vector
``p`` (one array argument keeps the compiled calls cheap). Its header, at the indices named below:

``C1, QA, B3, MF``  ``2 zeta omega_n`` [1/s], ``a`` [1/rad], ``b3`` [s/rad^2], ``M_f`` [1/s^2]
``RKIND``           restoring: 0 polynomial, 1 monotone-cubic table
``RSCALE, YL, SL, YR, SR``  table scale, and value/slope at its two ends (linear extrapolation)
``HASBAR, PHIB``    barrier present (1/0) and its angle [rad]
``LAW, LP0, LP1``   restitution law: 0 constant ``e = LP0``; 1 ``exp(LP0 |v| + LP1 v^2)``; 2 table
``SCATTER, SEED``   random scatter of e (0: deterministic) and its seed
``NPOLY, OPOLY``    restoring coefficients by power, ``G = sum_k p[OPOLY + k] phi^k`` [1/s^2]
``NSEG, OX, OC``    table breakpoints (NSEG + 1) and cubic coefficients (4 rows of NSEG, scipy PPoly order)
``NHARM, OHARM``    harmonic rows ``(amplitude [1/s^2], omega [rad/s], phase [rad])``: ``a sin(w t + ph)``
``NTAB, OTAB``      tabulated excitations: ``p[OTAB + j]`` is the start of table j, laid out as
                    ``(n, t_0..t_{n-1}, v_0..v_{n-1})``; linear interpolation, ends held
``NBTAB, OBTAB``    restitution table: speeds then e values
``STUCKDT``         sub-step [s] of the release scan while at rest (1/128 of the shortest harmonic
                    period, the modulation's highest harmonic included; inf without harmonics: tables
                    are scanned breakpoint by breakpoint)
``FRATE``           a bound of ``|d xi / dt|`` [1/s^3]: ``sum |a w|`` over the harmonic rows (inf with a
                    table or a restoring modulation); the release scan at rest steps over the time the
                    force needs to reach the friction band at that rate
``NMOD, OMOD``      restoring modulation (parametric excitation): ``K`` harmonics (0: none) and the block
                    ``(w [rad/s], n, m[0, 1], ..., m[0, K], m[1, 1], ..., m[n-1, K])``, each ``m[j, k]``
                    a pair ``(P_kj, Q_kj)`` [1/s^2 / rad^j], meaning (see :func:`modulation`)
                    ``M(t, phi) = sum_j phi^j sum_k (P_kj cos(k w t) + Q_kj sin(k w t))``

The modulation adds to the restoring wherever the force is evaluated with ``t`` known: the
acceleration is ``xi(t) - G(phi) - M(t, phi) - damping``, the free force at rest ``xi - G - M``.
Without modulation (``NMOD = 0``) the term is skipped by a branch, so every result has the bits (and the
speed) it had before.
"""

from __future__ import annotations

import numpy as np
from numba import njit

(C1, QA, B3, MF, RKIND, RSCALE, YL, SL, YR, SR, HASBAR, PHIB, LAW, LP0, LP1, SCATTER, SEED,
 NPOLY, OPOLY, NSEG, OX, OC, NHARM, OHARM, NTAB, OTAB, NBTAB, OBTAB, STUCKDT, NMOD, OMOD, FRATE) = range(32)
HEADER = 32

_JIT = dict(cache=True, nogil=True, fastmath={"contract"})  # as the ensemble kernel: the same bits everywhere
_INNER = dict(_JIT, no_cpython_wrapper=True, no_cfunc_wrapper=True)


@njit(**_INNER)
def _bracket(p, start, n, x):
    """Index i with p[start + i] <= x < p[start + i + 1], for 0 <= i <= n - 2.

    The index a uniform spacing would give is tried first (the only one for an evenly spaced table, such
    as a roll moment tabulated on the RK4 grid: one test instead of a search); otherwise a binary search.
    Both return the one index that brackets ``x``, so the result does not depend on which found it.
    """
    x0 = p[start]
    span = p[start + n - 1] - x0
    if span > 0.0:
        g = int(min(max((x - x0) / span * (n - 1), 0.0), n - 2.0))
        if p[start + g] <= x < p[start + g + 1]:
            return g
    lo = 0
    hi = n - 1
    while hi - lo > 1:
        mid = (lo + hi) >> 1
        if p[start + mid] <= x:
            lo = mid
        else:
            hi = mid
    return lo


@njit(**_INNER)
def restoring(phi, p):
    """Restoring moment per unit inertia ``G(phi)`` [1/s^2 * rad]."""
    if p[RKIND] == 0.0:
        o = int(p[OPOLY])
        acc = 0.0
        for k in range(int(p[NPOLY]) - 1, -1, -1):
            acc = acc * phi + p[o + k]
        return acc
    n = int(p[NSEG])
    ox = int(p[OX])
    if phi <= p[ox]:
        return p[YL] + p[SL] * (phi - p[ox])
    if phi >= p[ox + n]:
        return p[YR] + p[SR] * (phi - p[ox + n])
    i = _bracket(p, ox, n + 1, phi)
    oc = int(p[OC])
    dx = phi - p[ox + i]
    return p[RSCALE] * (((p[oc + i] * dx + p[oc + n + i]) * dx + p[oc + 2 * n + i]) * dx + p[oc + 3 * n + i])


@njit(**_INNER)
def restoring_slope(phi, p):
    """Derivative ``dG/dphi`` [1/s^2]."""
    if p[RKIND] == 0.0:
        o = int(p[OPOLY])
        acc = 0.0
        for k in range(int(p[NPOLY]) - 1, 0, -1):
            acc = acc * phi + k * p[o + k]
        return acc
    n = int(p[NSEG])
    ox = int(p[OX])
    if phi <= p[ox]:
        return p[SL]
    if phi >= p[ox + n]:
        return p[SR]
    i = _bracket(p, ox, n + 1, phi)
    oc = int(p[OC])
    dx = phi - p[ox + i]
    return p[RSCALE] * ((3.0 * p[oc + i] * dx + 2.0 * p[oc + n + i]) * dx + p[oc + 2 * n + i])


@njit(**_JIT)
def excitation(t, p):
    """Excitation per unit inertia ``xi(t)`` [1/s^2]: harmonic terms plus tables."""
    acc = 0.0
    o = int(p[OHARM])
    for j in range(int(p[NHARM])):
        acc += p[o + 3 * j] * np.sin(p[o + 3 * j + 1] * t + p[o + 3 * j + 2])
    ot = int(p[OTAB])
    for j in range(int(p[NTAB])):
        s = int(p[ot + j])
        n = int(p[s])
        tt = s + 1
        vv = s + 1 + n
        if t <= p[tt]:
            acc += p[vv]
        elif t >= p[tt + n - 1]:
            acc += p[vv + n - 1]
        else:
            i = _bracket(p, tt, n, t)
            w = (t - p[tt + i]) / (p[tt + i + 1] - p[tt + i])
            acc += (1.0 - w) * p[vv + i] + w * p[vv + i + 1]
    return acc


@njit(**_INNER)
def next_breakpoint(t, p):
    """The first breakpoint of a tabulated excitation after ``t`` [s] (inf if none).

    Between breakpoints a table is linear, so a scan of the force at rest from one breakpoint to
    the next cannot step over a sign change of the table's part.
    """
    nxt = np.inf
    ot = int(p[OTAB])
    for j in range(int(p[NTAB])):
        s = int(p[ot + j])
        n = int(p[s])
        tt = s + 1
        if t >= p[tt + n - 1]:
            continue
        if t < p[tt]:
            cand = p[tt]
        else:
            cand = p[tt + _bracket(p, tt, n, t) + 1]
        if cand < nxt:
            nxt = cand
    return nxt


@njit(**_JIT)
def acceleration(t, phi, v, s, p):
    """Roll acceleration on the smooth branch ``s = sgn(phi')`` (+1 or -1) [1/s^2].

    On a branch the set-valued terms are smooth: ``a v|v| = a s v^2`` and ``M_f sgn(v) = M_f s``.
    The damping ``c1 v + a s v^2 + b3 v^3 + M_f s`` is evaluated in Horner form, the form the
    ensemble kernels inline, so every integrator computes the same bits.
    """
    f = excitation(t, p) - restoring(phi, p)
    if p[NMOD] != 0.0:  # a branch, not a subtracted 0.0: without a modulation the code is the one it was
        f = f - modulation(t, phi, p)
    return f - damping(v, s, p)


@njit(**_INNER)
def damping(v, s, p):
    """Damping and friction on branch ``s``: ``((b3 v + a s) v + c1) v + M_f s`` [1/s^2].

    ``a s`` and ``M_f s`` are sign flips, written as selections: each step of the Horner form is then
    one multiply-add, which fuses the same way wherever the compiler contracts it (here and in the kernels).
    """
    qs = p[QA] if s > 0.0 else -p[QA]
    ms = p[MF] if s > 0.0 else -p[MF]
    return ((p[B3] * v + qs) * v + p[C1]) * v + ms


@njit(**_INNER)
def free_force(t, phi, p):
    """``xi(t) - G(phi) - M(t, phi)``: the acceleration at rest, before friction [1/s^2]."""
    f = excitation(t, p) - restoring(phi, p)
    if p[NMOD] != 0.0:
        f = f - modulation(t, phi, p)
    return f


# --- the restoring modulation (parametric excitation): a polynomial in phi whose coefficients are
# Fourier series in time, m_j(t) = sum_k P_kj cos(k w t) + Q_kj sin(k w t). The coefficients m_j(t) are
# formed by mod_coefficient alone (cos(k w t), sin(k w t) by the angle-addition recurrence from
# cos(w t), sin(w t)) and summed in Horner form in phi, so the ensemble kernel, which forms m_j(t) once per
# stage time for all its lanes, computes the same bits as the engine.


@njit(**_INNER)
def mod_coefficient(c1, s1, j, p):
    """``m_j(t)`` [1/s^2 / rad^j] of the modulation, from ``c1 = cos(w t)`` and ``s1 = sin(w t)``."""
    o = int(p[OMOD]) + 2 + 2 * int(p[NMOD]) * j
    ck = c1
    sk = s1
    m = 0.0
    for k in range(int(p[NMOD])):
        m += p[o + 2 * k] * ck + p[o + 2 * k + 1] * sk
        ck, sk = ck * c1 - sk * s1, sk * c1 + ck * s1
    return m


@njit(**_INNER)
def mod_phase(t, p):
    """``(cos(w t), sin(w t), n)`` of the modulation: its phase at ``t`` and its number of powers of phi."""
    o = int(p[OMOD])
    wt = p[o] * t
    return np.cos(wt), np.sin(wt), int(p[o + 1])


@njit(**_INNER)
def mod_coefficients(t, p, out):
    """Write ``m_j(t)``, ``j = 0 .. n-1``, into ``out`` (for the ensemble kernel's lanes)."""
    c1, s1, n = mod_phase(t, p)
    for j in range(n):
        out[j] = mod_coefficient(c1, s1, j, p)


@njit(**_JIT)
def modulation(t, phi, p):
    """The restoring modulation ``M(t, phi)`` [1/s^2 * rad] (0.0 without one)."""
    if p[NMOD] == 0.0:
        return 0.0
    c1, s1, n = mod_phase(t, p)
    acc = 0.0
    for j in range(n - 1, -1, -1):
        acc = acc * phi + mod_coefficient(c1, s1, j, p)
    return acc


@njit(**_JIT)
def modulation_slope(t, phi, p):
    """``dM/dphi`` [1/s^2] (0.0 without a modulation)."""
    if p[NMOD] == 0.0:
        return 0.0
    c1, s1, n = mod_phase(t, p)
    acc = 0.0
    for j in range(n - 1, 0, -1):
        acc = acc * phi + j * mod_coefficient(c1, s1, j, p)
    return acc


# --- random numbers: counter based, so impact k of a trajectory draws the same number however it is run


@njit(**_INNER)
def _splitmix64(x):
    z = x + np.uint64(0x9E3779B97F4A7C15)
    z = (z ^ (z >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
    z = (z ^ (z >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
    return z ^ (z >> np.uint64(31))


@njit(**_INNER)
def uniform(seed, counter):
    """A uniform number in (0, 1) from ``(seed, counter)``."""
    z = _splitmix64(_splitmix64(np.uint64(seed)) ^ np.uint64(counter))
    return (np.float64(z >> np.uint64(11)) + 0.5) * (1.0 / 9007199254740992.0)


@njit(**_INNER)
def mean_restitution(speed, p):
    """The deterministic law ``e(|v|)`` of the barrier [1]."""
    kind = p[LAW]
    if kind == 0.0:
        return p[LP0]
    if kind == 1.0:
        return np.exp(p[LP0] * speed + p[LP1] * speed * speed)
    n = int(p[NBTAB])
    vv = int(p[OBTAB])
    ee = vv + n
    if speed <= p[vv]:
        return p[ee]
    if speed >= p[vv + n - 1]:
        return p[ee + n - 1]
    i = _bracket(p, vv, n, speed)
    w = (speed - p[vv + i]) / (p[vv + i + 1] - p[vv + i])
    return (1.0 - w) * p[ee + i] + w * p[ee + i + 1]


@njit(**_INNER)
def _gamma(a, seed, base):
    """A Gamma(a, 1) deviate from the uniforms ``(seed, base), (seed, base + 1), ...`` (at most 60).

    Marsaglia & Tsang (2000) for ``a >= 1``; for ``a < 1`` the boost ``Gamma(a + 1) U^(1/a)``.
    Returns NaN if every trial was rejected (probability far below 1e-60).
    """
    boost = 1.0
    k = base
    if a < 1.0:
        boost = uniform(seed, k) ** (1.0 / a)
        k += 1
        a += 1.0
    d = a - 1.0 / 3.0
    c = 1.0 / np.sqrt(9.0 * d)
    for _ in range(19):
        u1 = uniform(seed, k)
        u2 = uniform(seed, k + 1)
        u = uniform(seed, k + 2)
        k += 3
        x = np.sqrt(-2.0 * np.log(u1)) * np.cos(2.0 * np.pi * u2)
        w = 1.0 + c * x
        if w <= 0.0:
            continue
        w = w * w * w
        if np.log(u) < 0.5 * x * x + d - d * w + d * np.log(w):
            return d * w * boost
    return np.nan


@njit(**_INNER)
def restitution(speed, index, p):
    """Coefficient of restitution of impact number ``index`` at impact speed ``speed`` [1].

    With a scatter ``s``, ``e`` is drawn from the Beta distribution on [0, 1] whose mean is the law's
    value ``m`` and whose standard deviation is ``s``, so the mean and scatter asked for are the ones
    drawn. A variable on [0, 1] with mean ``m`` cannot scatter more than ``sqrt(m (1 - m))``; where
    ``s`` asks for more than half that variance (near ``e = 1`` at low speed, say) the scatter is
    reduced to ``sqrt(m (1 - m) / 2)``. Draw ``index`` depends only on ``(seed, index)``.
    """
    m = mean_restitution(speed, p)
    s = p[SCATTER]
    if not (s * s > 1e-300) or m <= 0.0 or m >= 1.0:
        return m
    conc = max(m * (1.0 - m) / (s * s) - 1.0, 1.0)  # alpha + beta
    seed = np.int64(p[SEED])
    x = _gamma(m * conc, seed, index * 128)
    y = _gamma((1.0 - m) * conc, seed, index * 128 + 64)
    if not (x + y > 0.0):
        return m
    return x / (x + y)


@njit(**_INNER)
def rhs(form, t, y0, y1, br0, br1, p, kk, phib):
    """Right-hand side of the integrated system on a smooth branch.

    ``form`` 0: physical state ``(phi, phi')``, branch ``br0 = sgn(phi')``.
    ``form`` 1: Ivanov's state ``(S, V)`` with ``br0 = sgn S``, ``br1 = sgn V`` and
    ``kk = (1 - e)/(1 + e)``; ``phi = |S| + phi_b``.
    """
    if form == 0:
        return y1, acceleration(t, y0, y1, br0, p)
    q = br0 * br1
    phi = br0 * y0 + phib
    dphi = br0 * (1.0 - kk * q) * y1
    f = acceleration(t, phi, dphi, q, p)
    return (1.0 - kk * q) * y1, br0 * (1.0 + kk * q) / (1.0 - kk * kk) * f


@njit(**_INNER)
def to_physical(form, y0, y1, br0, br1, kk, phib):
    """Map an integrated state back to ``(phi, phi')``."""
    if form == 0:
        return y0, y1
    q = br0 * br1
    return br0 * y0 + phib, br0 * (1.0 - kk * q) * y1
