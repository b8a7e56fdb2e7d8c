"""The criteria's values supplied once in a standard file: the shipped template is empty, a filled file gives
verdicts, a partial one names what is missing in one line. Every value here is fictitious, written for the test."""

import math
import tomllib

import pytest

from shiproll.hull import Hull
from shiproll.sgisc import Standard, assess_dead_ship, assess_parametric_roll, template_path
from shiproll.sgisc.standard import FIELDS

L, B, D, T, KG, H = 200.0, 10.0, 10.0, 5.0, 3.0, 2.0
FICTITIOUS = "fictitious, written for this test"

FILLED = f"""
[r_pr]
value = 0.5
source = "{FICTITIOUS}"
[level1_wave]
length_over_L = 1.0
height_over_L = 0.01
source = "{FICTITIOUS}"
[r_pr0]
value = 0.9
source = "{FICTITIOUS}"
[r_pr1]
value = 0.8
source = "{FICTITIOUS}"
[check2_roll_limit]
value_deg = 30.0
source = "{FICTITIOUS}"
[level2_cases]
wave_length = [200.0]
wave_height = [2.0]
weight = [1.0]
source = "{FICTITIOUS}"
[weather_x1]
b_over_d = [1.0, 3.0]
x1 = [1.2, 0.8]
source = "{FICTITIOUS}"
[weather_x2]
c_b = [0.5, 1.0]
x2 = [0.7, 1.1]
source = "{FICTITIOUS}"
[weather_k]
ak_over_lb = [0.0, 0.1]
k = [1.0, 0.6]
source = "{FICTITIOUS}"
[weather_s]
roll_period = [1.0, 60.0]
s = [0.1, 0.03]
source = "{FICTITIOUS}"
"""


@pytest.fixture(scope="module")
def box():
    return Hull.box(length=L, beam=B, depth=D, n=(2, 1, 1))


def test_the_template_has_every_field_and_every_field_empty():
    data = tomllib.loads(template_path().read_text())
    assert list(data) == list(FIELDS)
    for name, body in data.items():
        assert set(body) == set(FIELDS[name][1]) | {"source"}
        assert all(v in ("", []) for v in body.values()), name
    assert Standard.from_toml(template_path()).values == {}


def test_a_filled_standard_gives_verdicts_and_cites_its_sources(box, tmp_path):
    path = tmp_path / "standard.toml"
    path.write_text(FILLED)
    std = Standard.from_toml(path)
    a = assess_parametric_roll(box, kg=KG, service_speed=3.0, draught=T, zeta=0.05, omega_n=0.6, n_crests=4,
                               n_crests_level2=4, n_speeds=3, n_speeds_check2=2, periods=60, always_level2=True,
                               standard=std)
    assert [r.outcome for r in a.results] == ["not vulnerable"] * 3 and a.missing() == []
    l1, c1, c2 = (r.dataset for r in a.results)
    assert float(l1.wave_height) == pytest.approx(0.01 * L) and float(l1.r_pr) == 0.5
    assert float(c1.r_pr0) == 0.9 and float(c2.r_pr1) == 0.8
    assert float(c2.roll_limit) == pytest.approx(math.radians(30.0))
    text = a.report()
    assert f"R_PR1: {FICTITIOUS}" in text and "missing" not in text
    # the weather criterion reads its factors from the tables at the ship's B / d, C_B, A_k / (L B) and T
    d = assess_dead_ship(box, kg=KG, standard=std, level1=dict(draught=T, lateral_area=800.0, wind_lever=7.0,
                                                               bilge_keel_area=0.0))
    w = d.results[0].dataset
    assert float(w.factor_x1) == pytest.approx(1.2 - 0.4 * (B / T - 1.0) / 2.0)  # B / d = 2
    assert float(w.factor_x2) == pytest.approx(1.1)                            # a box: C_B = 1
    assert float(w.factor_k) == pytest.approx(1.0)
    tr = float(w.roll_period)
    assert float(w.factor_s) == pytest.approx(0.1 + (0.03 - 0.1) * (tr - 1.0) / 59.0)
    assert d.results[0].outcome in ("not vulnerable", "vulnerable")


def test_a_partial_standard_names_what_is_missing_in_one_line(box, tmp_path):
    path = tmp_path / "partial.toml"
    head, tail = FILLED.split("[r_pr1]")
    path.write_text(head + "[level2_cases]" + tail.split("[level2_cases]")[1])  # no R_PR1, no roll limit
    a = assess_parametric_roll(box, kg=KG, service_speed=3.0, draught=T, zeta=0.05, omega_n=0.6, n_crests=4,
                               n_crests_level2=4, n_speeds=3, always_level2=True,
                               standard=Standard.from_toml(path))
    lines = [s for s in a.report().splitlines() if "missing" in s]
    assert lines == [f"missing (not in the standard file {path}): the check 2 roll limit; supply them once in a "
                     "standard file (shiproll sgisc --standard-template)"]
    assert [r.outcome for r in a.results] == ["not vulnerable", "not vulnerable"]


def test_bad_standards_are_refused_in_one_sentence(tmp_path):
    p = tmp_path / "s.toml"
    p.write_text('[r_pr0]\nvalue = 0.5\nsource = ""\n')
    with pytest.raises(ValueError, match="has a value but no source"):
        Standard.from_toml(p)
    p.write_text(f'[weather_x1]\nb_over_d = [1.0, 2.0]\nx1 = []\nsource = "{FICTITIOUS}"\n')
    with pytest.raises(ValueError, match="is partly filled: x1 empty"):
        Standard.from_toml(p)
    p.write_text(f'[r_pr9]\nvalue = 1.0\nsource = "{FICTITIOUS}"\n')
    with pytest.raises(ValueError, match="is not a field of the standard"):
        Standard.from_toml(p)
    p.write_text(f'[r_pr0]\nvalue = 0.5\nsource = "{FICTITIOUS}"\n')
    with pytest.raises(ValueError, match="given both as an argument and in the standard file"):
        assess_parametric_roll(Hull.box(length=L, beam=B, depth=D, n=(2, 1, 1)), kg=KG, service_speed=3.0,
                               wave_height=H, draught=T, r_pr0=0.1, standard=Standard.from_toml(p), n_crests=4)
