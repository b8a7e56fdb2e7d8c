"""Waves to roll moment: the sea's spectrum and band, its components drawn with a seed, and how a wave
becomes a roll moment.

A realisation of a long-crested sea is ``eta(t) = sum_i a_i cos(omega_i t + eps_i)`` (the elevation at G).
Its roll moment per unit total inertia is ``xi(t) = Re sum_i H(omega_i) a_i exp(i (omega_i t + eps_i))``,
with ``H`` [1/(s^2 m)] one of the transfers below, each named for what it is:

* :class:`TankSlope`, ``H = alpha0 omega_n^2 omega^2 / (2 g)``: the wave-slope formula of a model in a
  tank (Dostal et al.'s multi-frequency model), where ``alpha0`` absorbs the factor 2 between
  ``pi h / lambda`` and the slope ``k h``;
* :class:`TrueSlope`, ``H = -i alpha0 omega_n^2 omega^2 / g``: ``omega_n^2 alpha0`` times the true wave slope
  ``k a sin(omega t + eps)`` of a deep-water wave (the effective wave slope of a ship in beam seas);
* :class:`HullMoment`, ``H = conj(F4(omega)) / I_total``: the hull's potential-flow excitation moment
  (Capytaine's ``exp(-i omega t)`` convention turned round), interpolated on its frequency table.

For developers
--------------
Everything that turns waves into a roll moment builds on this module: :class:`shiproll.IrregularSea` and
:class:`shiproll.WaveExcitation`, :class:`shiproll.seaway.SeaState` and :class:`shiproll.seaway.DeadShip`,
``HullRollModel.irregular_sea`` and the scenario files (:class:`HullMomentTable` is the table a scenario
carries). :func:`draw_components` draws a sea with equal frequency bins; :func:`response_bins` and
:func:`converged_bins` place bins where a linear roll responds, so the roll's statistics converge with the
fewest components (see :data:`EFFECTIVE_COMPONENTS`). A new way from wave to moment is one small class
deriving from :class:`WaveMoment` that provides ``transfer(omega)``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from ._validation import finite_array, finite_float, positive_float
from .constants import G

SPECTRA = ("jonswap", "pm")
BAND = (0.5, 3.0)  # the frequencies a realisation covers, in multiples of the peak frequency

# A sum of N random-phase sinusoids of equal variance has kurtosis 3 - 1.5 / N; its rate of up-crossings
# of mean + 3 sigma is within about 2 % of Rice's from N = 100 on. Components are chosen so that the roll
# response holds at least this many "effective" components, N_eff = (sum v_i)^2 / sum v_i^2 of the
# response variances v_i of the components.
EFFECTIVE_COMPONENTS = 100
MAX_COMPONENTS = 8192
ZETA_FLOOR = 0.01  # bandwidth given to a model without (or with only non-linear) damping


# ------------------------------------------------------------------ spectrum and band
def check_spectrum(spectrum: str, gamma: float) -> float:
    """The peak enhancement of ``spectrum`` (1 for "pm"), refused for an unknown name or ``gamma < 1``."""
    if spectrum not in SPECTRA:
        raise ValueError(f"spectrum must be one of {SPECTRA}, got {spectrum!r}")
    if spectrum == "pm":
        return 1.0
    gamma = finite_float("gamma", gamma)
    if gamma < 1.0:
        raise ValueError(f"gamma={gamma} is below 1; the JONSWAP peak enhancement is >= 1 (3.3 is the mean)")
    return gamma


def jonswap(omega, hs, tp, gamma=3.3) -> np.ndarray:
    """JONSWAP spectral density ``S(omega)`` [m^2 s/rad], one-sided (Pierson-Moskowitz for ``gamma = 1``).

    ``S = (1 - 0.287 ln gamma) 5/16 Hs^2 omega_p^4 omega^-5 exp(-1.25 (omega/omega_p)^-4) gamma^r``,
    ``r = exp(-(omega - omega_p)^2 / (2 sigma^2 omega_p^2))``, ``sigma`` 0.07 below the peak, 0.09 above
    (DNV-RP-C205, 3.5.5).

    Parameters
    ----------
    omega : array_like
        Frequencies [rad/s], > 0.
    hs : float
        Significant wave height [m].
    tp : float
        Peak period [s].
    gamma : float
        Peak enhancement [1].

    Examples
    --------
    >>> import numpy as np
    >>> from shiproll.waves import jonswap
    >>> w = np.linspace(0.2, 5.0, 20001)
    >>> round(4.0 * float(np.trapezoid(jonswap(w, 2.0, 8.0), w)) ** 0.5, 2)   # Hs
    2.0
    """
    w = np.asarray(omega, dtype=float)
    wp = 2.0 * math.pi / tp
    pm = 5.0 / 16.0 * hs**2 * wp**4 * w**-5.0 * np.exp(-1.25 * (w / wp) ** -4.0)
    if gamma == 1.0:
        return pm
    sigma = np.where(w <= wp, 0.07, 0.09)
    peak = gamma ** np.exp(-((w - wp) ** 2) / (2.0 * sigma**2 * wp**2))
    return (1.0 - 0.287 * math.log(gamma)) * pm * peak


def pierson_moskowitz(omega, hs, tp) -> np.ndarray:
    """Pierson-Moskowitz spectral density [m^2 s/rad] (JONSWAP with ``gamma = 1``)."""
    return jonswap(omega, hs, tp, 1.0)


def spectral_density(omega, hs, tp, spectrum="jonswap", gamma=3.3) -> np.ndarray:
    """One-sided wave spectral density [m^2 s/rad] of ``spectrum`` ("jonswap" or "pm")."""
    return jonswap(omega, hs, tp, check_spectrum(spectrum, gamma))


def band(tp) -> tuple[float, float]:
    """The frequencies a realisation covers, ``BAND`` times the peak frequency ``2 pi / tp`` [rad/s]."""
    wp = 2.0 * math.pi / tp
    return BAND[0] * wp, BAND[1] * wp


# ------------------------------------------------------------------ components
class WaveComponents(NamedTuple):
    """Wave components ``eta = sum amplitude cos(omega t + phase)``: arrays [m], [rad/s], [rad]."""

    amplitude: np.ndarray
    omega: np.ndarray
    phase: np.ndarray


def draw_components(hs, tp, n, seed, spectrum="jonswap", gamma=3.3) -> WaveComponents:
    """``n`` components of a sea for one seed: frequencies jittered inside equal bins of :func:`band`,
    ``a = sqrt(2 S(omega) d omega)``, uniform random phases.

    Examples
    --------
    >>> from shiproll.waves import draw_components
    >>> c = draw_components(2.0, 8.0, 400, seed=1)
    >>> round(4.0 * float((c.amplitude**2 / 2).sum()) ** 0.5, 1)   # Hs of the realisation
    2.0
    """
    g = check_spectrum(spectrum, gamma)
    rng = np.random.default_rng(seed)
    n = int(n)
    lo, hi = band(tp)
    edges = np.linspace(lo, hi, n + 1)
    dw = edges[1] - edges[0]
    w = edges[:-1] + dw * rng.uniform(0.0, 1.0, n)
    amp = np.sqrt(2.0 * jonswap(w, hs, tp, g) * dw)
    phase = rng.uniform(0.0, 2.0 * math.pi, n)
    return WaveComponents(amp, w, phase)


def draw_in_bins(density, edges, seed) -> WaveComponents:
    """Components of a process of one-sided ``density(omega)``, one per bin of ``edges`` [rad/s]: the
    frequency jittered inside its bin, the amplitude ``sqrt(2 density(omega) width)``, a uniform phase."""
    rng = np.random.default_rng(seed)
    edges = np.asarray(edges, dtype=float)
    n = edges.size - 1
    width = np.diff(edges)
    w = edges[:-1] + width * rng.uniform(0.0, 1.0, n)
    amp = np.sqrt(2.0 * density(w) * width)
    return WaveComponents(amp, w, rng.uniform(0.0, 2.0 * math.pi, n))


def linear_gain(omega, omega_n, zeta) -> np.ndarray:
    """``|H|^2 = 1 / ((omega_n^2 - omega^2)^2 + (2 zeta omega_n omega)^2)`` of a linear roll model [s^4]."""
    w = np.asarray(omega, dtype=float)
    return 1.0 / ((omega_n**2 - w**2) ** 2 + (2.0 * zeta * omega_n * w) ** 2)


def effective_count(variances) -> float:
    """``N_eff = (sum v)^2 / sum v^2`` of component variances ``v``: how many equal components they are worth."""
    v = np.asarray(variances, dtype=float)
    return float(v.sum() ** 2 / (v**2).sum()) if v.size and np.any(v > 0) else 0.0


def response_bins(lo, hi, n, response_density, *, log=False, share=0.5, grid=4096) -> np.ndarray:
    """Edges of ``n`` bins over ``[lo, hi]`` [rad/s] holding equal shares of a measure that is ``share`` the
    roll response's variance (``response_density``, one-sided) and ``1 - share`` the band itself (uniform,
    or uniform in ``log omega``), so components sit where the roll responds and still cover the band."""
    x = np.geomspace(lo, hi, grid) if log else np.linspace(lo, hi, grid)
    v = np.asarray(response_density(x), dtype=float)
    cum_r = np.concatenate([[0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) * np.diff(x))])
    cum_b = np.log(x / lo) / math.log(hi / lo) if log else (x - lo) / (hi - lo)
    cum = (1.0 - share) * cum_b + share * (cum_r / cum_r[-1] if cum_r[-1] > 0 else cum_b)
    edges = np.interp(np.linspace(0.0, 1.0, int(n) + 1), cum, x)
    edges[0], edges[-1] = lo, hi
    return edges


def converged_bins(lo, hi, force_density, omega_n, zeta, *, log=False, start=64,
                   target=EFFECTIVE_COMPONENTS) -> tuple[np.ndarray, float]:
    """The fewest :func:`response_bins` (from ``start``, by factors of sqrt 2) whose components hold at
    least ``target`` effective components of the roll response of a linear model, and that ``N_eff``.

    ``force_density`` is the one-sided density of the moment per unit inertia [1/s^4 s/rad]; ``zeta`` below
    :data:`ZETA_FLOOR` is raised to it. Capped at :data:`MAX_COMPONENTS`.

    Examples
    --------
    >>> from shiproll.waves import converged_bins
    >>> edges, n_eff = converged_bins(0.2, 3.0, lambda w: 1.0 + 0.0 * w, omega_n=1.0, zeta=0.05)
    >>> n_eff >= 100
    True
    """
    z = max(float(zeta), ZETA_FLOOR)
    resp = lambda w: linear_gain(w, omega_n, z) * force_density(w)  # noqa: E731
    n = int(start)
    while True:
        edges = response_bins(lo, hi, n, resp, log=log)
        mid = 0.5 * (edges[1:] + edges[:-1])
        n_eff = effective_count(resp(mid) * np.diff(edges))
        if n_eff >= target or n >= MAX_COMPONENTS:
            return edges, n_eff
        n = min(MAX_COMPONENTS, int(math.ceil(n * math.sqrt(2.0))))


# ------------------------------------------------------------------ wave to roll moment
class WaveMoment:
    """How a wave of unit amplitude becomes a roll moment per unit total inertia (base class)."""

    name = "wave moment"

    def transfer(self, omega) -> np.ndarray:
        """Complex ``H(omega)`` [1/(s^2 m)]: ``xi = Re(H a exp(i (omega t + eps)))`` for the wave ``a cos(omega t + eps)``."""
        raise NotImplementedError

    def harmonics(self, amplitude, omega, phase) -> np.ndarray:
        """Rows ``(moment amplitude [1/s^2], omega [rad/s], phase [rad])`` meaning ``m sin(omega t + phase)``."""
        w = np.asarray(omega, dtype=float)
        h = self.transfer(w) * np.asarray(amplitude, dtype=float)
        eps = np.asarray(phase, dtype=float)
        return np.column_stack([np.abs(h), w, (eps + np.angle(h) + 0.5 * math.pi) % (2.0 * math.pi)])

    def density(self, omega, wave_density) -> np.ndarray:
        """One-sided density of the moment per unit inertia [1/s^4 s/rad] from the wave's [m^2 s/rad]."""
        return np.abs(self.transfer(omega)) ** 2 * np.asarray(wave_density, dtype=float)


