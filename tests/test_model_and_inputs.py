"""Model, excitation and barrier objects: values, constructors and the messages of bad input."""

import math
import warnings

import numpy as np
import pytest

import shiproll as sr


def test_capsize_angle_restoring_vanishes_at_phic_and_pi():
    m = sr.RollModel.from_capsize_angle(4.2, math.radians(82))
    assert m.restoring_moment(math.radians(82)) == pytest.approx(0, abs=1e-10)
    assert m.restoring_moment(math.pi) == pytest.approx(0, abs=1e-9)
    assert m.vanishing_angle == pytest.approx(math.radians(82))
    assert m.vanishing_angle_port == pytest.approx(-math.radians(82))
    # slope at the origin is omega_n^2
    h = 1e-6
    assert (m.restoring_moment(h) - m.restoring_moment(-h)) / (2 * h) == pytest.approx(4.2**2, rel=1e-8)


def test_gz_curve_is_antisymmetric_monotone_cubic_with_its_vanishing_angle():
    ang = np.radians([0, 10, 20, 30, 40, 50, 60, 70])
    gz = np.array([0, 0.17, 0.33, 0.42, 0.40, 0.30, 0.15, -0.02])
    curve = sr.GZCurve(ang, gz, scale=50.0)
    m = sr.RollModel(math.sqrt(50 * curve.gm), restoring=curve)
    np.testing.assert_allclose(m.restoring_moment(ang), 50 * gz, atol=1e-12)
    np.testing.assert_allclose(m.restoring_moment(-ang), -50 * gz, atol=1e-12)
    # monotone cubic: no overshoot between table points
    fine = np.linspace(0, ang[3], 200)
    assert np.all(np.diff(m.restoring_moment(fine)) >= -1e-12)
    assert math.radians(60) < m.vanishing_angle < math.radians(70)
    assert m.restoring_moment(m.vanishing_angle) == pytest.approx(0, abs=1e-9)
    # potential: derivative of the potential is the restoring
    x = np.linspace(-1.0, 1.3, 7)
    dV = (m.potential(x + 1e-6) - m.potential(x - 1e-6)) / 2e-6
    np.testing.assert_allclose(dV, m.restoring_moment(x), rtol=1e-6, atol=1e-6)


def test_from_physical_converts_units():
    disp, inertia, gm = 312653.0 / 68**3 * 1000, 5.0, 5.73 / 68
    m = sr.RollModel.from_physical(displacement=disp, inertia=inertia, gm=gm, linear_damping=0.4,
                                   quadratic_damping=0.2, friction_moment=0.1, g=9.81)
    assert m.omega_n == pytest.approx(math.sqrt(disp * 9.81 * gm / inertia))
    assert m.linear_damping == pytest.approx(0.4 / inertia)
    assert m.quadratic_damping == pytest.approx(0.2 / inertia)
    assert m.coulomb == pytest.approx(0.1 / inertia)
    gzm = sr.RollModel.from_physical(displacement=disp, inertia=inertia,
                                     gz=(np.radians([0, 10, 20, 40, 60]), [0, 0.015, 0.028, 0.03, 0.0]), g=9.81)
    assert gzm.restoring_moment(math.radians(10)) == pytest.approx(disp * 9.81 * 0.015 / inertia)
    with pytest.raises(ValueError, match="exactly one of gm and gz"):
        sr.RollModel.from_physical(displacement=1.0, inertia=1.0)


def test_wave_slope_model_matches_spec_formula():
    comps = [sr.WaveComponent(0.05, 4.8, 0.2), sr.WaveComponent.from_motor_speed(2.6, 0.02, 1.0)]
    assert comps[1].omega == 5.2
    exc = sr.WaveExcitation(comps, alpha0=0.8, omega_n=4.2, g=9.81)
    t = np.linspace(0, 3, 17)
    lam = [2 * math.pi * 9.81 / c.omega**2 for c in comps]
    expected = sum(0.8 * 4.2**2 * math.pi * c.amplitude / L * np.cos(c.omega * t + c.phase) for c, L in zip(comps, lam))
    np.testing.assert_allclose(exc(t), expected, rtol=1e-12, atol=1e-14)
    # omega_n taken from the model when not given
    model = sr.RollModel(4.2)
    np.testing.assert_allclose(sr.WaveExcitation(comps, alpha0=0.8, g=9.81)(t, model), expected, rtol=1e-12)
    with pytest.raises(ValueError, match="needs omega_n"):
        sr.WaveExcitation(comps)(t)


def test_excitations_add_and_tables_interpolate():
    tab = sr.TabulatedExcitation([0.0, 1.0, 2.0], [0.0, 2.0, 0.0])
    exc = tab + sr.ConstantMoment(0.5) + sr.HarmonicMoment(1.0, 2.0)
    t = np.array([0.5, 1.5, 3.0])
    np.testing.assert_allclose(exc(t), np.array([1.0, 1.0, 0.0]) + 0.5 + np.sin(2 * t))


