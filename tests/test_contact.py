"""The contact rules of engine/contact.py, as every integrator applies them.

Oracles: closed-form flights under a constant force (an event-by-event reference in plain Python),
the moment a tabulated force changes sign, and the moments of the Beta law.
"""

import math

import numpy as np
import pytest
from numba import njit

import shiproll as sr
from shiproll.engine.pack import pack_system
from shiproll.engine.contact import scan_release
from shiproll.engine.physics import B3, C1, FRATE, MF, NPOLY, OPOLY, QA, acceleration, excitation
from shiproll.ensemble import kernel as kn

MEASURED_LAW = sr.ExponentialRestitution(-0.209, -0.0296)  # the tank's fit (SPEC 5)
T_REVERSE = 46.0


def pressed_then_released():
    """A ship pressed onto the barrier at 0 by a moment of -2 1/s^2 that turns to +2 at 46 s."""
    exc = sr.TabulatedExcitation([0.0, T_REVERSE, T_REVERSE + 1e-6, 80.0], [-2.0, -2.0, 2.0, 2.0])
    return sr.RollModel(1e-4), exc, sr.Barrier(0.0, MEASURED_LAW)


@pytest.mark.parametrize("chatter_height", [1e-9, 1e-7, 1e-5, 1e-4])
def test_velocity_dependent_restitution_rests_and_leaves_when_the_moment_turns(chatter_height):
    model, exc, floe = pressed_then_released()
    res = sr.simulate(model, exc, barrier=floe, y0=(0.0, -1.0), t_span=(0.0, 50.0), chatter_height=chatter_height)
    assert res.status == 0
    assert res.counters[3] < 400_000  # bounded work: the bounces down to the threshold, then one stick
    sticks = res.sticks
    assert len(sticks) == 1 and sticks["kind"][0] == "barrier"
    # the force crosses zero half-way through the table's step at 46 s
    assert sticks["end"][0] == pytest.approx(T_REVERSE + 5e-7, abs=1e-4)
    assert sticks["start"][0] < T_REVERSE
    # every impact comes before the stick: nothing carried the ship past the moment the force turned
    assert res.impacts["time"].max() <= sticks["start"][0]
    # after leaving, free flight under +2 1/s^2 from rest: phi = (t - t_dep)^2
    t_dep = sticks["end"][0]
    late = res.t > t_dep + 1.0
    np.testing.assert_allclose(res.phi[late], (res.t[late] - t_dep) ** 2, rtol=1e-6)


def test_the_rest_begins_where_the_bounces_fall_below_the_threshold():
    # the bounce sequence by hand: v+ = e(v-) v-, flight 2 v+ / |A|, rest once v+^2 / (2|A|) < h
    h, A = 1e-5, 2.0
    v, t = 1.0, 0.0
    while True:
        vp = float(MEASURED_LAW(v)) * v
        if vp * vp / (2 * A) < h:
            break
        t += 2 * vp / A
        v = vp
    model, exc, floe = pressed_then_released()
    res = sr.simulate(model, exc, barrier=floe, y0=(0.0, -1.0), t_span=(0.0, 50.0), chatter_height=h,
                      rtol=1e-11, atol=1e-13)
    assert res.sticks["start"][0] == pytest.approx(t, abs=1e-6)


def test_the_ensemble_leaves_the_barrier_at_the_same_moment():
    model, exc, floe = pressed_then_released()
    eng = sr.simulate(model, exc, barrier=floe, y0=(0.0, -1.0), t_span=(0.0, 50.0), chatter_height=1e-7)
    ds = sr.ensemble.run(model, exc, floe, y0=[(0.0, -1.0)], periods=50, period=1.0, steps_per_period=64,
                         chatter_height=1e-7, capsize_angle=False)
    assert int(ds.status[0]) == sr.status.DONE
    t = ds.section_time[0].values
    phi = ds.roll_angle[0].values
    after = t >= 47.0
    t_dep = t[after] - np.sqrt(phi[after])  # phi = (t - t_dep)^2 after the release
    np.testing.assert_allclose(t_dep, eng.sticks["end"][0], atol=1e-4)
    assert np.all(phi[(t >= 34) & (t <= T_REVERSE)] == 0.0)  # resting on the barrier from 33.6 s until then
    assert ds.chatter_count[0].values.sum() == 1


