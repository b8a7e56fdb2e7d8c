"""Seaway descriptions: bad input gives one clear sentence; sea state periods; the hull's F4 path."""

import math

import numpy as np
import pytest

import shiproll as sr
from shiproll.seaway import DeadShip, SeaState, Wind


def test_a_negative_wave_height_is_refused():
    with pytest.raises(ValueError, match=r"significant wave height hs=-2.0 m is not positive; a wave spectrum cannot "
                                         r"have a negative or zero height"):
        SeaState(hs=-2.0, tp=10.0)


def test_an_exposure_of_zero_is_refused():
    case = DeadShip(sr.RollModel(1.0, zeta=0.1), SeaState(hs=1.0, tp=8.0))
    with pytest.raises(ValueError, match=r"exposure=0.0 s is not positive; an event needs time to happen"):
        sr.seaway.run(case, exposure=0.0, realisations=2)
    ds = sr.seaway.run(case, exposure=10.0, realisations=2, n_components=8, angles=[0.1])
    with pytest.raises(ValueError, match=r"exposure=0.0 s is not positive"):
        sr.seaway.exceedance(ds, exposure=0.0)
    with pytest.raises(ValueError, match=r"exposure=20.0 s is longer than the 10.0 s simulated"):
        sr.seaway.exceedance(ds, exposure=20.0)


def test_a_wind_lever_without_an_area_is_refused():
    with pytest.raises(ValueError, match=r"a wind heeling moment needs the lateral windage area: pass area= in m\^2"):
        Wind(speed=20.0, lever=10.0)
    with pytest.raises(ValueError, match=r"a wind heeling moment needs its lever: pass lever= in m"):
        Wind(speed=20.0, area=500.0)


def test_wind_on_a_plain_model_needs_the_inertia():
    with pytest.raises(ValueError, match=r"a wind moment needs the total roll inertia .* pass inertia= in kg m\^2"):
        DeadShip(sr.RollModel(1.0), SeaState(hs=1.0, tp=8.0), wind=Wind(speed=10.0, area=100.0, lever=5.0))


@pytest.mark.parametrize("kwargs, message", [
    (dict(hs=2.0), r"give exactly one of tp \(peak period\) and tz"),
    (dict(hs=2.0, tp=8.0, tz=6.0), r"give exactly one of tp"),
    (dict(hs=2.0, tp=-8.0), r"the wave period tp=-8.0 s is not positive"),
    (dict(hs=2.0, tp=8.0, gamma=0.5), r"gamma=0.5 is below 1"),
    (dict(hs=2.0, tp=8.0, spectrum="bretschneider"), r"spectrum must be one of"),
])
def test_sea_state_messages(kwargs, message):
    with pytest.raises(ValueError, match=message):
        SeaState(**kwargs)


def test_other_run_inputs():
    case = DeadShip(sr.RollModel(1.0, zeta=0.1), SeaState(hs=1.0, tp=8.0))
    with pytest.raises(ValueError, match=r"they look like degrees"):
        sr.seaway.run(case, exposure=10.0, realisations=1, angles=[10.0, 20.0])
    with pytest.raises(ValueError, match=r"angles must be increasing positive roll angles in rad"):
        sr.seaway.run(case, exposure=10.0, realisations=1, angles=[0.2, 0.1])
    with pytest.raises(TypeError, match=r"case must be a shiproll.seaway.DeadShip"):
        sr.seaway.run(sr.RollModel(1.0), exposure=10.0, realisations=1)
    with pytest.raises(ValueError, match=r"level=1.5 must be a confidence level between 0 and 1"):
        sr.seaway.clopper_pearson(1, 10, level=1.5)


def test_zero_crossing_period_follows_the_spectrum_shape():
    # Pierson-Moskowitz: Tp / Tz = (5 pi / 4)^(1/4) in closed form (spectral moments m0 and m2)
    assert SeaState(hs=3.0, tz=8.0, spectrum="pm").tp == pytest.approx(8.0 * (1.25 * math.pi) ** 0.25, rel=1e-9)
    # JONSWAP gamma 3.3: Tp = 1.286 Tz (the usual rule of thumb), and m0 gives back Hs = 4 sqrt(m0)
    s = SeaState(hs=3.0, tz=8.0)
    assert s.tp / s.tz == pytest.approx(1.286, abs=1e-3)
    w = np.linspace(0.05, 20.0, 200001)
    assert 4.0 * math.sqrt(np.trapezoid(s.density(w), w)) == pytest.approx(3.0, rel=0.01)


def test_realisations_do_not_depend_on_the_batch():
    case = DeadShip(sr.RollModel(1.0, zeta=0.1), SeaState(hs=1.0, tp=8.0))
    a = sr.seaway.run(case, exposure=60.0, realisations=5, seed=9, n_components=16, record=True, batch=2)
    b = sr.seaway.run(case, exposure=60.0, realisations=5, seed=9, n_components=16, record=True, batch=5)
    np.testing.assert_array_equal(a.roll_angle.values, b.roll_angle.values)
    c = sr.seaway.run(case, exposure=60.0, realisations=5, seed=10, n_components=16, record=True)
    assert not np.allclose(a.roll_angle.values, c.roll_angle.values)


