"""RollModel.from_hull (SPEC 13): inertia with A44 at omega_n, GZ restoring, BEM damping, waves; KVLCC2."""

import math
from pathlib import Path

import numpy as np
import pytest

from shiproll import ShiprollWarning

import shiproll as sr
from shiproll.hull import Hull, froude_scale
from shiproll.hull.damping import split_damping
from shiproll.hull.rollmodel import roll_model

cpt = pytest.importorskip("capytaine")

DATA = Path(__file__).parent / "data"


@pytest.fixture(scope="module")
def cache(tmp_path_factory):
    return tmp_path_factory.mktemp("bem")


@pytest.fixture(scope="module")
def box():
    return Hull.box(length=10.0, beam=4.0, depth=3.0, draught=1.0, n=(10, 6, 4))


def test_from_hull_solves_inertia_and_frequency_together(box, cache):
    r = roll_model(box, kg=1.8, kxx=1.5, damping="bem", cache_dir=cache)
    m = r.model
    assert isinstance(m, sr.RollModel) and m.omega_n == pytest.approx(r.omega_n)
    # independent BEM call at the natural frequency found
    bem = sr.hull.radiation(box, [r.omega_n], kg=1.8, excitation=False, cache=False, progress=False)
    a44 = float(bem.added_inertia[0])
    mass = float(box.hydrostatics(kg=1.8).displacement)
    i_dry = mass * 1.5**2
    assert r.dry_inertia == pytest.approx(i_dry)
    assert r.omega_n**2 * (i_dry + a44) == pytest.approx(mass * 9.81 * r.gm, rel=1e-4)
    assert r.added_inertia == pytest.approx(a44, rel=1e-3)
    # restoring from the GZ curve: slope GM, scale Delta g / I_total, zeta from the wave damping
    assert m.restoring.gm == pytest.approx(r.gm, rel=1e-3)
    phi = math.radians(20.0)  # a node of the GZ table
    gz = float(box.gz_table([phi], kg=1.8).gz[0])
    assert float(m.restoring_moment(phi)) == pytest.approx(mass * 9.81 * gz / r.total_inertia, rel=1e-9)
    assert m.zeta == pytest.approx(float(bem.radiation_damping[0]) / (2 * r.total_inertia * r.omega_n), rel=1e-3)
    assert m.quadratic_damping == 0.0
    same = sr.RollModel.from_hull(box, kg=1.8, inertia=i_dry, damping="bem", cache_dir=cache)
    assert same.omega_n == pytest.approx(m.omega_n, rel=1e-12)
    assert "natural frequency" in r.report()


def test_regular_wave_and_spectrum_moments_per_unit_inertia(box, cache):
    r = roll_model(box, kg=1.8, kxx=1.5, damping="bem", cache_dir=cache)
    w = 1.3
    f4 = sr.hull.radiation(box, [w], kg=1.8, cache_dir=cache, progress=False).excitation_moment.values[0, 0]
    xi = r.regular_wave(0.5, w)
    assert xi.amplitude == pytest.approx(0.5 * abs(f4) / r.total_inertia, rel=1e-12)
    # the moment is Re(F4 a exp(-i w t)) / I_total
    t = np.linspace(0.0, 5.0, 7)
    np.testing.assert_allclose(xi(t), np.real(0.5 * f4 * np.exp(-1j * w * t)) / r.total_inertia, atol=1e-12 * xi.amplitude)
    sea = r.irregular_sea(1.0, 6.0, n_components=40, n_bem=8)
    h = sea.harmonics()
    assert h.shape == (40, 3) and np.all(h[:, 0] > 0)
    ref = sr.IrregularSea(1.0, 6.0, n_components=40).components()
    np.testing.assert_allclose(h[:, 1], [c.omega for c in ref])


def test_kvlcc2_natural_frequency_from_the_section_table(cache):
    """The model of the KVLCC2 (scale 1:68) built from its stations and loading condition alone."""
    lam = 68.0
    raw = np.genfromtxt(DATA / "kvlcc2-hull" / "sections.csv", delimiter=";", names=True)
    table = {"x": raw["x"] / lam, "beam": raw["b"] / lam, "draught": raw["t"] / lam, "area": raw["area"] / lam**2}
    hull = Hull.from_sections(table, depth=30.0 / lam, lpp=320.0 / lam, n_girth=10)
    r = roll_model(hull, kg=18.6 / lam, kxx=23.2 / lam, damping="bem", rho=1000.0, cache_dir=cache)
    # the measured natural frequency, identified here from the bundled decay record of run 21337
    from shiproll.io import read_record

    ds = read_record(DATA / "kvlcc2" / "model_test_21337_roll_24-44s.csv", columns={"roll_angle": "phi"})
    with pytest.warns(ShiprollWarning, match="the residual is structured, not noise"):
        measured = sr.identify.roll_decay(ds.time.values, ds.roll_angle.values).params["omega_n"]
    print(f"KVLCC2 omega_n predicted {r.omega_n:.4f} rad/s, measured {measured:.4f} rad/s, "
          f"error {100 * (r.omega_n / measured - 1):+.2f} %; GM {froude_scale(r.gm, 'length', lam):.3f} m full scale, "
          f"A44 / I_dry {r.added_inertia / r.dry_inertia:.3f}")
    assert r.omega_n == pytest.approx(measured, rel=0.02)
    # the table's hydrostatics agree with the loading condition of the README
    assert froude_scale(r.gm, "length", lam) == pytest.approx(5.73, rel=0.03)
    assert froude_scale(float(r.hydrostatics.displacement_volume), "volume", lam) == pytest.approx(312653, rel=0.02)


