"""KVLCC2 (SSPA model tests, 1:68, MIT data): Ikeda's damping from the section table against the records.

Recomputes the figures the README prints in "Viscous roll damping (Ikeda)" (examples/kvlcc2_damping.py prints
the same tables) from the records shipped in tests/data/kvlcc2 and the hull and cylinder tables in tests/data.
The wave component is the 3D BEM radiation damping of the lofted hull (Capytaine, part of the test extra) on the
example's medium mesh, solved once per module into a temporary NetCDF cache; the mesh study and the 3D
end-effect study are marked slow.
"""

from __future__ import annotations

import importlib.util
import math
import re
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / "tests" / "data" / "kvlcc2"
README = ROOT / "README.md"
BEM_REL = 2e-3  # BEM figures: another Capytaine build or BLAS may move the last digits


def load_example():
    spec = importlib.util.spec_from_file_location("kvlcc2_damping", ROOT / "examples" / "kvlcc2_damping.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def ikeda_section() -> str:
    from _docs import page

    return page("guide/damping.md")


def readme_number_text(pattern: str) -> str:
    """The first word captured by ``pattern`` (spaces match any white space) in the README's Ikeda section."""
    m = re.search(pattern.replace(" ", r"\s+"), ikeda_section(), flags=re.S)
    assert m, f"README's Ikeda section does not match {pattern!r}"
    return m.group(1)


def readme_number(pattern: str) -> float:
    """The first number captured by ``pattern`` (spaces match any white space) in the README's Ikeda section."""
    m = re.search(pattern.replace(" ", r"\s+"), ikeda_section(), flags=re.S)  # a space matches a line break
    assert m, f"README's Ikeda section does not match {pattern!r}"
    return float(m.group(1))


@pytest.fixture(scope="module")
def example():
    return load_example()


@pytest.fixture(scope="module")
def bem_cache(tmp_path_factory):
    return tmp_path_factory.mktemp("bem_kvlcc2")


@pytest.fixture(scope="module")
def measured(example):
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)  # the fits say their residual is structured (Measured records)
        return example.identified(DATA)


@pytest.fixture(scope="module")
def results(example, measured, bem_cache):
    return example, measured, example.predictions(measured, wave="bem", cache_dir=bem_cache)


def test_shipped_records_are_read(example):
    for run in ("21337", "21338", "21340"):
        path = example.record_path(DATA, run)
        assert path.is_file() and path.suffix == ".gz"


def test_identified_damping_at_5_degrees(results):
    _, meas, pred = results
    # README: local B_e(5 deg) 3.2802 (21337), 3.2342 (21338), mean 3.2572, 8.8334 (21340) N m s; the whole-decay
    # laws at 5 deg 3.2429, 3.4722, 8.8473
    assert meas["21337"]["B_e"] == pytest.approx(readme_number(r"fit: ([\d.]+) \(21337\)"), abs=2e-4)
    assert meas["21338"]["B_e"] == pytest.approx(readme_number(r"and ([\d.]+) \(21338\)"), abs=2e-4)
    assert pred["0 kn"]["measured"] == pytest.approx(readme_number(r"at 0 kn \(mean ([\d.]+)\)"), abs=2e-4)
    assert meas["21340"]["B_e"] == pytest.approx(readme_number(r"([\d.]+) N m s at 15.5 kn"), abs=2e-4)
    for run, pattern in (("21337", r"gives ([\d.]+), [\d.]+ and [\d.]+ at 5 degrees"),
                         ("21338", r"gives [\d.]+, ([\d.]+) and [\d.]+ at 5 degrees"),
                         ("21340", r"gives [\d.]+, [\d.]+ and ([\d.]+) at 5 degrees")):
        assert meas[run]["B_e_law"] == pytest.approx(readme_number(pattern), abs=2e-4)
    for m in meas.values():
        assert m["omega_n"] == pytest.approx(2.469, rel=0.003)
        # B_e = 2 zeta_eq omega_n I from damping_at's ratio, the local fit's own band of half cycles
        assert m["B_e"] == pytest.approx(2 * m["zeta_5"] * m["omega_n"] * m["inertia"], rel=1e-12)
        lo, hi = m["local"].amplitude_range
        assert math.radians(5) / math.sqrt(2) <= lo < math.radians(5) < hi <= math.radians(5) * math.sqrt(2)
    # the two 0 kn repeats agree within 2 % locally; their whole-decay laws differ by 7 %
    assert abs(meas["21338"]["B_e"] / meas["21337"]["B_e"] - 1) < 0.02
    assert abs(meas["21338"]["B_e_law"] / meas["21337"]["B_e_law"] - 1) > 0.05


