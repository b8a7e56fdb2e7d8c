"""Second-generation criteria, parametric roll: each step of levels 1 and 2 by hand for a wall-sided box,
the KVLCC2 chain as a regression, the guideline items not found reported as such, bad input refused."""

import math

import numpy as np
import pytest

from shiproll.constants import KNOT

from shiproll.hull import Hull
from shiproll.parametric import mathieu_chart, operating_points, gz_in_waves
from shiproll.sgisc import (NOT_FOUND, WaveCases, assess_parametric_roll, parametric_level1,
                            parametric_level2_check1)
from shiproll.parametric.encounter import tongue_speeds
from shiproll.sgisc.mathieu_case import case_stability
from shiproll.sgisc.parametric_level1 import crest_positions

G = 9.81
L, B, D, T, KG, H = 200.0, 10.0, 10.0, 5.0, 3.0, 2.0  # slender: the trim of the box stays small


@pytest.fixture(scope="module")
def box():
    return Hull.box(length=L, beam=B, depth=D, n=(2, 1, 1))


def _box_gm(phase, height=H):
    """Upright GM of a wall-sided box in a wave of its own length, crest at phase ``phase`` from amidships.

    The section draughts are ``T + eta(x) - theta x``; the trim ``theta`` removes the first moment of the wave,
    ``theta = int x eta / int x^2 = 6 a sin(phase) / (pi L)``, so KB rises by
    ``(int eta^2 - (int x eta)^2 / int x^2) / (2 T L) = a^2 / (4 T) - 3 a^2 sin^2 / (2 pi^2 T)``; the waterplane
    of a box does not change, and the trimmed ship heeled about the horizontal gains ``GM_C theta^2 / 2``."""
    a = height / 2
    gmc = T / 2 + B**2 / (12 * T) - KG
    theta = 6 * a * math.sin(phase) / (math.pi * L)
    return gmc * (1 + theta**2 / 2) + a**2 / (4 * T) - 3 * a**2 * math.sin(phase) ** 2 / (2 * math.pi**2 * T)


def test_level1_of_a_box_is_its_closed_form(box):
    res = parametric_level1(box, kg=KG, wave_height=H, draught=T, n_crests=8, r_pr=0.02)
    ds = res.dataset
    gmc = T / 2 + B**2 / (12 * T) - KG
    hi, lo = _box_gm(0.0), _box_gm(math.pi / 2)  # crest or trough amidships; crest at a quarter length
    assert float(ds.gm) == pytest.approx(gmc, rel=1e-12)
    assert float(ds.gm_wave_max) == pytest.approx(hi, abs=1e-6)
    assert float(ds.gm_wave_min) == pytest.approx(lo, abs=1e-5)
    dgm = (hi - lo) / 2
    assert float(ds.delta_gm) == pytest.approx(dgm, rel=1e-3)
    assert float(ds.delta_gm_ratio) == pytest.approx(dgm / gmc, rel=1e-3)
    phases = 2 * math.pi * (crest_positions(box, L, 8) + L / 2) / L
    # between the extremes the terms of order a^3 (opposite for crest and trough) are left: 3e-5 m of a 0.015 m swing
    np.testing.assert_allclose(ds.gm_wave.values, [_box_gm(p) for p in phases], atol=5e-5)
    # the verdict against the standard passed, on either side of the ratio (0.0130)
    assert res.outcome == "not vulnerable" and res.passed is True
    assert parametric_level1(box, kg=KG, wave_height=H, draught=T, n_crests=8, r_pr=0.01).outcome == "vulnerable"


