"""A ship in a sea state with wind: the roll moment per unit inertia of each realisation.

Waves act through the hull's ``F4(omega) / I_total`` where a :class:`~shiproll.hull.rollmodel.HullRollModel`
is given (F4 solved once on a frequency grid over the sea's band and interpolated) or a roll model that
carries its hull's F4 table (:class:`shiproll.waves.ModelWithWaveMoment`, from a scenario file), otherwise
through the **effective wave slope** ``xi = omega_n^2 alpha0 k a sin(...)`` with ``k = omega^2 / g``, the
wave slope amplitude of a deep-water component of amplitude ``a`` (beam seas); :mod:`shiproll.waves` holds
all three. Wind adds its steady and gusty moment divided by ``I_total``. Realisation ``k`` of seed ``s``
draws its wave and gust phases from ``numpy.random.SeedSequence(s).spawn``, so it is the same whichever
batch or worker runs it. Without a component count, wave and gust components are placed where the roll
responds, as many as make its statistics converge (:func:`shiproll.waves.converged_bins`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .._validation import finite_float, positive_float
from ..constants import G
from ..excitation import ConstantMoment, HarmonicMoment, SumExcitation
from ..model import RollModel
from ..waves import HullMoment, ModelWithWaveMoment, TrueSlope, WaveMoment, converged_bins
from .sea import SeaState
from .wind import Wind


@dataclass(frozen=True, eq=False)
class DeadShip:
    """A ship without way in beam seas (and beam wind): what realisations of its roll moment are made of.

    Parameters
    ----------
    ship : RollModel, HullRollModel or shiproll.waves.ModelWithWaveMoment
        The roll model (per unit total inertia). A ``HullRollModel`` (or a model with its hull's wave
        moment) brings its ``F4`` and ``I_total``.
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
    g: float = G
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
        """The hull roll model (or model with its hull's wave moment), or None (effective wave slope)."""
        s = self.ship
        return s if hasattr(s, "excitation_moment") or isinstance(s, ModelWithWaveMoment) else None

    @property
    def total_inertia(self) -> float | None:
        """``I_total`` [kg m^2] (the hull's, else ``inertia``)."""
        return self.hull.total_inertia if self.hull is not None else self.inertia

    def wave_moment(self) -> WaveMoment:
        """How the waves become a roll moment: the hull's ``F4 / I_total``, else the effective wave slope."""
        if "moment" not in self._f4:
            if self.hull is None:
                m = TrueSlope(self.alpha0, self.model.omega_n, self.g)
            elif isinstance(self.ship, ModelWithWaveMoment):
                m = self.ship.hull_moment(self.heading)
            else:
                m = HullMoment.solve(self.hull, *self.sea.band, self.n_bem, self.heading)
            self._f4["moment"] = m
        return self._f4["moment"]

    def roll_transfer(self, omega) -> np.ndarray:
        """Complex roll moment per unit inertia per metre of wave amplitude [1/(s^2 m)], ``exp(i omega t)``.

        With a hull: ``conj(F4) / I_total`` (the BEM's ``exp(-i omega t)`` convention turned round);
        without: ``-i alpha0 omega_n^2 omega^2 / g`` (the slope ``k a sin(omega t + eps)`` of the wave
        ``a cos(omega t + eps)``).
        """
        return self.wave_moment().transfer(omega)

    def moment_density(self, omega) -> np.ndarray:
        """One-sided spectral density of the wave roll moment per unit inertia [1/s^4 s/rad]."""
        return self.wave_moment().density(omega, self.sea.density(omega))

    def wave_bins(self) -> tuple[np.ndarray, float]:
        """Bin edges [rad/s] of the default wave components and the effective components the roll holds."""
        if "wave_bins" not in self._f4:
            self._f4["wave_bins"] = converged_bins(*self.sea.band, self.moment_density, self.model.omega_n,
                                                   self.model.zeta)
        return self._f4["wave_bins"]

    def gust_bins(self) -> tuple[np.ndarray, float] | None:
        """Bin edges [rad/s] of the default gust components and their effective count (None: no default gusts)."""
        w = self.wind
        if w is None or not w.gusts or w.speed == 0.0 or w.n_components is not None:
            return None
        if "gust_bins" not in self._f4:
            self._f4["gust_bins"] = w.gust_bins(self.model)
        return self._f4["gust_bins"]

    def components_used(self, n_components=None) -> dict:
        """``{"wave": count, "wave_effective": N_eff or NaN, "gust": count, "gust_effective": ...}`` of a realisation."""
        out = {"wave": int(n_components) if n_components is not None else self.wave_bins()[0].size - 1,
               "wave_effective": math.nan if n_components is not None else self.wave_bins()[1],
               "gust": 0, "gust_effective": math.nan}
        w = self.wind
        if w is not None and w.gusts and w.speed > 0.0:
            gb = self.gust_bins()
            out["gust"] = int(w.n_components) if gb is None else gb[0].size - 1
            out["gust_effective"] = math.nan if gb is None else gb[1]
        return out

    def seeds(self, seed: int, realisations: int) -> list:
        """Per-realisation ``(wave seed, gust seed)`` integers from ``SeedSequence(seed)``."""
        return [tuple(int(x) for x in child.generate_state(2, np.uint32))
                for child in np.random.SeedSequence(int(seed)).spawn(int(realisations))]

    def excitation(self, *, seed: int, realisation: int, n_components: int | None = None, _seeds=None):
        """The roll moment per unit inertia of one realisation: a sum of harmonic terms (and a constant).

        ``n_components`` wave components in equal bins of the sea's band; None: the bins of
        :meth:`wave_bins`, placed where the roll responds and as many as make its statistics converge.
        """
        wave_seed, gust_seed = (_seeds or self.seeds(seed, realisation + 1))[realisation]
        if n_components is None:
            a, w, eps = self.sea.components(0, wave_seed, edges=self.wave_bins()[0])
        else:
            a, w, eps = self.sea.components(n_components, wave_seed)
        rows = self.wave_moment().harmonics(a, w, eps)  # xi = Re(H a exp(i (w t + eps))) = |H a| sin(... + arg + pi/2)
        terms = [HarmonicMoment(float(m), float(o), float(p)) for m, o, p in rows]
        if self.wind is not None:
            inertia = self.total_inertia
            if self.wind.steady_moment != 0.0:
                terms.append(ConstantMoment(self.wind.steady_moment / inertia))
            gb = self.gust_bins()
            gusts = self.wind.gust_components(gust_seed, model=self.model, edges=None if gb is None else gb[0])
            terms += [HarmonicMoment(m / inertia, o, p) for m, o, p in gusts]
        return SumExcitation(tuple(terms))
