"""HERM sweeps on the package's own model (issue 5): closed-form oracle, inertia, softening branches, failures.

Linear steady state per unit inertia under ``m0 sin(omega t)``:
``A = m0 / hypot(omega_n**2 - omega**2, 2 zeta omega_n omega)``, lag ``atan2(2 zeta omega_n omega, omega_n**2 - omega**2)``.
"""

from __future__ import annotations

import doctest
import math

import numpy as np
import pytest
import xarray as xr

import shiproll as sr
from shiproll.resonance import backbone, herm_sweep, hysteresis, integrator_order_study

WN, ZETA, M0 = 1.38, 0.05, 0.01
LINEAR = sr.RollModel(WN, zeta=ZETA)
OMEGAS = np.round(np.linspace(1.0, 1.76, 9), 12)          # includes omega_n = 1.38 at index 4


def closed_form(w):
    amp = M0 / np.hypot(WN**2 - w**2, 2 * ZETA * WN * w)
    lag = np.degrees(np.arctan2(2 * ZETA * WN * w, WN**2 - w**2))
    return amp, lag


@pytest.fixture(scope="module")
def linear_sweep():
    return herm_sweep(LINEAR, OMEGAS, M0, direction="up", trace_omegas=[WN])


def test_linear_amplitude_and_phase_shift_match_closed_form(linear_sweep):
    ds = linear_sweep
    amp, lag = closed_form(OMEGAS)
    assert ds.steady_state.all() and (ds.status == 0).all()
    np.testing.assert_allclose(ds.roll_amplitude, amp, rtol=1e-4)
    np.testing.assert_allclose(ds.roll_peak_amplitude, amp, rtol=1e-4)
    np.testing.assert_allclose(ds.phase_shift, lag, rtol=1e-4)
    np.testing.assert_allclose(ds.phase_shift_peaks, lag, rtol=1e-4)
    np.testing.assert_allclose(ds.roll_mean, 0.0, atol=1e-4 * amp.min())


def test_phase_shift_crosses_90_at_natural_frequency_and_difference_is_180(linear_sweep):
    ps = linear_sweep.phase_shift
    assert float(ps.sel(omega=WN)) == pytest.approx(90.0, abs=1e-3)
    assert (ps.where(ps.omega < WN, drop=True) < 90).all() and (ps.where(ps.omega > WN, drop=True) > 90).all()
    np.testing.assert_allclose(linear_sweep.phase_difference, 180.0, rtol=1e-4)
    np.testing.assert_allclose(linear_sweep.phase_difference_peaks, 180.0, rtol=1e-4)


def test_damping_and_work_of_the_linear_model(linear_sweep):
    ds = linear_sweep
    np.testing.assert_allclose(ds.equivalent_damping, 2 * ZETA * WN, rtol=1e-4)     # [1/s] per unit inertia
    work = math.pi * 2 * ZETA * WN * OMEGAS * closed_form(OMEGAS)[0] ** 2
    np.testing.assert_allclose(ds.work_per_cycle, work, rtol=2e-4)
    assert ds.equivalent_damping.attrs["units"] == "1/s" and ds.total_inertia.attrs["units"] == "1"


def test_inertia_estimate_recovers_one_per_unit_and_the_physical_inertia(linear_sweep):
    np.testing.assert_allclose(linear_sweep.total_inertia, 1.0, rtol=0.01)
    inertia = 2.5e3                                         # kg m^2
    ds = herm_sweep(LINEAR, OMEGAS[3:6], M0 * inertia, direction="up", inertia=inertia)
    np.testing.assert_allclose(ds.total_inertia, inertia, rtol=0.01)
    np.testing.assert_allclose(ds.roll_amplitude, closed_form(OMEGAS[3:6])[0], rtol=1e-4)
    assert ds.total_inertia.attrs["units"] == "kg m^2" and ds.moment_amplitude.attrs["units"] == "N m"
    np.testing.assert_allclose(ds.equivalent_damping, 2 * ZETA * WN * inertia, rtol=1e-4)   # N m s


def test_inertia_at_peaks_with_dry_friction_and_quadratic_damping():
    model = sr.RollModel.from_capsize_angle(4.2, math.radians(82), zeta=0.14, quadratic_damping=0.05, coulomb=0.84)
    ds = herm_sweep(model, [3.0, 3.9, 5.0], 3.0, direction="up")
    np.testing.assert_allclose(ds.total_inertia, 1.0, rtol=0.01)


def test_every_variable_has_units_and_long_name(linear_sweep):
    for name, var in {**linear_sweep.data_vars, **linear_sweep.coords}.items():
        assert "units" in var.attrs and var.attrs.get("long_name"), name
    assert linear_sweep.phase_shift.attrs["units"] == "deg"


def test_time_traces_are_kept_over_the_analysed_cycles(linear_sweep):
    ds = linear_sweep
    assert ds.sizes["trace_omega"] == 1 and ds.sizes["sample"] == 4 * 200 + 1
    tr = ds.isel(trace_omega=0)
    amp = closed_form(np.array([WN]))[0][0]
    assert float(np.abs(tr.trace_roll_angle).max()) == pytest.approx(amp, rel=1e-3)
    assert float(tr.trace_time[-1]) == pytest.approx(4 * 2 * math.pi / WN)
    np.testing.assert_allclose(tr.trace_moment, M0 * np.sin(WN * tr.trace_time), atol=1e-12)


