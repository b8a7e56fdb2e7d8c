"""The lockstep ensemble kernel against the core simulator, trajectory by trajectory."""

import math
import re

import numpy as np
import pytest

import shiproll as sr
from shiproll import ensemble
from shiproll.engine.pack import pack_system
from shiproll.engine.physics import acceleration, excitation
from shiproll.ensemble.lane import accel_xi
from shiproll.scenario import Scenario

# the tank case with barrier at half its calibrated wave moment: at the full moment (issue 13) it capsizes,
# and these checks need trajectories that keep impacting, sticking and slipping
_TEXT = (__import__("pathlib").Path(sr.__file__).parent / "examples" / "tank_barrier_-20deg.toml").read_text()
TANK = Scenario.from_dict(__import__("tomllib").loads(
    re.sub(r"alpha0 = ([0-9.]+)", lambda m: f"alpha0 = {0.5 * float(m.group(1))}", _TEXT)))


def _tank():
    model, exc, bar, _ = TANK.build()
    return model, exc, bar


def test_lane_acceleration_is_the_engine_acceleration_bit_for_bit():
    model, exc, bar = _tank()
    p = pack_system(model, exc, bar)
    rng = np.random.default_rng(3)
    for t, phi, v in rng.uniform([0, -1.2, -3], [50, 1.2, 3], size=(200, 3)):
        s = 1.0 if v >= 0 else -1.0
        assert accel_xi(excitation(t, p), t, phi, v, s, p) == acceleration(t, phi, v, s, p)


def check_against_core(method):
    """Impacts, dry friction, sticking: every stroboscopic point within 1e-6 of sr.simulate."""
    model, exc, bar = _tank()
    rng = np.random.default_rng(0)
    y0 = np.column_stack([rng.uniform(-0.3, 0.6, 6), rng.uniform(-2.0, 2.0, 6)])
    y0[0] = (bar.angle, -1.0)          # starts with an impact
    y0[1] = (0.05, 0.0)                 # starts at rest (stick test at t0)
    periods = 3
    ds = ensemble.run(model, exc, bar, y0=y0, periods=periods, method=method, steps_per_period=6144,
                      rtol=1e-10, atol=1e-12)
    T = ds.attrs["forcing_period"]
    for i in range(len(y0)):
        ref = sr.simulate(model, exc, barrier=bar, y0=y0[i], t_span=(0.0, periods * T),
                          t_eval=T * np.arange(periods + 1), rtol=1e-11, atol=1e-13)
        assert int(ds.status[i]) == 0 and ref.status == 0
        np.testing.assert_allclose(ds.roll_angle[i].values, ref.phi, atol=1e-6)
        np.testing.assert_allclose(ds.roll_velocity[i].values, ref.dphi, atol=1e-6)
        assert int(ds.impact_count[i].sum()) == len(ref.impacts)


def test_sections_agree_with_the_core_simulator_per_trajectory():
    check_against_core("rk4")


def test_capsize_time_agrees_with_the_core_simulator():
    model = sr.RollModel.from_capsize_angle(1.0, 1.0, zeta=0.02)
    exc = sr.HarmonicMoment(0.3, 0.9)
    y0 = np.array([(0.6, 0.6), (-0.5, -0.7), (0.0, 0.1)])
    ds = ensemble.run(model, exc, y0=y0, periods=10, steps_per_period=2048)
    for i in range(3):
        ref = sr.simulate(model, exc, y0=y0[i], t_span=(0, 10 * ds.attrs["forcing_period"]), rtol=1e-11, atol=1e-13)
        assert ref.capsized == (int(ds.status[i]) == 1)
        if ref.capsized:
            assert float(ds.capsize_time[i]) == pytest.approx(ref.capsize_time, abs=1e-6)


def test_results_do_not_depend_on_the_other_trajectories():
    """The same initial condition gives the same bits alone, among others, or in another order."""
    model, exc, bar = _tank()
    rng = np.random.default_rng(1)
    y0 = np.column_stack([rng.uniform(-0.3, 0.6, 150), rng.uniform(-2.0, 2.0, 150)])
    kw = dict(periods=4, stop_periodic=True, steps_per_period=768)
    full = ensemble.run(model, exc, bar, y0=y0, **kw)
    part = ensemble.run(model, exc, bar, y0=y0[[97, 3, 140]], **kw)
    for k, i in enumerate((97, 3, 140)):
        np.testing.assert_array_equal(full.roll_angle[i].values, part.roll_angle[k].values)
        np.testing.assert_array_equal(full.status[i].values, part.status[k].values)


