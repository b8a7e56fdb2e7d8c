"""Harmonic balance: exact on a linear oscillator, equal to the simulated steady state on the nonlinear tank model."""

import math

import numpy as np
import pytest

import shiproll as sr
from shiproll.resonance import balance_moment, harmonic_balance, one_term_moment
from shiproll.resonance.balance import _friction_projection

TANK = sr.RollModel.from_capsize_angle(4.2, math.radians(82), zeta=0.14, quadratic_damping=0.05, coulomb=0.84)


def test_linear_oscillator_is_balanced_exactly_in_amplitude_and_phase():
    m = sr.RollModel(2.0, zeta=0.1)
    s = harmonic_balance(m, 0.3, 1.7, harmonics=4)
    z = complex(4.0 - 1.7**2, 0.4 * 1.7)
    assert s.converged and s.residual < 1e-12
    assert s.fundamental_amplitude == pytest.approx(0.3 / abs(z), rel=1e-12)
    assert np.max(np.abs(s.cos[2:])) < 1e-14 and np.max(np.abs(s.sin[2:])) < 1e-14
    # phi = Im(x exp(i w t)) with x = m0 / z: the roll lags the moment by arg z
    assert s.cos[1] == pytest.approx((0.3 / z).imag, abs=1e-13) and s.sin[1] == pytest.approx((0.3 / z).real, abs=1e-13)


def test_one_term_balance_in_closed_form_is_the_first_harmonic_balance():
    A = math.radians(40)
    s = balance_moment(TANK, 4.8, A, harmonics=1)
    assert s.moment == pytest.approx(one_term_moment(TANK, 4.8, A), rel=1e-7)
    assert s.half_range == pytest.approx(A, rel=1e-9)


def test_friction_projection_is_the_square_wave_of_the_velocity():
    cos = np.array([0.0, 0.3, 0.05, 0.0])
    sin = np.array([0.0, 0.1, 0.0, 0.02])
    a, b = _friction_projection(cos, sin, 2.0, 256)
    t = (np.arange(2**16) + 0.5) * math.pi / 2**15
    kw = np.arange(4) * 2.0
    v = np.cos(np.outer(t, kw)) @ (kw * sin) - np.sin(np.outer(t, kw)) @ (kw * cos)
    sg = np.sign(v)
    assert a[0] == pytest.approx(sg.mean(), abs=1e-4)
    for k in (1, 2, 3):
        assert a[k] == pytest.approx(2 * np.mean(sg * np.cos(k * 2.0 * t)), abs=1e-4)
        assert b[k] == pytest.approx(2 * np.mean(sg * np.sin(k * 2.0 * t)), abs=1e-4)


def test_multi_harmonic_balance_meets_the_simulated_steady_roll_of_the_tank_model():
    s = harmonic_balance(TANK, 10.0, 4.8, harmonics=15)
    assert s.converged and not s.sticks
    res = sr.simulate(TANK, sr.HarmonicMoment(10.0, 4.8), y0=(0.0, 0.0), t_span=(0.0, 60.0), rtol=1e-10, atol=1e-12)
    late = res.t > 45.0
    lo, hi = s.extremes()
    assert res.phi[late].max() == pytest.approx(hi, abs=2e-4)
    assert res.phi[late].min() == pytest.approx(lo, abs=2e-4)
    # the one-term balance is a rougher estimate of the same motion
    assert abs(one_term_moment(TANK, 4.8, s.half_range) - 10.0) > 0.05


def test_a_constant_moment_shifts_the_mean_and_the_balance_keeps_it():
    s = harmonic_balance(TANK, 6.0, 4.8, constant=0.5, harmonics=9)
    lo, hi = s.extremes()
    assert s.converged and s.cos[0] > 0.0 and hi > -lo


def test_sticking_is_flagged_where_the_friction_holds_the_ship():
    m = sr.RollModel(1.0, zeta=0.05, coulomb=0.5)
    assert harmonic_balance(m, 0.6, 0.3, harmonics=5).sticks
    assert not harmonic_balance(m, 20.0, 1.2, harmonics=5).sticks


def test_errors_are_one_sentence():
    with pytest.raises(TypeError, match="model must be a shiproll.RollModel"):
        harmonic_balance("tank", 1.0, 1.0)
    with pytest.raises(ValueError, match="lies beyond the angle of vanishing stability"):
        balance_moment(TANK, 4.8, math.radians(85), harmonics=3, steps=4)
    with pytest.raises(ValueError, match="no balanced steady roll of half range 40 deg was found up to a moment of 2"):
        balance_moment(TANK, 4.8, math.radians(40), harmonics=3, steps=4, bracket=(0.0, 2.0))
    with pytest.raises(TypeError, match="guess must be a BalanceSolution"):
        harmonic_balance(TANK, 1.0, 4.8, guess=(0.1, 0.2))
