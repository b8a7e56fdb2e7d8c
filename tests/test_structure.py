"""The shape of the package: no import cycles, dependencies one way, light imports stay light."""

import ast
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

SRC = Path(__file__).resolve().parents[1] / "src" / "shiproll"
DESCRIPTION = {"shiproll.model", "shiproll.excitation", "shiproll.barrier", "shiproll.waves", "shiproll.constants"}
# the description classes evaluate themselves with the compiled physics, at call time, through this entry only
EVALUATION_ENTRY = "shiproll.engine.evaluate"
# the one factory that reaches up, at call time: RollModel.from_hull builds the model with the hull's BEM and
# damping (the public name sr.RollModel.from_hull); nothing else in the description layer may do so
CALL_TIME_ENTRIES = {("shiproll.model", "shiproll.hull.rollmodel")} | {(d, EVALUATION_ENTRY) for d in DESCRIPTION}


def _module_name(path: Path) -> str:
    rel = path.relative_to(SRC.parent).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(parts)


MODULES = {_module_name(p): p for p in SRC.rglob("*.py")}


def _resolve(module: str, is_package: bool, node) -> list[str]:
    """Modules of shiproll named by one import statement (a submodule where ``from pkg import sub``)."""
    if isinstance(node, ast.Import):
        return [a.name for a in node.names if a.name.split(".")[0] == "shiproll"]
    base = module if is_package else module.rsplit(".", 1)[0]
    if node.level:
        for _ in range(node.level - 1):
            base = base.rsplit(".", 1)[0]
        target = f"{base}.{node.module}" if node.module else base
    else:
        target = node.module or ""
    if target.split(".")[0] != "shiproll":
        return []
    out = []
    for a in node.names:
        sub = f"{target}.{a.name}"
        out.append(sub if sub in MODULES else target)
    return out


def _imports(top_level_only: bool):
    """Edges ``module -> imported module`` among shiproll's modules."""
    edges = {}
    for name, path in MODULES.items():
        tree = ast.parse(path.read_text())
        nodes = tree.body if top_level_only else ast.walk(tree)
        found = set()
        for node in nodes:
            if isinstance(node, (ast.Import, ast.ImportFrom)):
                found.update(t for t in _resolve(name, path.name == "__init__.py", node) if t in MODULES and t != name)
        if not top_level_only:  # the documented call-time entries run after every module is loaded
            found = {t for t in found if (name, t) not in CALL_TIME_ENTRIES}
        edges[name] = found
    return edges


def _cycle(edges):
    """One import cycle as a list of modules, or None (depth-first search)."""
    state, stack = {}, []

    def visit(m):
        state[m] = 1
        stack.append(m)
        for n in sorted(edges[m]):
            # importing a submodule runs its parent packages first: those edges are not cycles
            if m.startswith(n + "."):
                continue
            if state.get(n) == 1:
                return stack[stack.index(n):] + [n]
            if n not in state:
                found = visit(n)
                if found:
                    return found
        stack.pop()
        state[m] = 2
        return None

    for m in sorted(edges):
        if m not in state:
            found = visit(m)
            if found:
                return found
    return None


@pytest.mark.parametrize("top_level_only", [True, False], ids=["module level", "with imports inside functions"])
def test_there_is_no_import_cycle(top_level_only):
    cycle = _cycle(_imports(top_level_only))
    assert cycle is None, " -> ".join(cycle)


def test_the_cycle_finder_finds_a_cycle():
    assert _cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == ["a", "b", "c", "a"]
    assert _cycle({"a.b": {"a"}, "a": {"a.b"}}) is None  # a submodule importing its package


def _layer(module: str) -> int:
    if module in DESCRIPTION or module in {"shiproll._validation", "shiproll._metadata", "shiproll.status",
                                           "shiproll._version"}:
        return 0
    if module.startswith("shiproll.engine") or module == "shiproll._numba_cache":
        return 1
    if module.startswith("shiproll.cli"):
        return 3
    return 2


