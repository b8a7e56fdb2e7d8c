"""Stern et al. (2001) verification and validation, SPEC section 10: hand-computed cases and bad input."""

from __future__ import annotations

import dataclasses
import math

import pytest

from shiproll import ShiprollWarning

from shiproll.verification import (
    SternResult,
    ValidationResult,
    combine,
    stern,
    stern_from_sequence,
    time_step_study,
    validate,
)

# s1 = 1.0 (fine), s2 = 1.01, s3 = 1.05 (coarse), r = 2:
# eps21 = 0.01, eps32 = 0.04, R = 0.25, p = ln(0.04 / 0.01) / ln 2 = 2, delta = 0.01 / (2**2 - 1) = 1 / 300.
S1, S2, S3, RATIO = 1.0, 1.01, 1.05, 2.0
EPS21, EPS32 = S2 - S1, S3 - S2
P = math.log(EPS32 / EPS21) / math.log(RATIO)
DELTA = EPS21 / (RATIO**P - 1.0)


def test_monotonic_by_hand_c_equal_one():
    res = stern(S1, S2, S3, RATIO, theoretical_order=2.0)
    assert isinstance(res, SternResult)
    assert res.kind == "monotonic"
    assert res.eps21 == pytest.approx(0.01) and res.eps32 == pytest.approx(0.04)
    assert res.R == pytest.approx(0.25, rel=1e-12)
    assert res.p == pytest.approx(2.0, rel=1e-12)
    assert res.delta == pytest.approx(1.0 / 300.0, rel=1e-12)
    assert res.C == pytest.approx(1.0, rel=1e-12)
    # |1 - C| = 0 < 0.125: U = (9.6 * 0 + 1.1) |delta|
    assert res.U == pytest.approx(1.1 / 300.0, rel=1e-12)
    assert res.U_percent == pytest.approx(100.0 * 1.1 / 300.0, rel=1e-12)
    assert res.corrected == pytest.approx(1.0 - 1.0 / 300.0, rel=1e-12)


def test_monotonic_without_theoretical_order_gives_c_one():
    with pytest.warns(ShiprollWarning, match="no theoretical order given"):
        res = stern(S1, S2, S3, RATIO)
    assert res.C == pytest.approx(1.0, rel=1e-12)
    assert res.theoretical_order == pytest.approx(res.p)
    assert res.U == pytest.approx(1.1 * DELTA, rel=1e-12)


def test_monotonic_small_correction_branch():
    p_th = 1.9
    C = (RATIO**P - 1.0) / (RATIO**p_th - 1.0)
    assert abs(1.0 - C) < 0.125                      # the first branch of the U formula
    res = stern(S1, S2, S3, RATIO, theoretical_order=p_th)
    assert res.C == pytest.approx(C, rel=1e-12)
    assert res.U == pytest.approx((9.6 * (1.0 - C) ** 2 + 1.1) * abs(DELTA), rel=1e-12)


def test_monotonic_large_correction_branch():
    # p_th = 1: C = (2**2 - 1) / (2**1 - 1) = 3, |1 - C| = 2 >= 0.125: U = (2 * 2 + 1) |delta| = 5 / 300
    res = stern(S1, S2, S3, RATIO, theoretical_order=1.0)
    assert res.C == pytest.approx(3.0, rel=1e-12)
    assert res.U == pytest.approx(5.0 / 300.0, rel=1e-12)


def test_branch_switches_at_one_eighth():
    # C just below and just above 1.125 around p_th with r**p_th - 1 = 3 / 1.125
    p_switch = math.log2(1.0 + 3.0 / 1.125)
    below = stern(S1, S2, S3, RATIO, theoretical_order=p_switch + 1e-6)
    above = stern(S1, S2, S3, RATIO, theoretical_order=p_switch - 1e-6)
    assert abs(1.0 - below.C) < 0.125 <= abs(1.0 - above.C)
    assert below.U == pytest.approx((9.6 * (1.0 - below.C) ** 2 + 1.1) * DELTA, rel=1e-12)
    assert above.U == pytest.approx((2.0 * abs(1.0 - above.C) + 1.0) * DELTA, rel=1e-12)


