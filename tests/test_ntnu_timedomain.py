"""NTNU 2-D section in the time domain (CC0 data in tests/data/ntnu-2d-section): Cummins' equations per unit
length, driven near roll resonance by the measured incident wave, and steady in regular waves away from it.

The default suite checks the trimmed records, the incident wave the three probes give (against the data's own
table), the accelerometer roll against the camera, and the time-domain capability on a coarse section (8 panels
a half-section); the slow tests run the example's mesh (``examples/ntnu_timedomain.py``) and check that
``docs/validation.md`` shows what it prints.
"""

from __future__ import annotations

import importlib.util
import math
import re
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]


def load_example():
    sys.path.insert(0, str(ROOT / "examples"))
    try:
        spec = importlib.util.spec_from_file_location("ntnu_timedomain", ROOT / "examples" / "ntnu_timedomain.py")
        module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(module)
    finally:
        sys.path.pop(0)
    return module


@pytest.fixture(scope="module")
def td():
    return load_example()


@pytest.fixture(scope="module")
def rows(td):
    return td.table()


# ---------------------------------------------------------------------------------------------- the records
def test_trimmed_runs_licence_and_size(td, rows):
    folder = td.RUNS
    files = sorted(folder.glob("*.csv.gz"))
    assert [f.name[:-7] for f in files] == sorted(td.RESONANCE_RUNS)
    assert sum(f.stat().st_size for f in files) < 500_000
    assert "CC0" in (folder.parent / "LICENSE").read_text()
    origin = (folder / "README.md").read_text()
    assert "Sundsdal" in origin and "2465ceee234b7ad6973cb7d00d918546c57d8111" in origin
    for run in td.RESONANCE_RUNS:
        d = td.load_run(run)
        assert set(d) == {"t", *td.PROBES, "Roll [rad]", "ACC_Heave_SB [m/s2]", "ACC_HEAVE_PS [m/s2]"}
        assert np.allclose(np.diff(d["t"]), 0.02, atol=1e-3)       # 50 Hz
        r = rows[run]
        # from before the wavemaker starts to past the reflection-free window
        assert d["t"][0] < float(r["t_wavemaker_start_s"]) - 1.9 and d["t"][-1] > float(r["window_end_s"]) + 5.9
        for name, x in d.items():
            assert np.all(np.isfinite(x)), (run, name)


def test_every_run_near_resonance_is_in_the_transient_band(td, rows):
    for run in td.RESONANCE_RUNS:
        r = rows[run]
        assert td.ex.in_transient_band(float(r["omega_rad_s"])), run
        assert "roll_still_growing_in_window" in r["flags"] or run == "6061_1"


def test_incident_wave_from_three_probes_is_the_tables(td, rows):
    """The separated incident wave at the model over the window: the amplitude of the data's table (its own
    three-probe analysis) within 2 %, still water before the front, each probe's record within the band
    reproduced within 5 %."""
    from shiproll.hull.bem import wavenumber

    for run in td.RESONANCE_RUNS:
        r, d = rows[run], td.load_run(run)
        w0 = float(r["omega_rad_s"])
        w, c = td.incident_at_model(run, d)
        t = d["t"]
        win = (t >= float(r["window_start_s"])) & (t <= float(r["window_end_s"]))
        eta = td.elevation(w, c, t)
        amp = abs(td.first_harmonic(t[win], eta[win], w0))
        assert amp == pytest.approx(float(r["wave_amp_sep_m"]), rel=0.02), run
        before = t < float(r["t_front_at_model_s"]) - 2.0
        assert np.abs(eta[before]).max() < 0.03 * amp, run
        # the two waves reproduce each probe's record within the band (3 probes, 2 unknowns per frequency)
        wa, a_i, a_r, cond = td.separate(t, [d[p] for p in td.PROBES], list(td.PROBES.values()))
        band = (wa >= td.BAND[0] * w0) & (wa <= td.BAND[1] * w0)
        assert cond[band].max() < 5.0
        k = wavenumber(wa[band], td.ex.G, td.ex.WATER_DEPTH)[0]
        for probe, x in td.PROBES.items():
            fit = td.elevation(wa[band], a_i[band] * np.exp(1j * k * x) + a_r[band] * np.exp(-1j * k * x), t)
            wm, zm = td.spectrum(t, d[probe], 2 * wa.size - 2)
            keep = (wm >= td.BAND[0] * w0) & (wm <= td.BAND[1] * w0)
            meas = td.elevation(wm[keep], zm[keep], t)   # the record within the same band
            err = np.sqrt(np.mean((fit[win] - meas[win]) ** 2) / np.mean(meas[win] ** 2))
            assert err < 0.05, (run, probe, err)


