"""Dead-ship condition: the IS Code weather criterion step by step against a box computed by hand (its section
clipped by the waterline, checked against the wall-sided formula), level 2's C summed by hand over a 2 x 2
scatter diagram, the assessment order, what was not found reported as such, and bad input refused."""

import math

import numpy as np
import pytest
from scipy import integrate, optimize, stats

import shiproll as sr
from shiproll.hull import Hull
from shiproll.sgisc import (FOUND, NOT_FOUND, assess_dead_ship, dead_ship_level1, dead_ship_level2,
                            dead_ship_roll_model, weather_criterion)

G, RHO, P = 9.81, 1025.0, 504.0
L, B, D, T, KG = 100.0, 10.0, 10.0, 5.0, 3.5  # wall-sided up to 45 deg (deck edge and bilge together)
A, Z = 500.0, 10.0
FACTORS = dict(x1=0.9, x2=0.95, k=0.8, s=0.07)


@pytest.fixture(scope="module")
def box():
    return Hull.box(length=L, beam=B, depth=D, n=(2, 1, 1))


def _clip(poly, n, d):
    """The part of a convex polygon (rows y, z) with n . p <= d."""
    out = []
    for p, q in zip(poly, np.roll(poly, -1, axis=0)):
        fp, fq = n @ p - d, n @ q - d
        if fp <= 0:
            out.append(p)
        if fp * fq < 0:
            out.append(p + (q - p) * fp / (fp - fq))
    return np.array(out)


def _area_centroid(poly):
    y, z = poly[:, 0], poly[:, 1]
    cross = y * np.roll(z, -1) - np.roll(y, -1) * z
    a = 0.5 * cross.sum()
    return a, np.array([((y + np.roll(y, -1)) * cross).sum(), ((z + np.roll(z, -1)) * cross).sum()]) / (6 * a)


def box_gz(phi):
    """GZ of the box section at heel phi [rad], by hand: the rectangle clipped by the heeled waterline."""
    if phi < 0:
        return -box_gz(-phi)
    rect = np.array([[-B / 2, 0.0], [B / 2, 0.0], [B / 2, D], [-B / 2, D]])
    n = np.array([math.sin(phi), math.cos(phi)])  # upward normal of the waterline, y to port, heel to starboard
    lo, hi = (rect @ n).min(), (rect @ n).max()
    d = optimize.brentq(lambda d: _area_centroid(_clip(rect, n, d))[0] - B * T if d > lo else -B * T, lo, hi,
                        xtol=1e-14)
    _, (yb, zb) = _area_centroid(_clip(rect, n, d))
    return -yb * math.cos(phi) + (zb - KG) * math.sin(phi)


def test_the_hand_reference_is_the_wall_sided_formula_below_45_degrees():
    gm, bm = T / 2 + B**2 / (12 * T) - KG, B**2 / (12 * T)
    for deg in (5.0, 20.0, 40.0, 44.9):
        p = math.radians(deg)
        assert box_gz(p) == pytest.approx(math.sin(p) * (gm + bm / 2 * math.tan(p) ** 2), rel=1e-10)


