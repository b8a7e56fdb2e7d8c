"""From waves to roll moment (shiproll.waves): one draw, three transfers, the hull's moment in the scenario file,
and components enough for the roll to be Gaussian."""

import math

import numpy as np
import pytest
from typer.testing import CliRunner

import shiproll as sr
from shiproll import waves
from shiproll.cli import app
from shiproll.scenario import Scenario, ScenarioError


def test_one_draw_for_the_tank_sea_and_the_seaway():
    """IrregularSea and SeaState draw the same components for a seed, and they make the sea's Hs."""
    c = waves.draw_components(1.3, 7.0, 300, seed=11, spectrum="jonswap", gamma=2.0)
    tank = sr.IrregularSea(1.3, 7.0, "jonswap", 2.0, 300, 11).components()
    sea = sr.seaway.SeaState(hs=1.3, tp=7.0, gamma=2.0).components(300, 11)
    for x in (np.array([[t.amplitude, t.omega, t.phase] for t in tank]).T, np.array(sea)):
        assert np.array_equal(x, np.array(c))
    assert 4.0 * math.sqrt(float((c.amplitude**2 / 2).sum())) == pytest.approx(1.3, rel=0.05)
    lo, hi = waves.band(7.0)
    assert c.omega.min() >= lo and c.omega.max() < hi and (lo, hi) == sr.seaway.SeaState(hs=1.0, tp=7.0).band


def test_the_tank_formula_is_half_the_true_slope_and_ninety_degrees_ahead():
    """alpha0 omega_n^2 / (2 g) h Omega^2 cos(...) against omega_n^2 alpha0 k a sin(...): same alpha0, half the size."""
    w = np.array([0.5, 1.0, 2.0])
    tank, true = waves.TankSlope(0.8, 1.1), waves.TrueSlope(0.8, 1.1)
    np.testing.assert_allclose(np.abs(true.transfer(w)), 2.0 * np.abs(tank.transfer(w)), rtol=1e-14)
    np.testing.assert_allclose(np.angle(true.transfer(w)) - np.angle(tank.transfer(w)), -math.pi / 2, atol=1e-14)
    # both, as rows of harmonics, evaluate to Re(H a exp(i (w t + eps)))
    a, eps, t = np.array([0.1, 0.2, 0.05]), np.array([0.3, 1.0, 2.0]), np.linspace(0, 10, 7)
    for m in (tank, true):
        xi = sr.SumExcitation(tuple(sr.HarmonicMoment(*r) for r in m.harmonics(a, w, eps)))
        expected = np.real((m.transfer(w) * a)[:, None] * np.exp(1j * (w[:, None] * t + eps[:, None]))).sum(axis=0)
        np.testing.assert_allclose(xi(t), expected, atol=1e-14)


def test_the_hull_moment_is_interpolated_and_refuses_waves_outside_its_table():
    m = waves.HullMoment([1.0, 2.0, 3.0], [1e5, 2e5 + 1e5j, 1e5j], total_inertia=1e5)
    assert complex(m.transfer(1.5)) == pytest.approx(1.5 - 0.5j)
    with pytest.raises(ValueError, match=r"tabulated over 1 \.\. 3 rad/s, the waves ask for 0\.5"):
        m.transfer([0.5, 2.0])
    table = waves.HullMomentTable([1.0, 2.0, 3.0], np.radians([90.0]), [[1e5, 2e5, 1e5]], 1e5)
    with pytest.raises(ValueError, match=r"tabulated at headings \[90\.0\] deg, not at 45 deg"):
        table.at(math.radians(45.0))


def test_converged_bins_hold_the_effective_components_of_the_roll():
    force = lambda w: 1.0 + 0.0 * w  # noqa: E731 (white moment)
    for zeta in (0.02, 0.05, 0.2):
        edges, n_eff = waves.converged_bins(0.2, 3.0, force, omega_n=1.0, zeta=zeta)
        mid = 0.5 * (edges[1:] + edges[:-1])
        v = waves.linear_gain(mid, 1.0, zeta) * np.diff(edges)
        assert n_eff >= waves.EFFECTIVE_COMPONENTS and waves.effective_count(v) == pytest.approx(n_eff)
        assert edges[0] == 0.2 and edges[-1] == 3.0 and np.all(np.diff(edges) > 0)
    # equal bins of the same count hold far fewer (the resonance is narrow against the band)
    n = edges.size - 1
    eq = np.linspace(0.2, 3.0, n + 1)
    mid = 0.5 * (eq[1:] + eq[:-1])
    assert waves.effective_count(waves.linear_gain(mid, 1.0, 0.02) * np.diff(eq)) < 0.5 * waves.EFFECTIVE_COMPONENTS


