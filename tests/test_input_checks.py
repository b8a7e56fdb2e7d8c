"""Inputs that once gave results instead of errors, or raw tracebacks: each is one sentence now."""

import math

import numpy as np
import pytest

import shiproll as sr
from shiproll import basins

M = sr.RollModel.from_capsize_angle(1.0, 1.2, zeta=0.1)
H = sr.HarmonicMoment(0.05, 0.9)
SIM = dict(y0=(0.1, 0.0), t_span=(0.0, 5.0))
GRID = dict(phi=(-1.0, 1.0, 4), dphi=(-1.0, 1.0, 4), periods=2)
T = np.arange(0.0, 20.0, 0.02)
DECAY = sr.simulate(sr.RollModel(2.0, zeta=0.03), y0=(0.2, 0.0), t_span=(0.0, 20.0), t_eval=T).phi

CASES = [
    # numerics that used to return status 0 with a wrong answer
    (lambda: sr.simulate(M, H, **SIM, rtol=1e3), ValueError, r"rtol=1000 is too loose to give a solution \(at most 0.1\)"),
    (lambda: sr.simulate(M, H, **SIM, atol=1e300), ValueError, r"atol=1e\+300 is too loose"),
    (lambda: sr.simulate(M, sr.HarmonicMoment(0.05, 2.0), **SIM, fixed_step=5.0), ValueError,
     r"fixed_step=5 s is longer than the forcing period \(3.142 s\)"),
    (lambda: sr.simulate(sr.RollModel(10.0), H, **SIM, fixed_step=1.0), ValueError,
     r"longer than the natural period \(0.6283 s\)"),
    (lambda: basins.compute(M, H, **GRID, rtol=-1), ValueError, r"rtol=-1.0 must be positive"),
    (lambda: basins.compute(M, H, **GRID, rtol=math.nan), ValueError, "rtol must be finite, got nan"),
    (lambda: basins.compute(M, H, **GRID, lyapunov_periods=0), ValueError, "lyapunov_periods=0 must be at least 1"),
    (lambda: basins.compute(M, H, **GRID, lyapunov_periods=-5), ValueError, "lyapunov_periods=-5 must be at least 1"),
    (lambda: basins.compute(M, H, **GRID, phase=1e300), ValueError, r"phase=1e\+300 rad is so large that the start time phase/omega loses its precision"),
    (lambda: basins.compute(M, H, **GRID, early_termination="no"), TypeError,
     "early_termination must be True or False, got 'no'"),
    (lambda: basins.compute(M, sr.HarmonicMoment(0.05, 4.8) + sr.HarmonicMoment(0.05, 4.8 * math.sqrt(2)), **GRID),
     ValueError, r"frequencies \(4.8, 6.78823 rad/s\) have no common period .*use commensurate frequencies"),
    (lambda: basins.compute(M, sr.HarmonicMoment(0.1, 1e-6), **GRID), ValueError,
     r"one forcing period \(6.283e\+06 s\) spans 1000000 periods of the fastest motion .*1.28e\+08 RK4 steps"),
    (lambda: sr.ensemble.run(M, sr.HarmonicMoment(0.1, 1e-6), y0=(0.1, 0.0), periods=2), ValueError,
     "would take 1.28e.08 RK4 steps"),
    (lambda: basins.compute(M, H, phi=(-1, 1, 2000), dphi=(-1, 1, 2000), periods=100_000), ValueError,
     r"a 2000x2000 basin map of 100000 periods .* needs about .* integration steps, more than the budget .*max_work="),
    (lambda: basins.compute(M, H, **GRID, seeds=0), ValueError, "seeds=0 must be at least 1"),
    (lambda: basins.compute(M, H, **GRID, lyapunov_periods=10**10), ValueError, "more than the budget"),
    (lambda: sr.ensemble.run(M, H, y0=(0.1, 0.0), periods=3, rtol=-1, method="adaptive"), ValueError,
     "rtol=-1.0 must be positive"),
    (lambda: sr.ensemble.run(M, H, y0=(0.1, 0.0), periods=3, rtol=math.nan), ValueError, "rtol must be finite"),
    (lambda: sr.ensemble.run(M, H, y0=(0.1, 0.0), periods=2.5), ValueError, "periods must be a whole number, got 2.5"),
    (lambda: sr.identify.roll_decay(T, DECAY, rtol=-1), ValueError, r"rtol=-1.0 must be positive"),
    (lambda: sr.resonance.herm_sweep(M, [0.9, 1.0], 0.01, y0=(0.0, 0.0, 0.0)), ValueError,
     r"y0 must be two numbers \(roll angle \[rad\], roll velocity \[rad/s\]\), got \(0.0, 0.0, 0.0\)"),
    (lambda: sr.resonance.herm_sweep(M, [0.9, 1.0], 0.01, y0=(0.0,)), ValueError, r"y0 must be two numbers .*got \(0.0,\)"),
    # raw tracebacks before
    (lambda: basins.compute(M, H, **{**GRID, "periods": math.nan}), ValueError, "periods must be a whole number, got nan"),
    (lambda: basins.compute(M, H, **{**GRID, "periods": "ten"}), TypeError, "periods must be a whole number, got 'ten'"),
    (lambda: basins.compute(M, H, **GRID, seeds=math.nan), ValueError, "seeds must be a whole number"),
    (lambda: basins.compute(M, H, **GRID, steps_per_period="x"), TypeError, "steps_per_period must be a whole number"),
    (lambda: basins.compute(M, H, phi=(-1, 1, math.nan), dphi=(-1, 1, 4), periods=2), ValueError,
     r"phi\[2\] \(the number of points\) must be a whole number, got nan"),
    (lambda: basins.compute(M, H, **GRID, tile=math.nan), ValueError, "tile must be a positive cell count"),
    (lambda: basins.compute(M, H, **GRID, tile="big"), TypeError, "tile must be a positive cell count"),
    (lambda: sr.simulate(M, H, **SIM, max_steps=math.nan), ValueError, "max_steps must be a whole number, got nan"),
    (lambda: sr.simulate(M, H, **SIM, max_steps=1e20), ValueError, r"max_steps=1e\+20 is beyond 1e\+12"),
    (lambda: sr.simulate(M, H, **SIM, max_step="long"), TypeError, "max_step must be a number of seconds"),
    (lambda: sr.simulate(M, H, **SIM, capsize_angle=(-1.0,)), ValueError, r"capsize_angle must be two numbers"),
    (lambda: sr.simulate(M, H, y0=(0.0, 1e150), t_span=(0, 1)), ValueError,
     r"initial roll velocity 1e\+150 rad/s is beyond 1e\+30 rad/s"),
    (lambda: sr.RollModel(1e76), ValueError, r"omega_n=1e\+76 rad/s is beyond 1e\+30"),
    (lambda: sr.RollModel(1e300), ValueError, r"omega_n=1e\+300 rad/s is beyond"),
    (lambda: sr.RollModel.from_capsize_angle(1e300, 1.0), ValueError, r"omega_n=1e\+300 rad/s is beyond"),
    (lambda: sr.RollModel.from_capsize_angle(1.0, 1e-300), ValueError, "too small to be an angle of vanishing stability"),
    (lambda: sr.WaveExcitation(sr.WaveComponent(0.1, 4.8)), TypeError, r"got a single one; wrap it in a list"),
    (lambda: basins.compute(M, H, **GRID, scheduler=3), TypeError, "scheduler must be a dask scheduler address"),
    (lambda: basins.compute(M, H, **GRID, callback=5), TypeError, "callback must be a function"),
    (lambda: sr.identify.roll_decay(T, DECAY, max_nfev=0), ValueError, "max_nfev=0 must be at least 1"),
    (lambda: sr.io.read_record(None), TypeError, r"path must be a file name \(str or pathlib.Path\), got NoneType"),
    (lambda: sr.tank.sloshing_frequency(10.0, 1.0, mode=None), ValueError, "mode must be a whole number >= 1, got None"),
]


