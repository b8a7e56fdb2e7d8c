"""The tank consistency study: the paper's set-up, the calibration, the ensemble maps against shiproll.simulate,
band edges with their resolution, the uncertainty bands and the restoring hypothesis kept apart."""

import math

import numpy as np
import pytest
from typer.testing import CliRunner

from shiproll.cli import app
from shiproll.tank_study import (FAMILIES, breaking_ceiling, calibrate, outcome_maps, paper_model, run_study,
                                 simulated_point, single_frequency_check, wave_reading)
from shiproll.tank_study import paper
from shiproll.tank_study.bands import run_variant, variants
from shiproll.tank_study.maps import band_edges, map_row

from _docs import DOCS, page

runner = CliRunner()
B10 = math.radians(-10.0)


def test_shape_family_keeps_the_slope_and_the_82_deg_zero_and_holds_the_paper_quintic():
    ref = paper_model()
    for s in (paper.PAPER_SHAPE, 0.0, 0.5, 1.0):
        m = paper_model(shape=s)
        assert float(m.restoring_moment(paper.CAPSIZE_ANGLE)) == pytest.approx(0.0, abs=1e-9)
        assert float(m.restoring_moment(1e-4)) / 1e-4 == pytest.approx(paper.OMEGA_N**2, rel=1e-6)
        assert m.vanishing_angle == pytest.approx(paper.CAPSIZE_ANGLE, rel=1e-9)
    mid = math.radians(50)
    assert float(paper_model(shape=1.0).restoring_moment(mid)) > float(ref.restoring_moment(mid))
    assert float(paper_model(shape=paper.PAPER_SHAPE).restoring_moment(mid)) == pytest.approx(
        float(ref.restoring_moment(mid)), rel=1e-12)
    with pytest.raises(ValueError, match="must exceed -1, or the curve changes sign"):
        paper_model(shape=-1.5)
    with pytest.raises(ValueError, match="is not a reading of the paper's damping"):
        paper_model(damping="viscous")


def test_the_two_readings_of_h_differ_by_two_in_the_slope_and_the_ceiling():
    r = wave_reading(14.46, 4.8)
    assert r["pi_h_over_lambda"] == pytest.approx(14.46 / 4.2**2)
    assert r["amplitude"]["slope"] == pytest.approx(2.0 * r["slope"]["slope"])
    assert r["amplitude"]["steepness"] == pytest.approx(2.0 * r["slope"]["steepness"])
    deep = breaking_ceiling(4.8, depth=math.inf)
    assert deep["amplitude"] == pytest.approx(4.2**2 * math.pi * 0.142 / 2.0)
    assert deep["slope"] == pytest.approx(2.0 * deep["amplitude"])
    tank = breaking_ceiling(4.8)   # 0.89 m of water: a lower breaking limit and a shorter wave
    assert tank["amplitude"] < deep["amplitude"]
    assert r["breaking_steepness"] < paper.BREAKING_STEEPNESS


def test_single_frequency_moment_for_56_deg_is_within_2_percent_of_the_harmonic_balance(capsys):
    c = single_frequency_check(paper_model(), 2.4, harmonics=15)
    print(f"56 deg steady roll at 4.8 rad/s: simulated {c['simulated']:.4f} 1/s^2, harmonic balance "
          f"{c['balance']:.4f} 1/s^2 ({100 * c['difference']:+.3f} %), one-term balance {c['one_term']:.4f} 1/s^2")
    assert abs(c["difference"]) < 0.02
    assert not c["balance_sticks"]
    # the one-term balance is a cruder estimate of the same motion; the backbone lies far below the forcing
    assert abs(c["one_term"] / c["simulated"] - 1.0) > abs(c["difference"])
    assert c["backbone"] < 0.75 * c["omega"]
    assert "simulated" in capsys.readouterr().out


@pytest.mark.parametrize("family", list(FAMILIES))
def test_calibration_meets_the_envelope_and_its_errors_scale_with_the_reading_error(family):
    m = paper_model()
    fit = calibrate(m, family, 2.4)
    assert fit.success
    np.testing.assert_allclose(np.degrees(fit.fitted), [-54.0, 58.0], atol=0.01)
    assert 0.0 < fit.level_sd < 0.1 * fit.level and fit.constant > 0.0 and fit.constant_sd > 0.0
    wide = calibrate(m, family, 2.4, sd=math.radians(2.0), guess=(fit.level, fit.constant))
    assert wide.level_sd == pytest.approx(2.0 * fit.level_sd, rel=0.05)


