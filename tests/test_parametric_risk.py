"""Parametric-roll risk over heading and speed, and its polar plot."""

import math

import numpy as np
import pytest

from shiproll.hull import Hull
from shiproll.parametric import gm_modulation, gz_in_waves, operating_points, risk_over_headings


@pytest.fixture(scope="module")
def ship():
    table = {"x": [0, 15, 30, 45, 60], "beam": [10, 10, 9, 6, 2], "draught": [4, 4, 4, 3.5, 2],
             "area": [34, 36, 30, 15, 3]}
    return Hull.from_sections(table, depth=6.0, n_girth=10)


def test_head_seas_are_the_operating_points_of_the_head_sea_wave(ship):
    lam, H, w0 = 60.0, 2.0, 0.6
    speeds = np.array([0.0, 3.0, 6.0])
    risk = risk_over_headings(ship, w0, wave_length=lam, wave_height=H, speed=speeds,
                              heading=[math.pi, 2 * math.pi / 3, math.pi / 2], kg=3.0, zeta=0.01)
    wave = gz_in_waves(ship, wave_length=lam, wave_height=H, crest_positions=np.arange(16) * lam / 16,
                       heel_angles=[0.0], kg=3.0)
    pts = operating_points(wave, w0, speed=speeds, heading=[math.pi], zeta=0.01)
    np.testing.assert_allclose(risk.frequency_ratio.values[:, 0], pts.frequency_ratio.values[:, 0], rtol=1e-12)
    np.testing.assert_allclose(risk.floquet_exponent.values[:, 0], pts.floquet_exponent.values[:, 0], rtol=1e-12)
    # 120 deg: the ship sees twice the wave length along it, so the GM swing of a 120 m wave
    long = gz_in_waves(ship, wave_length=2 * lam, wave_height=H, crest_positions=np.arange(16) * 2 * lam / 16,
                       heel_angles=[0.0], kg=3.0)
    _, h, _ = gm_modulation(long.gm_wave.values, long.crest_position.values, 2 * lam)
    assert float(risk.modulation[0, 1]) == pytest.approx(h, rel=1e-12)
    assert float(risk.modulation[0, 1]) != pytest.approx(float(risk.modulation[0, 0]), rel=1e-3)
    # encounter frequency of the real wave: omega + omega^2 U / (2 g) at 120 deg
    omega = math.sqrt(2 * math.pi * 9.81 / lam)
    np.testing.assert_allclose(risk.encounter_omega.values[:, 1], omega + omega**2 * speeds * 0.5 / 9.81, rtol=1e-12)
    # beam seas: no longitudinal wave, no point on the chart
    assert np.isnan(risk.stable.values[:, 2]).all()
    for name in risk.variables:
        assert risk[name].attrs.get("units") is not None, name


def test_the_polar_plot_draws_growth_and_stable_points(ship):
    import matplotlib

    matplotlib.use("Agg")
    from shiproll.plotting import parametric as pplots

    risk = risk_over_headings(ship, 0.6, wave_length=60.0, wave_height=2.0, speed=[0.0, 4.0],
                              heading=np.radians([180.0, 150.0]), kg=3.0, zeta=0.0)
    fig = pplots.risk_polar(risk)
    assert fig.axes[0].name == "polar" and fig.axes[0].get_title()
    matplotlib.pyplot.close(fig)


def test_bad_risk_input_says_what_to_fix(ship):
    with pytest.raises(ValueError, match="speed must be zero or positive"):
        risk_over_headings(ship, 0.6, wave_length=60.0, wave_height=2.0, speed=[-1.0], heading=[math.pi], kg=3.0)


def test_the_risk_map_takes_the_hulls_damping_at_each_speed(tmp_path):
    """With the hull's roll model as zeta, each speed's points use Ikeda's damping at that speed."""
    from shiproll.hull import roll_model

    box = Hull.box(length=20.0, beam=4.0, depth=3.0, draught=1.5, n=(8, 4, 3))
    r = roll_model(box, kg=1.5, kxx=1.4, cache_dir=tmp_path, progress=False)
    speeds = [0.0, 2.0]
    risk = risk_over_headings(box, r.model.omega_n, wave_length=20.0, wave_height=0.8, speed=speeds,
                              heading=[math.pi], kg=1.5, draught=1.5, zeta=r)
    want = [r.damping_at(u).zeta for u in speeds]
    assert risk.damping_ratio_at_speed.values.tolist() == want and want[1] > want[0]
    assert risk.attrs["damping"] == "the hull's, Ikeda's method at each speed"
    fixed = risk_over_headings(box, r.model.omega_n, wave_length=20.0, wave_height=0.8, speed=speeds,
                               heading=[math.pi], kg=1.5, draught=1.5, zeta=want[1])
    assert float(risk.floquet_exponent[1, 0]) == float(fixed.floquet_exponent[1, 0])
    assert float(risk.floquet_exponent[0, 0]) > float(fixed.floquet_exponent[0, 0])  # less damped at rest