def test_each_step_of_the_weather_criterion_by_hand(box):
    res = dead_ship_level1(box, kg=KG, draught=T, lateral_area=A, wind_lever=Z, **FACTORS)
    ds = res.dataset
    mass = RHO * L * B * T
    gm = T / 2 + B**2 / (12 * T) - KG
    lw1 = P * A * Z / (G * mass)
    lw2 = 1.5 * lw1
    og = KG - T
    r = 0.73 + 0.6 * og / T
    C = 0.373 + 0.023 * B / T - 0.043 * L / 100
    th1 = math.radians(109 * FACTORS["k"] * FACTORS["x1"] * FACTORS["x2"] * math.sqrt(r * FACTORS["s"]))
    th0 = optimize.brentq(lambda p: box_gz(p) - lw1, 1e-6, math.radians(30), xtol=1e-13)
    thr = optimize.brentq(lambda p: box_gz(p) - lw2, 1e-6, math.radians(30), xtol=1e-13)
    grid = np.radians(np.arange(50.0, 180.5, 2.0))  # with a low G the box rights itself up to nearly 180 deg
    after = [box_gz(p) - lw2 for p in grid]
    i = next(i for i in range(len(grid) - 1) if after[i] > 0 >= after[i + 1])
    thc = optimize.brentq(lambda p: box_gz(p) - lw2, grid[i], grid[i + 1], xtol=1e-13)
    th2 = min(math.radians(50.0), thc)
    kink = math.radians(45.0)
    area_a = integrate.quad(lambda p: lw2 - box_gz(p), th0 - th1, thr, points=[0.0], epsabs=1e-13)[0]
    area_b = integrate.quad(lambda p: box_gz(p) - lw2, thr, th2, points=[kink], epsabs=1e-13)[0]

    assert float(ds.displacement) == pytest.approx(mass, rel=1e-12)
    assert float(ds.waterline_beam) == pytest.approx(B) and float(ds.waterline_length) == pytest.approx(L)
    assert float(ds.block_coefficient) == pytest.approx(1.0, rel=1e-12)
    assert float(ds.gm) == pytest.approx(gm, rel=1e-12)
    assert float(ds.og) == pytest.approx(og) and float(ds.roll_factor_r) == pytest.approx(r)
    assert float(ds.roll_period) == pytest.approx(2 * C * B / math.sqrt(gm), rel=1e-12)
    assert float(ds.steady_wind_heeling_lever) == pytest.approx(lw1, rel=1e-12)
    assert float(ds.gust_wind_heeling_lever) == pytest.approx(lw2, rel=1e-12)
    assert float(ds.roll_back_angle) == pytest.approx(th1, rel=1e-12)
    assert float(ds.steady_heel_angle) == pytest.approx(th0, abs=1e-9)
    assert float(ds.gust_intercept_angle) == pytest.approx(thr, abs=1e-9)
    assert float(ds.second_intercept_angle) == pytest.approx(thc, abs=1e-8)
    assert thc > math.radians(150) and float(ds.limit_angle_theta2) == pytest.approx(math.radians(50.0))
    assert float(ds.area_a) == pytest.approx(area_a, rel=1e-7)
    assert float(ds.area_b) == pytest.approx(area_b, rel=1e-7)
    assert float(ds.area_ratio) == pytest.approx(area_b / area_a, rel=1e-6)
    assert res.outcome == ("not vulnerable" if area_b >= area_a else "vulnerable")
    for name, var in ds.variables.items():
        assert var.attrs.get("units") is not None and var.attrs.get("long_name"), name
    text = res.report()
    for key in ("lw1 = P A Z / (1000 g Delta)", "theta1 = 109 k X1 X2 sqrt(r s)", "theta_c (second intercept)",
                "theta2 = min(theta_f, 50 deg, theta_c)", f"{area_a:.6f} m rad", f"{area_b:.6f} m rad"):
        assert key in text, key
    assert "not found: " + NOT_FOUND["dead_ship_level1"] in text
    assert "X1:" in text and "(given)" in text  # the factors passed by hand are said to be given
    assert "46 CFR 28.575" in text  # where the roll-back formula and the missing tables were searched for


def test_the_downflooding_angle_ends_area_b_and_can_fail_the_ship(box):
    th1 = math.radians(25.0)
    wide = weather_criterion(box, kg=KG, draught=T, lateral_area=A, wind_lever=Z, theta1=th1)
    thr = float(wide.dataset.gust_intercept_angle)
    for deg in (30.0, 12.0):
        tf = math.radians(deg)
        res = weather_criterion(box, kg=KG, draught=T, lateral_area=A, wind_lever=Z, theta1=th1,
                                downflooding_angle=tf)
        ds = res.dataset
        area_b = integrate.quad(lambda p: box_gz(p) - float(ds.gust_wind_heeling_lever), thr, tf, epsabs=1e-13)[0]
        assert float(ds.limit_angle_theta2) == pytest.approx(tf)
        assert float(ds.area_b) == pytest.approx(area_b, rel=1e-7)
        assert float(ds.area_a) == pytest.approx(float(wide.dataset.area_a), rel=1e-12)
        assert "theta_f (downflooding)" in res.report()
        assert res.outcome == ("not vulnerable" if area_b >= float(ds.area_a) else "vulnerable")
    assert wide.outcome == "not vulnerable" and res.outcome == "vulnerable"  # 12 deg leaves too little of b
    assert NOT_FOUND["dead_ship_level1"] not in wide.report()  # the IS Code criterion itself is no guideline stand-in


