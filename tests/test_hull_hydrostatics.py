"""Hydrostatics and large-angle GZ of shiproll.hull against closed forms (SPEC 13)."""

import math

import numpy as np
import pytest

from shiproll.hull import Hull
from shiproll.hull.sections import lewis_coefficients


# ------------------------------------------------------------------ box barge, closed form
def _shoelace(poly):
    y, z = np.asarray(poly).T
    y1, z1 = np.roll(y, -1), np.roll(z, -1)
    cr = y * z1 - y1 * z
    a = cr.sum() / 2
    return a, (np.sum((y + y1) * cr) / (6 * a), np.sum((z + z1) * cr) / (6 * a))


def box_gz(phi, B, D, T, KG):
    """Closed-form GZ of a box barge heeled to starboard at constant displacement, 0 <= phi < 90 deg.

    The submerged section is a trapezoid, a pentagon (deck edge in), a triangle (bilge out) or a
    quadrilateral (both); each case's waterline height h0 on the centre line solves the area B T in
    closed form, and the centroid of the resulting polygon is exact.
    """
    b = B / 2
    t = math.tan(phi)
    if phi == 0:
        return 0.0
    cands = []
    # 1 trapezoid
    h0 = T
    if h0 - b * t >= 0 and h0 + b * t <= D:
        cands.append([(-b, 0), (b, 0), (b, h0 - b * t), (-b, h0 + b * t)])
    # 2 pentagon: deck edge immersed, bilge dry; w = h_s - D solves w^2 - 2tBw - 2tB(D - bt - T) = 0
    disc = (t * B) ** 2 + 2 * t * B * (D - b * t - T)
    if disc >= 0:
        w = t * B - math.sqrt(disc)
        h0 = w + D - b * t
        if w > 0 and h0 - b * t >= 0:
            yd = (h0 - D) / t
            cands.append([(-b, 0), (b, 0), (b, h0 - b * t), (yd, D), (-b, D)])
    # 3 triangle: bilge out, deck dry: h_s^2 / (2t) = BT
    hs_ = math.sqrt(2 * t * B * T)
    if hs_ <= D and hs_ / t <= B:
        cands.append([(-b, 0), (-b + hs_ / t, 0), (-b, hs_)])
    # 4 quadrilateral: both
    h0 = (B * T / D - b) * t + D / 2
    if h0 - b * t < 0 and h0 + b * t > D:
        cands.append([(-b, 0), (h0 / t, 0), ((h0 - D) / t, D), (-b, D)])
    assert len(cands) == 1, (math.degrees(phi), len(cands))
    area, (yb, zb) = _shoelace(cands[0])
    assert area == pytest.approx(B * T, rel=1e-12)
    return (0 - yb) * math.cos(phi) - (KG - zb) * math.sin(phi)


@pytest.mark.parametrize("T,KG", [(1.0, 1.2), (2.2, 1.5), (0.4, 0.9)])
def test_box_gz_matches_closed_form_through_deck_edge_immersion(T, KG):
    B, D = 4.0, 3.0
    hull = Hull.box(length=12.0, beam=B, depth=D, n=(3, 4, 3))
    phi = np.radians(np.arange(0.0, 90.0, 1.0))
    curve = hull.gz(phi, draught=T, kg=KG)
    ref = np.array([box_gz(p, B, D, T, KG) for p in phi])
    # the cases cover deck-edge immersion and bilge emergence within this range
    deck_edge = math.atan((D - T) / (B / 2))
    assert phi.max() > deck_edge + 0.3
    np.testing.assert_allclose(curve.gz[: phi.size], ref, atol=1e-9, rtol=0)


def test_box_wall_sided_formula_below_deck_edge():
    B, D, T, KG = 6.0, 4.0, 2.0, 2.0
    hull = Hull.box(length=20.0, beam=B, depth=D)
    h = hull.hydrostatics(draught=T, kg=KG)
    gm, bm = float(h.gm), float(h.bm)
    assert bm == pytest.approx(B**2 / (12 * T), rel=1e-12)
    assert float(h.kb) == pytest.approx(T / 2, rel=1e-12)
    edge = min(math.atan((D - T) / (B / 2)), math.atan(T / (B / 2)))
    phi = np.linspace(0.0, edge * 0.999, 15)
    curve = hull.gz(phi, draught=T, kg=KG)
    np.testing.assert_allclose(curve.gz, np.sin(phi) * (gm + bm * np.tan(phi) ** 2 / 2), atol=1e-11)


