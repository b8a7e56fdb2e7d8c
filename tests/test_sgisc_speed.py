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

KNOT = 0.514444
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
