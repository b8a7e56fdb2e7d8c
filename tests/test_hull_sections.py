"""One station type, one Lewis form, one table reader for lofting and for Ikeda's damping."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

import shiproll.hull.damping as damping
from shiproll.hull import Hull, Sections
from shiproll.hull.sections import lewis_coefficients, read_sections, read_table

DATA = Path(__file__).parent / "data"
KVLCC2 = DATA / "kvlcc2-hull" / "sections.csv"


def test_the_hull_and_the_damping_share_one_station_type_and_one_reader():
    assert damping.Sections is Sections and damping.read_sections is read_sections
    table = {"x": np.linspace(0.0, 40.0, 9), "beam": np.full(9, 8.0), "draught": np.full(9, 3.0),
             "area": np.full(9, 0.93 * 24.0)}
    hull = Hull.from_sections(table, depth=6.0, n_girth=16)
    assert isinstance(hull.sections, Sections)
    s = hull.sections
    again = read_sections({"x": s.x, "beam": s.beam, "draught": s.draught, "area": s.area,
                           "bilge_radius": s.bilge_radius}, lpp=hull.length)
    a = damping.ikeda(hull, 2.0, 0.1, kg=2.5, wave_damping=0.0).total.values
    b = damping.ikeda(again, 2.0, 0.1, kg=2.5, wave_damping=0.0).total.values
    assert a == pytest.approx(b, rel=1e-12)


@pytest.mark.parametrize("h0,sigma", [(0.6, 0.7), (1.0, math.pi / 4), (1.5, 0.9), (2.8, 0.98), (0.9, 0.3)])
def test_both_lewis_signatures_give_the_closed_form_section(h0, sigma):
    beam, draught = 2.0 * h0 * 1.7, 1.7
    M, a1, a3 = lewis_coefficients(beam, draught, sigma)
    b1, b3 = damping.lewis_coefficients(h0, sigma)
    assert (float(b1), float(b3)) == pytest.approx((a1, a3), abs=1e-15)
    # half beam M (1 + a1 + a3), draught M (1 - a1 + a3), area (pi / 2) M^2 (1 - a1^2 - 3 a3^2)
    assert 2 * M * (1 + a1 + a3) == pytest.approx(beam, rel=1e-12)
    assert M * (1 - a1 + a3) == pytest.approx(draught, rel=1e-12)
    assert 0.5 * math.pi * M * M * (1 - a1 * a1 - 3 * a3 * a3) == pytest.approx(sigma * beam * draught, rel=1e-12)


def test_the_kvlcc2_layout_gives_bilge_radii_that_keep_the_area_when_lofted():
    st = read_table(KVLCC2)
    raw = np.genfromtxt(KVLCC2, delimiter=";", names=True)
    mid = int(np.argmin(abs(st["x"] - 160.0)))
    assert st["bilge_radius"][mid] == pytest.approx(raw["r_b"][mid] / math.sqrt(2), rel=1e-12)
    hull = Hull.from_sections(KVLCC2, depth=30.0, n_girth=64)
    s = hull.sections
    assert s.form[mid] == "rounded"
    # the rounded rectangle of radius r_b / sqrt(2) has the published area (r_b counts one bilge's missing area)
    assert s.area[mid] == pytest.approx(st["area"][mid], rel=1e-3)


def test_stations_cut_from_a_mesh_may_miss_the_waterline_but_not_for_ikeda():
    cut = Sections(x=[0.0, 1.0, 2.0], beam=[np.nan, 2.0, 2.0], draught=[np.nan, 1.0, 1.0],
                   area=[np.nan, 1.8, 1.8], form=("mesh",) * 3)
    assert np.isnan(cut.beam[0])
    with pytest.raises(ValueError, match="must be finite and > 0"):
        Sections(x=[0.0, 1.0], beam=[np.nan, 2.0], draught=[1.0, 1.0], area=[1.8, 1.8])
    with pytest.raises(ValueError, match="must be finite and > 0"):
        damping.ikeda(cut, 2.0, 0.1, kg=0.5, wave_damping=0.0)


def test_one_name_for_lpp_and_the_old_one_warns():
    table = {"x": [0, 10], "beam": [4, 4], "draught": [2, 2], "area": [7.2, 7.2]}
    assert read_sections(table, lpp=9.0).length == 9.0
    with pytest.warns(DeprecationWarning, match=r"read_sections\(length=\) is now read_sections\(lpp=\)"):
        assert read_sections(table, length=9.0).length == 9.0
    with pytest.raises(TypeError, match="give lpp= only"):
        read_sections(table, lpp=9.0, length=9.0)
