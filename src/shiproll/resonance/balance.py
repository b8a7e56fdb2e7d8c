"""Harmonic balance: the steady periodic roll under a harmonic moment, without integrating in time.

The steady response of ``phi'' + D(phi') + G(phi) = m0 sin(omega t) + c`` (the roll equation of
:class:`~shiproll.RollModel`) is sought as a Fourier series of the forcing period,

    phi(t) = a_0 + sum_{k=1}^{N} (a_k cos(k omega t) + b_k sin(k omega t)),

and its ``2 N + 1`` coefficients are chosen so that the residual of the equation has no component on
``1, cos(k omega t), sin(k omega t)`` (Galerkin). The smooth terms (restoring, linear, quadratic and cubic
damping) are projected by sampling one period and a real FFT (the alternating frequency-time method of
Cameron & Griffin 1989); the dry friction ``M_f sgn(phi')`` is projected exactly, from the instants where the
velocity series changes sign, so the residual stays smooth in the coefficients. With ``N = 1`` the method is
the classical describing-function balance; :func:`one_term_moment` gives that balance in closed form.

The balance assumes that the ship never sticks: at each velocity zero ``|xi - G(phi)|`` must exceed ``M_f``
(:attr:`BalanceSolution.sticks` says whether it does). It knows nothing of impacts or capsize.

References: Cameron, T. M. & Griffin, J. H. (1989), An alternating frequency/time domain method for calculating
the steady-state response of nonlinear dynamic systems, J. Appl. Mech. 56, 149-154; Nayfeh, A. H. &
Mook, D. T. (1979), Nonlinear Oscillations, Wiley, ch. 4.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.integrate import quad
from scipy.optimize import brentq, root

from .._validation import count, finite_float, positive_float
from ..model import RollModel
from .identify import K_QUAD

__all__ = ["BalanceSolution", "harmonic_balance", "balance_moment", "one_term_moment"]


def _check_model(model):
    if not isinstance(model, RollModel):
        raise TypeError(f"model must be a shiproll.RollModel, got {type(model).__name__}")
    return model


@dataclass(frozen=True)
class BalanceSolution:
    """A steady periodic response found by :func:`harmonic_balance`.

    Attributes
    ----------
    omega : float
        Forcing frequency [rad/s].
    moment, constant : float
        Harmonic moment amplitude ``m0`` and constant moment ``c`` per unit inertia [1/s^2].
    cos, sin : ndarray
        ``a_k`` (``k = 0..N``) and ``b_k`` (``b_0 = 0``) of the roll angle [rad].
    residual : float
        Largest remaining Galerkin residual [1/s^2] (0 at an exact balance).
    converged : bool
        Whether the nonlinear solver met its tolerance.
    sticks : bool
        Whether the solution would stick at a velocity zero (``|xi - G| <= M_f`` there): then the balance,
        which assumes continuous motion, does not describe the simulated motion.

    Examples
    --------
    >>> import shiproll as sr
    >>> s = harmonic_balance(sr.RollModel(1.0, zeta=0.05), 0.01, 1.0, harmonics=3)
    >>> s.harmonics, round(s.fundamental_amplitude, 9), s.converged, s.sticks
    (3, 0.1, True, False)
    """

    omega: float
    moment: float
    constant: float
    cos: np.ndarray
    sin: np.ndarray
    residual: float
    converged: bool
    sticks: bool

    @property
    def harmonics(self) -> int:
        """Number ``N`` of harmonics above the mean."""
        return self.cos.size - 1

    def roll_angle(self, t) -> np.ndarray:
        """Roll angle [rad] of the series at times ``t`` [s]."""
        t = np.asarray(t, dtype=float)
        k = np.arange(self.cos.size)
        arg = np.multiply.outer(t, k * self.omega)
        return np.cos(arg) @ self.cos + np.sin(arg) @ self.sin

    def roll_velocity(self, t) -> np.ndarray:
        """Roll velocity [rad/s] of the series at times ``t`` [s]."""
        t = np.asarray(t, dtype=float)
        kw = np.arange(self.cos.size) * self.omega
        arg = np.multiply.outer(t, kw)
        return np.cos(arg) @ (kw * self.sin) - np.sin(arg) @ (kw * self.cos)

    def extremes(self, samples: int = 4096) -> tuple[float, float]:
        """Smallest and largest roll angle over a period [rad] (sampled, then refined between samples)."""
        T = 2.0 * math.pi / self.omega
        t = np.linspace(0.0, T, samples, endpoint=False)
        out = []
        for sign in (-1.0, 1.0):
            phi = sign * self.roll_angle(t)
            i = int(np.argmax(phi))
            lo, hi = t[i] - T / samples, t[i] + T / samples
            vlo, vhi = float(self.roll_velocity(lo)), float(self.roll_velocity(hi))
            if sign * vlo > 0.0 > sign * vhi:
                tm = brentq(lambda s: float(self.roll_velocity(s)), lo, hi, xtol=1e-14)
                out.append(float(self.roll_angle(tm)))
            else:
                out.append(sign * float(phi[i]))
        return out[0], out[1]

    @property
    def fundamental_amplitude(self) -> float:
        """Amplitude of the first harmonic ``sqrt(a_1^2 + b_1^2)`` [rad]."""
        return float(math.hypot(self.cos[1], self.sin[1])) if self.cos.size > 1 else 0.0

    @property
    def half_range(self) -> float:
        """Half the peak-to-peak roll ``(max - min) / 2`` [rad]."""
        lo, hi = self.extremes()
        return 0.5 * (hi - lo)


def _pack(cos, sin):
    return np.concatenate([cos, sin[1:]])


def _unpack(x, n):
    return x[: n + 1], np.concatenate([[0.0], x[n + 1:]])


def _friction_projection(cos, sin, omega, samples):
    """Galerkin components of ``sgn(phi')`` on ``1, cos k w t, sin k w t`` (mean, cos and sin rows), exactly.

    ``sgn(v)`` is piecewise constant between the zeros ``tau_j`` of the velocity series, so each component is a
    sum of closed-form integrals of ``cos`` and ``sin`` over those intervals."""
    n = cos.size - 1
    T = 2.0 * math.pi / omega
    kw = np.arange(n + 1) * omega

    def vel(t):
        arg = np.multiply.outer(np.atleast_1d(t), kw)
        return np.cos(arg) @ (kw * sin) - np.sin(arg) @ (kw * cos)

    t = np.linspace(0.0, T, samples + 1)
    v = vel(t)
    zeros = []
    for i in np.flatnonzero(np.sign(v[:-1]) * np.sign(v[1:]) < 0.0):
        zeros.append(brentq(lambda s: float(vel(s)[0]), t[i], t[i + 1], xtol=1e-15))
    for i in np.flatnonzero(v[:-1] == 0.0):
        zeros.append(t[i])
    zeros = np.sort(np.array(zeros))
    a = np.zeros(n + 1)
    b = np.zeros(n + 1)
    if zeros.size == 0:
        a[0] = 1.0 if v[0] > 0.0 else -1.0
        return a, b
    edges = np.concatenate([[0.0], zeros, [T]])
    mids = 0.5 * (edges[:-1] + edges[1:])
    signs = np.sign(vel(mids))
    k = np.arange(1, n + 1)
    a[0] = float(np.sum(signs * np.diff(edges))) / T
    # (2/T) int cos(k w t) dt = (2/T) [sin(k w t) / (k w)], and likewise for sin
    sk = np.sin(np.multiply.outer(edges, k * omega))
    ck = np.cos(np.multiply.outer(edges, k * omega))
    a[1:] = (2.0 / T) * np.sum(signs[:, None] * np.diff(sk, axis=0), axis=0) / (k * omega)
    b[1:] = -(2.0 / T) * np.sum(signs[:, None] * np.diff(ck, axis=0), axis=0) / (k * omega)
    return a, b


def _residual(x, model, omega, moment, constant, n, samples):
    cos, sin = _unpack(x, n)
    k = np.arange(n + 1)
    t = np.arange(samples) * (2.0 * math.pi / omega) / samples
    arg = np.multiply.outer(t, k * omega)
    C, S = np.cos(arg), np.sin(arg)
    phi = C @ cos + S @ sin
    kw = k * omega
    v = S @ (-kw * cos) + C @ (kw * sin)
    smooth = (model.linear_damping * v + model.quadratic_damping * v * np.abs(v) + model.cubic_damping * v**3
              + np.asarray(model.restoring_moment(phi), dtype=float))
    spec = np.fft.rfft(smooth) / samples
    ra = np.empty(n + 1)
    rb = np.empty(n + 1)
    ra[0] = spec[0].real
    ra[1:] = 2.0 * spec[1:n + 1].real
    rb[0] = 0.0
    rb[1:] = -2.0 * spec[1:n + 1].imag
    if model.coulomb:
        fa, fb = _friction_projection(cos, sin, omega, samples)
        ra += model.coulomb * fa
        rb += model.coulomb * fb
    # inertia: -(k w)^2 times the coefficients; the forcing m0 sin(w t) + c
    ra -= kw**2 * cos
    rb -= kw**2 * sin
    ra[0] -= constant
    if n >= 1:
        rb[1] -= moment
    return _pack(ra, rb)


def _linear_guess(model, omega, moment, constant, n):
    cos = np.zeros(n + 1)
    sin = np.zeros(n + 1)
    cos[0] = constant / model.omega_n**2
    if n >= 1:
        z = complex(model.omega_n**2 - omega**2, model.linear_damping * omega)
        x = moment / z   # phi = Im(x exp(i w t)) = x.real sin + x.imag cos
        sin[1], cos[1] = x.real, x.imag
    return cos, sin


def harmonic_balance(model, moment, omega, *, constant=0.0, harmonics=15, samples=None, guess=None,
                     tol=1e-11) -> BalanceSolution:
    """Steady periodic roll under ``xi = moment sin(omega t) + constant`` by harmonic balance.

    Parameters
    ----------
    model : RollModel
        Restoring (polynomial or GZ curve), linear, quadratic and cubic damping and dry friction are balanced.
    moment : float
        Moment amplitude per unit inertia ``m0`` [1/s^2].
    omega : float
        Forcing frequency [rad/s].
    constant : float
        Constant moment per unit inertia [1/s^2].
    harmonics : int
        Harmonics ``N`` of the series (1: the describing-function balance).
    samples : int, optional
        Samples of one period for the projections (default ``max(256, 32 N)``, a power of two).
    guess : BalanceSolution, optional
        A solution to start from (continuation); default the linear response.
    tol : float
        Tolerance of the nonlinear solver (relative, on the coefficients).

    Returns
    -------
    BalanceSolution

    Examples
    --------
    >>> import shiproll as sr
    >>> m = sr.RollModel(1.0, zeta=0.05)
    >>> s = harmonic_balance(m, 0.01, 1.0, harmonics=3)
    >>> round(s.fundamental_amplitude, 9)      # m0 / (2 zeta omega_n^2) at resonance
    0.1
    """
    model = _check_model(model)
    moment = finite_float("moment", moment)
    omega = positive_float("omega", omega)
    constant = finite_float("constant", constant)
    n = count("harmonics", harmonics, maximum=512)
    if samples is None:
        samples = 1 << max(8, int(math.ceil(math.log2(32 * n))))
    samples = count("samples", samples, minimum=4 * n + 2)
    if guess is not None:
        if not isinstance(guess, BalanceSolution):
            raise TypeError(f"guess must be a BalanceSolution (from harmonic_balance), got {type(guess).__name__}")
        cos = np.zeros(n + 1)
        sin = np.zeros(n + 1)
        m = min(n, guess.harmonics)
        cos[: m + 1], sin[: m + 1] = guess.cos[: m + 1], guess.sin[: m + 1]
    else:
        cos, sin = _linear_guess(model, omega, moment, constant, n)
    x0 = _pack(cos, sin)
    sol = root(_residual, x0, args=(model, omega, moment, constant, n, samples), method="hybr",
               options={"xtol": tol})
    cos, sin = _unpack(sol.x, n)
    res = float(np.max(np.abs(_residual(sol.x, model, omega, moment, constant, n, samples))))
    out = BalanceSolution(omega, moment, constant, cos, sin, res, bool(sol.success), False)
    return _with_stick_check(out, model)


def _with_stick_check(s: BalanceSolution, model) -> BalanceSolution:
    if not model.coulomb:
        return s
    T = 2.0 * math.pi / s.omega
    t = np.linspace(0.0, T, 4097)
    v = s.roll_velocity(t)
    sticks = False
    for i in np.flatnonzero(np.sign(v[:-1]) * np.sign(v[1:]) <= 0.0):
        tz = brentq(lambda x: float(s.roll_velocity(x)), t[i], t[i + 1]) if v[i] * v[i + 1] < 0.0 else t[i]
        free = s.moment * math.sin(s.omega * tz) + s.constant - float(model.restoring_moment(float(s.roll_angle(tz))))
        if abs(free) <= model.coulomb:
            sticks = True
    return BalanceSolution(s.omega, s.moment, s.constant, s.cos, s.sin, s.residual, s.converged, sticks)


def balance_moment(model, omega, half_range, *, constant=0.0, harmonics=15, samples=None, steps=12,
                   bracket=None) -> BalanceSolution:
    """The harmonic-balance solution whose half peak-to-peak roll is ``half_range``, and so its moment.

    The moment is raised from small values in ``steps`` continuation steps (each solution starts the next) up
    to a bracket of the target, then found by Brent's method on the series' half range.

    Parameters
    ----------
    model : RollModel
    omega : float
        Forcing frequency [rad/s].
    half_range : float
        Target ``(max - min) / 2`` of the steady roll [rad].
    constant : float
        Constant moment [1/s^2] held during the search.
    harmonics, samples
        As for :func:`harmonic_balance`.
    steps : int
        Continuation steps up to the one-term estimate of the moment.
    bracket : (float, float), optional
        Moments [1/s^2] known to lie below and above the target.

    Returns
    -------
    BalanceSolution
        ``.moment`` is the moment amplitude [1/s^2].

    Examples
    --------
    >>> import shiproll as sr
    >>> m = sr.RollModel(1.0, zeta=0.05)
    >>> round(balance_moment(m, 1.0, 0.1, harmonics=3).moment, 9)
    0.01
    """
    model = _check_model(model)
    omega = positive_float("omega", omega)
    target = positive_float("half_range", half_range)
    vanishing = min(abs(model.vanishing_angle), abs(model.vanishing_angle_port))
    if target >= vanishing:
        raise ValueError(f"half_range={math.degrees(target):.4g} deg lies beyond the angle of vanishing stability "
                         f"({math.degrees(vanishing):.4g} deg); a steady roll that large capsizes")
    if bracket is None:
        hi = 1.5 * one_term_moment(model, omega, target)
        lo = 0.0
    else:
        lo, hi = (finite_float("bracket", b) for b in bracket)
    guess = None
    prev_m, prev_s = lo, None
    last = None
    for m in np.linspace(lo, hi, count("steps", steps) + 1)[1:]:
        s = harmonic_balance(model, m, omega, constant=constant, harmonics=harmonics, samples=samples, guess=guess)
        if not s.converged:   # small moments: friction-dominated motion the balance does not hold; go on
            continue
        if s.half_range >= target:
            last = s
            break
        guess, prev_m, prev_s = s, m, s
    if last is None:
        raise ValueError(f"no balanced steady roll of half range {math.degrees(target):.3g} deg was found up to a "
                         f"moment of {prev_m:.4g} 1/s^2 at omega = {omega:g} rad/s; the response may jump or "
                         "capsize before it, or pass bracket=(low, high)")
    cache = {"s": prev_s}

    def gap(m):
        s = harmonic_balance(model, m, omega, constant=constant, harmonics=harmonics, samples=samples,
                             guess=cache["s"] or last)
        cache["s"] = s
        return s.half_range - target

    m = brentq(gap, prev_m, last.moment, xtol=1e-10)
    return harmonic_balance(model, m, omega, constant=constant, harmonics=harmonics, samples=samples,
                            guess=cache["s"])


def one_term_moment(model, omega, amplitude) -> float:
    """Moment amplitude [1/s^2] for a roll ``amplitude cos(omega t)`` by the one-term (describing-function) balance.

    ``m0^2 = (G_1(A) - omega^2 A)^2 + (B_1 omega A + (8 / (3 pi)) a omega^2 A^2 + (3/4) b_3 omega^3 A^3
    + 4 M_f / pi)^2`` with ``G_1(A) = (1 / pi) int_0^{2 pi} G(A cos t) cos t dt`` the first Fourier coefficient
    of the restoring (for the quintic ``omega_n^2 A + (3/4) c_3 A^3 + (5/8) c_5 A^5``).

    Parameters
    ----------
    model : RollModel
    omega : float
        Forcing frequency [rad/s].
    amplitude : float
        Roll amplitude [rad].

    Returns
    -------
    float

    Examples
    --------
    >>> import shiproll as sr
    >>> round(one_term_moment(sr.RollModel(1.0, zeta=0.05), 1.0, 0.1), 12)
    0.01
    """
    model = _check_model(model)
    omega = positive_float("omega", omega)
    A = positive_float("amplitude", amplitude)
    g1 = quad(lambda th: float(model.restoring_moment(A * math.cos(th))) * math.cos(th), 0.0, 2.0 * math.pi,
              limit=200)[0] / math.pi
    inphase = g1 - omega**2 * A
    quadrature = (model.linear_damping * omega * A + K_QUAD * model.quadratic_damping * omega**2 * A**2
                  + 0.75 * model.cubic_damping * omega**3 * A**3 + 4.0 * model.coulomb / math.pi)
    return math.hypot(inphase, quadrature)
