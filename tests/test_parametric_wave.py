"""GZ and GM in a longitudinal wave: a wall-sided box against its closed form, calm water as H -> 0."""

import math

import numpy as np
import pytest

from shiproll.hull import Hull
from shiproll.parametric import gz_in_waves
from shiproll.parametric.wave_clip import refine_along_x, wave_integrals

L, B, D, T, KG = 10.0, 4.0, 3.0, 1.0, 1.0


@pytest.fixture(scope="module")
def box():
    return Hull.box(length=L, beam=B, depth=D, n=(4, 2, 2))


@pytest.fixture(scope="module")
def ship():
    # fuller aft than forward, flat-bottomed Lewis-like sections: B moves along the ship with the wave
    table = {"x": [0, 15, 30, 45, 60], "beam": [10, 10, 9, 6, 2], "draught": [4, 4, 4, 3.5, 2],
             "area": [34, 36, 30, 15, 3]}
    return Hull.from_sections(table, depth=6.0)


def _box_gz(phi, H):
    """Wall-sided box in a wave of its own length with a crest (or trough) amidships: each section keeps its
    area, the waterline of a section heeled by phi meets the centre line at T + eta / cos(phi), so
    int T(x)^2 dx = L (T^2 + H^2 / (8 cos^2 phi)) and
    GZ = sin(phi) [T / 2 + H^2 / (16 T cos^2 phi) + B^2 / (12 T) (1 + tan^2(phi) / 2) - KG]."""
    return np.sin(phi) * (T / 2 + H**2 / (16 * T * np.cos(phi) ** 2) + B**2 / (12 * T) * (1 + np.tan(phi) ** 2 / 2) - KG)


@pytest.mark.parametrize("crest", [0.0, L / 2])  # crest amidships, trough amidships
def test_a_wall_sided_box_in_a_wave_matches_the_closed_form(box, crest):
    H = 0.6
    phi = np.radians([5.0, 10.0, 15.0])  # below bilge emergence at the trough: tan(phi) < (T - H / 2) / (B / 2)
    ds = gz_in_waves(box, wave_length=L, wave_height=H, crest_positions=[crest], heel_angles=phi, draught=T, kg=KG)
    gm_calm = T / 2 + B**2 / (12 * T) - KG
    assert float(ds.gm) == pytest.approx(gm_calm, rel=1e-12)
    # upright: KB rises by H^2 / (16 T), the waterplane of a wall-sided box does not change
    assert float(ds.gm_wave[0]) == pytest.approx(gm_calm + H**2 / (16 * T), rel=1e-9)
    assert float(ds.waterplane_inertia_wave[0]) == pytest.approx(B**3 * L / 12, rel=1e-9)
    np.testing.assert_allclose(ds.gz_wave.values[0], _box_gz(phi, H), rtol=2e-6)
    assert np.max(np.abs(ds.trim_wave.values)) < 1e-9 and np.max(np.abs(ds.heave_wave.values)) < 1e-9


def test_a_box_with_the_crest_off_centre_trims_by_the_wave_moment_over_gml(box):
    H = 0.2
    crest = L / 4
    ds = gz_in_waves(box, wave_length=L, wave_height=H, crest_positions=[crest], heel_angles=[0.0], draught=T, kg=KG)
    # small-angle balance: trim = -(B int x eta dx) / (V GML), GML = KB + BML - KG (closed form of the integral)
    k = 2 * math.pi / L
    x = np.linspace(-L / 2, L / 2, 200001)
    moment = B * np.trapezoid(x * (H / 2) * np.cos(k * (x - crest)), x)
    V = L * B * T
    gml = T / 2 + L**2 / (12 * T) - KG
    assert float(ds.trim_wave[0, 0]) == pytest.approx(-moment / (V * gml), rel=0.01)
    assert abs(float(ds.trim_wave[0, 0])) > 0.01


def test_calm_water_is_the_hull_own_gz_and_gm(ship):
    phi = np.radians([10.0, 30.0, 60.0])
    ds = gz_in_waves(ship, wave_length=60.0, wave_height=0.0, crest_positions=[0.0, 20.0], heel_angles=phi, kg=3.0)
    calm = ship.gz(phi, kg=3.0, free_trim=True)
    gm = float(ship.hydrostatics(kg=3.0).gm)
    assert float(ds.gm) == pytest.approx(gm, rel=1e-12)
    np.testing.assert_allclose(ds.gm_wave.values, gm, rtol=1e-9)
    for row in ds.gz_wave.values:
        np.testing.assert_allclose(row, np.interp(phi, calm.angle, calm.gz), rtol=1e-8, atol=1e-9)
    # the balance trims the heeled ship as the calm-water free trim does
    table = ship.gz_table(phi, kg=3.0, free_trim=True)
    np.testing.assert_allclose(ds.trim_wave.values[0], table.trim.values, atol=1e-8)


def test_a_low_wave_tends_to_calm_water(ship):
    out = [gz_in_waves(ship, wave_length=60.0, wave_height=H, crest_positions=[30.0], heel_angles=[math.radians(20)],
                       kg=3.0) for H in (0.0, 1e-4, 1e-3)]  # heights where the second-order term is below 1 %
    d1 = abs(float(out[1].gm_wave[0] - out[0].gm_wave[0]))
    d2 = abs(float(out[2].gm_wave[0] - out[0].gm_wave[0]))
    assert 0 < d1 < d2 and d2 / d1 == pytest.approx(10.0, rel=0.05)  # first order in H for a ship with flare
    assert abs(float(out[1].gz_wave[0, 0] - out[0].gz_wave[0, 0])) < 1e-3 * float(out[0].gz_wave[0, 0])


