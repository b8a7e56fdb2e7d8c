"""HERM signal primitives and external records (SPEC section 9) against a linear oscillator in closed form.

Steady state of ``I phi'' + B phi' + C phi = M0 sin(omega t)``:
``phi = A sin(omega t - lag)``, ``A = M0 / hypot(C - I omega**2, B omega)``, ``lag = atan2(B omega, C - I omega**2)``.
"""

from __future__ import annotations

import math
import re

import numpy as np
import pytest
import xarray as xr

from shiproll.resonance import (
    dominant_omega,
    equivalent_damping,
    fundamental,
    herm_record,
    inertia_at_peaks,
    peak_lag,
    peaks,
    phase_difference,
    phase_shift,
    read_herm_csv,
    work_per_cycle,
)

I, B, C, M0 = 2.0, 0.3, 5.0, 1.5                       # kg m^2, N m s, N m / rad, N m
OMEGA_N = math.sqrt(C / I)
OMEGAS = {"under": 0.8, "at": OMEGA_N, "over": 2.4}


def oscillator(omega, cycles=8, per_cycle=100, t0=0.37):
    """Closed-form steady state sampled ``per_cycle`` times per period, starting off the sample grid."""
    amp = M0 / math.hypot(C - I * omega**2, B * omega)
    lag = math.atan2(B * omega, C - I * omega**2)
    t = t0 + np.linspace(0.0, cycles * 2.0 * math.pi / omega, cycles * per_cycle + 1)
    phase = omega * t - lag
    return dict(t=t, moment=M0 * np.sin(omega * t), roll=amp * np.sin(phase), dphi=amp * omega * np.cos(phase),
                acceleration=-amp * omega**2 * np.sin(phase), amp=amp, lag=lag)


def test_fundamental_recovers_amplitude_phase_mean():
    t = np.linspace(0.0, 12.0, 601)
    fit = fundamental(t, 0.2 + 1.5 * np.sin(1.3 * t - 2.0) + 0.0 * t, 1.3)
    assert fit.amplitude == pytest.approx(1.5, rel=1e-12)
    assert fit.phase == pytest.approx(-2.0, abs=1e-12)
    assert fit.mean == pytest.approx(0.2, abs=1e-12)
    assert fit.rms < 1e-12


@pytest.mark.parametrize("regime", OMEGAS)
def test_phase_shift_matches_closed_form(regime):
    w = OMEGAS[regime]
    r = oscillator(w)
    lag_deg = math.degrees(r["lag"])
    assert phase_shift(r["t"], r["moment"], r["roll"], w) == pytest.approx(lag_deg, abs=1e-6)
    expected_side = {"under": -1.0, "at": 0.0, "over": 1.0}[regime]   # below, at, above 90 deg
    assert np.sign(round(lag_deg - 90.0, 9)) == expected_side
    # peaks are sampling limited: 100 samples per period with parabolic interpolation
    assert peak_lag(r["t"], r["moment"], r["roll"], w) == pytest.approx(lag_deg, abs=0.01)


@pytest.mark.parametrize("regime", OMEGAS)
def test_phase_difference_is_180_for_a_harmonic(regime):
    w = OMEGAS[regime]
    r = oscillator(w)
    assert phase_difference(r["t"], r["roll"], r["acceleration"], w) == pytest.approx(180.0, abs=1e-6)
    assert peak_lag(r["t"], r["roll"], r["acceleration"], w) == pytest.approx(180.0, abs=0.01)


def test_phase_lags_are_wrapped_to_0_360():
    t = np.linspace(0.0, 40.0, 8001)
    lead = np.sin(2.0 * t)
    for lag in (-0.3, 0.0, 3.0, 6.0):
        expected = math.degrees(lag) % 360.0
        got = phase_shift(t, lead, np.sin(2.0 * t - lag), 2.0)
        assert 0.0 <= got < 360.0
        assert min(abs(got - expected), 360.0 - abs(got - expected)) < 1e-6
        got = peak_lag(t, lead, np.sin(2.0 * t - lag), 2.0)
        assert 0.0 <= got < 360.0
        assert min(abs(got - expected), 360.0 - abs(got - expected)) < 0.01


