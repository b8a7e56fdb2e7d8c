"""Nonlinear parametric roll: the restoring law from a wave table, growth against Floquet, steady amplitude
against harmonic balance, and a hull in a wave end to end."""

import math

import numpy as np
import pytest
import xarray as xr

import shiproll as sr
from shiproll.parametric import gz_in_waves, mathieu_chart, operating_points, simulate_parametric
from shiproll.parametric.restoring import WaveRestoring

LAM = 100.0


def _table(h, c3, gm0=1.0, n=16, shift=0.0):
    """GZ = GM0 (1 + h cos(k x_c)) phi + c3 phi^3 tabulated over crest positions and heels."""
    xc = shift + np.arange(n) * LAM / n
    phi = np.radians(np.arange(0, 61, 5.0))
    gm = gm0 * (1 + h * np.cos(2 * np.pi * xc / LAM))
    gz = gm[:, None] * phi[None, :] + c3 * phi[None, :] ** 3
    return xr.Dataset({"gz_wave": (("crest_position", "heel_angle"), gz), "gm_wave": ("crest_position", gm),
                       "gm": ((), gm0), "wave_length": ((), LAM)},
                      coords={"crest_position": xc, "heel_angle": phi})


def test_the_restoring_law_reproduces_an_odd_polynomial_table_between_its_points():
    law = WaveRestoring.from_table(_table(0.3, -0.4, shift=7.0))
    for crest in (7.0, 19.3, 61.0):  # on and between the crest positions
        gm = 1 + 0.3 * math.cos(2 * math.pi * crest / LAM)
        for phi in (0.05, 0.4, 1.0):
            assert float(law(phi, crest)) == pytest.approx(gm * phi - 0.4 * phi**3, rel=1e-9)
            assert float(law(-phi, crest)) == pytest.approx(-float(law(phi, crest)), rel=1e-12)
        assert law.gm(crest) == pytest.approx(gm, rel=1e-9)


def test_the_restoring_law_refuses_uneven_crests():
    ds = _table(0.2, 0.0).isel(crest_position=[0, 1, 2, 5, 9])
    with pytest.raises(ValueError, match="evenly spaced over one wave length"):
        WaveRestoring.from_table(ds)


def test_linear_roll_grows_at_the_floquet_rate_inside_the_tongue():
    h, zeta, r = 0.3, 0.02, 2.05
    model = sr.RollModel(1.0, zeta=zeta)
    out = simulate_parametric(model, _table(h, 0.0), r, y0=(1e-6, 0.0), periods=60, analyse=5)
    t, phi = out.time.values, np.abs(out.roll_angle.values)
    te = 2 * math.pi / r
    # envelope: the largest |phi| over each encounter period, after a few periods of transient
    env = [(t[(t >= i * te) & (t < (i + 1) * te)], phi[(t >= i * te) & (t < (i + 1) * te)]) for i in range(10, 40)]
    tp = np.array([tt[np.argmax(pp)] for tt, pp in env])
    ap = np.log([pp.max() for _, pp in env])
    rate = np.polyfit(tp, ap, 1)[0]
    expo = float(mathieu_chart([r], [h], zeta).floquet_exponent[0, 0])
    assert expo > 0
    assert rate == pytest.approx(expo, rel=0.02)


def _harmonic_balance(h, zeta, alpha, ratio):
    """x'' + 2 zeta x' + (1 + h cos(2 w t)) x + alpha x^3 = 0 with x = R cos(w t - psi), w = ratio / 2:
    (3/4) alpha R^2 = w^2 - 1 + sqrt((h / 2)^2 - (2 zeta w)^2) (the stable branch, hardening)."""
    w = ratio / 2
    return math.sqrt(4 / (3 * alpha) * (w * w - 1 + math.sqrt((h / 2) ** 2 - (2 * zeta * w) ** 2)))


