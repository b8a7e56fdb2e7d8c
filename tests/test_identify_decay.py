"""Free-decay identification: recovery from simulated, noisy, quantised records within 2 sigma; stages; messages.

Calibration measured over 30 seeds (benchmarks/bench_identify.py prints it): the z-scores
(fitted - truth) / stderr of omega_n, zeta, a and the offset have standard deviations 0.97-1.10 (0.90-1.18 with
Coulomb friction, 0.99-1.15 with a cubic restoring term), so the reported standard errors are honest.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import shiproll as sr
from shiproll.identify.synthetic import decay_record

TRUTH = sr.RollModel(2.5, zeta=0.01, quadratic_damping=0.1)
OFFSET = 0.002


def zscores(fit, truth, offset=OFFSET):
    out = {n: (fit.params[n] - sr.identify._simfit.model_value(truth, n)) / fit.stderr[n]
           for n in fit.var_names if n in sr.identify._simfit.MODEL_UNITS}
    out["offset"] = (fit.params["offset"] - offset) / fit.stderr["offset"]
    return out


@pytest.fixture(scope="module")
def held():
    t, phi = decay_record(TRUTH, 0.17, release_time=2.003, t_end=40.0, offset=OFFSET, seed=0)
    return t, phi, sr.identify.roll_decay(t, phi)


def test_linear_and_quadratic_damping_recovered_within_two_sigma(held):
    _, _, fit = held
    assert fit.success and fit.var_names[:3] == ["omega_n", "zeta", "quadratic_damping"]
    z = zscores(fit, TRUTH)
    assert all(abs(v) < 2.0 for v in z.values()), z
    assert fit.stderr["quadratic_damping"] < 0.01 * 0.1  # the test fixes a to better than 1 %
    # the residual is the instrument noise: N(0, 5e-5) plus quantisation 8.7e-5 / sqrt(12)
    assert math.sqrt(fit.redchi) == pytest.approx(math.hypot(5e-5, 8.7e-5 / math.sqrt(12)), rel=0.05)
    assert fit.release_kind == "held"
    assert fit.params["release_time"] == pytest.approx(2.003, abs=1e-3)
    assert fit.params["release_angle"] == pytest.approx(0.17, abs=1e-4)


def test_fit_result_is_shaped_like_lmfit(held):
    _, _, fit = held
    n = fit.nvarys
    assert fit.covar.shape == (n, n) and np.allclose(np.diag(fit.correlation), 1.0)
    assert fit.correl[("zeta", "quadratic_damping")] < -0.9  # the two damping parts trade off
    assert fit.chisqr == pytest.approx(float(np.sum(fit.residual**2)))
    assert fit.redchi == pytest.approx(fit.chisqr / (fit.ndata - n))
    assert fit.bic > fit.aic  # ln(ndata) > 2
    text = fit.report()
    assert "[[Variables]]" in text and "quadratic_damping" in text and "+/-" in text and "[[Correlations]]" in text
    d = fit.to_dict()
    assert d["params"]["omega_n"]["units"] == "rad/s" and d["params"]["omega_n"]["stderr"] > 0
    assert fit["omega_n"] == fit.params["omega_n"]
    assert isinstance(fit.model, sr.RollModel) and fit.model.quadratic_damping == fit.params["quadratic_damping"]


def test_equivalent_damping_stage_and_peaks(held):
    _, _, fit = held
    eq = fit.equivalent
    assert eq.params["zeta"] == pytest.approx(0.01, rel=0.05)
    assert eq.params["quadratic_damping"] == pytest.approx(0.1, rel=0.05)
    peaks = fit.peaks
    assert peaks.equivalent_damping_ratio.attrs["units"] == "1" and peaks.roll_amplitude.attrs["units"] == "rad"
    a = peaks.roll_amplitude.values
    assert (np.diff(a) < 0).all() and a[0] == pytest.approx(0.165, abs=0.01)
    # zeta_eq grows with amplitude at the rate (4 / 3 pi) a
    slope = np.polyfit(a, peaks.equivalent_damping_ratio.values, 1)[0]
    assert slope == pytest.approx(4 * 0.1 / (3 * math.pi), rel=0.1)
    assert fit.damped_omega == pytest.approx(2.5 * math.sqrt(1 - 0.012**2), rel=1e-3)


def test_stage_one_alone_and_predict(held):
    t, phi, fit = held
    rough = sr.identify.roll_decay(t, phi, refine=False)
    assert rough.params["omega_n"] == pytest.approx(2.5, rel=1e-3)
    assert rough.params["quadratic_damping"] == pytest.approx(0.1, rel=0.05)
    assert "not refined" in rough.message
    pred = fit.predict(t)
    assert np.sqrt(np.mean((pred - phi) ** 2)) < 1e-4
    assert pred[0] == pytest.approx(fit.offset + fit.release_angle)  # held before the release


def test_coulomb_friction_recovered_within_two_sigma():
    truth = TRUTH.with_params(coulomb=0.01)
    t, phi = decay_record(truth, 0.17, release_time=2.003, t_end=40.0, offset=OFFSET, seed=0)
    fit = sr.identify.roll_decay(t, phi, parts=("linear", "quadratic", "coulomb"))
    z = zscores(fit, truth)
    assert set(z) == {"omega_n", "zeta", "quadratic_damping", "coulomb", "offset"}
    assert all(abs(v) < 2.0 for v in z.values()), z


def test_cubic_restoring_recovered_within_two_sigma():
    truth = TRUTH.with_params(restoring={3: 3.0})
    t, phi = decay_record(truth, 0.17, release_time=2.003, t_end=40.0, offset=OFFSET, seed=0)
    fit = sr.identify.roll_decay(t, phi, restoring="cubic")
    z = zscores(fit, truth)
    assert "restoring_3" in z and all(abs(v) < 2.0 for v in z.values()), z
    assert fit.model.restoring == {3: fit.params["restoring_3"]}


def test_release_at_a_first_peak_after_a_push():
    """The KVLCC2 way: at rest upright, pushed over, let go at the first extremum."""
    t = np.arange(0.0, 30.0, 0.01)
    push = (t >= 1.0) & (t < 2.0)
    phi = np.zeros(t.size)
    phi[push] = -0.17 * np.sin(0.5 * math.pi * (t[push] - 1.0)) ** 2
    free = t >= 2.0
    phi[free] = sr.simulate(TRUTH, y0=(-0.17, 0.0), t_span=(2.0, t[-1]), t_eval=t[free], rtol=1e-11).phi
    phi = sr.identify.synthetic.measured(phi, 5e-5, 8.7e-5, seed=3)
    start = sr.identify.find_release(t, phi)
    assert start.kind == "peak" and start.time == pytest.approx(2.0, abs=0.01)
    assert start.angle == pytest.approx(-0.17, abs=3e-4)
    fit = sr.identify.roll_decay(t, phi, fit_offset=False, offset=0.0)
    assert fit.params["quadratic_damping"] == pytest.approx(0.1, rel=0.03)
    assert fit.params["omega_n"] == pytest.approx(2.5, rel=1e-4)


def test_offset_from_the_tail_of_a_record_that_comes_to_rest():
    t, phi = decay_record(TRUTH.with_params(zeta=0.05), 0.17, t_end=60.0, offset=OFFSET, seed=4)
    start = sr.identify.find_release(t, phi, offset="tail")
    assert start.offset == pytest.approx(OFFSET, abs=5e-5) and start.kind == "held"  # a quantum is 8.7e-5
    assert start.angle == pytest.approx(0.17, abs=1e-4) and 1.99 <= start.time <= 2.02


def test_given_release_time_and_t_end():
    t, phi = decay_record(TRUTH, 0.17, release_time=2.0, t_end=30.0, noise=0.0, quantum=0.0)
    fit = sr.identify.roll_decay(t, phi, release=2.0, t_end=25.0, offset=0.0, fit_offset=False)
    assert fit.release_kind == "given" and fit.t[-1] <= 25.0
    assert fit.params["omega_n"] == pytest.approx(2.5, rel=1e-6)
    assert fit.params["quadratic_damping"] == pytest.approx(0.1, rel=1e-4)


@pytest.mark.parametrize("kwargs, message", [
    (dict(parts=("linear", "viscous")), r"parts=\('linear', 'viscous'\) is not a choice of linear, quadratic, cubic, "
                                        r"coulomb \(each once\); e\.g\. parts=\('linear', 'quadratic'\)"),
    (dict(restoring="quintic"), r"restoring='quintic' is not known; use 'linear' or 'cubic'"),
    (dict(offset="median"), r"offset='median' is not known; use 'peaks', 'tail' or an angle in rad"),
    (dict(release=99.0), r"release=99\.0 s lies outside the record \[0, 9\.99\] s; give a time inside it"),
    (dict(t_end=0.05), r"t_end=0\.05 s leaves 6 samples; give a later t_end"),
])
def test_bad_options_give_one_sentence(kwargs, message):
    t, phi = decay_record(TRUTH, 0.17, t_end=10.0)
    with pytest.raises(ValueError, match=message):
        sr.identify.roll_decay(t, phi, **kwargs)


def test_bad_records_give_one_sentence():
    t = np.arange(0.0, 10.0, 0.01)
    with pytest.raises(ValueError, match=r"t needs at least 20 values, got 0"):
        sr.identify.roll_decay([], [])
    with pytest.raises(ValueError, match=r"t and phi must have the same length, got 1000 and 999; pass matching arrays"):
        sr.identify.roll_decay(t, np.zeros(999))
    back = t.copy()
    back[500] = back[499]
    with pytest.raises(ValueError, match=r"t must increase strictly, but t\[500\]=4\.99 follows t\[499\]=4\.99; sort"):
        sr.identify.roll_decay(back, np.sin(t))
    with pytest.raises(ValueError, match=r"phi is constant, so the record holds no decay"):
        sr.identify.roll_decay(t, np.full(t.size, 0.1))
    with pytest.raises(ValueError, match=r"phi reaches 10 rad, which looks like degrees; pass np\.radians\(phi\)"):
        sr.identify.roll_decay(t, 10.0 * np.cos(2.5 * t))
    nan = np.cos(t)
    nan[3] = np.nan
    with pytest.raises(ValueError, match=r"phi has a non-finite value \(nan\) at index 3"):
        sr.identify.roll_decay(t, nan)
    with pytest.raises(ValueError, match=r"holds 2 peak\(s\) after the release .* needs at least 4; pass a longer record"):
        sr.identify.roll_decay(t[:150], 0.17 * np.cos(2.5 * t[:150]))
    uneven = t + np.where(np.arange(t.size) > 500, 0.005, 0.0)
    with pytest.raises(ValueError, match=r"t is not uniformly sampled .*; resample the record first"):
        sr.identify.roll_decay(uneven, np.cos(t))


@pytest.mark.slow
@pytest.mark.parametrize("case", ["lq", "coulomb", "cubic"])
def test_standard_errors_are_calibrated_over_many_seeds(case):
    truth, kw = {"lq": (TRUTH, {}),
                 "coulomb": (TRUTH.with_params(coulomb=0.01), dict(parts=("linear", "quadratic", "coulomb"))),
                 "cubic": (TRUTH.with_params(restoring={3: 3.0}), dict(restoring="cubic"))}[case]
    z = []
    for seed in range(30):
        t, phi = decay_record(truth, 0.17, release_time=2.003, t_end=40.0, offset=OFFSET, seed=seed)
        z.append(list(zscores(sr.identify.roll_decay(t, phi, **kw), truth).values()))
    z = np.asarray(z)
    assert np.all((z.std(axis=0) > 0.6) & (z.std(axis=0) < 1.5)), z.std(axis=0)
    assert np.mean(np.abs(z) < 2.0) > 0.9
