"""Restoring from a capsize angle (exact, errors propagated) and from a GZ table (polynomial fit, within 2 sigma)."""

from __future__ import annotations

import math

import numpy as np
import pytest

import shiproll as sr


def test_capsize_restoring_matches_the_model_constructor_and_vanishes_there():
    fit = sr.identify.restoring_from_capsize(4.2, math.radians(82), zeta=0.14, coulomb=0.84)
    ref = sr.RollModel.from_capsize_angle(4.2, math.radians(82), zeta=0.14, coulomb=0.84)
    assert fit.model == ref
    assert fit.params["restoring_3"] == ref.restoring[3] and fit.params["restoring_5"] == ref.restoring[5]
    assert fit.model.restoring_moment(math.radians(82)) == pytest.approx(0.0, abs=1e-9)
    assert fit.stderr["restoring_3"] == 0.0  # nothing uncertain given
    assert "(derived)" in fit.report()


def test_capsize_errors_propagate_like_monte_carlo():
    w, sw, phic, sp = 4.2, 0.02, math.radians(82), math.radians(1.5)
    fit = sr.identify.restoring_from_capsize(w, phic, omega_n_stderr=sw, capsize_angle_stderr=sp)
    rng = np.random.default_rng(7)
    draws = [sr.RollModel.from_capsize_angle(a, b).restoring for a, b in
             zip(rng.normal(w, sw, 4000), rng.normal(phic, sp, 4000))]
    for k in (3, 5):
        mc = np.std([d[k] for d in draws])
        assert fit.stderr[f"restoring_{k}"] == pytest.approx(mc, rel=0.06)
    assert "+/- 0.02 [rad/s] (given)" in fit.report()


def test_gz_polynomial_recovered_within_two_sigma_and_gives_the_model():
    rng = np.random.default_rng(0)
    ang = np.radians(np.arange(0.0, 61.0, 2.5))
    truth = {1: 2.0, 3: -1.2, 5: 0.2}
    gz = sum(c * ang**k for k, c in truth.items()) + rng.normal(0.0, 0.002, ang.size)
    fit = sr.identify.restoring_from_gz(ang, gz, scale=4.0, zeta=0.05)
    for k, c in truth.items():
        assert abs(fit.params[f"gz_{k}"] - c) < 2.0 * fit.stderr[f"gz_{k}"], k
    assert math.sqrt(fit.redchi) == pytest.approx(0.002, rel=0.35)
    m = fit.model
    assert m.omega_n == pytest.approx(math.sqrt(4.0 * fit.params["gz_1"])) and m.zeta == 0.05
    np.testing.assert_allclose(m.restoring_moment(ang), 4.0 * (fit.params["gz_1"] * ang + fit.params["gz_3"] * ang**3
                                                              + fit.params["gz_5"] * ang**5), rtol=1e-12)
    assert fit.stderr["omega_n"] == pytest.approx(0.5 * m.omega_n * fit.stderr["gz_1"] / fit.params["gz_1"])
    assert fit.units["gz_3"] == "m/rad^3" and fit.units["restoring_3"] == "1/(s^2 rad^2)"
    assert fit.derived == ("omega_n", "restoring_3", "restoring_5")


def test_gz_without_scale_has_no_model_and_max_angle_limits_the_rows():
    ang = np.radians(np.arange(0.0, 91.0, 5.0))
    gz = 2.0 * ang - 1.2 * ang**3
    fit = sr.identify.restoring_from_gz(ang, gz, powers=(1, 3), max_angle=math.radians(40))
    assert fit.model is None and fit.ndata == 9
    assert fit.params["gz_1"] == pytest.approx(2.0) and fit.params["gz_3"] == pytest.approx(-1.2)


def test_restoring_bad_input():
    ang = np.radians([0.0, 10.0, 20.0, 30.0])
    with pytest.raises(ValueError, match=r"capsize_angle=82\.0 rad must lie between 0 and pi \(it looks like degrees"):
        sr.identify.restoring_from_capsize(4.2, 82.0)
    with pytest.raises(ValueError, match=r"omega_n_stderr must be zero or positive, got -1\.0; pass a value >= 0"):
        sr.identify.restoring_from_capsize(4.2, 1.4, omega_n_stderr=-1.0)
    with pytest.raises(ValueError, match=r"powers=\(3, 5\) must include 1 \(the slope GM\)"):
        sr.identify.restoring_from_gz(ang, ang, powers=(3, 5))
    with pytest.raises(ValueError, match=r"angle reaches 30 rad, which looks like degrees; pass np\.radians\(angle\)"):
        sr.identify.restoring_from_gz(np.degrees(ang), ang)
    with pytest.raises(ValueError, match=r"the table has 4 rows for 5 powers; give more rows than fitted powers"):
        sr.identify.restoring_from_gz(ang, ang, powers=(1, 2, 3, 4, 5))
    with pytest.raises(ValueError, match=r"angle and gz need the same length, got 4 and 3; pass matching tables"):
        sr.identify.restoring_from_gz(ang, ang[:3])
    with pytest.raises(ValueError, match=r"gz_1=-1 m/rad is not positive, so the ship is unstable upright"):
        sr.identify.restoring_from_gz(ang, -ang, powers=(1,), scale=2.0)