def test_accelerometer_roll_is_the_camera_roll_on_the_probes_clock(td, rows):
    """The roll from the accelerometers: the camera's within the data's 10 % (amplitude), and its phase against
    the separated wave the table's (which uses the accelerometers too) within 6 degrees."""
    for run in td.RESONANCE_RUNS:
        r, d = rows[run], td.load_run(run)
        w0 = float(r["omega_rad_s"])
        t = d["t"]
        win = (t >= float(r["window_start_s"])) & (t <= float(r["window_end_s"]))
        acc = td.accelerometer_roll(d, w0)
        z_acc = td.first_harmonic(t[win], acc[win], w0)
        assert abs(z_acc) == pytest.approx(float(r["roll_amplitude_acc_rad"]), rel=0.04), run
        if "camera_time_base_offset" not in r["flags"]:
            # the camera's clock drifts by tens of degrees within a window (the data's README)
            assert np.corrcoef(acc[win], d["Roll [rad]"][win])[0, 1] > 0.9, run
            assert abs(td.first_harmonic(t[win], d["Roll [rad]"][win], w0)) == pytest.approx(abs(z_acc), rel=0.15)
        w, c = td.incident_at_model(run, d)
        z_wave = td.first_harmonic(t[win], td.elevation(w, c, t)[win], w0)
        phase = math.degrees(td.ex.wrap(float(np.angle(z_wave / z_acc))))
        assert abs(phase - float(r["roll_phase_deg_vs_wave"])) < 6.0, (run, phase)


def test_cycles_of_a_growing_sinusoid(td):
    w = 5.0
    t = np.linspace(0.0, 20.0, 4001)
    x = 0.1 * (1 + 0.05 * t) * np.cos(w * t + 0.4)
    ptp, Z = td.cycles(t, x, 2.0, w, 5)
    T = 2 * math.pi / w
    mid = 2.0 + (np.arange(5) + 0.5) * T
    np.testing.assert_allclose(ptp, 0.2 * (1 + 0.05 * mid), rtol=0.02)
    np.testing.assert_allclose(-np.angle(Z), 0.4, atol=0.02)   # a growing amplitude biases it a little
    _, Z = td.cycles(t, 0.1 * np.cos(w * t + 0.4) + 0.01, 2.0, w, 5)
    np.testing.assert_allclose(np.abs(Z), 0.1, rtol=1e-9)
    np.testing.assert_allclose(-np.angle(Z), 0.4, atol=1e-9)


# ---------------------------------------------------------------------------------------------- the capability
@pytest.fixture(scope="module")
def bem_cache(tmp_path_factory):
    return tmp_path_factory.mktemp("bem_ntnu_td")


