"""Equivalent damping at one roll amplitude, from the part of a free decay that passes through it.

A damping law with two or three terms fits a long decay only roughly: fitted over 1-10 deg it is not the law
fitted over 4-10 deg, and its value at 5 deg moves with how far the record happens to decay (the two KVLCC2
repeats at 0 kn differ by 7 % at 5 deg for that reason alone). The equivalent linear damping at an amplitude
``A`` is a local quantity, the energy a cycle of amplitude ``A`` loses, so :func:`damping_at` measures it
locally: the free decay is found as :func:`~shiproll.identify.roll_decay` finds it, the half cycles whose
mean amplitude lies within a factor ``band`` of ``A`` are kept, and the simulated decay is fitted to that part
of the record alone. The default band, a factor sqrt(2) either side (one octave in all), holds about
``ln 2 / (pi zeta)`` half cycles (44 at zeta = 0.005) and is narrow enough for the two-term law to be a good
local fit; the answer's sensitivity to the band is worth a look (``band=2`` widens it).
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field

import numpy as np

from .._validation import finite_float

__all__ = ["damping_at", "LocalDamping"]

_SQRT2 = math.sqrt(2.0)


@dataclass(frozen=True)
class LocalDamping:
    """Result of :func:`damping_at`.

    Attributes
    ----------
    amplitude : float
        The roll amplitude asked for [rad].
    equivalent_damping_ratio : float
        Equivalent linear damping ratio at ``amplitude`` [-] of the model fitted to the band.
    stderr : float
        Its standard error [-], from the scatter of the half cycles' own damping ratios about a straight line in
        amplitude (the simulation fit's formal error, which takes the residual for white noise, is far smaller
        and is not used).
    band : float
        The factor either side of ``amplitude`` [-].
    start, stop : float
        The part of the record fitted [s] (from the first peak of the band to the last).
    amplitude_range : tuple of float
        Smallest and largest mean amplitude of the half cycles used [rad].
    half_cycles : int
        How many half cycles the band holds.
    fit : DecayFit
        The simulation fit over the band (its model, report and plot).
    notes : list of str
        What the band covers where the record does not reach it.

    Examples
    --------
    >>> import math, numpy as np, shiproll as sr
    >>> truth = sr.RollModel(2.5, zeta=0.01, quadratic_damping=0.1)
    >>> t = np.arange(0.0, 80.0, 0.01)
    >>> phi = sr.simulate(truth, y0=(0.2, 0.0), t_span=(0.0, 80.0), t_eval=t).phi
    >>> local = sr.identify.damping_at(t, phi, math.radians(5))
    >>> local.half_cycles, [round(math.degrees(a), 2) for a in local.amplitude_range]
    (16, [3.65, 6.98])
    >>> print(local.sentence())
    equivalent damping ratio at 5 deg: 0.013704 +/- 2.1e-07 from 16 half cycles of 3.65-6.98 deg (11.31-31.42 s, band x1.41)
    """

    amplitude: float
    equivalent_damping_ratio: float
    stderr: float
    band: float
    start: float
    stop: float
    amplitude_range: tuple
    half_cycles: int
    fit: object = field(repr=False)
    notes: list = field(default_factory=list, repr=False)

    def sentence(self) -> str:
        """One line: the value with its error and the part of the record it comes from."""
        lo, hi = (math.degrees(a) for a in self.amplitude_range)
        return (f"equivalent damping ratio at {math.degrees(self.amplitude):.3g} deg: "
                f"{self.equivalent_damping_ratio:.6f} +/- {self.stderr:.2g} from {self.half_cycles} half cycles "
                f"of {lo:.3g}-{hi:.3g} deg ({self.start:.2f}-{self.stop:.2f} s, band x{self.band:.3g})")


def damping_at(t, phi, amplitude, *, band=_SQRT2, parts=("linear", "quadratic"), release=None, t_end=None,
               rtol=1e-10, max_nfev=None) -> LocalDamping:
    """Equivalent linear damping ratio of a free-decay record at one roll amplitude.

    Parameters
    ----------
    t, phi : array_like, shape (n,)
        Times [s] (uniform) and roll angle [rad] of the record, whole: the release and the end of the free decay
        are found as in :func:`~shiproll.identify.roll_decay`.
    amplitude : float
        Roll amplitude [rad] at which the damping is wanted (``math.radians(5)`` for 5 deg).
    band : float
        Half cycles with a mean amplitude within ``amplitude / band`` to ``amplitude * band`` are fitted
        (> 1; default sqrt(2)).
    parts : sequence of str
        Damping terms of the local fit (see :func:`~shiproll.identify.roll_decay`).
    release, t_end, rtol, max_nfev
        As in :func:`~shiproll.identify.roll_decay`, for finding the free decay.

    Returns
    -------
    LocalDamping

    Raises
    ------
    ValueError
        Where the free decay holds fewer than 4 half cycles in the band (the record does not pass through the
        amplitude asked for).

    Examples
    --------
    >>> import math, numpy as np, shiproll as sr
    >>> truth = sr.RollModel(2.5, zeta=0.01, quadratic_damping=0.1)
    >>> t = np.arange(0.0, 80.0, 0.01)
    >>> phi = sr.simulate(truth, y0=(0.2, 0.0), t_span=(0.0, 80.0), t_eval=t).phi
    >>> local = sr.identify.damping_at(t, phi, math.radians(5))
    >>> round(local.equivalent_damping_ratio, 5)       # zeta + (4 / 3 pi) 0.1 (5 deg in rad)
    0.0137
    """
    from .decay import roll_decay

    a = finite_float("amplitude", amplitude)
    if a <= 0.0:
        raise ValueError(f"amplitude={a:g} must be a positive roll amplitude in rad")
    if a > 1.6:
        raise ValueError(f"amplitude={a:g} rad is {math.degrees(a):.0f} deg, beyond capsize: an amplitude in "
                         f"degrees? Pass math.radians({a:g})")
    b = finite_float("band", band)
    if b <= 1.0:
        raise ValueError(f"band={b:g} must be a factor above 1 (sqrt(2) keeps amplitudes from A/1.41 to 1.41 A)")
    with warnings.catch_warnings():  # the whole-record law is only used to locate the band
        warnings.simplefilter("ignore", UserWarning)
        whole = roll_decay(t, phi, parts=parts, release=release, t_end=t_end, refine=False, rtol=rtol)
    amp = whole.peaks.roll_amplitude.values
    tp = whole.peaks.peak_time.values
    keep = np.flatnonzero((amp >= a / b) & (amp <= a * b))
    lo_rec, hi_rec = float(amp.min()), float(amp.max())
    if keep.size < 4:
        raise ValueError(
            f"the free decay holds {keep.size} half cycle(s) with amplitudes between {math.degrees(a / b):.3g} and "
            f"{math.degrees(a * b):.3g} deg (it spans {math.degrees(lo_rec):.3g}-{math.degrees(hi_rec):.3g} deg); "
            "ask for an amplitude inside the record or a wider band")
    k0, k1 = int(keep[0]), int(keep[-1])
    start = float(tp[k0])
    stop = float(tp[k1 + 1]) if k1 + 1 < tp.size else float(whole.free_end)
    notes = []
    if hi_rec < a * b:
        notes.append(f"the record starts below the band's top ({math.degrees(hi_rec):.3g} deg < "
                     f"{math.degrees(a * b):.3g} deg)")
    if lo_rec > a / b:
        notes.append(f"the record stops above the band's bottom ({math.degrees(lo_rec):.3g} deg > "
                     f"{math.degrees(a / b):.3g} deg)")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)  # the residual test is kept on fit.residual_check
        local = roll_decay(t, phi, parts=parts, release=start, t_end=stop, rtol=rtol, max_nfev=max_nfev)
    zeta = float(local.equivalent_damping_ratio(a))
    se = _scatter_error(amp[keep], whole.peaks.equivalent_damping_ratio.values[keep], a)
    return LocalDamping(amplitude=a, equivalent_damping_ratio=zeta, stderr=se, band=b, start=start, stop=stop,
                        amplitude_range=(float(amp[keep].min()), float(amp[keep].max())), half_cycles=int(keep.size),
                        fit=local, notes=notes)


def _scatter_error(amp, zeq, a):
    """Standard error at ``a`` of a straight line fitted to the half cycles' ``zeta_eq`` against amplitude."""
    x = np.column_stack([np.ones(amp.size), amp - a])
    coef, *_ = np.linalg.lstsq(x, zeq, rcond=None)
    r = zeq - x @ coef
    s2 = float(r @ r) / max(amp.size - 2, 1)
    return float(math.sqrt(s2 * np.linalg.inv(x.T @ x)[0, 0]))
