"""``shiproll analyze`` and ``shiproll identify decay|waves|restitution|forced`` on synthetic tank records."""

from __future__ import annotations

import json
import math
import re
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

import shiproll as sr
from shiproll.cli import app
from shiproll.identify.synthetic import decay_record, measured, wave_record
from shiproll.scenario import Scenario

runner = CliRunner()
TANK = sr.RollModel.from_capsize_angle(4.2, math.radians(82), zeta=0.14, quadratic_damping=0.05, coulomb=0.84)
COMPONENTS = [sr.WaveComponent(0.16, 4.8), sr.WaveComponent(0.05, 5.2, math.radians(60))]
WAVES = sr.WaveExcitation(COMPONENTS)
EXAMPLES = Path(sr.__file__).parent / "examples"


def text(result) -> str:
    return " ".join(result.output.split())  # rich wraps long lines


def write_csv(path, columns: dict):
    names = list(columns)
    rows = np.column_stack([columns[n] for n in names])
    path.write_text(",".join(names) + "\n" + "\n".join(",".join(repr(float(x)) for x in r) for r in rows) + "\n")
    return path


@pytest.fixture(scope="module")
def tank_files(tmp_path_factory):
    d = tmp_path_factory.mktemp("tank")
    t = np.arange(0.0, 20.0, 0.005)
    barrier = sr.Barrier(math.radians(-10), sr.ExponentialRestitution(-0.209, -0.0296))
    res = sr.simulate(TANK, WAVES, barrier=barrier, y0=(0.0, 0.0), t_span=(0.0, t[-1]), t_eval=t)
    phi = measured(res.phi, 5e-5, 8.7e-5, seed=0)
    _, eta = wave_record(COMPONENTS, t_end=20.0, dt=0.005, seed=1)
    free = sr.simulate(TANK, WAVES, y0=(0.0, 0.0), t_span=(0.0, t[-1]), t_eval=t)
    return {"barrier": write_csv(d / "barrier_-10deg.csv", {"time": t, "phi": np.degrees(phi)}),
            "gauge": write_csv(d / "gauge.csv", {"time": t, "eta": eta}),
            "free": write_csv(d / "free.csv", {"time": t, "phi": measured(free.phi, 5e-5, 8.7e-5, seed=2)}),
            "dir": d}


def test_analyze_writes_report_and_plots_with_impacts(tank_files, tmp_path):
    out = tmp_path / "an"
    result = runner.invoke(app, ["analyze", str(tank_files["barrier"]), "--angle-units", "deg", "--barrier-deg", "-10",
                                 "--period", str(2 * math.pi / 4.8), "-o", str(out)])
    assert result.exit_code == 0, result.output
    report = json.loads((out / "report.json").read_text())
    assert report["samples"] == 4000 and report["sampling_interval_s"] == pytest.approx(0.005)
    assert report["spectrum_peaks"][0]["omega_rad_s"] == pytest.approx(4.8, rel=0.02)
    imp = report["impacts"]
    assert imp["count"] > 10 and 0.7 < imp["restitution_mean"] < 0.9 and imp["impacts_per_period"] > 0.5
    assert "steady_state" in report
    for f in ("time_history.png", "spectrum.png", "scalogram.png", "phase_portrait.png", "impacts.png", "impacts.csv"):
        assert (out / f).is_file() and f in report["files"]
    assert "impacts / mean e" in text(result)


def test_analyze_notes_when_the_scalogram_misses_the_main_period(tmp_path):
    t, phi = decay_record(sr.RollModel(2.5, zeta=0.01), 0.17, t_end=20.0)
    rec = write_csv(tmp_path / "decay.csv", {"time": t, "phi": phi})
    result = runner.invoke(app, ["analyze", str(rec), "-o", str(tmp_path / "o"), "--max-scale", "128"])
    assert result.exit_code == 0, result.output
    need = int(re.search(r"pass --max-scale (\d+) \(or leave it out\) to see it", text(result)).group(1))
    assert need == pytest.approx(1.5 * 0.8125 * (2 * math.pi / 2.5) / 0.01, rel=0.02)  # 1.5 x the scale of the period


