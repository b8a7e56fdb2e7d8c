"""A hull's stations are the ship's: lofted stations keep their area, the table's stations go to Ikeda's
method whatever the panel count, and the hydrostatics of a hull from sections converge to the table's."""

from __future__ import annotations

import importlib.util
import math
from pathlib import Path

import numpy as np
import pytest

from shiproll.constants import KNOT

from shiproll.hull import Hull
from shiproll.hull.damping import ikeda
from shiproll.hull.sections import (lewis_is_fair, read_sections, read_table, rounded_area, rounded_panels,
                                    section_contour, stations_between)

ROOT = Path(__file__).resolve().parents[1]
TABLE = ROOT / "tests" / "data" / "kvlcc2-hull" / "sections.csv"
SCALE, LPP, KG, DEPTH = 68.0, 320.0, 18.6, 30.0


def half_area(y, depth):
    """Area between a half-section polygon and the centre plane, by the shoelace formula."""
    yy = np.concatenate([y, [0.0]])
    dd = np.concatenate([depth, [0.0]])  # closed along the waterline back to the centre plane
    return 0.5 * abs(float(np.sum(yy * np.roll(dd, -1) - np.roll(yy, -1) * dd)))


@pytest.mark.parametrize("n", [3, 4, 7, 12, 24, 96])
@pytest.mark.parametrize("radius", [0.1, 0.5, 0.99])
def test_rounded_panels_have_the_exact_area_with_flat_bottom_and_side(n, radius):
    beam, draught = 2.0, 1.0
    y, d = rounded_panels(beam, draught, radius, n)
    assert y.size == n + 1
    assert half_area(y, d) == pytest.approx(0.5 * rounded_area(beam, draught, radius), rel=1e-12)
    assert y[0] == 0.0 and d[0] == draught and y[-1] == 1.0 and d[-1] == 0.0
    # bottom nodes at the draught, side nodes at the half beam, the arc's nodes on one circle
    bottom, side = d == draught, y == 1.0
    arc = ~bottom & ~side
    assert bottom.sum() >= 2 and side.sum() >= 2
    centre = (y[bottom].max(), d[side].max())  # the two tangent points give the arc's centre
    rho = np.hypot(y[arc] - centre[0], d[arc] - centre[1])
    np.testing.assert_allclose(rho, 1.0 - centre[0], rtol=1e-12)
    assert np.all(np.diff(y) >= 0) and np.all(np.diff(d) <= 0)


@pytest.mark.parametrize("beam, draught, sigma", [(2.0, 1.0, math.pi / 4), (10.0, 4.0, 0.9), (41.8, 20.8, 0.49),
                                                  (4.0, 3.0, 0.7)])
@pytest.mark.parametrize("n", [4, 12, 48])
def test_lofted_lewis_stations_have_their_area_inside_their_box(beam, draught, sigma, n):
    assert lewis_is_fair(beam, draught, sigma)
    y, d, form, _ = section_contour(beam, draught, sigma * beam * draught, math.nan, n=n)
    assert form == "lewis"
    assert half_area(y, d) == pytest.approx(0.5 * sigma * beam * draught, rel=1e-10)
    assert d[0] == pytest.approx(draught, rel=1e-12) and y[-1] == pytest.approx(beam / 2, rel=1e-12)
    assert d.max() <= draught and y.max() <= beam / 2


def test_a_radius_that_does_not_give_the_area_is_said_and_the_area_kept():
    table = {"x": [0.0, 10.0], "beam": [4.0, 4.0], "draught": [2.0, 2.0], "area": [7.0, 7.0],
             "bilge_radius": [0.8, 0.8]}
    with pytest.warns(UserWarning, match=r"bilge radii of 2 stations do not give their areas \(x = 0 m: 0.8 m given, "
                                         r"1.526 m from the area"):
        hull = Hull.from_sections(table, depth=3.0, n_girth=12)
    assert float(hull.hydrostatics()["displacement_volume"]) == pytest.approx(70.0, rel=1e-12)
    np.testing.assert_array_equal(hull.sections.bilge_radius, [0.8, 0.8])  # what the table says, for Ikeda