def test_level1_reports_every_step_and_what_was_not_found(box):
    res = parametric_level1(box, kg=KG, wave_height=H, draught=T, n_crests=4, service_speed=3.0)
    text = res.report()
    assert res.outcome == "undetermined" and res.passed is None
    for key in ("GM_C (calm water)", "Delta GM1 = (GM_max - GM_min) / 2", "Delta GM1 / GM_C", "R_PR"):
        assert key in text
    assert res.missing == ["r_pr"] and "missing (no standard file given): R_PR;" in text
    assert "not found: " + NOT_FOUND["level1_delta_gm"] in text  # the package's rule, said as such
    assert f"{float(res.dataset.delta_gm_ratio):.5f}" in text
    given = parametric_level1(box, kg=KG, wave_height=H, draught=T, n_crests=4, r_pr=0.1)
    assert given.missing == [] and "missing" not in given.report()
    for name, var in res.dataset.variables.items():
        assert var.attrs.get("units") is not None and var.attrs.get("long_name"), name


def test_the_principal_tongue_grows_at_h_over_4_minus_zeta_at_its_speed():
    # a case with a GM swing h once per encounter: the tongue centre in head seas where omega_e = 2 omega_m
    lam, h, w0, zeta = 200.0, 0.04, 0.5, 0.002
    omega = math.sqrt(2 * math.pi * G / lam)
    u_centre = (2 * w0 - omega) * G / omega**2  # omega + omega^2 U / g = 2 omega_n
    assert tongue_speeds(omega, 2 * w0, 20.0) == pytest.approx([u_centre])
    out = case_stability(gm_mean=1.0, modulation=h, harmonic=1, gm_calm=1.0, omega_n=w0, wave_length=lam,
                         service_speed=20.0, zeta=zeta, n_speeds=5)
    i = int(np.argmin(np.abs(out["speed"] - u_centre)))
    assert out["speed"][i] == pytest.approx(u_centre)
    assert out["frequency_ratio"][i, 1] == pytest.approx(2.0, rel=1e-12)
    assert out["floquet_exponent"][i, 1] == pytest.approx(h / 4 - zeta, abs=h**2)  # first-order growth rate
    assert out["c_i"] == 1 and out["unstable_speed"] <= u_centre
    # damped beyond the tip h = 4 zeta, and the second tongue (width h^2 / 4) not reached: stable everywhere
    calm = case_stability(gm_mean=1.0, modulation=h, harmonic=1, gm_calm=1.0, omega_n=w0, wave_length=lam,
                          service_speed=20.0, zeta=h / 4 * 1.2, n_speeds=41)
    assert calm["c_i"] == 0 and math.isnan(calm["unstable_speed"]) and calm["max_exponent"] < 0


def test_a_service_speed_short_of_the_tongue_is_stable():
    lam, w0 = 200.0, 0.6
    omega = math.sqrt(2 * math.pi * G / lam)
    u_centre = (2 * w0 - omega) * G / omega**2
    out = case_stability(gm_mean=1.0, modulation=0.04, harmonic=1, gm_calm=1.0, omega_n=w0, wave_length=lam,
                         service_speed=0.5 * u_centre, zeta=0.002, n_speeds=11)
    assert out["c_i"] == 0