SOFT = sr.RollModel.from_capsize_angle(1.0, 0.8, zeta=0.05)
SOFT_OMEGAS = np.round(np.linspace(0.75, 1.05, 16), 12)


@pytest.fixture(scope="module")
def softening_sweep():
    return herm_sweep(SOFT, SOFT_OMEGAS, 0.045, direction="both")


def test_softening_sweep_shows_two_branches_and_jumps(softening_sweep):
    ds = softening_sweep
    assert ds.steady_state.all() and (ds.status == 0).all()
    up, down = ds.roll_amplitude.sel(direction="up"), ds.roll_amplitude.sel(direction="down")
    lo, hi = float(ds.hysteresis_low), float(ds.hysteresis_high)
    assert hi - lo >= 0.05                                       # a band several grid steps wide
    band = (ds.omega >= lo) & (ds.omega <= hi)
    assert (down.where(band, drop=True) > 1.5 * up.where(band, drop=True)).all()     # upper vs lower branch
    np.testing.assert_allclose(up.where(~band, drop=True), down.where(~band, drop=True), rtol=1e-3)
    j_up, j_down = float(ds.jump_omega.sel(direction="up")), float(ds.jump_omega.sel(direction="down"))
    assert float(ds.jump_size.sel(direction="up")) > 0.1 and float(ds.jump_size.sel(direction="down")) < -0.1
    assert j_down < j_up < SOFT.omega_n                           # softening: the band lies below omega_n
    # the backbone at the peak amplitude lies between the jump of the sweep down and that of the sweep up
    step = SOFT_OMEGAS[1] - SOFT_OMEGAS[0]
    w_peak = float(backbone(SOFT, [float(ds.roll_peak_amplitude.max())])[0])
    assert j_down - step / 2 < w_peak < j_up - step / 2
    assert hysteresis(SOFT_OMEGAS, up, down)["band"] == (lo, hi)


def test_linear_sweep_both_ways_has_no_hysteresis():
    ds = herm_sweep(LINEAR, OMEGAS[2:7], M0, direction="both")
    assert ds.sizes["direction"] == 2 and np.isnan(ds.hysteresis_low) and np.isnan(ds.jump_omega).all()
    np.testing.assert_allclose(ds.roll_amplitude.sel(direction="up"), ds.roll_amplitude.sel(direction="down"),
                               rtol=1e-5)


def test_several_moments_give_a_moment_dimension_and_linear_scaling():
    ds = herm_sweep(LINEAR, [1.2, 1.38], [0.01, 0.02, 0.04], direction="down")
    assert ds.roll_amplitude.dims == ("moment", "omega") and str(ds.direction.values) == "down"
    ratio = ds.roll_amplitude / ds.roll_amplitude.sel(moment=0.01)
    np.testing.assert_allclose(ratio.values.T, np.tile([1.0, 2.0, 4.0], (2, 1)), rtol=1e-4)
    assert ds.moment.attrs["units"] == "1/s^2"


def test_failures_become_nan_with_a_reason_and_the_sweep_goes_on():
    model = sr.RollModel.from_capsize_angle(1.0, 0.6, zeta=0.05)
    ds = herm_sweep(model, [0.5, 0.9, 1.5], 0.2, direction="up", max_cycles=60)
    status = ds.status.values
    assert (status == 1).any() and (status == 0).any()
    bad = ds.sel(omega=ds.omega[status == 1])
    assert np.isnan(bad.roll_amplitude).all() and all("capsized" in r for r in bad.reason.values)
    assert np.isfinite(ds.roll_amplitude.values[status == 0]).all() and ds.attrs["failed_points"] >= 1


def test_cap_on_cycles_flags_an_unsteady_point():
    ds = herm_sweep(sr.RollModel(1.0, zeta=0.002), [1.0], 0.01, direction="up", max_cycles=8)
    assert not bool(ds.steady_state[0]) and "not steady after 8 cycles" in str(ds.reason.values[0])
    assert np.isfinite(ds.roll_amplitude[0])


def test_a_moment_below_dry_friction_leaves_the_ship_at_rest():
    ds = herm_sweep(sr.RollModel(1.0, zeta=0.1, coulomb=0.5), [1.0], 0.2, direction="up")
    assert float(ds.roll_amplitude[0]) < 1e-12 and np.isnan(ds.phase_shift[0])
    assert "did not roll" in str(ds.reason.values[0])


def test_netcdf_round_trip(tmp_path, softening_sweep):
    path = tmp_path / "sweep.nc"
    softening_sweep.to_netcdf(path, engine="h5netcdf")
    back = xr.open_dataset(path, engine="h5netcdf")
    np.testing.assert_array_equal(back.roll_amplitude, softening_sweep.roll_amplitude)
    assert back.steady_state.dtype == bool and back.phase_shift.attrs["units"] == "deg"