def test_a_wind_beyond_the_largest_righting_arm_fails_without_areas(box):
    gzmax = max(box_gz(p) for p in np.radians(np.arange(0.0, 90.0, 1.0)))
    area = 1.01 * gzmax * G * RHO * L * B * T / (P * Z)  # lw1 just above the largest GZ
    res = weather_criterion(box, kg=KG, draught=T, lateral_area=area, wind_lever=Z, theta1=0.3)
    assert res.outcome == "vulnerable" and "steady wind capsizes the ship" in res.verdict
    assert math.isnan(float(res.dataset.area_a)) and math.isnan(float(res.dataset.steady_heel_angle))


def test_the_area_centre_height_gives_z_as_half_the_draught_more(box):
    a = weather_criterion(box, kg=KG, draught=T, lateral_area=A, area_centre_height=Z - T / 2, theta1=0.3)
    b = weather_criterion(box, kg=KG, draught=T, lateral_area=A, wind_lever=Z, theta1=0.3)
    assert float(a.dataset.wind_lever) == pytest.approx(Z)
    assert float(a.dataset.area_b) == pytest.approx(float(b.dataset.area_b))


def test_the_result_cites_the_rule_it_computed(box):
    """The dataset names the resolution whose criterion it evaluated, and theta1 from the factors is the
    46 CFR 28.575 formula the sources give, evaluated (109 k X1 X2 sqrt(r s) degrees)."""
    r = dead_ship_level1(box, kg=KG, draught=T, lateral_area=A, wind_lever=Z, x1=0.9, x2=0.95, k=1.0, s=0.05)
    assert "A.749(18) 3.2.2" in r.dataset.attrs["source"] and "A.749(18) 3.2.2" in FOUND["weather_criterion"][1]
    assert "28.575" in FOUND["weather_roll_back"][1] and "46 CFR 28.575" in r.report()
    og = KG - T
    rr = 0.73 + 0.6 * og / T
    want = math.radians(109.0 * 1.0 * 0.9 * 0.95 * math.sqrt(rr * 0.05))
    assert float(r.dataset.roll_back_angle) == pytest.approx(want, rel=1e-12)


@pytest.mark.parametrize("kwargs, match", [
    (dict(wind_lever=Z, theta1=0.3), "the wind lever Z needs the lateral area above the waterline"),
    (dict(theta1=0.3), "the steady wind lever lw1 .* needs the lateral area"),
    (dict(lateral_area=-5.0, wind_lever=Z, theta1=0.3), "lateral_area must be positive"),
    (dict(lateral_area=A, theta1=0.3), "give the wind lever one way"),
    (dict(lateral_area=A, wind_lever=Z, area_centre_height=5.0, theta1=0.3), "give the wind lever one way"),
    (dict(lateral_area=A, wind_lever=Z, theta1=0.3, x1=1.0), "give the roll-back angle one way"),
    (dict(lateral_area=A, wind_lever=Z, x1=1.0, x2=1.0, k=1.0), "needs s .* tables of X1, X2, k and s were not found"),
    (dict(lateral_area=A, wind_lever=Z, theta1=20.0), "looks like degrees"),
    (dict(lateral_area=A, wind_lever=Z, theta1=0.3, downflooding_angle=40.0), "looks like degrees"),
    (dict(lateral_area=A, wind_lever=Z, theta1=0.3, wind_pressure=0.0), "wind_pressure must be positive"),
    (dict(lateral_area=A, wind_lever=Z, x1=1.0, x2=1.0, k=-1.0, s=0.1), "k must be positive"),
])
def test_bad_level1_input_says_what_to_fix(box, kwargs, match):
    with pytest.raises(ValueError, match=match):
        dead_ship_level1(box, kg=KG, draught=T, **kwargs)


def test_a_ship_without_gm_is_refused(box):
    with pytest.raises(ValueError, match="GM = -0.1 m is not positive"):
        weather_criterion(box, kg=T / 2 + B**2 / (12 * T) + 0.1, draught=T, lateral_area=A, wind_lever=Z, theta1=0.3)


# ---------------------------------------------------------------- level 2