@pytest.mark.parametrize("call, error, match", CASES, ids=[f"case{i}" for i in range(len(CASES))])
def test_bad_input_is_one_sentence(call, error, match):
    with pytest.raises(error, match=match) as info:
        call()
    assert "\n" not in str(info.value)


def test_the_budget_can_be_raised_when_the_work_is_meant():
    ds = basins.compute(M, H, **GRID, max_work=1e9)
    assert ds.label.shape == (4, 4)
    with pytest.raises(ValueError, match="more than the budget of 1e.03"):
        basins.compute(M, H, **GRID, max_work=1e3)


def test_tolerances_too_small_to_scale_an_error_and_text_capsize_angles_are_one_sentence():
    """Found by the fuzz: atol=1e-300 ended in a ZeroDivisionError inside the compiled engine, and a text
    capsize_angle in math.isinf's TypeError."""
    import shiproll as sr

    model = sr.RollModel.from_capsize_angle(1.0, 1.2, zeta=0.1)
    with pytest.raises(ValueError, match=r"atol=1e-300 is too small to scale a step's error \(at least 1e-100\)"):
        sr.simulate(model, y0=(0.0, 1.0), t_span=(0.0, 1.0), atol=1e-300)
    with pytest.raises(ValueError, match=r"rtol=0.0 must be positive; typical values are 1e-8 to 1e-6"):
        sr.simulate(model, y0=(0.0, 1.0), t_span=(0.0, 1.0), rtol=0.0)
    with pytest.raises(TypeError, match="capsize_angle must be an angle in rad, a .port, starboard. pair, None or False, got str"):
        sr.simulate(model, y0=(0.0, 1.0), t_span=(0.0, 1.0), capsize_angle="x")


