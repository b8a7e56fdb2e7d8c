"""Basin maps: invariants, the separatrix of the conservative case, layout independence, messages."""

import numpy as np
import pytest

import shiproll as sr
from shiproll import basins

SOFT = sr.RollModel.from_capsize_angle(1.0, 1.2, zeta=0.1)
WAVE = sr.HarmonicMoment(0.12, 0.9)
GRID = dict(phi=(-1.3, 1.3, 20), dphi=(-1.2, 1.2, 20))


@pytest.fixture(scope="module")
def forced():
    return basins.compute(SOFT, WAVE, **GRID, periods=40)


def test_fractions_lie_in_unit_interval_and_sum_to_one(forced):
    f = forced.fraction.values
    assert np.all((f >= 0) & (f <= 1))
    assert f.sum() == pytest.approx(1.0, abs=1e-12)
    lab = forced.label.values
    for outcome, frac in zip(forced.outcome.values, f):
        assert frac == pytest.approx((lab == outcome).mean())
    assert forced.sizes["attractor"] >= 1 and 0 < f[1] < 1          # some cells capsize, some do not
    for name in ("label", "capsize_time", "convergence_time", "fraction", "attractor_angle", "regime"):
        assert {"long_name", "units"} <= set(forced[name].attrs)


def test_capsize_time_and_convergence_maps(forced):
    lab = forced.label.values
    ct = forced.capsize_time.values
    assert np.all(np.isfinite(ct[lab == -1])) and np.all(np.isnan(ct[lab != -1]))
    conv = forced.convergence_time.values[lab >= 0]
    assert np.isfinite(conv).mean() > 0.9 and np.nanmin(conv) >= 0


def test_unforced_undamped_safe_region_is_the_separatrix():
    """Energy below the vanishing-angle level: safe; above: capsize; cell by cell off the boundary."""
    model = sr.RollModel.from_capsize_angle(1.0, 1.0)
    ds = basins.compute(model, None, phi=(-0.98, 0.98, 24), dphi=(-0.9, 0.9, 24), periods=20, seeds=4)
    pp, vv = np.meshgrid(ds.initial_angle.values, ds.initial_velocity.values)
    energy = 0.5 * vv**2 + model.potential(pp)
    level = float(model.potential(model.vanishing_angle))
    capsized = ds.label.values == -1
    below, above = energy < 0.93 * level, energy > 1.07 * level
    assert below.sum() > 100 and above.sum() > 50
    assert not capsized[below].any()
    assert capsized[above].all()
    np.testing.assert_array_equal(ds.reference_safe.values.astype(bool)[below | above], below[below | above])


def test_labels_do_not_depend_on_the_tiles():
    a = basins.compute(SOFT, WAVE, **GRID, periods=30, tile=64)
    b = basins.compute(SOFT, WAVE, **GRID, periods=30, tile=(3, 7))
    for name in ("label", "status", "capsize_time", "convergence_time", "periods_run", "attractor_angle"):
        np.testing.assert_array_equal(a[name].values, b[name].values)


def test_without_early_termination_the_map_is_the_same():
    a = basins.compute(SOFT, WAVE, **GRID, periods=40)
    b = basins.compute(SOFT, WAVE, **GRID, periods=40, early_termination=False)
    assert (a.label.values == b.label.values).mean() > 0.97
    assert a.periods_run.values.mean() < b.periods_run.values.mean()


def test_barrier_cells_beyond_it_are_left_out():
    bar = sr.Barrier(-0.5, 0.8)
    ds = basins.compute(SOFT, WAVE, bar, phi=(-0.8, 1.2, 12), dphi=(-1.0, 1.0, 10), periods=20)
    beyond = ds.initial_angle.values < bar.angle
    assert (ds.label.values[:, beyond] == -3).all() and (ds.label.values[:, ~beyond] != -3).all()
    assert ds.fraction.sum() == pytest.approx(1.0)


def test_integrity_measures(forced):
    itg = basins.integrity(forced)
    assert 0.0 < float(itg.gim) < 2.0
    assert 0.0 < float(itg.lim) <= float(itg.integrity_factor)
    assert float(itg.safe_fraction) == pytest.approx(1.0 - float(forced.fraction.sel(outcome=-1)))
    same = basins.integrity(forced, reference=forced)
    assert float(same.gim) == pytest.approx(1.0)
    for name in ("gim", "lim", "integrity_factor", "safe_fraction"):
        assert itg[name].attrs["units"] == "1"
    assert np.isnan(float(basins.integrity(forced, attractor=99).lim))


def test_input_messages():
    with pytest.raises(ValueError, match="looks like degrees"):
        basins.compute(SOFT, WAVE, phi=(-40, 40, 10), dphi=(-1, 1, 10), periods=5)
    with pytest.raises(ValueError, match=r"dphi must be \(lo, hi, n\)"):
        basins.compute(SOFT, WAVE, phi=(-1, 1, 10), dphi=(1, -1, 10), periods=5)
    with pytest.raises(ValueError, match="periods=0 must be at least 1"):
        basins.compute(SOFT, WAVE, phi=(-1, 1, 10), dphi=(-1, 1, 10), periods=0)
    with pytest.raises(ValueError, match="method must be 'rk4' or 'adaptive'"):
        basins.compute(SOFT, WAVE, phi=(-1, 1, 10), dphi=(-1, 1, 10), periods=5, method="euler")
    with pytest.raises(ValueError, match="tile must be a positive cell count"):
        basins.compute(SOFT, WAVE, phi=(-1, 1, 10), dphi=(-1, 1, 10), periods=5, tile=0)


