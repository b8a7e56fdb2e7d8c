"""The Dormand-Prince 8(5,3) scheme of the engine: accuracy, its dense output, events, and the automatic choice.

Oracles: the damped linear oscillator in closed form, the ballistic flight under a constant moment, the
Dormand-Prince 5(4) run at a tighter tolerance, and the evaluation counts of the two schemes.
"""

import math
from pathlib import Path

import numpy as np
import pytest

import shiproll as sr
from shiproll.engine.integrate import make_options
from shiproll.scenario import Scenario


def _oscillator(t, wn, zeta, phi0):
    wd = wn * math.sqrt(1 - zeta**2)
    return phi0 * np.exp(-zeta * wn * t) * (np.cos(wd * t) + zeta * wn / wd * np.sin(wd * t))


@pytest.mark.parametrize("rtol", [1e-8, 1e-11])
def test_dop853_follows_the_damped_oscillator_between_its_steps(rtol):
    wn, zeta, phi0 = 1.3, 0.05, 0.2
    t = np.linspace(0.0, 40.0, 997)  # output times fall inside the steps: the 7th-order dense output
    res = sr.simulate(sr.RollModel(wn, zeta=zeta), y0=(phi0, 0.0), t_span=(0.0, 40.0), t_eval=t, rtol=rtol,
                      atol=rtol * 1e-2, scheme="dop853")
    ref = sr.simulate(sr.RollModel(wn, zeta=zeta), y0=(phi0, 0.0), t_span=(0.0, 40.0), t_eval=t, rtol=rtol,
                      atol=rtol * 1e-2, scheme="dopri5")
    exact = _oscillator(t, wn, zeta, phi0)
    assert np.abs(res.phi - exact).max() < 200 * rtol * phi0
    assert res.nfev < ref.nfev  # fewer evaluations than Dormand-Prince 5(4) at these tolerances


def test_dop853_locates_the_impacts_of_a_ballistic_flight():
    """Under a constant moment ``-a`` a ship dropped from rest at ``phi0`` hits the barrier at
    ``sqrt(2 (phi0 - phi_b) / a)`` with ``v = -sqrt(2 a (phi0 - phi_b))``; with ``e`` it bounces back to
    ``e^2`` of the height."""
    a, phi0, phib, e = 4.0, 0.3, -0.1, 0.8
    model = sr.RollModel(1e-6)
    t = np.linspace(0.0, 1.5, 16)
    res = sr.simulate(model, sr.ConstantMoment(-a), barrier=sr.Barrier(phib, e), y0=(phi0, 0.0), t_span=(0.0, 1.5),
                      t_eval=t, rtol=1e-10, atol=1e-12, scheme="dop853")
    t1 = math.sqrt(2 * (phi0 - phib) / a)
    v1 = math.sqrt(2 * a * (phi0 - phib))
    assert res.impacts["time"][0] == pytest.approx(t1, rel=1e-10)
    assert -res.impacts["velocity_before"][0] == pytest.approx(v1, rel=1e-9)
    assert res.impacts["time"][1] == pytest.approx(t1 + 2 * e * v1 / a, rel=1e-9)
    # the output between the impacts is the parabola (7th-order dense output, exact for it to round-off)
    k = (t > t1) & (t < res.impacts["time"][1])
    np.testing.assert_allclose(res.phi[k], phib + e * v1 * (t[k] - t1) - 0.5 * a * (t[k] - t1) ** 2, atol=1e-10)


def test_auto_chooses_dop853_at_tight_tolerances_where_it_saves_evaluations():
    model, exc, bar, _ = Scenario.load(Path(__file__).parents[1] / "benchmarks" / "bench_case.toml").build()
    T = 2 * math.pi / 4.8
    t = np.arange(0.0, 60 * T, 0.005)
    kw = dict(barrier=bar, y0=(0.0, 0.0), t_span=(0.0, 60 * T), t_eval=t, atol=1e-10)
    auto = sr.simulate(model, exc, rtol=1e-8, **kw)
    dp5 = sr.simulate(model, exc, rtol=1e-8, scheme="dopri5", **kw)
    tight = sr.simulate(model, exc, rtol=1e-11, scheme="dopri5", **{**kw, "atol": 1e-13})
    assert make_options(rtol=1e-8).scheme == 1 and make_options(rtol=1e-6).scheme == 0
    assert make_options(rtol=1e-8, dense_all=True).scheme == 0 and make_options(rtol=1e-8, fixed_step=0.01).scheme == 0
    assert auto.nfev < 0.8 * dp5.nfev
    assert len(auto.impacts) == len(dp5.impacts) == len(tight.impacts) > 10
    np.testing.assert_allclose(auto.impacts["time"], tight.impacts["time"], atol=1e-6)
    assert np.abs(auto.phi - tight.phi).max() < 1e-5
    assert np.abs(auto.phi - tight.phi).max() < 3 * np.abs(dp5.phi - tight.phi).max() + 1e-9


def test_scheme_message():
    with pytest.raises(ValueError, match="scheme must be one of"):
        sr.simulate(sr.RollModel(1.0), y0=(0.1, 0.0), t_span=(0.0, 1.0), scheme="rk4")