@dataclass(frozen=True)
class _Slope(WaveMoment):
    """A wave-slope moment: ``alpha0`` [1], ``omega_n`` [rad/s] and ``g`` [m/s^2], checked on entry."""

    alpha0: float = 1.0
    omega_n: float = 1.0
    g: float = G

    def __post_init__(self):
        object.__setattr__(self, "alpha0", finite_float("alpha0", self.alpha0))
        object.__setattr__(self, "omega_n", positive_float("omega_n", self.omega_n))
        object.__setattr__(self, "g", positive_float("g", self.g))


@dataclass(frozen=True)
class TankSlope(_Slope):
    """The tank's wave-slope formula ``xi = alpha0 omega_n^2 / (2 g) h Omega^2 cos(Omega t + eps)``.

    Parameters
    ----------
    alpha0 : float
        Effective wave-slope coefficient [1].
    omega_n : float
        Natural roll frequency [rad/s].
    g : float
        Gravity [m/s^2].

    Examples
    --------
    >>> from shiproll.waves import TankSlope
    >>> float(TankSlope(1.0, 2.0, g=10.0).transfer(3.0).real)   # 4 / 20 * 9
    1.8
    """

    name = "the tank's wave-slope formula alpha0 omega_n^2 / (2 g) h Omega^2"

    @property
    def factor(self) -> float:
        """``alpha0 omega_n^2 / (2 g)`` [s^-2 / (m s^-2)]."""
        return self.alpha0 * self.omega_n**2 / (2.0 * self.g)

    def transfer(self, omega):
        return self.factor * np.asarray(omega, dtype=float) ** 2 + 0j

    def harmonics(self, amplitude, omega, phase):
        w = np.asarray(omega, dtype=float)
        return np.column_stack([self.factor * np.asarray(amplitude, dtype=float) * w**2, w,
                                np.asarray(phase, dtype=float) + 0.5 * math.pi])