def test_level2_check1_of_a_box_by_hand(box):
    # the box in a wave of its own length swings twice per encounter: m = 2, h = Delta GM1 / GM_mean
    hi, lo = _box_gm(0.0), _box_gm(math.pi / 2)
    mean, h = (hi + lo) / 2, (hi - lo) / 2 / ((hi + lo) / 2)
    w_m = 0.6 * math.sqrt(mean / (T / 2 + B**2 / (12 * T) - KG))
    cases = WaveCases([L, L], [H, 0.0], [0.3, 0.7], source="two cases by hand")
    for zeta, c_expected in ((h / 4 / 3, [1, 0]), (h / 4 * 1.5, [0, 0])):
        res = parametric_level2_check1(box, kg=KG, cases=cases, service_speed=5.0, zeta=zeta, omega_n=0.6,
                                       draught=T, n_crests=8, n_speeds=6, r_pr0=0.06)
        ds = res.dataset
        assert int(ds.modulation_harmonic[0]) == 2
        assert float(ds.modulation[0]) == pytest.approx(h, rel=2e-3)
        assert float(ds.gm_wave_mean[0]) == pytest.approx(mean, abs=1e-5)
        assert float(ds.natural_omega_wave[0]) == pytest.approx(w_m, rel=1e-5)
        assert ds.case_index.values.tolist() == c_expected
        c1 = 0.3 * c_expected[0] + 0.7 * c_expected[1]
        assert float(ds.c1) == pytest.approx(c1)
        assert res.outcome == ("vulnerable" if c1 > 0.06 else "not vulnerable")
        omega = math.sqrt(2 * math.pi * G / L)
        assert ds.ship_speed.values.tolist() == pytest.approx(np.linspace(0.0, 5.0, 6).tolist())
        # at rest the box meets its wave at omega, twice per encounter: 2 omega / omega_m, both headings
        np.testing.assert_allclose(ds.frequency_ratio.values[0, 0], 2 * omega / w_m, rtol=1e-5)
        u = ds.ship_speed.values
        np.testing.assert_allclose(ds.frequency_ratio.values[0, :, 1], 2 * (omega + omega**2 * u / G) / w_m, rtol=1e-5)
        assert np.nanmax(ds.floquet_exponent.values[0]) <= float(ds.largest_floquet_exponent[0]) + 1e-15
        if c_expected[0]:
            # the tongue centre in head seas: 2 omega_e = 2 omega_m, omega_e = omega + omega^2 U / g
            omega = math.sqrt(2 * math.pi * G / L)
            assert float(ds.unstable_speed[0]) <= (w_m - omega) * G / omega**2 * (1 + 1e-4)
            u0 = float(ds.unstable_speed[0])  # in head seas: 2 (omega + omega^2 U / g) / omega_m, inside the tongue
            assert float(ds.unstable_ratio[0]) == pytest.approx(2 * (omega + omega**2 * u0 / G) / w_m, rel=1e-5)
            assert abs(float(ds.unstable_ratio[0]) - 2.0) < float(ds.modulation[0])
        else:
            assert math.isnan(float(ds.unstable_ratio[0]))
    assert "C1 = sum W_i C_i" in res.report() and "not found: " + NOT_FOUND["level2_ci"] in res.report()


def test_a_ship_unstable_in_calm_water_is_refused_before_the_waves(box):
    kg = T / 2 + B**2 / (12 * T) + 0.01  # GM_C = -0.01 m
    with pytest.raises(ValueError, match="calm-water GM is -0.01 m, not positive"):
        parametric_level1(box, kg=kg, wave_height=H, draught=T, n_crests=4)
    with pytest.raises(ValueError, match="calm-water GM is -0.01 m, not positive"):
        parametric_level2_check1(box, kg=kg, cases=WaveCases([L], [H], [1.0]), service_speed=2.0, zeta=0.01,
                                 omega_n=0.5, draught=T, n_crests=4, n_speeds=3)


@pytest.fixture(scope="module")
def kvlcc2():
    raw = np.genfromtxt("tests/data/kvlcc2-hull/sections.csv", delimiter=";", names=True)
    return Hull.from_sections({"x": raw["x"], "beam": raw["b"], "draught": raw["t"], "area": raw["area"]},
                              depth=30.0, lpp=320.0)


def test_kvlcc2_level1_regression(kvlcc2):
    res = parametric_level1(kvlcc2, kg=18.6, wave_height=0.0167 * 320.0, service_speed=15.5 * KNOT, n_crests=16)
    ds = res.dataset
    assert float(ds.gm) == pytest.approx(5.6694, abs=5e-4)         # the loading condition's 5.73 m
    assert float(ds.gm_wave_min) == pytest.approx(5.5119, abs=5e-4)
    assert float(ds.gm_wave_max) == pytest.approx(5.7563, abs=5e-4)
    assert float(ds.delta_gm_ratio) == pytest.approx(0.02155, abs=5e-5)
    assert float(ds.delta_gm) == pytest.approx((float(ds.gm_wave_max) - float(ds.gm_wave_min)) / 2, rel=1e-12)
    assert res.outcome == "undetermined"


