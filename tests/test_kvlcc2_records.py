"""Real data: KVLCC2 roll-decay model tests (scale 1:68, SSPA 2018, MIT licence; see tests/data/kvlcc2/ORIGIN.md).

Measured with this package (peak of the roll amplitude spectrum over the whole record):
21337 (0 kn) 2.469 rad/s, 21338 (0 kn, repeat) 2.466 rad/s, 21340 (15.5 kn) 2.465 rad/s, i.e. 0.392-0.393 Hz,
a roll period of 2.55 s at model scale (21.0 s at full scale). Free-decay zero crossings give 2.474 rad/s.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from shiproll.analysis import amplitude_velocity, scalogram, spectrum
from shiproll.io import read_record

SHARED = Path(__file__).parents[1].parent / "shared" / "data" / "kvlcc2-roll-decay"
SUBSET = Path(__file__).parent / "data" / "kvlcc2" / "model_test_21337_roll_24-44s.csv"
RUNS = ("21337", "21338", "21340")


@pytest.fixture(scope="module")
def records():
    if not SHARED.is_dir():
        pytest.skip(f"KVLCC2 records not found at {SHARED}; they live in the project's shared/data folder")
    return {run: read_record(SHARED / f"model_test_{run}.csv", columns={"roll_angle": "phi"}) for run in RUNS}


def roll_peak(ds) -> float:
    return float(spectrum(ds.time.values, ds.roll_angle.values).peak_omega[0])


def test_records_load_with_units(records):
    lengths = {"21337": 9166, "21338": 19464, "21340": 8782}
    for run, ds in records.items():
        assert ds.sizes["time"] == lengths[run]
        assert ds.roll_angle.attrs["units"] == "rad" and ds.time.attrs["units"] == "s"
        assert ds.roll_angle.attrs["column"] == "phi"
        assert ds.attrs["sampling_interval"] == pytest.approx(0.01, rel=1e-3)
        assert ds.attrs["source"].endswith(f"model_test_{run}.csv")
        assert 0.15 < float(np.abs(ds.roll_angle).max()) < 0.2  # about 10 degrees at release, in radians


def test_all_columns_load_in_si(records):
    ds = read_record(SHARED / "model_test_21340.csv", units={c: u for c, u in
                     [("x", "m"), ("y", "m"), ("z", "m"), ("phi", "rad"), ("theta", "rad"), ("psi", "rad")]})
    assert set(ds.data_vars) == {"x", "y", "z", "phi", "theta", "psi"}
    assert ds.x.attrs["units"] == "m" and ds.psi.attrs["units"] == "rad"
    np.testing.assert_array_equal(ds.phi.values, records["21340"].roll_angle.values)


def test_natural_roll_frequency_is_sensible_and_repeatable(records):
    peaks = {run: roll_peak(ds) for run, ds in records.items()}
    for run, omega in peaks.items():
        assert 2.3 < omega < 2.6, (run, omega)  # measured 2.465-2.469 rad/s
    assert peaks["21338"] == pytest.approx(peaks["21337"], rel=5e-3)  # the repeat run agrees (0.1 %)
    assert peaks["21340"] == pytest.approx(peaks["21337"], rel=0.01)  # forward speed barely moves it


def test_spectrum_agrees_with_zero_crossings(records):
    ds = records["21338"]
    half = amplitude_velocity(ds.time.values, ds.roll_angle.values, hysteresis=0.002)
    active = half.roll_amplitude.values > 0.01
    period = 2.0 * float(np.median(np.diff(half.amplitude_time.values[active])))
    assert roll_peak(ds) == pytest.approx(2 * math.pi / period, rel=0.01)
    amplitudes = half.roll_amplitude.values[active]
    assert (np.diff(amplitudes[2:]) < 0.002).all()  # a decay: amplitudes do not grow past the quantum


def test_scalogram_ridge_at_the_roll_period(records):
    ds = records["21337"].sel(time=slice(24.0, 90.0))
    scales = np.arange(150.0, 260.0, 2.0)  # the classic 1..128 stops at 1.58 s pseudo-period at 100 Hz
    sc = scalogram(ds.time.values, ds.roll_angle.values, scales=scales, method="fft")
    ridge_period = float(sc.pseudo_period[int(sc.magnitude.mean("time").argmax("scale"))])
    assert ridge_period == pytest.approx(2 * math.pi / roll_peak(records["21337"]), rel=0.03)


def test_bundled_subset_always_available():
    ds = read_record(SUBSET, columns={"roll_angle": "phi"})
    assert ds.sizes["time"] == 2000 and ds.roll_angle.attrs["units"] == "rad"
    omega = float(spectrum(ds.time.values, ds.roll_angle.values).peak_omega[0])
    assert omega == pytest.approx(2.47, rel=0.02)
