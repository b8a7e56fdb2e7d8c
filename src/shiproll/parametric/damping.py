"""The roll damping ratio against the ship's speed, as the parametric-roll tools take it."""

from __future__ import annotations

from .._validation import nonnegative_float

__all__ = ["damping_law"]


def damping_law(zeta):
    """``(zeta(speed), description)``: the damping ratio [1] as a function of the ship speed [m/s].

    ``zeta`` is a number (the same at every speed), a hull roll model (its ``damping_at``, Ikeda's method at
    each speed, :meth:`shiproll.hull.rollmodel.HullRollModel.damping_at`) or a function of the speed.

    Examples
    --------
    >>> f, how = damping_law(0.01)
    >>> f(5.0), how
    (0.01, 'the same at every speed')
    >>> f, how = damping_law(lambda u: 0.01 + 0.001 * u)
    >>> round(f(5.0), 6), how
    (0.015, 'given as a function of the speed')
    """
    if hasattr(zeta, "damping_at"):
        return (lambda u: float(zeta.damping_at(float(u)).zeta)), "the hull's, Ikeda's method at each speed"
    if callable(zeta):
        def law(u):
            return nonnegative_float("zeta at a speed", zeta(float(u)))
        return law, "given as a function of the speed"
    z = nonnegative_float("zeta", zeta)
    return (lambda u: z), "the same at every speed"