def test_wave_record_through_the_slope_model_equals_the_components():
    t = np.arange(0, 40.96, 0.01)
    w = 2 * math.pi * 25 / 40.96  # an exact FFT bin
    eta = 0.04 * np.cos(w * t + 0.3)
    tab = sr.TabulatedExcitation.from_wave_record(t, eta, omega_n=4.2)
    ref = sr.WaveExcitation([sr.WaveComponent(0.04, w, 0.3)], omega_n=4.2)(t)
    np.testing.assert_allclose(tab.values, ref, atol=1e-10)


def test_irregular_sea_is_seeded_and_has_its_significant_height():
    sea = sr.IrregularSea(hs=0.1, tp=1.4, seed=3, n_components=400)
    comps = sea.components()
    m0 = sum(0.5 * c.amplitude**2 for c in comps)
    assert 4 * math.sqrt(m0) == pytest.approx(0.1, rel=0.05)  # most of the energy lies in [0.5, 3] wp
    assert [c.phase for c in comps] == [c.phase for c in sr.IrregularSea(hs=0.1, tp=1.4, seed=3, n_components=400).components()]
    assert comps[0].phase != sr.IrregularSea(hs=0.1, tp=1.4, seed=4, n_components=400).components()[0].phase
    pm = sr.IrregularSea(hs=0.1, tp=1.4, spectrum="pm").components()
    assert 4 * math.sqrt(sum(0.5 * c.amplitude**2 for c in pm)) == pytest.approx(0.1, rel=0.05)
    res = sr.simulate(sr.RollModel(4.2, zeta=0.1), sea, y0=(0, 0), t_span=(0, 20))
    assert res.status == 0


# ------------------------------------------------------------------------------------- bad input
@pytest.mark.parametrize("omega_n", [0.0, -1.0])
def test_non_positive_omega_n(omega_n):
    with pytest.raises(ValueError, match=r"omega_n must be positive, got .*pass a value > 0"):
        sr.RollModel(omega_n)


@pytest.mark.parametrize("bad", [math.nan, math.inf])
def test_nan_and_inf_are_refused(bad):
    with pytest.raises(ValueError, match="must be finite"):
        sr.RollModel(1.0, zeta=bad)
    with pytest.raises(ValueError, match="y0 has a non-finite value"):
        sr.simulate(sr.RollModel(1.0), y0=(bad, 0.0), t_span=(0, 1))
    with pytest.raises(ValueError, match="must be finite"):
        sr.HarmonicMoment(bad, 1.0)


@pytest.mark.parametrize("e", [-0.1, 1.2])
def test_restitution_outside_unit_interval(e):
    with pytest.raises(ValueError, match=r"must lie in \[0, 1\]"):
        sr.Barrier(-0.2, e)


def test_initial_state_beyond_the_barrier():
    with pytest.raises(ValueError, match="lies beyond the barrier .* start on the free side"):
        sr.simulate(sr.RollModel(1.0), barrier=sr.Barrier(-0.2, 0.7), y0=(-0.3, 0.0), t_span=(0, 1))


def test_initial_state_beyond_the_capsize_angle():
    m = sr.RollModel.from_capsize_angle(1.0, 1.0)
    with pytest.raises(ValueError, match="beyond the capsize angle"):
        sr.simulate(m, y0=(1.2, 0.0), t_span=(0, 1))


def test_angles_that_look_like_degrees_warn():
    with pytest.warns(UserWarning, match="looks like degrees"):
        sr.Barrier(-20.0, 0.7)
    with pytest.warns(UserWarning, match="looks like degrees"):
        sr.simulate(sr.RollModel(1.0), y0=(15.0, 0.0), t_span=(0, 0.1), capsize_angle=False)
    with pytest.raises(ValueError, match="looks like degrees"):
        sr.RollModel.from_capsize_angle(4.2, 82.0)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        sr.Barrier(math.radians(-20), 0.7)


def test_other_messages():
    with pytest.raises(ValueError, match="t_span must be"):
        sr.simulate(sr.RollModel(1.0), y0=(0.1, 0.0), t_span=(1, 0))
    with pytest.raises(ValueError, match="t_eval must lie within"):
        sr.simulate(sr.RollModel(1.0), y0=(0.1, 0.0), t_span=(0, 1), t_eval=[0, 2])
    with pytest.raises(TypeError, match="model must be a shiproll.RollModel"):
        sr.simulate("ship", y0=(0.1, 0.0), t_span=(0, 1))
    with pytest.raises(ValueError, match="restoring power 1 is not allowed"):
        sr.RollModel(1.0, restoring={1: 2.0})
    with pytest.raises(ValueError, match="z1=0.1 must be <= 0"):
        sr.ExponentialRestitution(0.1)
    with pytest.raises(ValueError, match="must increase strictly"):
        sr.TabulatedExcitation([0, 2, 1], [0, 0, 0])


def test_variable_metadata_table_has_no_repeated_names():
    import ast
    import collections

    from shiproll import _metadata

    tree = ast.parse(open(_metadata.__file__).read())
    table = next(n for n in ast.walk(tree) if isinstance(n, ast.Dict))
    counts = collections.Counter(k.value for k in table.keys)
    assert [k for k, c in counts.items() if c > 1] == []
    for name, (long_name, units) in _metadata.VARIABLES.items():
        assert long_name, name