def _accumulation_reference(e, v0, f, mf):
    """Event by event, closed-form flights: up at |f| + M_f, down at |f| - M_f (constant force f < -M_f)."""
    a_up, a_down = mf - f, -mf - f
    t, v = 0.0, v0
    while v > 1e-300:
        vp = e * v
        t += vp / a_up + vp / math.sqrt(a_up * a_down)
        v = vp * math.sqrt(a_down / a_up)
    return t


@pytest.mark.parametrize("chatter_height", [1e-3, 1e-6, 1e-9])
def test_friction_gives_the_stick_onset_of_the_event_by_event_reference(chatter_height):
    e, f, mf = 0.7, -2.0, 0.5
    ref = _accumulation_reference(e, 1.0, f, mf)
    no_friction = 2 * e * 1.0 / ((1 - e) * abs(f))
    assert abs(ref - no_friction) > 0.1  # the asymmetric flights matter
    res = sr.simulate(sr.RollModel(1e-7, coulomb=mf), sr.ConstantMoment(f), barrier=sr.Barrier(0.0, e),
                      y0=(0.0, -1.0), t_span=(0.0, 10.0), chatter_height=chatter_height, rtol=1e-12, atol=1e-14)
    assert res.sticks["kind"][0] == "barrier"
    assert res.sticks["start"][0] == pytest.approx(ref, abs=1e-8)


def test_a_closed_form_tail_does_not_carry_the_ship_past_a_turn_of_the_force():
    # constant e, a large threshold: the tail (about 2 e v / ((1 - e)|A|)) would end after the turn at 1 s
    exc = sr.TabulatedExcitation([0.0, 1.0, 1.0 + 1e-9, 5.0], [-2.0, -2.0, 2.0, 2.0])
    res = sr.simulate(sr.RollModel(1e-6), exc, barrier=sr.Barrier(0.0, 0.9), y0=(0.0, -0.2), t_span=(0.0, 3.0),
                      chatter_height=1.0)
    assert len(res.impacts) == 1
    late = res.t > 1.5
    t_dep = res.t[late] - np.sqrt(res.phi[late])
    np.testing.assert_allclose(t_dep, 1.0 + 5e-10, atol=1e-9)


@pytest.mark.parametrize("law, scatter", [(0.98, 0.05), (0.73, 0.1), (0.5, 0.2), (MEASURED_LAW, 0.08)])
def test_random_restitution_has_the_mean_and_scatter_asked_for(law, scatter):
    n = 100_000
    rr = sr.RandomRestitution(law, scatter, seed=7)
    speed = np.full(n, 1.0)
    e = rr.sample(speed)
    mean = float(rr.law(1.0))
    assert np.all((e >= 0) & (e <= 1))
    se_mean = scatter / math.sqrt(n)
    assert abs(e.mean() - mean) < 3 * se_mean
    var = e.var()
    m4 = np.mean((e - e.mean()) ** 4)
    se_var = math.sqrt((m4 - var**2) / n)
    assert abs(var - scatter**2) < 3 * se_var


def test_random_restitution_cannot_scatter_beyond_the_unit_interval():
    # a mean of 0.99 allows a scatter of at most sqrt(0.99 * 0.01) ~ 0.1; asking 0.3 gives sqrt(m(1-m)/2)
    e = sr.RandomRestitution(0.99, 0.3, seed=1).sample(np.ones(50_000))
    assert np.all((e >= 0) & (e <= 1))
    assert abs(e.mean() - 0.99) < 3 * 0.0705 / math.sqrt(50_000)
    assert e.std() == pytest.approx(math.sqrt(0.99 * 0.01 / 2), rel=0.03)


def test_a_start_on_the_barrier_at_rest_is_a_stick_not_an_impact():
    model = sr.RollModel(1.0)
    exc = sr.TabulatedExcitation([0.0, 2.0, 2.0 + 1e-9, 5.0], [-1.0, -1.0, 1.0, 1.0])
    floe = sr.Barrier(-0.1, 0.7)
    res = sr.simulate(model, exc, barrier=floe, y0=(-0.1, 0.0), t_span=(0.0, 4.0))
    assert len(res.impacts) == 0
    assert res.sticks["kind"][0] == "barrier" and res.sticks["start"][0] == 0.0
    # G(-0.1) = -0.1, so the free force -1 + 0.1 presses until the table turns at 2 s
    assert res.sticks["end"][0] == pytest.approx(2.0, abs=1e-8)
    ds = sr.ensemble.run(model, exc, floe, y0=[(-0.1, 0.0)], periods=4, period=1.0, capsize_angle=False)
    assert int(ds.impact_count[0].sum()) == 0
    assert ds.roll_angle[0, 2].item() == -0.1


