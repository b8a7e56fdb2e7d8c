"""The README's Python examples run as written."""

import re
from pathlib import Path

import pytest

README = Path(__file__).resolve().parents[1] / "README.md"
BLOCKS = re.findall(r"```python\n(.*?)```", README.read_text(), flags=re.S)


@pytest.mark.parametrize("code", BLOCKS, ids=[f"block{i}" for i in range(len(BLOCKS))])
def test_readme_example_runs(code, monkeypatch):
    monkeypatch.chdir(README.parent)  # the examples are written to run from a checkout
    exec(compile(code, str(README), "exec"), {})


def test_readme_has_the_two_setup_commands():
    setup = README.read_text().split("<!-- setup:begin -->")[1].split("<!-- setup:end -->")[0]
    cmds = [line for line in setup.splitlines() if line.startswith((".venv", "python"))]
    assert len(cmds) == 2 and "shiproll demo" in cmds[0] and "pytest" in cmds[1]
