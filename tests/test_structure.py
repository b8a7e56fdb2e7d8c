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


# description -> engine -> analyses -> the hull and parametric roll -> the seaway and the criteria -> plots ->
# command line; the package's own __init__ and its example data sit on top
LAYERS = (("description", 0), ("engine", 1), ("analyses", 2), ("hull and parametric roll", 3),
          ("seaway and criteria", 4), ("plotting", 5), ("command line", 6), ("package", 7))
SHARED = {"shiproll._validation", "shiproll._metadata", "shiproll.status", "shiproll._version", "shiproll.constants",
          "shiproll._progress"}


def _layer(module: str) -> int:
    if module in DESCRIPTION or module in SHARED:
        return 0
    if module.startswith("shiproll.engine") or module == "shiproll._numba_cache":
        return 1
    if module.startswith(("shiproll.hull", "shiproll.parametric")):
        return 3
    if module.startswith(("shiproll.seaway", "shiproll.sgisc")):
        return 4
    if module.startswith("shiproll.plotting"):
        return 5
    if module.startswith("shiproll.cli"):
        return 6
    if module in ("shiproll", "shiproll.examples") or module.startswith("shiproll.examples."):
        return 7
    return 2


def _upward(edges, call_time):
    """Imports against the layers; a result's ``.plot()`` may reach plotting at call time (the one exception)."""
    bad = []
    for m, targets in edges.items():
        for t in targets:
            if m.startswith(t + ".") or (call_time and t.startswith("shiproll.plotting")):
                continue
            if _layer(t) > _layer(m):
                bad.append(f"{m} -> {t}")
    return bad


def test_dependencies_run_one_way():
    bad = _upward(_imports(True), False) + _upward(_imports(False), True)
    assert not bad, ("imports against the direction description -> engine -> analyses -> hull, parametric -> "
                     "seaway, sgisc -> plotting -> command line: " + ", ".join(bad))


def test_the_layer_check_fails_on_an_upward_import():
    edges = {"shiproll.hull.bem": {"shiproll.seaway.run"}, "shiproll.identify.decay": {"shiproll.plotting.records"},
             "shiproll.simulate": {"shiproll.sgisc.assess"}}
    assert _upward(edges, True) == ["shiproll.hull.bem -> shiproll.seaway.run", "shiproll.simulate -> shiproll.sgisc.assess"]
    assert "shiproll.identify.decay -> shiproll.plotting.records" in _upward(edges, False)


def _package(module: str) -> str:
    return ".".join(module.split(".")[:2])


def _private_imports(modules) -> list[str]:
    """``module -> target:name`` where a private name (or a private module) is imported from another package."""
    out = []
    for name, path in modules.items():
        tree = ast.parse(path.read_text())
        for node in ast.walk(tree):
            if not isinstance(node, ast.ImportFrom):
                continue
            for alias, target in zip(node.names, _resolve(name, path.name == "__init__.py", node)):
                if target in SHARED or target == "shiproll._numba_cache" or _package(target) == _package(name):
                    continue
                private_module = any(p.startswith("_") for p in target.split(".")[1:] if p != "__init__")
                if private_module or alias.name.startswith("_"):
                    out.append(f"{name} -> {target}:{alias.name}")
    return out


def test_no_private_name_crosses_a_package():
    bad = _private_imports(MODULES)
    assert not bad, "private names imported from another package (make them public where they are shared): " + ", ".join(bad)


def test_the_private_import_check_finds_one(tmp_path):
    pkg = tmp_path / "shiproll" / "seaway"
    pkg.mkdir(parents=True)
    (pkg / "x.py").write_text("from ..simulate import _hidden\nfrom ..hull._kernels import wet_vertices\n"
                              "from .y import _fine\n")
    mods = {"shiproll.seaway.x": pkg / "x.py"}
    assert _private_imports(mods) == ["shiproll.seaway.x -> shiproll.simulate:_hidden",
                                      "shiproll.seaway.x -> shiproll.hull._kernels:wet_vertices"]


def test_plots_are_drawn_in_plotting_only():
    """matplotlib is imported in plotting/ and, to select the backend and save files, in the command line's
    shared helpers; nowhere else."""
    allowed = {"shiproll.cli._common"}
    bad = [name for name, path in MODULES.items()
           if not name.startswith("shiproll.plotting") and name not in allowed
           and any(isinstance(n, (ast.Import, ast.ImportFrom)) and "matplotlib" in ast.unparse(n)
                   for n in ast.walk(ast.parse(path.read_text())))]
    assert not bad, f"modules drawing outside shiproll.plotting: {bad}"


def test_knots_are_converted_once():
    import re

    from shiproll.constants import KNOT

    own = [name for name, path in MODULES.items() if name != "shiproll.constants"
           and re.search(r"0\.5144(?:44)?\d*(?!\d)", "\n".join(line.split("#")[0] for line in path.read_text().splitlines()
                                                            if not line.lstrip().startswith(">>>")))]
    assert not own, f"modules with a knot of their own (use shiproll.constants.KNOT): {own}"
    assert KNOT == 1852.0 / 3600.0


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


def test_every_package_says_what_lives_where():
    """A "For developers" paragraph in each package's __init__."""
    missing = [name for name, path in MODULES.items() if path.name == "__init__.py" and name != "shiproll"
               and "For developers" not in (ast.get_docstring(ast.parse(path.read_text())) or "")]
    assert not missing, f"packages without a 'For developers' paragraph: {missing}"
