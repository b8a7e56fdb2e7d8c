"""Every example in the package's docstrings runs and prints what it says (numpydoc ``Examples`` sections)."""

from __future__ import annotations

import doctest
import importlib
import inspect
import pkgutil
import re

import pytest

import shiproll


def modules():
    for info in pkgutil.walk_packages(shiproll.__path__, prefix="shiproll."):
        if info.name.startswith("shiproll.examples"):
            continue
        try:
            yield importlib.import_module(info.name)
        except ImportError as exc:  # an optional extra that is not installed (the hull's Capytaine)
            pytest.fail(f"{info.name} does not import: {exc}")


def test_docstring_examples_run(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # examples that write files write them here
    flags = doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE
    failed, attempted, where = 0, 0, []
    for mod in modules():
        result = doctest.testmod(mod, optionflags=flags, report=False, verbose=False)
        failed += result.failed
        attempted += result.attempted
        if result.failed:
            where.append(mod.__name__)
    assert failed == 0, f"docstring examples fail in {where}"
    assert attempted > 700  # measured: 782 example lines


PUBLIC = ("shiproll", "shiproll.hull", "shiproll.seaway", "shiproll.sgisc", "shiproll.identify", "shiproll.resonance",
          "shiproll.analysis", "shiproll.basins", "shiproll.parametric", "shiproll.coupled")
_SKIP = doctest.OPTIONFLAGS_BY_NAME["SKIP"]


def public_objects():
    """``(module.name, object)`` for every class and function in the ``__all__`` of the public modules
    (the tables among them, plain dicts such as ``sgisc.FOUND``, carry no docstring of their own)."""
    out = []
    for modname in PUBLIC:
        mod = importlib.import_module(modname)
        for name in mod.__all__:
            obj = getattr(mod, name)
            if inspect.isclass(obj) or inspect.isroutine(obj):
                out.append((f"{modname}.{name}", obj))
    return out


def missing_examples(objects):
    """The names among ``objects`` whose docstring has no numpydoc ``Examples`` section with a line that runs."""
    parser = doctest.DocTestParser()
    missing = []
    for name, obj in objects:
        doc = inspect.getdoc(obj) or ""
        section = re.search(r"^Examples\n-{8,}\n(.*?)(?=^\w[\w ]*\n-{3,}\n|\Z)", doc, re.M | re.S)
        runnable = [e for e in parser.get_examples(section.group(1))
                    if not e.options.get(_SKIP)] if section else []
        if not runnable:
            missing.append(name)
    return missing


def test_every_public_name_has_a_runnable_example():
    objects = public_objects()
    assert len(objects) > 120  # measured: 134 classes and functions
    assert missing_examples(objects) == []


def test_the_example_check_fails_without_examples():
    def bare():
        """No example here."""

    def skipped():
        """Only a skipped one.

        Examples
        --------
        >>> 1 + 1  # doctest: +SKIP
        2
        """

    def elsewhere():
        """An example outside the section does not count.

        >>> 1 + 1
        2

        Examples
        --------
        See above.
        """

    def good():
        """A runnable one.

        Examples
        --------
        >>> 1 + 1
        2
        """

    objs = [("bare", bare), ("skipped", skipped), ("elsewhere", elsewhere), ("good", good)]
    assert missing_examples(objs) == ["bare", "skipped", "elsewhere"]