@pytest.mark.parametrize("ratio", [2.0, 1.96])
def test_the_steady_amplitude_of_parametric_roll_matches_harmonic_balance(ratio):
    h, zeta, alpha = 0.2, 0.01, 1.0
    out = simulate_parametric(sr.RollModel(1.0, zeta=zeta), _table(h, alpha), ratio, periods=300, analyse=20)
    assert out.attrs["steady"] == 1 and out.capsized.item() == 0
    assert out.roll_period_ratio.item() == pytest.approx(2.0, rel=1e-3)  # roll at half the encounter frequency
    assert out.roll_amplitude.item() == pytest.approx(_harmonic_balance(h, zeta, alpha, ratio), rel=0.03)
    if ratio == 2.0:  # the figures the user guide prints
        from _docs import page

        text = " ".join(page("guide/parametric.md").split())
        assert (f"{out.roll_amplitude.item():.4f} rad against {_harmonic_balance(h, zeta, alpha, ratio):.4f} from "
                "harmonic balance") in text
    for name in ("roll_angle", "roll_velocity", "crest_position", "roll_amplitude"):
        assert out[name].attrs["units"] and out[name].attrs["long_name"]


def test_outside_the_tongue_the_roll_dies_out():
    out = simulate_parametric(sr.RollModel(1.0, zeta=0.02), _table(0.2, 1.0), 1.5, y0=(0.1, 0.0), periods=120,
                              analyse=10)
    assert out.roll_amplitude.item() < 1e-4


def test_a_hull_in_a_wave_rolls_parametrically_where_the_chart_says():
    table = {"x": [0, 15, 30, 45, 60], "beam": [4, 9, 10, 9, 4], "draught": [3, 4, 4, 4, 3],
             "area": [9, 30, 36, 30, 9]}
    ship = sr.hull.Hull.from_sections(table, depth=6.0)
    lam, n = 60.0, 8
    wave = gz_in_waves(ship, wave_length=lam, wave_height=3.0, crest_positions=np.arange(n) * lam / n,
                       heel_angles=np.radians(np.arange(0, 41, 5.0)), kg=3.0)
    omega_n = 0.5
    pts = operating_points(wave, omega_n, speed=[0.0], heading=[math.pi], zeta=0.002)
    h, m = float(pts.modulation), int(pts.modulation_harmonic)
    # a wall-sided, fore-aft symmetric ship in a wave of its own length: GM swings twice per wave
    assert m == 2 and h > 0.02
    wm = float(pts.natural_omega_wave)
    model = sr.RollModel(omega_n, zeta=0.002, quadratic_damping=0.05)
    out = simulate_parametric(model, wave, 2 * wm / m, periods=300, analyse=20, rtol=1e-7, atol=1e-10)
    assert float(mathieu_chart([2.0], [h], 0.002).stable[0, 0]) == 0
    assert out.capsized.item() == 0 and out.roll_amplitude.item() > math.radians(2)
    assert out.roll_period_ratio.item() == pytest.approx(2.0 / m, rel=0.01)
    # the same ship met at 1.5 omega_m / m stays upright
    calm = simulate_parametric(model, wave, 1.5 * wm / m, periods=60, analyse=10)
    assert calm.roll_amplitude.item() < 0.01  # it started at 0.01 rad and decays


@pytest.mark.parametrize("kwargs, match", [
    (dict(encounter_omega=0.0), "encounter_omega must be positive"),
    (dict(periods=10, analyse=10), "analyse=10 must lie between 0 and periods=10"),
])
def test_bad_simulation_input_says_what_to_fix(kwargs, match):
    args = dict(encounter_omega=2.0)
    args.update(kwargs)
    with pytest.raises(ValueError, match=match):
        simulate_parametric(sr.RollModel(1.0), _table(0.2, 0.0), **args)
    with pytest.raises(ValueError, match="dry friction"):
        simulate_parametric(sr.RollModel(1.0, coulomb=0.01), _table(0.2, 0.0), 2.0)
