"""The engine against closed forms, scored relative to the tolerance asked for."""

import math

import numpy as np
import pytest
from scipy.optimize import fsolve

import shiproll as sr

RTOL, ATOL = 1e-10, 1e-12


def score(err, ref, rtol=RTOL, atol=ATOL):
    """Error in units of the requested tolerance (like scipy's test_ivp.compute_error)."""
    return np.max(np.abs(err) / (atol + rtol * np.abs(ref)))


def damped_free(t, x0, v0, wn, zeta):
    wd = wn * math.sqrt(1 - zeta**2)
    a = zeta * wn
    c1 = x0
    c2 = (v0 + a * x0) / wd
    x = np.exp(-a * t) * (c1 * np.cos(wd * t) + c2 * np.sin(wd * t))
    v = np.exp(-a * t) * ((-a * c1 + wd * c2) * np.cos(wd * t) + (-a * c2 - wd * c1) * np.sin(wd * t))
    return x, v


def forced_linear(t, x0, v0, wn, zeta, m, w, eps=0.0):
    """Full solution of x'' + 2 zeta wn x' + wn^2 x = m sin(w t + eps)."""
    den = (wn**2 - w**2) ** 2 + (2 * zeta * wn * w) ** 2
    amp = m / math.sqrt(den)
    lag = math.atan2(2 * zeta * wn * w, wn**2 - w**2)
    xp = amp * np.sin(w * t + eps - lag)
    vp = amp * w * np.cos(w * t + eps - lag)
    xh, vh = damped_free(t, x0 - amp * math.sin(eps - lag), v0 - amp * w * math.cos(eps - lag), wn, zeta)
    return xp + xh, vp + vh


def test_linear_free_decay_matches_closed_form():
    model = sr.RollModel(1.3, zeta=0.07)
    t = np.linspace(0, 40, 801)
    res = sr.simulate(model, y0=(0.2, -0.1), t_span=(0, 40), t_eval=t, rtol=RTOL, atol=ATOL)
    x, v = damped_free(t, 0.2, -0.1, 1.3, 0.07)
    assert res.status == 0
    # dense output is 4th order: allow a few tolerance units over 40 s
    assert score(res.phi - x, x) < 50
    assert score(res.dphi - v, v) < 50


def test_forced_linear_steady_state_matches_closed_form():
    wn, zeta, m, w = 1.0, 0.1, 0.2, 1.2
    model = sr.RollModel(wn, zeta=zeta)
    t = np.linspace(0, 120, 1201)
    res = sr.simulate(model, sr.HarmonicMoment(m, w, 0.3), y0=(0.0, 0.0), t_span=(0, 120), t_eval=t,
                      rtol=RTOL, atol=ATOL)
    x, v = forced_linear(t, 0.0, 0.0, wn, zeta, m, w, 0.3)
    assert score(res.phi - x, x) < 50
    # steady-state amplitude from the last cycles against |H|
    late = t > 80
    amp = 0.5 * (res.phi[late].max() - res.phi[late].min())
    expected = m / math.sqrt((wn**2 - w**2) ** 2 + (2 * zeta * wn * w) ** 2)
    assert amp == pytest.approx(expected, rel=1e-4)


def test_coulomb_decay_loses_4Mf_over_wn2_per_cycle_and_stops_in_the_band():
    wn, mf, a0 = 2.0, 0.23, 0.5
    model = sr.RollModel(wn, coulomb=mf)
    res = sr.simulate(model, y0=(a0, 0.0), t_span=(0, 30), rtol=RTOL, atol=ATOL)
    assert res.status == 0
    band = mf / wn**2
    # half-cycle extremes: every velocity zero is an event point (v == 0 exactly)
    turning = res.phi[(res.dphi == 0.0)]
    turning = turning[np.concatenate([[True], np.abs(np.diff(turning)) > 1e-9])]
    amps = np.abs(turning)
    n = len(amps)
    expected = a0 - 2 * band * np.arange(n)
    np.testing.assert_allclose(amps[:-1], expected[:-1], atol=1e-9)
    # full cycle: 4 M_f / wn^2
    np.testing.assert_allclose(amps[:-2] - amps[2:], 4 * mf / wn**2, atol=1e-9)
    # it stops inside the stick band, in finite time, after n_half half periods
    assert len(res.sticks) == 1 and res.sticks["kind"][0] == "friction"
    assert abs(res.sticks["angle"][0]) <= band
    n_half = math.ceil((a0 - band) / (2 * band))
    assert res.sticks["start"][0] == pytest.approx(n_half * math.pi / wn, rel=1e-9)
    assert res.sticks["end"][0] == 30.0


def test_chattering_under_constant_moment_accumulates_then_sticks_in_bounded_work():
    e, push, phib = 0.7, 10.0, -0.2
    model = sr.RollModel(1e-4)  # restoring negligible: constant free acceleration
    res = sr.simulate(model, sr.ConstantMoment(-push), barrier=sr.Barrier(phib, e),
                      y0=(0.0, 0.0), t_span=(0, 5), rtol=RTOL, atol=ATOL)
    assert res.status == 0
    first = res.impacts[0]
    v0 = -first["velocity_before"]
    assert v0 == pytest.approx(math.sqrt(2 * push * abs(phib)), rel=1e-8)
    accel = push + model.restoring_moment(phib)
    t_acc = first["time"] + 2 * e * v0 / ((1 - e) * accel)
    assert len(res.sticks) == 1 and res.sticks["kind"][0] == "barrier"
    assert res.sticks["start"][0] == pytest.approx(t_acc, rel=1e-8)
    assert res.sticks["end"][0] == 5.0
    # impact velocities shrink geometrically
    ratios = res.impacts["velocity_after"] / -res.impacts["velocity_before"]
    np.testing.assert_allclose(ratios, e, rtol=1e-12)
    v = -res.impacts["velocity_before"]
    np.testing.assert_allclose(v[1:] / v[:-1], e, rtol=1e-6)
    # bounded work: far fewer steps than a creeping integrator would take
    assert res.counters[3] < 2000
    after = res.t > res.sticks["start"][0]
    np.testing.assert_array_equal(res.phi[after], phib)