def test_box_upright_hydrostatics_and_draught_from_displacement():
    hull = Hull.box(length=10.0, beam=4.0, depth=3.0, n=(5, 4, 3))
    rho = 1025.0
    h = hull.hydrostatics(displacement=rho * 10 * 4 * 1.3, kg=1.0, rho=rho)
    assert float(h.draught) == pytest.approx(1.3, rel=1e-12)
    assert float(h.waterplane_area) == pytest.approx(40.0, rel=1e-12)
    assert float(h.waterplane_inertia_longitudinal) == pytest.approx(4 * 10**3 / 12, rel=1e-12)
    assert float(h.lcf) == pytest.approx(0.0, abs=1e-12)
    assert h.gm.attrs["units"] == "m" and "metacentric" in h.gm.attrs["long_name"]


def test_gz_at_180_degrees_of_a_box_is_zero_and_the_vanishing_angle_exists():
    hull = Hull.box(length=10.0, beam=4.0, depth=3.0)
    curve = hull.gz(draught=1.0, kg=1.4)
    assert abs(curve.gz[-1]) < 1e-12
    assert 0 < curve.vanishing_angle < math.pi


# ------------------------------------------------------------------ cylinder
def test_cylinder_with_g_at_centre_has_no_righting_arm():
    R = 2.0
    hull = Hull.cylinder(length=8.0, radius=R, n_theta=720, n_length=2)
    phi = np.radians(np.arange(0.0, 181.0, 15.0))
    for T in (0.7 * R, R, 1.4 * R):
        curve = hull.gz(phi, draught=T, kg=R)
        assert np.max(np.abs(curve.gz)) < 1e-5 * R


# ------------------------------------------------------------------ Lewis section
def _lewis_exact(B, T, sigma, n=64):
    """Area and centroid depth of a Lewis section by Gauss-Legendre on the analytic contour (exact for its trig polynomials)."""
    M, a1, a3 = lewis_coefficients(B, T, sigma)
    u, w = np.polynomial.legendre.leggauss(n)
    th = (u + 1) * math.pi / 4
    w = w * math.pi / 4
    y = M * ((1 + a1) * np.sin(th) - a3 * np.sin(3 * th))
    d = M * ((1 - a1) * np.cos(th) + a3 * np.cos(3 * th))
    dd = M * (-(1 - a1) * np.sin(th) - 3 * a3 * np.sin(3 * th))
    area = 2 * np.sum(w * y * -dd)
    moment = 2 * np.sum(w * y * d * -dd)
    return area, moment / area


@pytest.mark.parametrize("sigma", [0.6, 0.8, 0.9])
def test_lewis_section_displacement_and_kb(sigma):
    B, T, L = 10.0, 4.0, 30.0
    area, depth_c = _lewis_exact(B, T, sigma)
    assert area == pytest.approx(sigma * B * T, rel=1e-12)  # the Lewis area formula
    table = {"x": [0.0, L / 2, L], "beam": [B] * 3, "draught": [T] * 3, "area": [sigma * B * T] * 3}
    hull = Hull.from_sections(table, depth=8.0, n_girth=400, form="lewis")
    h = hull.hydrostatics(kg=3.0, rho=1000.0)
    assert float(h.displacement_volume) == pytest.approx(L * sigma * B * T, rel=2e-5)
    assert float(h.kb) == pytest.approx(T - depth_c, rel=2e-5)
    assert set(hull.sections.form) == {"lewis"}


def test_rounded_sections_keep_the_area_where_lewis_folds():
    B, T = 58.0, 20.8
    sigma = 0.998
    table = {"x": [0.0, 10.0], "beam": [B, B], "draught": [T, T], "area": [sigma * B * T] * 2}
    hull = Hull.from_sections(table, depth=30.0)
    s = hull.sections
    assert s.form == ("rounded", "rounded")
    np.testing.assert_allclose(s.area, sigma * B * T, rtol=1e-12)  # the table's own stations
    assert np.all(np.isnan(s.bilge_radius))  # the table gives none; Ikeda's rule finds the one of the area
    from shiproll.hull.damping.sections import bilge_radius

    assert np.all(bilge_radius(s) < 3.0)
    # the mesh has the same section: cut it
    from shiproll.hull.cuts import cut_sections

    cut = cut_sections(hull.triangle_vertices, np.array([5.0]), T)
    assert cut.area[0] == pytest.approx(s.area[0], rel=1e-9)
    assert cut.beam[0] == pytest.approx(B, rel=1e-9) and cut.draught[0] == pytest.approx(T, rel=1e-9)


# ------------------------------------------------------------------ bad input
def test_gm_below_zero_warns_with_the_loll_angle():
    hull = Hull.box(length=10.0, beam=4.0, depth=3.0)
    with pytest.warns(UserWarning, match=r"GM = -.* is negative .* lolls to \d+\.\d deg"):
        h = hull.hydrostatics(draught=1.0, kg=2.0)
    loll = float(h.loll_angle)
    # wall-sided box: GZ = 0 at tan^2(phi) = -2 GM / BM
    gm, bm = float(h.gm), float(h.bm)
    assert loll == pytest.approx(math.atan(math.sqrt(-2 * gm / bm)), abs=math.radians(0.2))
    with pytest.warns(UserWarning, match="lolls to"):
        hull.gz(draught=1.0, kg=2.0)


