"""Agreement with scipy.integrate.solve_ivp (DOP853, rtol 1e-12) as an independent reference."""

import math

import numpy as np
import pytest

import shiproll as sr
from _reference import evaluate, solve_with_barrier


@pytest.mark.parametrize("damping", [dict(zeta=0.05), dict(zeta=0.02, quadratic_damping=0.1, cubic_damping=0.05)])
def test_smooth_nonlinear_forced_roll_agrees_with_dop853(damping):
    model = sr.RollModel.from_capsize_angle(1.2, 1.1, **damping)
    exc = sr.HarmonicMoment(0.15, 1.0) + sr.HarmonicMoment(0.05, 2.3, 0.4)
    t = np.linspace(0, 60, 601)
    res = sr.simulate(model, exc, y0=(0.1, 0.0), t_span=(0, 60), t_eval=t, rtol=1e-11, atol=1e-13)
    pieces, _ = solve_with_barrier(model, exc, None, (0.1, 0.0), (0, 60))
    ref = evaluate(pieces, t)
    assert np.max(np.abs(res.phi - ref[0])) < 1e-8
    assert np.max(np.abs(res.dphi - ref[1])) < 1e-8


@pytest.mark.parametrize("e", [0.5, 0.73, 0.95])
def test_impacting_roll_agrees_with_dop853_event_restart_loop(e):
    model = sr.RollModel.from_capsize_angle(4.2, math.radians(82), zeta=0.14)
    exc = sr.WaveExcitation([sr.WaveComponent(0.1, 4.8), sr.WaveComponent(0.03, 5.2, 1.0)])
    barrier = sr.Barrier(math.radians(-10), e)
    t_end = 20 * 2 * math.pi / 4.8
    res = sr.simulate(model, exc, barrier=barrier, y0=(0.0, 0.0), t_span=(0, t_end), rtol=1e-11, atol=1e-13)
    pieces, impacts = solve_with_barrier(model, exc, barrier, (0.0, 0.0), (0, t_end))
    assert len(res.impacts) == len(impacts) > 10
    np.testing.assert_allclose(res.impacts["time"], impacts[:, 0], rtol=0, atol=1e-9)
    np.testing.assert_allclose(res.impacts["velocity_before"], impacts[:, 1], rtol=0, atol=1e-8)
    t = np.linspace(0, t_end, 400)
    res2 = sr.simulate(model, exc, barrier=barrier, y0=(0.0, 0.0), t_span=(0, t_end), t_eval=t,
                       rtol=1e-11, atol=1e-13)
    ref = evaluate(pieces, t)
    assert np.max(np.abs(res2.phi - ref[0])) < 1e-8