def test_early_termination_on_a_known_attractor_and_on_a_period():
    model = sr.RollModel(2.0, zeta=0.1)
    exc = sr.HarmonicMoment(3.0, 1.5)
    bar = sr.Barrier(-0.3, 0.8)
    free = ensemble.run(model, exc, bar, y0=[(0.1, 0.0)], periods=60, stop_periodic=True)
    assert int(free.status[0]) == 3 and int(free.period[0]) == 1
    k = int(free.periods_run[0])
    point = (float(free.roll_angle[0, k]), float(free.roll_velocity[0, k]))
    known = ensemble.run(model, exc, bar, y0=[(0.2, 0.5), (0.0, -1.0)], periods=60, attractors=[([point], 1e-3)])
    assert (known.status.values == 2).all() and (known.attractor.values == 0).all()
    assert (known.periods_run.values < k).all()
    assert (known.convergence_time.values > 0).all()


def test_parameter_ensemble_matches_single_runs():
    m = sr.RollModel(2.0, zeta=0.1)
    items = [(m, sr.HarmonicMoment(a, 1.5), None) for a in (0.5, 1.0, 2.0)]
    ds = ensemble.run_systems(items, y0=[(0.1, 0.0)] * 3, system=[0, 1, 2], periods=5)
    for k, (mm, e, _) in enumerate(items):
        one = ensemble.run(mm, e, y0=[(0.1, 0.0)], periods=5)
        np.testing.assert_array_equal(ds.roll_angle[k].values, one.roll_angle[0].values)


def test_forcing_period_of_commensurate_terms():
    model, exc, _ = _tank()
    T, periodic = ensemble.forcing_period(model, exc)
    assert periodic and T == pytest.approx(2 * math.pi / 0.4)
    T2, periodic2 = ensemble.forcing_period(model, sr.HarmonicMoment(1.0, 1.0) + sr.HarmonicMoment(1.0, math.sqrt(2)))
    assert not periodic2 and T2 == pytest.approx(2 * math.pi)


def test_input_messages():
    m = sr.RollModel(2.0)
    with pytest.raises(ValueError, match=r"y0 must have shape \(n, 2\)"):
        ensemble.run(m, y0=[1.0, 2.0, 3.0], periods=2)
    with pytest.raises(ValueError, match="method must be one of"):
        ensemble.run(m, y0=[(0.1, 0)], periods=2, method="euler")
    with pytest.raises(ValueError, match="periods=0 must be at least 1"):
        ensemble.run(m, y0=[(0.1, 0)], periods=0)
    with pytest.raises(ValueError, match="steps_per_period=2 is too small"):
        ensemble.run(m, y0=[(0.1, 0)], periods=2, steps_per_period=2)
    with pytest.raises(TypeError, match="model must be a shiproll.RollModel"):
        ensemble.run("ship", y0=[(0.1, 0)], periods=2)
    with pytest.raises(ValueError, match="system must give"):
        ensemble.run_systems([(m, None, None)], y0=[(0.1, 0)], system=[3], periods=2)


def _gz_model():
    ang = np.radians([0, 10, 20, 30, 40, 50, 60, 70])
    curve = sr.GZCurve(ang, np.array([0, 0.17, 0.33, 0.42, 0.40, 0.30, 0.15, -0.02]), scale=50.0)
    return sr.RollModel(math.sqrt(50 * curve.gm), zeta=0.05, restoring=curve)


