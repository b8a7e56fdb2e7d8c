"""Every check at its own speed: the damping of a hull roll model against speed (Ikeda's speed terms), the
unstable speed bands of level 2 check 1 against an independent Floquet scan (scipy's DOP853 monodromy over a
fine speed grid), check 2 with the damping of each speed run, dead ship at zero speed."""

import math
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from shiproll.hull import Hull
from shiproll.sgisc import WaveCases, parametric_level2_check1

from shiproll.constants import KNOT  # noqa: E402
G = 9.81
DATA = Path(__file__).parent / "data" / "kvlcc2-hull" / "sections.csv"


def kvlcc2():
    raw = np.genfromtxt(DATA, delimiter=";", names=True)
    return Hull.from_sections({"x": raw["x"], "beam": raw["b"], "draught": raw["t"], "area": raw["area"]},
                              depth=30.0, lpp=320.0, name="KVLCC2")


def floquet_scan(omega, omega_m, h, m, zeta_of, speeds, heading):
    """The largest Floquet multiplier of phi'' + 2 zeta(U) w_m phi' + w_m^2 (1 + h cos(m w_e t)) phi = 0 at every
    speed, all speeds integrated together over one period in the scaled time s = t / T_e (scipy DOP853)."""
    we = np.abs(omega - omega**2 * speeds * math.cos(heading) / G)
    big = m * we
    period = 2.0 * math.pi / big
    z = np.array([zeta_of(u) for u in speeds])
    n = speeds.size

    def rhs(s, y):
        y = y.reshape(4, n)  # x1, v1, x2, v2 for every speed
        t = s * period
        k = omega_m**2 * (1.0 + h * np.cos(big * t))
        d = 2.0 * z * omega_m
        return (period * np.array([y[1], -d * y[1] - k * y[0], y[3], -d * y[3] - k * y[2]])).ravel()

    y0 = np.concatenate([np.ones(n), np.zeros(n), np.zeros(n), np.ones(n)])
    sol = solve_ivp(rhs, (0.0, 1.0), y0, method="DOP853", rtol=1e-11, atol=1e-13)
    x1, v1, x2, v2 = sol.y[:, -1].reshape(4, n)
    mono = np.stack([np.stack([x1, x2], -1), np.stack([v1, v2], -1)], -2)
    return np.abs(np.linalg.eigvals(mono)).max(axis=-1)


def scan_bands(mult, speeds):
    """Unstable intervals of a multiplier scan, edges linearly interpolated where it crosses 1."""
    bad = mult > 1.0
    out, i = [], 0
    while i < speeds.size:
        if not bad[i]:
            i += 1
            continue
        j = i
        while j + 1 < speeds.size and bad[j + 1]:
            j += 1
        cross = lambda a, b: speeds[a] + (1.0 - mult[a]) * (speeds[b] - speeds[a]) / (mult[b] - mult[a])  # noqa: E731
        out.append((speeds[i] if i == 0 else cross(i - 1, i), speeds[j] if j == speeds.size - 1 else cross(j, j + 1)))
        i = j + 1
    return out


def check_bands_against_scan(res, zeta_of, service_speed, step=0.01 * KNOT):
    ds = res.dataset
    speeds = np.arange(0.0, service_speed + 0.5 * step, step)
    found = 0
    for i in range(ds.sizes["wave_case"]):
        omega = math.sqrt(2 * math.pi * G / float(ds.wave_length[i]))
        for b, heading in enumerate(ds.wave_heading.values):
            mult = floquet_scan(omega, float(ds.natural_omega_wave[i]), float(ds.modulation[i]),
                                int(ds.modulation_harmonic[i]), zeta_of, speeds, float(heading))
            ref = scan_bands(mult, speeds)
            lo, hi = ds.unstable_band_lower.values[i, b], ds.unstable_band_upper.values[i, b]
            got = [(a, c) for a, c in zip(lo, hi) if np.isfinite(a)]
            assert len(got) == len(ref), (i, heading, got, ref)
            for (a, c), (ra, rc) in zip(got, ref):
                assert abs(a - ra) / KNOT < 0.05 and abs(c - rc) / KNOT < 0.05, (i, heading, a / KNOT, ra / KNOT,
                                                                                c / KNOT, rc / KNOT)
            found += len(ref)
    return found


def test_unstable_bands_with_a_damping_that_grows_with_speed_equal_an_independent_floquet_scan():
    hull = kvlcc2()
    cases = WaveCases([320.0, 320.0, 250.0], [320.0 / 60, 320.0 / 20, 250.0 / 25], [0.4, 0.3, 0.3], source="test")

    def zeta_of(u):  # a damping ratio rising with speed, as Ikeda's lift term makes it
        return 0.001 + 0.0014 * u

    res = parametric_level2_check1(hull, kg=18.6, cases=cases, service_speed=17.0 * KNOT, zeta=zeta_of,
                                   omega_n=0.2989, n_crests=16, r_pr0=0.06)
    assert check_bands_against_scan(res, zeta_of, 17.0 * KNOT) >= 2  # the test has bands to compare
    assert res.dataset.damping_ratio_at_speed.values == pytest.approx(
        [zeta_of(u) for u in res.dataset.ship_speed.values], rel=1e-12)
    # each band is named in the report as an interval
    lo, hi = res.dataset.unstable_band_lower.values, res.dataset.unstable_band_upper.values
    i, b, j = np.argwhere(np.isfinite(lo))[0]
    assert f"unstable {lo[i, b, j] / KNOT:.2f}-{hi[i, b, j] / KNOT:.2f} kn" in res.report()


