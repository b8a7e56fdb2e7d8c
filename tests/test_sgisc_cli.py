"""``shiproll sgisc``: the KVLCC2 section table through levels 1 and 2, files with units, bad input in one sentence."""

import pytest
import xarray as xr
from typer.testing import CliRunner

from shiproll.cli import app

HULL = "tests/data/kvlcc2-hull/sections.csv"
BASE = [ "sgisc", HULL, "--depth", "30", "--lpp", "320", "--kg", "18.6", "--speed", "7.974", "--wave-height", "5.344"]


def test_the_command_writes_the_report_and_the_datasets(tmp_path):
    cases = tmp_path / "cases.csv"
    cases.write_text("wave_length,wave_height,weight\n160,2.667,0.5\n320,5.333,0.5\n")
    out = tmp_path / "out"
    res = CliRunner().invoke(app, BASE + ["--cases", str(cases), "--zeta", "0.0049", "--omega-n", "0.3007",
                                          "--r-pr0", "0.06", "--always-level2", "-o", str(out)])
    assert res.exit_code == 0, res.output
    text = (out / "report.txt").read_text()
    assert "Delta GM1 / GM_C" in text and "C1 = sum W_i C_i" in text
    assert text.count("missing (no standard file given): R_PR, the check 2 roll limit;") == 1
    assert "--standard FILE" in text and "pass r_pr=" not in text
    assert "verdict: not vulnerable - C1 = 0 <= R_PR0 = 0.06" in text
    assert "level 2 check 2 left out: no roll limit" in text
    with xr.open_dataset(out / "parametric_level1.nc", engine="h5netcdf") as ds:
        assert ds.delta_gm_ratio.attrs["units"] == "1" and 0.015 < float(ds.delta_gm_ratio) < 0.03
    with xr.open_dataset(out / "parametric_level2_check1.nc", engine="h5netcdf") as ds:
        assert ds.case_weight.values.tolist() == [0.5, 0.5] and ds.c1.attrs["long_name"].startswith("weighted sum")
        assert ds.stable.dims == ("wave_case", "ship_speed", "wave_heading") and (ds.stable == 1).all()
    assert (out / "parametric_level2_check1.png").stat().st_size > 10_000


def test_check2_writes_its_dataset_and_figure(tmp_path):
    cases = tmp_path / "cases.csv"
    cases.write_text("wave_length,wave_height,weight\n320,5.333,1\n")
    out = tmp_path / "out"
    res = CliRunner().invoke(app, BASE + ["--cases", str(cases), "--zeta", "0.0049", "--omega-n", "0.3007",
                                          "--r-pr0", "0.06", "--always-level2", "--roll-limit-deg", "25",
                                          "--quadratic-damping", "0.05", "--periods", "60", "-o", str(out)])
    assert res.exit_code == 0, res.output
    text = (out / "report.txt").read_text()
    assert "parametric roll, level 2 check 2" in text and "roll limit:" in text and "25.00 deg (given)" in text
    assert "quadratic 0.05 1/rad" in text
    with xr.open_dataset(out / "parametric_level2_check2.nc", engine="h5netcdf") as ds:
        assert ds.roll_amplitude.attrs["units"] == "rad" and float(ds.roll_limit) == pytest.approx(0.4363323, rel=1e-6)
        assert ds.roll_amplitude.dims == ("wave_case", "ship_speed", "wave_heading")
    assert (out / "parametric_level2_check2.png").stat().st_size > 10_000
    res = CliRunner().invoke(app, BASE + ["--roll-limit-deg", "95", "-o", str(tmp_path / "o")])
    assert res.exit_code == 2 and "--roll-limit-deg 95 must lie in (0, 90] degrees" in " ".join(res.output.split())


def test_bad_cases_and_a_missing_frequency_are_one_sentence(tmp_path):
    cases = tmp_path / "cases.csv"
    cases.write_text("wave_length,wave_height,weight\n160,2.667,0.5\n320,5.333,0.4\n")
    res = CliRunner().invoke(app, BASE + ["--cases", str(cases), "--zeta", "0.01", "--omega-n", "0.3",
                                          "-o", str(tmp_path / "o")])
    assert res.exit_code == 2 and "sum to 0.9, not 1" in " ".join(res.output.split())
    cases.write_text("wave_length,wave_height,weight\n320,5.333,1\n")
    res = CliRunner().invoke(app, BASE + ["--cases", str(cases), "--zeta", "0.01", "-o", str(tmp_path / "o")])
    assert res.exit_code == 2 and "give --omega-n [rad/s] or --kxx [m]" in " ".join(res.output.split())
    res = CliRunner().invoke(app, [a if a != "7.974" else "-1" for a in BASE] + ["-o", str(tmp_path / "o")])
    assert res.exit_code == 2 and "speed must be zero or positive" in " ".join(res.output.split())


DEAD = ["sgisc", HULL, "--depth", "30", "--lpp", "320", "--kg", "18.6", "--wind-area", "3744", "--wind-lever",
        "18.12", "--theta1-deg", "20"]