@pytest.mark.parametrize("case", ["random_restitution", "tabulated_excitation", "gz_restoring"])
def test_other_laws_agree_with_the_core_simulator(case):
    """Random e (counter-based draws per impact), a non-periodic table, a GZ curve (scalar lane path)."""
    m = sr.RollModel.from_capsize_angle(2.0, 1.2, zeta=0.05, coulomb=0.1)
    exc, bar, period = sr.HarmonicMoment(0.9, 1.5), sr.Barrier(-0.3, 0.75), None
    if case == "random_restitution":
        bar = sr.Barrier(-0.3, sr.RandomRestitution(0.75, 0.1, seed=7))
    elif case == "tabulated_excitation":
        t = np.linspace(0, 60, 6001)
        exc, period = sr.TabulatedExcitation(t, 0.9 * np.sin(1.5 * t) + 0.3 * np.sin(2.3 * t)), 2 * np.pi / 1.5
    else:
        m = _gz_model()
    y0 = np.array([(0.1, 0.0), (0.2, -0.5), (-0.1, 0.3)])
    ds = ensemble.run(m, exc, bar, y0=y0, periods=5, period=period, steps_per_period=4096)
    T = ds.attrs["forcing_period"]
    for i in range(3):
        r = sr.simulate(m, exc, barrier=bar, y0=y0[i], t_span=(0, 5 * T), t_eval=T * np.arange(6), rtol=1e-11,
                        atol=1e-13)
        np.testing.assert_allclose(ds.roll_angle[i].values, r.phi, atol=1e-7)
        assert int(ds.impact_count[i].sum()) == len(r.impacts)


@pytest.mark.parametrize("shape,dtype", [((40, 9, 2), float), ((40, 9), np.int64), ((40, 9), float), ((40, 9), np.int8)])
def test_chronological_puts_the_ring_in_sample_order(shape, dtype):
    from shiproll.ensemble.driver import chronological

    rng = np.random.default_rng(3)
    ring = (rng.normal(size=shape) * 100).astype(dtype)
    samples = rng.integers(0, 30, shape[0])
    samples[:3] = (0, shape[1] - 1, shape[1])          # fewer samples than the ring, exactly full, wrapped
    got = chronological(ring, samples)
    assert got.shape == shape and got.dtype == np.float64
    nrec = shape[1]
    for i in range(shape[0]):                           # oracle: walk the sample numbers one by one
        for col, j in enumerate(range(samples[i] - nrec + 1, samples[i] + 1)):
            want = np.full(shape[2:], np.nan) if j < 0 else ring[i, j % nrec]
            np.testing.assert_array_equal(got[i, col], want)


def _realisations(n, seed):
    """``n`` systems of one ship that differ in their excitation only (three random wave terms each), a barrier
    on most of them and dry friction: what a block of sea realisations holds."""
    m = sr.RollModel.from_capsize_angle(0.8, math.radians(40), zeta=0.05, quadratic_damping=0.1, coulomb=0.02)
    rng = np.random.default_rng(seed)
    items = []
    for k in range(n):
        a, w, ph = rng.uniform(0.05, 0.3, 3), rng.uniform(0.5, 1.2, 3), rng.uniform(0.0, 6.0, 3)
        exc = sr.HarmonicMoment(a[0], w[0], ph[0]) + sr.HarmonicMoment(a[1], w[1], ph[1]) + sr.HarmonicMoment(
            a[2], w[2], ph[2])
        items.append((m, exc, sr.Barrier(math.radians(-15), 0.6) if k % 50 < 40 else None))
    return items, np.column_stack([rng.uniform(-0.2, 0.3, n), rng.uniform(-0.2, 0.2, n)])


def test_realisations_share_blocks_and_give_the_bits_of_a_block_each():
    """Systems that differ in their excitation only run in shared blocks, each lane with its own excitation;
    every output equals, bit for bit, the run with one block per system."""
    from shiproll.ensemble import driver, systems

    items, y0 = _realisations(150, 3)
    S = systems.pack_systems(items, period=2.0, steps_per_period=16)
    idx = np.arange(len(items))
    _, c_sys, lo, hi = systems.chunks(idx, S.info, 2, S.P)
    # barrier and free systems do not share; at most half of each group per block on two threads
    assert len(c_sys) < 10 and (hi - lo).max() == 40
    assert len(systems.chunks(idx, S.info, 2)[1]) == 150  # without the packed rows: a block each
    shared = driver.integrate(S, y0, idx, periods=60, nrec=61)
    alone = {}
    for k in range(0, 150, 7):  # each alone in a run of its own
        r = driver.integrate(systems.pack_systems([items[k]], period=2.0, steps_per_period=16), y0[k:k + 1],
                             periods=60, nrec=61)
        alone[k] = r
    for k, r in alone.items():
        for name in ("status", "samples", "stop_time", "ring", "impacts", "stick_time", "chatter", "period"):
            assert np.array_equal(shared[name][k], r[name][0], equal_nan=True), (k, name)
    assert shared["impacts"].sum() > 100 and (shared["stick_time"] > 0).any()
