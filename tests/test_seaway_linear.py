"""Seaway statistics against the closed forms of a linear roll model in a Gaussian sea (issue 10).

The spectral roll variance, Rice's rate of up-crossings and Rayleigh peaks; the realisations run through
:func:`shiproll.seaway.run` (the ensemble engine), the oracles are integrals of the spectrum.
"""

import math

import numpy as np
import pytest
from scipy import stats

import shiproll as sr

MODEL = sr.RollModel(1.0, zeta=0.1)
SEA = sr.seaway.SeaState(hs=2.0, tp=7.0)


def _records(realisations, exposure, seed, model=MODEL, sea=SEA, wind=None, inertia=None, n_components=64):
    case = sr.seaway.DeadShip(model, sea, wind=wind, inertia=inertia)
    ds = sr.seaway.run(case, exposure=exposure, realisations=realisations, seed=seed, record=True,
                       n_components=n_components, angles=[0.5 * math.sqrt(sr.seaway.linear_response(case)["m0"])])
    return case, ds


def _variance_check(realisations, exposure, seed):
    case, ds = _records(realisations, exposure, seed)
    m0 = sr.seaway.linear_response(case)["m0"]
    per = (ds.roll_angle**2).mean("time").values  # variance of each realisation (zero mean)
    return per.mean() / m0, per.std(ddof=1) / math.sqrt(per.size) / m0


def test_roll_variance_is_the_spectral_integral_within_its_standard_error():
    ratio, se = _variance_check(24, 1800.0, seed=11)
    assert se < 0.03  # enough realisations for the statement to mean something
    assert abs(ratio - 1.0) < 3.0 * se + 0.005, (ratio, se)


@pytest.mark.slow
def test_roll_variance_is_the_spectral_integral_within_3_percent():
    ratio, se = _variance_check(160, 3600.0, seed=12)
    assert se < 0.01
    assert abs(ratio - 1.0) < 0.03, (ratio, se)


def test_a_wrong_spectrum_fails_the_variance_check():
    """The check can fail: the same records against the variance of a sea of 10 % more height."""
    case, ds = _records(24, 1800.0, seed=11)
    wrong = sr.seaway.DeadShip(MODEL, sr.seaway.SeaState(hs=2.2, tp=7.0))
    per = (ds.roll_angle**2).mean("time").values
    se = per.std(ddof=1) / math.sqrt(per.size)
    assert abs(per.mean() - sr.seaway.linear_response(wrong)["m0"]) > 3.0 * se


def test_upcrossing_rates_match_rice():
    case, ds = _records(24, 1800.0, seed=21)
    lin = sr.seaway.linear_response(case)
    sigma = math.sqrt(lin["m0"])
    levels = np.array([0.5, 1.0, 1.5, 2.0]) * sigma
    ds2 = sr.seaway.run(case, exposure=1800.0, realisations=24, seed=21, n_components=64, angles=levels)
    total = ds2.upcrossing_count.sum("realisation").values
    expected = sr.seaway.rice_rate(levels, lin["m0"], lin["m2"]) * 24 * 1800.0
    # the counts are Poisson-like (clustered at low levels, hence the 3-sigma band plus 3 %)
    assert np.all(np.abs(total - expected) < 3.0 * np.sqrt(expected) + 0.03 * expected), (total, expected)
    # the fitted rate's exact interval holds Rice's rate
    st = sr.seaway.exceedance(ds2)
    np.testing.assert_allclose(st.upcrossing_rate.values, total / (24 * 1800.0))
    # down-crossings of -a: the same rate by symmetry
    down = ds2.downcrossing_count.sum("realisation").values
    assert np.all(np.abs(down - expected) < 3.0 * np.sqrt(expected) + 0.03 * expected)


def test_peaks_are_rayleigh_distributed():
    """Peaks between zero up-crossings, thinned to every 4th (about 3 correlation times apart), against
    the Rayleigh law of scale sqrt(m0): Kolmogorov-Smirnov at the 1 % level."""
    case, ds = _records(24, 1800.0, seed=31)
    sigma = math.sqrt(sr.seaway.linear_response(case)["m0"])
    pk = np.concatenate([sr.seaway.peaks(r)[::4] for r in ds.roll_angle.values])
    assert pk.size > 1000
    assert stats.kstest(pk, stats.rayleigh(scale=sigma).cdf).pvalue > 0.01
    # and the test has power: a scale 10 % off is rejected
    assert stats.kstest(pk, stats.rayleigh(scale=1.10 * sigma).cdf).pvalue < 0.01