def test_calibration_refuses_an_unreported_speed():
    with pytest.raises(ValueError, match="has no reported envelope"):
        calibrate(paper_model(), "single", 3.0)
    with pytest.raises(ValueError, match="is not an excitation family of the study"):
        calibrate(paper_model(), "bichromatic", 2.4)


@pytest.mark.parametrize("family, speed, seed", [("single", 2.4, 1), ("sloshing", 2.8, 2), ("calibrated", 2.4, 3)])
def test_outcome_maps_from_the_ensemble_agree_with_simulate_on_sampled_points(family, speed, seed):
    m = paper_model()
    levels = np.sort(np.round(np.random.default_rng(seed).uniform(2.0, 20.0, 6), 2))
    ds = outcome_maps(m, family, speed, levels, constant_ratio=0.01, initial=False)
    assert ds.attrs["method"].startswith("sr.ensemble.run_systems")
    kinds = set()
    for b in [None, *paper.BARRIER_ANGLES]:
        row = map_row(ds, b)
        for k, F in enumerate(levels):
            p = simulated_point(m, family, speed, F, b, constant_ratio=0.01)
            where = f"{family}, {speed} rad/s, barrier {b}, F = {F}"
            assert bool(row.capsized[k]) == p["capsized"], where
            if p["capsized"]:
                kinds.add("capsize")
                continue
            kinds.add("impacts" if p["impacts_per_period"] > 0 else "free")
            assert float(row.impacts_per_period[k]) == pytest.approx(p["impacts_per_period"], abs=0.02), where
            assert math.degrees(float(row.peak_angle[k])) == pytest.approx(math.degrees(p["peak_angle"]), abs=0.1), where
            assert math.degrees(float(row.lowest_angle[k])) == pytest.approx(math.degrees(p["lowest_angle"]), abs=0.1)
    assert kinds == {"capsize", "impacts", "free"}   # the sample covers every kind of outcome


def test_maps_carry_units_and_the_initial_condition_fraction():
    ds = outcome_maps(paper_model(), "single", 2.4, [4.0, 17.0], barriers=[None, B10], n_angles=2, n_velocities=2)
    for name, var in ds.data_vars.items():
        assert var.attrs.get("units") is not None and var.attrs.get("long_name"), name
    frac = map_row(ds, B10).capsize_fraction.values
    assert frac[0] == 0.0 and frac[1] == 1.0


def test_band_edges_at_minus_10_deg_come_with_their_resolution_and_hold_in_simulate():
    m = paper_model()
    coarse = outcome_maps(m, "single", 2.4, [1.0, 4.0, 8.0, 12.0, 16.0], barriers=[None, B10], initial=False)
    (e,) = band_edges(m, "single", 2.4, B10, coarse, refine=7)
    assert e["upper_resolution"] == pytest.approx(0.5) and e["lower_resolution"] == pytest.approx(3.0 / 8)
    assert 12.0 <= e["upper"] < 16.0 and 1.0 < e["lower"] <= 4.0
    assert e["ended_by"] == "capsize"
    inside = simulated_point(m, "single", 2.4, e["upper"], B10)
    above = simulated_point(m, "single", 2.4, e["upper"] + e["upper_resolution"], B10)
    assert not inside["capsized"] and inside["impacts_per_period"] == pytest.approx(1.0)
    assert above["capsized"]


def test_uncertainty_variants_recalibrate_and_the_shapes_are_labelled_hypotheses():
    vs = variants(shapes=(1.0,), seeds=(0,))
    assert vs[0].group == "reference" and not vs[0].hypothesis
    hyp = [v for v in vs if v.hypothesis]
    assert [v.group for v in hyp] == ["restoring shape (hypothesis)"]
    assert all(not v.hypothesis for v in vs if v.group != "restoring shape (hypothesis)")
    static = next(v for v in vs if v.group == "natural frequency")
    assert static.model.omega_n == pytest.approx(paper.OMEGA_N_STATIC)
    r = run_variant(hyp[0], step=2.0, refine=2)
    assert r["fit"].success and r["fit"].level < calibrate(paper_model(), "single", 2.4).level


