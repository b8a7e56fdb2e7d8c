"""Time-step study of the package's own integrator on any simulated quantity.

:func:`integrator_order_study` runs :func:`shiproll.simulate` with ``fixed_step=dt``, ``dt * r`` and
``dt * r**2`` (fixed steps without error control; the Dormand-Prince scheme is of order 5) and passes the three
values of a quantity to :func:`shiproll.verification.time_step_study`, which applies the Stern et al. procedure.
On a smooth case the observed order ``p`` is the theoretical 5; impacts, sticking or a kink of the model lower it.
"""

from __future__ import annotations

import math

import numpy as np

from .._validation import finite_float, positive_float
from ..simulate import simulate
from ..verification import time_step_study
from .harmonic import fundamental, phase_shift

__all__ = ["QUANTITIES", "integrator_order_study"]

DP5_ORDER = 5.0
QUANTITIES = ("final_angle", "final_velocity", "roll_amplitude", "phase_shift", "impact_velocity")


def _forcing_omega(excitation, model) -> float:
    rows = excitation.harmonics(model) if excitation is not None else np.zeros((0, 3))
    rows = rows[rows[:, 1] > 0.0] if len(rows) else rows
    if not len(rows):
        raise ValueError("roll_amplitude and phase_shift need a harmonic excitation to fix the forcing frequency; "
                         "pass e.g. sr.HarmonicMoment(...) or quantity='final_angle'")
    return float(rows[np.argmax(np.abs(rows[:, 0])), 1])


def _quantity_fn(quantity, model, excitation, t_span, cycles):
    """``(t_eval or None, fn(result) -> float)`` for a named quantity or a callable."""
    if callable(quantity):
        return None, lambda res: float(quantity(res))
    if quantity not in QUANTITIES:
        raise ValueError(f"quantity must be one of {QUANTITIES} or a callable result -> float, got {quantity!r}")
    if quantity == "final_angle":
        return None, lambda res: float(res.phi[-1])
    if quantity == "final_velocity":
        return None, lambda res: float(res.dphi[-1])
    if quantity == "impact_velocity":
        def first_impact(res):
            if not len(res.impacts):
                raise ValueError("no impact happened, so quantity='impact_velocity' is undefined; pass a barrier "
                                 "the roll reaches")
            return float(res.impacts["velocity_before"][0])
        return None, first_impact
    omega = _forcing_omega(excitation, model)
    period = 2.0 * math.pi / omega
    if t_span[1] - t_span[0] < cycles * period:
        raise ValueError(f"t_span covers {(t_span[1] - t_span[0]) / period:.3g} forcing periods but quantity="
                         f"{quantity!r} analyses the last {cycles}; lengthen t_span")
    t_eval = np.linspace(t_span[1] - cycles * period, t_span[1], 64 * cycles + 1)
    if quantity == "roll_amplitude":
        return t_eval, lambda res: fundamental(res.t, res.phi, omega).amplitude
    return t_eval, lambda res: phase_shift(res.t, excitation(res.t, model), res.phi, omega)


def integrator_order_study(model, excitation=None, quantity="final_angle", dt=0.05, ratio=2.0, *,
                           t_span=(0.0, 20.0), y0=(0.1, 0.0), barrier=None, cycles=2,
                           theoretical_order=DP5_ORDER, **simulate_kwargs):
    """Stern time-step study of :func:`shiproll.simulate` with fixed steps ``dt``, ``dt * r``, ``dt * r**2``.

    Parameters
    ----------
    model : RollModel
    excitation : Excitation, optional
    quantity : str or callable, optional
        ``"final_angle"`` [rad] and ``"final_velocity"`` [rad/s] at the end of ``t_span``; ``"roll_amplitude"``
        [rad] and ``"phase_shift"`` [deg] of the fundamental over the last ``cycles`` forcing periods (these go
        through the dense output, whose own order is 4, and show it when the steps are coarse);
        ``"impact_velocity"`` [rad/s] of the first impact against ``barrier``; or ``fn(result) -> float``.
    dt : float
        Finest fixed step [s] > 0.
    ratio : float
        Refinement ratio ``r`` > 1 between the three steps (default 2).
    t_span, y0, barrier
        As in :func:`shiproll.simulate`; pick ``t_span[1] - t_span[0]`` a multiple of ``dt * r**2`` so that every
        run ends on a whole step.
    cycles : int
        Forcing periods analysed by ``"roll_amplitude"`` and ``"phase_shift"``.
    theoretical_order : float
        ``p_th`` for the correction factor (default 5, the Dormand-Prince order).
    **simulate_kwargs
        Passed on to :func:`shiproll.simulate` (e.g. ``capsize_angle=False``).

    Returns
    -------
    SternResult
        ``s1, s2, s3`` at ``dt``, ``dt r`` and ``dt r**2``, observed order ``p``, ``delta``, ``U`` (= ``U_T``).

    Examples
    --------
    >>> import shiproll as sr
    >>> res = integrator_order_study(sr.RollModel(1.0, zeta=0.05), sr.HarmonicMoment(0.1, 0.9), dt=0.05)
    >>> res.kind, round(res.p, 1)
    ('monotonic', 5.0)
    """
    dt = positive_float("dt", dt)
    ratio = finite_float("ratio", ratio)
    if ratio <= 1.0:
        raise ValueError(f"ratio must be greater than 1, got {ratio:g}; pass the refinement ratio coarse step / "
                         "fine step, e.g. 2")
    for key in ("fixed_step", "t_eval"):
        if key in simulate_kwargs:
            raise TypeError(f"integrator_order_study sets {key} itself; remove {key}= from the call")
    t_span = (finite_float("t_span[0]", t_span[0]), finite_float("t_span[1]", t_span[1]))
    if dt * ratio**2 > t_span[1] - t_span[0]:
        raise ValueError(f"the coarsest step dt * ratio**2 = {dt * ratio**2:g} s exceeds t_span of "
                         f"{t_span[1] - t_span[0]:g} s; pass a smaller dt or a longer t_span")
    t_eval, fn = _quantity_fn(quantity, model, excitation, t_span, int(cycles))

    def run(step):
        res = simulate(model, excitation, barrier=barrier, y0=y0, t_span=t_span, t_eval=t_eval, fixed_step=step,
                       **simulate_kwargs)
        if res.status != 0:
            raise ValueError(f"the run with fixed_step={step:g} s stopped early: {res.message}")
        return fn(res)

    return time_step_study(run, dt, ratio=ratio, theoretical_order=theoretical_order)
