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