def test_peaks_interpolate_between_samples():
    t = np.linspace(0.0, 10.0, 201)                  # peaks of sin(pi t + 0.1) fall between samples
    times, index = peaks(t, np.sin(np.pi * t + 0.1), omega=np.pi)
    expected = (0.5 - 0.1 / np.pi) + 2.0 * np.arange(5)
    assert times == pytest.approx(expected, abs=1e-4)
    assert np.all(np.abs(t[index] - times) <= 0.5 * (t[1] - t[0]))
    times_min, _ = peaks(t, np.sin(np.pi * t + 0.1), minima=True)
    assert times_min == pytest.approx(expected[:5] + 1.0, abs=1e-4)


@pytest.mark.parametrize("regime", OMEGAS)
def test_inertia_at_peaks_recovers_inertia(regime):
    w = OMEGAS[regime]
    r = oscillator(w)
    est = inertia_at_peaks(r["t"], r["moment"], C * r["roll"], r["acceleration"], r["roll"])
    assert est.mean == pytest.approx(I, rel=1e-3)
    assert est.values == pytest.approx(np.full(est.values.size, I), rel=1e-3)
    assert est.values.size >= 14 and np.all(np.diff(est.times) > 0)
    est = inertia_at_peaks(r["t"], r["moment"], lambda phi: C * phi, r["acceleration"], r["roll"], omega=w)
    assert est.mean == pytest.approx(I, rel=1e-3)


@pytest.mark.parametrize("regime", OMEGAS)
def test_work_per_cycle_and_equivalent_damping(regime):
    w = OMEGAS[regime]
    r = oscillator(w)
    expected = math.pi * B * w * r["amp"] ** 2
    assert work_per_cycle(r["t"], r["moment"], r["dphi"], w) == pytest.approx(expected, rel=1e-4)
    assert work_per_cycle(r["t"], r["moment"], r["dphi"], w, cycles=3) == pytest.approx(expected, rel=1e-4)
    assert equivalent_damping(expected, r["amp"], w) == pytest.approx(B, rel=1e-12)


def test_dominant_omega_uniform_and_nonuniform():
    t = np.linspace(0.0, 50.0, 2001)
    assert dominant_omega(t, 3.0 + np.sin(1.38 * t)) == pytest.approx(1.38, rel=1e-8)
    rng = np.random.default_rng(7)
    t = np.sort(rng.uniform(0.0, 50.0, 3000))
    assert dominant_omega(t, np.sin(1.38 * t)) == pytest.approx(1.38, rel=1e-3)


def test_herm_record_from_arrays_with_noise():
    w = OMEGAS["under"]
    r = oscillator(w, cycles=10, per_cycle=200)
    rng = np.random.default_rng(1)
    noisy = r["roll"] + 0.002 * r["amp"] * rng.standard_normal(r["t"].size)
    ds = herm_record(r["t"], r["moment"], noisy, omega=w, acceleration=r["acceleration"],
                     restoring=lambda phi: C * phi)
    assert float(ds.phase_shift) == pytest.approx(math.degrees(r["lag"]), abs=0.05)
    assert float(ds.phase_shift_peaks) == pytest.approx(math.degrees(r["lag"]), abs=1.0)
    assert float(ds.roll_amplitude) == pytest.approx(r["amp"], rel=1e-3)


def test_herm_record_csv(tmp_path):
    w = OMEGAS["at"]
    r = oscillator(w, cycles=12, per_cycle=200)
    path = tmp_path / "herm.csv"
    cols = np.column_stack([r["t"], r["moment"], np.degrees(r["roll"]), C * r["roll"]])
    np.savetxt(path, cols, delimiter=",", header="# tank run 12\nt,M,phi_deg,restoring", comments="")
    ds = read_herm_csv(path, time="t", moment="M", roll="phi_deg", roll_units="deg", restoring="restoring")
    assert isinstance(ds, xr.Dataset) and ds.attrs["source"] == str(path)
    assert ds.attrs["cycles"] == 4 and ds.attrs["omega_source"].startswith("estimated")
    assert float(ds.omega) == pytest.approx(w, rel=1e-6)
    assert float(ds.roll_amplitude) == pytest.approx(r["amp"], rel=1e-5)
    assert abs(float(ds.roll_mean)) < 1e-6 * r["amp"]
    assert float(ds.moment_amplitude) == pytest.approx(M0, rel=1e-6)
    assert float(ds.phase_shift) == pytest.approx(90.0, abs=1e-3)
    assert float(ds.phase_shift_peaks) == pytest.approx(90.0, abs=0.01)
    # acceleration from twice differentiating roll: central differences keep the phase, the one-sided
    # differences at the last samples of the window cost about 1e-3 deg
    assert float(ds.phase_difference) == pytest.approx(180.0, abs=0.01)
    assert float(ds.phase_difference_peaks) == pytest.approx(180.0, abs=0.01)
    assert float(ds.total_inertia) == pytest.approx(I, rel=1e-3)
    assert float(ds.work_per_cycle) == pytest.approx(math.pi * B * w * r["amp"] ** 2, rel=1e-3)
    assert float(ds.equivalent_damping) == pytest.approx(B, rel=1e-3)
    units = {name: ds[name].attrs["units"] for name in ds.data_vars}
    assert units["phase_shift"] == "deg" and units["phase_difference"] == "deg"
    assert units["roll_amplitude"] == "rad" and units["equivalent_damping"] == "N m s"
    assert all("long_name" in ds[name].attrs for name in ds.variables)


