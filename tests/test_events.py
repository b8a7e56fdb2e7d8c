"""Event location: barrier crossings on the dense output, shallow (grazing) crossings, t_eval semantics."""

import math

import numpy as np
import pytest

import shiproll as sr


def test_impact_time_error_below_1e_10_s():
    # phi = sin(t) until it reaches -0.5 at t = 7 pi / 6
    model = sr.RollModel(1.0)
    res = sr.simulate(model, barrier=sr.Barrier(-0.5, 0.9), y0=(0.0, 1.0), t_span=(0, 4.0), rtol=1e-11, atol=1e-13)
    assert abs(res.impacts["time"][0] - 7 * math.pi / 6) < 1e-10
    assert res.impacts["velocity_before"][0] == pytest.approx(math.cos(7 * math.pi / 6), abs=1e-10)
    assert res.impacts["angle"][0] == -0.5
    # after the impact the flight starts at v+ = -e v-
    assert res.impacts["velocity_after"][0] == pytest.approx(-0.9 * math.cos(7 * math.pi / 6), abs=1e-10)


@pytest.mark.parametrize("rtol, delta", [(1e-6, 1e-4), (1e-8, 1e-5), (1e-11, 1e-8)])
def test_shallow_grazing_crossings_are_not_missed(rtol, delta):
    """A free oscillation of amplitude A that would pass the barrier by only A*delta.

    The would-be penetration lasts 2 sqrt(2 delta)/omega, a fraction of one step; the penetration
    depth is still well above the integration error, so the impact is real and must be found.
    """
    A = 0.3
    model = sr.RollModel(1.0)
    phib = -A * (1 - delta)
    res = sr.simulate(model, barrier=sr.Barrier(phib, 1.0), y0=(A, 0.0), t_span=(0, 4.0), rtol=rtol, atol=rtol * 1e-2)
    assert len(res.impacts) == 1
    steps = np.diff(res.t[res.t < 3.0])
    assert 2 * math.sqrt(2 * delta) < 0.5 * np.median(steps)
    # velocity jump grows like the square root of the would-be penetration
    v = -res.impacts["velocity_before"][0]
    assert v == pytest.approx(A * math.sqrt(1 - (1 - delta) ** 2), rel=0.05)
    t_hit = math.pi - math.acos(1 - delta)
    assert res.impacts["time"][0] == pytest.approx(t_hit, abs=0.05 * math.sqrt(2 * delta))


def test_t_eval_none_gives_steps_and_events_with_both_sides_of_an_impact():
    model = sr.RollModel(1.0)
    res = sr.simulate(model, barrier=sr.Barrier(-0.5, 0.5), y0=(0.0, 1.0), t_span=(0, 6.0))
    ti = res.impacts["time"][0]
    at = np.flatnonzero(res.t == ti)
    assert len(at) >= 2
    assert res.dphi[at].min() == pytest.approx(res.impacts["velocity_before"][0])
    assert res.dphi[at].max() == pytest.approx(res.impacts["velocity_after"][0])
    assert res.t[0] == 0 and res.t[-1] == 6.0 and np.all(np.diff(res.t) >= 0)


def test_t_eval_points_are_honoured_and_stop_at_capsize():
    model = sr.RollModel.from_capsize_angle(1.0, 1.0)
    t = np.linspace(0, 50, 501)
    res = sr.simulate(model, sr.ConstantMoment(0.8), y0=(0, 0), t_span=(0, 50), t_eval=t)
    assert res.capsized
    np.testing.assert_array_equal(res.t, t[t <= res.capsize_time])
