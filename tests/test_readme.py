"""The README's Python examples run as written, and what their comments claim about the printed values holds."""

import math
import re
from pathlib import Path

import numpy as np
import pytest

from _docs import pages

README = Path(__file__).resolve().parents[1] / "README.md"
# every Python block of the README and of the documentation's pages, each once
BLOCKS = list(dict.fromkeys(b for p in pages() for b in re.findall(r"```python\n(.*?)```", p.read_text(), flags=re.S)))


def _block0(ns):  # the tank case against a floe: impacts with time, angle, velocities; a Dataset with units
    res, ds = ns["res"], ns["ds"]
    assert res.success and len(res.impacts) > 0
    assert res.impacts.dtype.names == ("time", "angle", "velocity_before", "velocity_after")
    assert (res.impacts["angle"] == pytest.approx(math.radians(-20))) and (res.impacts["velocity_before"] < 0).all()
    for name in ("roll_angle", "roll_velocity", "roll_acceleration", "excitation"):
        assert name in ds and "long_name" in ds[name].attrs
    assert ds.roll_angle.attrs["units"] == "rad"


def _block1(ns):  # sticking: start, end [s], angle [rad], kind ('barrier' or 'friction')
    sticks = ns["res"].sticks
    assert len(sticks) > 0
    for start, end, angle, kind in sticks.tolist():
        assert end > start and kind in ("barrier", "friction") and angle == pytest.approx(-0.1)


def _block2(ns):  # the Ivanov formulation agrees with the event-driven engine, "~1e-12 s"
    a, b = ns["a"], ns["b"]
    assert len(a.impacts) == len(b.impacts) > 0
    assert float(np.max(np.abs(np.asarray(a.impacts["time"]) - np.asarray(b.impacts["time"])))) < 1e-9


def _block3(ns):  # KVLCC2 subset: "natural roll frequency, ~2.47 rad/s"; the report has values with errors
    assert float(ns["spec"].peak_omega.values[0]) == pytest.approx(2.47, rel=0.01)
    report = ns["fit"].report()
    for name in ("omega_n", "zeta", "quadratic_damping"):
        assert re.search(rf"{name}\s+=\s+\S+", report)
    assert "+/-" in report and ns["fit"].params["omega_n"] == pytest.approx(2.47, rel=0.01)


def _block4(ns):  # HERM: amplitude peaks near 1.38 rad/s, phase shift "90 at the natural frequency"; Stern row
    ds, res = ns["ds"], ns["res"]
    up = ds.sel(direction="up")
    omega = up.omega.values
    assert abs(omega[int(np.nanargmax(up.roll_amplitude.values))] - 1.38) <= 0.05
    shift = up.phase_shift.values
    assert np.all(np.diff(shift) > 0) and float(np.interp(1.38, omega, shift)) == pytest.approx(90.0, abs=3.0)
    assert res.kind == "monotonic" and res.R == pytest.approx(0.25) and res.p == pytest.approx(2.0)
    assert all(col in str(res) for col in ("S1", "S2", "S3", "R", "p", "delta", "U"))


def _block5(ns):  # basins: outcome shares sum to one; integrity measures with their reference
    ds = ns["ds"]
    assert float(ds.fraction.sum()) == pytest.approx(1.0)
    itg = ns["sr"].basins.integrity(ds)
    for name in ("gim", "lim", "integrity_factor"):
        assert name in itg and math.isfinite(float(itg[name]))
    assert "reference" in itg.attrs


def _block_chatter(ns):  # the measured law: rest below the threshold, "leaves at 46.0000005 s" for every h
    res = ns["res"]  # the last threshold of the loop, 1e-4
    assert len(res.sticks) == 1 and res.sticks["kind"][0] == "barrier"
    assert res.sticks["end"][0] == pytest.approx(46.0000005, abs=1e-6)
    assert res.sticks["start"][0] < 46.0


def _block_ikeda(ns):  # KVLCC2 Ikeda components at 5 deg in N m s; (B1, B2) of the total
    ds = ns["ds"]
    for name in ("friction", "eddy", "lift", "wave", "total"):
        assert ds[name].attrs["units"] == "N m s" and np.all(np.isfinite(ds[name].values))
    parts = sum(float(ds[n][1]) for n in ("friction", "eddy", "lift", "wave", "bilge_keel"))
    assert float(ds.total[1]) == pytest.approx(parts, rel=1e-12)
    assert float(ds.lift[1]) == 0.0  # no lift at zero speed
    b1, b2 = ns["split_damping"](0.30, ds.roll_amplitude.values, ds.total.values)
    assert b1 >= 0 and b2 > 0


