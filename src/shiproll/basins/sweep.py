"""Changing one parameter of a system: scaled excitations and the parameters of a sweep."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._validation import finite_float
from ..barrier import Barrier
from ..excitation import Excitation

PARAMETERS = ("amplitude", "omega", "barrier", "restitution")


@dataclass(frozen=True)
class ScaledExcitation(Excitation):
    """An excitation with its amplitudes times ``amplitude`` and its frequencies times ``frequency``.

    Parameters
    ----------
    base : Excitation
        The excitation to scale.
    amplitude : float
        Factor on every amplitude (harmonic terms, tables and the coefficients of a restoring modulation) [1].
    frequency : float
        Factor on every frequency (a restoring modulation's too); a table's time axis is divided by it [1].

    Examples
    --------
    >>> import shiproll as sr
    >>> from shiproll.basins.sweep import ScaledExcitation
    >>> float(ScaledExcitation(sr.HarmonicMoment(0.5, 2.0), 2.0).harmonics()[0, 0])
    1.0
    """

    base: Excitation
    amplitude: float = 1.0
    frequency: float = 1.0

    def __post_init__(self):
        if not isinstance(self.base, Excitation):
            raise TypeError(f"ScaledExcitation needs a shiproll excitation, got {type(self.base).__name__}")
        object.__setattr__(self, "amplitude", finite_float("amplitude factor", self.amplitude))
        f = finite_float("frequency factor", self.frequency)
        if f <= 0:
            raise ValueError(f"the frequency factor must be positive, got {f}")
        object.__setattr__(self, "frequency", f)

    def harmonics(self, model=None):
        h = np.array(self.base.harmonics(model), dtype=float).reshape(-1, 3)
        h[:, 0] *= self.amplitude
        h[:, 1] *= self.frequency
        return h

    def tables(self, model=None):
        return [(np.asarray(t, float) / self.frequency, np.asarray(v, float) * self.amplitude)
                for t, v in self.base.tables(model)]

    def modulation(self, model=None):
        mod = self.base.modulation(model)
        if mod is None:
            return None
        w, pc, qs = mod
        return w * self.frequency, np.asarray(pc, float) * self.amplitude, np.asarray(qs, float) * self.amplitude


def with_parameter(model, excitation, barrier, name, value):
    """``(model, excitation, barrier)`` with one parameter set.

    ``amplitude``: factor on the excitation amplitudes [1]; ``omega``: frequency of the largest
    harmonic term [rad/s] (the others keep their ratios to it, amplitudes are held); ``barrier``: the
    barrier angle [rad]; ``restitution``: a constant coefficient of restitution [1].

    Parameters
    ----------
    model : RollModel
    excitation : Excitation or None
    barrier : Barrier or None
    name : {"amplitude", "omega", "barrier", "restitution"}
    value : float
        The parameter's value, in the units above.

    Returns
    -------
    tuple
        ``(model, excitation, barrier)``, the parts not named returned as given.

    Examples
    --------
    >>> import shiproll as sr
    >>> from shiproll.basins import with_parameter
    >>> model, xi, barrier = sr.RollModel(1.0, zeta=0.05), sr.HarmonicMoment(0.3, 0.9), sr.Barrier(-0.3, 0.73)
    >>> with_parameter(model, xi, barrier, "omega", 1.2)[1].harmonics()   # (amplitude, omega, phase) rows
    array([[0.3, 1.2, 0. ]])
    >>> with_parameter(model, xi, barrier, "amplitude", 2.0)[1].harmonics()
    array([[0.6, 0.9, 0. ]])
    >>> with_parameter(model, xi, barrier, "restitution", 0.5)[2]
    Barrier(angle=-0.3, restitution=ConstantRestitution(e=0.5))
    """
    from ..ensemble.systems import forcing_omega

    if name not in PARAMETERS:
        raise ValueError(f"parameter must be one of {PARAMETERS}, got {name!r}")
    value = finite_float(name, value)
    if name == "amplitude":
        return model, ScaledExcitation(excitation, value), barrier
    if name == "omega":
        if excitation is None:
            raise ValueError("parameter='omega' needs an excitation with a harmonic term; give one")
        if value <= 0:
            raise ValueError(f"omega must be positive, got {value} rad/s")
        return model, ScaledExcitation(excitation, 1.0, value / forcing_omega(model, excitation)), barrier
    if barrier is None:
        raise ValueError(f"parameter={name!r} needs a barrier; the scenario or call has none")
    if name == "barrier":
        return model, excitation, Barrier(value, barrier.restitution)
    return model, excitation, Barrier(barrier.angle, value)