def test_the_slope_moment_is_omega_n_squared_times_the_wave_slope():
    """Without a hull: xi = alpha0 omega_n^2 d(eta)/dx of the deep-water wave, k = omega^2 / g."""
    m = sr.RollModel(0.8, zeta=0.05)
    sea = SeaState(hs=2.0, tp=9.0)
    case = DeadShip(m, sea, alpha0=0.7)
    wave_seed, _ = case.seeds(4, 1)[0]
    a, w, eps = sea.components(32, wave_seed)
    t = np.linspace(0.0, 50.0, 11)
    k = w**2 / sr.constants.G  # the package's one gravity
    slope = np.sum(a[:, None] * k[:, None] * np.sin(w[:, None] * t + eps[:, None]), axis=0)
    xi = case.excitation(seed=4, realisation=0, n_components=32)
    np.testing.assert_allclose(xi(t, m), 0.7 * 0.8**2 * slope, atol=1e-12)


class _Hull:
    """A hull roll model reduced to what the wave moment uses: an F4(omega) linear in omega (so that its
    linear interpolation is exact) and I_total."""

    def __init__(self):
        self.model = sr.RollModel(0.9, zeta=0.05)
        self.total_inertia = 3.0e6

    def excitation_moment(self, omegas, heading=math.pi / 2):
        w = np.asarray(omegas, float)
        return 1e5 * ((2.0 * w - 0.5) + 1j * (0.3 - 1.5 * w))


def _f4_moment(f4, inertia, a, w, eps, t):
    """Re(F4 a exp(-i (w t + eps))) / I_total summed over the components: the moment of the waves a cos(w t + eps)."""
    return np.real(f4[:, None] * a[:, None] * np.exp(-1j * (w[:, None] * t + eps[:, None]))).sum(axis=0) / inertia


def test_with_a_hull_the_moment_is_f4_over_the_total_inertia():
    """The waves a cos(w t + eps) at G give Re(F4 a exp(-i (w t + eps))) / I_total, in the seaway and from the hull."""
    from shiproll.hull.rollmodel import HullRollModel

    hull = _Hull()
    case = DeadShip(hull, SeaState(hs=1.0, tp=6.0), n_bem=8)
    wave_seed, _ = case.seeds(2, 1)[0]
    a, w, eps = case.sea.components(40, wave_seed)
    t = np.linspace(0.0, 60.0, 13)
    expected = _f4_moment(hull.excitation_moment(w), hull.total_inertia, a, w, eps, t)
    ours = case.excitation(seed=2, realisation=0, n_components=40)(t, hull.model)
    np.testing.assert_allclose(ours, expected, rtol=1e-9, atol=1e-12 * np.abs(expected).max())
    assert case.total_inertia == hull.total_inertia and case.hull is hull
    # the hull roll model's irregular sea draws the same components for the same seed
    theirs = HullRollModel.irregular_sea(hull, 1.0, 6.0, n_components=40, seed=wave_seed, n_bem=8)(t, hull.model)
    np.testing.assert_allclose(theirs, expected, rtol=1e-9, atol=1e-12 * np.abs(expected).max())


@pytest.mark.slow
def test_with_a_bem_hull_the_moment_is_the_hull_models_own(tmp_path):
    """With the BEM's own F4 at every component frequency, to the interpolation error of 24 frequencies."""
    pytest.importorskip("capytaine")
    from shiproll.hull import Hull
    from shiproll.hull.rollmodel import roll_model

    box = Hull.box(length=10.0, beam=4.0, depth=3.0, draught=1.0, n=(10, 6, 4))
    r = roll_model(box, kg=1.8, kxx=1.5, damping="bem", cache_dir=tmp_path)
    case = DeadShip(r, SeaState(hs=1.0, tp=6.0))
    wave_seed, _ = case.seeds(2, 1)[0]
    a, w, eps = case.sea.components(40, wave_seed)
    t = np.linspace(0.0, 60.0, 13)
    expected = _f4_moment(r.excitation_moment(w), r.total_inertia, a, w, eps, t)
    ours = case.excitation(seed=2, realisation=0, n_components=40)(t, r.model)
    assert np.abs(ours - expected).max() < 0.01 * np.abs(expected).max()


def test_the_tabulated_moment_gives_the_rk4_solution_of_the_harmonic_sum():
    """Nodes at every RK4 stage time: a linear model rolls the same to round-off; with quadratic damping
    (velocity reversals located inside steps, where the table is interpolated) to 1e-4 of the largest roll."""
    sea = SeaState(hs=3.0, tp=9.0)
    for model, tol in ((sr.RollModel(0.7, zeta=0.05), 1e-12), (sr.RollModel(0.7, zeta=0.02, quadratic_damping=0.2), 1e-4)):
        case = DeadShip(model, sea)
        a, b = (sr.seaway.run(case, exposure=400.0, realisations=3, seed=6, n_components=48, record=True,
                              forcing=f).roll_angle.values for f in ("table", "harmonics"))
        assert np.abs(a - b).max() < tol * np.abs(b).max(), np.abs(a - b).max()
    with pytest.raises(ValueError, match=r"forcing must be 'table' .* or 'harmonics'"):
        sr.seaway.run(case, exposure=10.0, realisations=1, forcing="fft")