# ------------------------------------------------------------------ the wave moment in the scenario file
F4_OMEGA = np.linspace(0.2, 4.0, 20)


def _f4(w):
    return 2e4 * w**2 * np.exp(-0.3 * w) * np.exp(-1j * (0.2 + 0.4 * w))


def _scenario(tmp_path, extra=""):
    f4 = _f4(F4_OMEGA)
    text = f"""name = "barge"
[model]
omega_n = 1.0
zeta = 0.05
[model.wave_moment]
total_inertia = 2.0e5
omega = [{", ".join(repr(float(x)) for x in F4_OMEGA)}]
heading_deg = [90.0]
f4_real = [[{", ".join(repr(float(x)) for x in f4.real)}]]
f4_imag = [[{", ".join(repr(float(x)) for x in f4.imag)}]]
{extra}
[simulation]
t_end = 30.0
"""
    p = tmp_path / "model.toml"
    p.write_text(text)
    return p


def test_a_scenario_carries_the_hulls_wave_moment_into_the_waves_and_the_seaway(tmp_path):
    p = _scenario(tmp_path, "[[excitation.waves.components]]\namplitude = 0.2\nomega = 1.3\n")
    sc = Scenario.load(p)
    model, exc, _, _ = sc.build()
    t = np.linspace(0.0, 10.0, 11)
    f4 = np.interp(1.3, F4_OMEGA, _f4(F4_OMEGA).real) + 1j * np.interp(1.3, F4_OMEGA, _f4(F4_OMEGA).imag)
    np.testing.assert_allclose(exc(t, model), np.real(f4 * 0.2 * np.exp(-1.3j * t)) / 2.0e5, atol=1e-12)
    assert "hull's F4 / I_total" in sc.wave_moment_note()
    ship = sc.model.ship()
    case = sr.seaway.DeadShip(ship, sr.seaway.SeaState(hs=1.0, tp=8.0))
    assert case.total_inertia == 2.0e5 and isinstance(case.wave_moment(), waves.HullMoment)
    # the tank's formula does not apply to a model that has its hull's moment
    bad = _scenario(tmp_path, "[excitation.waves]\nalpha0 = 2.0\n[[excitation.waves.components]]\namplitude = 0.2\n"
                              "omega = 1.3\n")
    with pytest.raises((ScenarioError, ValueError), match="alpha0 and omega_n belong to the tank's wave-slope formula"):
        Scenario.load(bad).build()


def test_the_seaway_command_says_which_wave_moment_it_uses(tmp_path):
    p = _scenario(tmp_path)
    out = CliRunner().invoke(app, ["seaway", str(p), "--hs", "1.0", "--tp", "8", "--hours", "0.02", "--realisations",
                                   "2", "--components", "24", "-o", str(tmp_path / "a")])
    assert out.exit_code == 0, out.output
    assert " ".join(out.output.split()).count("wave moment: the hull's F4 / I_total") == 1
    import xarray as xr

    ds = xr.open_dataset(tmp_path / "a" / "realisations.nc")
    assert ds.attrs["roll_moment"] == waves.HullMoment.name and "units" in ds.roll_variance.attrs
    plain = tmp_path / "plain.toml"
    plain.write_text('[model]\nomega_n = 1.0\nzeta = 0.05\n[simulation]\nt_end = 1.0\n')
    out = CliRunner().invoke(app, ["seaway", str(plain), "--hs", "1.0", "--tp", "8", "--hours", "0.02",
                                   "--realisations", "2", "--components", "24", "-o", str(tmp_path / "b")])
    assert out.exit_code == 0, out.output
    assert " ".join(out.output.split()).count("wave moment: the effective wave slope omega_n^2 alpha0 k a (alpha0 = 1)") == 1
    assert "Traceback" not in out.output
    out = CliRunner().invoke(app, ["seaway", str(p), "--hs", "1.0", "--tp", "8", "--hours", "0.02", "--alpha0", "2",
                                   "-o", str(tmp_path / "c")])
    assert out.exit_code == 2 and "--alpha0 belongs to the effective wave slope" in " ".join(out.output.split())