@dataclass(frozen=True)
class TrueSlope(_Slope):
    """``omega_n^2 alpha0`` times the true slope ``k a sin(omega t + eps)``, ``k = omega^2 / g`` (deep water).

    Parameters
    ----------
    alpha0 : float
        Effective wave-slope coefficient [1].
    omega_n : float
        Natural roll frequency [rad/s].
    g : float
        Gravity [m/s^2].

    Examples
    --------
    >>> from shiproll.waves import TrueSlope
    >>> complex(TrueSlope(1.0, 2.0, g=10.0).transfer(3.0))   # -i 4 * 9 / 10
    -3.6j
    """

    name = "the effective wave slope omega_n^2 alpha0 k a"


    def transfer(self, omega):
        return -1j * self.alpha0 * self.omega_n**2 * np.asarray(omega, dtype=float) ** 2 / self.g


@dataclass(frozen=True, eq=False)
class HullMoment(WaveMoment):
    """The hull's excitation moment ``conj(F4(omega)) / I_total``, F4 interpolated on its table.

    Parameters
    ----------
    omega : array_like
        Increasing frequencies of the table [rad/s].
    f4 : array_like of complex
        Roll excitation moment about G per metre of wave amplitude [N m/m], Capytaine's convention: the
        moment is ``Re(F4 a exp(-i omega t))`` in the wave ``a cos(omega t)`` (crest at G at ``t = 0``).
    total_inertia : float
        ``I_total`` [kg m^2].
    heading : float
        Wave heading of the table [rad] (pi/2: beam seas from starboard to port).

    Real and imaginary parts are interpolated linearly; a frequency outside the table is refused.

    Examples
    --------
    >>> import numpy as np
    >>> from shiproll.waves import HullMoment
    >>> m = HullMoment([1.0, 2.0], [1e5 + 0j, 3e5 + 1e5j], total_inertia=1e5)
    >>> complex(m.transfer(1.5))   # conj(2e5 + 0.5e5 j) / 1e5
    (2-0.5j)
    """

    omega: np.ndarray
    f4: np.ndarray
    total_inertia: float
    heading: float = math.pi / 2
    name = "the hull's F4 / I_total"

    def __post_init__(self):
        w = finite_array("wave moment omega", self.omega, min_size=2)
        if np.any(np.diff(w) <= 0) or w[0] <= 0:
            raise ValueError("the wave moment's frequencies must be positive and increase strictly; sort the table")
        f4 = np.asarray(self.f4, dtype=complex)
        if f4.shape != w.shape or not np.all(np.isfinite(f4)):
            raise ValueError(f"F4 needs one finite complex value per frequency, got shape {f4.shape} for {w.size} "
                             "frequencies")
        object.__setattr__(self, "omega", w)
        object.__setattr__(self, "f4", f4)
        object.__setattr__(self, "total_inertia", positive_float("total_inertia", self.total_inertia))
        object.__setattr__(self, "heading", finite_float("heading", self.heading))

    @classmethod
    def solve(cls, hull, lo, hi, n, heading=math.pi / 2) -> "HullMoment":
        """F4 of a hull roll model (``excitation_moment``, ``total_inertia``) at ``n`` frequencies over ``[lo, hi]``."""
        grid = np.linspace(lo, hi, int(n))
        return cls(grid, np.asarray(hull.excitation_moment(grid, heading)), hull.total_inertia, heading)

    def f4_at(self, omega) -> np.ndarray:
        """F4 [N m/m] interpolated at ``omega`` [rad/s] (real and imaginary parts)."""
        w = np.asarray(omega, dtype=float)
        lo, hi = self.omega[0], self.omega[-1]
        if w.size and (w.min() < lo * (1.0 - 1e-12) or w.max() > hi * (1.0 + 1e-12)):
            raise ValueError(f"the hull's wave moment is tabulated over {lo:.4g} .. {hi:.4g} rad/s, the waves ask for "
                             f"{w.min():.4g} .. {w.max():.4g} rad/s; tabulate F4 over a wider band "
                             "(shiproll hull --wave-moment-band) or choose waves inside it")
        return np.interp(w, self.omega, self.f4.real) + 1j * np.interp(w, self.omega, self.f4.imag)

    def transfer(self, omega):
        return np.conj(self.f4_at(omega)) / self.total_inertia


