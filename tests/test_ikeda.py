"""Ikeda's roll damping components, each against an independent hand computation (sr.hull.ikeda)."""

from __future__ import annotations

import math
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.optimize import minimize_scalar

from shiproll.hull.damping import (CYLINDER_FIT, BilgeKeels, Sections, cylinder_table, eddy_coefficient,
                                 fit_cylinder_variant, ikeda, ikeda_simplified, lewis_coefficients, read_sections,
                                 split_damping)
from shiproll.hull.damping.bilge_keel import pressure_integrals, section_normal_force
from shiproll.hull.damping.cylinders import read_cylinders, table_summary
from shiproll.hull.damping.eddy import lewis_flow_speed
from shiproll.hull.damping.friction import friction_coefficient, section_girth
from shiproll.hull.damping.wave import wave_speed_factor

DATA = Path(__file__).parent / "data"
CYL = DATA / "ikeda-1978-cylinders" / "ikeda_sections.csv"


def box(n=21, length=10.0, beam=2.0, draught=0.8, sigma=0.98):
    return Sections(x=np.linspace(0, length, n), beam=np.full(n, beam), draught=np.full(n, draught),
                    area=np.full(n, sigma * beam * draught), length=length)


def cycle_energy(moment, omega, phi_a):
    """Energy dissipated in one cycle of phi = phi_a sin(omega t) by a moment M(phi')."""
    return quad(lambda t: moment(phi_a * omega * math.cos(omega * t)) * phi_a * omega * math.cos(omega * t),
                0.0, 2 * math.pi / omega, limit=200)[0]


@pytest.mark.parametrize("h0,sigma", [(1.0, math.pi / 4), (1.25, 1.0), (0.6, 0.7), (1.5, 0.9), (0.9, 0.55)])
def test_lewis_form_has_the_beam_draught_and_area_it_was_fitted_to(h0, sigma):
    a1, a3 = lewis_coefficients(h0, sigma)
    d = 1.0
    m = d / (1 - a1 + a3)
    zeta = np.exp(1j * np.linspace(-math.pi / 2, math.pi / 2, 20001))  # mapped half-circle, independently
    z = m * (zeta + a1 / zeta + a3 / zeta ** 3)  # x = beam direction, y = depth (negative down) after rotation
    y, depth = z.real, z.imag
    area = abs(np.trapezoid(depth, y))
    assert y[10000] == pytest.approx(h0 * d, rel=1e-9)  # theta = 0: the waterline
    assert depth[-1] == pytest.approx(d, rel=1e-9)  # theta = pi/2: the keel
    assert area / (2 * h0 * d * d) == pytest.approx(sigma, rel=1e-5)


def eddy_by_hand(beam, d, sigma, r_b, og):
    """Ikeda's C_R written a second way: complex Lewis mapping, r_max by a scalar optimiser, H from |dz/dzeta|."""
    ogd = og / d
    h0 = beam / (2 * d)
    h0p, sp = h0 / (1 - ogd), (sigma - ogd) / (1 - ogd)
    c1 = (3 + 4 * sp / math.pi) + (1 - 4 * sp / math.pi) * ((h0p - 1) / (h0p + 1)) ** 2
    a3 = (-c1 + 3 + math.sqrt(9 - 2 * c1)) / c1
    a1 = (1 + a3) * (h0p - 1) / (h0p + 1)
    m = (beam / 2) / (1 + a1 + a3)

    def zmap(theta):  # theta from the waterline (beam axis): zeta = exp(i theta)
        zeta = np.exp(1j * theta)
        return m * (zeta + a1 / zeta + a3 / zeta ** 3)

    res = minimize_scalar(lambda th: -abs(zmap(th)), bounds=(0, math.pi / 2), method="bounded",
                          options={"xatol": 1e-12})
    cands = [0.0, math.pi / 2, res.x]
    theta = max(cands, key=lambda th: abs(zmap(th)))
    r_max = abs(zmap(theta))
    psi = math.pi / 2 - theta  # Ikeda's angle from the keel
    dz = m * (1 - a1 / np.exp(2j * theta) - 3 * a3 / np.exp(4j * theta))
    h = (abs(dz) / m) ** 2
    a = (-2 * a3 * math.cos(5 * psi) + a1 * (1 - a3) * math.cos(3 * psi)
         + ((6 - 3 * a1) * a3 ** 2 + (a1 ** 2 - 3 * a1) * a3 + a1 ** 2) * math.cos(psi))
    b = (-2 * a3 * math.sin(5 * psi) + a1 * (1 - a3) * math.sin(3 * psi)
         + ((6 + 3 * a1) * a3 ** 2 + (3 * a1 + a1 ** 2) * a3 + a1 ** 2) * math.sin(psi))
    f1 = 0.5 * (1 + math.tanh(20 * (sigma - 0.7)))
    f2 = 0.5 * (1 - math.cos(math.pi * sigma)) - 1.5 * (1 - math.exp(-5 * (1 - sigma))) * math.sin(math.pi * sigma) ** 2
    f3 = 1 + 4 * math.exp(-1.65e5 * (1 - sigma) ** 2)
    gamma = math.sqrt(math.pi) * f3 * (r_max + 2 * m / h * math.hypot(a, b)) / (2 * d * (1 - ogd) * math.sqrt(h0p * sp))
    c_p = 0.5 * (0.87 * math.exp(-gamma) - 4 * math.exp(-0.187 * gamma) + 3)
    return (r_max / d) ** 2 * ((1 - f1 * r_b / d) * (1 - ogd - f1 * r_b / d) + f2 * (h0 - f1 * r_b / d) ** 2) * c_p


