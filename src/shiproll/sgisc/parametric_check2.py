"""Parametric roll, level 2 check 2: the weighted share of wave cases in which the roll grows past a limit.

Where check 1 asks whether the upright roll is unstable (a linear question, :mod:`.parametric_level2`),
check 2 asks how far the roll goes. For each wave case ``i`` the hull is balanced in the wave at crest
positions over one wave length and heel angles up to ``max_heel`` (:func:`shiproll.parametric.gz_in_waves`);
the nonlinear roll equation with that restoring, the crest running along the ship at the encounter frequency,

    phi'' + 2 zeta omega_n phi' + a phi'|phi'| + b3 phi'^3 + (omega_n^2 / GM_C) GZ(phi, x_c(t)) = 0,

is run from a small heel (:func:`shiproll.parametric.simulate_parametric`) at speeds from 0 to the service
speed (and where the encounter frequency is once or twice ``omega_m``, the natural frequency with the
mean GM in the wave), in head and following seas;
``phi_max,i`` is the largest steady amplitude over them (a roll that leaves
the table's heel range counts as ``max_heel``), and

    C_i = 1 where phi_max,i > roll_limit, else 0;     C2 = sum_i W_i C_i,   not vulnerable where C2 <= R_PR1,

R_PR1 the standard of check 2 (check 1 has its own, R_PR0). A hull roll model brings its damping at each
speed run (:meth:`~shiproll.hull.rollmodel.HullRollModel.damping_at`, Ikeda's speed terms).

The guideline's check 2 (its sea states and weights, the regular waves equivalent to them, its speeds and
headings, initial heel, roll limit and standard) was not found in the sources available (:mod:`.guideline`):
the cases, the limit and the standard are arguments, and the report says so. This is the package's rule.
"""

from __future__ import annotations

import math

import numpy as np

from .._metadata import attrs
from .._validation import count, finite_float, nonnegative_float, positive_float
from ..parametric import (encounter_frequency, gm_modulation, gz_in_waves, simulate_parametric,
                          wave_frequency)
from .guideline import not_found
from ..parametric.encounter import floquet_points, tongue_speeds
from .mathieu_case import HEADINGS, MIN_RATIO
from .parametric_level1 import KNOT, crest_positions
from .result import UNDETERMINED, CriterionResult, against_standard
from .wave_cases import WaveCases

from ..constants import G


def encounter(omega, speed, heading, g=G):
    """``(omega_e, crests_forward)`` of a longitudinal wave: 0 following, ``pi`` head seas.

    Examples
    --------
    >>> w, fwd = encounter(0.5, 2.0, 0.0)    # following waves faster than the ship: the crests overtake it
    >>> round(w, 4), fwd
    (0.449, True)
    """
    signed = float(encounter_frequency(omega, speed, heading, g))
    return abs(signed), bool(math.cos(heading) > 0.0 and signed > 0.0)


def damping_words(model_at, by_speed, service_speed) -> str:
    """The damping a report of check 2 prints: the model's, or the hull's at 0 kn and at the service speed."""
    def one(m):
        return (f"zeta {m.zeta:g}, quadratic {m.quadratic_damping:g} 1/rad, cubic {m.cubic_damping:g} s/rad^2")

    if not by_speed:
        return one(model_at(0.0))
    return (f"the hull's, Ikeda's method at each speed run: {one(model_at(0.0))} at 0 kn; "
            f"{one(model_at(service_speed))} at {service_speed / KNOT:.2f} kn")


def still_growing(run, periods, window=20) -> bool:
    """The roll amplitude of a :func:`~shiproll.parametric.simulate_parametric` run grew by more than 1 % from the
    first to the second half of its last ``window`` encounter periods."""
    te = float(run.attrs["encounter_period"])
    t = run.time.values
    x = np.abs(run.roll_angle.values)
    first = (t >= (periods - window) * te * (1 - 1e-12)) & (t < (periods - window / 2) * te)
    second = t >= (periods - window / 2) * te
    return bool(x[second].max() > 1.01 * x[first].max())