VARIANTS = {"Ikeda 1978": "plain", "factor x 1.1532": "factor", "f3 refit": "f3_refit"}


def readme_rows():
    """The KVLCC2 table of the README: (speed, variant) -> friction, eddy, lift, wave, total, measured, error."""
    rows = {}
    for line in ikeda_section().splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 9 and cells[0] in ("0 kn", "15.5 kn"):
            rows[cells[0], VARIANTS[cells[1]]] = [float(c.rstrip("%").strip()) for c in cells[2:]]
    return rows


README_TABLE = readme_rows()


def test_the_table_holds_every_speed_and_variant_the_example_computes(results):
    _, _, pred = results
    computed = {(label, variant) for label in pred for variant in VARIANTS.values() if variant in pred[label]}
    assert set(README_TABLE) == computed and computed


@pytest.mark.parametrize("key", sorted(README_TABLE))
def test_predicted_components_at_5_degrees_as_in_the_readme(results, key):
    ex, _, pred = results
    label, variant = key
    ds = pred[label][variant]
    assert math.degrees(float(ds.roll_amplitude[ex.I5])) == pytest.approx(5.0)
    assert "3D BEM" in ds.attrs["wave_source"]
    want = README_TABLE[key]
    got = [float(ds[c][ex.I5]) for c in ("friction", "eddy", "lift", "wave", "total")]
    assert got[:3] == pytest.approx(want[:3], abs=6e-5)
    assert got[3] == pytest.approx(want[3], rel=BEM_REL, abs=6e-5)
    assert got[4] == pytest.approx(want[4], abs=6e-5 + BEM_REL * want[3])
    assert got[4] == pytest.approx(sum(got[:4]), rel=1e-12)  # no bilge keels
    assert pred[label]["measured"] == pytest.approx(want[5], abs=6e-5)
    assert 100 * (got[-1] / pred[label]["measured"] - 1.0) == pytest.approx(want[6], abs=0.6)


def test_bem_wave_damping_and_the_strip_estimate_as_in_the_readme(results):
    _, _, pred = results
    zero, fast = pred["0 kn"], pred["15.5 kn"]
    assert zero["wave_zero_speed"] == pytest.approx(readme_number(r"panels, gives B44 = ([\d.]+) N m s at 0 kn"),
                                                    rel=BEM_REL)
    assert fast["wave_zero_speed"] == pytest.approx(readme_number(r"at 0 kn \(omega [\d.]+\) and ([\d.]+)"),
                                                    rel=BEM_REL)
    assert zero["strip_wave"] == pytest.approx(readme_number(r"strip estimate of the same sections, ([\d.]+)"),
                                               abs=6e-5)
    ratio = zero["wave_zero_speed"] / zero["strip_wave"]
    assert ratio == pytest.approx(readme_number(r"([\d.]+) times the strip estimate"), abs=0.006)
    assert ratio < 0.5  # the 3D wave damping is well below the 2D strip sum
    # the speed factor multiplies the zero-speed BEM value: wave at 15.5 kn = B44(omega) * factor
    factor = fast["plain"].attrs["wave_speed_factor"]
    assert float(fast["plain"].wave[0]) == pytest.approx(fast["wave_zero_speed"] * factor, rel=1e-12)