def test_steady_wind_heels_and_gusts_add_their_variance():
    """Mean heel M_w / (I omega_n^2); with gusts the variance of waves plus Davenport gusts."""
    inertia = 1.0e7
    wind = sr.seaway.Wind(speed=20.0, area=800.0, lever=8.0)
    case, ds = _records(16, 1800.0, seed=41, wind=wind, inertia=inertia)
    heel = wind.steady_moment / (inertia * MODEL.omega_n**2)
    x = ds.roll_angle.values
    assert x.mean() == pytest.approx(heel, rel=0.02)
    m0 = sr.seaway.linear_response(case)["m0"]
    waves_only = sr.seaway.linear_response(sr.seaway.DeadShip(MODEL, SEA))["m0"]
    assert m0 > 1.05 * waves_only  # the gusts matter in this case
    per = x.var(axis=1)
    assert per.mean() == pytest.approx(m0, abs=3.0 * per.std(ddof=1) / math.sqrt(per.size) + 0.005 * m0)


def test_gust_components_sample_the_davenport_spectrum():
    wind = sr.seaway.Wind(speed=15.0, area=500.0, lever=6.0, n_components=64)
    var = np.mean([np.sum(wind.gust_components(s)[:, 0] ** 2) / 2 for s in range(200)])
    w = np.geomspace(*sr.seaway.wind.GUST_BAND, 20001)
    assert var == pytest.approx(np.trapezoid(wind.gust_moment_density(w), w), rel=0.02)
    # the speed variance of the Davenport spectrum is about 6 kappa U^2 (Davenport 1961)
    w = np.geomspace(1e-5, 1e4, 40001)
    assert np.trapezoid(sr.seaway.davenport(w, 15.0, kappa=0.003), w) == pytest.approx(6 * 0.003 * 15.0**2, rel=0.01)


def test_upcrossing_rate_is_per_time_at_risk_where_realisations_capsize():
    """A linear ship stopped ("capsized") where it first passes 3 sigma: the up-crossings of 0.5 sigma before
    that, divided by each realisation's time until it stopped, are at Rice's rate of the linear roll; the whole
    exposure as divisor would count the time after a capsize, when nothing can cross."""
    case = sr.seaway.DeadShip(MODEL, SEA)
    lin = sr.seaway.linear_response(case)
    sigma = math.sqrt(lin["m0"])
    level = 0.5 * sigma
    ds = sr.seaway.run(case, exposure=1800.0, realisations=48, seed=5, n_components=64, angles=[level],
                       capsize_angle=3.0 * sigma)
    keep = ds.warmup_capsized.values == 0  # those stopped in the warm-up are left out of the statistics
    n = int(keep.sum())
    cap = np.isfinite(ds.capsize_time.values[keep])
    assert n >= 30 and cap.mean() > 0.5  # most realisations stop well inside the exposure
    st = sr.seaway.exceedance(ds)
    at_risk = float(np.where(cap, ds.capsize_time.values[keep], 1800.0).sum())
    assert float(st.upcrossing_time_at_risk) == pytest.approx(at_risk, rel=1e-12) and at_risk < 0.8 * n * 1800.0
    rice = float(sr.seaway.rice_rate(np.array([level]), lin["m0"], lin["m2"])[0])
    counts = float(ds.upcrossing_count.values[keep].sum())
    # Poisson-like counts: within 3 standard errors plus 5 % of Rice's rate
    assert abs(float(st.upcrossing_rate[0]) - rice) < 3.0 * math.sqrt(counts) / at_risk + 0.05 * rice
    assert float(st.upcrossing_rate[0]) == pytest.approx(counts / at_risk, rel=1e-12)
    assert counts / (n * 1800.0) < 0.8 * rice  # the divisor of the whole exposure misses it