DIAGRAM = sr.seaway.ScatterDiagram(hs=[1.0, 3.0], tz=[6.0, 9.0], probability=[[0.4, 0.3], [0.2, 0.1]])
RUN = dict(exposure=60.0, realisations=12, seed=5, n_components=16)
MODEL = sr.RollModel(0.6, zeta=0.04)
FAIL = math.radians(6.0)


@pytest.fixture(scope="module")
def level2():
    return dead_ship_level2(MODEL, DIAGRAM, failure_angle=FAIL, **RUN)


def test_level2_sums_c_by_hand(level2):
    ds = level2.dataset
    direct = sr.seaway.assess(MODEL, DIAGRAM, angles=[FAIL], **RUN)
    k, n = ds.event_count.values, ds.realisations_used.values
    np.testing.assert_array_equal(k, direct.event_count.values[..., 0])
    cs = k / n
    assert 0 < cs.min() < 1 or 0 < cs.max() < 1  # the diagram is not all-or-nothing
    np.testing.assert_allclose(ds.short_term_index.values, cs, rtol=1e-12)
    w = DIAGRAM.probability
    lo = np.where(k > 0, stats.beta.ppf(0.025, k, n - k + 1), 0.0)
    hi = np.where(k < n, stats.beta.ppf(0.975, k + 1, n - k), 1.0)
    C = sum(w[i, j] * cs[i, j] for i in range(2) for j in range(2))
    assert float(ds.dead_ship_index) == pytest.approx(C, rel=1e-12)
    assert float(ds.dead_ship_index_lower) == pytest.approx(float((w * lo).sum()), rel=1e-9)
    assert float(ds.dead_ship_index_upper) == pytest.approx(float((w * hi).sum()), rel=1e-9)
    np.testing.assert_allclose(ds.short_term_contribution.values, w * cs, rtol=1e-12)
    assert level2.outcome == "undetermined" and "missing (no standard file given): R_DS0" in level2.report()
    text = level2.report()
    top = int(np.argmax(w * cs))
    i, j = divmod(top, 2)
    first = next(line for line in text.splitlines() if "sea state Hs" in line)
    assert f"Hs {DIAGRAM.hs[i]:g} m, Tz {DIAGRAM.tz[j]:g} s" in first and f"W C_S {w[i, j] * cs[i, j]:.4g}" in first
    for key in ("dead_ship_level2_exposure", "dead_ship_level2_index", "dead_ship_level2_wind"):
        assert NOT_FOUND[key] in text
    for name, var in ds.variables.items():
        assert var.attrs.get("units") is not None and var.attrs.get("long_name"), name
    for r0, outcome in ((0.99 * C, "vulnerable"), (1.01 * C, "not vulnerable")):
        assert dead_ship_level2(MODEL, DIAGRAM, failure_angle=FAIL, r_ds0=r0, **RUN).outcome == outcome


def test_a_wind_per_sea_state_keeps_each_cells_seed():
    wind = dict(wind_area=800.0, wind_lever=8.0, inertia=2e8, gusts=False)
    speeds = [[0.0, 15.0], [15.0, 30.0]]
    res = dead_ship_level2(MODEL, DIAGRAM, failure_angle=FAIL, wind_speed=speeds, **wind, **RUN)
    assert res.dataset.sea_state_wind_speed.values.tolist() == speeds
    for u in (0.0, 15.0, 30.0):
        w = None if u == 0 else sr.seaway.Wind(speed=u, area=800.0, lever=8.0, gusts=False)
        whole = sr.seaway.assess(MODEL, DIAGRAM, angles=[FAIL], wind=w, inertia=2e8, **RUN)
        cells = np.array(speeds) == u
        np.testing.assert_array_equal(res.dataset.event_count.values[cells], whole.event_count.values[..., 0][cells])
    same = dead_ship_level2(MODEL, DIAGRAM, failure_angle=FAIL, wind_speed=lambda hs, tz: 15.0 * (hs > 2 or tz > 7),
                            **wind, **RUN)
    np.testing.assert_array_equal(same.dataset.sea_state_wind_speed.values, [[0.0, 15.0], [15.0, 15.0]])