@dataclass(frozen=True, eq=False)
class HullMomentTable:
    """The hull's F4 against frequency and heading, as a roll-model scenario carries it.

    Parameters
    ----------
    omega : array_like, shape (n,)
        Increasing frequencies [rad/s].
    heading : array_like, shape (m,)
        Wave headings [rad].
    f4 : array_like of complex, shape (m, n)
        F4 [N m/m] per heading and frequency (see :class:`HullMoment` for the convention).
    total_inertia : float
        ``I_total`` [kg m^2] of the roll model the table belongs to.
    """

    omega: np.ndarray
    heading: np.ndarray
    f4: np.ndarray
    total_inertia: float

    def __post_init__(self):
        h = finite_array("wave moment heading", self.heading)
        f4 = np.asarray(self.f4, dtype=complex)
        if f4.ndim != 2 or f4.shape[0] != h.size:
            raise ValueError(f"F4 needs one row per heading ({h.size}), got shape {f4.shape}")
        object.__setattr__(self, "heading", h)
        object.__setattr__(self, "f4", f4)
        object.__setattr__(self, "omega", finite_array("wave moment omega", self.omega, min_size=2))
        self.at(h[0])  # validates the rows

    def at(self, heading=math.pi / 2) -> HullMoment:
        """The :class:`HullMoment` of one tabulated heading [rad]."""
        i = int(np.argmin(np.abs(self.heading - heading)))
        if abs(self.heading[i] - heading) > 1e-6:
            raise ValueError(f"the hull's wave moment is tabulated at headings {np.degrees(self.heading).round(3).tolist()} "
                             f"deg, not at {math.degrees(heading):g} deg; tabulate it there (shiproll hull "
                             "--headings-deg)")
        return HullMoment(self.omega, self.f4[i], self.total_inertia, float(self.heading[i]))