def test_analyze_defaults_follow_the_record(tmp_path):
    """By default the scales reach twice the roll period, so the ridge sits at it; peaks stand above the noise."""
    t, phi = decay_record(sr.RollModel(2.5, zeta=0.01), 0.17, t_end=30.0)
    rec = write_csv(tmp_path / "decay.csv", {"time": t, "phi": phi})
    result = runner.invoke(app, ["analyze", str(rec), "-o", str(tmp_path / "o")])
    assert result.exit_code == 0, result.output
    assert "pass --max-scale" not in text(result)
    report = json.loads((tmp_path / "o" / "report.json").read_text())
    assert report["scalogram"]["ridge_pseudo_period_s"] == pytest.approx(2 * math.pi / 2.5, rel=0.03)
    assert report["phase_portrait_velocity"].startswith("Savitzky-Golay derivative")
    floor = report["spectrum_noise_floor_rad"]
    assert all(p["prominence_rad"] > 6 * floor for p in report["spectrum_peaks"][1:])


@pytest.mark.parametrize("content, args, message", [
    ("", [], "is empty; pass a CSV file with a header line and data lines"),
    ("time\n0\n1\n", [], "has only one column ('time' on line 1)"),
    ("time,phi\n0,0.1\n0.01,0.2\n0.005,0.1\n", [], "time does not increase at line 4"),
    ("time,phi\n0,0.1\n0.01,abc\n0.02,0.1\n", [], "line 3, column 'phi' holds 'abc', which is not a number"),
    ("time,phi\n0,0.1\n0.01,\n0.02,0.1\n", [], "column 'phi' has a missing value (nan) at line 3; fill it, or pass"),
    ("time,phi\n0,0.1\n0.01,0.2\n", ["--angle-units", "grad"], "--angle-units 'grad' is not known; use rad or deg"),
])
def test_analyze_bad_records_give_one_sentence(tmp_path, content, args, message):
    rec = tmp_path / "bad.csv"
    rec.write_text(content)
    result = runner.invoke(app, ["analyze", str(rec), *args, "-o", str(tmp_path / "o")])
    assert result.exit_code == 2 and message in text(result) and "Traceback" not in result.output


def test_analyze_barrier_on_the_wrong_side(tank_files, tmp_path):
    result = runner.invoke(app, ["analyze", str(tank_files["free"]), "--barrier-deg", "-10", "-o", str(tmp_path / "o")])
    assert result.exit_code == 2
    assert "so the barrier does not lie below the data; check barrier_angle and its sign" in text(result)


def test_identify_decay_prints_errors_and_writes_a_scenario_that_reproduces_it(tmp_path):
    truth = sr.RollModel(2.5, zeta=0.01, quadratic_damping=0.1)
    t, phi = decay_record(truth, 0.17, release_time=2.003, t_end=30.0, offset=0.002)
    rec = write_csv(tmp_path / "decay.csv", {"time": t, "roll": np.degrees(phi)})
    out = tmp_path / "dec"
    result = runner.invoke(app, ["identify", "decay", str(rec), "--angle-column", "roll", "--angle-units", "deg",
                                 "-o", str(out)])
    assert result.exit_code == 0, result.output
    assert "quadratic_damping" in text(result) and "std. error" in text(result)
    fit = json.loads((out / "fit.json").read_text())
    assert fit["params"]["omega_n"]["value"] == pytest.approx(2.5, rel=1e-4) and fit["params"]["omega_n"]["stderr"] > 0
    assert (out / "decay_fit.png").is_file()
    sc = Scenario.load(out / "scenario.toml")
    model, _, _, kw = sc.build()
    assert model.quadratic_damping == fit["params"]["quadratic_damping"]["value"]
    res = sc.run()
    phi_fit = fit["offset_rad"] + res.phi
    np.testing.assert_allclose(phi_fit, np.interp(res.t, t, phi), atol=3e-4)  # the scenario replays the record


def test_identify_decay_bad_options(tmp_path):
    t, phi = decay_record(sr.RollModel(2.5, zeta=0.01), 0.17, t_end=10.0)
    rec = write_csv(tmp_path / "decay.csv", {"time": t, "phi": phi})
    result = runner.invoke(app, ["identify", "decay", str(rec), "--parts", "linear,viscous", "-o", str(tmp_path)])
    assert result.exit_code == 2 and "is not a choice of linear, quadratic, cubic, coulomb" in text(result)
    result = runner.invoke(app, ["identify", "decay", str(rec), "--angle-column", "roll", "-o", str(tmp_path)])
    assert result.exit_code == 2 and "has no column 'roll' (asked for 'roll_angle')" in text(result)