def test_targets_as_the_readme_states_them(results):
    _, _, pred = results
    err = {label: float(p["f3_refit"].total[8]) / p["measured"] - 1.0 for label, p in pred.items()}
    text = " ".join(ikeda_section().split())
    assert "target at 0 kn (30 %) is not met" in text and "at 15.5 kn (20 %) is met" in text
    assert abs(err["0 kn"]) > 0.30
    assert abs(err["15.5 kn"]) < 0.20
    zero = pred["0 kn"]
    assert float(zero["plain"].total[8]) > 2.0 * zero["measured"]  # plain Ikeda: about +178 %
    assert float(zero["f3_refit"].eddy[8]) < 0.5 * float(zero["plain"].eddy[8])


def test_strip_variant_figures_of_the_readme(example, measured):
    pred = example.predictions(measured, wave="strip")
    assert "strip theory" in pred["0 kn"]["plain"].attrs["wave_source"]
    for label, key in (("0 kn", "0 kn"), ("15.5 kn", "15.5 kn")):
        p = pred[label]
        err = 100 * (float(p["f3_refit"].total[8]) / p["measured"] - 1.0)
        want = readme_number(r"strip estimate instead.*?f3 refit is at \+([\d.]+) %" if key == "0 kn"
                             else r"strip estimate instead.*?f3 refit is at \+[\d.]+ % and \+([\d.]+) %")
        assert err == pytest.approx(want, abs=0.6)


def test_friction_component_by_hand(example):
    """Kato's friction at model scale, recomputed from the sections with closed-form girths."""
    from shiproll.hull.damping import ikeda

    sec = example.model_sections()
    b, d, a, x = sec.beam, sec.draught, sec.area, sec.x
    sigma = a / (b * d)
    # bilge radius: the table's r_b / sqrt(2) where it fits, else two round bilges holding the missing area
    raw = np.genfromtxt(example.SECTIONS, delimiter=";", names=True)
    order = np.argsort(raw["x"])
    r_table = raw["r_b"][order] / math.sqrt(2.0) / example.SCALE
    r_area = np.sqrt(np.maximum(b * d * (1 - sigma), 0.0) / (2 * (1 - math.pi / 4)))
    r = np.where(r_table <= np.minimum(d, b / 2), r_table, r_area)
    r = np.minimum(r, np.minimum(d, b / 2))
    rounded = np.abs(2 * r ** 2 * (1 - math.pi / 4) - b * d * (1 - sigma)) <= 1e-6 * b * d
    girth = np.empty_like(b)
    girth[rounded] = (2 * (d - r) + math.pi * r + (b - 2 * r))[rounded]  # sides, two quarter circles, bottom
    for i in np.flatnonzero(~rounded):  # Lewis form from the closed-form coefficients, arc length by quadrature
        h0 = b[i] / (2 * d[i])
        c1 = (3 + 4 * sigma[i] / math.pi) + (1 - 4 * sigma[i] / math.pi) * ((h0 - 1) / (h0 + 1)) ** 2
        a3 = (-c1 + 3 + math.sqrt(9 - 2 * c1)) / c1
        a1 = (1 + a3) * (h0 - 1) / (h0 + 1)
        m = b[i] / (2 * (1 + a1 + a3))
        th = np.linspace(0.0, math.pi / 2, 20001)
        dy = (1 + a1) * np.cos(th) - 3 * a3 * np.cos(3 * th)  # d/dtheta of y / M
        dz = (1 - a1) * np.sin(th) + 3 * a3 * np.sin(3 * th)  # d/dtheta of -z / M
        girth[i] = 2 * m * np.trapezoid(np.hypot(dy, dz), th)
    assert rounded.sum() == 15  # the midbody and the fore body; Lewis forms at the aft end and the bow
    s_f = np.trapezoid(girth, x)
    # the BEM mesh lofted through the same stations has a wetted area within 2 % (the girths leave out the hull's
    # slope along x and the end caps)
    hull = example.model_hull("coarse")
    wetted = hull.to_capytaine().translated((0.0, 0.0, -hull.draught)).immersed_part().faces_areas.sum()
    assert s_f == pytest.approx(wetted, rel=0.02)
    length, kg, omega, phi = sec.length, example.KG / example.SCALE, 2.469, math.radians(5.0)
    c_b = np.trapezoid(a, x) / (length * b.max() * d.max())
    og = d.max() - kg
    r_f = ((0.887 + 0.145 * c_b) * s_f / length - 2 * og) / math.pi
    re_number = 0.512 * (r_f * phi) ** 2 * omega / example.NU
    assert 1000 < re_number < 3000  # model scale: laminar, the 1.328 Re^-1/2 term dominates
    c_f = 1.328 / math.sqrt(re_number) + 0.014 * re_number ** -0.114
    b_f0 = 4 / (3 * math.pi) * example.RHO * s_f * r_f ** 3 * phi * omega * c_f
    common = dict(kg=kg, rho=example.RHO, nu=example.NU, g=example.G, wave_damping=0.0)
    assert float(ikeda(sec, omega, phi, **common).friction[0]) == pytest.approx(b_f0, rel=1e-4)
    u = 15.5 * 1852 / 3600 / math.sqrt(example.SCALE)
    at_speed = float(ikeda(sec, omega, phi, speed=u, **common).friction[0])
    assert at_speed == pytest.approx(b_f0 * (1 + 4.1 * u / (omega * length)), rel=1e-4)


