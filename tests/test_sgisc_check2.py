"""Parametric roll, level 2 check 2: the nonlinear roll in the wave counted against a roll limit, by hand for
a wall-sided box whose check 1 is known; the guideline items not found reported; bad input refused."""

import math

import numpy as np
import pytest

import shiproll as sr
from shiproll.hull import Hull
from shiproll.sgisc import NOT_FOUND, WaveCases, parametric_level2_check1, parametric_level2_check2
from shiproll.sgisc.parametric_check2 import encounter

L, B, D, T, KG, H = 200.0, 10.0, 10.0, 5.0, 3.0, 2.0  # the box of test_sgisc_parametric: GM swings twice per wave
W0 = 0.6
FAST = dict(draught=T, n_crests=8, n_heels=5, n_speeds=2, max_heel=math.radians(40.0))


@pytest.fixture(scope="module")
def box():
    return Hull.box(length=L, beam=B, depth=D, n=(2, 1, 1))


@pytest.fixture(scope="module")
def modulation(box):
    one = WaveCases([L], [H], [1.0], source="the box's own wave")
    ds = parametric_level2_check1(box, kg=KG, cases=one, service_speed=5.0, zeta=0.0, omega_n=W0, draught=T,
                                  n_crests=8, n_speeds=2).dataset
    # the head-sea centre of the principal tongue: m omega_e = 2 omega_m with omega_e = omega + omega^2 U / g
    omega = math.sqrt(2 * math.pi * 9.81 / L)
    target = 2.0 * float(ds.natural_omega_wave[0]) / int(ds.modulation_harmonic[0])
    centre = (target - omega) * 9.81 / omega**2
    assert float(ds.unstable_band_lower[0, 1, 0]) < centre < float(ds.unstable_band_upper[0, 1, 0])
    return float(ds.modulation[0]), centre


def test_the_encounter_of_head_and_following_waves():
    w = math.sqrt(2 * math.pi * 9.81 / 100.0)
    assert encounter(w, 3.0, math.pi) == (pytest.approx(w + w**2 * 3.0 / 9.81), False)  # head: crests run aft
    assert encounter(w, 3.0, 0.0) == (pytest.approx(w - w**2 * 3.0 / 9.81), True)       # overtaken
    fast = 2 * 9.81 / w
    assert encounter(w, fast, 0.0) == (pytest.approx(w), False)   # the ship overtakes the crests: they run aft


def test_check2_counts_where_the_roll_grows_past_the_limit(box, modulation):
    h, u_tongue = modulation
    cases = WaveCases([L, L], [H, 0.0], [0.3, 0.7], source="two cases by hand")
    limit = math.radians(5.0)
    res = parametric_level2_check2(box, kg=KG, model=sr.RollModel(W0, zeta=h / 40), cases=cases, service_speed=5.0,
                                   roll_limit=limit, r_pr1=0.06, **FAST)
    ds = res.dataset
    # the speed check 1 finds at the head-sea tongue is run, and there the roll grows far past the 1 deg start
    assert np.any(np.isclose(ds.ship_speed.values, u_tongue, rtol=1e-9))
    at = int(np.argmin(np.abs(ds.ship_speed.values - u_tongue)))
    assert float(ds.roll_amplitude[0, at, 1]) > limit
    assert float(ds.max_roll_amplitude[0]) == pytest.approx(float(np.nanmax(ds.roll_amplitude[0])))
    # in calm water (H = 0) nothing excites the roll: it decays below its start at every speed and heading
    assert float(ds.max_roll_amplitude[1]) < math.radians(1.0)
    assert ds.case_index.values.tolist() == [1, 0]
    assert float(ds.c2) == pytest.approx(0.3 * 1 + 0.7 * 0) and res.outcome == "vulnerable"
    assert ds.roll_amplitude.attrs["units"] == "rad" and "long_name" in ds.c2.attrs
    report = res.report()
    assert "C2 = sum W_i C_i" in report and "not found: " + NOT_FOUND["check2_rule"] in report
    assert "R_PR1:" in report and "0.06 (given)" in report and "R_PR0" not in report  # check 2's own standard
    assert "verdict: vulnerable - C2 = 0.3 > R_PR1 = 0.06" in report


def test_damping_above_the_tongue_keeps_the_ship_upright_and_no_limit_leaves_c2_open(box, modulation):
    h, _ = modulation
    one = WaveCases([L], [H], [1.0], source="the box's own wave")
    res = parametric_level2_check2(box, kg=KG, model=sr.RollModel(W0, zeta=1.5 * h / 4), cases=one,
                                   service_speed=5.0, **FAST)
    ds = res.dataset
    assert float(ds.max_roll_amplitude[0]) < math.radians(1.0)   # every run decays from 1 deg
    assert math.isnan(float(ds.c2)) and res.outcome == "undetermined"
    assert res.missing == ["check2_roll_limit"] and "missing (no standard file given): the check 2 roll limit" in \
        res.report()


@pytest.mark.parametrize("kwargs, match", [
    ({"max_heel": math.radians(90.0)}, "must stay below 90 deg"),
    ({"initial_heel": math.radians(45.0), "max_heel": math.radians(40.0)}, "must be below max_heel"),
    ({"roll_limit": -0.1}, "roll_limit"),
    ({"periods": 10}, "periods"),
    ({"cases": [1, 2]}, "cases must be a WaveCases table"),
])
def test_bad_check2_input_says_what_to_fix(box, kwargs, match):
    args = dict(kg=KG, model=sr.RollModel(W0, zeta=0.01), cases=WaveCases([L], [H], [1.0]), service_speed=5.0,
                draught=T)
    args.update(kwargs)
    with pytest.raises((ValueError, TypeError), match=match):
        parametric_level2_check2(box, **args)


def test_a_roll_still_growing_below_the_limit_leaves_the_verdict_open(box, modulation):
    h, _ = modulation
    one = WaveCases([L], [H], [1.0], source="the box's own wave")
    res = parametric_level2_check2(box, kg=KG, model=sr.RollModel(W0, zeta=h / 40), cases=one, service_speed=5.0,
                                   roll_limit=math.radians(30.0), r_pr1=0.06, **{**FAST, "periods": 40})
    ds = res.dataset
    assert int(ds.still_growing.sum()) >= 1 and float(ds.max_roll_amplitude[0]) < math.radians(30.0)
    assert res.outcome == "undetermined" and "still grows: run longer" in res.verdict
    assert "still growing:" in res.report()