def test_study_report_keeps_the_hypothesis_apart_and_names_both_readings_of_h():
    r = run_study(speeds=(2.4,), families=("single",), step=3.0, initial=False, bands=True, shapes=(1.0,),
                  seeds=(0,), refine=2, harmonics=5)
    text = r.report()
    ref, hyp = text.index("## Uncertainty bands"), text.index("a hypothesis, not the reproduction")
    assert ref < hyp
    assert "restoring shape 1 through the 82 deg zero" in text[hyp:]
    assert "restoring shape 1" not in text[ref:hyp]
    assert "h the wave amplitude (as the paper says), the wave slope is k a = 2 pi h / lambda" in text
    assert "pi h / lambda as the slope (h then the wave height), k a = pi h / lambda" in text
    assert text.startswith("# The reference tank experiments") and "Verdict:" in text


def test_tank_study_command_writes_the_report_and_the_maps(tmp_path):
    import xarray as xr

    out = tmp_path / "study"
    result = runner.invoke(app, ["tank-study", "--quick", "-o", str(out)], terminal_width=120)
    assert result.exit_code == 0, result.output
    assert "calibrating the level and mean to the free envelope" in result.output
    assert "Verdict:" in result.output
    assert (out / "report.md").read_text().startswith("# The reference tank experiments")
    assert (out / "map_single_2.4.png").stat().st_size > 10_000
    ds = xr.open_dataset(out / "map_single_2.4.nc", engine="h5netcdf")
    assert ds.peak_angle.attrs["units"] == "rad" and ds.attrs["family"] == "single"


def test_tank_study_command_refuses_a_speed_without_an_envelope(tmp_path):
    result = runner.invoke(app, ["tank-study", "--speed", "3", "-o", str(tmp_path)])
    assert result.exit_code == 2 and "has no reported free envelope" in result.output


def test_documentation_says_which_reading_of_h_gives_which_slope_and_shows_the_gallery():
    for name in ("guide/tank-experiments.md", "gallery/tank-consistency.md"):
        text = " ".join(page(name).replace("`", "").split())
        assert "h the wave amplitude" in text and "k a = 2 pi h / lambda" in text, name
        assert "k a = pi h / lambda" in text, name
    assert "gallery/tank-consistency" in page("index.md")
    gallery = page("gallery/tank-consistency.md")
    images = [line.split("](")[1].rstrip(")") for line in gallery.splitlines() if line.startswith("![")]
    assert len(images) == 5
    for rel in images:
        path = (DOCS / "gallery" / rel).resolve()
        assert path.exists() and path.stat().st_size < 250_000, rel
    hyp = gallery.index("## A hypothesis, not the reproduction")
    assert "restoring shape 1 through the 82 deg zero" not in gallery[:hyp].split("## Uncertainty bands")[1]


def _table(report, title):
    body = report.split(f"## {title}\n", 1)[1].split("\n## ", 1)[0]
    return "\n".join(line for line in body.splitlines() if line.startswith("|"))


@pytest.mark.slow
def test_full_study_finds_the_paper_cannot_meet_both_observations_as_the_gallery_prints():
    r = run_study(step=0.5, bands=False, initial=False)
    for speed in paper.MOTOR_SPEEDS:
        fit = r.fits[("single", speed)]
        edges = r.edges[("single", speed, -10)]
        if edges:
            assert edges[-1]["upper"] < fit.level - 2.0 * fit.level_sd
        for fam in FAMILIES:
            assert r.at_envelope[(fam, speed, -40)]["capsized"]
    assert not r.consistent()
    report, gallery = r.report(), page("gallery/tank-consistency.md")
    for title in ("Calibration of the excitation to the free envelopes", "Band edges at -10 deg",
                  "The calibrated moment as a tank wave: the two readings of h",
                  "The single-frequency moment for a 56 deg steady roll"):
        assert _table(report, title) in gallery, title
