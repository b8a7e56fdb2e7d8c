"""One command-line app: every command registered explicitly, one range syntax."""

import subprocess
import sys

import numpy as np
import pytest

from shiproll.cli import app
from shiproll.cli._common import parse_range

EXPECTED = {"simulate", "demo", "tank", "analyze", "identify", "sweep", "herm", "verify", "basins", "erosion",
            "bifurcation", "hull", "seaway", "sgisc", "tank-study"}


def _names():
    names = {c.name or c.callback.__name__ for c in app.registered_commands}
    return names | {g.name for g in app.registered_groups}


def test_every_command_is_registered():
    assert _names() == EXPECTED


def test_a_missing_command_module_is_an_error_not_a_vanished_command():
    code = "import sys; sys.modules['shiproll.cli.resonance'] = None; import shiproll.cli"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert out.returncode != 0 and "shiproll.cli.resonance" in out.stderr and "Error" in out.stderr


@pytest.mark.parametrize("text, expected", [
    ("0:1:5", [0.0, 0.25, 0.5, 0.75, 1.0]),        # count: an integer
    ("0:1:0.25", [0.0, 0.25, 0.5, 0.75, 1.0]),     # step: a decimal point
    ("0:1:2.5e-1", [0.0, 0.25, 0.5, 0.75, 1.0]),   # step: an exponent
    ("2:2:1", [2.0]),
    ("-1:1:1.0", [-1.0, 0.0, 1.0]),
])
def test_ranges_read_start_stop_count_or_step(text, expected):
    np.testing.assert_allclose(parse_range("--x", text), expected)


@pytest.mark.parametrize("text, message", [
    ("1:0:3", "--x '1:0:3' needs start <= stop"),
    ("0:1:0", "--x '0:1:0': the count 0 must be at least 1"),
    ("0:1:-0.5", "--x '0:1:-0.5': the step -0.5 must be positive"),
    ("0:1", "--x '0:1' must read start:stop:count"),
    ("a:1:3", "--x 'a:1:3' must read start:stop:count"),
    ("0:inf:3", "--x '0:inf:3' must hold finite numbers"),
])
def test_bad_ranges_get_one_sentence(text, message):
    with pytest.raises(ValueError, match=message.replace("(", r"\(")):
        parse_range("--x", text)


def test_an_options_dataclass_is_one_command_with_required_and_shared_options(tmp_path):
    """options_command: the fields of a kw_only frozen dataclass are the command's options (a field without a
    default is required, wherever it stands); a shared Annotated type keeps its flag and help; the body gets one
    object of the values given."""
    import dataclasses
    from pathlib import Path
    from typing import Annotated

    import typer
    from typer.testing import CliRunner

    from shiproll.cli._common import OutputFolder, options_command

    @dataclasses.dataclass(frozen=True, kw_only=True)
    class Opts:
        level: Annotated[float, typer.Option("--level", help="a level [m]")] = 0.5
        count: Annotated[int, typer.Option("--count", help="how many")]
        output: OutputFolder = Path("out")

    seen = []

    @options_command(Opts)
    def body(o: Opts):
        """Say what was given."""
        seen.append(o)

    one = typer.Typer()
    one.command()(body)
    res = CliRunner().invoke(one, ["--level", "2"])
    assert res.exit_code == 2 and "Missing option '--count'" in res.output and not seen
    res = CliRunner().invoke(one, ["--count", "3", "-o", str(tmp_path)])
    assert res.exit_code == 0, res.output
    assert seen == [Opts(level=0.5, count=3, output=tmp_path)]
    helptext = " ".join(CliRunner().invoke(one, ["--help"], terminal_width=200).output.split())
    assert "Say what was given." in helptext and "output folder" in helptext and "--count" in helptext