# ------------------------------------------------------------------ Python checks what the command line checks
def test_python_refuses_what_the_command_line_refuses(tmp_path):
    import math

    import numpy as np

    import shiproll as sr
    from shiproll.hull import Hull
    from shiproll.hull.damping import ikeda
    from shiproll.resonance import herm_sweep

    box = Hull.box(20.0, 4.0, 3.0, draught=1.5, n=(8, 4, 3))
    with pytest.raises(ValueError, match="kg must be positive, got -18.6"):
        ikeda(box, 1.0, [0.1], kg=-18.6)
    with pytest.warns(sr.ShiprollWarning, match="wave phase=60.0 rad looks like degrees"):
        sr.WaveComponent(0.1, 1.0, 60.0)
    with pytest.raises(ValueError, match="alpha0=-1e\\+300 is no effective wave-slope coefficient"):
        sr.WaveExcitation([sr.WaveComponent(0.1, 1.0)], alpha0=-1e300)
    with pytest.raises(TypeError, match="store must be the path of a Zarr store .* got int: 3"):
        sr.basins.compute(sr.RollModel(1.0, zeta=0.1), sr.HarmonicMoment(0.1, 1.0), phi=(-1, 1, 4), dphi=(-1, 1, 4),
                          periods=2, store=3)
    for bad in (float("nan"), -1.0, 1.5):
        with pytest.raises(ValueError, match="hysteresis_rtol must be a fraction between 0 and 1"):
            herm_sweep(sr.RollModel(1.0, zeta=0.1), [0.9, 1.0], 0.01, hysteresis_rtol=bad)
    csv = tmp_path / "r.csv"
    t = np.arange(0.0, 10.0, 0.01)
    csv.write_text("time,roll\n" + "\n".join(f"{a},{0.1 * math.sin(a)}" for a in t))
    with pytest.raises(ValueError, match="resample=1e\\+09 s leaves fewer than 3 samples of the 9.99 s record"):
        sr.io.read_record(csv, resample=1e9)
    with pytest.raises(ValueError, match="sampling_rtol must be a positive fraction of the median interval, got nan"):
        sr.io.read_record(csv, sampling_rtol=float("nan"))
