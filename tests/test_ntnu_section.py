"""NTNU 2-D section in regular beam waves (CC0 data in tests/data/ntnu-2d-section): coupled roll against the flume.

The section is solved as a long prism per unit length (``examples/ntnu_section.py``). The default suite runs a
coarser mesh than the example's (16 panels a half-section instead of 24, prisms 1 m and 4 m instead of 1 m and
6 m; its roll RAOs are within 1 % of the example's) at the frequencies that carry the acceptance figures; the
slow tests run the example's own mesh, its convergence, and check that the numbers of ``docs/validation.md``
are the example's.
"""

from __future__ import annotations

import importlib.util
import math
import re
from pathlib import Path

import numpy as np
import pytest

cpt = pytest.importorskip("capytaine")
cpt.set_logging("ERROR")

from shiproll.hull import seakeeping as sk  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
COARSE = dict(n_girth=16, dx=0.2, lengths=(1.0, 4.0))
FAST_OMEGAS = (4.95, 7.003)   # the natural roll periods (A(omega) is interpolated) and the runs at 7.0 rad/s


def load_example():
    spec = importlib.util.spec_from_file_location("ntnu_section", ROOT / "examples" / "ntnu_section.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def ex():
    return load_example()


@pytest.fixture(scope="module")
def bem_cache(tmp_path_factory):
    return tmp_path_factory.mktemp("bem_ntnu")


@pytest.fixture(scope="module")
def loading(ex):
    return ex.loading()


@pytest.fixture(scope="module")
def coarse(ex, bem_cache):
    return ex.coefficients(FAST_OMEGAS, cache_dir=bem_cache, progress=False, n_threads=1, **COARSE)


def test_shipped_data_and_licence(ex):
    folder = ex.DATA.parent
    assert "CC0" in (folder / "LICENSE").read_text()
    assert "Sundsdal" in (folder / "ORIGIN.md").read_text()
    rows = ex.measurements()
    assert {r["case"] for r in rows} == set(ex.SCENARIOS)
    assert len(rows) == 22 and sum(r["transient"] for r in rows) == 7   # 3102_4 has no camera motions
    # the README's sign convention: roll lags the wave slope (-90 deg) below resonance, scenario B at 4.14 rad/s
    low = next(r for r in rows if r["file"] == "3012_1.csv")
    assert -120 < math.degrees(low["phase"]) < -90


def test_gm_of_the_section_is_the_measured(loading, ex):
    _, C, _, gm = loading
    assert abs(gm / ex.GM_MEASURED - 1) < 0.02
    # C44 per unit length is rho g A GM of the section
    c44 = float(C.sel(influenced_dof="roll", radiating_dof="roll"))
    assert c44 == pytest.approx(ex.RHO * ex.G * ex.section_area() * gm, rel=1e-9)


def test_natural_roll_periods_sway_fixed_and_free(coarse, loading, ex):
    M, C, _, _ = loading
    periods = ex.natural_periods(coarse, M, C)
    for case, measured in ex.T_ROLL_MEASURED.items():
        assert abs(periods[case] / measured - 1) < 0.03, (case, periods[case])
    # freeing sway shortens the roll period, as measured (1.28 s -> 1.26 s)
    assert periods["B"] < periods["sway fixed"]


def test_roll_raos_and_phases_at_7_rad_s(coarse, loading, ex):
    M, C, visc, _ = loading
    rows = [r for r in ex.measurements() if abs(r["omega"] - 7.003) < 1e-3]
    table = ex.comparison(coarse, M, C, visc, rows)
    assert {r["case"] for r in table} == {"B", "sway fixed"}
    for r in table:
        assert abs(r["ratio"] - 1) < 0.15, (r["file"], r["ratio"])
        assert abs(math.degrees(r["phase_error"])) < 20, (r["file"], math.degrees(r["phase_error"]))
    # the coupling with sway: freeing it lowers the roll at 7 rad/s by about a third, as measured
    b = np.mean([r["predicted"] for r in table if r["case"] == "B"])
    fixed = next(r["predicted"] for r in table if r["case"] == "sway fixed")
    meas_b = np.mean([r["rao"] for r in table if r["case"] == "B"])
    meas_fixed = next(r["rao"] for r in table if r["case"] == "sway fixed")
    assert b / fixed == pytest.approx(meas_b / meas_fixed, rel=0.15)
    assert b / fixed < 0.8


def test_low_frequency_roll_follows_the_wave_slope(ex, bem_cache):
    """The phase mapping: Capytaine's waves at heading pi/2 travel to +y, its roll lifts +y, and ``rao_phase``
    is the cos-convention phase against the elevation at G. A free-floating section in long waves takes the
    slope: roll / (k A) -> 1 at -90 deg, the README's convention (positive roll lifts the downwave side)."""
    hull = ex.prism(1.0, 8, 0.1)
    omegas = [0.5, 0.8]
    hydro = sk.hydrodynamics(hull, omegas, kg=ex.KG, dofs=sk.BEAM_SEA_DOFS, rho=ex.RHO, g=ex.G,
                             water_depth=ex.WATER_DEPTH, lid=False, cache_dir=bem_cache, progress=False, n_threads=1)
    mass = float(hull.hydrostatics(kg=ex.KG, rho=ex.RHO, g=ex.G).displacement)
    M = sk.mass_matrix(mass, kxx=ex.KXX, dofs=sk.BEAM_SEA_DOFS)
    C = sk.hydrostatic_stiffness(hull, kg=ex.KG, rho=ex.RHO, g=ex.G, dofs=sk.BEAM_SEA_DOFS)
    free = sk.solve_motions(hydro, M, C)
    np.testing.assert_allclose(free.roll_rao_per_slope.values[:, 0], 1.0, atol=0.03)
    phase = [math.degrees(ex.wrap(p)) for p in free.rao_phase.sel(dof="roll").values[:, 0]]
    np.testing.assert_allclose(phase, -90.0, atol=0.5)
    # held in sway, the section is pushed by the flow it blocks: the same phase, a larger roll than the slope
    held = sk.solve_motions(hydro, M, C, free=("heave", "roll"))
    np.testing.assert_allclose([math.degrees(ex.wrap(p)) for p in held.rao_phase.sel(dof="roll").values[:, 0]],
                               -90.0, atol=0.5)
    assert np.all(held.roll_rao_per_slope.values[:, 0] > 1.3)


def test_per_unit_length_of_two_prisms_is_the_2d_section(ex, bem_cache):
    """Deep water, where the package's 2-D source method (Frank's close-fit) is an independent reference on the
    same polygon: the difference of a 1 m and a 6 m prism over the 5 m added gives the section's coefficients.
    (Measured on 8 panels a half-section: within 2.0 %, but the sway added mass at 7 rad/s, +4.4 %, where it is
    a sixth of the section's mass; a 1 m and a 2 m prism are off by up to 18 % in damping, the waves from the
    two ends beating along the prism.)"""
    from shiproll.hull.damping.wave_strip import radiation_2d
    from shiproll.hull.sections import both_sides, section_contour

    omegas, n = [5.0, 7.0], 8
    per = ex.coefficients(omegas, n_girth=n, water_depth=math.inf, cache_dir=bem_cache, progress=False,
                          n_threads=1)
    y, depth, _, _ = section_contour(ex.BEAM, ex.DRAUGHT, ex.section_area(), ex.BILGE_RADIUS, n=n)
    y, z = both_sides(y, depth)
    zg = ex.KG - ex.DRAUGHT
    modes = {"sway": lambda ym, zm, ny, nz: ny, "heave": lambda ym, zm, ny, nz: nz,
             "roll": lambda ym, zm, ny, nz: ym * nz - (zm - zg) * ny}
    for i, w in enumerate(omegas):
        for dof, mode in modes.items():
            a2, b2, _ = radiation_2d(y, z, w, mode, rho=ex.RHO, g=ex.G)
            a3 = float(per.added_mass.sel(influenced_dof=dof, radiating_dof=dof)[i])
            b3 = float(per.radiation_damping.sel(influenced_dof=dof, radiating_dof=dof)[i])
            assert a3 == pytest.approx(a2, rel=0.06 if dof == "sway" else 0.025), (w, dof, "added mass")
            assert b3 == pytest.approx(b2, rel=0.025), (w, dof, "damping")


def test_the_comparison_plot(ex):
    import matplotlib

    matplotlib.use("Agg")
    import xarray as xr

    from shiproll.plotting.seakeeping import rao_comparison

    w = np.linspace(3.0, 9.0, 40)
    x = 1.0 / (1.0 - (w / 5.0) ** 2 - 0.1j * w / 5.0)
    ds = xr.Dataset({"roll_rao_per_slope": (("omega", "wave_heading"), np.abs(x)[:, None]),
                     "rao_phase": (("omega", "wave_heading", "dof"), -np.angle(x)[:, None, None])},
                    coords={"omega": w, "dof": ["roll"]})
    meas = {"omega": [4.0, 7.0, 8.0], "rao": [2.0, 1.0, 0.5], "phase": [-1.8, 3.0, -3.0], "group": ["a", "a", "b"]}
    fig = rao_comparison({"A": ds, "B": ds}, {"A": meas, "B": meas}, transient_band=(4.8, 5.2))
    amp, ph = fig.axes[0], fig.axes[2]   # row by row: amplitudes, then phases
    assert len(fig.axes) == 4 and amp.get_yscale() == "log"
    labels = [t.get_text() for t in fig.legends[0].get_texts()]   # one legend under both columns
    assert {"predicted", "a", "b", "bars: +-10 % systematic", "transient in the flume"} <= set(labels)
    assert ph.get_ylim() == (-180.0, 180.0) and ph.get_ylabel() == "roll phase [deg]"
    assert len(amp.patches) >= 1  # the shaded transient band
    with pytest.raises(ValueError, match="measured has no values for B"):
        rao_comparison({"A": ds, "B": ds}, {"A": meas})


# ---------------------------------------------------------------------------------------------- the example's mesh
@pytest.fixture(scope="module")
def full(ex, bem_cache):
    return ex.coefficients(cache_dir=bem_cache, progress=False)


def _accepted(table):
    return [r for r in table if not r["transient"] and not r["doubtful"]]


@pytest.mark.slow
def test_the_full_comparison(full, loading, ex):
    M, C, visc, _ = loading
    periods = ex.natural_periods(full, M, C)
    for case, measured in ex.T_ROLL_MEASURED.items():
        assert abs(periods[case] / measured - 1) < 0.03, (case, periods[case])
    table = ex.comparison(full, M, C, visc)
    assert len(table) == 22
    kept = _accepted(table)
    assert {r["case"] for r in kept} == {"B", "sway fixed"} and len(kept) == 14
    for r in kept:
        assert abs(r["ratio"] - 1) < 0.15, (r["file"], r["ratio"])
        assert abs(math.degrees(r["phase_error"])) < 20, (r["file"], math.degrees(r["phase_error"]))
    # every predicted roll stays well below the 90 degrees where the viscous iteration would stop
    assert max(r["roll_amplitude"] for r in table) < 0.5


NUMBER = re.compile(r"[-+]?\d+\.\d+")


def _close(got: str, want: str) -> bool:
    """Two printed lines with the same words and numbers equal to within one unit of their last digit."""
    if NUMBER.sub("#", got) != NUMBER.sub("#", want):
        return False
    for a, b in zip(NUMBER.findall(got), NUMBER.findall(want)):
        step = 10.0 ** -len(b.split(".")[1])
        if abs(float(a) - float(b)) > 1.01 * step:
            return False
    return True


@pytest.mark.slow
def test_validation_page_shows_what_the_example_prints(full, loading, ex):
    from _docs import page

    text = page("validation.md")
    M, C, visc, gm = loading
    printed, _, _ = ex.report(full, M, C, visc, gm)
    lines = [s.strip() for s in text.splitlines()]
    for line in printed.splitlines():
        if line.strip():
            assert any(_close(line.strip(), s) for s in lines), f"docs/validation.md does not show: {line}"
    assert "docs/_static/ntnu_section_raos.png" in text or "_static/ntnu_section_raos.png" in text
    png = ROOT / "docs" / "_static" / "ntnu_section_raos.png"
    assert png.is_file() and png.stat().st_size < 150_000


@pytest.mark.slow
def test_mesh_convergence_of_what_is_reported(full, loading, ex, bem_cache, coarse):
    """8 to 32 panels a half-section (the page's table), and the default suite's mesh against the example's."""
    from _docs import page

    text, values = ex.convergence(cache_dir=bem_cache, progress=False)
    lines = [s.strip() for s in page("validation.md").splitlines()]
    for line in text.splitlines()[2:]:
        assert any(_close(line, s) for s in lines), f"docs/validation.md does not show: {line}"
    mine, finer = values[ex.N_GIRTH], values[32]
    for key in mine:
        assert finer[key] == pytest.approx(mine[key], rel=1e-3 if key in ex.SCENARIOS else 0.01), key
    # the mesh converges from below: each refinement raises the RAOs, by less each time
    for f in ex.CONVERGENCE_RUNS:
        steps = np.diff([values[n][f] for n in ex.CONVERGENCE_GIRTHS])
        assert np.all(steps > 0) and steps[-1] < steps[0], f
    M, C, visc, _ = loading
    rows = [r for r in ex.measurements() if round(r["omega"], 3) == 7.003]
    want = {r["file"]: r["predicted"] for r in ex.comparison(full, M, C, visc, rows)}
    for r in ex.comparison(coarse, M, C, visc, rows):
        assert r["predicted"] == pytest.approx(want[r["file"]], rel=0.02), r["file"]


def test_the_readme_quotes_the_validation_page():
    """The README's NTNU figures are the validation page's (which a slow test checks against the example)."""
    import re

    from _docs import README, page

    text = page("validation.md")
    pct = {k: abs(float(v)) for k, v in re.findall(r"^(GM|natural roll period, B|natural roll period, sway fixed)"
                                                    r"[^(]*\(measured [\d.]+, ([+-][\d.]+) %\)", text, re.M)}
    rows = [[c.strip() for c in line.strip().strip("|").split("|")] for line in text.splitlines()
            if line.startswith(("| B |", "| sway fixed |"))]
    ratios = [float(r[6]) for r in rows if len(r) == 11 and r[10] == ""]  # outside the transient band, not doubtful
    assert len(pct) == 3 and len(ratios) == 14
    readme = " ".join(README.read_text().split())
    assert (f"GM within {pct['GM']:.2f} %, natural roll periods within {pct['natural roll period, B']:.2f} % (sway "
            f"free) and {pct['natural roll period, sway fixed']:.2f} % (sway fixed), roll RAOs outside the transient "
            f"band {min(ratios):.2f}-{max(ratios):.2f} times the measured") in readme