def test_a_hull_becomes_a_roll_model_on_its_own_gz(box):
    model, inertia, lines = dead_ship_roll_model(box, kg=KG, zeta=0.05, omega_n=0.5, draught=T)
    gm = T / 2 + B**2 / (12 * T) - KG
    assert model.omega_n == pytest.approx(0.5, rel=1e-12) and model.zeta == pytest.approx(0.05, rel=1e-12)
    assert inertia == pytest.approx(RHO * L * B * T * G * model.restoring.gm / 0.25, rel=1e-12)
    assert model.restoring.gm == pytest.approx(gm, rel=1e-3)
    phi = math.radians(30.0)  # the restoring per unit inertia is omega_n^2 GZ / GM_0
    assert model.restoring_moment(phi) == pytest.approx(0.25 * box_gz(phi) / model.restoring.gm, rel=1e-3)
    via_kxx, _, _ = dead_ship_roll_model(box, kg=KG, zeta=0.05, kxx=4.0, draught=T)
    assert via_kxx.omega_n == pytest.approx(math.sqrt(G * gm) / 4.0, rel=1e-3)


def test_the_assessment_runs_level2_only_where_level1_does_not_clear(box):
    l2 = dict(exposure=30.0, realisations=4, zeta=0.05, omega_n=0.5, n_components=16, wind_speed=20.0)
    clear = assess_dead_ship(box, kg=KG, level1=dict(draught=T, lateral_area=A, wind_lever=Z, theta1=0.3),
                             diagram=DIAGRAM, level2=l2)
    assert [r.criterion for r in clear.results] == ["dead-ship condition, level 1"]
    fail = dict(draught=T, lateral_area=A, wind_lever=Z, theta1=0.3, downflooding_angle=math.radians(10.0))
    both = assess_dead_ship(box, kg=KG, level1=fail, diagram=DIAGRAM, level2=l2)
    assert [r.outcome for r in both.results][0] == "vulnerable" and len(both.results) == 2
    ds2 = both.to_datasets()["dead-ship condition, level 2"]
    assert (ds2.sea_state_wind_speed == 20.0).all()
    assert "A = 500 m^2, Z = 10 m" in both.report()  # level 1's area and lever carried to level 2
    alone = assess_dead_ship(box, kg=KG, level1=fail)
    assert "dead-ship level 2 left out: no scatter diagram" in alone.report()
    with pytest.raises(ValueError, match="needs exposure= .* and realisations="):
        assess_dead_ship(box, kg=KG, level1=fail, diagram=DIAGRAM, level2=dict(zeta=0.05, omega_n=0.5))


@pytest.mark.parametrize("kwargs, match", [
    (dict(wind_area=500.0, wind_lever=8.0), "wind_area and wind_lever need wind_speed"),
    (dict(wind_speed=[10.0, 20.0], wind_area=500.0, wind_lever=8.0, inertia=1e8), "wind_speed has shape"),
    (dict(wind_speed=-3.0, wind_area=500.0, wind_lever=8.0, inertia=1e8), "every wind_speed must be finite"),
    (dict(wind_speed=10.0, wind_lever=8.0, inertia=1e8), "needs the lateral windage area"),
    (dict(wind_speed=10.0, wind_area=500.0, wind_lever=8.0), "needs the total roll inertia"),
    (dict(r_ds0=-0.1), "r_ds0 must be positive"),
    (dict(failure_angle=30.0), "looks like degrees"),
    (dict(kg=3.0), "build the roll model of a hull"),
])
def test_bad_level2_input_says_what_to_fix(kwargs, match):
    with pytest.raises(ValueError, match=match):
        dead_ship_level2(MODEL, DIAGRAM, exposure=10.0, realisations=2, n_components=8, **kwargs)


def test_bad_level2_containers_say_what_to_fix(box):
    with pytest.raises(TypeError, match="diagram must be a shiproll.seaway.ScatterDiagram"):
        dead_ship_level2(MODEL, [[1.0]], exposure=10.0, realisations=2)
    with pytest.raises(ValueError, match="pass kg= \\[m\\], zeta="):
        dead_ship_level2(box, DIAGRAM, exposure=10.0, realisations=2)
    with pytest.raises(ValueError, match="sum to 0.9, not 1"):
        sr.seaway.ScatterDiagram(hs=[1.0, 3.0], tz=[6.0], probability=[[0.5], [0.4]])