def _block_hull(ns):  # box barge: hydrostatics with units, a vanishing angle, the model from the hull
    hyd, curve, model = ns["hyd"], ns["curve"], ns["model"]
    for name in ("draught", "kb", "bm", "gm", "waterplane_area"):
        assert "units" in hyd[name].attrs
    assert float(hyd.kb) == pytest.approx(float(hyd.draught) / 2, rel=1e-9)  # a box: KB = T / 2
    assert 0 < math.degrees(curve.vanishing_angle) < 180
    assert model.omega_n > 0 and model.zeta > 0


def _block_coupled(ns):  # a box free in sway, heave and roll in a wave at the roll resonance, against a barrier
    model, res = ns["model"], ns["res"]
    assert model.dofs == ("sway", "heave", "roll")
    assert model.memory.report().memory_fit_error.values.max() < 0.03     # what the block prints: about 2 %
    assert res.status == 0 and len(res.impacts) > 10
    np.testing.assert_allclose(res.impacts["angle"], np.radians(-5.0))
    ds = res.to_xarray()
    assert ds.sway.attrs["units"] == "m" and float(np.abs(ds.heave).max()) > 0.05


def _block_parametric(ns):  # KVLCC2 in a wave: "h = 0.0203", GM 5.512 .. 5.756 (5.669 calm), 16 kn at 1.9999
    wave, pts, chart = ns["wave"], ns["pts"], ns["chart"]
    assert float(wave.gm_wave.min()) == pytest.approx(5.512, abs=5e-4)
    assert float(wave.gm_wave.max()) == pytest.approx(5.756, abs=5e-4)
    assert float(wave.gm) == pytest.approx(5.669, abs=5e-4)
    assert float(pts.modulation) == pytest.approx(0.0203, abs=5e-5)
    assert float(pts.frequency_ratio[-1, 0]) == pytest.approx(1.9999, abs=5e-5)
    assert pts.stable.values.ravel().tolist() == [1.0, 1.0, 0.0]  # the last loop: zeta 0.0049
    assert 4 * 0.0133 > float(pts.modulation) > 4 * 0.0049
    assert chart.floquet_multiplier.attrs["units"] == "1" and not chart.stable.sel(frequency_ratio=2.0, modulation=0.3)


def _block_seaway(ns):  # seaway: counted probabilities with their intervals, fewer past larger angles; capsizes
    st = ns["st"]
    p, lo, hi = (st[n].values for n in ("event_probability", "event_probability_lower", "event_probability_upper"))
    assert np.all((lo <= p) & (p <= hi)) and np.all(np.diff(st.event_count.values) <= 0)
    assert 0 < int(st.capsize_event_count) < int(st.capsize_realisations_used)
    assert 0.0 <= float(st.capsize_rate_constancy_p_value) <= 1.0
    for name, var in st.data_vars.items():
        assert "units" in var.attrs and "long_name" in var.attrs, name


def _block_sgisc(ns):  # KVLCC2 level 1: GM_C 5.6694, 5.5119 .. 5.7563, Delta GM1 0.1222, ratio 0.02155, undetermined;
    # level 2 in the ship's own wave: h 0.0203, C_i 0 at 15.5 kn, 1 at 17 kn, unstable 15.92-16.08 kn in head seas
    ds = ns["level1"].dataset
    assert float(ds.gm) == pytest.approx(5.6694, abs=5e-5)
    assert float(ds.gm_wave_min) == pytest.approx(5.5119, abs=5e-5)
    assert float(ds.gm_wave_max) == pytest.approx(5.7563, abs=5e-5)
    assert float(ds.delta_gm) == pytest.approx(0.1222, abs=5e-5)
    assert float(ds.delta_gm_ratio) == pytest.approx(0.02155, abs=5e-6)
    assert ns["level1"].outcome == "undetermined" and "missing (no standard file given): R_PR;" in ns["level1"].report()
    l2 = ns["level2"].dataset  # the last loop: 17 kn
    assert float(l2.modulation[0]) == pytest.approx(0.0203, abs=5e-5)
    assert l2.case_index.values.tolist() == [1] and float(l2.c1) == 1.0
    assert float(l2.unstable_speed[0]) / ns["knot"] == pytest.approx(15.92, abs=5e-3)
    band = l2.sel(wave_heading=math.pi, method="nearest")
    assert float(band.unstable_band_upper[0, 0]) / ns["knot"] == pytest.approx(16.08, abs=5e-3)
    assert "head seas unstable 15.92-16.08 kn (stable elsewhere from 0 to 17.00 kn)" in ns["level2"].report()
    low = ns["parametric_level2_check1"](ns["ship"], kg=18.6, cases=ns["own_wave"], service_speed=15.5 * ns["knot"],
                                         zeta=0.0049, omega_n=0.3007, n_crests=16, r_pr0=0.06)
    assert float(low.dataset.c1) == 0.0 and low.outcome == "not vulnerable"


