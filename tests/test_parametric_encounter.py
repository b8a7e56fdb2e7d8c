"""Encounter frequency, the GM swing and the ship's operating points on the Mathieu chart."""

import math

import numpy as np
import pytest

from shiproll.constants import KNOT
import xarray as xr

import shiproll as sr
from shiproll.parametric import encounter_frequency, gm_modulation, operating_points, wave_frequency


def test_encounter_frequency_in_head_following_and_beam_seas():
    omega, U, g = 0.6, 7.0, 9.81
    k = omega**2 / g
    assert float(encounter_frequency(omega, U, math.pi, g)) == pytest.approx(omega + k * U, rel=1e-12)
    assert float(encounter_frequency(omega, U, 0.0, g)) == pytest.approx(omega - k * U, rel=1e-12)
    assert float(encounter_frequency(omega, U, math.pi / 2, g)) == pytest.approx(omega, rel=1e-12)
    # a ship faster than the waves' phase speed g / omega overtakes them: negative in following seas
    assert float(encounter_frequency(omega, 1.5 * g / omega, 0.0, g)) < 0
    assert wave_frequency(2 * math.pi * g) == pytest.approx(1.0, rel=1e-12)  # k = 1 / m


def test_gm_modulation_is_the_half_swing_over_the_mean():
    mean, h, m = gm_modulation([2.0, 1.2, 0.8, 1.2])
    assert mean == pytest.approx(1.4) and h == pytest.approx(0.6 / 1.4) and m == 1
    # over one wave length: the largest harmonic, here once per wave plus a smaller second harmonic
    xc = np.arange(16) * 100.0 / 16
    gm = 1.5 * (1 + 0.2 * np.cos(2 * np.pi * xc / 100.0 + 0.3) + 0.05 * np.cos(4 * np.pi * xc / 100.0))
    mean, h, m = gm_modulation(gm, xc, 100.0)
    assert mean == pytest.approx(1.5, rel=1e-12) and h == pytest.approx(0.2, rel=1e-12) and m == 1
    mean, h, m = gm_modulation(1.5 + 0.3 * np.cos(4 * np.pi * xc / 100.0), xc, 100.0)
    assert h == pytest.approx(0.2, rel=1e-12) and m == 2
    with pytest.raises(ValueError, match="mean GM in the wave is -0.1 m, not positive"):
        gm_modulation([-0.4, 0.2])


def _wave(gm_values, gm_calm, wave_length):
    gm_values = np.asarray(gm_values, float)
    return xr.Dataset({"gm_wave": ("crest_position", gm_values), "gm": ((), gm_calm),
                       "wave_length": ((), wave_length)},
                      coords={"crest_position": np.arange(gm_values.size) * wave_length / gm_values.size})


def test_head_seas_at_the_speed_of_the_principal_tongue_are_unstable_and_elsewhere_not():
    lam, g, w0 = 200.0, 9.81, 0.4
    wave = _wave([1.6, 2.0, 2.4, 2.0], 2.0, lam)  # mean 2.0 = calm, h = 0.2, once per wave
    omega = math.sqrt(2 * math.pi * g / lam)
    # head-sea speed where omega_e = 2 omega_n, and one where omega_e = 1.5 omega_n (between the tongues)
    u2 = (2 * w0 - omega) * g / omega**2
    u15 = (1.5 * w0 - omega) * g / omega**2
    assert u2 > 0 and u15 > 0
    ds = operating_points(wave, w0, speed=[u15, u2], heading=[math.pi], zeta=0.02)
    np.testing.assert_allclose(ds.frequency_ratio.values[:, 0], [1.5, 2.0], rtol=1e-12)
    assert float(ds.modulation) == pytest.approx(0.2)
    assert ds.stable.values[:, 0].tolist() == [1.0, 0.0]
    assert float(ds.floquet_exponent[1, 0]) > 0 > float(ds.floquet_exponent[0, 0])
    # damping above h / 4 suppresses the tongue
    calm = operating_points(wave, w0, speed=[u2], heading=[math.pi], zeta=0.06)
    assert calm.stable.item() == 1.0
    for name in ds.variables:
        assert ds[name].attrs.get("units") is not None, name


