"""A sea state: wave spectrum, significant height, peak or zero-crossing period.

The spectrum, its band and the drawing of components are those of :mod:`shiproll.waves` (JONSWAP, or
Pierson-Moskowitz as JONSWAP with ``gamma = 1``), which :class:`shiproll.IrregularSea` uses too, so a seed
gives the same wave components here and there.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import integrate

from .._validation import finite_float
from ..waves import BAND, SPECTRA, WaveComponents, band, check_spectrum, draw_components, draw_in_bins, jonswap

__all__ = ["SeaState", "BAND", "SPECTRA"]


def _tz_over_tp(gamma: float) -> float:
    """``Tz / Tp`` of the JONSWAP shape with peak enhancement ``gamma`` (full spectrum, m0 and m2)."""
    wp = 1.0
    s = lambda w: float(jonswap(np.array([w]), 4.0, 2.0 * math.pi / wp, gamma)[0])  # noqa: E731 (shape only)
    m0 = m2 = 0.0
    for lo, hi in ((0.1, 1.0), (1.0, 3.0), (3.0, math.inf)):  # the spectrum vanishes like exp(-1.25 w^-4) below
        m0 += integrate.quad(s, lo, hi, limit=400, epsabs=0.0, epsrel=1e-11)[0]
        m2 += integrate.quad(lambda w: w**2 * s(w), lo, hi, limit=400, epsabs=0.0, epsrel=1e-11)[0]
    return math.sqrt(m0 / m2) * wp  # Tz = 2 pi sqrt(m0/m2), Tp = 2 pi / wp


@dataclass(frozen=True)
class SeaState:
    """A long-crested sea state.

    Parameters
    ----------
    hs : float
        Significant wave height ``4 sqrt(m0)`` [m], > 0.
    tp : float, optional
        Peak period [s]. Give exactly one of ``tp`` and ``tz``.
    tz : float, optional
        Mean zero-crossing period ``2 pi sqrt(m0 / m2)`` of the full spectrum [s]; converted to ``tp``
        by the spectrum's shape (Pierson-Moskowitz: ``Tp = 1.408 Tz``).
    spectrum : {"jonswap", "pm"}
        Spectrum shape; default "jonswap" (a :class:`~shiproll.seaway.ScatterDiagram` defaults to "pm").
    gamma : float
        JONSWAP peak enhancement [1], >= 1 (ignored for "pm").

    Examples
    --------
    >>> from shiproll.seaway import SeaState
    >>> round(SeaState(hs=4.0, tz=10.0, spectrum="pm").tp, 2)
    14.08
    """

    hs: float
    tp: float | None = None
    tz: float | None = None
    spectrum: str = "jonswap"
    gamma: float = 3.3

    def __post_init__(self):
        hs = finite_float("hs", self.hs)
        if hs <= 0.0:
            raise ValueError(f"the significant wave height hs={hs} m is not positive; a wave spectrum cannot have a "
                             "negative or zero height, pass hs > 0 in metres")
        object.__setattr__(self, "hs", hs)
        gamma = check_spectrum(self.spectrum, self.gamma)
        object.__setattr__(self, "gamma", gamma)
        if (self.tp is None) == (self.tz is None):
            raise ValueError(f"give exactly one of tp (peak period) and tz (zero-crossing period) in s, got "
                             f"tp={self.tp!r} and tz={self.tz!r}")
        name = "tp" if self.tp is not None else "tz"
        value = finite_float(name, self.tp if self.tp is not None else self.tz)
        if value <= 0.0:
            raise ValueError(f"the wave period {name}={value} s is not positive; pass a period in seconds")
        if self.tp is None:
            object.__setattr__(self, "tz", value)
            object.__setattr__(self, "tp", value / _tz_over_tp(gamma))
        else:
            object.__setattr__(self, "tp", value)
            object.__setattr__(self, "tz", value * _tz_over_tp(gamma))

    @property
    def omega_p(self) -> float:
        """Peak frequency [rad/s]."""
        return 2.0 * math.pi / self.tp

    @property
    def band(self) -> tuple[float, float]:
        """Frequencies the realisations cover [rad/s] (:data:`shiproll.waves.BAND` times the peak frequency)."""
        return band(self.tp)

    def density(self, omega) -> np.ndarray:
        """One-sided wave spectral density ``S(omega)`` [m^2 s/rad]."""
        return jonswap(np.asarray(omega, dtype=float), self.hs, self.tp, self.gamma)

    def components(self, n: int, seed: int, edges=None) -> WaveComponents:
        """``(amplitude [m], omega [rad/s], phase [rad])`` of ``n`` wave components for one seed.

        Drawn by :func:`shiproll.waves.draw_components` (frequencies jittered in equal bins of :attr:`band`,
        ``a = sqrt(2 S dw)``, uniform phases; the same as :class:`shiproll.IrregularSea`'s); the wave
        elevation is ``sum a cos(omega t + phase)``. With ``edges`` [rad/s], one component in each of those
        bins instead (:func:`shiproll.waves.draw_in_bins`).
        """
        if edges is not None:
            return draw_in_bins(self.density, edges, int(seed))
        return draw_components(self.hs, self.tp, int(n), int(seed), self.spectrum, self.gamma)