def test_assumed_order_replaces_observed_order():
    res = stern(S1, S2, S3, RATIO, order=1.0, theoretical_order=2.0)
    assert res.p == pytest.approx(2.0)                # still the observed order
    assert res.delta == pytest.approx(0.01 / (2.0 - 1.0))
    assert res.C == pytest.approx(1.0 / 3.0)
    assert res.U == pytest.approx((2.0 * (2.0 / 3.0) + 1.0) * 0.01)


def test_oscillatory_uses_half_the_band():
    res = stern(1.0, 1.02, 0.99, 2.0)                 # eps21 = 0.02, eps32 = -0.03
    assert res.kind == "oscillatory"
    assert res.R == pytest.approx(0.02 / -0.03)
    assert res.U == pytest.approx((1.02 - 0.99) / 2.0)
    assert res.U_percent == pytest.approx(100.0 * 0.015)
    assert math.isnan(res.p) and math.isnan(res.delta) and math.isnan(res.corrected)
    assert "oscillatory" in res.message


def test_divergent_has_no_uncertainty():
    res = stern(1.0, 1.05, 1.06, 2.0)                 # R = 0.05 / 0.01 = 5
    assert res.kind == "divergent"
    assert res.R == pytest.approx(5.0)
    assert math.isnan(res.U) and math.isnan(res.U_percent)
    assert "no uncertainty can be given" in res.message


def test_coarse_pair_equal_is_divergent():
    res = stern(1.0, 1.1, 1.1, 2.0)
    assert res.kind == "divergent" and math.isinf(res.R)


def test_exactly_converged():
    res = stern(0.5, 0.5, 0.5, 2.0)
    assert res.kind == "converged"
    assert res.U == 0.0 and res.delta == 0.0 and res.corrected == 0.5
    res = stern(0.5, 0.5, 0.6, 2.0)
    assert res.kind == "converged" and res.R == 0.0 and res.U == 0.0


def test_table_row_and_str():
    res = stern(S1, S2, S3, RATIO, theoretical_order=2.0)
    assert res.row() == (res.s1, res.s2, res.s3, res.R, res.p, res.delta, res.U, res.U_percent)
    header, row = res.table().splitlines()
    assert header.split() == ["S1", "S2", "S3", "R", "p", "delta", "U", "U", "%"]
    assert [float(v) for v in row.split()] == pytest.approx(list(res.row()), rel=1e-3)
    assert len(res.table(header=False).splitlines()) == 1
    assert res.message in str(res)
    with pytest.raises(dataclasses.FrozenInstanceError):
        res.U = 0.0


def test_sequence_uses_finest_three():
    with pytest.warns(ShiprollWarning, match="no theoretical order given"):
        assert stern_from_sequence([S1, S2, S3], RATIO).U == pytest.approx(1.1 * DELTA)
    with pytest.warns(ShiprollWarning, match="no theoretical order given"):
        assert stern_from_sequence((S1, S2, S3, 9.0), RATIO).s3 == S3


def test_time_step_study_calls_dt_dt_r_dt_r2():
    calls = []

    def run(dt):
        calls.append(dt)
        return 0.3 + 2.0 * dt**2                      # exact 0.3, second order

    res = time_step_study(run, dt=0.01, ratio=2.0, theoretical_order=2)
    assert calls == pytest.approx([0.01, 0.02, 0.04])
    assert res.kind == "monotonic"
    assert res.p == pytest.approx(2.0, rel=1e-9)
    assert res.corrected == pytest.approx(0.3, rel=1e-9)
    assert res.U == pytest.approx(1.1 * 2.0 * 0.01**2, rel=1e-6)


def test_combine_adds_in_quadrature():
    assert combine(0.003, 0.004) == pytest.approx(0.005)
    assert combine(0.001, 0.002, 0.002) == pytest.approx(0.003)
    with pytest.warns(ShiprollWarning, match="no theoretical order given"):
        assert combine(stern(S1, S2, S3, RATIO), 0.0) == pytest.approx(1.1 * DELTA)
    assert math.isnan(combine(0.001, stern(1.0, 1.05, 1.06, 2.0)))