@pytest.mark.parametrize("case", [(0.28, 0.112, 1.0, 0.0, 0.0), (0.28, 0.112, 0.997, 0.01, 0.0),
                                  (58.0, 20.8, 0.998, 2.4, 2.2), (0.193, 0.125, 0.541, 0.0965, 0.0),
                                  (16.0, 6.0, 0.97, 1.2, -3.0)])
def test_eddy_coefficient_against_a_second_derivation(case):
    assert float(eddy_coefficient(*case)[0]) == pytest.approx(eddy_by_hand(*case), rel=1e-6)


@pytest.mark.parametrize("h0,sigma", [(1.5591, 0.99771), (1.25, 1.0), (1.394, 0.9), (0.8, 0.6), (1.0, 0.7)])
def test_relative_flow_term_is_the_potential_flow_around_the_rotating_lewis_form(h0, sigma):
    # Independent of Ikeda's A, B, H: the exterior potential of a Lewis form M (zeta + a1/zeta + a3/zeta^3)
    # rotating at unit rate about its mapping origin is W = i M^2 (a1 (1 + a3) / zeta^2 + a3 / zeta^4); check
    # that its stream function meets the rigid-rotation condition Im W = |z|^2 / 2 + const on the contour, then
    # that the flow speed |dW/dz| there is the term (2 M / H) sqrt(A^2 + B^2) of Ikeda's gamma. The first case is
    # the KVLCC2 midship below G (H0' and sigma' for OG/d = 0.106).
    a1, a3 = lewis_coefficients(h0, sigma)
    m = 0.7
    psi = np.linspace(0.0, math.pi / 2, 201)
    zeta = np.exp(1j * (math.pi / 2 - psi))  # psi from the keel, theta = pi/2 - psi from the waterline
    z = m * (zeta + a1 / zeta + a3 / zeta ** 3)
    w = 1j * m ** 2 * (a1 * (1 + a3) / zeta ** 2 + a3 / zeta ** 4)
    bc = w.imag - 0.5 * np.abs(z) ** 2
    assert np.ptp(bc) < 1e-12
    speed = np.abs(1j * m ** 2 * (-2 * a1 * (1 + a3) / zeta ** 3 - 4 * a3 / zeta ** 5)
                   / (m * (1 - a1 / zeta ** 2 - 3 * a3 / zeta ** 4)))
    assert lewis_flow_speed(a1, a3, m, psi) == pytest.approx(speed, rel=1e-10, abs=1e-13)


def test_a_section_with_no_area_below_the_roll_axis_has_no_eddy_damping_not_nan():
    # sigma' = (sigma - OG/d) / (1 - OG/d) is the area coefficient of the part below G when the section is wall
    # sided above G; a shallow V section with its keel just below G (sigma 0.5, OG/d 0.8) has none by that count:
    # Ikeda's construction does not apply, as for a keel above G, and the section adds nothing (it gave NaN,
    # which made the eddy and total damping of the whole hull NaN)
    c_r = eddy_coefficient([0.2, 0.2, 0.2], [0.1, 0.1, 0.1], [0.5, 0.95, 0.5], [0.05, 0.02, 0.05], [0.08, 0.08, 0.02])
    assert c_r[0] == 0.0
    assert np.isfinite(c_r).all() and c_r[1] > 0 and c_r[2] != 0
    n = 11
    hull = Sections(x=np.linspace(0, 10, n), beam=np.r_[0.5, np.full(n - 1, 2.0)],
                    draught=np.r_[0.25, np.full(n - 1, 0.8)], area=np.r_[0.5 * 0.5 * 0.25, np.full(n - 1, 1.5)],
                    length=10.0)
    ds = ikeda(hull, 3.0, 0.1, kg=0.6, wave_damping=0.0)  # OG 0.2 m: station 0 has OG/d 0.8, sigma 0.5
    assert np.isfinite(ds.eddy.values).all() and np.isfinite(ds.total.values).all()