def test_the_readme_band_of_the_own_wave_at_the_zero_speed_damping():
    """KVLCC2 in its own wave with zeta 0.0049 at every speed: one band in head seas, stable above it."""
    hull = kvlcc2()
    own = WaveCases([320.0], [320.0 / 60], [1.0], source="own wave")
    res = parametric_level2_check1(hull, kg=18.6, cases=own, service_speed=17.0 * KNOT, zeta=0.0049,
                                   omega_n=0.3007, n_crests=16, r_pr0=0.06)
    assert check_bands_against_scan(res, lambda u: 0.0049, 17.0 * KNOT) == 1
    head = res.dataset.sel(wave_heading=math.pi, method="nearest")
    lo, hi = float(head.unstable_band_lower[0, 0]) / KNOT, float(head.unstable_band_upper[0, 0]) / KNOT
    assert 15.5 < lo < hi < 17.0 and float(res.dataset.unstable_speed[0]) / KNOT == pytest.approx(lo)
    assert "head seas unstable" in res.report() and "(stable elsewhere from 0 to 17.00 kn)" in res.report()


def _ikeda_zeta(hm, u):
    """The damping ratio at speed u by a direct call of Ikeda's method (not through the roll model's cache)."""
    from shiproll.hull.damping import ikeda, split_damping

    comp = ikeda(hm.hull, hm.omega_n, hm.amplitude, kg=hm.kg, speed=u, wave_damping=hm.wave_damping)
    b1, _ = split_damping(hm.omega_n, comp.roll_amplitude.values, comp.total.values)
    return b1 / (2.0 * hm.total_inertia * hm.omega_n)


def test_a_hull_roll_model_knows_its_damping_against_speed_and_the_dead_ship_takes_it_at_rest(tmp_path):
    import shiproll as sr
    from shiproll.hull.rollmodel import roll_model

    box = Hull.box(length=20.0, beam=4.0, depth=3.0, draught=1.5, n=(8, 4, 3))
    hm = roll_model(box, kg=1.5, kxx=1.4, cache_dir=tmp_path, speed=2.0)
    assert hm.speed == 2.0 and hm.model.zeta == pytest.approx(_ikeda_zeta(hm, 2.0), rel=1e-12)
    for u in (0.0, 1.0, 3.0):
        d = hm.damping_at(u)
        assert d.zeta == pytest.approx(_ikeda_zeta(hm, u), rel=1e-12) and d.speed == u
        assert hm.damping_at(u) is d  # cached per speed
    assert hm.damping_at(0.0).zeta < hm.damping_at(3.0).zeta  # the lift term grows with speed
    rest = hm.at_speed(0.0)
    assert rest.total_inertia == hm.total_inertia and rest.omega_n == hm.omega_n and rest.speed == 0.0
    assert rest.model.restoring is hm.model.restoring and rest.model.zeta == hm.damping_at(0.0).zeta
    case = sr.seaway.DeadShip(hm, sr.seaway.SeaState(hs=1.0, tp=6.0))
    assert case.model.zeta == hm.damping_at(0.0).zeta != hm.model.zeta  # no way: the damping at rest
    with pytest.raises(ValueError, match="Froude number"):
        hm.damping_at(20.0)


@pytest.mark.slow
def test_kvlcc2_parametric_roll_at_its_own_speed_bands_equal_an_independent_scan(tmp_path):
    """KVLCC2 from its section table, the roll model from the hull (BEM): check 1 at a 15.5 kn service speed
    uses the 15.5 kn damping; in two waves over 0-17 kn its unstable bands equal the independent scan with the
    damping of Ikeda's method at each speed; check 2 runs each speed with that speed's damping."""
    import logging

    from shiproll.hull.rollmodel import roll_model
    from shiproll.sgisc import parametric_level2_check2

    logging.getLogger("capytaine").setLevel(logging.ERROR)
    hull = kvlcc2()
    hm = roll_model(hull, kg=18.6, kxx=23.2, cache_dir=tmp_path)
    own = WaveCases([320.0], [320.0 / 60], [1.0], source="own wave")
    at = parametric_level2_check1(hull, kg=18.6, cases=own, service_speed=15.5 * KNOT, zeta=hm, n_crests=16,
                                  r_pr0=0.06)
    z155 = _ikeda_zeta(hm, 15.5 * KNOT)
    assert float(at.dataset.damping_ratio) == pytest.approx(z155, rel=1e-12) and z155 > 5 * hm.model.zeta
    assert float(at.dataset.damping_ratio_at_speed[-1]) == pytest.approx(z155, rel=1e-12)
    assert f"{z155:.5g} at 15.50 kn" in at.report()
    two = WaveCases([320.0, 320.0], [320.0 / 60, 320.0 / 20], [0.5, 0.5], source="own wave and a steep one")
    res = parametric_level2_check1(hull, kg=18.6, cases=two, service_speed=17.0 * KNOT, zeta=hm, n_crests=16,
                                   r_pr0=0.06)
    assert check_bands_against_scan(res, lambda u: _ikeda_zeta(hm, u), 17.0 * KNOT) >= 1
    c2 = parametric_level2_check2(hull, kg=18.6, model=hm, cases=own, service_speed=17.0 * KNOT,
                                  roll_limit=math.radians(25.0), n_crests=8, n_heels=5, n_speeds=2, periods=40)
    for u, z in zip(c2.dataset.ship_speed.values, c2.dataset.damping_ratio_at_speed.values):
        assert z == pytest.approx(_ikeda_zeta(hm, float(u)), rel=1e-12)
