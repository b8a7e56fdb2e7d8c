"""Roll excitation per unit inertia ``xi(t)``. Excitations add with ``+``.

For developers
--------------
A new excitation is one small class deriving from :class:`Excitation` that provides

1. ``harmonics(model)`` -> float array (n, 3) of ``(amplitude [1/s^2], omega [rad/s], phase [rad])``
   rows meaning ``amplitude * sin(omega t + phase)``, and/or
2. ``tables(model)`` -> list of ``(t [s], values [1/s^2])`` pairs, linearly interpolated, ends held, and/or
3. ``modulation(model)`` -> None or ``(omega [rad/s], cos (K, n), sin (K, n))``: a restoring that varies
   with time (parametric excitation, :class:`RestoringModulation`), added to ``G(phi)``.

``model`` is the :class:`~shiproll.RollModel` being simulated (for terms that scale with
``omega_n``). Evaluation (``__call__``), sums and packing for the compiled engine then work unchanged.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ._validation import LARGEST, bounded, finite_array, finite_float, nonnegative_float, positive_float, warn_if_degrees
from .constants import G
from .waves import TankSlope, WaveMoment, check_spectrum, draw_components

_EMPTY = np.zeros((0, 3))


class Excitation:
    """Base class: ``xi(t) = sum of harmonics + sum of tables``.

    A new excitation derives from it and provides ``harmonics``, ``tables`` and/or ``modulation`` (see the
    module's notes); evaluation with ``xi(t)`` [1/s^2] and sums with ``+`` then work unchanged.

    Examples
    --------
    >>> import numpy as np, shiproll as sr
    >>> class TwoTones(sr.Excitation):
    ...     def harmonics(self, model=None):   # rows (amplitude [1/s^2], omega [rad/s], phase [rad])
    ...         return np.array([[0.1, 1.0, 0.0], [0.05, 3.0, 0.0]])
    >>> xi = TwoTones()
    >>> np.round(xi([0.0, 1.0]), 6)   # 0.1 sin(1) + 0.05 sin(3) at t = 1 s
    array([0.      , 0.091203])
    >>> isinstance(xi + sr.ConstantMoment(0.02), sr.SumExcitation)
    True
    """

    def harmonics(self, model=None) -> np.ndarray:
        return _EMPTY

    def tables(self, model=None) -> list:
        return []

    def modulation(self, model=None):
        """The restoring modulation ``(omega, cos, sin)`` this excitation carries, or None."""
        return None

    def __add__(self, other):
        if not isinstance(other, Excitation):
            return NotImplemented
        return SumExcitation((self, other))

    def __call__(self, t, model=None):
        """Evaluate ``xi(t)`` [1/s^2] at times ``t`` [s] (through the compiled engine)."""
        from .engine.evaluate import excitation_array

        return excitation_array(np.asarray(t, dtype=float), self, model)


@dataclass(frozen=True)
class SumExcitation(Excitation):
    """The sum of several excitations (what ``a + b`` of two excitations makes); nested sums are flattened.

    Parameters
    ----------
    terms : tuple of Excitation

    Examples
    --------
    >>> import shiproll as sr
    >>> xi = sr.HarmonicMoment(0.1, 1.0) + sr.ConstantMoment(0.02)
    >>> type(xi).__name__, len(xi.terms)
    ('SumExcitation', 2)
    >>> round(float(xi(0.0)), 6)   # the harmonic is zero at t = 0, the constant 0.02 1/s^2
    0.02
    """

    terms: tuple

    def __post_init__(self):
        flat = []
        for term in self.terms:
            if not isinstance(term, Excitation):
                raise TypeError(f"cannot add {type(term).__name__} to an excitation")
            flat.extend(term.terms if isinstance(term, SumExcitation) else [term])
        object.__setattr__(self, "terms", tuple(flat))

    def harmonics(self, model=None):
        parts = [t.harmonics(model) for t in self.terms]
        return np.concatenate(parts) if parts else _EMPTY

    def tables(self, model=None):
        return [tab for t in self.terms for tab in t.tables(model)]

    def modulation(self, model=None):
        mods = [m for m in (t.modulation(model) for t in self.terms) if m is not None]
        if len(mods) > 1:
            raise ValueError(f"an excitation can hold one restoring modulation, this sum has {len(mods)}; "
                             "combine them into one sr.RestoringModulation with a common omega")
        return mods[0] if mods else None


@dataclass(frozen=True)
class HarmonicMoment(Excitation):
    """Harmonic roll moment ``xi = amplitude sin(omega t + phase)`` (HERM).

    Parameters
    ----------
    amplitude : float
        ``m0 = M0 / I_total`` [1/s^2].
    omega : float
        Angular frequency [rad/s], > 0.
    phase : float
        Phase [rad].

    Examples
    --------
    >>> import shiproll as sr
    >>> xi = sr.HarmonicMoment(2.0, 4.8)
    >>> round(float(xi(0.1)), 6)
    0.923558
    """

    amplitude: float
    omega: float
    phase: float = 0.0

    def __post_init__(self):
        object.__setattr__(self, "amplitude", bounded("amplitude", self.amplitude, "rad/s^2"))
        object.__setattr__(self, "omega", positive_float("omega", bounded("omega", self.omega, "rad/s")))
        object.__setattr__(self, "phase", finite_float("phase", self.phase))

    @classmethod
    def from_physical(cls, moment, inertia, omega, phase=0.0):
        """From a moment amplitude ``M0`` [N m] and the total inertia [kg m^2]."""
        return cls(finite_float("moment", moment) / positive_float("inertia", inertia), omega, phase)

    def harmonics(self, model=None):
        return np.array([[self.amplitude, self.omega, self.phase]])


@dataclass(frozen=True)
class ConstantMoment(Excitation):
    """A constant moment per unit inertia [1/s^2] (a steady heeling moment, e.g. wind).

    Parameters
    ----------
    value : float
        ``M / I_total`` [1/s^2]; positive heels towards positive roll angles.

    Examples
    --------
    A linear model settles at the static heel ``value / omega_n^2`` [rad]:

    >>> import shiproll as sr
    >>> model = sr.RollModel(omega_n=1.0, zeta=0.05)
    >>> res = sr.simulate(model, sr.ConstantMoment(0.05), y0=(0.0, 0.0), t_span=(0.0, 200.0))
    >>> round(float(res.phi[-1]), 4)
    0.05
    """

    value: float

    def __post_init__(self):
        object.__setattr__(self, "value", finite_float("value", self.value))

    def harmonics(self, model=None):
        return np.array([[self.value, 0.0, 0.5 * math.pi]])


@dataclass(frozen=True)
class WaveComponent:
    """One regular wave component: amplitude ``h`` [m], frequency ``omega`` [rad/s], phase [rad].

    Parameters
    ----------
    amplitude : float
        Wave amplitude ``h`` [m], >= 0.
    omega : float
        Wave frequency [rad/s], > 0.
    phase : float
        Phase ``eps`` [rad].

    Examples
    --------
    >>> import shiproll as sr
    >>> wave = sr.WaveComponent(0.01, 5.0)
    >>> round(wave.wavelength, 4)   # deep water, m
    2.4655
    >>> sr.WaveComponent.from_motor_speed(2.5, 0.01).omega   # a flap at 2.5 rad/s makes 5 rad/s waves
    5.0
    """

    amplitude: float
    omega: float
    phase: float = 0.0

    def __post_init__(self):
        object.__setattr__(self, "amplitude", nonnegative_float("wave amplitude", self.amplitude))
        object.__setattr__(self, "omega", positive_float("wave omega", bounded("wave omega", self.omega, "rad/s")))
        object.__setattr__(self, "phase", finite_float("wave phase", self.phase))
        warn_if_degrees("wave phase", self.phase)

    @classmethod
    def from_motor_speed(cls, motor_speed, amplitude, phase=0.0):
        """A flap wave maker at motor speed ``N_m`` [rad/s] makes waves at ``2 N_m``."""
        return cls(amplitude, 2.0 * positive_float("motor_speed", motor_speed), phase)

    @property
    def wavelength(self) -> float:
        """Deep-water wavelength ``2 pi g / omega^2`` [m]."""
        return 2.0 * math.pi * G / self.omega**2


def _omega_n(omega_n, model):
    if omega_n is None:
        if model is None:
            raise ValueError("a wave excitation needs omega_n: pass omega_n= or evaluate it with a model")
        omega_n = model.omega_n
    return omega_n


def _check_moment(moment):
    if moment is not None and not isinstance(moment, WaveMoment):
        raise TypeError(f"moment must be a wave moment of shiproll.waves (TankSlope, TrueSlope, HullMoment) or None, "
                        f"got {type(moment).__name__}")
    return moment


#: the largest |alpha0| taken: beyond it the moment is no wave's (and the integrator's steps vanish)
ALPHA0_LIMIT = 100.0


@dataclass(frozen=True)
class WaveExcitation(Excitation):
    """Regular wave components as a roll moment: by default the multi-frequency wave-slope model of a
    model in a tank (Dostal et al.), ``xi = alpha0 omega_n^2 / (2 g) sum_i h_i Omega_i^2 cos(Omega_i t + eps_i)``
    (:class:`shiproll.waves.TankSlope`), or through another wave moment (a hull's F4).

    Parameters
    ----------
    components : sequence of WaveComponent
    alpha0 : float
        Effective wave-slope coefficient [1].
    omega_n : float, optional
        Natural frequency [rad/s]; None takes the simulated model's.
    g : float
        Gravity [m/s^2].
    moment : shiproll.waves.WaveMoment, optional
        How a wave becomes a roll moment (e.g. :class:`shiproll.waves.HullMoment`); None: the tank's slope
        formula with ``alpha0``, ``omega_n`` and ``g``.

    Examples
    --------
    >>> import shiproll as sr
    >>> xi = sr.WaveExcitation([sr.WaveComponent(0.01, 5.0)], omega_n=4.0)
    >>> round(float(xi(0.0)), 6)   # 16 / (2 g) 0.01 * 25
    0.203874
    """

    components: tuple
    alpha0: float = 1.0
    omega_n: float | None = None
    g: float = G
    moment: WaveMoment | None = None

    def __post_init__(self):
        if isinstance(self.components, WaveComponent):
            raise TypeError("components must be a list of sr.WaveComponent, got a single one; wrap it in a list: "
                            "sr.WaveExcitation([sr.WaveComponent(...)])")
        try:
            comps = tuple(self.components)
        except TypeError:
            raise TypeError(f"components must be a list of sr.WaveComponent, got {type(self.components).__name__}") from None
        if not comps or not all(isinstance(c, WaveComponent) for c in comps):
            raise TypeError("components must be a non-empty sequence of sr.WaveComponent")
        object.__setattr__(self, "components", comps)
        object.__setattr__(self, "alpha0", finite_float("alpha0", self.alpha0))
        if abs(self.alpha0) > ALPHA0_LIMIT:
            raise ValueError(f"alpha0={self.alpha0:g} is no effective wave-slope coefficient: it is of order 1 for a "
                             f"hull (tank fits give 3-4); pass a value within +/-{ALPHA0_LIMIT:g}")
        if self.omega_n is not None:
            object.__setattr__(self, "omega_n", positive_float("omega_n", self.omega_n))
        object.__setattr__(self, "g", positive_float("g", self.g))
        _check_moment(self.moment)

    def wave_moment(self, model=None) -> WaveMoment:
        """The wave moment used: ``moment``, or the tank's slope formula."""
        if self.moment is not None:
            return self.moment
        return TankSlope(self.alpha0, _omega_n(self.omega_n, model), self.g)

    def harmonics(self, model=None):
        c = self.components
        return self.wave_moment(model).harmonics(np.array([x.amplitude for x in c]), np.array([x.omega for x in c]),
                                                 np.array([x.phase for x in c]))


@dataclass(frozen=True, eq=False)
class TabulatedExcitation(Excitation):
    """A measured moment per unit inertia, linearly interpolated (held constant outside the record).

    Parameters
    ----------
    t : array_like
        Strictly increasing times [s].
    values : array_like
        ``xi`` at those times [1/s^2].

    Examples
    --------
    >>> import numpy as np, shiproll as sr
    >>> xi = sr.TabulatedExcitation([0.0, 1.0, 2.0], [0.0, 0.1, 0.0])
    >>> np.round(xi([0.5, 1.5, 5.0]), 6)   # interpolated, the last value held after the record
    array([0.05, 0.05, 0.  ])
    """

    t: np.ndarray
    values: np.ndarray

    def __post_init__(self):
        t = finite_array("t", self.t, min_size=2)
        v = finite_array("values", self.values, min_size=2)
        if t.shape != v.shape:
            raise ValueError(f"t and values need the same length, got {t.size} and {v.size}")
        if np.any(np.diff(t) <= 0):
            i = int(np.flatnonzero(np.diff(t) <= 0)[0])
            raise ValueError(f"t must increase strictly; t[{i + 1}]={t[i + 1]} follows t[{i}]={t[i]}")
        object.__setattr__(self, "t", t)
        object.__setattr__(self, "values", v)

    @classmethod
    def from_wave_record(cls, t, eta, alpha0=1.0, omega_n=None, g=G):
        """A wave-gauge record ``eta(t)`` [m] passed through the slope model.

        Each Fourier component ``h cos(Omega t + eps)`` becomes ``alpha0 omega_n^2/(2g) h Omega^2 cos(...)``,
        i.e. ``xi = -alpha0 omega_n^2/(2g) eta''``, computed spectrally on the uniform record.
        ``omega_n`` is required here (the record is converted once).
        """
        t = finite_array("t", t, min_size=8)
        eta = finite_array("eta", eta, min_size=8)
        dt = np.diff(t)
        if np.any(dt <= 0) or np.ptp(dt) > 1e-6 * dt.mean():
            raise ValueError("from_wave_record needs uniformly sampled, increasing times; resample the record first")
        fac = TankSlope(alpha0, _omega_n(omega_n, None), g).factor
        spec = np.fft.rfft(eta - eta.mean())
        w = 2.0 * math.pi * np.fft.rfftfreq(eta.size, dt.mean())
        xi = np.fft.irfft(fac * w**2 * spec, n=eta.size)
        return cls(t, xi)

    def tables(self, model=None):
        return [(self.t, self.values)]


@dataclass(frozen=True, eq=False)
class RestoringModulation(Excitation):
    """A restoring that varies with time: parametric excitation, added to the model's ``G(phi)``.

    ``M(t, phi) = sum_{k=1..K} [P_k(phi) cos(k omega t) + Q_k(phi) sin(k omega t)]`` [1/s^2 * rad], with
    ``P_k(phi) = sum_j cos[k-1, j] phi^j`` and ``Q_k`` likewise from ``sin``; the roll equation becomes
    ``phi'' + damping + G(phi) + M(t, phi) = xi(t)``, and sticking, impacts and capsize see ``M`` in the
    free force as they see ``xi``. It adds to other excitations with ``+`` (one modulation per sum) and
    contributes nothing to ``xi(t)`` itself. A ship in a longitudinal wave is built by
    :func:`shiproll.parametric.wave_modulation`.

    Parameters
    ----------
    omega : float
        Fundamental angular frequency ``omega`` [rad/s] (the encounter frequency), > 0.
    cos : array_like, shape (K, n)
        Row ``k - 1``: coefficients of ``cos(k omega t)`` by power ``j = 0 .. n-1`` of ``phi``
        [1/s^2 / rad^(j-1)].
    sin : array_like, shape (K, n), optional
        The same for ``sin(k omega t)``; default zeros.

    Examples
    --------
    The damped Mathieu equation ``phi'' + 0.04 phi' + (1 + 0.3 cos(2 t)) phi = 0``:

    >>> import shiproll as sr
    >>> mod = sr.RestoringModulation(2.0, [[0.0, 0.3]])
    >>> round(float(mod.moment(0.0, 0.1)), 6)
    0.03
    >>> res = sr.simulate(sr.RollModel(1.0, zeta=0.02), mod, y0=(1e-3, 0.0), t_span=(0.0, 100.0))
    >>> bool(abs(res.phi[-1]) > 1e-3)   # inside the first instability tongue it grows
    True
    """

    omega: float
    cos: np.ndarray
    sin: np.ndarray | None = None

    def __post_init__(self):
        object.__setattr__(self, "omega", positive_float("omega", bounded("omega", self.omega, "rad/s")))
        pc = _coefficient_rows("cos", self.cos)
        qs = np.zeros_like(pc) if self.sin is None else _coefficient_rows("sin", self.sin)
        if qs.shape != pc.shape:
            raise ValueError(f"cos and sin must have the same shape (harmonics, powers), got {pc.shape} and {qs.shape}")
        object.__setattr__(self, "cos", pc)
        object.__setattr__(self, "sin", qs)

    def modulation(self, model=None):
        return self.omega, self.cos, self.sin

    @property
    def harmonic_count(self) -> int:
        """``K``, the number of harmonics of ``omega``."""
        return self.cos.shape[0]

    def moment(self, t, phi):
        """``M(t, phi)`` [1/s^2 * rad] at times ``t`` [s] and angles ``phi`` [rad] (broadcast; through the engine)."""
        from .engine.evaluate import modulation_array

        return modulation_array(t, phi, self)


def _coefficient_rows(name, value):
    """A (K, n) array of finite modulation coefficients (harmonics by powers of phi)."""
    arr = finite_array(name, value, ndim=2)
    if np.abs(arr).max() > LARGEST:
        raise ValueError(f"{name} has a coefficient beyond {LARGEST:g}, which overflows in double precision; check the units")
    return np.ascontiguousarray(arr)


@dataclass(frozen=True)
class IrregularSea(Excitation):
    """Irregular long-crested sea from a JONSWAP or Pierson-Moskowitz spectrum, random phases, seeded.

    Wave components ``h_i = sqrt(2 S(w_i) dw)`` at frequencies jittered inside equal bins of
    ``[0.5, 3] omega_p`` (:func:`shiproll.waves.draw_components`), then the slope model of
    :class:`WaveExcitation` (or ``moment``).

    Parameters
    ----------
    hs : float
        Significant wave height [m].
    tp : float
        Peak period [s].
    spectrum : {"jonswap", "pm"}
    gamma : float
        JONSWAP peak enhancement [1] (ignored for "pm").
    n_components : int
    seed : int
        Seed of the phases and frequency jitter.
    alpha0, omega_n, g, moment : as in :class:`WaveExcitation`.

    Examples
    --------
    >>> import shiproll as sr
    >>> sea = sr.IrregularSea(hs=0.1, tp=1.4, n_components=50, seed=2)
    >>> sea.harmonics(sr.RollModel(4.2)).shape
    (50, 3)
    """

    hs: float
    tp: float
    spectrum: str = "jonswap"
    gamma: float = 3.3
    n_components: int = 200
    seed: int = 0
    alpha0: float = 1.0
    omega_n: float | None = None
    g: float = G
    moment: WaveMoment | None = None

    def __post_init__(self):
        positive_float("hs", self.hs)
        positive_float("tp", self.tp)
        check_spectrum(self.spectrum, self.gamma)
        if int(self.n_components) < 1:
            raise ValueError(f"n_components must be at least 1, got {self.n_components}")
        _check_moment(self.moment)

    def components(self) -> tuple:
        """The wave components drawn for this seed."""
        amp, w, phase = draw_components(self.hs, self.tp, self.n_components, self.seed, self.spectrum, self.gamma)
        return tuple(WaveComponent(a, o, p) for a, o, p in zip(amp, w, phase))

    def harmonics(self, model=None):
        return WaveExcitation(self.components(), self.alpha0, self.omega_n, self.g, self.moment).harmonics(model)