def test_dependencies_run_one_way():
    bad = []
    for top_level_only in (True, False):
        for m, targets in _imports(top_level_only).items():
            for t in targets:
                if m.startswith(t + "."):
                    continue
                if _layer(t) > _layer(m):
                    bad.append(f"{m} -> {t}")
    assert not bad, "imports against the direction description -> engine -> analyses -> command line: " + ", ".join(bad)


def test_the_engine_does_not_import_the_description_classes():
    for m, targets in _imports(False).items():
        if m.startswith("shiproll.engine"):
            assert not (targets & DESCRIPTION), f"{m} imports {targets & DESCRIPTION}"


def test_record_analysis_does_not_load_the_ensemble_kernels():
    code = ("import sys, shiproll.analysis; "
            "print(sorted(m for m in sys.modules if m.startswith('shiproll.ensemble') or m == 'matplotlib'))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"


def test_the_lyapunov_exponent_is_still_there_when_asked_for():
    import shiproll as sr

    assert callable(sr.analysis.lyapunov)
    with pytest.raises(AttributeError, match="no attribute 'nothing'"):
        sr.analysis.nothing  # noqa: B018


def test_one_version_is_written_once():
    import shiproll
    from importlib.metadata import version

    assert shiproll.__version__ == version("shiproll")
    text = (SRC.parents[1] / "pyproject.toml").read_text()
    project = text.split("[project]")[1].split("\n[")[0]
    assert 'dynamic = ["version"]' in project and "\nversion =" not in project
    assert 'version = { attr = "shiproll._version.__version__" }' in text


def test_the_status_codes_are_one_table():
    from shiproll import status

    codes = [v for k, v in vars(status).items() if k.isupper() and isinstance(v, int)]
    assert len(codes) == len(set(codes))
    assert set(status.MEANINGS) == set(codes) - {status.RUNNING}
    assert set(status.MESSAGES) <= set(status.MEANINGS)
    # no module keeps a table of its own
    for name, path in MODULES.items():
        if name != "shiproll.status":
            assert "STATUS_MEANINGS = {" not in path.read_text() and "_MESSAGES = {" not in path.read_text(), name


def test_the_ensemble_reports_the_engines_codes():
    import shiproll as sr

    ds = sr.ensemble.run(sr.RollModel(1.0), sr.HarmonicMoment(0.1, 1.0), y0=[(0.1, 0.0)], periods=2)
    meanings = dict(zip(ds.status.attrs["flag_values"], ds.status.attrs["flag_meanings"].split()))
    assert meanings == {k: v for k, v in sr.status.MEANINGS.items()}
    assert np.all(ds.status.values == sr.status.DONE)


def test_the_licence_ships_with_the_package():
    from importlib.metadata import files, metadata

    assert metadata("shiproll")["License-Expression"] == "MIT"
    licences = [f for f in files("shiproll") if f.name == "LICENSE"]
    assert licences and "MIT License" in licences[0].read_text()


def test_gravity_is_written_once():
    """One value of g: shiproll.constants.G; no other module writes a value of its own."""
    import re

    from shiproll.constants import G

    pattern = re.compile(r"(?<![\d.])9\.8(?:1|0665)(?!\d)")
    own = []
    for name, path in MODULES.items():
        code = "\n".join(line.split("#")[0] for line in path.read_text().splitlines()
                         if not line.lstrip().startswith((">>>", "...")))
        if name != "shiproll.constants" and re.search(r"\bg\s*=\s*" + pattern.pattern + r"|\bG\s*=\s*" + pattern.pattern, code):
            own.append(name)
    assert not own, f"modules with a gravity of their own (use shiproll.constants.G): {own}"
    assert G == 9.81
    assert re.search(r"\bg\s*=\s*" + pattern.pattern, "def f(x, g=9.80665):") and not pattern.search("19.81")