@pytest.mark.slow
def test_the_scenario_of_shiproll_hull_drives_the_seaway_with_the_hulls_wave_moment(tmp_path, monkeypatch):
    """shiproll hull -> roll_model.toml -> shiproll seaway: the mean roll variance of the realisations against
    the spectral integral of |H|^2 |F4 / I_total|^2 S over the sea's band, F4 read from the scenario file.

    The damping is set linear (zeta = 0.05) in the file so that the integral is the linear one; small waves
    keep the roll within a few degrees, where GZ is linear."""
    pytest.importorskip("capytaine")
    meshio = pytest.importorskip("meshio")
    import tomllib

    import xarray as xr

    from shiproll.hull.generators import box_mesh
    from shiproll.hull.mesh import triangulate

    monkeypatch.setenv("SHIPROLL_CACHE", str(tmp_path / "cache"))
    v, f = box_mesh(10.0, 4.0, 3.0, (8, 4, 3))
    meshio.write_points_cells(str(tmp_path / "barge.stl"), v, [("triangle", triangulate(f, v))], binary=True)
    res = CliRunner().invoke(app, ["hull", str(tmp_path / "barge.stl"), "--draught", "1.0", "--kg", "1.4", "--kxx",
                                   "1.6", "--damping", "bem", "--n-omega", "3", "--wave-moment-n", "16", "--no-refine", "-o",
                                   str(tmp_path / "hull")])
    assert res.exit_code == 0, res.output
    path = tmp_path / "hull" / "roll_model.toml"
    lines = path.read_text().splitlines()
    lines = [("zeta = 0.05" if ln.startswith("zeta =") else ln) for ln in lines]
    path.write_text("\n".join(lines))
    data = tomllib.loads(path.read_text())
    wm = data["model"]["wave_moment"]
    grid, f4 = np.array(wm["omega"]), np.array(wm["f4_real"][0]) + 1j * np.array(wm["f4_imag"][0])
    wn, inertia = data["model"]["omega_n"], wm["total_inertia"]
    hs, tp = 0.3, 6.0
    out = CliRunner().invoke(app, ["seaway", str(path), "--hs", str(hs), "--tp", str(tp), "--hours", "0.5",
                                   "--realisations", "40", "--seed", "3", "--angles-deg", "1:2:2", "-o",
                                   str(tmp_path / "sea")])
    assert out.exit_code == 0, out.output
    assert "wave moment: the hull's F4 / I_total" in " ".join(out.output.split())
    ds = xr.open_dataset(tmp_path / "sea" / "realisations.nc")
    var = ds.roll_variance.values
    # the spectral integral, from the file's own table
    wp = 2 * math.pi / tp
    w = np.linspace(0.5 * wp, 3.0 * wp, 20001)
    fw = np.interp(w, grid, f4.real) + 1j * np.interp(w, grid, f4.imag)
    s = waves.jonswap(w, hs, tp, 3.3)
    h2 = 1.0 / ((wn**2 - w**2) ** 2 + (2 * 0.05 * wn * w) ** 2)
    m0 = np.trapezoid(h2 * np.abs(fw / inertia) ** 2 * s, w)
    se = var.std(ddof=1) / math.sqrt(var.size)  # the realisations are independent
    assert abs(var.mean() - m0) < 4 * se, (var.mean(), m0, se)
    assert se < 0.1 * m0


# ------------------------------------------------------------------ gusts that make a Gaussian roll
def _gust_case():
    m = sr.RollModel(1.0, zeta=0.05)
    wind = sr.seaway.Wind(speed=20.0, area=500.0, lever=6.0)
    return sr.seaway.DeadShip(m, sr.seaway.SeaState(hs=1e-3, tp=8.0), wind=wind, inertia=2e7)


def test_the_default_gust_components_are_chosen_for_the_roll():
    case = _gust_case()
    edges, n_eff = case.gust_bins()
    assert n_eff >= waves.EFFECTIVE_COMPONENTS and edges.size - 1 > 64
    xi = case.excitation(seed=1, realisation=0)
    assert len(xi.terms) == case.wave_bins()[0].size - 1 + 1 + edges.size - 1  # waves, steady wind, gusts
    # the gust components still sample the Davenport spectrum (mean variance over seeds)
    var = np.mean([np.sum(case.wind.gust_components(s, edges=edges)[:, 0] ** 2) / 2 for s in range(200)])
    w = np.geomspace(*sr.seaway.wind.GUST_BAND, 20001)
    assert var == pytest.approx(np.trapezoid(case.wind.gust_moment_density(w), w), rel=0.03)
    with pytest.raises(ValueError, match="chosen for the roll model they excite"):
        case.wind.gust_components(1)


def _gaussian_check(realisations, exposure):
    case = _gust_case()
    lin = sr.seaway.linear_response(case)
    mu = case.wind.steady_moment / case.total_inertia / case.model.omega_n**2
    ds = sr.seaway.run(case, exposure=exposure, realisations=realisations, seed=7, record=True, angles=[0.1],
                       sample_dt=0.25)
    x = ds.roll_angle.values - mu
    m2, m4 = (x**2).mean(axis=1), (x**4).mean(axis=1)
    n = realisations
    kurt = m4.mean() / m2.mean() ** 2
    jack = np.array([np.delete(m4, i).mean() / np.delete(m2, i).mean() ** 2 for i in range(n)])
    kurt_se = math.sqrt((n - 1) / n * ((jack - jack.mean()) ** 2).sum())  # from independent realisations
    a = 3.0 * math.sqrt(lin["m0"])
    up = ((x[:, :-1] < a) & (x[:, 1:] >= a)).sum(axis=1)
    rice = float(sr.seaway.rice_rate(a, lin["m0"], lin["m2"]))
    return kurt, kurt_se, up.sum() / (n * exposure) / rice, up.std(ddof=1) / math.sqrt(n) / exposure / rice


