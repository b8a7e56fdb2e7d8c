"""Impacts in a measured angle record, built analytically: one-sided fits recover e, a centred filter does not."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.signal import savgol_filter

from shiproll.analysis import detect_impacts, impact_map, impacts_per_period

BARRIER, E, FS, QUANTUM = -0.1, 0.7, 100.0, 8.7e-5


def bouncing_record(e=E, n=40, g_up=1.5, barrier=BARRIER, fs=FS, noise=5e-5, quantum=QUANTUM, seed=1):
    """Analytic roll against a barrier below the data, sampled, noisy and quantised like a tank encoder.

    Flight k leaves the barrier with ``e * u_k`` (``u_k`` its arrival speed), climbs under a constant
    deceleration ``g_up`` and falls back under ``g_down``, chosen so that it arrives with a new random speed
    ``u_{k+1}``; angle and velocity are continuous at the apex, and e is the same at every impact.
    Returns t, phi, the impact times and the arrival speeds.
    """
    rng = np.random.default_rng(seed)
    u = rng.uniform(0.4, 0.8, n + 1)
    t_imp = np.empty(n + 1)
    t_imp[0] = 0.3 + rng.uniform(0.0, 1.0 / fs)
    pieces = []
    for k in range(n):
        w = e * u[k]
        g_down = g_up * (u[k + 1] / w) ** 2
        rise, fall = w / g_up, u[k + 1] / g_down
        t_imp[k + 1] = t_imp[k] + rise + fall
        pieces.append((t_imp[k], w, rise, g_down))
    t = np.arange(0.0, t_imp[-1] + 0.3, 1.0 / fs)
    s = t_imp[0] - t  # before the first impact: arriving with u_0
    phi = barrier + u[0] * s - 0.5 * g_up * s**2
    for t0, w, rise, g_down in pieces:
        s = t - t0
        top = w * rise - 0.5 * g_up * rise**2
        flight = np.where(s < rise, w * s - 0.5 * g_up * s**2, top - 0.5 * g_down * (s - rise) ** 2)
        phi = np.where(s >= 0, barrier + flight, phi)
    s = t - t_imp[-1]
    phi = np.where(s >= 0, barrier + e * u[-1] * s - 0.5 * g_up * s**2, phi)
    phi = phi + rng.normal(0.0, noise, t.size)
    return t, np.round(phi / quantum) * quantum, t_imp, u


def centred_restitution(t, phi, samples, half_width):
    """What a centred smoothing filter gives: Savitzky-Golay velocity, its extremes either side of each impact."""
    v = savgol_filter(phi, 2 * half_width + 1, 2, deriv=1, delta=t[1] - t[0])
    before = np.array([v[i - 8:i + 1].min() for i in samples])
    after = np.array([v[i:i + 9].max() for i in samples])
    return np.abs(after / before)


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_one_sided_fits_recover_e_and_a_centred_filter_is_biased(seed):
    t, phi, t_imp, u = bouncing_record(seed=seed)
    table = detect_impacts(t, phi, BARRIER, window=8, tolerance=0.01)
    assert table.sizes["impact"] == t_imp.size and table.attrs["n_rejected"] == 0
    bias = table.restitution.values.mean() / E - 1
    assert abs(bias) < 0.02  # measured: |bias| <= 0.3 %
    np.testing.assert_allclose(table.impact_time.values, t_imp, atol=2e-3)
    np.testing.assert_allclose(table.velocity_before.values, -u, rtol=0.05)
    np.testing.assert_allclose(table.impact_angle.values, BARRIER, atol=1e-3)
    samples = table.impact_sample.values
    for half_width in (2, 8):  # the lightest centred filter, and one using as many samples as the fits
        centred_bias = centred_restitution(t, phi, samples, half_width).mean() / E - 1
        assert abs(centred_bias) > 0.04  # measured: +5 % to +6 % (half width 2), +28 % to +40 % (8)
        assert abs(centred_bias) > 5 * max(abs(bias), 0.002)


def test_barrier_above_the_data_by_sign_convention():
    t, phi, t_imp, _ = bouncing_record(seed=4)
    below = detect_impacts(t, phi, BARRIER)
    above = detect_impacts(t, -phi, -BARRIER)  # starboard barrier, motion keeps phi <= 0.1
    assert above.attrs["side"] == "above" and below.attrs["side"] == "below"
    np.testing.assert_allclose(above.restitution.values, below.restitution.values, rtol=1e-12)
    np.testing.assert_allclose(above.velocity_before.values, -below.velocity_before.values, rtol=1e-12)
    assert (above.velocity_before > 0).all() and (above.velocity_after < 0).all()


def test_side_override_and_units():
    t, phi, _, _ = bouncing_record(n=5, seed=5)
    table = detect_impacts(t, phi - BARRIER, 0.0, side="below")  # barrier at zero needs the side
    assert table.sizes["impact"] == 6
    for name, unit in [("impact_time", "s"), ("impact_angle", "rad"), ("velocity_before", "rad/s"),
                       ("velocity_after", "rad/s"), ("restitution", "1")]:
        assert table[name].attrs["units"] == unit and table[name].attrs["long_name"]
    with pytest.raises(ValueError, match="barrier_angle=0 does not tell which side.*pass side='below' or 'above'"):
        detect_impacts(t, phi - BARRIER, 0.0)


def test_barrier_on_the_wrong_side_of_the_data():
    t = np.arange(0.0, 20.0, 0.01)
    phi = 0.3 * np.sin(2.0 * t)  # swings well below a barrier said to lie below it at -0.1 rad
    with pytest.raises(ValueError, match=r"passes the barrier at -0\.1 rad by 0\.2 rad .* does not lie below the data; "
                                         r"check barrier_angle and its sign, or pass side='above'"):
        detect_impacts(t, phi, -0.1)


def test_no_impact_gives_an_empty_table():
    t = np.arange(0.0, 10.0, 0.01)
    table = detect_impacts(t, 0.05 * np.sin(t), -0.2)
    assert table.sizes["impact"] == 0 and table.restitution.attrs["units"] == "1"


def test_sticking_is_not_an_impact():
    t = np.arange(0.0, 4.0, 0.01)
    phi = np.where(t < 1.0, BARRIER + 0.3 * (1.0 - t) ** 2, BARRIER)  # arrives with zero velocity, stays
    assert detect_impacts(t, phi, BARRIER).sizes["impact"] == 0


def test_bad_arguments():
    t = np.arange(0.0, 1.0, 0.01)
    with pytest.raises(ValueError, match="window must be an integer >= 4"):
        detect_impacts(t, np.zeros(t.size), -0.1, window=3)
    with pytest.raises(ValueError, match="tolerance must be positive"):
        detect_impacts(t, np.zeros(t.size), -0.1, tolerance=0.0)
    with pytest.raises(ValueError, match="side must be 'below', 'above' or None"):
        detect_impacts(t, np.zeros(t.size), -0.1, side="port")
    with pytest.warns(UserWarning, match="looks like degrees"):
        detect_impacts(t, np.full(t.size, -5.0), -10.0)


def test_impacts_per_period():
    period = 2.0
    once = 0.3 + period * np.arange(10)
    assert float(impacts_per_period(once, period).impacts_per_period) == 1.0
    twice = np.sort(np.r_[once, once + 0.7])
    counted = impacts_per_period(twice, period)
    assert float(counted.impacts_per_period) == 2.0 and set(counted.impact_count.values) == {2}
    every_other = 0.3 + 2 * period * np.arange(5)
    ds = impacts_per_period(every_other, period, t_start=0.0, t_end=20.0)
    assert float(ds.impacts_per_period) == 0.5 and ds.impact_count.attrs["units"] == "1"
    with pytest.raises(ValueError, match="impact_times is empty; pass t_start and t_end"):
        impacts_per_period([], period)


def test_impact_map_phase():
    ds = impact_map([0.25, 2.25, 4.75], [-0.3, -0.2, -0.1], period=2.0, t0=0.25)
    np.testing.assert_allclose(ds.impact_phase.values, [0.0, 0.0, np.pi / 2])
    assert ds.impact_phase.attrs["units"] == "rad"
