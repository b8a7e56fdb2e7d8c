"""Largest Lyapunov exponents (variational equations with saltation matrices) and regimes."""

import math

import numpy as np
import pytest

import shiproll as sr
from shiproll import ensemble


def test_linear_damped_oscillator_exponent_is_minus_zeta_omega_n():
    zeta, wn = 0.1, 2.0
    lam = ensemble.lyapunov(sr.RollModel(wn, zeta=zeta), sr.HarmonicMoment(1.0, 1.5), y0=(0.1, 0.0),
                            t_span=(0.0, 400.0))
    assert lam == pytest.approx(-zeta * wn, abs=3e-3)
    assert sr.analysis.lyapunov is ensemble.lyapunov


def _floquet_exponent(model, exc, bar, w, nper=60):
    """Largest exponent of the period-1 orbit from a finite-difference Jacobian of the period map."""
    T = 2 * math.pi / w
    kw = dict(barrier=bar, rtol=1e-12, atol=1e-14)
    r = sr.simulate(model, exc, y0=(0.1, 0.0), t_span=(0, nper * T), t_eval=[nper * T], **kw)
    x = np.array([r.phi[-1], r.dphi[-1]])

    def period_map(y):
        s = sr.simulate(model, exc, y0=y, t_span=(nper * T, (nper + 1) * T), t_eval=[(nper + 1) * T], **kw)
        return np.array([s.phi[-1], s.dphi[-1]])

    assert np.abs(period_map(x) - x).max() < 1e-9
    d = 1e-6
    J = np.column_stack([(period_map(x + e) - period_map(x - e)) / (2 * d) for e in (np.array([d, 0]), np.array([0, d]))])
    return math.log(max(abs(np.linalg.eigvals(J)))) / T


@pytest.mark.parametrize("case", ["impacts", "impacts_velocity_law_friction", "sticking"])
def test_saltation_matrices_reproduce_floquet_multipliers(case):
    """Impacts (constant and velocity-dependent e), friction reversals and sticks: tangent map = Floquet."""
    w = 1.5
    if case == "impacts":
        m, exc, bar = sr.RollModel(2.0, zeta=0.1), sr.HarmonicMoment(3.0, w), sr.Barrier(-0.3, 0.8)
    elif case == "impacts_velocity_law_friction":
        m = sr.RollModel(2.0, zeta=0.05, quadratic_damping=0.1, coulomb=0.3)
        exc, bar = sr.HarmonicMoment(3.0, w), sr.Barrier(-0.3, sr.ExponentialRestitution(-0.2, -0.03))
    else:
        m, exc, bar = sr.RollModel(2.0, zeta=0.1, coulomb=0.7), sr.HarmonicMoment(1.0, w), None
    expected = _floquet_exponent(m, exc, bar, w)
    lam = ensemble.lyapunov(m, exc, bar, y0=(0.1, 0.0), t_span=(0, 400 * 2 * math.pi / w), transient=100)
    assert lam == pytest.approx(expected, rel=2e-3)


def test_regimes_of_trajectories():
    m = sr.RollModel.from_capsize_angle(2.0, 1.2, zeta=0.1)
    exc, bar = sr.HarmonicMoment(0.8, 1.5), sr.Barrier(-0.3, 0.8)
    ds = ensemble.regimes(m, exc, bar, y0=[(0.1, 0.0), (0.9, 3.0)], periods=80)
    names = dict(zip(ds.regime.attrs["flag_values"], ds.regime.attrs["flag_meanings"].split()))
    assert names[int(ds.regime[0])] == "periodic_impact" and int(ds.period[0]) == 1
    assert float(ds.impacts_per_cycle[0]) >= 1
    assert names[int(ds.regime[1])] == "capsize" and np.isfinite(ds.capsize_time[1])
    free = ensemble.regimes(sr.RollModel(2.0, zeta=0.1), sr.HarmonicMoment(1.0, 1.5), y0=[(0.1, 0.0)], periods=80)
    assert int(free.regime[0]) == 0 and int(free.impacts_per_cycle[0]) == 0


def test_regimes_flag_sticking():
    m = sr.RollModel(2.0, zeta=0.1, coulomb=0.7)
    ds = ensemble.regimes(m, sr.HarmonicMoment(1.0, 1.5), y0=[(0.1, 0.0)], periods=80)
    assert int(ds.sticking[0]) == 1 and int(ds.period[0]) == 1


def test_lyapunov_messages():
    m = sr.RollModel.from_capsize_angle(1.0, 1.0)
    with pytest.raises(ValueError, match="capsized"):
        ensemble.lyapunov(m, sr.HarmonicMoment(2.0, 1.0), y0=(0.5, 1.0), t_span=(0, 50))
    with pytest.raises(ValueError, match=r"transient=60.0 s must lie in \[0, 50\)"):
        ensemble.lyapunov(m, None, y0=(0.1, 0.0), t_span=(0, 50), transient=60.0)
    with pytest.raises(ValueError, match="t_span must be"):
        ensemble.lyapunov(m, None, y0=(0.1, 0.0), t_span=(5, 1))
