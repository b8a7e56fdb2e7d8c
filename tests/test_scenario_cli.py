"""Scenario files, the command line, plots and NetCDF output of the core simulator."""

import json
import math
import re
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
from typer.testing import CliRunner

import shiproll as sr
from shiproll.cli import app
from shiproll.scenario import Scenario, ScenarioError

EXAMPLES = Path(sr.__file__).parent / "examples"
runner = CliRunner()


def test_tank_examples_load_with_the_reference_set_up():
    files = sorted(EXAMPLES.glob("tank_*.toml"))  # the floe cases are the demo's own
    angles = set()
    for f in files:
        sc = Scenario.load(f)
        model, exc, barrier, kw = sc.build()
        assert model.omega_n == 4.2 and model.zeta == 0.14 and model.quadratic_damping == 0.05
        assert model.coulomb == 0.84
        assert model.vanishing_angle == pytest.approx(math.radians(82))
        h = exc.harmonics(model)
        omegas = sorted(h[h[:, 1] > 0, 1])
        assert omegas[0] == pytest.approx(4.8) and len(omegas) == 2  # wave maker at 2.4 rad/s + reflection
        assert (h[:, 1] == 0).sum() == 1  # the constant moment of the calibration
        if barrier is not None:
            assert barrier.restitution.e == 0.73
            angles.add(round(math.degrees(barrier.angle)))
    assert angles == {-40, -30, -20, -10} and len(files) == 5


def write(tmp_path, text, name="s.toml"):
    p = tmp_path / name
    p.write_text(text)
    return p


BASE = """
[model]
omega_n = 1.0
{model_extra}
[simulation]
t_end = 5.0
{sim_extra}
"""


def test_unknown_key_names_the_dotted_path_and_the_allowed_keys(tmp_path):
    p = write(tmp_path, BASE.format(model_extra="omgea_n = 2", sim_extra=""))
    with pytest.raises(ScenarioError, match=r"s\.toml: model\.omgea_n: unknown key; allowed keys here are: .*omega_n"):
        Scenario.load(p)
    p = write(tmp_path, BASE.format(model_extra="", sim_extra="") + "[barrier]\nangle_deg = -10\ncolour = 1\n")
    with pytest.raises(ScenarioError, match=r"barrier\.colour: unknown key"):
        Scenario.load(p)


def test_scenario_value_errors_say_the_fix(tmp_path):
    p = write(tmp_path, BASE.format(model_extra="zeta = -0.1", sim_extra=""))
    with pytest.raises(ScenarioError, match=r"model\.zeta: Input should be greater than or equal to 0"):
        Scenario.load(p)
    p = write(tmp_path, BASE.format(model_extra="capsize_angle_deg = 80\nrestoring = {3 = -0.1}", sim_extra=""))
    with pytest.raises(ScenarioError, match="give exactly one of capsize_angle, capsize_angle_deg, restoring, gz_table"):
        Scenario.load(p)
    p = write(tmp_path, "[model]\nomega_n = 1.0\n")
    with pytest.raises(ScenarioError, match="simulation: required key is missing"):
        Scenario.load(p)
    p = write(tmp_path, BASE.format(model_extra="", sim_extra="") + "[barrier]\nangle_deg = -10\nrestitution = 1.5\n")
    with pytest.raises(ScenarioError, match=r"restitution=1.5 must lie in \[0, 1\]"):
        Scenario.load(p)
    with pytest.raises(ScenarioError, match="no such scenario file"):
        Scenario.load(tmp_path / "missing.toml")
    p = write(tmp_path, "[model\nomega_n = 1")
    with pytest.raises(ScenarioError, match="not valid TOML"):
        Scenario.load(p)