def test_split_and_sharpness_figures_of_the_readme(results):
    from shiproll.hull.damping import CYLINDER_FIT, IKEDA_1978, read_sections, split_damping
    from shiproll.hull.damping.sections import bilge_radius

    ex, meas, pred = results
    for label in ("0 kn", "15.5 kn"):
        ds = pred[label]["f3_refit"]
        b1, b2 = split_damping(ds.attrs["omega"], ds.roll_amplitude.values, ds.total.values)
        want_b1 = readme_number(rf"predicted `B1 = ([\d.]+)`, `B2 = [\d.]+` at {label}")
        want_b2 = readme_number(rf"predicted `B1 = [\d.]+`, `B2 = ([\d.]+)` at {label}")
        assert b1 == pytest.approx(want_b1, abs=0.01) and b2 == pytest.approx(want_b2, abs=0.1)
    assert meas["21337"]["B1"] == pytest.approx(0.64, abs=0.01) and meas["21338"]["B1"] == pytest.approx(2.02, abs=0.02)
    assert meas["21337"]["B2"] == pytest.approx(14.2, abs=0.1) and meas["21338"]["B2"] == pytest.approx(8.0, abs=0.1)
    assert meas["21340"]["B1"] == pytest.approx(7.62, abs=0.01) and meas["21340"]["B2"] == pytest.approx(6.7, abs=0.1)
    assert pred["15.5 kn"]["plain"].attrs["wave_speed_factor"] == pytest.approx(4.73, abs=0.01)
    assert float(pred["0 kn"]["kawahara_wave"].wave[0]) == pytest.approx(2.54, abs=0.01)
    assert float(pred["15.5 kn"]["kawahara_wave"].wave[0]) == pytest.approx(12.03, abs=0.01)
    s = read_sections(ex.SECTIONS, lpp=320.0)
    sigma, rd = s.area_coefficient[10], bilge_radius(s)[10] / s.draught[10]
    assert sigma == pytest.approx(0.998, abs=5e-4) and rd == pytest.approx(0.115, abs=5e-4)
    assert IKEDA_1978.f3(sigma, rd) == pytest.approx(3.00, abs=0.01)
    assert CYLINDER_FIT.f3(sigma, rd) == pytest.approx(1.35, abs=0.01)


