"""Forced roll: a and M_f fitted between simulated roll under the (identified) waves and a noisy record, 2 sigma.

Calibration measured over 30 seeds (20 s records of the tank set-up): with the true waves the z-scores of a and
M_f have standard deviations 1.14 and 1.15; with waves identified from a noisy gauge and their uncertainty
propagated (excitation passed as the WaveFit), 0.92 and 1.01 (benchmarks/bench_identify.py). Without the
propagation their standard deviations are 15 and 20: the wave record's error dominates.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from shiproll import ShiprollWarning

import shiproll as sr
from shiproll.identify.synthetic import measured, wave_record

TRUTH = sr.RollModel.from_capsize_angle(4.2, math.radians(82), zeta=0.14, quadratic_damping=0.05, coulomb=0.84)
COMPONENTS = [sr.WaveComponent(0.16, 4.8), sr.WaveComponent(0.05, 5.2, math.radians(60))]
WAVES = sr.WaveExcitation(COMPONENTS)
T_END, DT = 20.0, 0.01
START = TRUTH.with_params(quadratic_damping=0.2, coulomb=0.5)


def roll_record(model=TRUTH, waves=WAVES, seed=0, barrier=None):
    t = np.arange(0.0, T_END, DT)
    res = sr.simulate(model, waves, barrier=barrier, y0=(0.0, 0.0), t_span=(0.0, T_END), t_eval=t)
    return t, measured(res.phi, 5e-5, 8.7e-5, seed=seed)


def within_two_sigma(fit, truth):
    return {k: (fit.params[k] - v) / fit.stderr[k] for k, v in truth.items()}


def test_damping_and_friction_recovered_within_two_sigma_under_known_waves():
    t, phi = roll_record()
    fit = sr.identify.forced(t, phi, WAVES, START)
    assert fit.success and fit.var_names == ["quadratic_damping", "coulomb", "initial_angle", "initial_velocity"]
    z = within_two_sigma(fit, {"quadratic_damping": 0.05, "coulomb": 0.84, "initial_angle": 0.0,
                               "initial_velocity": 0.0})
    assert all(abs(v) < 2.0 for v in z.values()), z
    assert fit.model.quadratic_damping == fit.params["quadratic_damping"] and fit.model.zeta == 0.14
    assert fit.model.restoring == TRUTH.restoring
    assert math.sqrt(fit.redchi) == pytest.approx(math.hypot(5e-5, 8.7e-5 / math.sqrt(12)), rel=0.05)


def test_waves_identified_from_a_gauge_with_their_uncertainty_propagated():
    t, eta = wave_record(COMPONENTS, t_end=T_END, dt=DT, noise=0.003, quantum=0.001, seed=0)
    waves = sr.identify.wave_components(t, eta, n=2)
    _, phi = roll_record(seed=0)
    with pytest.warns(ShiprollWarning, match="the residual is structured, not noise"):  # the gauge's fitted waves leave a trace in the roll
        fit = sr.identify.forced(t, phi, waves, START)
    z = within_two_sigma(fit, {"quadratic_damping": 0.05, "coulomb": 0.84})
    assert all(abs(v) < 2.0 for v in z.values()), z
    assert fit.stderr_waves["coulomb"] > fit.stderr_roll["coulomb"]  # the gauge's error dominates here
    assert fit.stderr["coulomb"] == pytest.approx(math.hypot(fit.stderr_roll["coulomb"], fit.stderr_waves["coulomb"]),
                                                  rel=1e-6)
    assert "uncertainty of the wave components" in fit.message
    assert isinstance(fit.excitation, sr.WaveExcitation)


def test_wave_slope_coefficient_and_fixed_initial_state():
    waves = sr.WaveExcitation(COMPONENTS, alpha0=0.8)
    t, phi = roll_record(waves=waves, seed=1)
    fit = sr.identify.forced(t, phi, WAVES, START, params=("alpha0", "quadratic_damping", "coulomb"), y0=(0.0, 0.0),
                             bounds={"alpha0": (0.1, 2.0)})
    z = within_two_sigma(fit, {"alpha0": 0.8, "quadratic_damping": 0.05, "coulomb": 0.84})
    assert all(abs(v) < 2.0 for v in z.values()), z
    assert fit.excitation.alpha0 == fit.params["alpha0"] and fit.y0 == (0.0, 0.0)
    assert "initial_angle" not in fit.params


def test_forced_roll_against_a_barrier():
    barrier = sr.Barrier(math.radians(-10), 0.73)
    t, phi = roll_record(seed=2, barrier=barrier)
    fit = sr.identify.forced(t, phi, WAVES, START.with_params(coulomb=0.84), params=("quadratic_damping",),
                             barrier=barrier, y0=(0.0, 0.0))
    assert fit.params["quadratic_damping"] == pytest.approx(0.05, abs=3 * fit.stderr["quadratic_damping"] + 1e-3)
    assert fit.barrier is barrier


def test_forced_bad_input():
    t, phi = roll_record()
    with pytest.raises(ValueError, match=r"params names 'damping', which cannot be fitted; choose from omega_n, zeta"):
        sr.identify.forced(t, phi, WAVES, START, params=("damping",))
    with pytest.raises(ValueError, match=r"bounds names 'zeta', which is not fitted here \(quadratic_damping, coulomb"):
        sr.identify.forced(t, phi, WAVES, START, bounds={"zeta": (0, 1)})
    with pytest.raises(ValueError, match=r"bounds for coulomb must be \(lower, upper\) with lower < upper, got \(1\.0, 0\.5\)"):
        sr.identify.forced(t, phi, WAVES, START, bounds={"coulomb": (1.0, 0.5)})
    with pytest.raises(ValueError, match=r"alpha0 can be fitted only with a WaveExcitation, got HarmonicMoment"):
        sr.identify.forced(t, phi, sr.HarmonicMoment(1.0, 4.8), START, params=("alpha0",))
    with pytest.raises(TypeError, match=r"excitation must be a shiproll excitation .*, got list"):
        sr.identify.forced(t, phi, [1, 2], START)
    with pytest.raises(TypeError, match=r"model must be a shiproll\.RollModel \(the starting model\), got dict"):
        sr.identify.forced(t, phi, WAVES, {"omega_n": 4.2})
    with pytest.raises(ValueError, match=r"the record passes the barrier at -0\.1 rad .*; check the barrier angle"):
        sr.identify.forced(t, phi, WAVES, START, barrier=sr.Barrier(-0.1, 0.7))
    with pytest.raises(ValueError, match=r"params is empty; name at least one parameter"):
        sr.identify.forced(t, phi, WAVES, START, params=())
    with pytest.raises(ValueError, match=r"y0 must be \(roll angle \[rad\], roll velocity \[rad/s\]\), got 3 values"):
        sr.identify.forced(t, phi, WAVES, START, y0=(0, 0, 0))


def test_quiet_lead_in_and_tail_are_left_out():
    """Waves reach the model at 8 s; after 26 s the record holds the model at rest again (waves stopped)."""
    t = np.arange(0.0, 32.0, DT)
    phi = np.zeros(t.size)
    on = (t >= 8.0) & (t < 26.0)
    phi[on] = sr.simulate(TRUTH, WAVES, y0=(0.0, 0.0), t_span=(8.0, t[on][-1]), t_eval=t[on]).phi
    phi = measured(phi, 5e-5, 8.7e-5, seed=4)
    fit = sr.identify.forced(t, phi, WAVES, START)
    (lead, tail) = fit.left_out
    assert "quiet lead-in" in lead.reason and lead.stop == pytest.approx(8.0, abs=0.3)
    assert "quiet tail" in tail.reason and tail.start == pytest.approx(26.0, abs=0.5)
    assert any("quiet lead-in" in n for n in fit.notes) and "[[Notes]]" in fit.report()
    assert fit.params["quadratic_damping"] == pytest.approx(0.05, abs=0.02)
    assert fit.params["coulomb"] == pytest.approx(0.84, rel=0.05)
    with pytest.warns(UserWarning, match="residual is structured"):
        whole = sr.identify.forced(t, phi, WAVES, START, window=None)  # driven from t = 0 by waves not yet there
    assert not whole.left_out
    with pytest.raises(ValueError, match="window='all' is not known; use 'auto', None or"):
        sr.identify.forced(t, phi, WAVES, START, window="all")
