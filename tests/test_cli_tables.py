"""Tables the command line prints: units in brackets survive (rich would read ``[deg]`` as markup), case
names are never cut at 80 columns (piped output), and the tank command lists every free-surface mode."""

from __future__ import annotations

import io
import math

import numpy as np
import pytest
import xarray as xr
from rich.console import Console
from typer.testing import CliRunner

import shiproll as sr
from shiproll.cli import app
from shiproll.cli.run import _summary_table

runner = CliRunner()


def render(table, width=80) -> str:
    buf = io.StringIO()
    Console(file=buf, width=width, color_system=None).print(table)
    return buf.getvalue()


def test_summary_table_keeps_units_and_whole_case_names_at_80_columns():
    def row(case):
        return {"case": case, "status": "finished", "min_roll_angle_deg": -20.0, "max_roll_angle_deg": 31.5,
                "impacts": 12, "impacts_per_forcing_period": 0.5, "stick_time_s": 0.0, "capsized": True,
                "capsize_time_s": 123.456}

    names = ["tank_barrier_-40deg", "tank_barrier_-10deg", "tank_no_barrier"]  # the demo's cases
    out = render(_summary_table([row(n) for n in names]))
    assert all(len(line.rstrip()) <= 80 for line in out.splitlines())
    assert all(n in out for n in names) and "…" not in out
    assert out.count("[deg]") == 2 and out.count("[s]") == 2 and "123.456" in out
    long = "tank_barrier_-40deg_with_a_much_longer_name"
    out = render(_summary_table([row(long), row(names[0])]))
    assert "…" not in out and "123.456" in out  # folded onto more lines, never cut
    assert long in "".join(line.split()[0] if line.strip() else "" for line in out.splitlines())


def test_sweep_and_attractor_tables_keep_their_units():
    from shiproll.cli.resonance import _sweep_table

    ds = xr.Dataset({"roll_peak_amplitude": ("omega", [0.1, 0.2, 0.1]), "phase_shift": ("omega", [10.0, 90.0, 170.0])},
                    coords={"omega": [1.0, 1.4, 1.8], "direction": "up", "moment": 0.01})
    out = render(_sweep_table(ds), width=100)
    assert "[rad/s]" in out and "[deg]" in out


def test_tank_lists_every_mode_and_marks_the_even_ones():
    result = runner.invoke(app, ["tank", "--length", "10", "--depth", "1", "--modes", "2"], terminal_width=80)
    assert result.exit_code == 0, result.output
    out = result.output
    assert "omega [rad/s]" in out.replace("\n", " ") or "[rad/s]" in out
    w = [sr.tank.free_surface_frequency(10.0, 1.0, n) for n in (1, 2, 3, 4)]
    for value in w:
        assert f"{value:.4f}" in out
    assert f"{sr.tank.sloshing_frequency(10.0, 1.0, 1):.4f}" in out  # the paper's m = 1 is n = 2
    assert "(paper m=1)" in out and "(paper m=2)" in out and out.count("│ antisymmetric") == 2
    np.testing.assert_allclose(sr.tank.free_surface_frequency(10.0, 1.0, np.array([2, 4])),
                               sr.tank.sloshing_frequency(10.0, 1.0, np.array([1, 2])))
    k = math.pi / 10.0
    assert w[0] == pytest.approx(math.sqrt(k * sr.model.G_STANDARD * math.tanh(k)))
    with pytest.raises(ValueError, match="n must be a whole number >= 1"):
        sr.tank.free_surface_frequency(10.0, 1.0, 0)


def test_help_texts_and_readme_say_the_thing_not_an_internal_spec_number():
    import re
    from pathlib import Path

    import click
    from typer.main import get_command

    found = []

    def walk(cmd, path):
        text = cmd.get_help(click.Context(cmd, info_name=" ".join(path)))
        if re.search(r"SPEC\s*\d", text):
            found.append(" ".join(path))
        for name, sub in getattr(cmd, "commands", {}).items():
            walk(sub, path + [name])

    walk(get_command(app), ["shiproll"])
    assert not found, found
    from _docs import pages

    for p in pages():
        assert not re.search(r"SPEC\s*\d", p.read_text()), p


def test_a_cold_engine_is_announced(tmp_path, monkeypatch):
    """The first run compiles for several seconds; the command says so instead of sitting silent."""
    from pathlib import Path

    import shiproll.cli.run as cli
    from shiproll.cli import _common as _cli_util

    assert _cli_util.engine_cached() in (True, False)
    monkeypatch.setattr(cli, "engine_cached", lambda: False)
    tank = Path(sr.__file__).parent / "examples" / "tank_no_barrier.toml"
    result = runner.invoke(app, ["simulate", str(tank), "--t-end", "5", "-o", str(tmp_path / "o")])
    assert result.exit_code == 0, result.output
    # off a terminal the status is a plain line, then one with the time it took
    note = [ln for ln in result.output.splitlines() if ln.startswith("first run: compiling the simulation engine")]
    assert len(note) == 2 and note[0].endswith("...") and ": done in " in note[1]
    assert ": done in " in result.output


class _Null:
    def __enter__(self):
        return self

    def __exit__(self, *exc):
        return False