def _balanced_waves(hull, cases, heels, nc, *, draught, kg, rho):
    """Each case's GZ table in the wave and its linear swing ``(GM_m, h, harmonic)`` (None where the mean GM in
    the wave is not positive); the calm-water GM and draught."""
    waves = []
    gmc = T = None
    for i, (lam, H) in enumerate(zip(cases.wave_length, cases.wave_height)):
        xc = crest_positions(hull, float(lam), nc)
        wave = gz_in_waves(hull, wave_length=float(lam), wave_height=float(H), crest_positions=xc,
                           heel_angles=heels, draught=draught, kg=kg, rho=rho)
        if gmc is None:
            gmc, T = float(wave["gm"]), float(wave.attrs["draught"])
            if gmc <= 0:
                raise ValueError(f"the calm-water GM is {gmc:.4g} m, not positive; lower kg")
        if not np.all(np.isfinite(wave["gz_wave"].values)):
            raise ValueError(f"wave case {i} (lambda = {lam:g} m, H = {H:g} m): the hull could not be balanced at "
                             "some crest position and heel; lower max_heel or check the hull's depth")
        try:  # the linearised roll of the case, as check 1 reads it: mean GM, its swing and harmonic
            swing = gm_modulation(wave["gm_wave"].values, xc, float(lam))
        except ValueError:  # the mean GM in the wave is not positive: unstable upright everywhere
            swing = None
        waves.append((xc, wave, swing))
    return waves, gmc, T


def _check2_speeds(cases, waves, w0, gmc, Vs, ns):
    """Evenly spaced speeds and those of the principal tongues of each case, sorted [m/s]."""
    speeds = set(np.linspace(0.0, Vs, ns).tolist())
    for lam, (_, _, swing) in zip(cases.wave_length, waves):
        w_m = w0 if swing is None else w0 * math.sqrt(swing[0] / gmc)
        for target in (2.0 * w_m, w_m):  # the principal tongue of a GM swinging once and twice per encounter
            speeds.update(tongue_speeds(wave_frequency(float(lam), G), target, Vs, G))
    return np.array(sorted(speeds))


def _run_case(balanced, lam, model_at, U, mu, w0, gmc, phi0, n_per, top):
    """One wave case over speeds and headings: steady amplitude, capsize, still growing, Floquet stability of the
    upright and the encounter frequency, each of shape ``(speeds, headings)``."""
    xc, wave, swing = balanced
    shape = (U.size, mu.size)
    amp, stable, we_all = np.full(shape, np.nan), np.full(shape, np.nan), np.full(shape, np.nan)
    cap, grow = np.zeros(shape, np.int64), np.zeros(shape, np.int64)
    omega = wave_frequency(lam, G)
    if swing is not None:
        gm_m, h, harmonic = swing
        w_m = w0 * math.sqrt(gm_m / gmc)
    for a, u in enumerate(U):
        mdl = model_at(u)
        for b, m in enumerate(mu):
            we, fwd = encounter(omega, float(u), float(m))
            we_all[a, b] = we
            if we * 1.0 / w0 < MIN_RATIO:  # the ship nearly rides with the wave
                continue
            run = simulate_parametric(mdl, wave, we, crests_forward=fwd, y0=(phi0, 0.0), periods=n_per,
                                      crest0=float(xc[0]))
            cap[a, b] = int(run.capsized)
            amp[a, b] = top if run.capsized else float(run.roll_amplitude)
            if swing is None:  # does the upright grow at all at this point?
                stable[a, b] = 0.0
            else:
                stable[a, b] = float(floquet_points(harmonic * we / w_m, h, mdl.zeta)[1])
            grow[a, b] = int(not run.capsized and stable[a, b] == 0.0 and still_growing(run, n_per))
    return amp, cap, grow, stable, we_all


