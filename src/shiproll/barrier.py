"""The one-sided rigid barrier and coefficient-of-restitution laws.

For developers
--------------
A restitution law is one small class deriving from :class:`RestitutionLaw` that provides
``packed()`` -> ``(kind, p0, p1, speeds, values)`` for the compiled engine: kind 0 constant ``e = p0``;
kind 1 ``e = exp(p0 |v| + p1 v^2)``; kind 2 table ``(speeds [rad/s], values [1])``. Evaluation and
random scatter (:class:`RandomRestitution`) then work unchanged, in Python and in the engine alike.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ._validation import finite_array, finite_float, warn_if_degrees

_NO_TABLE = (np.zeros(1), np.ones(1))


def _unit_interval(name, e):
    e = finite_float(name, e)
    if not 0.0 <= e <= 1.0:
        raise ValueError(f"{name}={e} must lie in [0, 1]: 0 is a plastic impact, 1 an elastic one")
    return e


class RestitutionLaw:
    """Base class of coefficient-of-restitution laws ``e(|v|)``.

    Calling a law gives its mean ``e`` [1] at impact speeds [rad/s]; a new law derives from it and provides
    ``packed()`` (see the module's notes).

    Examples
    --------
    >>> import shiproll as sr
    >>> law = sr.ExponentialRestitution(-0.209)
    >>> isinstance(law, sr.RestitutionLaw)
    True
    >>> round(float(law(1.0)), 4)   # exp(-0.209 * 1.0)
    0.8114
    """

    velocity_dependent = True
    scatter = 0.0
    seed = 0

    def packed(self):  # pragma: no cover - abstract
        raise NotImplementedError

    def __call__(self, speed):
        """Mean coefficient of restitution at impact speeds ``|v-|`` [rad/s]."""
        from .engine.evaluate import restitution_array

        return restitution_array(np.abs(np.asarray(speed, dtype=float)), self, random=False)


@dataclass(frozen=True)
class ConstantRestitution(RestitutionLaw):
    """Constant coefficient of restitution ``e`` in [0, 1] (0.73 is the average measured in the reference tank experiments).

    Parameters
    ----------
    e : float
        Coefficient of restitution [1]: 0 a plastic impact, 1 an elastic one.

    Examples
    --------
    >>> import shiproll as sr
    >>> law = sr.ConstantRestitution(0.73)
    >>> law([0.1, 1.0])   # the same at every impact speed [rad/s]
    array([0.73, 0.73])
    >>> sr.Barrier(-0.35, 0.73).restitution == law   # a float given to a barrier becomes this law
    True
    """

    e: float
    velocity_dependent = False

    def __post_init__(self):
        object.__setattr__(self, "e", _unit_interval("restitution e", self.e))

    def packed(self):
        return 0.0, self.e, 0.0, *_NO_TABLE


@dataclass(frozen=True)
class ExponentialRestitution(RestitutionLaw):
    """``e(v) = exp(z1 |v| + z2 v^2)``, ``z1, z2 <= 0``: ``e = 1`` at rest, ``e -> 0`` as ``v`` grows.

    Parameters
    ----------
    z1 : float
        [s/rad], e.g. -0.209.
    z2 : float
        [s^2/rad^2], e.g. -0.0296.

    Examples
    --------
    >>> import shiproll as sr
    >>> law = sr.ExponentialRestitution(-0.209, -0.0296)
    >>> round(float(law(1.0)), 4)
    0.7877
    """

    z1: float
    z2: float = 0.0

    def __post_init__(self):
        for name in ("z1", "z2"):
            val = finite_float(name, getattr(self, name))
            if val > 0:
                raise ValueError(f"{name}={val} must be <= 0 so that e stays in [0, 1]")
            object.__setattr__(self, name, val)

    def packed(self):
        return 1.0, self.z1, self.z2, *_NO_TABLE


@dataclass(frozen=True, eq=False)
class TabulatedRestitution(RestitutionLaw):
    """``e`` tabulated against impact speed, linearly interpolated, ends held.

    Parameters
    ----------
    speed : array_like
        Increasing impact speeds ``|v-|`` [rad/s].
    restitution : array_like
        ``e`` at those speeds, in [0, 1].

    Examples
    --------
    >>> import shiproll as sr
    >>> law = sr.TabulatedRestitution([0.0, 0.5, 1.0], [0.9, 0.8, 0.6])
    >>> law([0.25, 2.0])   # interpolated, the last value held beyond the table
    array([0.85, 0.6 ])
    """

    speed: np.ndarray
    restitution: np.ndarray

    def __post_init__(self):
        v = finite_array("speed", self.speed, min_size=1)
        e = finite_array("restitution", self.restitution, min_size=1)
        if v.shape != e.shape:
            raise ValueError(f"speed and restitution need the same length, got {v.size} and {e.size}")
        if np.any(np.diff(v) <= 0) or v[0] < 0:
            raise ValueError("speed must be >= 0 and increase strictly; sort the table")
        if np.any((e < 0) | (e > 1)):
            raise ValueError("restitution values must lie in [0, 1]")
        object.__setattr__(self, "speed", v)
        object.__setattr__(self, "restitution", e)

    def packed(self):
        return 2.0, 0.0, 0.0, self.speed, self.restitution


@dataclass(frozen=True)
class RandomRestitution(RestitutionLaw):
    """A law with random scatter: impact ``k`` draws ``e = law(|v|) + scatter * N_k``, kept in [0, 1].

    The draw for impact ``k`` depends only on ``(seed, k)``, so a trajectory gives the same impacts
    however and wherever it is run.

    Parameters
    ----------
    law : float or RestitutionLaw
        The mean law (a float is a constant ``e``).
    scatter : float
        Standard deviation of ``e`` [1].
    seed : int
        Seed of the draws, in [0, 2**53).

    Examples
    --------
    >>> import numpy as np, shiproll as sr
    >>> law = sr.RandomRestitution(0.73, scatter=0.05, seed=3)
    >>> np.round(law.sample([0.5, 0.5, 0.5]), 4)   # impacts 0, 1, 2
    array([0.7237, 0.6164, 0.7388])
    >>> np.array_equal(law.sample([0.5], start=1), law.sample([0.5, 0.5])[1:])   # impact 1 draws the same e
    True
    >>> law([0.5])   # the mean law
    array([0.73])
    """

    law: object
    scatter: float
    seed: int = 0

    def __post_init__(self):
        law = self.law
        if not isinstance(law, RestitutionLaw):
            law = ConstantRestitution(law)
        if isinstance(law, RandomRestitution):
            raise TypeError("the mean law of RandomRestitution must be deterministic")
        object.__setattr__(self, "law", law)
        s = finite_float("scatter", self.scatter)
        if s < 0:
            raise ValueError(f"scatter={s} must be >= 0")
        object.__setattr__(self, "scatter", s)
        if not isinstance(self.seed, (int, np.integer)) or not 0 <= int(self.seed) < 2**53:
            raise ValueError(f"seed must be an integer in [0, 2**53), got {self.seed!r}")

    def packed(self):
        return self.law.packed()

    def sample(self, speed, start=0):
        """The ``e`` drawn for impacts ``start, start+1, ...`` at speeds ``speed`` [rad/s]."""
        from .engine.evaluate import restitution_array

        return restitution_array(np.abs(np.asarray(speed, dtype=float)), self, random=True, start=start)


@dataclass(frozen=True)
class Barrier:
    """A rigid one-sided barrier at the signed angle ``angle`` [rad]; the motion stays on ``phi >= angle``.

    Parameters
    ----------
    angle : float
        Barrier angle [rad], e.g. ``math.radians(-20)`` for an ice floe on the port side.
    restitution : float or RestitutionLaw
        Impact law ``phi'+ = -e(|phi'-|) phi'-``; a float is a constant ``e`` in [0, 1].

    Examples
    --------
    >>> import math, shiproll as sr
    >>> sr.Barrier(math.radians(-20), 0.73).restitution.e
    0.73
    """

    angle: float
    restitution: object = 0.73

    def __post_init__(self):
        a = finite_float("barrier angle", self.angle)
        warn_if_degrees("barrier angle", a, limit=math.pi)
        object.__setattr__(self, "angle", a)
        law = self.restitution
        if not isinstance(law, RestitutionLaw):
            law = ConstantRestitution(law)
        object.__setattr__(self, "restitution", law)
