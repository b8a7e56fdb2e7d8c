"""Issue 13: the tank cases roll like the tank did (calibrated excitation of the reference experiments)."""

import importlib.util
import math
import sys
from pathlib import Path

import numpy as np
import pytest

import shiproll as sr
from shiproll.scenario import Scenario

ROOT = Path(__file__).resolve().parents[1]
EXAMPLE = ROOT / "examples" / "tank_experiments"
SCENARIOS = {2.4: Path(sr.__file__).parent / "examples" / "tank_no_barrier.toml",
             2.8: EXAMPLE / "scenarios" / "tank_2.8_no_barrier.toml"}
ENVELOPE = {2.4: (-54.0, 58.0), 2.8: (-60.0, 57.0)}


def _load(name):
    if name in sys.modules and Path(getattr(sys.modules[name], "__file__", "")) == EXAMPLE / f"{name}.py":
        return sys.modules[name]
    spec = importlib.util.spec_from_file_location(name, EXAMPLE / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module  # dataclasses look their module up there
    sys.path.insert(0, str(EXAMPLE))
    try:
        spec.loader.exec_module(module)
    finally:
        sys.path.remove(str(EXAMPLE))
    return module


@pytest.fixture(scope="module")
def calibration():
    return _load("calibration")


def _wave_omegas(model, exc):
    h = exc.harmonics(model)
    return np.sort(h[h[:, 1] > 0, 1])


@pytest.mark.parametrize("speed", [2.4, 2.8])
def test_calibrated_scenario_rolls_between_the_reported_angles_with_the_two_wave_modulation(speed):
    sc = Scenario.load(SCENARIOS[speed])
    model, exc, barrier, _ = sc.build()
    assert barrier is None
    res = sc.run()
    assert res.status == 0 and not res.capsized
    lo, hi = np.degrees(res.phi.min()), np.degrees(res.phi.max())
    assert abs(lo - ENVELOPE[speed][0]) <= 3.0 and abs(hi - ENVELOPE[speed][1]) <= 3.0, (lo, hi)

    # the two wave frequencies: principal 2 N_m and the reflected component
    w = _wave_omegas(model, exc)
    assert w[0] == pytest.approx(2 * speed) and w.size == 2
    beat = 2 * math.pi / (w[1] - w[0])
    # spectrum of the roll: the strongest peak at the principal wave, and a local maximum well above the
    # noise floor within a bin of each wave frequency (the reflected line sits close to the principal one,
    # so the peak picker may count it as the principal's shoulder)
    spec = sr.analysis.spectrum(res.t, res.phi, n_peaks=2)
    dw = float(spec.omega[1])
    assert float(spec.peak_omega[0]) == pytest.approx(w[0], abs=dw)
    amp, om = spec.amplitude.values, spec.omega.values
    for wi in w:
        k = int(np.argmin(np.abs(om - wi)))
        j = k - 1 + int(np.argmax(amp[k - 1:k + 2]))
        assert amp[j] >= amp[j - 1] and amp[j] >= amp[j + 1] and amp[j] > 100 * spec.attrs["noise_floor"]
    # envelope: the upper turning points rise and fall with the beat period of the two frequencies
    phi = res.phi
    peaks = np.flatnonzero((phi[1:-1] > phi[:-2]) & (phi[1:-1] >= phi[2:]) & (phi[1:-1] > 0)) + 1
    env_t, env = res.t[peaks], phi[peaks]
    assert np.ptp(np.degrees(env)) > 5.0  # modulated, not a constant amplitude
    tops = np.flatnonzero((env[1:-1] > env[:-2]) & (env[1:-1] >= env[2:])) + 1
    spacing = np.diff(env_t[tops])
    assert spacing.size >= 2 and np.median(spacing) == pytest.approx(beat, rel=0.1)
    # the non-zero mean roll of the paper is there, with the sign of the reported asymmetry
    mean = np.degrees(np.trapezoid(phi, res.t) / np.ptp(res.t))
    assert np.sign(mean) == np.sign(sum(ENVELOPE[speed]))


@pytest.mark.parametrize("speed", [2.4, 2.8])
def test_fit_reproduces_the_envelope_with_finite_standard_errors(calibration, speed):
    fit = calibration.calibrate(speed)
    assert fit.success, fit.message
    assert fit.fitted_deg == pytest.approx(ENVELOPE[speed], abs=0.5)
    for name in ("alpha0", "constant"):
        err = fit.stderr[name]
        assert math.isfinite(err) and 0.0 < err < 0.5 * max(abs(fit.params[name]), 1.0)
    # the scenario files carry these numbers (to the digits they print)
    model, exc, _, _ = Scenario.load(SCENARIOS[speed]).build()
    waves = [t for t in exc.terms if isinstance(t, sr.WaveExcitation)][0]
    constant = [t for t in exc.terms if isinstance(t, sr.ConstantMoment)][0]
    assert waves.alpha0 == pytest.approx(fit.params["alpha0"], abs=2e-5)
    assert constant.value == pytest.approx(fit.params["constant"], abs=2e-5)


def test_physical_reading_of_the_fit(calibration):
    """The moment is a wave steeper than any wave can be: the finding the README reports."""
    fit = calibration.calibrate(2.4)
    ph = fit.physical
    moment = ph["incident_moment"][0]
    # hand computation: alpha0 omega_n^2 h Omega^2 / (2 g)
    assert moment == pytest.approx(fit.params["alpha0"] * 4.2**2 * 0.16 * 4.8**2 / (2 * sr.constants.G), rel=1e-12)
    assert ph["steepness"][0] > ph["breaking_steepness"][0]
    assert ph["alpha0_at_breaking"][0] > 1.0


def test_single_frequency_check_of_the_issue(calibration):
    """A single 4.8 rad/s moment needs about 13-15 1/s^2 for a 55 deg response (issue 13's rough check)."""
    assert 13.0 <= calibration.single_frequency_moment(2.4, 55.0) <= 15.0


def test_calibration_refuses_an_unreported_speed(calibration):
    with pytest.raises(ValueError, match="motor_speed=3.0 has no reported envelope; choose one of"):
        calibration.calibrate(3.0)


@pytest.fixture(scope="module")
def predictions(calibration):
    return _load("predictions")


def test_barrier_case_below_the_capsize_margin_impacts_and_settles(calibration, predictions):
    fit = calibration.calibrate(2.4)
    model = calibration.tank_model()
    args = predictions._scaled_args(fit.excitation_args, 0.4)
    barrier = sr.Barrier(math.radians(-20), 0.73)
    rec = predictions.run_case(model, args, barrier)
    assert math.isnan(rec.capsize_time) and not rec.failure
    a = predictions.analyse(model, args, barrier, rec)
    assert a["range_deg"][0] == pytest.approx(-20.0, abs=0.05)     # it reaches the barrier and stays off it
    assert 0.0 < a["impacts_per_period"] <= 2.0
    assert a["peaks"][0][0] == pytest.approx(4.8, abs=0.1)         # the roll follows the principal wave
    assert a["regime"].startswith("modulated impact motion")
    row = {"speed": 2.4, "angle": -20, "law": "constant", "label": "e = 0.73", "runs": [(rec, a)],
           "safe_fraction": math.nan}
    lines = predictions.table([row]).splitlines()
    assert len(lines) == 3 and lines[2].count("|") == 10 and "modulated impact motion" in lines[2]


def test_calibrated_barrier_case_capsizes_to_starboard(calibration, predictions):
    """The prediction the README reports: the excitation the free envelope needs capsizes the barrier case."""
    fit = calibration.calibrate(2.4)
    model = calibration.tank_model()
    rec = predictions.run_case(model, fit.excitation_args, sr.Barrier(math.radians(-20), 0.73))
    assert math.isfinite(rec.capsize_time)
    assert np.degrees(rec.phi.max()) >= 81.0 and len(rec.impacts) > 0     # over the free side, after impacts
    assert predictions.safe_fraction(model, fit.excitation_args, sr.Barrier(math.radians(-20), 0.73)) < 1.0


@pytest.mark.slow
def test_readme_prediction_table_is_what_the_example_prints(calibration, predictions):
    fits = {s: calibration.calibrate(s) for s in sorted(calibration.ENVELOPE_DEG)}
    text = predictions.table(predictions.predict(fits, progress=None))
    from _docs import page

    assert text in page("guide/tank-experiments.md")