def test_eddy_formula_reproduces_the_c_r_of_the_sharp_cylinders():
    # the digitisers' C_r of cylinders A, B, C (from the measured B_E0) within 8 %: same definition of C_R
    rows = cylinder_table(CYL)
    for r in rows[:6]:
        assert abs(r["error"]) < 0.08


def test_eddy_damping_is_the_equivalent_of_the_quadratic_moment():
    # M = 0.5 rho d^4 C_R L phi'|phi'| dissipates per cycle what B_E = (4/3pi) rho d^4 omega phi_a C_R L does
    s = box()
    omega, phi_a, rho = 3.0, 0.15, 1000.0
    ds = ikeda(s, omega, phi_a, kg=0.8, rho=rho, wave_damping=0.0)
    c_r = float(eddy_coefficient(2.0, 0.8, 0.98, float(np.sqrt(2 * 0.8 * 0.02 / (2 * (1 - math.pi / 4)))), 0.0)[0])
    moment = lambda v: 0.5 * rho * 0.8 ** 4 * c_r * 10.0 * v * abs(v)  # noqa: E731
    energy = cycle_energy(moment, omega, phi_a)
    assert float(ds.eddy[0]) == pytest.approx(energy / (math.pi * omega * phi_a ** 2), rel=1e-6)


def test_eddy_falls_at_forward_speed_as_ikeda_himeno_tanaka():
    s = box()
    omega, speed = 3.0, 1.5
    b0 = float(ikeda(s, omega, 0.1, kg=0.8, wave_damping=0.0).eddy[0])
    b = float(ikeda(s, omega, 0.1, kg=0.8, speed=speed, wave_damping=0.0).eddy[0])
    k = 0.04 * omega * 10.0 / speed
    assert b / b0 == pytest.approx(k * k / (1 + k * k), rel=1e-12)


def test_friction_against_kato_moment_integrated_over_a_cycle():
    s = box()
    omega, phi_a, rho, nu = 3.0, 0.1, 1000.0, 1.0e-6
    ds = ikeda(s, omega, phi_a, kg=0.8, rho=rho, nu=nu, wave_damping=0.0)
    s_f = float(np.trapezoid(section_girth(s), s.x))
    c_b = 0.98
    r_f = ((0.887 + 0.145 * c_b) * s_f / 10.0 - 0.0) / math.pi
    c_f = float(friction_coefficient(r_f, phi_a, omega, nu))
    energy = cycle_energy(lambda v: 0.5 * rho * c_f * s_f * r_f ** 3 * v * abs(v), omega, phi_a)
    assert float(ds.friction[0]) == pytest.approx(energy / (math.pi * omega * phi_a ** 2), rel=1e-6)
    fast = ikeda(s, omega, phi_a, kg=0.8, rho=rho, nu=nu, speed=1.0, wave_damping=0.0)
    assert float(fast.friction[0]) / float(ds.friction[0]) == pytest.approx(1 + 4.1 * 1.0 / (omega * 10.0))


def test_rounded_rectangle_contour_has_the_girth_and_area_of_its_section():
    from shiproll.hull.damping.sections import section_contour

    b, d, r = 58.0, 20.8, 2.4
    area = b * d - 2 * r * r * (1 - math.pi / 4)
    x, z = section_contour(b, d, area, r, n=400)
    girth = np.sum(np.hypot(np.diff(x), np.diff(z)))
    assert girth == pytest.approx(b + 2 * d - 4 * r + math.pi * r, rel=1e-5)
    assert abs(np.trapezoid(z, x)) == pytest.approx(area, rel=1e-5)


def test_girth_of_a_half_circle_and_the_lever_arm_trend():
    r = 0.7
    circle = Sections(x=[0, 1], beam=[2 * r] * 2, draught=[r] * 2, area=[math.pi * r * r / 2] * 2)
    assert section_girth(circle) == pytest.approx(math.pi * r, rel=1e-5)
    s = box()
    high = float(ikeda(s, 3.0, 0.1, kg=1.2, wave_damping=0.0).friction[0])
    low = float(ikeda(s, 3.0, 0.1, kg=0.4, wave_damping=0.0).friction[0])
    assert low < high  # lowering G shortens the lever arm of the wetted surface