def test_the_dead_ship_condition_writes_its_report_datasets_and_figure(tmp_path):
    scatter = tmp_path / "scatter.csv"
    scatter.write_text("hs,9.5\n6.5,0.6\n9.5,0.4\n")
    out = tmp_path / "out"
    res = CliRunner().invoke(app, DEAD + ["--downflooding-deg", "2", "--scatter", str(scatter), "--hours", "0.01",
                                          "--realisations", "3", "--components", "16", "--zeta", "0.05",
                                          "--omega-n", "0.3", "--wind-speed", "20", "--r-ds0", "0.5", "-o", str(out)])
    assert res.exit_code == 0, res.output
    text = (out / "report.txt").read_text()
    assert "dead-ship condition, level 1" in text and "lw1 = P A Z / (1000 g Delta)" in text
    assert "theta2 = min(theta_f, 50 deg, theta_c):     2.000 deg" in text and "verdict: vulnerable - area b =" in text
    assert "dead-ship condition, level 2" in text and "C = sum W_i C_S,i" in text
    assert "not found: " in text and "R_DS0;" not in text  # given, so not asked for
    assert "pass " not in text and "give --hours" in text  # the API's words said as options
    with xr.open_dataset(out / "dead_ship_level1.nc", engine="h5netcdf") as ds:
        assert ds.area_a.attrs["units"] == "m rad" and float(ds.steady_wind_heeling_lever) > 0
        assert float(ds.gm) == pytest.approx(5.670, abs=5e-3) and float(ds.area_ratio) < 1
    with xr.open_dataset(out / "dead_ship_level2.nc", engine="h5netcdf") as ds:
        assert ds.short_term_index.dims == ("hs", "tz") and float(ds.r_ds0) == 0.5
        assert (ds.sea_state_wind_speed == 20.0).all()
    assert (out / "dead_ship_level1.png").stat().st_size > 10_000
    assert (out / "dead_ship_level2.png").stat().st_size > 10_000
    assert not (out / "parametric_level1.nc").exists()


def test_dead_ship_options_in_error_are_one_sentence(tmp_path):
    def run(args):
        res = CliRunner().invoke(app, args + ["-o", str(tmp_path / "o")])
        return res.exit_code, " ".join(res.output.split())

    code, text = run(BASE[:8])
    assert code == 2 and "nothing to check" in text
    code, text = run([a for a in DEAD if a not in ("--theta1-deg", "20")] + ["--x1", "1", "--x2", "1", "--k", "1"])
    assert code == 2 and "needs s" in text and "give them as --x1, --x2, --k, --s), or give --theta1-deg" in text
    code, text = run(DEAD[:8] + ["--wind-lever", "18", "--theta1-deg", "20"])
    assert code == 2 and "give --wind-area [m^2]" in text
    code, text = run([a if a != "3744" else "-1" for a in DEAD])
    assert code == 2 and "--wind-area must be positive" in text
    code, text = run(DEAD + ["--downflooding-deg", "120"])
    assert code == 2 and "--downflooding-deg 120 must lie in (0, 90] degrees" in text
    code, text = run(DEAD + ["--scatter", "x.csv"])
    assert code == 2 and "give --hours" in text
    code, text = run(DEAD + ["--hours", "1", "--r-ds0", "0.1"])
    assert code == 2 and "--hours, --r-ds0 belong to dead-ship level 2: give its sea states with --scatter" in text


def test_dead_ship_level2_simulates_the_roll_model_file_with_its_hulls_wave_moment(tmp_path):
    """--roll-model: the scenario written by shiproll hull (model and F4 table) drives level 2."""
    import numpy as np

    w = np.linspace(0.1, 2.0, 12)
    f4 = 4e7 * w**2 * np.exp(-1j * w)
    model = tmp_path / "roll_model.toml"
    model.write_text(f"""[model]
omega_n = 0.3
zeta = 0.02
capsize_angle_deg = 60.0
[model.wave_moment]
total_inertia = 5.0e10
omega = [{", ".join(repr(float(x)) for x in w)}]
heading_deg = [90.0]
f4_real = [[{", ".join(repr(float(x)) for x in f4.real)}]]
f4_imag = [[{", ".join(repr(float(x)) for x in f4.imag)}]]
[simulation]
t_end = 10.0
""")
    scatter = tmp_path / "scatter.csv"
    scatter.write_text("hs,9.5\n6.5,1.0\n")
    args = DEAD + ["--downflooding-deg", "2", "--scatter", str(scatter), "--hours", "0.01", "--realisations", "2",
                   "--components", "16", "--roll-model", str(model), "-o", str(tmp_path / "out")]
    res = CliRunner().invoke(app, args)
    assert res.exit_code == 0, res.output
    text = (tmp_path / "out" / "report.txt").read_text()
    assert "the hull's F4 / I_total (scenario table)" in text
    res = CliRunner().invoke(app, args + ["--zeta", "0.05"])
    assert res.exit_code == 2 and "--zeta and --roll-model both give the damping" in " ".join(res.output.split())
    plain = tmp_path / "plain.toml"
    plain.write_text("[model]\nomega_n = 0.3\nzeta = 0.02\n[simulation]\nt_end = 10.0\n")
    res = CliRunner().invoke(app, [a if a != str(model) else str(plain) for a in args])
    assert res.exit_code == 2 and "carries no hull F4" in " ".join(res.output.split())
