"""Steady and gusty wind heeling moment from a lateral area, its lever and a wind speed.

Steady part ``M_w = 0.5 rho_air C_m A Z U^2`` [N m]; gusts ``u(t)`` from the **Davenport (1961)**
spectrum of the longitudinal wind speed,

    omega S_u(omega) = 4 kappa U^2 x^2 / (1 + x^2)^(4/3),   x = L omega / (2 pi U),  L = 1200 m,

(``kappa`` the surface drag coefficient referred to the mean speed at 10 m), and the moment linearised
about the mean, ``M(t) = M_w + rho_air C_m A Z U u(t)``, aerodynamic admittance 1.

What was not found: the text of the wind model of the dead-ship checks of MSC.1/Circ.1627 and of its
explanatory notes (their gust band, ``kappa`` and coefficient defaults) was not in the sources at hand;
``kappa = 0.003`` and the band below are this package's choices, not the guidelines' values.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .._validation import finite_float, nonnegative_float, positive_float
from ..waves import converged_bins, draw_in_bins

RHO_AIR = 1.222  # kg/m^3
DAVENPORT_LENGTH = 1200.0  # m
GUST_BAND = (0.005, 2.0)  # rad/s


def davenport(omega, speed, kappa=0.003, length=DAVENPORT_LENGTH) -> np.ndarray:
    """Davenport spectrum of the wind-speed fluctuation ``S_u(omega)`` [(m/s)^2 s/rad], one-sided.

    Examples
    --------
    >>> import numpy as np
    >>> from shiproll.seaway.wind import davenport
    >>> w = np.geomspace(1e-4, 1e3, 20001)
    >>> round(float(np.trapezoid(davenport(w, 20.0), w) / (0.003 * 20.0**2)), 1)   # variance ~ 6 kappa U^2
    6.0
    """
    w = np.asarray(omega, dtype=float)
    x = length * w / (2.0 * math.pi * speed)
    return 4.0 * kappa * speed**2 * x**2 / (1.0 + x**2) ** (4.0 / 3.0) / w


@dataclass(frozen=True)
class Wind:
    """Beam wind on the lateral windage area.

    Parameters
    ----------
    speed : float
        Mean wind speed ``U`` [m/s], >= 0.
    area : float
        Lateral windage area ``A`` above the waterline [m^2].
    lever : float
        Heeling lever ``Z`` [m]: from the centre of ``area`` to the centre of the lateral underwater area
        (or half the draught), as the stability codes define it.
    drag_coefficient : float
        Heeling-moment coefficient ``C_m`` [1] (1.0 by default: give your ship's).
    gusts : bool
        Add the Davenport gusts (False: steady wind only).
    kappa : float
        Surface drag coefficient of the Davenport spectrum [1].
    n_components : int, optional
        Gust components: that many log-spaced bins over ``GUST_BAND``, jittered frequencies, random phases.
        None (default): chosen for the roll model they excite (:func:`shiproll.waves.converged_bins`): bins
        holding equal shares of half the band (in ``log omega``) and half the linear roll response, as many
        as make the roll hold ``shiproll.waves.EFFECTIVE_COMPONENTS`` effective components, so its
        statistics are those of a Gaussian process.
    rho_air : float
        Air density [kg/m^3].

    Examples
    --------
    >>> from shiproll.seaway import Wind
    >>> round(Wind(speed=26.0, area=1000.0, lever=10.0).steady_moment / 1e6, 3)   # MN m
    4.13
    """

    speed: float
    area: float | None = None
    lever: float | None = None
    drag_coefficient: float = 1.0
    gusts: bool = True
    kappa: float = 0.003
    n_components: int | None = None
    rho_air: float = RHO_AIR

    def __post_init__(self):
        object.__setattr__(self, "speed", nonnegative_float("wind speed", self.speed))
        if self.area is None:
            raise ValueError("a wind heeling moment needs the lateral windage area: pass area= in m^2 (and lever= "
                             "in m), or leave the wind out")
        if self.lever is None:
            raise ValueError("a wind heeling moment needs its lever: pass lever= in m (area centre to the centre of "
                             "the underwater lateral area), or leave the wind out")
        object.__setattr__(self, "area", positive_float("wind area", self.area))
        object.__setattr__(self, "lever", positive_float("wind lever", self.lever))
        object.__setattr__(self, "drag_coefficient", positive_float("drag_coefficient", self.drag_coefficient))
        object.__setattr__(self, "kappa", positive_float("kappa", self.kappa))
        object.__setattr__(self, "rho_air", positive_float("rho_air", self.rho_air))
        if self.n_components is not None and int(self.n_components) < 1:
            raise ValueError(f"n_components must be at least 1, got {self.n_components}")

    @property
    def _gain(self) -> float:
        return self.rho_air * self.drag_coefficient * self.area * self.lever  # N m per (m/s)^2

    @property
    def steady_moment(self) -> float:
        """Mean heeling moment ``0.5 rho C_m A Z U^2`` [N m], positive to starboard."""
        return 0.5 * self._gain * self.speed**2

    def gust_moment_density(self, omega) -> np.ndarray:
        """Spectral density of the gust moment ``(rho C_m A Z U)^2 S_u`` [(N m)^2 s/rad]."""
        return (self._gain * self.speed) ** 2 * davenport(omega, self.speed, self.kappa)

    def gust_bins(self, model) -> tuple[np.ndarray, float]:
        """Bin edges [rad/s] of the default gust components for ``model`` (a RollModel), and the effective
        number of components its linear roll response holds (:func:`shiproll.waves.converged_bins`)."""
        return converged_bins(*GUST_BAND, self.gust_moment_density, model.omega_n, model.zeta, log=True)

    def gust_components(self, seed, model=None, edges=None) -> np.ndarray:
        """Rows ``(moment amplitude [N m], omega [rad/s], phase [rad])`` of the gust moment for one seed.

        With ``n_components`` given, that many log-spaced bins; otherwise the bins of :meth:`gust_bins` for
        ``model`` (or the ``edges`` [rad/s] given).
        """
        if not self.gusts or self.speed == 0.0:
            return np.zeros((0, 3))
        if self.n_components is None:
            if edges is None:
                if model is None:
                    raise ValueError("the default gust components are chosen for the roll model they excite: pass "
                                     "model= (a RollModel), or give the wind n_components=")
                edges = self.gust_bins(model)[0]
            return np.column_stack(draw_in_bins(self.gust_moment_density, edges, seed))
        rng = np.random.default_rng(seed)
        n = int(self.n_components)
        edges = np.geomspace(*GUST_BAND, n + 1)
        w = edges[:-1] + np.diff(edges) * rng.uniform(0.0, 1.0, n)
        amp = np.sqrt(2.0 * self.gust_moment_density(w) * np.diff(edges))
        return np.column_stack([amp, w, rng.uniform(0.0, 2.0 * math.pi, n)])