@dataclass(frozen=True, eq=False)
class ModelWithWaveMoment:
    """A roll model (per unit total inertia) with the hull's wave moment it was built with.

    What a roll-model scenario written from a hull holds: :class:`shiproll.seaway.DeadShip` and the
    excitations take the wave moment from it as from a hull roll model.

    Parameters
    ----------
    model : RollModel
    wave_moment : HullMomentTable
    """

    model: object
    wave_moment: HullMomentTable

    @property
    def total_inertia(self) -> float:
        """``I_total`` [kg m^2]."""
        return self.wave_moment.total_inertia

    def hull_moment(self, heading=math.pi / 2) -> HullMoment:
        """The :class:`HullMoment` at ``heading`` [rad]."""
        return self.wave_moment.at(heading)


# ------------------------------------------------------------------ the dispersion relation
def wavelength(omega, g=G, water_depth=math.inf) -> float:
    """Length [m] of a linear gravity wave of frequency ``omega`` [rad/s] (finite depth where given).

    Examples
    --------
    >>> round(wavelength(1.0), 3)   # deep water: 2 pi g / omega^2
    61.638
    """
    omega = float(omega)
    k = omega**2 / g
    if math.isfinite(water_depth):
        from scipy.optimize import brentq

        h = float(water_depth)
        k = brentq(lambda kk: kk * math.tanh(kk * h) - omega**2 / g, 1e-12, k / math.tanh(min(k * h, 50.0)) + 10 / h)
    return 2 * math.pi / k
