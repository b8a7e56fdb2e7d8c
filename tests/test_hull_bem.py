"""Roll radiation and excitation through Capytaine (SPEC 13): exact zeros, Haskind, caching, convergence."""

import math

import numpy as np
import pytest

from shiproll import ShiprollWarning

cpt = pytest.importorskip("capytaine")

from shiproll.hull import Hull, convergence_study, radiation  # noqa: E402
from shiproll.hull.bem import body, haskind_damping  # noqa: E402

OMEGAS = [0.9, 1.6, 2.4]


def test_circle_rolling_about_its_centre_radiates_nothing(tmp_path):
    R = 2.0
    cyl = Hull.cylinder(length=10.0, radius=R, draught=R, n_theta=32, n_length=10)
    box = Hull.box(length=10.0, beam=2 * R, depth=2 * R, draught=R, n=(10, 8, 8))
    # the meshes as given: refinement splits the 32-gon's facets but cannot make it rounder, and the facets'
    # own residual moment (1.3 % of the box's at 2.4 rad/s on the refined mesh) is what it would then resolve
    c = radiation(cyl, OMEGAS, kg=R, refine=False, cache_dir=tmp_path, progress=False)
    b = radiation(box, OMEGAS, kg=R, refine=False, cache_dir=tmp_path, progress=False)
    for name in ("added_inertia", "radiation_damping"):
        assert np.all(np.abs(c[name].values) < 0.01 * np.abs(b[name].values)), name
    assert np.all(np.abs(c.excitation_moment.values) < 0.01 * np.abs(b.excitation_moment.values))
    assert c.added_inertia.attrs["units"] == "kg m^2" and c.radiation_damping.attrs["units"] == "N m s"
    assert c.attrs["panels"] > 0 and c.attrs["lid_panels"] > 0


def test_radiation_damping_agrees_with_haskind_from_the_excitation(tmp_path):
    hull = Hull.box(length=10.0, beam=4.0, depth=3.0, draught=1.0, n=(20, 8, 6))
    heads = np.linspace(0.0, 2 * math.pi, 24, endpoint=False)
    ds = radiation(hull, [1.2, 2.0], kg=2.5, heading=heads, cache_dir=tmp_path, progress=False)
    hk = haskind_damping(ds)
    np.testing.assert_allclose(hk, ds.radiation_damping.values, rtol=0.03)
    # beam seas excite roll more than head seas
    f = ds.excitation_moment_amplitude
    assert np.all(f.sel(wave_heading=math.pi / 2, method="nearest") > f.sel(wave_heading=0.0, method="nearest"))


def test_second_call_reads_the_cache(tmp_path):
    hull = Hull.box(length=8.0, beam=3.0, depth=2.0, draught=1.0, n=(6, 4, 4))
    first = radiation(hull, [1.0, 2.0], kg=1.2, cache_dir=tmp_path, progress=False)
    files = list(tmp_path.glob("roll_*.nc"))
    assert len(files) == 1 and first.attrs["from_cache"] == 0
    again = radiation(hull, [1.0, 2.0], kg=1.2, cache_dir=tmp_path, progress=False)
    assert again.attrs["from_cache"] == 1
    np.testing.assert_array_equal(again.excitation_moment.values, first.excitation_moment.values)
    np.testing.assert_array_equal(again.added_inertia.values, first.added_inertia.values)
    other = radiation(hull, [1.0, 2.0], kg=1.3, cache_dir=tmp_path, progress=False)
    assert other.attrs["from_cache"] == 0 and len(list(tmp_path.glob("roll_*.nc"))) == 2


def test_small_angle_stiffness_equals_capytaine_hydrostatic_stiffness():
    hull = Hull.box(length=10.0, beam=4.0, depth=3.0, draught=1.0, n=(4, 40, 4))
    b, _ = body(hull, kg=0.5, lid=False)
    k_cpt = float(b.compute_hydrostatic_stiffness(rho=1025.0, g=9.81).values.squeeze())
    k_ours = float(hull.hydrostatics(kg=0.5, rho=1025.0, g=9.81).roll_stiffness)
    assert k_cpt == pytest.approx(k_ours, rel=1e-3)
    table = {"x": [0, 20, 40, 60], "beam": [6, 10, 10, 6], "draught": [3, 4, 4, 3], "area": [12, 36, 36, 12]}
    ship = Hull.from_sections(table, depth=7.0, n_girth=48, n_length=20)
    b, _ = body(ship, kg=3.5, lid=False)
    k_cpt = float(b.compute_hydrostatic_stiffness(rho=1025.0, g=9.81).values.squeeze())
    assert k_cpt == pytest.approx(float(ship.hydrostatics(kg=3.5).roll_stiffness), rel=1e-3)


def test_mesh_convergence_study_over_three_meshes(tmp_path, capsys):
    hulls = [Hull.box(length=10.0, beam=4.0, depth=2.0, draught=1.0, n=(4 * k, 2 * k, 2 * k)) for k in (4, 2, 1)]
    with pytest.warns(ShiprollWarning, match="no theoretical order given"):  # one per quantity
        study = convergence_study(hulls, 1.6, kg=1.8, ratio=2.0, cache_dir=tmp_path)
    assert study["panels"][0] > study["panels"][1] > study["panels"][2]
    for name in ("added_inertia", "radiation_damping"):
        res = study[name]
        print(f"{name}: R = {res.R:.4g}, p = {res.p:.4g}, U = {res.U:.4g} ({res.kind})")
        # constant panels: both converge monotonically, near second order on these meshes
        assert res.kind == "monotonic" and 0 < res.R < 1
        assert 1.0 < res.p < 3.0
        assert 0 < res.U < 0.25 * abs(res.s1)
    assert "R = " in capsys.readouterr().out


def test_heading_in_degrees_and_bad_frequencies_are_refused():
    hull = Hull.box(length=8.0, beam=3.0, depth=2.0, draught=1.0, n=(4, 2, 2))
    with pytest.raises(ValueError, match="looks like degrees"):
        radiation(hull, [1.0], kg=1.0, heading=90.0, cache=False)
    with pytest.raises(ValueError, match="omegas must be positive"):
        radiation(hull, [0.0, 1.0], kg=1.0, cache=False)
    with pytest.raises(ValueError, match="repeated frequencies"):
        radiation(hull, [1.0, 1.0], kg=1.0, cache=False)