def test_stations_between_keep_the_table_and_interpolate_linearly():
    st = read_table(TABLE)
    fine = stations_between(st, 81)
    assert fine["x"].size == 81
    assert np.all(np.isin(st["x"], fine["x"]))
    np.testing.assert_allclose(fine["area"], np.interp(fine["x"], st["x"], st["area"]), rtol=1e-14)
    # the trapezoidal volume is the same on both sets of stations: the area curve is linear in between
    assert np.trapezoid(fine["area"], fine["x"]) == pytest.approx(np.trapezoid(st["area"], st["x"]), rel=1e-13)


def table_hydrostatics(kg):
    """Volume, KB, BM and GM of the KVLCC2 table, computed from the stations alone: beam, draught and area
    linear between stations, each station's centroid from its exact form (fine contour on the curve), the
    waterplane inertia from the linear beam in closed form. No mesh, no clipping."""
    st = read_table(TABLE)
    T = float(st["draught"].max())
    x, b = st["x"], st["beam"]
    volume = float(np.trapezoid(st["area"], x))
    h = np.diff(x)
    inertia = float(np.sum(h / 48.0 * (b[:-1] + b[1:]) * (b[:-1] ** 2 + b[1:] ** 2)))  # int (B(x)^3 / 12) dx
    fine = stations_between(st, 20 * (x.size - 1) + 1)
    moment = []
    for bi, di, ai, ri in zip(fine["beam"], fine["draught"], fine["area"], fine["bilge_radius"]):
        y, d, _, _ = section_contour(bi, di, ai, ri, n=4000, resample=False)
        dz = d[:-1] - d[1:]
        ym = 0.5 * (y[1:] + y[:-1])
        zc = 0.5 * (d[1:] + d[:-1])
        area = 2.0 * np.sum(ym * dz)
        moment.append(ai * (T - float(np.sum(ym * dz * zc) * 2.0 / area)))  # area times the centroid above the keel
    kb = float(np.trapezoid(moment, fine["x"])) / volume
    bm = inertia / volume
    return volume, kb, bm, kb + bm - kg


def test_hull_from_the_kvlcc2_table_has_the_table_volume_and_gm_at_any_panel_count():
    volume, kb, bm, gm = table_hydrostatics(KG)
    for n_girth in (12, 24, 48):
        hull = Hull.from_sections(TABLE, depth=DEPTH, lpp=LPP, n_girth=n_girth)
        h = hull.hydrostatics(kg=KG)
        assert float(h.displacement_volume) == pytest.approx(volume, rel=5e-4)
        assert float(h.kb) == pytest.approx(kb, rel=5e-4)
        assert float(h.bm) == pytest.approx(bm, rel=5e-4)
        assert float(h.gm) == pytest.approx(gm, rel=2e-3), n_girth


def model_sections():
    return read_sections(TABLE, lpp=LPP).scaled(1.0 / SCALE)


@pytest.mark.parametrize("knots", [0.0, 15.5])
def test_ikeda_on_a_hull_from_the_table_does_not_depend_on_its_panels(knots):
    speed = knots * KNOT / math.sqrt(SCALE)
    kw = dict(kg=KG / SCALE, speed=speed, wave_damping=0.7, rho=1000.0)
    omega, phi = 2.45, math.radians(5.0)
    ref = ikeda(model_sections(), omega, phi, **kw)
    for n_girth in (12, 48):
        hull = Hull.from_sections(model_sections(), depth=DEPTH / SCALE, n_girth=n_girth)
        got = ikeda(hull, omega, phi, **kw)
        for name in ("friction", "eddy", "lift", "wave", "total"):
            assert float(got[name].squeeze()) == pytest.approx(float(ref[name].squeeze()), rel=1e-12), (n_girth, name)
    assert float(ref["eddy"].squeeze()) > 0.0