def test_the_metacentric_gm_in_a_wave_is_the_slope_of_gz():
    # fore-aft symmetric, so a crest amidships leaves it untrimmed: the heel is then about a horizontal axis
    table = {"x": [0, 15, 30, 45, 60], "beam": [4, 9, 10, 9, 4], "draught": [3, 4, 4, 4, 3],
             "area": [9, 30, 36, 30, 9]}
    ship = Hull.from_sections(table, depth=6.0)
    small = 1e-3
    ds = gz_in_waves(ship, wave_length=60.0, wave_height=3.0, crest_positions=[30.0, 0.0], heel_angles=[small],
                     kg=3.0)
    assert np.max(np.abs(ds.trim_wave.values)) < 1e-9
    np.testing.assert_allclose(ds.gz_wave.values[:, 0] / math.sin(small), ds.gm_wave.values, rtol=1e-4)
    # the wave moves GM by far more than that tolerance: less with the crest amidships than in the trough
    assert float(ds.gm_wave[1] - ds.gm_wave[0]) > 5e-3 * float(ds.gm)


def test_a_trimmed_ship_heels_about_its_inclined_axis(ship):
    # with the crest off the middle the ship trims; its heel is about the hull's own, inclined x axis, while
    # KB + I_T / V - KG is the metacentric height for a heel about the horizontal: they part by O(trim^2)
    small = 1e-3
    ds = gz_in_waves(ship, wave_length=60.0, wave_height=2.0, crest_positions=[15.0, 40.0], heel_angles=[small],
                     kg=3.0)
    slope = ds.gz_wave.values[:, 0] / math.sin(small)
    trim = ds.trim_wave.values[:, 0]
    assert np.all(np.abs(trim) > 0.03)
    assert np.all(np.abs(slope / ds.gm_wave.values - 1) < trim**2 + 1e-4)


def test_a_circular_cylinder_in_a_wave_rights_by_r_minus_kg_at_every_crest_position():
    # every section is a circle about the axis and the end caps push along it: the buoyancy passes through
    # the axis whatever the wave, heel and trim, so GZ = -(R - KG) (z_hull . h) exactly (sin(phi) untrimmed)
    from shiproll.hull.hydrostatics import heel_frames

    R, kg = 2.0, 1.2
    cyl = Hull.cylinder(20.0, R, n_theta=128, n_length=4)
    phi = np.radians([5.0, 20.0, 40.0])
    ds = gz_in_waves(cyl, wave_length=20.0, wave_height=1.0, crest_positions=[0.0, 5.0, 12.0], heel_angles=phi,
                     draught=2.5, kg=kg)
    assert abs(float(ds.trim_wave[1, 0])) > 0.04  # the crest off the middle trims it
    for i in range(3):
        _, _, h = heel_frames(phi, ds.trim_wave.values[i])
        np.testing.assert_allclose(ds.gz_wave.values[i], -(R - kg) * h[:, 2], rtol=2e-5)
    assert float(ds.gm_wave[0]) == pytest.approx(R - kg, rel=1e-5)  # untrimmed: the metacentre is the axis


def test_refinement_keeps_the_calm_integrals_exact(box):
    tri = box.triangle_vertices
    fine = refine_along_x(tri, 0.3)
    assert np.ptp(fine[..., 0], axis=1).max() <= 0.3 and len(fine) > len(tri)
    n, t, h = np.array([0.0, 0, 1]), np.array([1.0, 0, 0]), np.array([0.0, 1, 0])
    a, b = (wave_integrals(x, n, t, h, T, 0.0, 1.0, 0.0) for x in (tri, fine))
    for key in ("volume", "area", "area_vv"):
        assert a[key] == pytest.approx(b[key], rel=1e-12)
    assert a["volume"] == pytest.approx(L * B * T, rel=1e-12) and a["centre"][2] == pytest.approx(-T / 2, rel=1e-12)


def test_the_dataset_carries_units(box):
    ds = gz_in_waves(box, wave_length=L, wave_height=0.3, crest_positions=[0.0, 2.5], heel_angles=[0.1], draught=T,
                     kg=KG)
    for name in list(ds.data_vars) + list(ds.coords):
        assert ds[name].attrs["units"] and ds[name].attrs["long_name"], name
    assert ds.gz_wave.dims == ("crest_position", "heel_angle")


@pytest.mark.parametrize("kwargs, match", [
    (dict(wave_height=2.0), "steeper than the breaking limit"),
    (dict(wave_height=-0.1), "wave_height must be zero or positive"),
    (dict(heel_angles=[0.0, 20.0]), "looks like degrees"),
    (dict(kg=None), "needs kg"),
    (dict(wave_length=0.0), "wave_length must be positive"),
])
def test_bad_wave_input_says_what_to_fix(box, kwargs, match):
    args = dict(wave_length=L, wave_height=0.3, crest_positions=[0.0], heel_angles=[0.1], draught=T, kg=KG)
    args.update(kwargs)
    with pytest.raises(ValueError, match=match):
        gz_in_waves(box, **args)


def test_held_trim_balances_the_volume_only(box):
    H, crest = 0.2, L / 4
    held = gz_in_waves(box, wave_length=L, wave_height=H, crest_positions=[crest], heel_angles=[0.2], draught=T,
                       kg=KG, free_trim=False)
    free = gz_in_waves(box, wave_length=L, wave_height=H, crest_positions=[crest], heel_angles=[0.2], draught=T,
                       kg=KG)
    assert float(held.trim_wave[0, 0]) == 0.0 and abs(float(free.trim_wave[0, 0])) > 0.01
    # a wall-sided box keeps its volume with the level unchanged: int eta dx = 0 over a whole wave
    assert abs(float(held.heave_wave[0, 0])) < 1e-9
    assert float(held.gz_wave[0, 0]) != pytest.approx(float(free.gz_wave[0, 0]), rel=1e-4)