def test_midship_sensitivity_and_simplified_method_as_in_the_readme(results):
    ex, meas, pred = results
    sens = ex.midship_sensitivity(pred["0 kn"]["plain"].attrs["omega"])
    assert sens["table", "plain"] == pytest.approx(7.03, abs=0.01)
    assert sens["capped", "plain"] == pytest.approx(2.07, abs=0.01)
    assert sens["table", "f3_refit"] == pytest.approx(3.14, abs=0.01)
    assert sens["capped", "f3_refit"] == pytest.approx(1.92, abs=0.01)
    simp = ex.simplified(meas)
    assert float(simp["0 kn"].total[0]) == pytest.approx(6.96, abs=0.01)
    assert float(simp["15.5 kn"].total[0]) == pytest.approx(18.74, abs=0.01)
    zero, fast = (readme_number(r"gives 6.96 N m s \(\+(\d+) %\) at 0 kn"),
                  readme_number(r"and 18.74 N m s \(\+(\d+) %\) at 15.5 kn"))
    assert 100 * (float(simp["0 kn"].total[0]) / pred["0 kn"]["measured"] - 1) == pytest.approx(zero, abs=0.6)
    assert 100 * (float(simp["15.5 kn"].total[0]) / pred["15.5 kn"]["measured"] - 1) == pytest.approx(fast, abs=0.6)
    assert sens["c_r_mid", "plain"] == pytest.approx(readme_number(r"midship C_R about [\d.]+, ours ([\d.]+)"), abs=6e-5)
    assert "C_m" in simp["0 kn"].attrs["outside_ranges"]


def test_predicted_decay_over_the_records_is_plotted(example, measured, bem_cache, tmp_path):
    """The decay of the predicted model (coarse mesh here) against runs 21337 and 21340, written as a PNG."""
    decays = example.predicted_decays(measured, DATA, mesh="coarse", cache_dir=bem_cache)
    assert decays["omega_n"] == pytest.approx(measured["21337"]["omega_n"], rel=0.02)
    for run in ("21337", "21340"):
        d = decays[run]
        assert d["plain"].shape == d["measured"].shape == d["time"].shape
        assert d["f3_refit"][0] == pytest.approx(d["measured"][0])
        late = d["time"] >= d["time"][-1] - 10.0
        # both variants over-predict the damping: the simulated decays end below the measured one, plain lowest
        assert np.abs(d["plain"][late]).max() < np.abs(d["f3_refit"][late]).max() < np.abs(d["measured"][late]).max()
    # README (medium mesh): largest roll in the last 10 s, measured / f3 refit / plain; the coarse mesh here
    # moves the predicted ones by under 0.1 deg
    for run, pattern in (("21337", r"In the last 10 s of run 21337 .*? reaches ([\d.]+) deg, the f3 refit ([\d.]+) "
                                   r"and plain Ikeda ([\d.]+);"),
                         ("21340", r"in run 21340 \(55 s after [\d.]+ deg\) ([\d.]+), ([\d.]+) and ([\d.]+)\.")):
        m = re.search(pattern.replace(" ", r"\s+"), ikeda_section(), flags=re.S)
        assert m, pattern
        want = [float(v) for v in m.groups()]
        late = decays[run]["time"] >= decays[run]["time"][-1] - 10.0
        got = [math.degrees(np.abs(decays[run][k][late]).max()) for k in ("measured", "f3_refit", "plain")]
        assert got[0] == pytest.approx(want[0], abs=0.006)
        assert got[1:] == pytest.approx(want[1:], abs=0.1)
    path = tmp_path / "decay.png"
    example.plot_decays(decays, path)
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


