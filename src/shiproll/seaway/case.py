"""A ship in a sea state with wind: the roll moment per unit inertia of each realisation (issue 10, item 1).

Waves act through the hull's ``F4(omega) / I_total`` where a :class:`~shiproll.hull.rollmodel.HullRollModel`
is given (F4 solved once on a frequency grid over the sea's band and interpolated), otherwise through
the **effective wave slope** ``xi = omega_n^2 alpha0 k a sin(...)`` with ``k = omega^2 / g``, the wave
slope amplitude of a deep-water component of amplitude ``a`` (beam seas). Wind adds its steady and
gusty moment divided by ``I_total``. Realisation ``k`` of seed ``s`` draws its wave and gust phases
from ``numpy.random.SeedSequence(s).spawn``, so it is the same whichever batch or worker runs it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .._validation import finite_float, positive_float
from ..excitation import ConstantMoment, HarmonicMoment, SumExcitation
from ..model import G_STANDARD, RollModel
from .sea import SeaState
from .wind import Wind


@dataclass(frozen=True, eq=False)
class DeadShip:
    """A ship without way in beam seas (and beam wind): what realisations of its roll moment are made of.

    Parameters
    ----------
    ship : RollModel or HullRollModel
        The roll model (per unit total inertia). A ``HullRollModel`` brings its ``F4`` and ``I_total``.
    sea : SeaState
    wind : Wind, optional
    alpha0 : float
        Effective wave-slope coefficient [1] (used without a hull).
    inertia : float, optional
        Total roll inertia ``I_total`` [kg m^2]; needed for wind on a plain ``RollModel``.
    heading : float
        Wave heading [rad] for F4 (pi/2: beam seas from starboard to port).
    n_bem : int
        F4 frequencies over the sea's band.
    g : float
        Gravity [m/s^2].

    Examples
    --------
    >>> import shiproll as sr
    >>> case = sr.seaway.DeadShip(sr.RollModel(0.5, zeta=0.05), sr.seaway.SeaState(hs=3.0, tp=12.0))
    >>> xi = case.excitation(seed=1, realisation=0, n_components=50)
    >>> len(xi.terms)
    50
    """

    ship: object
    sea: SeaState
    wind: Wind | None = None
    alpha0: float = 1.0
    inertia: float | None = None
    heading: float = math.pi / 2
    n_bem: int = 24
    g: float = G_STANDARD
    _f4: dict = field(default_factory=dict, repr=False)

    def __post_init__(self):
        if not isinstance(self.sea, SeaState):
            raise TypeError(f"sea must be a shiproll.seaway.SeaState, got {type(self.sea).__name__}")
        if self.wind is not None and not isinstance(self.wind, Wind):
            raise TypeError(f"wind must be a shiproll.seaway.Wind or None, got {type(self.wind).__name__}")
        if not isinstance(self.model, RollModel):
            raise TypeError(f"ship must be a shiproll.RollModel or a hull roll model (sr.RollModel.from_hull), got "
                            f"{type(self.ship).__name__}")
        object.__setattr__(self, "alpha0", finite_float("alpha0", self.alpha0))
        if self.inertia is not None:
            object.__setattr__(self, "inertia", positive_float("inertia", self.inertia))
        if self.wind is not None and self.total_inertia is None:
            raise ValueError("a wind moment needs the total roll inertia to act per unit inertia: pass inertia= in "
                             "kg m^2, or a hull roll model (sr.RollModel.from_hull) that carries it")

    @property
    def model(self) -> RollModel:
        """The roll model that is simulated; a hull roll model's with its damping at zero speed (no way)."""
        ship = self.ship.at_speed(0.0) if hasattr(self.ship, "at_speed") else self.ship
        return getattr(ship, "model", ship)

    @property
    def hull(self):
        """The hull roll model, or None (effective wave slope)."""
        return self.ship if hasattr(self.ship, "excitation_moment") else None

    @property
    def total_inertia(self) -> float | None:
        """``I_total`` [kg m^2] (the hull's, else ``inertia``)."""
        return self.hull.total_inertia if self.hull is not None else self.inertia

    def roll_transfer(self, omega) -> np.ndarray:
        """Complex roll moment per unit inertia per metre of wave amplitude [1/(s^2 m)], ``exp(i omega t)``.

        With a hull: ``conj(F4) / I_total`` (the BEM's ``exp(-i omega t)`` convention turned round);
        without: ``-i alpha0 omega_n^2 omega^2 / g`` (the slope ``k a sin(omega t + eps)`` of the wave
        ``a cos(omega t + eps)``).
        """
        w = np.asarray(omega, dtype=float)
        if self.hull is None:
            return -1j * self.alpha0 * self.model.omega_n**2 * w**2 / self.g
        if "grid" not in self._f4:
            lo, hi = self.sea.band
            grid = np.linspace(lo, hi, int(self.n_bem))
            self._f4.update(grid=grid, f4=np.asarray(self.hull.excitation_moment(grid, self.heading)))
        grid, f4 = self._f4["grid"], self._f4["f4"]
        f = np.interp(w, grid, f4.real) + 1j * np.interp(w, grid, f4.imag)
        return np.conj(f) / self.hull.total_inertia

    def moment_density(self, omega) -> np.ndarray:
        """One-sided spectral density of the wave roll moment per unit inertia [1/s^4 s/rad]."""
        return np.abs(self.roll_transfer(omega)) ** 2 * self.sea.density(omega)

    def seeds(self, seed: int, realisations: int) -> list:
        """Per-realisation ``(wave seed, gust seed)`` integers from ``SeedSequence(seed)``."""
        return [tuple(int(x) for x in child.generate_state(2, np.uint32))
                for child in np.random.SeedSequence(int(seed)).spawn(int(realisations))]

    def excitation(self, *, seed: int, realisation: int, n_components: int = 200, _seeds=None):
        """The roll moment per unit inertia of one realisation: a sum of harmonic terms (and a constant)."""
        wave_seed, gust_seed = (_seeds or self.seeds(seed, realisation + 1))[realisation]
        a, w, eps = self.sea.components(n_components, wave_seed)
        h = self.roll_transfer(w) * a  # xi = Re(h exp(i (w t + eps))) = |h| sin(w t + eps + arg h + pi/2)
        terms = [HarmonicMoment(float(m), float(o), float(p))
                 for m, o, p in zip(np.abs(h), w, (eps + np.angle(h) + 0.5 * math.pi) % (2.0 * math.pi))]
        if self.wind is not None:
            inertia = self.total_inertia
            if self.wind.steady_moment != 0.0:
                terms.append(ConstantMoment(self.wind.steady_moment / inertia))
            terms += [HarmonicMoment(m / inertia, o, p) for m, o, p in self.wind.gust_components(gust_seed)]
        return SumExcitation(tuple(terms))