def test_validate_by_hand():
    res = validate(data=0.30, simulation=0.29, u_data=0.01, u_sn=0.005)
    assert isinstance(res, ValidationResult)
    assert res.E == pytest.approx(0.01)
    assert res.E_percent == pytest.approx(100.0 * 0.01 / 0.30)
    assert res.U_V == pytest.approx(math.sqrt(0.01**2 + 0.005**2))
    assert res.validated and res.message.startswith("validated")
    res = validate(data=0.30, simulation=0.25, u_data=0.01, u_sn=0.005)
    assert not res.validated and res.message.startswith("not validated")


def test_validate_with_unknown_numerical_uncertainty():
    res = validate(1.0, 1.0, 0.01, float("nan"))
    assert not res.validated and math.isnan(res.U_V)
    assert "cannot be judged" in res.message


@pytest.mark.parametrize("ratio", [1.0, 0.5, 0.0, -2.0])
def test_bad_ratio(ratio):
    with pytest.raises(ValueError, match=r"ratio must be greater than 1, got .*; pass the refinement ratio"):
        stern(S1, S2, S3, ratio)


def test_bad_input_messages():
    with pytest.raises(ValueError, match=r"needs three solutions \(fine, medium, coarse\), got 2"):
        stern_from_sequence([1.0, 1.01], 2.0)
    with pytest.raises(ValueError, match=r"s2 must be finite, got nan"):
        stern(1.0, float("nan"), 1.05, 2.0)
    with pytest.raises(ValueError, match=r"s3 must be finite, got inf"):
        stern(1.0, 1.01, math.inf, 2.0)
    with pytest.raises(ValueError, match=r"theoretical_order must be positive"):
        stern(S1, S2, S3, 2.0, theoretical_order=0.0)
    with pytest.raises(ValueError, match=r"run\(0\.02\) returned nan; run must return a finite number"):
        time_step_study(lambda dt: 1.0 if dt < 0.015 else float("nan"), dt=0.01)
    with pytest.raises(TypeError, match=r"run must be a callable"):
        time_step_study(3.0, dt=0.01)
    with pytest.raises(ValueError, match=r"dt must be positive"):
        time_step_study(lambda dt: 1.0, dt=0.0)
    with pytest.raises(ValueError, match=r"combine needs at least one uncertainty"):
        combine()
    with pytest.raises(ValueError, match=r"uncertainty 1 must be finite and >= 0, got -0.1"):
        combine(0.1, -0.1)


def test_without_theoretical_order_warns_and_says_c_is_assumed():
    with pytest.warns(UserWarning, match=r"no theoretical order given, so C = 1 .* pass theoretical_order="):
        res = stern(S1, S2, S3, RATIO)
    assert "C = 1 because no theoretical order was given" in res.message
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        given = stern(S1, S2, S3, RATIO, theoretical_order=2.0)
    assert "no theoretical order" not in given.message


def test_oscillatory_divergence_gets_no_uncertainty():
    res = stern(1.0, 1.05, 1.01, 2.0)  # eps21 = 0.05, eps32 = -0.04: R = -1.25, the oscillation grows
    assert res.R == pytest.approx(-1.25)
    assert res.kind == "divergent" and math.isnan(res.U) and math.isnan(res.U_percent)
    assert "oscillatory divergence" in res.message and "no uncertainty can be given" in res.message
    assert stern(1.0, 1.02, 0.99, 2.0).kind == "oscillatory"  # -1 < R < 0 still converges


def test_cli_verify_takes_negative_solutions_and_a_negative_t_end_is_one_sentence(tmp_path):
    from pathlib import Path

    from typer.testing import CliRunner

    from shiproll.cli import app

    import shiproll as sr

    runner = CliRunner()
    result = runner.invoke(app, ["verify", "-0.5", "-0.51", "-0.55", "--ratio", "2"])
    assert result.exit_code == 0, result.output
    assert "monotonic" in result.output and "No such option" not in result.output
    assert "(--order-th)" in result.output.replace("\n", " ")
    tank = Path(sr.__file__).parent / "examples" / "tank_no_barrier.toml"
    result = runner.invoke(app, ["simulate", str(tank), "--t-end", "-5", "-o", str(tmp_path / "o")])
    assert result.exit_code == 2
    assert "--t-end -5 s must be later than the start of the run" in result.output
    assert "np.float64" not in result.output and "Traceback" not in result.output