def test_lift_with_og_measured_upward_as_in_the_paper():
    s = box(sigma=0.98)
    rho, speed, kg = 1025.0, 2.0, 1.1
    og_up = kg - 0.8  # G above the waterline, the paper's sign
    d, length, b = 0.8, 10.0, 2.0
    k_n = 2 * math.pi * d / length + 0.3 * (4.1 * b / length - 0.045)  # C_M 0.98 -> kappa 0.3
    l_o, l_r = 0.3 * d, 0.5 * d
    by_hand = rho / 2 * length * d * speed * k_n * l_o * l_r * (1 + 1.4 * og_up / l_r + 0.7 * og_up ** 2 / (l_o * l_r))
    ds = ikeda(s, 3.0, [0.05, 0.1], kg=kg, speed=speed, rho=rho, wave_damping=0.0)
    assert ds.lift.values == pytest.approx([by_hand, by_hand], rel=1e-12)
    assert float(ikeda(s, 3.0, 0.1, kg=kg, wave_damping=0.0).lift[0]) == 0.0
    lower = float(ikeda(s, 3.0, 0.1, kg=0.5, speed=speed, rho=rho, wave_damping=0.0).lift[0])
    assert lower < by_hand


def test_wave_speed_correction_limits_and_pass_through():
    omega, d = 2.0, 0.3
    zeta_d = omega ** 2 * d / 9.81
    a2 = 0.5 + math.exp(-2 * zeta_d) / zeta_d
    assert wave_speed_factor(omega, 1e-6, d) == pytest.approx(1.0, abs=1e-3)  # tanh(-6), exp(-9.4) residue
    assert wave_speed_factor(omega, 20.0, d) == pytest.approx(a2, rel=1e-6)
    s = box()
    ds = ikeda(s, omega, 0.1, kg=0.8, wave_damping=12.5)
    assert float(ds.wave[0]) == 12.5 and "BEM" in ds.attrs["wave_source"]
    fast = ikeda(s, omega, 0.1, kg=0.8, wave_damping=12.5, speed=0.5)
    assert float(fast.wave[0]) == pytest.approx(12.5 * wave_speed_factor(omega, 0.5, 0.8))


def test_wave_without_bem_says_what_it_used():
    with pytest.warns(UserWarning, match="outside the published range"):
        ds = ikeda(box(), 3.0, 0.1, kg=0.8, wave_estimate="kawahara")  # C_b = 0.98 > 0.85
    assert "Kawahara" in ds.attrs["wave_source"] and float(ds.wave[0]) > 0


def test_bilge_keel_normal_force_is_the_drag_on_two_keels():
    r, f, b_bk, omega, phi_a, rho = 1.2, 1.1, 0.05, 2.0, 0.1, 1000.0
    c_d = 22.5 * b_bk / (math.pi * r * phi_a * f) + 2.4
    moment = lambda v: 2 * 0.5 * rho * c_d * b_bk * (f * r) ** 2 * v * abs(v) * r  # noqa: E731
    energy = cycle_energy(moment, omega, phi_a)
    assert section_normal_force(r, f, b_bk, omega, phi_a, rho) == pytest.approx(
        energy / (math.pi * omega * phi_a ** 2), rel=1e-6)


def test_bilge_keel_pressure_moment_of_the_flat_parts():
    # sharp corner (m1 = 0): pressure rising linearly along the girth, 0 at the centreline and at the
    # waterline, 1 at the keel; B0 is its moment about G (depth m2 d) in units of d^2, by quadrature
    h0, m2 = 1.3, 0.2
    bottom = quad(lambda y: (y / h0) * y, 0, h0)[0]
    side = quad(lambda z: (z / 1.0) * (z - m2), 0, 1.0)[0]
    _, b0 = pressure_integrals(np.array(h0), np.array(0.0), m2, np.array(0.5))
    assert float(b0) == pytest.approx(bottom + side, rel=1e-12)


def test_bilge_keels_add_damping_growing_with_breadth():
    s = box(sigma=0.98)
    none = ikeda(s, 3.0, 0.1, kg=0.8, wave_damping=0.0)
    small = ikeda(s, 3.0, 0.1, kg=0.8, wave_damping=0.0, bilge_keels=BilgeKeels(0.02, 4.0))
    large = ikeda(s, 3.0, 0.1, kg=0.8, wave_damping=0.0, bilge_keels={"breadth": 0.05, "length": 4.0})
    assert float(none.bilge_keel[0]) == 0 < float(small.bilge_keel[0]) < float(large.bilge_keel[0])