def test_herm_record_without_restoring_keeps_nan_with_reason():
    w = OMEGAS["over"]
    r = oscillator(w)
    ds = herm_record(r["t"], r["moment"], r["roll"], omega=w, cycles=2)
    assert math.isnan(float(ds.total_inertia))
    assert "no restoring moment given" in ds.attrs["notes"]
    assert ds.attrs["cycles"] == 2


def test_records_concatenate_over_omega():
    sets = [herm_record(**{k: v for k, v in oscillator(w).items() if k in ("t", "moment", "roll")}, omega=w)
            for w in OMEGAS.values()]
    sweep = xr.concat(sets, dim="omega")
    assert sweep.phase_shift.dims == ("omega",) and sweep.sizes["omega"] == 3
    assert np.all(np.diff(sweep.phase_shift.values) > 0)   # phase shift grows through resonance


def test_bad_input_messages(tmp_path):
    r = oscillator(1.0, cycles=2)
    t, m, phi = r["t"], r["moment"], r["roll"]
    for omega in (0.0, -1.0):
        with pytest.raises(ValueError, match=r"omega must be positive, got .*; pass a value > 0"):
            fundamental(t, phi, omega)
        with pytest.raises(ValueError, match=r"omega must be positive"):
            herm_record(t, m, phi, omega=omega)
    with pytest.raises(ValueError, match=r"the record spans 2 forcing cycles at omega = 1 rad/s but 4 whole "
                                         r"cycles are needed; pass a longer record or fewer cycles"):
        herm_record(t, m, phi, omega=1.0, cycles=4)
    with pytest.raises(ValueError, match=r"cycles must be a whole number >= 1, got 2\.5"):
        herm_record(t, m, phi, omega=1.0, cycles=2.5)
    with pytest.raises(ValueError, match=r"roll has 5 samples but t has 201; pass one value per time"):
        phase_shift(t, m, phi[:5], 1.0)
    with pytest.raises(ValueError, match=r"t must be strictly increasing"):
        fundamental(t[::-1], phi, 1.0)
    with pytest.raises(ValueError, match=r"moment has a non-finite value \(nan\) at index 3"):
        herm_record(t, np.where(np.arange(t.size) == 3, np.nan, m), phi, omega=1.0, cycles=1)
    with pytest.raises(ValueError, match=r"the signal is constant, so no forcing frequency can be estimated"):
        herm_record(t, np.ones_like(t), phi, cycles=1)
    with pytest.raises(ValueError, match=r"amplitude must be positive"):
        equivalent_damping(1.0, 0.0, 1.0)
    with pytest.warns(UserWarning, match=r"looks like degrees"):
        herm_record(t, m, np.degrees(phi) * 100.0, omega=1.0, cycles=1)

    path = tmp_path / "no_moment.csv"
    np.savetxt(path, np.column_stack([t, m, phi]), delimiter=",", header="time,M,roll", comments="")
    expected = f"record {str(path)!r} has no moment column 'moment'; pass moment=<column name>"
    with pytest.raises(ValueError, match=re.escape(expected)):
        read_herm_csv(path)
    with pytest.raises(ValueError, match=r"roll_units must be 'rad' or 'deg', got 'grad'"):
        read_herm_csv(path, moment="M", roll_units="grad")
    bad = tmp_path / "bad.csv"
    bad.write_text("time,moment,roll\n0,1,2\n1,x,3\n")
    with pytest.raises(ValueError, match=r"line 3 has a non-numeric value"):
        read_herm_csv(bad)