@njit(cache=False, nogil=True, fastmath={"contract"})  # the flags of the lockstep kernel (kernel._FAST)
def _kernel_acceleration(xi, x, v, s, p, c):
    out = np.empty(x.size)
    for j in range(x.size):
        q = p[QA] if s[j] > 0 else -p[QA]
        m = p[MF] if s[j] > 0 else -p[MF]
        out[j] = kn._accel_lane(xi[j], x[j], v[j], True, c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7], p, p[C1], q,
                                p[B3], m)
    return out


def test_the_kernels_inlined_acceleration_is_the_physics_bit_for_bit():
    model = sr.RollModel.from_capsize_angle(4.2, math.radians(82), zeta=0.14, quadratic_damping=0.05, coulomb=0.84,
                                            cubic_damping=0.01)
    p = pack_system(model, sr.WaveExcitation([sr.WaveComponent(0.16, 4.8)]), None)
    c = np.zeros(8)
    c[:int(p[NPOLY])] = p[int(p[OPOLY]):int(p[OPOLY]) + int(p[NPOLY])]
    rng = np.random.default_rng(3)
    n = 20_000
    t, x, v = rng.uniform(0, 100, n), rng.uniform(-1.4, 1.4, n), rng.uniform(-5, 5, n)
    s = np.where(v >= 0, 1.0, -1.0)
    xi = np.array([excitation(tt, p) for tt in t])
    inline = _kernel_acceleration(xi, x, v, s, p, c)
    physics = np.array([acceleration(t[i], x[i], v[i], s[i], p) for i in range(n)])
    np.testing.assert_array_equal(inline, physics)


@njit(cache=True)
def _scan(p, phi, at_barrier, t, t_end, dt):
    return scan_release(p, phi, at_barrier, t, t_end, dt, 1 << 40)


@pytest.mark.parametrize("at_barrier", [False, True])
def test_the_release_scan_stretched_by_the_force_rate_finds_the_release_of_fixed_sub_steps(at_barrier):
    """A stick under two wave terms: the scan that steps over the time the force needs to reach the band
    (``FRATE``) ends where a scan with every sub-step of 1/128 period ends, in far fewer sub-steps."""
    model = sr.RollModel(1.0, zeta=0.1, coulomb=0.9)
    exc = sr.HarmonicMoment(0.6, 1.3, 0.2) + sr.HarmonicMoment(0.45, 2.9, 1.0)
    p = pack_system(model, exc, sr.Barrier(0.0, 0.5))
    assert p[FRATE] == pytest.approx(0.6 * 1.3 + 0.45 * 2.9)
    fixed = p.copy()
    fixed[FRATE] = np.inf  # no bound: every sub-step is p[STUCKDT]
    for t0 in np.linspace(0.0, 10.0, 23):
        d_ref, t_ref, n_ref = _scan(fixed, 0.0, at_barrier, t0, 60.0, np.inf)
        d, t_rel, n = _scan(p, 0.0, at_barrier, t0, 60.0, np.inf)
        assert d == d_ref != 0.0
        assert t_rel == pytest.approx(t_ref, abs=1e-13)
        assert n <= n_ref
        # the released force is on the leaving side, the force before it inside the band
        assert d * (excitation(t_rel, p) - 0.0) - 0.9 > 0.0
    # a stick that outlasts the scan: the whole span in a handful of sub-steps
    weak = pack_system(model, sr.HarmonicMoment(0.3, 1.3, 0.2), None)
    d, t_stop, n = _scan(weak, 0.0, False, 0.0, 600.0, np.inf)
    d_ref, t_ref, n_ref = _scan(np.where(np.arange(weak.size) == FRATE, np.inf, weak), 0.0, False, 0.0, 600.0, np.inf)
    assert d == d_ref == 0.0 and t_stop == t_ref == 600.0
    assert n_ref > 10_000 and n < n_ref / 20