def load(name):
    spec = importlib.util.spec_from_file_location(name, ROOT / "examples" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_kvlcc2_examples_build_one_and_the_same_ship():
    damping, from_hull, sgisc = load("kvlcc2_damping"), load("kvlcc2_from_hull"), load("kvlcc2_sgisc")
    ref = damping.model_sections()
    for sec in (from_hull.model_hull(12).sections, damping.model_hull("coarse").sections,
                sgisc.ship().sections.scaled(1.0 / SCALE)):
        for field in ("x", "beam", "draught", "area", "bilge_radius", "length"):
            np.testing.assert_allclose(getattr(sec, field), getattr(ref, field), rtol=1e-12, err_msg=field)


def test_a_mesh_cut_has_the_stations_it_was_lofted_through(tmp_path):
    table = {"x": [0.0, 20.0, 40.0], "beam": [10.0, 10.0, 8.0], "draught": [4.0, 4.0, 4.0],
             "area": [38.0, 38.0, 0.75 * 32.0], "bilge_radius": [2.159, 2.159, math.nan]}
    lofted = Hull.from_sections(table, depth=7.0, n_girth=12)
    mesh = Hull.from_mesh((lofted.vertices, lofted.triangles), draught=4.0)
    from shiproll.hull.cuts import cut_sections

    cut = cut_sections(mesh.triangle_vertices, np.array([10.0, 30.0]), 4.0)
    np.testing.assert_allclose(cut.area, [38.0, 0.5 * (38.0 + 24.0)], rtol=1e-6)
    np.testing.assert_allclose(cut.beam, [10.0, 9.0], rtol=1e-9)


def readme_girth_table():
    from _docs import page

    text = page("guide/hull.md")
    rows = {}
    for line in text.split("| n_girth | BEM panels |")[1].splitlines()[2:]:
        if not line.startswith("|"):
            break
        cells = [c.strip().replace(",", "") for c in line.strip("|").split("|")]
        rows[int(cells[0])] = [float(c) for c in cells[1:]]
    return rows


def test_readme_girth_table_hydrostatics():
    """The README's volume and GM against n_girth, recomputed (no BEM needed)."""
    rows = readme_girth_table()
    assert sorted(rows) == [12, 24, 48]
    from shiproll.hull import froude_scale

    for n, row in rows.items():
        hull = Hull.from_sections(model_sections(), depth=DEPTH / SCALE, n_girth=n)
        h = hull.hydrostatics(kg=KG / SCALE, rho=1000.0)
        assert hull.n_bem_panels == row[0]
        assert froude_scale(float(h.displacement_volume), "volume", SCALE) == pytest.approx(row[1], abs=0.5)
        assert froude_scale(float(h.gm), "length", SCALE) == pytest.approx(row[2], abs=5e-5)


@pytest.mark.slow
def test_readme_girth_table_roll_model(tmp_path):
    """The README's roll model against n_girth (BEM at 748-2332 panels: minutes)."""
    spec = importlib.util.spec_from_file_location("bench_hull", ROOT / "benchmarks" / "bench_hull.py")
    bench = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(bench)
    rows = readme_girth_table()
    for got in bench.girth_rows(sorted(rows), cache_dir=tmp_path):
        want = rows[got["n_girth"]]
        z = got[0.0]
        assert [got["omega_n"], z["friction"], z["eddy"], z["wave"], z["total"], got[15.5]["total"]] == pytest.approx(
            want[3:], rel=2e-3)
    # Ikeda's own components hardly move with the panels (only through omega_n); the BEM's wave part converges
    assert abs(rows[12][5] / rows[48][5] - 1) < 0.01 and abs(rows[12][4] / rows[48][4] - 1) < 0.01
    assert abs(rows[24][6] / rows[48][6] - 1) < 0.01