def _case_line(i, cases, worst, amp, cap, U, mu, c_i):
    """The report's line of one case: its largest steady roll and where."""
    at = np.unravel_index(int(np.nanargmax(np.where(np.isfinite(amp), amp, -1.0))), amp.shape)
    where = (f"at {U[at[0]] / KNOT:.2f} kn, {'head' if mu[at[1]] > 1 else 'following'} seas"
             + (" (capsized: left the table)" if cap[at] else ""))
    return (f"case {i}", f"lambda {cases.wave_length[i]:.2f} m, H {cases.wave_height[i]:.3f} m, W {cases.weight[i]:.6g}: "
                         f"largest steady roll {math.degrees(worst):.2f} deg {where}"
                         + ("" if c_i is None else f", C_i = {c_i}"))


def _check2_verdict(cases, c, limit, rpr1, open_cases):
    """``(C2, outcome, verdict, missing)`` of check 2."""
    if limit is None:
        return math.nan, UNDETERMINED, "no roll limit was supplied", ["check2_roll_limit"]
    c2 = float(np.sum(cases.weight * c))
    outcome, verdict, missing = against_standard("C2", c2, rpr1, "R_PR1")
    missing = ["r_pr1"] if missing else []
    if open_cases and outcome != "vulnerable":
        outcome, verdict = UNDETERMINED, (f"C2 = {c2:.6g} counts only the settled cases; the roll of case(s) "
                                          f"{', '.join(map(str, open_cases))} still grows: run longer (periods=)")
    return c2, outcome, verdict, missing


def _check2_dataset(cases, U, mu, grid, scalars, model_at):
    """The dataset of check 2 with units on every variable."""
    import xarray as xr

    nan = math.nan
    wc = ("wave_case",)
    grid3 = wc + ("ship_speed", "wave_heading")
    limit, rpr1 = scalars["limit"], scalars["rpr1"]
    data = {"wave_length": (wc, cases.wave_length, attrs("wave_length")),
            "wave_height": (wc, cases.wave_height, attrs("wave_height")),
            "case_weight": (wc, cases.weight, attrs("case_weight")),
            "max_roll_amplitude": (wc, grid["worst"], attrs("max_roll_amplitude")),
            "case_index": (wc, grid["c"], attrs("case_index")),
            "encounter_omega": (grid3, grid["we"], attrs("encounter_omega")),
            "roll_amplitude": (grid3, grid["amp"], attrs("roll_amplitude")),
            "capsized": (grid3, grid["cap"], attrs("capsized")),
            "still_growing": (grid3, grid["grow"], attrs("still_growing")),
            "stable": (grid3, grid["stable"], attrs("stable")),
            "c2": ((), scalars["c2"], attrs("c2")),
            "roll_limit": ((), nan if limit is None else limit, attrs("roll_limit")),
            "r_pr1": ((), nan if rpr1 is None else rpr1, attrs("r_pr1")),
            "gm": ((), scalars["gm"], attrs("gm")), "natural_omega": ((), scalars["w0"], attrs("natural_omega")),
            "damping_ratio": ((), float(model_at(scalars["Vs"]).zeta), attrs("damping_ratio")),
            "damping_ratio_at_speed": (("ship_speed",), np.array([model_at(u).zeta for u in U]),
                                       attrs("damping_ratio_at_speed")),
            "quadratic_damping_at_speed": (("ship_speed",), np.array([model_at(u).quadratic_damping for u in U]),
                                           attrs("quadratic_damping_at_speed")),
            "service_speed": ((), scalars["Vs"], attrs("service_speed"))}
    return xr.Dataset(data, coords={"wave_case": ("wave_case", np.arange(len(cases)), attrs("wave_case")),
                                    "ship_speed": ("ship_speed", U, attrs("ship_speed")),
                                    "wave_heading": ("wave_heading", mu, attrs("wave_heading"))})