def test_identify_waves_fragment_and_scenario(tank_files, tmp_path):
    out = tmp_path / "w"
    result = runner.invoke(app, ["identify", "waves", str(tank_files["gauge"]), "--n", "2", "-o", str(out)])
    assert result.exit_code == 0, result.output
    assert "omega_1" in text(result) and (out / "waves.toml").is_file() and (out / "waves_fit.png").is_file()
    base = str(EXAMPLES / "tank_no_barrier.toml")
    out2 = tmp_path / "w2"
    result = runner.invoke(app, ["identify", "waves", str(tank_files["gauge"]), "--scenario", base, "-o", str(out2)])
    assert result.exit_code == 0, result.output
    _, exc, _, _ = Scenario.load(out2 / "scenario.toml").build()
    omegas = sorted(c.omega for c in exc.components)
    assert omegas[0] == pytest.approx(4.8, rel=0.01) and omegas[1] == pytest.approx(5.2, rel=0.01)


def test_identify_restitution_from_a_record_and_from_the_impacts_table(tank_files, tmp_path):
    out = tmp_path / "r"
    result = runner.invoke(app, ["identify", "restitution", str(tank_files["barrier"]), "--angle-units", "deg",
                                 "--barrier-deg", "-10", "--random", "-o", str(out)])
    assert result.exit_code == 0, result.output
    assert "z1" in text(result) and (out / "barrier.toml").is_file() and (out / "impacts.png").is_file()
    fit = json.loads((out / "fit.json").read_text())
    assert -0.5 < fit["params"]["z1"]["value"] <= 0.0 and 0.7 < fit["mean"] < 0.9
    # the impacts.csv that analyze writes feeds the same command, here into the tank scenario
    an = tmp_path / "an"
    runner.invoke(app, ["analyze", str(tank_files["barrier"]), "--angle-units", "deg", "--barrier-deg", "-10",
                        "-o", str(an)])
    base = str(EXAMPLES / "tank_barrier_-10deg.toml")
    out2 = tmp_path / "r2"
    result = runner.invoke(app, ["identify", "restitution", str(an / "impacts.csv"), "--scenario", base, "-o", str(out2)])
    assert result.exit_code == 0, result.output
    _, _, barrier, _ = Scenario.load(out2 / "scenario.toml").build()
    assert isinstance(barrier.restitution, sr.ExponentialRestitution)
    assert barrier.restitution.z1 == pytest.approx(fit["params"]["z1"]["value"], rel=1e-9)
    result = runner.invoke(app, ["identify", "restitution", str(tmp_path / "nope.csv"), "-o", str(tmp_path / "x")])
    assert result.exit_code == 2 and "nope.csv does not exist or is not a file" in text(result)
    result = runner.invoke(app, ["identify", "restitution", str(tank_files["free"]), "-o", str(tmp_path / "x")])
    assert result.exit_code == 2 and "is a roll record (no velocity_before and restitution columns); pass " \
                                      "--barrier-deg" in text(result)


def test_identify_forced_with_a_gauge(tank_files, tmp_path):
    base = tmp_path / "start.toml"
    base.write_text((EXAMPLES / "tank_no_barrier.toml").read_text()
                    .replace("quadratic_damping = 0.05", "quadratic_damping = 0.2").replace("coulomb = 0.84", "coulomb = 0.5"))
    out = tmp_path / "f"
    result = runner.invoke(app, ["identify", "forced", str(tank_files["free"]), "--scenario", str(base),
                                 "--gauge", str(tank_files["gauge"]), "-o", str(out)])
    assert result.exit_code == 0, result.output
    fit = json.loads((out / "fit.json").read_text())
    a, mf = fit["params"]["quadratic_damping"], fit["params"]["coulomb"]
    assert abs(a["value"] - 0.05) < 3 * a["stderr"] + 0.005 and abs(mf["value"] - 0.84) < 3 * mf["stderr"] + 0.02
    model, exc, _, kw = Scenario.load(out / "scenario.toml").build()
    assert model.coulomb == mf["value"] and isinstance(exc, sr.WaveExcitation) and (out / "forced_fit.png").is_file()
    result = runner.invoke(app, ["identify", "forced", str(tank_files["free"]), "--scenario", str(base),
                                 "--params", "damping", "-o", str(out)])
    assert result.exit_code == 2 and "params names 'damping', which cannot be fitted" in text(result)


