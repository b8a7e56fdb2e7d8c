"""Invariants of the impact law, as property tests: energy never grows at an impact with e <= 1."""

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

import shiproll as sr

laws = st.one_of(
    st.floats(0.0, 1.0).map(sr.ConstantRestitution),
    st.tuples(st.floats(-1.0, 0.0), st.floats(-0.5, 0.0)).map(lambda z: sr.ExponentialRestitution(*z)),
    st.tuples(st.floats(0.0, 1.0), st.floats(0.0, 0.5), st.integers(0, 2**31)).map(
        lambda p: sr.RandomRestitution(p[0], p[1], p[2])),
)


@settings(max_examples=40, deadline=None)
@given(law=laws, phib_deg=st.floats(-40, -5), amp=st.floats(0.5, 6.0), omega=st.floats(3.0, 6.0))
def test_kinetic_energy_never_grows_at_an_impact(law, phib_deg, amp, omega):
    model = sr.RollModel.from_capsize_angle(4.2, math.radians(82), zeta=0.1, coulomb=0.1)
    res = sr.simulate(model, sr.HarmonicMoment(amp, omega), barrier=sr.Barrier(math.radians(phib_deg), law),
                      y0=(0.0, 0.0), t_span=(0, 20))
    assert res.status in (0, 1)
    vb, va = res.impacts["velocity_before"], res.impacts["velocity_after"]
    assert np.all(vb < 0) and np.all(va >= 0)
    assert np.all(va <= -vb * (1 + 1e-12))
    assert np.all(res.phi >= math.radians(phib_deg) - 1e-12)


def test_random_restitution_is_reproducible_and_scatters_around_its_law():
    law = sr.RandomRestitution(0.73, 0.05, seed=7)
    e = law.sample(np.ones(4000))
    assert np.all((e >= 0) & (e <= 1))
    assert abs(e.mean() - 0.73) < 0.005 and abs(e.std() - 0.05) < 0.005
    np.testing.assert_array_equal(e, sr.RandomRestitution(0.73, 0.05, seed=7).sample(np.ones(4000)))
    assert not np.array_equal(e, sr.RandomRestitution(0.73, 0.05, seed=8).sample(np.ones(4000)))
    # a simulation draws impact k's e from (seed, k): the same run twice is identical
    model = sr.RollModel(4.2, zeta=0.14)
    opts = dict(barrier=sr.Barrier(math.radians(-10), law), y0=(0.0, 0.0), t_span=(0, 10))
    r1 = sr.simulate(model, sr.HarmonicMoment(3.0, 4.8), **opts)
    r2 = sr.simulate(model, sr.HarmonicMoment(3.0, 4.8), **opts)
    np.testing.assert_array_equal(r1.impacts["velocity_after"], r2.impacts["velocity_after"])
    ratio = -r1.impacts["velocity_after"] / r1.impacts["velocity_before"]
    np.testing.assert_allclose(ratio, law.sample(-r1.impacts["velocity_before"]), rtol=1e-12)


def test_exponential_and_tabulated_laws():
    law = sr.ExponentialRestitution(-0.209, -0.0296)
    v = np.array([0.0, 0.5, 1.0, 3.0])
    np.testing.assert_allclose(law(v), np.exp(-0.209 * v - 0.0296 * v**2))
    tab = sr.TabulatedRestitution([0.0, 1.0, 2.0], [0.9, 0.7, 0.6])
    np.testing.assert_allclose(tab([0.5, 1.5, 5.0]), [0.8, 0.65, 0.6])