def _block_dead_ship(ns):  # KVLCC2 with the assumed windage: lw1 0.01090 m, theta_c 65.64 deg, a 0.3606, b 1.5506
    # m rad, b / a 4.300, not vulnerable; level 2 (always run): C = sum W_i C_S,i inside its bounds, undetermined
    l1, l2 = (r.dataset for r in ns["dead"].results)
    assert float(l1.steady_wind_heeling_lever) == pytest.approx(0.01090, abs=5e-6)
    assert math.degrees(float(l1.second_intercept_angle)) == pytest.approx(65.64, abs=5e-3)
    assert float(l1.area_a) == pytest.approx(0.3606, abs=5e-5) and float(l1.area_b) == pytest.approx(1.5506, abs=5e-5)
    assert float(l1.area_ratio) == pytest.approx(4.300, abs=5e-4) and ns["dead"].results[0].outcome == "not vulnerable"
    w, cs = l2.sea_state_probability.values, l2.short_term_index.values
    assert float(l2.dead_ship_index) == pytest.approx(float((w * cs).sum()), rel=1e-12)
    assert float(l2.dead_ship_index_lower) <= float(l2.dead_ship_index) <= float(l2.dead_ship_index_upper)
    assert ns["dead"].results[1].outcome == "undetermined" and "missing (no standard file given): R_DS0;" in \
        ns["dead"].report()


#: Each README block is recognised by a snippet of its code and has its claims checked.
CLAIMS = [
    ("sr.Barrier(math.radians(-20), restitution=0.73)", _block0),
    ("print(res.sticks)", _block1),
    ('formulation="ivanov"', _block2),
    ("model_test_21337_roll_24-44s.csv", _block3),
    ("herm_sweep", _block4),
    ("sr.basins.compute", _block5),
    ("sr.ExponentialRestitution(-0.209, -0.0296)", _block_chatter),
    ("from shiproll.hull.damping import ikeda", _block_ikeda),
    ("Hull.box(length=10.0", _block_hull),
    ("cummins_model(box", _block_coupled),
    ("gz_in_waves(ship", _block_parametric),
    ("sr.seaway.DeadShip(ship, sea)", _block_seaway),
    ("parametric_level1(ship", _block_sgisc),
    ("assess_dead_ship(", _block_dead_ship),
]


#: The package's warnings a block is expected to give (the identification warns that its residual is structured).
EXPECTED_WARNINGS = {"model_test_21337_roll_24-44s.csv": "the residual is structured, not noise"}


def _check_for(code):
    found = [check for key, check in CLAIMS if key in code]
    assert len(found) == 1, "each README block needs exactly one claim check in tests/test_readme.py"
    return found[0]


@pytest.mark.parametrize("code", BLOCKS, ids=[f"block{i}" for i in range(len(BLOCKS))])
def test_readme_example_runs_and_its_printed_claims_hold(code, monkeypatch, capsys):
    monkeypatch.chdir(README.parent)  # the examples are written to run from a checkout
    import warnings

    import shiproll

    check = _check_for(code)
    ns = {}
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", shiproll.ShiprollWarning)
        exec(compile(code, str(README), "exec"), ns)
    ours = [str(w.message) for w in caught if issubclass(w.category, shiproll.ShiprollWarning)]
    expected = [text for key, text in EXPECTED_WARNINGS.items() if key in code]
    assert all(any(text in m for text in expected) for m in ours), ours
    assert all(any(text in m for m in ours) for text in expected), (expected, ours)
    assert capsys.readouterr().out.strip()  # it prints what it says it prints
    check(ns)


def test_readme_has_the_two_setup_commands():
    setup = README.read_text().split("<!-- setup:begin -->")[1].split("<!-- setup:end -->")[0]
    cmds = [line for line in setup.splitlines() if line.startswith((".venv", "python"))]
    assert len(cmds) == 2 and "shiproll demo" in cmds[0] and "pytest" in cmds[1]