@pytest.mark.slow
def test_bem_mesh_convergence_and_haskind_as_in_the_readme(example, bem_cache):
    w = 2.4685
    study = example.bem_convergence(w, cache_dir=bem_cache)  # Stern with C = 1 (the example silences its warning)
    assert study["panels"] == [int(readme_number(r"panels ([\d]+), [\d]+, [\d]+")),
                               int(readme_number(r"panels [\d]+, ([\d]+), [\d]+")),
                               int(readme_number(r"panels [\d]+, [\d]+, ([\d]+)"))]
    b = study["radiation_damping"]
    assert b.kind == readme_number_text(r"B44 [\d.]+, [\d.]+, [\d.]+ N m s, (\w+) with R")
    assert [b.s1, b.s2, b.s3] == pytest.approx([readme_number(r"B44 ([\d.]+), [\d.]+, [\d.]+ N m s"),
                                                readme_number(r"B44 [\d.]+, ([\d.]+), [\d.]+ N m s"),
                                                readme_number(r"B44 [\d.]+, [\d.]+, ([\d.]+) N m s")], rel=BEM_REL)
    assert b.R == pytest.approx(readme_number(r"with R = (-?[\d.]+)"), abs=0.01)
    assert b.U_percent == pytest.approx(readme_number(r"U = ([\d.]+) % of the finest"), abs=0.2)
    a = study["added_inertia"]
    assert a.kind == readme_number_text(r"A44 [\d.]+, [\d.]+, [\d.]+ kg m\^2, (\w+)")
    assert [a.s1, a.s2, a.s3] == pytest.approx([readme_number(r"A44 ([\d.]+), [\d.]+, [\d.]+ kg"),
                                                readme_number(r"A44 [\d.]+, ([\d.]+), [\d.]+ kg"),
                                                readme_number(r"A44 [\d.]+, [\d.]+, ([\d.]+) kg")], rel=BEM_REL)
    direct, haskind = example.haskind_check(w, cache_dir=bem_cache)
    assert abs(haskind / direct - 1) < 0.035
    assert haskind == pytest.approx(readme_number(r"Haskind relation gives ([\d.]+)"), rel=BEM_REL)
    hull = example.model_hull("medium", table_radius=False)
    alt = example.bem_wave_damping([w], hull=hull, cache_dir=bem_cache)
    assert float(alt.radiation_damping[0]) == pytest.approx(readme_number(r"from the areas alone \(no bilge radii\) "
                                                                          r"gives ([\d.]+)"), rel=BEM_REL)


@pytest.mark.slow
def test_3d_end_effects_as_in_the_readme(example, bem_cache):
    rows = example.end_effects(2.4685, cache_dir=bem_cache)
    ratios = [row["bem"] / row["strip"] for row in rows]
    assert ratios[0] < ratios[1] < ratios[2] < 1.0  # strip theory improves as the hull lengthens
    for ratio, pattern in zip(ratios, (r"BEM / strip ([\d.]+), [\d.]+ and [\d.]+",
                                       r"BEM / strip [\d.]+, ([\d.]+) and [\d.]+",
                                       r"BEM / strip [\d.]+, [\d.]+ and ([\d.]+)")):
        assert ratio == pytest.approx(readme_number(pattern), abs=0.003)


def readme_shape_rows():
    """The README's table of refits over the power p: p -> a, w, rms log, f3 at B, f3 amidships, eddy, total, error."""
    rows = {}
    for line in ikeda_section().splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 9 and re.match(r"^[\d.]+( \(|$)", cells[0]):
            key = "free" if "fitted" in cells[0] else float(cells[0].split()[0])
            rows[key] = [float(cells[0].split()[0])] + [float(c.rstrip("%").strip()) for c in cells[1:]]
    return rows


def test_refit_shape_over_p_as_in_the_readme(results):
    """Every power p refits the cylinders equally well while the 0 kn error swings: the README's table."""
    ex, _, pred = results
    zero = pred["0 kn"]
    rows = ex.refit_shapes(zero["plain"].attrs["omega"], zero["wave_zero_speed"])
    want = readme_shape_rows()
    assert len(want) == len(rows) == 6
    for r in rows:
        w = want["free" if r["free"] else r["p"]]
        assert r["p"] == pytest.approx(w[0], abs=0.005)
        assert r["a"] == pytest.approx(w[1], abs=6e-5) and r["w"] == pytest.approx(w[2], rel=1e-4)
        assert r["rms_log"] == pytest.approx(w[3], abs=6e-5)
        assert r["f3_b"] == pytest.approx(w[4], abs=6e-4) and r["f3_mid"] == pytest.approx(w[5], abs=6e-4)
        assert r["eddy"] == pytest.approx(w[6], abs=6e-5)
        assert r["total"] == pytest.approx(w[7], abs=6e-5 + BEM_REL * zero["wave_zero_speed"])
        assert 100 * (r["total"] / zero["measured"] - 1) == pytest.approx(w[8], abs=0.6)
    # the p = 2 row is the package's CYLINDER_FIT and the table's f3 refit row
    two = next(r for r in rows if r["p"] == 2.0 and not r["free"])
    assert two["total"] == pytest.approx(float(zero["f3_refit"].total[ex.I5]), rel=1e-6)  # its constants rounded
    # the prose: equally good fits (rms log 0.493-0.496), 1 + a at A 4.7-5.5, f3 at B 1.8-1.9, amidships 1.00-1.47
    assert all(0.493 <= r["rms_log"] <= 0.496 for r in rows)
    assert all(4.65 <= 1 + r["a"] <= 5.55 for r in rows) and all(1.75 <= r["f3_b"] <= 1.95 for r in rows)
    f3_mid = [r["f3_mid"] for r in rows]
    assert min(f3_mid) == pytest.approx(1.00, abs=0.005) and max(f3_mid) == pytest.approx(1.47, abs=0.005)
    free = next(r for r in rows if r["free"])
    assert free["rms_log"] <= min(r["rms_log"] for r in rows if not r["free"])  # the best fit of all


