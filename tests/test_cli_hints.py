"""What the command line assumes it says, what does not apply it refuses, and its hints print as written."""

import sys

import pytest
from typer.testing import CliRunner

from shiproll.cli import app
from shiproll.cli._common import fail

# two stations of a 10 m prism: beam 4 m, draught 2 m, no depth in the table
STATIONS = "x,beam,draught,area,bilge_radius\n0,4,2,7,1.53\n10,4,2,7,1.53\n"


def words(text):
    return " ".join(text.split())


@pytest.fixture
def table(tmp_path):
    path = tmp_path / "stations.csv"
    path.write_text(STATIONS)
    return path


@pytest.fixture
def no_capytaine(tmp_path, monkeypatch):
    """An installation without the [hull] extra's Capytaine (and an empty BEM cache)."""
    monkeypatch.setenv("SHIPROLL_CACHE", str(tmp_path / "cache"))
    monkeypatch.setitem(sys.modules, "capytaine", None)


def test_the_error_prints_square_brackets_as_written(capsys):
    with pytest.raises(Exception):  # typer.Exit
        fail("period must be positive [s]; pip install 'shiproll[hull]'")
    assert words(capsys.readouterr().out) == "error: period must be positive [s]; pip install 'shiproll[hull]'"


def test_without_capytaine_the_install_hint_names_the_extra(table, tmp_path, no_capytaine):
    res = CliRunner().invoke(app, ["hull", str(table), "--depth", "3", "--kg", "1.0", "--kxx", "1.6",
                                   "-o", str(tmp_path / "o")])
    assert res.exit_code == 2
    assert "error: radiation needs Capytaine: pip install 'shiproll[hull]'" in words(res.output)


def test_hull_says_the_depth_it_assumed_for_a_table(table, tmp_path, no_capytaine):
    # the hull is loaded (and the line printed) before the BEM, which this installation lacks
    args = ["hull", str(table), "--kg", "1.0", "--kxx", "1.6", "-o", str(tmp_path / "o")]
    res = CliRunner().invoke(app, args)
    lines = res.output.splitlines()
    assert "depth: 1.5 x draught = 1.5 x 2 m = 3 m assumed; give --depth" in lines  # one line, unwrapped
    res = CliRunner().invoke(app, args[:2] + ["--depth", "3.5"] + args[2:])
    assert "assumed" not in res.output


@pytest.mark.parametrize("command", [["hull", "--kxx", "1.6"], ["sgisc", "--speed", "1", "--wave-height", "0.2"]])
def test_units_are_refused_for_a_section_table(table, tmp_path, command):
    for unit in ("ft", "furlong"):
        res = CliRunner().invoke(app, [command[0], str(table), "--kg", "1.0", *command[1:], "--units", unit,
                                       "-o", str(tmp_path / "o")])
        assert res.exit_code == 2
        assert (f"error: --units applies to mesh files only; a section table is read in metres, so drop --units "
                f"{unit}") in words(res.output)
    assert not (tmp_path / "o").exists()


def test_off_a_terminal_long_work_says_what_runs_in_plain_lines():
    """A pipe or a log gets a line when the work starts and one with the time it took, and counted progress."""
    import io

    from rich.console import Console

    from shiproll._progress import progress, status

    out = io.StringIO()
    log = Console(file=out, width=200)
    assert not log.is_terminal
    with status("balancing the hull in the waves ...", console=log):
        pass
    with progress("BEM", 3, console=log) as p:
        for _ in range(3):
            p.advance()
    lines = out.getvalue().splitlines()
    assert lines[0] == "balancing the hull in the waves ..."
    assert lines[1].startswith("balancing the hull in the waves: done in ") and lines[1].endswith(" s")
    assert lines[-1].startswith("BEM: 3/3 (") and "\x1b" not in out.getvalue()


def test_bilge_keels_take_the_pythons_order(tmp_path):
    """--bilge-keels BREADTH,LENGTH as sr.hull.BilgeKeels(breadth, length); the other order is refused."""
    from typer.testing import CliRunner

    from shiproll.cli import app

    res = CliRunner().invoke(app, ["hull", "tests/data/kvlcc2-hull/sections.csv", "--kg", "18.6", "--kxx", "23.2",
                                   "--depth", "30", "--bilge-keels", "40,0.4", "-o", str(tmp_path / "o")])
    text = " ".join(res.output.split())
    assert res.exit_code == 2 and "the order is BREADTH,LENGTH (as sr.hull.BilgeKeels(breadth, length)): give 0.4,40" in text


def test_angles_are_said_in_degrees_beside_radians():
    """The capsize message and identify's table give each angle in degrees as well (the notes speak degrees)."""
    import math

    import shiproll as sr

    r = sr.simulate(sr.RollModel.from_capsize_angle(1.0, 0.5), sr.HarmonicMoment(2.0, 1.0), y0=(0.1, 0.0),
                    t_span=(0.0, 20.0))
    assert r.capsized and f"0.5 rad = {math.degrees(0.5):.4g} deg" in r.message


def test_identify_gives_the_release_angle_in_degrees_too(tmp_path):
    from typer.testing import CliRunner

    from shiproll.cli import app

    res = CliRunner().invoke(app, ["identify", "decay", "tests/data/kvlcc2/model_test_21337_roll_24-44s.csv",
                                   "--angle-column", "phi", "-o", str(tmp_path / "d")])
    assert res.exit_code == 0, res.output
    row = [ln for ln in res.output.splitlines() if "release_angle" in ln][0]
    value = float(row.split("│")[2])
    assert f"{__import__('math').degrees(value):.4g} deg" in row


def test_basins_take_the_velocities_in_degrees_too():
    import math

    from shiproll.cli.global_dynamics import velocity_range

    assert velocity_range(None, "-90:90") == (math.radians(-90.0), math.radians(90.0))
    assert velocity_range("-1:2", None) == (-1.0, 2.0) and velocity_range(None, None) == (-3.0, 3.0)
    with pytest.raises(ValueError, match=r"give the initial roll velocities once: --dphi \[rad/s\] or --dphi-deg"):
        velocity_range("-1:1", "-30:30")


def test_a_run_too_short_for_a_rate_shows_no_impacts_per_period():
    from shiproll.cli.run import _per_period

    assert _per_period({"impacts_per_forcing_period": 1.423, "duration_s": 0.92, "impacts": 1}) == "-"
    assert _per_period({"impacts_per_forcing_period": 1.004, "duration_s": 60.0, "impacts": 46}) == "1.004"


def test_the_command_line_installs_its_warning_printer_once():
    import warnings

    from typer.testing import CliRunner

    from shiproll import cli

    with warnings.catch_warnings():
        for _ in range(2):
            CliRunner().invoke(cli.app, ["tank", "--length", "10", "--depth", "1"])
        assert warnings.showwarning is cli._show and cli._show.original is not cli._show