def parametric_level2_check2(hull, *, kg, model, cases, service_speed, roll_limit=None, r_pr1=None,
                             draught=None, max_heel=math.radians(50.0), n_heels=11, n_crests=16, n_speeds=5,
                             initial_heel=math.radians(1.0), periods=1000, rho=1025.0):
    """Level 2 check 2 of parametric roll over a table of wave cases, with every step reported.

    Parameters
    ----------
    hull : shiproll.hull.Hull
        The hull.
    kg : float
        Height of G above the keel [m].
    model : RollModel or HullRollModel
        Gives the calm-water ``omega_n`` [rad/s] and the damping (``zeta``, ``quadratic_damping``,
        ``cubic_damping``); its restoring is replaced by the hull's in the wave. A hull roll model
        (:func:`shiproll.hull.roll_model`) gives the damping at each speed run (Ikeda's method at that speed).
    cases : WaveCases
        Wave lengths, heights and weights (the guideline's were not found; pass them).
    service_speed : float
        Highest speed [m/s], >= 0; speeds from 0 to it are run.
    roll_limit : float, optional
        Roll amplitude [rad] above which a case counts (``C_i = 1``); without it ``C2`` is undetermined.
    r_pr1 : float, optional
        The standard ``R_PR1`` of check 2; without it the verdict is undetermined.
    draught : float, optional
        Calm-water draught [m].
    max_heel : float
        Largest heel [rad] of the GZ table in the wave; a roll past it counts as capsized.
    n_heels, n_crests : int
        Heel angles from 0 to ``max_heel`` (>= 4) and crest positions over one wave length (>= 4).
    n_speeds : int
        Evenly spaced speeds (>= 2); the speeds where the encounter frequency is once or twice the natural one
        are added.
    initial_heel : float
        Heel [rad] the roll starts from, at rest.
    periods : int
        Encounter periods run per speed and heading (the last 20 give the steady amplitude).
    rho : float
        Water density [kg/m^3].

    Returns
    -------
    CriterionResult
        ``dataset`` over ``wave_case``: ``wave_length``, ``wave_height``, ``case_weight``, ``max_roll_amplitude``,
        ``case_index``; over ``(wave_case, ship_speed, wave_heading)``: ``encounter_omega``, ``roll_amplitude``
        (NaN below the frequency ratio 0.25, not run), ``capsized``, ``stable`` (of the upright, Floquet) and
        ``still_growing``; scalars ``c2``, ``roll_limit``,
        ``r_pr1``, ``gm``, ``natural_omega``, ``damping_ratio`` (at the service speed), ``service_speed``; over
        ``ship_speed``: ``damping_ratio_at_speed``, ``quadratic_damping_at_speed``.

    Examples
    --------
    >>> import shiproll as sr
    >>> from shiproll.hull import Hull
    >>> box = Hull.box(length=40.0, beam=4.0, depth=4.0, n=(4, 2, 2))
    >>> cases = WaveCases([40.0], [0.4], [1.0], source="one case")
    >>> res = parametric_level2_check2(box, kg=1.0, model=sr.RollModel(0.8, zeta=0.05), cases=cases,
    ...                                service_speed=2.0, roll_limit=math.radians(25), r_pr1=0.025, draught=2.0,
    ...                                n_crests=4, n_heels=4, n_speeds=2, periods=40)
    >>> res.outcome
    'not vulnerable'
    """
    WaveCases.check(cases)
    kg = finite_float("kg", kg)
    Vs = nonnegative_float("service_speed", service_speed)
    limit = None if roll_limit is None else positive_float("roll_limit", roll_limit)
    rpr1 = None if r_pr1 is None else positive_float("r_pr1", r_pr1)
    top = positive_float("max_heel", max_heel)
    if top >= math.pi / 2:
        raise ValueError(f"max_heel = {math.degrees(top):.4g} deg must stay below 90 deg (the GZ table in the wave "
                         "is fitted by odd powers of the heel)")
    phi0 = nonnegative_float("initial_heel", initial_heel)
    if not phi0 < top:
        raise ValueError(f"initial_heel = {math.degrees(phi0):.4g} deg must be below max_heel = "
                         f"{math.degrees(top):.4g} deg")
    nh = count("n_heels", n_heels, minimum=4)
    nc = count("n_crests", n_crests, minimum=4)
    ns = count("n_speeds", n_speeds, minimum=2)
    n_per = count("periods", periods, minimum=40)
    w0 = positive_float("model.omega_n", getattr(model, "omega_n", None))
    by_speed = hasattr(model, "at_speed")

    def model_at(u):
        return model.at_speed(float(u)).model if by_speed else model

    k = len(cases)
    waves, gmc, T = _balanced_waves(hull, cases, np.linspace(0.0, top, nh), nc, draught=draught, kg=kg, rho=rho)
    U = _check2_speeds(cases, waves, w0, gmc, Vs, ns)
    mu = np.array(HEADINGS)
    runs = [_run_case(waves[i], float(lam), model_at, U, mu, w0, gmc, phi0, n_per, top)
            for i, lam in enumerate(cases.wave_length)]
    amp, cap, grow, stable, we_all = (np.array([r[j] for r in runs]) for j in range(5))
    worst = np.array([float(np.nanmax(a)) if np.isfinite(a).any() else 0.0 for a in amp])
    c = (worst > limit).astype(np.int64) if limit is not None else np.zeros(k, np.int64)
    lines = [_case_line(i, cases, worst[i], amp[i], cap[i], U, mu, None if limit is None else c[i]) for i in range(k)]
    open_cases = [i for i in range(k) if c[i] == 0 and np.any(grow[i] & (np.nan_to_num(amp[i]) <= (limit or top)))]
    if open_cases:
        j = open_cases[0]
        at = np.argwhere(grow[j])[0]
        lines.append(("still growing", f"case(s) {', '.join(map(str, open_cases))}: the roll still grows over the last "
                                       f"10 of {n_per} encounter periods (case {j} at {U[at[0]] / KNOT:.2f} kn, "
                                       f"{'head' if mu[at[1]] > 1 else 'following'} seas); its C_i is open"))
    c2, outcome, verdict, missing = _check2_verdict(cases, c, limit, rpr1, open_cases)
    steps = [("wave cases", f"{k} ({cases.source})"), ("calm-water draught", f"{T:.3f} m"),
             ("KG", f"{kg:.3f} m"), ("GM_C (calm water)", f"{gmc:.4f} m"),
             ("omega_n (calm water)", f"{w0:.4f} rad/s"),
             ("damping", damping_words(model_at, by_speed, Vs)),
             ("GZ in the wave", f"{nc} crest positions x {nh} heels from 0 to {math.degrees(top):.1f} deg, free heave "
                                "and trim, fitted by odd powers of the heel to degree 9 and harmonics of the crest phase"),
             ("speeds", f"0 to {Vs:.3f} m/s ({Vs / KNOT:.2f} kn), {ns} evenly and where omega_e = omega_m or 2 omega_m (omega_m: with the mean GM in the wave); head and "
                        f"following seas; ratios omega_e / omega_n below {MIN_RATIO} not run"),
             ("run", f"from {math.degrees(phi0):.2f} deg at rest, {n_per} encounter periods, amplitude over the last 20")]
    steps += lines
    steps += [("roll limit", "not given" if limit is None else f"{math.degrees(limit):.2f} deg (given)"),
              ("C2 = sum W_i C_i", "undetermined" if limit is None else f"{c2:.6g}"),
              ("R_PR1", "not given" if rpr1 is None else f"{rpr1:g} (given)")]
    ds = _check2_dataset(cases, U, mu, dict(worst=worst, c=c, we=we_all, amp=amp, cap=cap, grow=grow, stable=stable),
                         dict(c2=c2, limit=limit, rpr1=rpr1, gm=gmc, w0=w0, Vs=Vs), model_at)
    ds.attrs.update(criterion="parametric roll, level 2 check 2", outcome=outcome, kg=kg, draught=T,
                    hull=str(hull.name), cases_source=cases.source)
    nf = [not_found("check2_rule")]
    return CriterionResult("parametric roll, level 2 check 2", ds, steps, outcome, verdict, nf, missing=missing)