@pytest.mark.slow
def test_lockstep_and_adaptive_maps_agree_on_the_tank_case():
    from pathlib import Path

    from shiproll.scenario import Scenario

    model, exc, bar, _ = Scenario.load(Path(sr.__file__).parent / "examples" / "tank_barrier_-30deg.toml").build()
    kw = dict(phi=(bar.angle, 1.2, 24), dphi=(-3.0, 3.0, 24), periods=8)
    a = basins.compute(model, exc, bar, **kw)
    b = basins.compute(model, exc, bar, **kw, method="adaptive")
    assert (a.label.values == b.label.values).mean() > 0.97
    assert a.fraction.values == pytest.approx(b.fraction.values, abs=0.03)



@pytest.mark.parametrize("case", ["smooth", "barrier"])
def test_lockstep_map_agrees_with_a_tight_tolerance_reference(case):
    """The benchmark's maps (smooth forced roll at RK4 T/128; the tank case with a barrier, impacts and dry
    friction at the automatic step) against the core simulator at rtol 1e-10: >= 99.5 % of the cells
    have the same label and the attractors lie where the reference's do."""
    import math
    from pathlib import Path

    from shiproll.scenario import Scenario

    if case == "smooth":
        model = Scenario.load(Path(sr.__file__).parent / "examples" / "tank_no_barrier.toml").build()[0]
        model, exc, bar = model.with_params(coulomb=0.0), sr.WaveExcitation([sr.WaveComponent(0.16, 4.8)]), None
        kw = dict(phi=(-1.3, 1.3, 24), dphi=(-4.0, 4.0, 24), periods=50)
        lock = dict(steps_per_period=128)
    else:
        model, exc, bar = Scenario.load(Path(__file__).parents[1] / "benchmarks" / "bench_case.toml").build()[:3]
        kw = dict(phi=(bar.angle, math.radians(60), 20), dphi=(-3.0, 3.0, 20), periods=12)
        lock = {}
    a = basins.compute(model, exc, bar, **kw, **lock)
    b = basins.compute(model, exc, bar, **kw, method="adaptive", rtol=1e-10, atol=1e-12)
    assert (a.label.values == b.label.values).mean() >= 0.995
    assert np.unique(a.label.values).size >= 2  # capsizes and a safe attractor: a map with something to agree on
    assert a.attractor_angle.values == pytest.approx(b.attractor_angle.values, abs=1e-3)


def _map(label, reference_safe):
    """A hand-made basin map on a 21 x 21 grid over [-1, 1]^2 with attractor 0 at the origin."""
    import xarray as xr

    g = np.linspace(-1.0, 1.0, 21)
    return xr.Dataset(
        {"label": (("initial_velocity", "initial_angle"), label),
         "reference_safe": (("initial_velocity", "initial_angle"), reference_safe),
         "attractor_angle": (("attractor", "point"), [[0.0]]), "attractor_velocity": (("attractor", "point"), [[0.0]])},
        coords={"initial_angle": g, "initial_velocity": g}, attrs={"velocity_scale": 1.0})


def test_integrity_names_its_reference_and_explains_values_above_one():
    yy, xx = np.meshgrid(np.linspace(-1, 1, 21), np.linspace(-1, 1, 21), indexing="ij")
    r = np.hypot(xx, yy)
    label = np.where(r < 0.8, 0, -1)  # a damped safe basin of radius 0.8 ...
    ref = r < 0.5  # ... larger than the undamped separatrix (radius 0.5)
    itg = basins.integrity(_map(label, ref))
    assert float(itg.integrity_factor) > 1.0 and float(itg.gim) > 1.0
    assert "separatrix of the unforced, undamped system" in itg.attrs["reference"]
    assert "above 1" in itg.attrs["note"] and "normalise by the unforced damped basin" in itg.attrs["note"]
    assert "largest circle" in itg.integrity_factor.attrs["definition"]
    same = basins.integrity(_map(label, ref), reference=_map(label, ref))
    assert float(same.integrity_factor) == pytest.approx(1.0) and "note" not in same.attrs
    assert "reference map given" in same.attrs["reference"]


def test_warns_when_undecided_cells_decide_lim():
    yy, xx = np.meshgrid(np.linspace(-1, 1, 21), np.linspace(-1, 1, 21), indexing="ij")
    r = np.hypot(xx, yy)
    label = np.where(r < 0.3, 0, np.where(r < 0.8, -2, -1))  # the basin ends where the time ran out
    with pytest.warns(UserWarning, match=r"LIM = .* is set by undecided cells \(label -2\).*give the cells more periods"):
        itg = basins.integrity(_map(label, r < 0.8))
    assert float(itg.lim_with_undecided) > 2 * float(itg.lim)
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        basins.integrity(_map(np.where(r < 0.3, 0, -1), r < 0.8))  # no undecided cells: no warning
