"""Real data: identify the KVLCC2 roll model from run 21337 and predict the repeat run 21338 from its own release.

KVLCC2 tanker model, scale 1:68, SSPA 2018, MIT licence (tests/data/kvlcc2/ORIGIN.md). Measured with this package
(examples/kvlcc2_prediction.py prints the same figures), first 20 cycles of 21338 after its release:

* linear + quadratic damping, linear restoring: omega_n 2.4699 rad/s, peak envelope error rms 0.87 %, max 1.37 %,
  period +0.047 %;
* with a cubic restoring term (the period grows from about 2.53 s to 2.55 s as the roll dies out): omega_n
  2.4607 rad/s, restoring_3 5.22 1/s^2, envelope rms 1.06 %, max 1.67 %, period -0.033 %, and the normalised
  RMS error of the time history falls from 13.8 % to 1.7 %.
"""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from shiproll import ShiprollWarning

import shiproll as sr
from shiproll.io import read_record

DATA = Path(__file__).parent / "data" / "kvlcc2"
SUBSET = DATA / "model_test_21337_roll_24-44s.csv"


def load(run):
    ds = read_record(DATA / f"model_test_{run}.csv.gz", columns={"roll_angle": "phi"})
    return ds.time.values, ds.roll_angle.values


@pytest.fixture(scope="module")
def runs():
    return {run: load(run) for run in ("21337", "21338")}


@pytest.fixture(scope="module", params=["linear", "cubic"])
def identified(runs, request):
    t, phi = runs["21337"]
    with pytest.warns(ShiprollWarning, match="the residual is structured, not noise"):  # measured: the model misses part of the 40 s decay
        return request.param, sr.identify.roll_decay(t, phi, restoring=request.param)


def test_model_identified_from_run_21337(identified):
    restoring, fit = identified
    assert fit.success and fit.release_kind == "peak"  # pushed over, let go at the first extremum
    assert fit.release_time == pytest.approx(24.9, abs=0.05)
    assert math.degrees(abs(fit.release_angle)) == pytest.approx(9.45, abs=0.1)
    assert fit.params["omega_n"] == pytest.approx(2.467, rel=0.005)
    assert 0.0 < fit.params["zeta"] < 0.005 and 0.08 < fit.params["quadratic_damping"] < 0.13
    assert fit.stderr["quadratic_damping"] < 0.03 * fit.params["quadratic_damping"]
    if restoring == "cubic":
        assert 4.0 < fit.params["restoring_3"] < 6.5
        assert math.sqrt(fit.redchi) < 6e-4  # the hardening restoring takes the period drift out
    else:
        assert math.sqrt(fit.redchi) < 4e-3


def test_repeat_run_21338_predicted_from_its_own_release(runs, identified):
    restoring, fit = identified
    c = fit.compare_with(*runs["21338"], cycles=20)
    start = c.info["start"]
    assert start.kind == "peak" and start.time == pytest.approx(8.08, abs=0.05)
    assert c.n_cycles == 20
    assert c.envelope_rms_relative < 0.02 and c.envelope_max_relative < 0.03  # measured 0.9-1.1 %, 1.4-1.7 %
    assert abs(c.period_error) < 0.001  # measured +0.047 % (linear), -0.033 % (cubic)
    assert c.measured_period == pytest.approx(2.543, abs=0.005)
    if restoring == "cubic":
        assert c.nrms_error < 0.04  # measured 1.7 %
    else:
        assert c.nrms_error < 0.25  # measured 13.8 %: a phase drift over 20 cycles


def test_bundled_subset_identifies():
    ds = read_record(SUBSET, columns={"roll_angle": "phi"})
    with pytest.warns(ShiprollWarning, match="the residual is structured, not noise"):
        fit = sr.identify.roll_decay(ds.time.values, ds.roll_angle.values)
    assert fit.success and fit.params["omega_n"] == pytest.approx(2.467, rel=0.005)
    assert 0.08 < fit.params["quadratic_damping"] < 0.15
    assert math.isnan(fit.stderr["zeta"]) and "zeta at its lower bound" in fit.message  # 20 s cannot tell zeta