def test_simplified_method_matches_an_independent_implementation():
    # reference: rolldecay-estimators (Alexandersson), test_simplified_ikeda.py, same inputs: 0.010156148773301035
    length = 300.0
    beam, draught = length / 6, length / 6 / 4
    omega = 0.6 / math.sqrt(beam / 2 / 9.81)
    ds = ikeda_simplified(omega, np.radians([10.0]), length=length, beam=beam, draught=draught,
                          block_coefficient=0.65, midship_coefficient=0.98, kg=1.2 * draught,
                          bilge_keels=BilgeKeels(0.025 * beam, 0.2 * length))
    assert float(ds.total_hat[0]) == pytest.approx(0.010156148773301035, rel=1e-7)


def test_simplified_method_warns_outside_its_ranges():
    with pytest.warns(UserWarning, match="C_m = 0.995 is outside the published range"):
        ikeda_simplified(0.4, 0.1, length=320.0, beam=58.0, draught=20.8, block_coefficient=0.81,
                         midship_coefficient=0.995, kg=18.6)


def test_split_damping_recovers_linear_and_quadratic_parts():
    omega = 2.5
    phi = np.radians(np.linspace(2, 12, 9))
    rng = np.random.default_rng(3)
    b_e = 1.7 + 8 / (3 * math.pi) * omega * phi * 9.0 + rng.normal(0, 1e-9, phi.size)
    b1, b2 = split_damping(omega, phi, b_e)
    assert b1 == pytest.approx(1.7, abs=1e-7) and b2 == pytest.approx(9.0, rel=1e-7)
    with pytest.raises(ValueError, match="at least two different amplitudes"):
        split_damping(omega, [0.1, 0.1], [1.0, 1.0])


def test_dataset_units_names_and_sums():
    ds = ikeda(box(), 3.0, np.radians([2, 5, 10]), kg=0.9, speed=0.5, wave_damping=1.0,
               bilge_keels=BilgeKeels(0.03, 5.0))
    parts = ["friction", "eddy", "lift", "wave", "bilge_keel"]
    assert ds.total.values == pytest.approx(sum(ds[p].values for p in parts), rel=1e-12)
    volume, beam = box().volume, 2.0
    factor = math.sqrt(beam / (2 * 9.81)) / (1025.0 * volume * beam ** 2)
    assert ds.total_hat.values == pytest.approx(ds.total.values * factor, rel=1e-12)
    for name, var in ds.variables.items():
        assert var.attrs.get("units") and var.attrs.get("long_name"), name


def test_hull_object_dict_and_csv_give_the_same_damping(tmp_path):
    s = box()
    hull = SimpleNamespace(sections=SimpleNamespace(x=s.x, beam=s.beam, draught=s.draught, area=s.area,
                                                    bilge_radius=np.full(s.x.size, np.nan)), length=10.0)
    table = {"x": s.x, "beam": s.beam, "draught": s.draught, "area": s.area, "length": 10.0}
    csv = tmp_path / "s.csv"
    csv.write_text("x,beam,draught,area\n" + "\n".join(f"{a},{b},{c},{d}" for a, b, c, d in
                                                       zip(s.x, s.beam, s.draught, s.area)))
    with_length = tmp_path / "l.csv"
    with_length.write_text("x,beam,draught,area,length\n" + "\n".join(
        f"{a},{b},{c},{d},10.0" for a, b, c, d in zip(s.x, s.beam, s.draught, s.area)))
    ref = ikeda(s, 3.0, 0.1, kg=0.8, wave_damping=0.0).total.values
    pd = pytest.importorskip("pandas")
    frame = pd.DataFrame({"x": s.x, "beam": s.beam, "draught": s.draught, "area": s.area, "length": 10.0})
    for h in (hull, table, read_sections(csv, lpp=10.0), str(with_length), frame):
        assert ikeda(h, 3.0, 0.1, kg=0.8, wave_damping=0.0).total.values == pytest.approx(ref, rel=1e-12)


def test_kvlcc2_table_reader_halves_the_published_bilge_radius():
    s = read_sections(DATA / "kvlcc2-hull" / "sections.csv", lpp=320.0)
    mid = np.argmin(abs(s.x - 160.0))
    assert s.bilge_radius[mid] == pytest.approx(3.393260206950872 / math.sqrt(2), rel=1e-12)
    assert s.volume == pytest.approx(312653.0, rel=0.005)
    assert np.isnan(s.bilge_radius[2])  # r_b/sqrt(2) = 32 m > draught: no round bilge there