def test_measured_wave_drives_a_coarse_section_through_resonance(td, bem_cache):
    """A coarse section (8 panels a half-section, stations 0.5 m apart, 12 frequencies), sway held, under the
    measured wave of 6041_1:
    the roll grows through the window as measured, in phase with the accelerometers; and the same section in a
    regular wave reaches the frequency-domain RAO of its own coefficients."""
    pytest.importorskip("capytaine").set_logging("ERROR")
    omegas = tuple(np.unique(np.round(np.concatenate([np.linspace(1.5, 9.0, 10), [5.192, 7.003]]), 4)))
    coarse = dict(n_girth=8, dx=0.5, lengths=td.LENGTHS)
    model = td.section_model("sway fixed", omegas, cache_dir=bem_cache, n_threads=1, progress=False, **coarse)
    assert model.dofs == ("heave", "roll") and model.memory.order > 0
    r = td.resonance_run("6041_1", model=model)
    ratio = r["ptp_model"] / r["ptp_camera"]
    assert np.all(np.abs(ratio - 1) < 0.15), ratio
    growth = (r["ptp_model"][-1] / r["ptp_model"][0], r["ptp_camera"][-1] / r["ptp_camera"][0])
    assert growth[0] == pytest.approx(growth[1], rel=0.15) and growth[0] > 1.2
    assert np.all(np.abs(np.degrees(r["phase_model_minus_acc"])) < 10.0)
    # the linear limit on the same coefficients: time domain against frequency domain at 7 rad/s
    ex = td.ex
    hydro = ex.coefficients(omegas, cache_dir=bem_cache, n_threads=1, progress=False, **coarse)
    M, C, visc, _ = ex.loading()
    run = next(x for x in ex.measurements() if x["file"] == "6101_2.csv")
    fd = ex.comparison(hydro, M, C, visc, [run])[0]
    rao, phase, _, _ = td.steady_rao(model, run["omega"], run["wave_amplitude"])
    assert rao == pytest.approx(fd["predicted"], rel=0.01)
    assert abs(math.degrees(ex.wrap(phase - fd["predicted_phase"]))) < 1.0


# ---------------------------------------------------------------------------------------------- the example's mesh
@pytest.fixture(scope="module")
def cases(td, bem_cache):
    pytest.importorskip("capytaine").set_logging("ERROR")
    return td.models(cache_dir=bem_cache, progress=False)


@pytest.fixture(scope="module")
def printed(td, cases, bem_cache):
    return td.report(cases, cache_dir=bem_cache)


@pytest.mark.slow
def test_memory_of_the_section(cases):
    b = cases["B"]
    assert b.dofs == ("sway", "heave", "roll") and cases["sway fixed"].dofs == ("heave", "roll")
    rep = b.memory.report()
    assert {"sway-sway", "heave-heave", "roll-roll", "sway-roll", "roll-sway"} <= set(rep.pair.values)
    assert float(rep.memory_fit_error.max()) < 0.03
    # A_inf per unit length: small corrections by the causal fit, the sway-roll coupling symmetric within 2 %
    a = b.added_mass
    assert a[0, 2] == pytest.approx(a[2, 0], rel=0.02)
    assert np.all(np.abs(rep.added_mass_inf_correction.values) < 0.1 * np.abs(np.diag(a)).max())


@pytest.mark.slow
def test_near_resonance_roll_cycle_by_cycle(printed, td, rows):
    """Driven by the measured incident wave, from rest: each cycle's peak-to-peak within 15 % of the camera's
    (within 25 % of the accelerometers', which read 5-10 % above the camera) and in phase with the
    accelerometers' roll within 10 degrees; where the measured roll grows to the window's end, the growth from the
    first cycle to the last as measured within 15 % (at 5.424 rad/s the roll beats inside the window, and the
    model's beat comes earlier: see docs/validation.md)."""
    _, resonance, _ = printed
    assert [r["run"] for r in resonance] == list(td.RESONANCE_RUNS)
    for r in resonance:
        assert r["ptp_model"].size == int(rows[r["run"]]["n_periods"])
        acc = r["ptp_model"] / r["ptp_acc"]
        assert np.all(np.abs(acc - 1) < 0.25), (r["run"], acc)
        assert np.all(np.abs(np.degrees(r["phase_model_minus_acc"])) < 10.0), r["run"]
        if "camera_time_base_offset" in rows[r["run"]]["flags"]:
            continue   # 3061_1: the camera track is off in time (its repeat 3061_2 is compared)
        cam = r["ptp_model"] / r["ptp_camera"]
        assert np.all(np.abs(cam - 1) < 0.15), (r["run"], cam)
        if np.argmax(r["ptp_camera"]) >= r["ptp_camera"].size - 2:   # still growing at the window's end
            growth = r["ptp_model"][-1] / r["ptp_model"][0], r["ptp_camera"][-1] / r["ptp_camera"][0]
            assert growth[0] == pytest.approx(growth[1], rel=0.15), r["run"]
            assert growth[1] > 1.25, r["run"]