def test_kvlcc2_level2_check1_agrees_with_the_operating_points(kvlcc2):
    # the ship's own wave: the principal tongue is met in head seas near 16 kn; with a service speed of 17 kn
    # and the 0 kn decay damping (zeta 0.0049, 4 zeta < h) it is unstable there, with 15.5 kn it is not reached
    lam, H2 = 320.0, 320.0 / 60
    cases = WaveCases([lam], [H2], [1.0], source="the ship's own wave")
    out = {}
    for kn in (15.5, 17.0):
        res = parametric_level2_check1(kvlcc2, kg=18.6, cases=cases, service_speed=kn * KNOT, zeta=0.0049,
                                       omega_n=0.3007, n_crests=16, n_speeds=3, r_pr0=0.06)
        out[kn] = int(res.dataset.case_index[0])
    xc = crest_positions(kvlcc2, lam, 16)
    wave = gz_in_waves(kvlcc2, wave_length=lam, wave_height=H2, crest_positions=xc, heel_angles=[0.0], kg=18.6)
    speeds = np.linspace(0.0, 17.0, 171) * KNOT
    pts = operating_points(wave, 0.3007, speed=speeds, heading=[0.0, math.pi], zeta=0.0049)
    unstable = pts.stable.values == 0
    assert out[17.0] == int(unstable.any())
    assert out[15.5] == int(unstable[speeds <= 15.5 * KNOT].any())
    assert out == {15.5: 0, 17.0: 1}


def test_assessment_runs_level2_only_where_level1_does_not_clear(box):
    cases = WaveCases([L], [H], [1.0])
    clear = assess_parametric_roll(box, kg=KG, wave_height=H, service_speed=5.0, draught=T, r_pr=0.02, cases=cases,
                                   zeta=0.01, omega_n=0.6, n_crests=8, n_crests_level2=4, n_speeds=3)
    assert [r.criterion for r in clear.results] == ["parametric roll, level 1"]
    not_clear = assess_parametric_roll(box, kg=KG, wave_height=H, service_speed=5.0, draught=T, r_pr=0.01,
                                       cases=cases, zeta=0.01, omega_n=0.6, n_crests=8, n_crests_level2=4, n_speeds=3)
    assert len(not_clear.results) == 2
    sets = not_clear.to_datasets()
    assert list(sets) == ["parametric roll, level 1", "parametric roll, level 2 check 1"]
    assert float(sets["parametric roll, level 1"].delta_gm_ratio) > 0.01 and "c1" in sets["parametric roll, level 2 check 1"]
    text = not_clear.report()
    assert "dead-ship" not in text  # assessed by assess_dead_ship
    # check 1 without a standard does not clear the ship, so check 2 follows, and without a roll limit it is left out
    assert not_clear.not_built == ["level 2 check 2 left out: no roll limit"]
    assert not_clear.missing() == ["r_pr0", "check2_roll_limit"]
    line = [s for s in text.splitlines() if s.startswith("missing")]
    assert line == ["missing (no standard file given): R_PR0, the check 2 roll limit; supply them once in a "
                    "standard file (shiproll sgisc --standard-template)"] and text.count("missing") == 1
    with_limit = assess_parametric_roll(box, kg=KG, wave_height=H, service_speed=5.0, draught=T, r_pr=0.01,
                                        cases=cases, zeta=0.01, omega_n=0.6, n_crests=8, n_crests_level2=4, n_speeds=3,
                                        roll_limit=math.radians(25.0), periods=40, n_speeds_check2=2)
    assert [r.criterion for r in with_limit.results][-1] == "parametric roll, level 2 check 2" and not with_limit.not_built
    assert float(with_limit.results[-1].dataset.natural_omega) == 0.6
    no_cases = assess_parametric_roll(box, kg=KG, wave_height=H, service_speed=5.0, draught=T, n_crests=4)
    assert "level 2 check 1 left out" in no_cases.report()


