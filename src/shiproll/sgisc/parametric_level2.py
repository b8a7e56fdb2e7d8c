"""Parametric roll, level 2 check 1: the weighted share of wave cases in which the upright roll is unstable.

For each wave case ``i`` of a :class:`~.wave_cases.WaveCases` table the ship is balanced in the wave at crest
positions over one wave length (:func:`shiproll.parametric.gz_in_waves`); the mean GM and its swing set a damped
Mathieu equation, whose Floquet stability is read at speeds from 0 to the service speed in head and following
seas (:func:`.mathieu_case.case_stability`). ``C_i = 1`` where it is unstable somewhere (or where the mean GM
in the wave is not positive), else 0, and

    C1 = sum_i W_i C_i,    not vulnerable where C1 <= R_PR0.

The guideline's wave cases, its condition for ``C_i`` and ``R_PR0`` were not found in the sources available
(:mod:`.guideline`): the cases and ``R_PR0`` are arguments, and ``C_i`` is the package's Floquet criterion,
as the report says. Check 2 is :mod:`.parametric_check2`.
"""

from __future__ import annotations

import math

import numpy as np

from .._metadata import attrs
from .._validation import count, finite_float, nonnegative_float, positive_float
from ..parametric import gm_modulation, gz_in_waves
from .guideline import not_found
from .mathieu_case import HEADINGS, MIN_RATIO, band_arrays, case_stability, damping_law, damping_line, describe_bands
from .parametric_level1 import KNOT, crest_positions
from .result import VULNERABLE, CriterionResult, against_standard
from .wave_cases import WaveCases

from ..constants import G


def natural_frequency(gm_calm, *, omega_n=None, kxx=None, g=G):
    """``(omega_n, how)``: the given ``omega_n`` [rad/s], or ``sqrt(g GM_C) / kxx`` from a radius of gyration.

    Examples
    --------
    >>> w, how = natural_frequency(4.0, kxx=10.0)
    >>> round(w, 4), how
    (0.6264, 'sqrt(g GM_C) / kxx, kxx = 10 m (the added inertia is in kxx only if it was put there)')
    """
    if (omega_n is None) == (kxx is None):
        raise ValueError("give the natural roll frequency one way: omega_n= [rad/s] or kxx= [m], not both or neither")
    if omega_n is not None:
        return positive_float("omega_n", omega_n), "given"
    k = positive_float("kxx", kxx)
    return math.sqrt(g * gm_calm) / k, (f"sqrt(g GM_C) / kxx, kxx = {k:g} m (the added inertia is in kxx only if "
                                         "it was put there)")


_CASE_COLUMNS = ("gm_wave_mean", "gm_wave_min", "gm_wave_max", "modulation", "natural_omega_wave",
                 "largest_floquet_exponent", "unstable_speed", "unstable_ratio")


def _check1_case(i, cases, xc, gm, calm, law, Vs, n_speeds, grid):
    """One wave case of check 1: its GM swing, its stability over speed and heading, ``C_i`` and the report line."""
    lam, H = float(cases.wave_length[i]), float(cases.wave_height[i])
    out = {n: np.nan for n in _CASE_COLUMNS}
    out.update(gm_wave_min=gm.min(), gm_wave_max=gm.max(), harmonic=0, bands=[[], []],
               ratio=np.full((grid.size, 2), np.nan), expo=np.full((grid.size, 2), np.nan),
               stable=np.full((grid.size, 2), np.nan))
    try:
        mean, h, m = gm_modulation(gm, xc, lam)
    except ValueError:  # the mean GM is not positive: unstable upright on average
        out.update(gm_wave_mean=float(np.mean(gm)), c_i=1,
                   line=(f"case {i}", f"lambda {lam:.2f} m, H {H:.3f} m, W {cases.weight[i]:.6g}: mean GM "
                                      f"{np.mean(gm):.4f} m <= 0, C_i = 1"))
        return out
    st = case_stability(gm_mean=mean, modulation=h, harmonic=m, gm_calm=calm["gm"], omega_n=calm["w0"],
                        wave_length=lam, service_speed=Vs, zeta=law, n_speeds=n_speeds)
    on_grid = np.searchsorted(st["speed"], grid)  # the even speeds are among the case's speeds
    out.update(gm_wave_mean=mean, modulation=h, harmonic=m, natural_omega_wave=st["natural_omega_wave"],
               largest_floquet_exponent=st["max_exponent"], unstable_speed=st["unstable_speed"],
               unstable_ratio=st["unstable_ratio"], c_i=st["c_i"], bands=st["bands"],
               ratio=st["frequency_ratio"][on_grid], expo=st["floquet_exponent"][on_grid],
               stable=np.where(np.isfinite(st["floquet_exponent"][on_grid]), ~st["unstable"][on_grid], np.nan))
    where = "; ".join(f"{name} seas {describe_bands(st['bands'][b], Vs)}" for b, name in ((1, "head"), (0, "following")))
    out["line"] = (f"case {i}", f"lambda {lam:.2f} m, H {H:.3f} m, W {cases.weight[i]:.6g}: GM "
                                f"{gm.min():.4f}..{gm.max():.4f} m, mean {mean:.4f} m, h {h:.4f} (x{m}), "
                                f"{where}, C_i = {out['c_i']}")
    return out