def test_cylinder_refit_is_reproducible_and_fits_as_well_as_ikeda():
    fit = fit_cylinder_variant(CYL)
    assert fit.amplitude == pytest.approx(CYLINDER_FIT.amplitude, rel=1e-4)
    assert fit.width == pytest.approx(CYLINDER_FIT.width, rel=1e-4)
    plain, refit = table_summary(cylinder_table(CYL)), table_summary(cylinder_table(CYL, CYLINDER_FIT))
    # README figures: median |error| 9.2 % / 10.2 %, rms log error 0.494 / 0.495, r^2 0.957 / 0.957
    assert plain["median_abs_error"] == pytest.approx(0.092, abs=0.001)
    assert refit["median_abs_error"] == pytest.approx(0.102, abs=0.001)
    assert plain["rms_log"] == pytest.approx(0.494, abs=0.001) and refit["rms_log"] == pytest.approx(0.495, abs=0.001)
    assert plain["r2"] == pytest.approx(0.957, abs=0.001) and refit["r2"] == pytest.approx(0.957, abs=0.001)


def test_cylinder_refit_with_another_power_and_another_radius():
    from shiproll.hull.damping import EddyVariant
    from shiproll.hull.damping.cylinders import implied_bilge_radius, rms_log_error

    cyl = read_cylinders(CYL)
    # the power 2 written as an exponent is the same f3, to the last bit
    x = np.linspace(0.0, 0.4, 9)
    assert np.array_equal(EddyVariant(3.0, 100.0, on="bilge_radius", exponent=2.0).f3(1.0, x),
                          1.0 + 3.0 * np.exp(-100.0 * x ** 2))  # the form before the exponent existed
    four = EddyVariant(3.0, 100.0, on="bilge_radius", exponent=4.0)
    assert four.f3(1.0, 0.3) == pytest.approx(1.0 + 3.0 * math.exp(-100.0 * 0.3 ** 4), rel=1e-14)
    # a refit at p = 4 fits about as well as at p = 2, and the fitted-p refit at least as well as either
    two, p4, free = (fit_cylinder_variant(CYL, exponent=e) for e in (2.0, 4.0, None))
    assert p4.exponent == 4.0 and 0.5 <= free.exponent <= 10.0
    assert rms_log_error(cyl, p4) == pytest.approx(rms_log_error(cyl, two), abs=0.002)
    assert rms_log_error(cyl, free) <= min(rms_log_error(cyl, two), rms_log_error(cyl, p4)) + 1e-9
    assert rms_log_error(cyl, two) == pytest.approx(rms_log_error(cyl, CYLINDER_FIT), abs=1e-6)
    # cylinder B's radius from its area: two round bilges remove 2 (1 - pi/4) R^2 from B d
    r = implied_bilge_radius(cyl)
    i = int(np.flatnonzero(cyl["model"] == "B")[0])
    assert 2 * (1 - math.pi / 4) * r["sigma"][i] ** 2 == pytest.approx(0.28 * 0.112 * (1 - 0.997), rel=1e-12)
    assert r["table"][i] == 0.01 and r["volume"][i] > r["sigma"][i] > r["table"][i]
    moved = read_cylinders(CYL, bilge_radius={"B": 0.015})
    assert np.all(moved["bilge_radius"][cyl["model"] == "B"] == 0.015)
    assert np.array_equal(moved["bilge_radius"][cyl["model"] != "B"], cyl["bilge_radius"][cyl["model"] != "B"])
    with pytest.raises(ValueError, match="names cylinder 'Z', which is not in the table"):
        read_cylinders(CYL, bilge_radius={"Z": 0.01})
    with pytest.raises(ValueError, match="exponent=-1.0 must be a positive power"):
        fit_cylinder_variant(CYL, exponent=-1.0)


def test_bad_inputs_say_what_is_wrong():
    s = box()
    with pytest.raises(ValueError, match="bilge keel breadth must be a positive number of metres"):
        ikeda(s, 3.0, 0.1, kg=0.8, bilge_keels=BilgeKeels(-0.2, 3.0))
    with pytest.raises(ValueError, match="give the speed in m/s"):
        ikeda(s, 3.0, 0.1, kg=0.8, speed=15.5, wave_damping=0.0)
    with pytest.warns(UserWarning, match="40 deg: Ikeda's components were built from tests below about 30 deg"):
        ikeda(s, 3.0, math.radians(40.0), kg=0.8, wave_damping=0.0)
    with pytest.raises(ValueError, match="amplitudes are in radians, not degrees"):
        ikeda(s, 3.0, [5.0, 10.0], kg=0.8, wave_damping=0.0)
    with pytest.raises(ValueError, match="area exceeds 1.5 beam"):
        Sections(x=[0, 1], beam=[1, 1], draught=[1, 1], area=[2, 2])
    with pytest.raises(ValueError, match="must be finite and > 0"):
        Sections(x=[0, 1], beam=[1, -1], draught=[1, 1], area=[0.5, 0.5])
    flipped = Sections(x=[1, 0], beam=[1, 2], draught=[1, 1], area=[0.5, 1.5])
    assert flipped.x.tolist() == [0, 1] and flipped.beam.tolist() == [2, 1]  # sorted by x