def test_degree_keys_are_converted(tmp_path):
    text = BASE.format(model_extra="capsize_angle_deg = 60",
                       sim_extra="initial_angle_deg = 10\noutput_step = 0.5") + (
        "[barrier]\nangle_deg = -20\nrestitution = {law = 'exponential', z1 = -0.2}\nscatter = 0.02\nseed = 5\n"
        "[[excitation.harmonic]]\namplitude = 0.1\nomega = 1.1\nphase_deg = 90\n")
    sc = Scenario.load(write(tmp_path, text))
    model, exc, barrier, kw = sc.build()
    assert model.vanishing_angle == pytest.approx(math.radians(60))
    assert barrier.angle == pytest.approx(math.radians(-20))
    assert isinstance(barrier.restitution, sr.RandomRestitution) and barrier.restitution.seed == 5
    assert kw["y0"][0] == pytest.approx(math.radians(10))
    assert exc.harmonics(model)[0, 2] == pytest.approx(math.pi / 2)
    np.testing.assert_allclose(kw["t_eval"], np.arange(0, 5.01, 0.5))
    assert sc.run().status == 0


def test_cli_simulate_writes_netcdf_summary_and_plots(tmp_path):
    out = tmp_path / "run"
    # at the calibrated excitation of issue 13 the tank case capsizes after its first impact; the outputs are
    # checked on a run that keeps impacting, at half the wave moment
    text = re.sub(r"alpha0 = ([0-9.]+)", lambda m: f"alpha0 = {0.5 * float(m.group(1))}",
                  (EXAMPLES / "tank_barrier_-10deg.toml").read_text())
    result = runner.invoke(app, ["simulate", str(write(tmp_path, text, "half.toml")), "-o", str(out),
                                 "--t-end", "10"])
    assert result.exit_code == 0, result.output
    for name in ("result.nc", "summary.json", "time_history.png", "phase_portrait.png"):
        assert (out / name).stat().st_size > 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["impacts"] > 0 and summary["min_roll_angle_deg"] == pytest.approx(-10, abs=1e-6)
    assert summary["impacts_per_forcing_period"] == pytest.approx(
        summary["impacts"] * 2 * math.pi / 4.8 / 10.0)
    ds = xr.open_dataset(out / "result.nc", engine="h5netcdf")
    for name, var in ds.data_vars.items():
        assert "units" in var.attrs and "long_name" in var.attrs, name
    assert ds.sizes["impact"] == summary["impacts"]
    assert float(ds.roll_angle.min()) >= math.radians(-10) - 1e-12


def test_cli_reports_bad_input_in_one_sentence(tmp_path):
    p = write(tmp_path, BASE.format(model_extra="omega_n2 = 1", sim_extra=""))
    result = runner.invoke(app, ["simulate", str(p), "-o", str(tmp_path / "x")])
    assert result.exit_code == 2
    assert "model.omega_n2: unknown key" in result.output and "Traceback" not in result.output
    result = runner.invoke(app, ["tank", "--length", "-1", "--depth", "1"])
    assert result.exit_code == 2 and "length must be positive" in result.output


def test_cli_demo_and_tank(tmp_path):
    result = runner.invoke(app, ["demo", "-o", str(tmp_path / "demo")])
    assert result.exit_code == 0, result.output
    assert len(list((tmp_path / "demo").glob("*/result.nc"))) == 7
    assert (tmp_path / "demo" / "basin_map.png").stat().st_size > 10_000
    text = " ".join(result.output.split())
    assert "floe_leaning: chattering down onto the floe" in text and "settle on the impacting orbit" in text
    result = runner.invoke(app, ["tank", "--length", "10", "--depth", "1", "--modes", "2"])
    k = 2 * 2 * math.pi / 10.0  # mode 2: omega^2 = k g tanh(k H), with the package's g
    assert result.exit_code == 0 and f"{math.sqrt(k * sr.constants.G * math.tanh(k)):.4f}" in result.output
    assert "[rad/s]" in runner.invoke(app, ["tank", "--help"]).output