def _check1_dataset(cases, per_case, grid, scalars, law):
    """The dataset of check 1 with units on every variable."""
    import xarray as xr

    nan = float("nan")
    wc = ("wave_case",)
    g3 = wc + ("ship_speed", "wave_heading")
    band_lo, band_hi = band_arrays([r["bands"] for r in per_case])
    rpr0 = scalars["rpr0"]
    data = {"wave_length": (wc, cases.wave_length, attrs("wave_length")),
            "wave_height": (wc, cases.wave_height, attrs("wave_height")),
            "case_weight": (wc, cases.weight, attrs("case_weight")),
            "modulation_harmonic": (wc, np.array([r["harmonic"] for r in per_case], np.int64),
                                    attrs("modulation_harmonic")),
            "case_index": (wc, np.array([r["c_i"] for r in per_case], np.int64), attrs("case_index")),
            "frequency_ratio": (g3, np.array([r["ratio"] for r in per_case]), attrs("frequency_ratio")),
            "floquet_exponent": (g3, np.array([r["expo"] for r in per_case]), attrs("floquet_exponent")),
            "stable": (g3, np.array([r["stable"] for r in per_case]), attrs("stable"))}
    data.update({name: (wc, np.array([float(r[name]) for r in per_case]), attrs(name)) for name in _CASE_COLUMNS})
    data.update({"c1": ((), scalars["c1"], attrs("c1")), "r_pr0": ((), nan if rpr0 is None else rpr0, attrs("r_pr0")),
                 "gm": ((), scalars["gm"], attrs("gm")), "natural_omega": ((), scalars["w0"], attrs("natural_omega")),
                 "damping_ratio": ((), law(scalars["Vs"]), attrs("damping_ratio")),
                 "damping_ratio_at_speed": (("ship_speed",), np.array([law(u) for u in grid]),
                                            attrs("damping_ratio_at_speed")),
                 "unstable_band_lower": (wc + ("wave_heading", "band"), band_lo, attrs("unstable_band_lower")),
                 "unstable_band_upper": (wc + ("wave_heading", "band"), band_hi, attrs("unstable_band_upper")),
                 "service_speed": ((), scalars["Vs"], attrs("service_speed"))})
    return xr.Dataset(data, coords={"wave_case": ("wave_case", np.arange(len(cases)), attrs("wave_case")),
                                    "ship_speed": ("ship_speed", grid, attrs("ship_speed")),
                                    "wave_heading": ("wave_heading", np.array(HEADINGS), attrs("wave_heading"))})