@pytest.mark.slow
def test_steady_raos_away_from_resonance_sway_free_and_fixed(printed, td):
    """Outside the transient band: the steady time-domain RAOs within 15 % of the measured, in both cases; the
    phases within 20 degrees; and equal to the frequency domain on the same coefficients within 1 %."""
    _, _, steady = printed
    assert {r["case"] for r in steady} == {"B", "sway fixed"} and len(steady) == 14
    for r in steady:
        assert abs(r["td_ratio"] - 1) < 0.15, (r["file"], r["td_ratio"])
        assert abs(math.degrees(r["td_phase_error"])) < 20.0, r["file"]
        assert r["td_rao"] == pytest.approx(r["fd_rao"], rel=0.01), r["file"]
        assert r["td_drift"] < 1e-3, r["file"]   # steady


@pytest.mark.slow
def test_validation_page_shows_what_the_example_prints(printed, td):
    from _docs import page
    from test_ntnu_section import _close   # the same words, numbers within one unit of their last digit

    text = page("validation.md")
    lines = [s.strip() for s in text.splitlines()]
    out, _, _ = printed
    for line in out.splitlines():
        # the memory's order steps with the last digits of the BEM's heave coefficients (they vary by up to
        # 0.1 % between identical finite-depth solves): that line is the page's example, checked by its form
        if line.startswith("memory:"):
            assert re.search(r"^memory: \d+ states; fit error per kernel \(sway-sway 0\.\d{3}, sway-roll",
                             next(s for s in lines if s.startswith("memory:")))
        elif line.strip():
            assert any(_close(line.strip(), s) for s in lines), f"docs/validation.md does not show: {line}"
    assert "_static/ntnu_timedomain.png" in text
    png = ROOT / "docs" / "_static" / "ntnu_timedomain.png"
    assert png.is_file() and png.stat().st_size < 150_000


def test_the_figure(td, tmp_path):
    """The figure's helper on a synthetic record: two time series and the cycles of every run drawn."""
    t = np.linspace(0.0, 30.0, 1501)
    n = np.arange(1, 5)
    runs = []
    for run, case in (("3031_2", "B"), ("6041_1", "sway fixed")):
        x = 0.1 * np.sin(5.0 * t) * np.clip(t / 20.0, 0, 1)
        runs.append(dict(run=run, case=case, omega=5.0, window=(20.0, 25.0), t=t, roll_camera=x, roll_acc=1.05 * x,
                         roll_model=0.95 * x, wave=0.01 * np.sin(5.0 * t), front=10.0, ptp_model=0.2 * n / 4,
                         ptp_camera=0.2 * n / 4, ptp_acc=0.21 * n / 4))
    path = td.figure(runs, tmp_path / "f.png")
    assert path.stat().st_size > 10_000


def test_cummins_section_refuses_bad_input():
    from shiproll.hull import Hull
    from shiproll.hull.cummins import cummins_section

    a, b = (Hull.box(L, 4.0, 3.0, draught=1.0, n=(2, 4, 3)) for L in (4.0, 8.0))
    w = [0.5, 1.0, 1.5, 2.0]
    with pytest.raises(ValueError, match="must be longer than the short one"):
        cummins_section(b, a, kg=1.0, kxx=1.6, omegas=w, cache=False, progress=False)
    with pytest.raises(ValueError, match="damping='linear' is not known"):
        cummins_section(a, b, kg=1.0, kxx=1.6, omegas=w, damping="linear", cache=False, progress=False)
    with pytest.raises(ValueError, match="the dof 'sway' is named twice"):
        cummins_section(a, b, kg=1.0, kxx=1.6, omegas=w, free=("sway", "roll", "sway"), cache=False, progress=False)
    with pytest.raises(ValueError, match="keep roll among the free dofs"):
        cummins_section(a, b, kg=1.0, kxx=1.6, omegas=w, free=("sway", "heave"), cache=False, progress=False)