def test_each_speed_takes_its_own_damping():
    """A damping that grows with speed suppresses the tongue at the speed where its zeta passes h / 4, and the
    point's Floquet exponent is the chart's at that speed's zeta."""
    from shiproll.parametric import mathieu_chart

    lam, g, w0 = 200.0, 9.81, 0.4
    wave = _wave([1.6, 2.0, 2.4, 2.0], 2.0, lam)  # h = 0.2: the principal tongue needs zeta < about h / 4
    omega = math.sqrt(2 * math.pi * g / lam)
    u2 = (2 * w0 - omega) * g / omega**2
    law = lambda u: 0.02 if u < 0.5 * u2 else 0.06  # noqa: E731
    ds = operating_points(wave, w0, speed=[0.2 * u2, u2], heading=[math.pi], zeta=law)
    assert ds.damping_ratio_at_speed.values.tolist() == [0.02, 0.06]
    assert ds.stable.values[1, 0] == 1.0  # at its own (high) damping the tongue's centre is stable
    ref = mathieu_chart([float(ds.frequency_ratio[0, 0])], [0.2], 0.02)
    assert float(ds.floquet_exponent[0, 0]) == float(ref.floquet_exponent[0, 0])
    assert ds.attrs["damping"] == "given as a function of the speed"
    with pytest.raises(ValueError, match="zeta at a speed must be zero or positive"):
        operating_points(wave, w0, speed=[u2], heading=[math.pi], zeta=lambda u: -1.0)


def test_the_mean_gm_sets_the_natural_frequency_of_the_chart():
    wave = _wave([0.5, 1.5], 1.0, 150.0)  # mean 1.0, calm 1.0
    lower = _wave([0.3, 1.3], 1.0, 150.0)  # mean 0.8
    a = operating_points(wave, 0.4, speed=[5.0], heading=[math.pi])
    b = operating_points(lower, 0.4, speed=[5.0], heading=[math.pi])
    assert float(b.natural_omega_wave) == pytest.approx(0.4 * math.sqrt(0.8), rel=1e-12)
    assert float(b.frequency_ratio[0, 0]) == pytest.approx(float(a.frequency_ratio[0, 0]) / math.sqrt(0.8), rel=1e-12)


def test_riding_with_the_waves_is_not_on_the_chart():
    lam, g = 100.0, 9.81
    c = math.sqrt(g * lam / (2 * math.pi))  # phase speed: omega_e = 0 in following seas
    ds = operating_points(_wave([0.9, 1.1], 1.0, lam), 0.5, speed=[c], heading=[0.0])
    assert float(ds.encounter_omega[0, 0]) == pytest.approx(0.0, abs=1e-12) and np.isnan(ds.stable[0, 0])


def test_bad_operating_input_says_what_to_fix():
    wave = _wave([0.9, 1.1], 1.0, 100.0)
    with pytest.raises(ValueError, match="speed must be zero or positive"):
        operating_points(wave, 0.5, speed=[-1.0], heading=[0.0])
    with pytest.raises(ValueError, match="omega_n must be positive"):
        operating_points(wave, 0.0, speed=[1.0], heading=[0.0])


def test_the_package_exposes_parametric():
    for name in sr.parametric.__all__:
        obj = getattr(sr.parametric, name)
        assert callable(obj) and obj.__module__.startswith("shiproll.parametric."), name
        assert "Examples" in (obj.__doc__ or "") or "Parameters" in (obj.__doc__ or ""), name


def test_the_chart_plot_marks_the_operating_points():
    import matplotlib

    matplotlib.use("Agg")
    from shiproll.parametric import mathieu_chart
    from shiproll.plotting import parametric as pplots

    chart = mathieu_chart(np.linspace(0.5, 2.6, 43), np.linspace(0.0, 0.5, 21), zeta=0.02)
    lam, g, w0 = 200.0, 9.81, 0.4
    omega = math.sqrt(2 * math.pi * g / lam)
    u2 = (2 * w0 - omega) * g / omega**2
    pts = operating_points(_wave([1.6, 2.0, 2.4, 2.0], 2.0, lam), w0, speed=[0.0, u2], heading=[math.pi], zeta=0.02)
    fig = pplots.mathieu_chart(chart, pts)
    ax = fig.axes[0]
    assert "omega_e" in ax.get_xlabel() and ax.get_ylabel()
    from matplotlib.collections import PathCollection

    offsets = np.concatenate([c.get_offsets() for c in ax.collections if isinstance(c, PathCollection)])
    np.testing.assert_allclose(offsets[:, 1], 0.2)
    assert sorted(offsets[:, 0]) == pytest.approx(sorted(pts.frequency_ratio.values.ravel()))
    assert offsets.shape[0] == 2 and [t.get_text() for t in ax.texts] == ["0 kn", f"{u2 / KNOT:.0f} kn"]
    matplotlib.pyplot.close(fig)