def semicircle(r=1.0, n=81):
    th = np.linspace(math.pi, 2 * math.pi, n)
    return r * np.cos(th), r * np.sin(th)


@pytest.mark.parametrize("omega", [0.8, 2.0, 3.0])
def test_2d_radiation_near_field_equals_radiated_wave_energy(omega):
    from shiproll.hull.damping.sections import section_contour
    from shiproll.hull.damping.wave_strip import radiation_2d, roll_mode

    x, z = semicircle()
    _, b, b_waves = radiation_2d(x, z, omega, lambda xm, zm, nx, nz: nx, rho=1000.0)
    assert b > 0 and b == pytest.approx(b_waves, rel=0.01)
    x, z = section_contour(2.0, 0.7, 1.2, math.nan)  # a Lewis form, roll about a point below the waterline
    _, b, b_waves = radiation_2d(x, z, omega, roll_mode(-0.2), rho=1000.0)
    assert b > 0 and b == pytest.approx(b_waves, rel=0.02)


def test_circle_radiates_nothing_rolling_about_its_centre_and_h2_sway_about_a_point_below():
    from shiproll.hull.damping.wave_strip import radiation_2d, roll_mode

    x, z = semicircle()
    _, b_sway, _ = radiation_2d(x, z, 2.0, lambda xm, zm, nx, nz: nx)
    _, b_centre, _ = radiation_2d(x, z, 2.0, roll_mode(0.0))
    _, b_low, _ = radiation_2d(x, z, 2.0, roll_mode(-0.4))
    assert abs(b_centre) < 1e-12 * b_sway
    assert b_low == pytest.approx(0.4 ** 2 * b_sway, rel=1e-9)


def test_strip_wave_damping_is_the_default_estimate_and_converges():
    from shiproll.hull.damping.wave_strip import strip_wave_damping

    s = box(n=3, sigma=0.9)
    ds = ikeda(s, 3.0, 0.1, kg=0.5)
    assert "strip theory" in ds.attrs["wave_source"]
    coarse, fine = strip_wave_damping(s, 3.0, g_depth=0.3, n=32), strip_wave_damping(s, 3.0, g_depth=0.3, n=96)
    assert float(ds.wave[0]) == pytest.approx(coarse, rel=1e-12)
    assert coarse == pytest.approx(fine, rel=0.02)


@pytest.mark.parametrize("h0,m1,m2", [(1.3, 0.1, 0.1), (1.4, 0.2, -0.3), (0.9, 0.15, 0.05), (1.0, 0.3, 0.0)])
def test_bilge_keel_pressure_moment_including_the_bilge_arcs(h0, m1, m2):
    # Ikeda's B0 against quadrature of its assumed pressure: rising linearly along the girth from the centreline
    # and from the waterline to 1 at the keel (45 degrees on the bilge circle), times the lever arm about G.
    # The flat parts are exact; the arc terms (m5, m6) are Ikeda's fit of the same integral (within 7 %).
    l_b, l_s = h0 - 0.215 * m1, 1 - 0.215 * m1
    cy, cz = h0 - m1, 1 - m1

    def arm(t):
        return abs(cy * math.cos(t) - (cz - m2) * math.sin(t))

    flat = quad(lambda y: y / l_b * y, 0, h0 - m1)[0] + quad(lambda z: z / l_s * (z - m2), 0, 1 - m1)[0]
    arcs = (quad(lambda t: ((h0 - m1) + m1 * t) / l_b * arm(t) * m1, 0, math.pi / 4)[0]
            + quad(lambda t: ((1 - m1) + m1 * (math.pi / 2 - t)) / l_s * arm(t) * m1, math.pi / 4, math.pi / 2)[0])
    _, b0 = pressure_integrals(np.array(h0), np.array(m1), m2, np.array(0.5))
    m3, m4 = 1 - m1 - m2, h0 - m1
    published_flat = m4 ** 3 / (3 * l_b) + (1 - m1) ** 2 * (2 * m3 - m2) / (6 * l_s)
    assert published_flat == pytest.approx(flat, rel=1e-12)
    assert float(b0) - published_flat == pytest.approx(arcs, rel=0.07)


