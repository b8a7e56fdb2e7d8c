"""The product speaks to its users: no line of the README, the documentation, the package, the examples or the
benchmarks speaks of how the package was made, or cites a section of a document that does not ship with it."""

from __future__ import annotations

import re
import subprocess

import pytest

from _docs import ROOT

MAKING = re.compile(r"(?i:\bissues?\s+\d+|\bissue's\b|\bsessions?\b|\bthe task\b|\bwork periods?\b)|\bSPEC\b|TASK_BRIEF")


def shipped_files():
    out = subprocess.run(["git", "ls-files", "README.md", "docs", "src", "examples", "benchmarks"], cwd=ROOT,
                         capture_output=True, text=True, check=True).stdout.split()
    return [ROOT / f for f in out if f.endswith((".md", ".py", ".toml", ".txt"))]


def test_no_line_speaks_of_the_making():
    files = shipped_files()
    assert len(files) > 50
    hits = [f"{p.relative_to(ROOT)}:{i}: {line.strip()[:80]}" for p in files
            for i, line in enumerate(p.read_text(errors="replace").splitlines(), 1) if MAKING.search(line)]
    assert not hits, "\n".join(hits)


@pytest.mark.parametrize("line", ["as issue 13 asked", "this session", "see SPEC 4", "the task named it"])
def test_the_check_sees_each_kind_of_line(line):
    assert MAKING.search(line)


def test_the_readme_is_a_front_page():
    assert len((ROOT / "README.md").read_text().splitlines()) < 300
