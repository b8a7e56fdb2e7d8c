"""The transformed (Ivanov / Zhuravlev) formulation against the event-driven one (SPEC 6)."""

import math

import numpy as np
import pytest

import shiproll as sr

CASES = [
    # model kwargs, excitation, barrier angle, e
    (dict(omega_n=1.0, zeta=0.05, restoring={3: -0.1}), sr.HarmonicMoment(0.3, 0.8), -0.15, 0.8),
    (dict(omega_n=1.0, zeta=0.05), sr.HarmonicMoment(0.2, 1.2), -0.1, 0.5),
    (dict(omega_n=4.2, zeta=0.14, quadratic_damping=0.05), sr.WaveExcitation([sr.WaveComponent(0.1, 4.8)]),
     math.radians(-10), 0.73),
    (dict(omega_n=1.0, zeta=0.02, cubic_damping=0.1), sr.HarmonicMoment(0.25, 1.1), -0.2, 1.0),
]


@pytest.mark.parametrize("kw, exc, phib, e", CASES)
def test_ivanov_and_event_agree_over_50_forcing_periods(kw, exc, phib, e):
    model = sr.RollModel(**kw)
    omega = exc.harmonics(model)[0, 1]
    t_end = 50 * 2 * math.pi / omega
    t = np.linspace(0, t_end, 3001)
    barrier = sr.Barrier(phib, e)
    opts = dict(barrier=barrier, y0=(0.0, 0.0), t_span=(0, t_end), t_eval=t, rtol=1e-11, atol=1e-13)
    ev = sr.simulate(model, exc, **opts)
    iv = sr.simulate(model, exc, formulation="ivanov" if e < 1 else "zhuravlev", **opts)
    assert ev.status == iv.status == 0
    assert len(ev.impacts) == len(iv.impacts) > 20
    assert np.max(np.abs(ev.phi - iv.phi)) < 1e-6
    assert np.max(np.abs(ev.dphi - iv.dphi)) < 1e-6
    np.testing.assert_allclose(ev.impacts["time"], iv.impacts["time"], atol=1e-6)
    assert np.all(iv.phi >= phib - 1e-12)


def test_transformed_formulation_with_friction_sticks_like_the_event_one():
    model = sr.RollModel(1.0, zeta=0.05, coulomb=0.05)
    exc = sr.HarmonicMoment(0.3, 0.8)
    opts = dict(barrier=sr.Barrier(-0.15, 0.8), y0=(0.0, 0.0), t_span=(0, 100), t_eval=np.linspace(0, 100, 501),
                rtol=1e-11, atol=1e-13)
    ev = sr.simulate(model, exc, **opts)
    iv = sr.simulate(model, exc, formulation="ivanov", **opts)
    assert len(ev.sticks) == len(iv.sticks) > 0
    assert np.max(np.abs(ev.phi - iv.phi)) < 1e-6


def test_transformed_formulation_stops_cleanly_at_an_accumulation_of_impacts():
    model = sr.RollModel(1e-4)
    res = sr.simulate(model, sr.ConstantMoment(-10.0), barrier=sr.Barrier(-0.2, 0.7), y0=(0.0, 0.0),
                      t_span=(0, 5), formulation="ivanov")
    assert res.status == -4 and not res.success
    assert "formulation='event'" in res.message
    assert res.t_end < 1.2  # it stopped at the accumulation, it did not crawl on


def test_transformed_formulation_refuses_what_it_cannot_do():
    model = sr.RollModel(1.0)
    law = sr.ExponentialRestitution(-0.209, -0.0296)
    with pytest.raises(ValueError, match="needs a constant coefficient of restitution"):
        sr.simulate(model, barrier=sr.Barrier(-0.1, law), y0=(0.1, 0), t_span=(0, 1), formulation="ivanov")
    with pytest.raises(ValueError, match="needs a barrier"):
        sr.simulate(model, y0=(0.1, 0), t_span=(0, 1), formulation="ivanov")
    with pytest.raises(ValueError, match="elastic case e = 1"):
        sr.simulate(model, barrier=sr.Barrier(-0.1, 0.5), y0=(0.1, 0), t_span=(0, 1), formulation="zhuravlev")
    with pytest.raises(ValueError, match="plastic impact"):
        sr.simulate(model, barrier=sr.Barrier(-0.1, 0.0), y0=(0.1, 0), t_span=(0, 1), formulation="ivanov")
    with pytest.raises(ValueError, match="formulation must be one of"):
        sr.simulate(model, y0=(0.1, 0), t_span=(0, 1), formulation="magic")