@pytest.mark.slow
def test_strip_damping_against_capytaine_on_a_long_box():
    # an independent 3D BEM: a box of L/B = 20 radiates almost as L times the 2D section (end effects a few %)
    cpt = pytest.importorskip("capytaine")
    from shiproll.hull.damping.sections import section_contour
    from shiproll.hull.damping.wave_strip import radiation_2d, roll_mode

    length, beam, draught, z_g, omega = 40.0, 2.0, 0.8, -0.8, 3.0
    mesh = cpt.mesh_parallelepiped(size=(length, beam, draught), center=(0, 0, -draught / 2),
                                   resolution=(80, 10, 5), missing_sides={"top"})
    body = cpt.FloatingBody(mesh=mesh, dofs=cpt.rigid_body_dofs(rotation_center=(0, 0, z_g)))
    solver = cpt.BEMSolver()
    x, z = section_contour(beam, draught, beam * draught, 0.0, n=50)
    for dof, mode, tol in (("Sway", lambda xm, zm, nx, nz: nx, 0.04), ("Roll", roll_mode(z_g), 0.05)):
        res = solver.solve(cpt.RadiationProblem(body=body, radiating_dof=dof, omega=omega, rho=1000.0))
        _, b2d, _ = radiation_2d(x, z, omega, mode, rho=1000.0)
        assert res.radiation_damping[dof] == pytest.approx(length * b2d, rel=tol)


def readme_section():
    from _docs import page

    return page("guide/damping.md")


def test_readme_cylinder_table_is_what_the_code_computes():
    lines = [ln for ln in readme_section().splitlines() if ln.startswith("| ") and ln[2] in "ABCDGHIJKL"
             and ln[3] == " "]
    assert len(lines) == 16
    plain, refit = cylinder_table(CYL), cylinder_table(CYL, CYLINDER_FIT)
    for line, p, r in zip(lines, plain, refit):
        cells = [c.strip().rstrip("%").strip() for c in line.strip("|").split("|")]
        assert cells[0] == p["model"]
        assert float(cells[1]) == pytest.approx(p["phi_a"], abs=0.005)
        assert float(cells[3]) == pytest.approx(p["measured"], abs=6e-6)
        assert float(cells[4]) == pytest.approx(p["predicted"], abs=6e-6)
        assert float(cells[5]) == pytest.approx(100 * p["error"], abs=0.06)
        assert float(cells[6]) == pytest.approx(r["predicted"], abs=6e-6)
        assert float(cells[7]) == pytest.approx(100 * r["error"], abs=0.06)


@pytest.mark.parametrize("bd,ogd,bbkb,lbkl,deg,omega_hat", [(3.2, -0.2, 0.025, 0.2, 10, 0.6),
                                                             (3.2, 0.0, 0.04, 0.3, 5, 0.5),
                                                             (4.0, -0.5, 0.015, 0.25, 15, 0.7),
                                                             (30 / 11, 0.1, 0.03, 0.2, 8, 0.8)])
def test_bilge_keels_agree_with_the_regression_of_the_same_method(bd, ogd, bbkb, lbkl, deg, omega_hat):
    # Kawahara et al. fitted their bilge-keel formula to Ikeda's full method; on a prismatic midbody the
    # sections' computation lands within 20 % of it (measured 0.99 - 1.18)
    length, draught, c_m = 200.0, 10.0, 0.98
    beam = bd * draught
    omega = omega_hat / math.sqrt(beam / (2 * 9.81))
    x = np.linspace(0, length, 31)
    hull = Sections(x, np.full(31, beam), np.full(31, draught), np.full(31, c_m * beam * draught), length=length)
    keels = BilgeKeels(bbkb * beam, lbkl * length)
    kg = draught * (1 - ogd)
    full = ikeda(hull, omega, math.radians(deg), kg=kg, bilge_keels=keels, wave_damping=0.0)
    simple = ikeda_simplified(omega, math.radians(deg), length=length, beam=beam, draught=draught,
                              block_coefficient=0.7, midship_coefficient=c_m, kg=kg, bilge_keels=keels)
    assert float(full.bilge_keel[0]) / float(simple.bilge_keel[0]) == pytest.approx(1.0, abs=0.2)


def test_component_damping_takes_g_depth_and_og_is_its_deprecated_old_name():
    from shiproll.hull.damping.wave_strip import strip_wave_damping

    s = box(n=3, sigma=0.9)
    new = strip_wave_damping(s, 3.0, g_depth=0.3)
    with pytest.warns(DeprecationWarning, match=r"strip_wave_damping\(og=\) is now g_depth="):
        old = strip_wave_damping(s, 3.0, og=0.3)
    assert new == old
    with pytest.raises(TypeError, match="give strip_wave_damping g_depth= only"):
        strip_wave_damping(s, 3.0, g_depth=0.3, og=0.3)
    with pytest.raises(TypeError, match=r"needs g_depth= \[m\], the depth of G below the waterline"):
        strip_wave_damping(s, 3.0)