def test_backbone_of_linear_and_duffing_restoring():
    assert backbone(LINEAR, [0.01, 0.5]) == pytest.approx([WN, WN], rel=1e-9)
    c3 = -0.1
    amp = np.array([0.05, 0.1])
    approx = np.sqrt(1.0 + 0.75 * c3 * amp**2)                    # harmonic balance, error O(A^4)
    np.testing.assert_allclose(backbone(sr.RollModel(1.0, restoring={3: c3}), amp), approx, atol=2e-5)
    assert np.isnan(backbone(SOFT, [0.9])[0])                     # beyond the capsize angle 0.8 rad


def test_integrator_shows_its_theoretical_order_on_a_smooth_case():
    model = sr.RollModel(1.0, zeta=0.05, restoring={3: -0.2})
    res = integrator_order_study(model, sr.HarmonicMoment(0.1, 0.9), "final_angle", dt=0.025, t_span=(0.0, 40.0))
    assert res.kind == "monotonic" and res.p == pytest.approx(5.0, abs=0.15)
    assert res.C == pytest.approx(1.0, abs=0.1) and 0 < res.U < 1e-10
    amp = integrator_order_study(model, sr.HarmonicMoment(0.1, 0.9), "roll_amplitude", dt=0.025, t_span=(0.0, 40.0))
    assert amp.p == pytest.approx(5.0, abs=0.3)


@pytest.mark.parametrize("omegas, match", [
    ([1.0, 0.0, 1.2], r"omegas must be positive frequencies in rad/s, got 0"),
    ([1.0, -1.0], r"omegas must be positive"),
    ([1.0, 1.2, 1.1], r"omegas must increase strictly, but omegas\[2\] = 1.1 follows 1.2; pass them sorted"),
    ([1.0, 1.0], r"omegas must increase strictly"),
])
def test_bad_frequencies_are_refused_in_one_sentence(omegas, match):
    with pytest.raises(ValueError, match=match):
        herm_sweep(LINEAR, omegas, M0)


def test_other_bad_input():
    with pytest.raises(ValueError, match=r"direction must be one of \('up', 'down', 'both'\), got 'sideways'"):
        herm_sweep(LINEAR, [1.0], M0, direction="sideways")
    with pytest.raises(ValueError, match=r"cycles must be a whole number >= 1, got 0"):
        herm_sweep(LINEAR, [1.0], M0, cycles=0)
    with pytest.raises(ValueError, match=r"moment must be non-zero, got 0"):
        herm_sweep(LINEAR, [1.0], 0.0)
    with pytest.raises(ValueError, match=r"inertia must be positive"):
        herm_sweep(LINEAR, [1.0], M0, inertia=-1.0)
    with pytest.raises(TypeError, match=r"model must be a shiproll.RollModel or a shiproll.coupled.CoupledModel, "
                                        r"got dict"):
        herm_sweep({}, [1.0], M0)
    with pytest.raises(ValueError, match=r"ratio must be greater than 1, got 0; pass the refinement ratio"):
        integrator_order_study(LINEAR, sr.HarmonicMoment(0.1, 0.9), dt=0.05, ratio=0.0)
    with pytest.raises(ValueError, match=r"quantity must be one of"):
        integrator_order_study(LINEAR, sr.HarmonicMoment(0.1, 0.9), "speed", dt=0.05)


@pytest.mark.parametrize("module", ["sweep", "branches", "convergence", "identify"])
def test_docstring_examples(module):
    import importlib

    mod = importlib.import_module(f"shiproll.resonance.{module}")
    result = doctest.testmod(mod, extraglobs={"np": np}, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert result.failed == 0


def test_plots_return_figures_and_traces_need_kept_traces(linear_sweep, softening_sweep):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from shiproll.plotting import resonance as plots

    figs = [plots.response_curve(softening_sweep, backbone_model=SOFT), plots.phase_curves(softening_sweep),
            plots.inertia_curve(linear_sweep), plots.traces(linear_sweep)]
    assert all(isinstance(f, matplotlib.figure.Figure) for f in figs)
    assert figs[0].axes[0].get_ylabel() == "roll amplitude [deg]"
    with pytest.raises(ValueError, match=r"the sweep has no time traces; run herm_sweep\(\.\.\., trace_omegas="):
        plots.traces(softening_sweep)
    for f in figs:
        plt.close(f)


def test_undamped_sweep_does_not_warn_about_its_own_carried_over_state():
    """An undamped model at resonance rolls past 2 pi; the sweep used to warn "looks like degrees" on every
    block it restarted from its own state (183 warnings in the reported case)."""
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        ds = sr.resonance.herm_sweep(sr.RollModel(1.38), np.linspace(1.3, 1.46, 3), moment=0.1, direction="up",
                                     max_cycles=60)
    assert float(ds.roll_amplitude.max()) > 2 * np.pi  # it did roll that far
    with pytest.warns(UserWarning, match=r"y0\[0\]=20.0 rad looks like degrees"):
        sr.resonance.herm_sweep(sr.RollModel(1.38, zeta=0.05), [1.0], moment=0.01, direction="up", y0=(20.0, 0.0),
                                max_cycles=8)