def test_the_demos_floe_cases_show_what_they_say():
    """One impact per forcing period once settled; leaning on the floe: chattering, sticks at the floe that
    recur, most of the time at rest, no capsize."""
    from shiproll.scenario import Scenario

    ex = Path(sr.__file__).parent / "examples"
    one = Scenario.load(ex / "floe_bouncing.toml")
    res = one.run()
    late = res.impacts["time"] > 30.0
    periods = 30.0 * 4.8 / (2 * math.pi)
    assert not res.capsized and abs(late.sum() / periods - 1.0) < 0.05
    ds = res.to_xarray()
    settled = ds.roll_angle.values[ds.time.values > 30.0]
    assert math.degrees(settled.max()) == pytest.approx(40.3, abs=0.5) and math.degrees(settled.min()) >= -10.0 - 1e-9
    lean = Scenario.load(ex / "floe_leaning.toml").run()
    at_floe = lean.sticks[lean.sticks["kind"] == "barrier"]
    assert not lean.capsized and len(at_floe) >= 10 and len(lean.impacts) > 50
    assert lean.summary(2 * math.pi / 1.5)["stick_time_s"] > 0.5 * 60.0
    assert "chattering" in Scenario.load(ex / "floe_leaning.toml").shows


def test_sloshing_frequency_formula():
    w = sr.tank.sloshing_frequency(4.0, 0.5, mode=np.array([1, 2]))
    k = 2 * np.array([1, 2]) * math.pi / 4.0
    np.testing.assert_allclose(w, np.sqrt(k * sr.model.G_STANDARD * np.tanh(k * 0.5)))
    with pytest.raises(ValueError, match="mode must be a whole number >= 1"):
        sr.tank.sloshing_frequency(4.0, 0.5, mode=0)


def test_to_xarray_units_and_plots_take_an_axes():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from shiproll import plotting

    model = sr.RollModel(1.0, coulomb=0.05)
    res = sr.simulate(model, sr.HarmonicMoment(0.3, 0.8), barrier=sr.Barrier(-0.2, 0.6), y0=(0, 0), t_span=(0, 30))
    ds = res.to_xarray()
    assert ds.roll_angle.attrs["units"] == "rad" and ds.excitation.attrs["units"] == "rad/s^2"
    assert set(ds.stick_kind.values) <= {"friction", "barrier"}
    fig, ax = plt.subplots()
    assert plotting.time_history(res, ax=ax) is fig
    assert ax.get_ylabel() == "roll angle [deg]"
    assert plotting.phase_portrait(res).axes[0].get_xlabel() == "roll angle [deg]"
    plt.close("all")


@pytest.mark.parametrize("section, key, value, what", [
    ("[barrier]\n", "angle", -20, "barrier angle"),
    ("", "model.capsize_angle", 82, "capsize angle"),
    ("", "simulation.initial_angle", 10, "roll angle"),
])
def test_radian_key_with_a_degree_value_is_an_error_naming_the_deg_key(tmp_path, section, key, value, what):
    import warnings

    name = key.split(".")[-1]
    if section:
        text = BASE.format(model_extra="", sim_extra="") + f"{section}{name} = {value}\n"
    elif key.startswith("model"):
        text = BASE.format(model_extra=f"{name} = {value}", sim_extra="")
    else:
        text = BASE.format(model_extra="", sim_extra=f"{name} = {value}")
    p = write(tmp_path, text)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # one error, no warnings on the way (it used to warn twice and run)
        with pytest.raises(ScenarioError, match=rf"{name} = {value} is in radians, which makes "
                                                rf"{math.degrees(value):.0f} deg, beyond any {what} .* write "
                                                rf"{name}_deg = {value}"):
            Scenario.load(p)
    result = runner.invoke(app, ["simulate", str(p), "-o", str(tmp_path / "x")])
    assert result.exit_code == 2 and f"{name}_deg = {value}" in result.output and "Traceback" not in result.output
