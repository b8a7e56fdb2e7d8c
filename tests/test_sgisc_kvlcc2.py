"""The KVLCC2 through every second-generation check: the README prints the whole printout of
``examples/kvlcc2_sgisc.py``; the cheap levels are checked against it here, the whole of it in the slow test."""

import importlib.util
import logging
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def _example():
    spec = importlib.util.spec_from_file_location("kvlcc2_sgisc", ROOT / "examples" / "kvlcc2_sgisc.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _readme_block() -> str:
    from _docs import page

    text = page("guide/sgisc.md")
    block = re.search(r"<summary>the five reports</summary>\n\n```text\n(.*?)```", text, flags=re.S)
    assert block, "the README's KVLCC2 reports block is missing"
    return block.group(1).rstrip("\n")


def test_the_readme_prints_parametric_level1_and_dead_ship_level1_as_computed():
    k = _example()
    from shiproll.sgisc import dead_ship_level1, parametric_level1

    hull = k.ship()
    block = _readme_block()
    level1 = parametric_level1(hull, kg=k.KG, wave_height=0.0167 * k.L, service_speed=15.5 * k.KNOT)
    import math

    dead1 = dead_ship_level1(hull, kg=k.KG, lateral_area=k.AREA, area_centre_height=k.CENTRE,
                             theta1=math.radians(20.0))
    for report in (level1.report(missing=False), dead1.report(missing=False)):
        assert report in block  # every line, every digit, in order


@pytest.mark.slow
def test_the_readme_prints_the_whole_kvlcc2_run():
    logging.getLogger("capytaine").setLevel(logging.ERROR)
    k = _example()
    assert k.text(*k.run()) == _readme_block()