def test_records_in_degrees_and_missing_values_are_told_in_cli_words(tmp_path):
    t, phi = decay_record(sr.RollModel(2.5, zeta=0.02), 0.17, release_time=2.003, t_end=20.0)
    rec = write_csv(tmp_path / "deg.csv", {"time": t, "phi": np.degrees(phi)})
    result = runner.invoke(app, ["identify", "decay", str(rec), "-o", str(tmp_path / "d")])
    assert result.exit_code == 2
    assert "looks like degrees; pass --angle-units deg" in text(result) and "np.radians" not in text(result)
    result = runner.invoke(app, ["analyze", str(rec), "-o", str(tmp_path / "a")])
    assert result.exit_code == 0 and "note:" in text(result) and "pass --angle-units deg" in text(result)
    gap = tmp_path / "gap.csv"
    gap.write_text("time,phi\n0,0.1\n0.01,\n0.02,0.1\n")
    result = runner.invoke(app, ["analyze", str(gap), "-o", str(tmp_path / "g")])
    assert "pass --nan-policy drop or --nan-policy interpolate" in text(result)
    assert "nan_policy=" not in text(result)


def test_identify_decay_says_what_it_left_out(tmp_path):
    truth = sr.RollModel(2.5, zeta=0.01, quadratic_damping=0.1)
    t, phi = decay_record(truth, 0.17, release_time=2.003, t_end=40.0, noise=0.0, quantum=0.0)
    late = t >= 25.0
    phi[late] = sr.simulate(truth, y0=(0.15, 0.0), t_span=(25.0, t[-1]), t_eval=t[late], rtol=1e-11).phi  # a push
    rec = write_csv(tmp_path / "pushed.csv", {"time": t, "phi": phi})
    result = runner.invoke(app, ["identify", "decay", str(rec), "-o", str(tmp_path / "o")], terminal_width=200)
    assert result.exit_code == 0, result.output
    out = text(result)
    assert "note:" in out and "before the release" in out and "amplitude grows" in out
    fit = json.loads((tmp_path / "o" / "fit.json").read_text())
    assert any("amplitude grows" in n for n in fit["notes"])
    assert fit["params"]["quadratic_damping"]["value"] == pytest.approx(0.1, rel=0.03)


def test_identify_decay_at_an_amplitude(tmp_path):
    truth = sr.RollModel(2.5, zeta=0.01, quadratic_damping=0.1)
    t, phi = decay_record(truth, 0.2, release_time=1.0, t_end=80.0, noise=5e-5, quantum=8.7e-5, seed=3)
    rec = write_csv(tmp_path / "decay.csv", {"time": t, "phi": phi})
    out = tmp_path / "dec"
    result = runner.invoke(app, ["identify", "decay", str(rec), "--at-deg", "5", "-o", str(out)])
    assert result.exit_code == 0, result.output
    assert "equivalent damping ratio at 5 deg:" in text(result) and "the law fitted to the whole decay" in text(result)
    fit = json.loads((out / "fit.json").read_text())
    exact = 0.01 + 4.0 * 0.1 * math.radians(5.0) / (3.0 * math.pi)
    assert fit["equivalent_damping_ratio_at"] == pytest.approx(exact, rel=2e-3)
    for bad, message in (("0", "--at-deg 0 must be a roll amplitude between 0 and 90 deg"),
                         ("30", "ask for an amplitude inside the record")):
        result = runner.invoke(app, ["identify", "decay", str(rec), "--at-deg", bad, "-o", str(out)])
        assert result.exit_code == 2 and message in text(result) and "Traceback" not in result.output


def test_analyze_scalogram_says_the_records_unit(tank_files, tmp_path, monkeypatch):
    """The scalogram of a record read in degrees is in rad, and its colour bar says so."""
    import shiproll.plotting.records as pr

    drawn = {}
    original = pr.scalogram

    def spy(ds, **kwargs):
        fig = original(ds, **kwargs)
        drawn["labels"] = [ax.get_ylabel() for ax in fig.axes]
        return fig

    monkeypatch.setattr(pr, "scalogram", spy)
    result = runner.invoke(app, ["analyze", str(tank_files["barrier"]), "--angle-units", "deg",
                                 "-o", str(tmp_path / "o")])
    assert result.exit_code == 0, result.output
    assert "|wavelet coefficient| [rad]" in drawn["labels"]