def test_split_into_linear_and_quadratic_damping():
    w = 2.0
    phi = np.radians(np.linspace(2, 15, 8))
    b1, b2 = 3.0, 40.0
    be = b1 + 8 / (3 * math.pi) * w * phi * b2
    got = split_damping(w, phi, be)
    assert got == pytest.approx((b1, b2), rel=1e-10)


def test_froude_scaling_round_trip():
    assert froude_scale(2.469, "frequency", 68.0) == pytest.approx(2.469 / math.sqrt(68))
    i = froude_scale(100.0, "inertia", 68.0, rho_model=1000.0, rho_ship=1025.0)
    assert i == pytest.approx(100.0 * 1.025 * 68**5)
    assert froude_scale(i, "inertia", 68.0, to="model", rho_model=1000.0, rho_ship=1025.0) == pytest.approx(100.0)
    with pytest.raises(ValueError, match="kind='speed' is not known"):
        froude_scale(1.0, "speed", 68.0)


# ------------------------------------------------------------------ bad input
def test_speed_that_looks_like_knots_is_refused(box, cache):
    with pytest.raises(ValueError, match=r"Froude number of 1\.\d+ .* if it is in knots, pass speed=5\.14"):
        roll_model(box, kg=1.8, kxx=1.5, speed=10.0, damping="bem", cache_dir=cache)


def test_negative_bilge_keel_breadth_is_refused(box, cache):
    with pytest.raises(ValueError, match="bilge keel breadth=-0.2 m is negative"):
        roll_model(box, kg=1.8, kxx=1.5, bilge_keels={"breadth": -0.2, "length": 4.0}, cache_dir=cache)


def test_negative_gm_and_double_inertia_are_refused(box, cache):
    with pytest.raises(ValueError, match=r"GM = -.* is not positive at KG = 2 m"), pytest.warns(UserWarning, match="lolls"):
        roll_model(box, kg=2.0, kxx=1.5, damping="bem", cache_dir=cache)
    with pytest.raises(ValueError, match="exactly one of kxx"):
        roll_model(box, kg=1.8, kxx=1.5, inertia=10.0, damping="bem", cache_dir=cache)
    with pytest.raises(ValueError, match="looks like degrees"):
        roll_model(box, kg=1.8, kxx=1.5, amplitude=(2, 15), damping="bem", cache_dir=cache)


def test_eddy_variant_is_chosen_by_name_or_object(box, cache):
    from shiproll.hull.damping import CYLINDER_FIT, ikeda

    plain = roll_model(box, kg=1.8, kxx=1.5, cache_dir=cache)
    refit = roll_model(box, kg=1.8, kxx=1.5, cache_dir=cache, eddy_variant="cylinder-fit")
    assert refit.omega_n == pytest.approx(plain.omega_n, rel=1e-12)  # damping only
    direct = ikeda(box, refit.omega_n, refit.amplitude, kg=1.8, wave_damping=refit.wave_damping,
                   eddy_variant=CYLINDER_FIT)
    np.testing.assert_allclose(refit.damping["eddy"].values, direct["eddy"].values, rtol=1e-12)
    assert not np.allclose(refit.damping["eddy"].values, plain.damping["eddy"].values, rtol=1e-3)
    same = roll_model(box, kg=1.8, kxx=1.5, cache_dir=cache, eddy_variant=CYLINDER_FIT)
    assert same.linear_damping == refit.linear_damping
    with pytest.raises(ValueError, match="eddy_variant='f3' is not known; use 'ikeda', 'cylinder-fit'"):
        roll_model(box, kg=1.8, kxx=1.5, cache_dir=cache, eddy_variant="f3")
    with pytest.raises(ValueError, match="eddy_variant belongs to Ikeda's method"):
        roll_model(box, kg=1.8, kxx=1.5, cache_dir=cache, damping="bem", eddy_variant="cylinder-fit")