def parametric_level2_check1(hull, *, kg, cases, service_speed, zeta, omega_n=None, kxx=None, r_pr0=None,
                             draught=None, n_crests=8, n_speeds=21, rho=1025.0, free_trim=True):
    """Level 2 check 1 of parametric roll over a table of wave cases, with every step reported.

    Parameters
    ----------
    hull : shiproll.hull.Hull
        The hull.
    kg : float
        Height of G above the keel [m].
    cases : WaveCases
        Wave lengths, heights and weights (the guideline's table was not found; pass one).
    service_speed : float
        Highest speed [m/s], >= 0; speeds from 0 to it are checked.
    zeta : float, callable or HullRollModel
        Linear roll damping ratio [1], >= 0: one for every speed, a function of the speed [m/s], or a hull roll
        model (:func:`shiproll.hull.roll_model`) whose damping is taken at each speed evaluated
        (:meth:`~shiproll.hull.rollmodel.HullRollModel.damping_at`, Ikeda's method at that speed).
    omega_n, kxx : float
        Natural roll frequency in calm water [rad/s], or the roll radius of gyration [m] (one of the two; with a
        hull roll model as ``zeta`` and neither given, its ``omega_n``).
    r_pr0 : float, optional
        The standard ``R_PR0``; without it the verdict is undetermined.
    draught : float, optional
        Calm-water draught [m].
    n_crests : int
        Crest positions over each wave length (>= 4).
    n_speeds : int
        Evenly spaced speeds (the tongue centres are added).
    rho : float
        Water density [kg/m^3].
    free_trim : bool
        Balance the trim in the wave as well as the heave.

    Returns
    -------
    CriterionResult
        ``dataset`` over ``wave_case``: ``wave_length``, ``wave_height``, ``case_weight``, ``gm_wave_mean``,
        ``gm_wave_min``, ``gm_wave_max``, ``modulation``, ``modulation_harmonic``, ``natural_omega_wave``,
        ``largest_floquet_exponent``, ``unstable_speed`` (the lower edge of the lowest unstable band) and
        ``unstable_ratio`` (the frequency ratio there), ``case_index``
        (``C_i``); ``unstable_band_lower`` and ``unstable_band_upper`` over ``(wave_case, wave_heading,
        band)`` (the unstable speed intervals, edges by root finding, NaN-padded); ``frequency_ratio``,
        ``floquet_exponent`` and ``stable`` over ``(wave_case, ship_speed, wave_heading)`` on the evenly spaced
        speeds only (NaN below the smallest ratio evaluated), ``damping_ratio_at_speed`` over ``ship_speed``;
        scalars ``c1``, ``r_pr0``, ``gm``, ``natural_omega``, ``damping_ratio`` (at the service speed),
        ``service_speed``.

    Examples
    --------
    >>> from shiproll.hull import Hull
    >>> box = Hull.box(length=40.0, beam=4.0, depth=4.0, n=(4, 2, 2))
    >>> cases = WaveCases([40.0], [0.4], [1.0], source="one case")
    >>> res = parametric_level2_check1(box, kg=1.0, cases=cases, service_speed=5.0, zeta=0.05, kxx=1.6,
    ...                                draught=2.0, n_crests=4, n_speeds=3, r_pr0=0.06)
    >>> res.outcome
    'not vulnerable'
    """
    WaveCases.check(cases)
    kg = finite_float("kg", kg)
    Vs = nonnegative_float("service_speed", service_speed)
    law, damping_how = damping_law(zeta)
    if hasattr(zeta, "damping_at") and omega_n is None and kxx is None:
        omega_n = zeta.omega_n
    rpr0 = None if r_pr0 is None else positive_float("r_pr0", r_pr0)
    nc = count("n_crests", n_crests, minimum=4)
    count("n_speeds", n_speeds, minimum=2)
    k = len(cases)
    grid = np.linspace(0.0, Vs, int(n_speeds))
    calm = {}

    def balanced(i, lam, H):
        xc = crest_positions(hull, float(lam), nc)
        wave = gz_in_waves(hull, wave_length=float(lam), wave_height=float(H), crest_positions=xc,
                           heel_angles=[0.0], draught=draught, kg=kg, rho=rho, free_trim=free_trim)
        if not calm:
            calm["gm"], calm["T"] = float(wave["gm"]), float(wave.attrs["draught"])
            if calm["gm"] <= 0:
                raise ValueError(f"the calm-water GM is {calm['gm']:.4g} m, not positive; lower kg")
            calm["w0"], calm["how"] = natural_frequency(calm["gm"], omega_n=omega_n, kxx=kxx)
        gm = wave["gm_wave"].values
        if not np.all(np.isfinite(gm)):
            raise ValueError(f"wave case {i} (lambda = {lam:g} m, H = {H:g} m): the hull could not be balanced at "
                             "some crest position; check the hull's depth or the case")
        return xc, gm

    per_case = []
    for i, (lam, H) in enumerate(zip(cases.wave_length, cases.wave_height)):
        xc, gm = balanced(i, lam, H)
        per_case.append(_check1_case(i, cases, xc, gm, calm, law, Vs, n_speeds, grid))
    gmc, w0, how, T = calm["gm"], calm["w0"], calm["how"], calm["T"]
    c = np.array([r["c_i"] for r in per_case], np.int64)
    c1 = float(np.sum(cases.weight * c))

    nf = [not_found("level2_ci")]
    outcome, verdict, missing = against_standard("C1", c1, rpr0, "R_PR0")
    missing = ["r_pr0"] if missing else []
    if outcome == VULNERABLE:
        verdict += ": check 2 follows (parametric_level2_check2)"
    steps = [("wave cases", f"{k} ({cases.source})"),
             ("calm-water draught", f"{T:.3f} m"), ("KG", f"{float(kg):.3f} m"),
             ("GM_C (calm water)", f"{gmc:.4f} m"),
             ("omega_n (calm water)", f"{w0:.4f} rad/s, {how}"),
             ("damping ratio zeta", damping_line(law, damping_how, Vs)),
             ("speeds", f"0 to {Vs:.3f} m/s ({Vs / KNOT:.2f} kn), {n_speeds} evenly and the tongue centres; "
                        f"head and following seas; ratios below {MIN_RATIO} not evaluated"),
             ("equation", "phi'' + 2 zeta omega_m phi' + omega_m^2 (1 + h cos(m omega_e t)) phi = 0, "
                          "omega_m = omega_n sqrt(GM_m / GM_C)")]
    steps += [r["line"] for r in per_case]
    steps += [("C1 = sum W_i C_i", f"{c1:.6g}"), ("R_PR0", "not given" if rpr0 is None else f"{rpr0:g} (given)")]
    ds = _check1_dataset(cases, per_case, grid, dict(c1=c1, rpr0=rpr0, gm=gmc, w0=w0, Vs=Vs), law)
    ds.attrs.update(criterion="parametric roll, level 2 check 1", outcome=outcome, kg=float(kg), draught=T,
                    hull=str(hull.name), cases_source=cases.source, free_trim=int(bool(free_trim)))
    return CriterionResult("parametric roll, level 2 check 1", ds, steps, outcome, verdict, nf, missing=missing)