def test_draught_above_depth_is_refused():
    hull = Hull.box(length=10.0, beam=4.0, depth=3.0)
    with pytest.raises(ValueError, match=r"draught=3.5 m is at or above the depth of the hull \(3 m"):
        hull.hydrostatics(draught=3.5, kg=1.0)
    with pytest.raises(ValueError, match="more than the whole hull holds"):
        hull.hydrostatics(displacement=1025.0 * 200, kg=1.0)


def test_heel_in_degrees_is_refused():
    hull = Hull.box(length=10.0, beam=4.0, depth=3.0)
    with pytest.raises(ValueError, match="looks like degrees"):
        hull.gz([0, 10, 20], draught=1.0, kg=1.0)


def test_compiled_integrals_match_the_numpy_reference():
    from shiproll.hull.clipping import submerged_integrals, submerged_sums

    table = {"x": [0, 20, 40, 60], "beam": [6, 10, 10, 6], "draught": [3, 4, 4, 3], "area": [12, 36, 36, 12]}
    hull = Hull.from_sections(table, depth=7.0)
    phi = np.radians([0.0, 7.0, 33.0, 95.0, 150.0])
    n = np.stack([np.zeros_like(phi), np.sin(phi), np.cos(phi)], axis=1)
    d = np.array([4.0, 3.8, 3.0, 1.0, -2.0])
    a = submerged_integrals(hull.triangle_vertices, n, d, n * d[:, None])
    b = submerged_sums(hull.triangle_vertices, n, d, n * d[:, None])
    for key in a:
        np.testing.assert_allclose(b[key], a[key], rtol=1e-10, atol=1e-9, err_msg=key)
    assert np.all(a["volume"] > 0)


def test_free_trim_keeps_b_below_g_and_the_volume():
    # a hull fuller aft than forward: heeling moves B along the ship, so a free hull trims
    table = {"x": [0, 15, 30, 45, 60], "beam": [10, 10, 9, 6, 2], "draught": [4, 4, 4, 3.5, 2],
             "area": [34, 36, 30, 15, 3]}
    hull = Hull.from_sections(table, depth=6.0)
    phi = np.radians([0.0, 20.0, 45.0, 70.0, 110.0])
    held = hull.gz_table(phi, kg=3.0)
    free = hull.gz_table(phi, kg=3.0, free_trim=True)
    from shiproll.hull.hydrostatics import heel_frames

    lcb = float(hull.hydrostatics().lcb)
    _, t, _ = heel_frames(phi, free.trim.values)
    from shiproll.hull.hydrostatics import gz_values

    out = gz_values(hull.triangle_vertices, phi, float(hull.hydrostatics().displacement_volume), 3.0, free_trim=True)
    lever = np.einsum("kj,kj->k", out["centre"] - np.array([lcb, 0.0, 3.0]), t)
    assert np.max(np.abs(lever)) < 1e-9
    np.testing.assert_allclose(free.volume.values, held.volume.values, rtol=1e-12)
    assert abs(free.trim.values[0]) < 1e-9 and np.max(np.abs(free.trim.values)) > 1e-3
    assert np.max(np.abs(free.gz.values - held.gz.values)) > 1e-4


def test_a_lewis_form_near_unit_area_coefficient_dips_below_the_keel_and_says_so():
    table = {"x": [0.0, 10.0], "beam": [58.0, 58.0], "draught": [20.8, 20.8], "area": [0.998 * 58 * 20.8] * 2}
    with pytest.warns(UserWarning, match=r"dip .* m below the keel .* use form='auto' or give bilge radii"):
        hull = Hull.from_sections(table, depth=30.0, form="lewis")
    assert hull.draught > 20.8  # the waterline stays where the table has it, above the lowered keel


def test_heel_angles_in_degrees_are_refused_in_one_sentence():
    from shiproll.hull import Hull
    from shiproll.parametric import gz_in_waves

    box = Hull.box(length=10.0, beam=4.0, depth=3.0, draught=1.0, n=(4, 4, 4))
    with pytest.raises(ValueError, match=r"heel angles must lie in \[0, pi\] rad, got 0 .. 30 \(it looks like degrees"):
        box.gz([0.0, 30.0], kg=1.4)
    with pytest.raises(ValueError, match=r"heel_angles must lie in \[0, pi\] rad, got -0.1 .. 0.2$"):
        gz_in_waves(box, wave_length=10.0, wave_height=0.2, crest_positions=[0.0], heel_angles=[-0.1, 0.2], kg=1.4)