def test_a_linear_ship_under_the_default_gusts_rolls_with_gaussian_kurtosis():
    kurt, se, _, _ = _gaussian_check(12, 2000.0)
    assert abs(kurt - 3.0) < 4 * se and se < 0.05


@pytest.mark.slow
def test_a_linear_ship_under_the_default_gusts_rolls_as_a_gaussian_process():
    """Kurtosis within 4 standard errors of 3, the rate of mu + 3 sigma up-crossings within 10 % of Rice's;
    standard errors from the spread over independent realisations."""
    kurt, kurt_se, ratio, ratio_se = _gaussian_check(96, 8000.0)
    assert abs(kurt - 3.0) < 4 * kurt_se, (kurt, kurt_se)
    assert abs(ratio - 1.0) < 0.1, (ratio, ratio_se)


def test_dead_ship_level2_takes_the_wave_and_gust_counts():
    from shiproll.sgisc import dead_ship_level2

    d = sr.seaway.ScatterDiagram(hs=[1.0], tz=[6.0], probability=[[1.0]])
    opts = dict(exposure=10.0, realisations=2, wind_speed=15.0, wind_area=300.0, wind_lever=5.0, inertia=1e7,
                failure_angle=0.3)
    given = dead_ship_level2(sr.RollModel(1.0, zeta=0.1), d, n_components=16, gust_components=24, **opts)
    assert given.dataset.attrs["n_components"] == 16 and given.dataset.attrs["gust_components"] == 24
    default = dead_ship_level2(sr.RollModel(1.0, zeta=0.1), d, **opts)
    assert default.dataset.attrs["gust_components"] == "converged"


# ------------------------------------------------------------------ a sweep in regular waves through F4
def test_the_sweep_command_drives_regular_waves_through_the_hulls_f4(tmp_path):
    """A linear model swept in regular waves: the steady amplitude is a |F4 / I_total| |H_roll| at each
    frequency, with F4 interpolated from the scenario's table."""
    import xarray as xr

    p = _scenario(tmp_path)
    out = CliRunner().invoke(app, ["sweep", str(p), "--omega", "0.8,1.0,1.3", "--wave-amplitude", "0.5",
                                   "--direction", "up", "-o", str(tmp_path / "s")])
    assert out.exit_code == 0, out.output
    assert "moment: regular beam waves through the hull's F4 / I_total" in " ".join(out.output.split())
    ds = xr.open_dataset(tmp_path / "s" / "sweep.nc")
    w = ds.omega.values
    f4 = np.interp(w, F4_OMEGA, _f4(F4_OMEGA).real) + 1j * np.interp(w, F4_OMEGA, _f4(F4_OMEGA).imag)
    m0 = 0.5 * np.abs(f4) / 2.0e5
    np.testing.assert_allclose(ds.moment_amplitude.values, m0, rtol=1e-6)
    amp = m0 / np.sqrt((1.0 - w**2) ** 2 + (2 * 0.05 * w) ** 2)
    np.testing.assert_allclose(ds.roll_amplitude.values, amp, rtol=1e-5)
    assert float(ds.wave_amplitude) == 0.5 and ds.wave_amplitude.attrs["units"] == "m"
    # one of --moment and --wave-amplitude; waves need the table
    both = CliRunner().invoke(app, ["sweep", str(p), "--omega", "1.0", "--moment", "0.01", "--wave-amplitude", "0.5"])
    assert both.exit_code == 2 and "one of them" in both.output
    plain = tmp_path / "plain.toml"
    plain.write_text('[model]\nomega_n = 1.0\nzeta = 0.05\n[simulation]\nt_end = 1.0\n')
    none = CliRunner().invoke(app, ["sweep", str(plain), "--omega", "1.0", "--wave-amplitude", "0.5"])
    assert none.exit_code == 2 and "carries no hull F4" in " ".join(none.output.split())
    given = CliRunner().invoke(app, ["sweep", str(p), "--omega", "1.0", "--moment", "0.01", "-o", str(tmp_path / "m")])
    assert given.exit_code == 0 and "the hull's F4 is not used" in " ".join(given.output.split())