def test_release_from_the_barrier_when_the_free_acceleration_turns():
    """Resting on the barrier ends when xi - G(phi_b) changes sign."""
    model = sr.RollModel(1e-3)
    exc = sr.HarmonicMoment(-5.0, 0.5)  # pushes to port for t < 2 pi, then to starboard
    res = sr.simulate(model, exc, barrier=sr.Barrier(-0.1, 0.5), y0=(0.0, 0.0), t_span=(0, 9.0),
                      rtol=RTOL, atol=ATOL)
    stick = res.sticks[res.sticks["kind"] == "barrier"][0]
    # release when -5 sin(0.5 t) - G(phi_b) turns positive: sin(0.5 t) = -G(phi_b)/5 = 2e-8, just before pi
    t_rel = (math.pi - math.asin(1e-7 / 5.0)) / 0.5
    assert stick["end"] == pytest.approx(t_rel, abs=1e-9)


def _period_one_orbit(wn, zeta, m, w, phib, e, guess):
    """Period-1 one-impact orbit of a forced linear oscillator with a stop, from the closed-form flight.

    Unknowns: forcing phase eps at the impact (t = 0) and the impact velocity v < 0.
    """
    T = 2 * math.pi / w

    def flight(eps, v):
        x, xd = forced_linear(np.array([T]), phib, -e * v, wn, zeta, m, w, eps)
        return x[0], xd[0]

    def conditions(u):
        eps, v = u
        x, xd = flight(eps, v)
        return [x - phib, xd - v]

    eps, v = fsolve(conditions, guess, xtol=1e-12)
    assert np.allclose(conditions([eps, v]), 0, atol=1e-13)
    return eps, v, T


def test_period_one_impact_orbit_of_forced_linear_oscillator():
    # a stable orbit of this system impacts near forcing phase 4.86 rad at about -0.35 rad/s
    wn, zeta, m, w, phib, e = 1.0, 0.05, 0.2, 1.2, -0.1, 0.8
    eps, v, T = _period_one_orbit(wn, zeta, m, w, phib, e, guess=[4.8, -0.3])
    assert v < 0
    model = sr.RollModel(wn, zeta=zeta)
    res = sr.simulate(model, sr.HarmonicMoment(m, w, eps), barrier=sr.Barrier(phib, e),
                      y0=(phib, -e * v), t_span=(0, 10 * T + 0.5 * T), rtol=RTOL, atol=ATOL)
    times = res.impacts["time"]
    assert len(times) == 10
    np.testing.assert_allclose(times, T * np.arange(1, 11), atol=1e-8)
    np.testing.assert_allclose(res.impacts["velocity_before"], v, rtol=1e-7)
    # the flight between impacts is the closed form
    inside = (res.t > 0) & (res.t < T)
    x, _ = forced_linear(res.t[inside], phib, -e * v, wn, zeta, m, w, eps)
    assert score(res.phi[inside] - x, x) < 20


def test_capsize_is_terminal_with_its_time():
    model = sr.RollModel.from_capsize_angle(1.0, 1.0)
    res = sr.simulate(model, sr.ConstantMoment(0.8), y0=(0.0, 0.0), t_span=(0, 100), rtol=RTOL, atol=ATOL)
    assert res.capsized and res.status == 1
    assert res.phi[-1] == pytest.approx(1.0, abs=1e-12)
    assert 0 < res.capsize_time < 100 and res.t[-1] == res.capsize_time
    assert "capsized" in res.message


def test_work_budget_stops_a_run_and_says_so():
    model = sr.RollModel(1.0, zeta=0.01)
    res = sr.simulate(model, sr.HarmonicMoment(0.1, 1.0), y0=(0.0, 0.0), t_span=(0, 1e4), max_steps=50)
    assert res.status == -2 and not res.success
    assert "max_steps=50" in res.message and res.t_end < 1e4


def test_fixed_step_scheme_shows_its_fifth_order():
    """A time-step study of the package's own integrator on a smooth case."""
    model = sr.RollModel(1.0, zeta=0.1)
    exc = sr.HarmonicMoment(0.2, 1.2)
    t_end = 10.0
    errs = []
    for dt in (0.2, 0.1, 0.05):
        res = sr.simulate(model, exc, y0=(0.1, 0.0), t_span=(0, t_end), fixed_step=dt)
        exact, _ = forced_linear(res.t, 0.1, 0.0, 1.0, 0.1, 0.2, 1.2)
        errs.append(np.max(np.abs(res.phi - exact)))
        assert res.n_accepted == round(t_end / dt)
    orders = np.log2(np.array(errs[:-1]) / np.array(errs[1:]))
    assert np.all((orders > 4.5) & (orders < 5.6)), orders