@pytest.mark.parametrize("kwargs, match", [
    (dict(service_speed=-1.0), "service_speed must be zero or positive"),
    (dict(wave_length=0.0), "wave_length must be positive"),
    (dict(r_pr=-0.1), "r_pr must be positive"),
    (dict(n_crests=2), "n_crests"),
    (dict(kg=float("nan")), "kg must be finite"),
])
def test_bad_level1_input_says_what_to_fix(box, kwargs, match):
    args = dict(kg=KG, wave_height=H, draught=T, n_crests=4) | kwargs
    with pytest.raises(ValueError, match=match):
        parametric_level1(box, **args)


@pytest.mark.parametrize("cols, match", [
    (([100.0, 200.0], [2.0, 4.0], [0.5, 0.4]), "sum to 0.9, not 1"),
    (([0.0, 200.0], [0.0, 4.0], [0.5, 0.5]), "every wave_length must be positive"),
    (([100.0], [2.0, 4.0], [1.0]), "one wave_length, wave_height and weight each"),
    (([100.0, 200.0], [20.0, 4.0], [0.5, 0.5]), "steeper than the breaking limit"),
    (([100.0, 200.0], [2.0, 4.0], [1.5, -0.5]), "every weight must be zero or positive"),
])
def test_bad_wave_cases_say_what_to_fix(cols, match):
    with pytest.raises(ValueError, match=match):
        WaveCases(*cols)


def test_bad_level2_input_says_what_to_fix(box):
    cases = WaveCases([L], [H], [1.0])
    args = dict(kg=KG, cases=cases, zeta=0.01, draught=T, n_crests=4, n_speeds=3)
    with pytest.raises(ValueError, match="service_speed must be zero or positive"):
        parametric_level2_check1(box, service_speed=-2.0, omega_n=0.6, **args)
    with pytest.raises(ValueError, match="one way: omega_n= .* or kxx="):
        parametric_level2_check1(box, service_speed=2.0, omega_n=0.6, kxx=3.0, **args)
    with pytest.raises(TypeError, match="cases must be a WaveCases table"):
        parametric_level2_check1(box, kg=KG, cases=[(L, H, 1.0)], service_speed=2.0, zeta=0.01, omega_n=0.6)
    with pytest.raises(ValueError, match="pass zeta="):
        assess_parametric_roll(box, kg=KG, wave_height=H, service_speed=5.0, draught=T, cases=cases, omega_n=0.6,
                               n_crests=4)


def test_wave_cases_read_from_csv(tmp_path):
    p = tmp_path / "cases.csv"
    p.write_text("wave_length,wave_height,weight\n100,2,0.25\n200,4,0.75\n")
    cases = WaveCases.from_csv(p)
    assert cases.wave_length.tolist() == [100.0, 200.0] and cases.source == str(p)
    (tmp_path / "bad.csv").write_text("length,height,weight\n100,2,1\n")
    with pytest.raises(ValueError, match="lacks the column"):
        WaveCases.from_csv(tmp_path / "bad.csv")


def test_level1_takes_service_speed_like_checks_1_and_2(box):
    res = parametric_level1(box, kg=KG, wave_height=H, draught=T, n_crests=4, service_speed=3.0)
    with pytest.warns(DeprecationWarning, match=r"parametric_level1\(speed=\) is now service_speed="):
        old = parametric_level1(box, kg=KG, wave_height=H, draught=T, n_crests=4, speed=3.0)
    assert float(old.dataset.service_speed) == float(res.dataset.service_speed) == 3.0
    with pytest.raises(TypeError, match="give service_speed= only"):
        parametric_level1(box, kg=KG, wave_height=H, draught=T, n_crests=4, speed=3.0, service_speed=3.0)
