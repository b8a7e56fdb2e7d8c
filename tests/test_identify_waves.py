"""Wave components of a gauge record: within 1 % in frequency and amplitude and within 2 sigma; the excitation."""

from __future__ import annotations

import math

import numpy as np
import pytest

import shiproll as sr
from shiproll.identify.synthetic import wave_record

# the tank of the reference experiments: wave maker at 2.4 rad/s (waves at 4.8) plus a wave reflected at 5.2
TANK = [sr.WaveComponent(0.16, 4.8, 0.3), sr.WaveComponent(0.05, 5.2, math.radians(60))]


@pytest.fixture(scope="module")
def fit():
    t, eta = wave_record(TANK, t_end=60.0, mean=0.003, noise=0.005, quantum=0.001, seed=0)
    return sr.identify.wave_components(t, eta, n=2)


def test_components_within_one_percent_and_two_sigma(fit):
    assert fit.success
    for k, true in enumerate(TANK, 1):
        got = fit.components[k - 1]
        assert got.omega == pytest.approx(true.omega, rel=0.01) and got.amplitude == pytest.approx(true.amplitude,
                                                                                                    rel=0.01)
        for name, value in (("amplitude", true.amplitude), ("omega", true.omega), ("phase", true.phase)):
            assert abs(fit.params[f"{name}_{k}"] - value) < 2.0 * fit.stderr[f"{name}_{k}"], (name, k)
    assert abs(fit.params["mean"] - 0.003) < 2.0 * fit.stderr["mean"]
    assert math.sqrt(fit.redchi) == pytest.approx(math.hypot(0.005, 0.001 / math.sqrt(12)), rel=0.05)


def test_excitation_is_the_slope_model_of_the_components(fit):
    exc = fit.excitation(alpha0=0.8, omega_n=4.2)
    assert isinstance(exc, sr.WaveExcitation) and exc.alpha0 == 0.8 and exc.omega_n == 4.2
    t = np.linspace(0.0, 5.0, 11)
    expected = 0.8 * 4.2**2 / (2 * sr.constants.G) * sum(c.amplitude * c.omega**2 * np.cos(c.omega * t + c.phase)
                                                   for c in fit.components)
    np.testing.assert_allclose(exc(t), expected, rtol=1e-10, atol=1e-12)
    assert fit.units["omega_1"] == "rad/s" and fit.units["amplitude_2"] == "m" and fit.units["phase_1"] == "rad"


def test_phases_refer_to_the_records_clock_and_components_come_largest_first():
    comps = [sr.WaveComponent(0.02, 3.0, -2.0), sr.WaveComponent(0.1, 4.0, 2.5)]
    t, eta = wave_record(comps, t_end=40.0, noise=0.0, quantum=0.0)
    fit = sr.identify.wave_components(t + 1000.0, eta, n=2)  # a clock that does not start at zero
    big, small = fit.components
    assert big.amplitude == pytest.approx(0.1, rel=1e-9) and small.omega == pytest.approx(3.0, rel=1e-9)
    assert math.remainder(big.phase - (2.5 - 4.0 * 1000.0), 2 * math.pi) == pytest.approx(0.0, abs=1e-7)
    assert -math.pi <= small.phase <= math.pi


def test_close_components_are_separated_on_a_short_record():
    t, eta = wave_record(TANK, t_end=20.0, noise=0.003, seed=1)  # 4.8 and 5.2 rad/s: 1.3 spectral bins apart
    fit = sr.identify.wave_components(t, eta, n=2)
    for got, true in zip(fit.components, TANK):
        assert got.omega == pytest.approx(true.omega, rel=0.01) and got.amplitude == pytest.approx(true.amplitude,
                                                                                                    rel=0.01)


def test_wave_bad_input():
    t = np.arange(0.0, 10.0, 0.01)
    with pytest.raises(ValueError, match=r"n must be a positive integer \(the number of wave components\), got 0"):
        sr.identify.wave_components(t, np.cos(t), n=0)
    with pytest.raises(ValueError, match=r"eta is constant, so the record holds no waves"):
        sr.identify.wave_components(t, np.zeros(t.size))
    one = sr.identify.synthetic.measured(0.1 * np.cos(4.8 * t), noise=0.01, seed=0)
    with pytest.raises(ValueError, match=r"shows 1 separate peak\(s\) above its noise but n=2 components were asked "
                                         r"for; pass a smaller n or a longer record"):
        sr.identify.wave_components(t, one, n=2)
    with pytest.raises(ValueError, match=r"t and eta must have the same length, got 1000 and 10"):
        sr.identify.wave_components(t, np.zeros(10))