def test_cylinder_b_radius_as_in_the_readme(results):
    """Cylinder B's sigma and volume imply a larger bilge radius than the table's; with it the refit is plain Ikeda."""
    ex, _, pred = results
    zero = pred["0 kn"]
    cb = ex.cylinder_b(zero["plain"].attrs["omega"], zero["wave_zero_speed"])
    assert 100 * cb["radius"]["table"] == pytest.approx(readme_number(r"the table gives R = ([\d.]+) cm"), abs=0.005)
    assert 100 * cb["radius"]["sigma"] == pytest.approx(readme_number(r"implies ([\d.]+) cm"), abs=0.005)
    assert 100 * cb["radius"]["volume"] == pytest.approx(readme_number(r"m\^3 ([\d.]+) cm"), abs=0.005)
    # hand check: two round bilges of radius R remove 2 (1 - pi/4) R^2 of the rectangle B d
    b, d = 0.28, 0.112
    assert cb["radius"]["sigma"] == pytest.approx(math.sqrt(b * d * (1 - 0.997) / (2 * (1 - math.pi / 4))), rel=1e-9)
    assert cb["variant"].amplitude == pytest.approx(readme_number(r"refit becomes `a = ([\d.]+)`"), abs=6e-4)
    assert cb["variant"].width == pytest.approx(readme_number(r"`w = ([\d.]+)` and gives back"), abs=6e-3)
    assert cb["eddy"] == pytest.approx(readme_number(r"plain Ikeda: eddy ([\d.]+), total"), abs=6e-5)
    assert 100 * (cb["total"] / zero["measured"] - 1) == pytest.approx(
        readme_number(r"N m s, \+([\d.]+) % at 0 kn. The refit's advantage"), abs=0.06)
    # "gives back plain Ikeda": within 5 % of plain Ikeda's eddy term
    assert cb["eddy"] == pytest.approx(float(zero["plain"].eddy[ex.I5]), rel=0.05)


def test_station_resolution_as_in_the_readme(results):
    example, _, pred = results
    omega = pred["0 kn"]["plain"].attrs["omega"]
    res = example.station_resolution(omega)
    for name, pattern in (("plain", r"eddy term at 0 kn falls from ([\d.]+) to ([\d.]+) N m s"),
                          ("f3_refit", r"\(-[\d.]+ %, plain\) and from ([\d.]+) to ([\d.]+)")):
        m = re.search(pattern.replace(" ", r"\s+"), ikeda_section(), flags=re.S)
        assert m, pattern
        assert [res["table", name], res["fine", name]] == pytest.approx([float(v) for v in m.groups()], abs=6e-5)
        assert 0.05 < 1 - res["fine", name] / res["table", name] < 0.09  # "about 6-8 %"
    # one step of refinement (every station kept, nothing between) is the table itself
    same = example.station_resolution(omega, refine=1)
    assert same["fine", "plain"] == pytest.approx(same["table", "plain"], rel=1e-12)
