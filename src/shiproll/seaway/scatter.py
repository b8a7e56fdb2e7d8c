"""A wave scatter diagram: sea states (Hs, Tz) with their probabilities of occurrence.

The long-term probability of an event within the exposure is ``sum_c p_c P_c`` over the cells ``c``
of the diagram (the short-term probabilities ``P_c`` from :func:`shiproll.seaway.exceedance`), the
long-term rate ``sum_c p_c lambda_c``. The bands given for the sums are the sums of the cells' bounds
(each cell's exact interval at the level asked for): conservative, not an exact joint interval.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._validation import finite_array

SUM_TOLERANCE = 1e-6


@dataclass(frozen=True, eq=False)
class ScatterDiagram:
    """Sea states on a grid of significant heights and zero-crossing periods, with probabilities.

    Parameters
    ----------
    hs : array_like, shape (m,)
        Significant wave heights of the rows [m], increasing, > 0.
    tz : array_like, shape (n,)
        Zero-crossing periods of the columns [s], increasing, > 0.
    probability : array_like, shape (m, n)
        Probability of each sea state [1], >= 0, summing to 1 (within 1e-6). Occurrence counts
        (per 1000, say) must be divided by their total first.
    spectrum : {"jonswap", "pm"}
        Spectrum of every sea state of the diagram; default "pm" (Pierson-Moskowitz), unlike
        :class:`~shiproll.seaway.SeaState`, whose default is "jonswap": give ``spectrum=`` to either to match them.
    gamma : float
        JONSWAP peak enhancement [1] (ignored for "pm").

    Examples
    --------
    >>> from shiproll.seaway import ScatterDiagram
    >>> d = ScatterDiagram(hs=[1.0, 3.0], tz=[6.0, 8.0], probability=[[0.5, 0.2], [0.1, 0.2]])
    >>> [(h, t) for h, t, p in d.cells()]
    [(1.0, 6.0), (1.0, 8.0), (3.0, 6.0), (3.0, 8.0)]
    """

    hs: np.ndarray
    tz: np.ndarray
    probability: np.ndarray
    spectrum: str = "pm"
    gamma: float = 3.3

    def __post_init__(self):
        hs = finite_array("hs", self.hs)
        tz = finite_array("tz", self.tz)
        for name, a, unit in (("hs", hs, "m"), ("tz", tz, "s")):
            if np.any(a <= 0) or np.any(np.diff(a) <= 0):
                raise ValueError(f"the scatter diagram's {name} must be positive and increasing [{unit}], got {a.tolist()}")
        p = finite_array("probability", self.probability, ndim=2)
        if p.shape != (hs.size, tz.size):
            raise ValueError(f"the scatter diagram's probability has shape {p.shape}, not (len(hs), len(tz)) = "
                             f"({hs.size}, {tz.size}); give one row per height and one column per period")
        if np.any(p < 0):
            i, j = np.argwhere(p < 0)[0]
            raise ValueError(f"the scatter diagram has a negative probability {p[i, j]} at hs={hs[i]} m, tz={tz[j]} s; "
                             "probabilities are >= 0")
        total = float(p.sum())
        if abs(total - 1.0) > SUM_TOLERANCE:
            raise ValueError(f"the scatter diagram's probabilities sum to {total:.6g}, not 1; divide them by their sum "
                             "(occurrence counts) or add the missing sea states")
        object.__setattr__(self, "hs", hs)
        object.__setattr__(self, "tz", tz)
        object.__setattr__(self, "probability", p)

    @property
    def shape(self) -> tuple[int, int]:
        return self.probability.shape

    def cells(self):
        """``(hs, tz, probability)`` of every cell, row by row (zero cells included)."""
        return [(float(h), float(t), float(self.probability[i, j]))
                for i, h in enumerate(self.hs) for j, t in enumerate(self.tz)]


def long_term(cell_stats, probability) -> dict:
    """``sum_c p_c x_c`` of each statistic over the cells with ``p_c > 0`` (NaN-free), as arrays.

    ``cell_stats`` maps a statistic name to an array over (hs, tz[, angle]).
    """
    p = np.asarray(probability, dtype=float)
    out = {}
    for name, x in cell_stats.items():
        x = np.asarray(x, dtype=float)
        w = p.reshape(p.shape + (1,) * (x.ndim - 2))
        out[name] = np.where(w > 0, w * np.where(np.isfinite(x), x, 0.0), 0.0).sum(axis=(0, 1))
    return out


def probability_in(rate, exposure) -> np.ndarray:
    """``1 - exp(-rate exposure)``."""
    return -np.expm1(-np.asarray(rate, dtype=float) * exposure)


__all__ = ["ScatterDiagram", "long_term", "probability_in"]
