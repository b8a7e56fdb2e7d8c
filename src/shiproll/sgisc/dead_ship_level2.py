"""Dead-ship condition, level 2: ``C = sum_i W_i C_S,i`` over a wave scatter diagram, from simulated realisations.

Each sea state ``i`` of the diagram (weight ``W_i``, its probability) is simulated by :func:`shiproll.seaway.assess`
(the ship without way in irregular beam seas and beam wind, realisations seeded by the cell); its short-term
index ``C_S,i`` is the counted probability of capsize (or of exceeding ``failure_angle``) within the exposure,
with its Clopper-Pearson interval. The long-term index and its bounds are

    C = sum_i W_i C_S,i,     C_lower = sum_i W_i C_S,i^lower,     C_upper = sum_i W_i C_S,i^upper

(the bounds sums of the sea states' exact intervals: conservative, not a joint interval). Where the wind speed
differs between sea states, the sea states of each speed are run together as one diagram of the same shape
with their probabilities renormalised, so each cell keeps the seed it has in a run of the whole diagram.
The guideline's wind speed per sea state, exposure time, short-term index, scatter diagram and standard
``R_DS0`` were not found (:mod:`.guideline`): they are arguments, and without ``r_ds0`` the verdict is undetermined.
"""

from __future__ import annotations

import math

import numpy as np

from .._metadata import attrs
from .._validation import angle_within, finite_float, positive_float
from .guideline import not_found
from .parametric_level2 import natural_frequency
from .result import NOT_VULNERABLE, VULNERABLE, CriterionResult, against_standard

from ..constants import G
SEARCHED = "MSC.1/Circ.1627 and MSC.1/Circ.1652 (the guideline)"


def dead_ship_roll_model(hull, *, kg, zeta, omega_n=None, kxx=None, draught=None, quadratic_damping=0.0,
                         rho=1025.0):
    """A roll model of the hull without way: its GZ curve (trim free), ``omega_n`` given or ``sqrt(g GM) / kxx``.

    The total inertia follows from ``omega_n^2 = Delta g GM_0 / I_total`` (``GM_0`` the initial slope of the GZ
    table), the linear damping from ``zeta``; waves act through the effective wave slope of
    :class:`shiproll.seaway.DeadShip` (``alpha0``).

    Parameters
    ----------
    hull : shiproll.hull.Hull
    kg : float
        Height of G above the keel [m].
    zeta : float
        Linear roll damping ratio [1].
    omega_n, kxx : float
        Natural roll frequency [rad/s], or the roll radius of gyration [m] (one of the two).
    draught : float, optional
        Upright draught [m]; default the hull's.
    quadratic_damping : float
        ``a`` of ``a phi' |phi'|`` per unit inertia [1/rad].
    rho : float
        Water density [kg/m^3].

    Returns
    -------
    (RollModel, float, list of (str, str))
        The model, the total inertia ``I_total`` [kg m^2] and the report lines.

    Examples
    --------
    >>> from shiproll.hull import Hull
    >>> box = Hull.box(length=40.0, beam=8.0, depth=6.0, n=(2, 1, 1))
    >>> model, inertia, _ = dead_ship_roll_model(box, kg=2.5, zeta=0.05, omega_n=0.8, draught=2.0)
    >>> round(model.omega_n, 6), round(model.zeta, 6)
    (0.8, 0.05)
    """
    from ..model import RollModel
    from ..hull.rollmodel import gz_angles

    kg = finite_float("kg", kg)
    z = finite_float("zeta", zeta)
    if z < 0:
        raise ValueError(f"zeta must be zero or positive, got {z}; pass the linear roll damping ratio")
    hyd = hull.hydrostatics(draught=draught, rho=rho)  # GM below: a negative one is refused, not warned of
    gm, mass, T = float(hyd.km) - kg, float(hyd.displacement), float(hyd.draught)
    if gm <= 0:
        raise ValueError(f"GM = {gm:.4g} m is not positive at KG = {kg:g} m: the upright ship has no roll natural "
                         "frequency; lower KG")
    w0, how = natural_frequency(gm, omega_n=omega_n, kxx=kxx)
    table = hull.gz_table(gz_angles(), draught=T, kg=kg, rho=rho, free_trim=True)
    ang, gz = table.heel_angle.values, table.gz.values.copy()
    gz[0] = 0.0
    from ..model import GZCurve

    gm0 = GZCurve(ang, gz).gm
    inertia = mass * G * gm0 / w0**2
    model = RollModel.from_physical(displacement=mass, inertia=inertia, gz=(ang, gz),
                                    linear_damping=2.0 * z * inertia * w0,
                                    quadratic_damping=positive_float("quadratic_damping", quadratic_damping) * inertia
                                    if quadratic_damping else 0.0, g=G)
    lines = [("roll model", f"the hull's GZ (trim free) at d = {T:.3f} m, KG = {kg:.3f} m; GM {gm:.4f} m"),
             ("omega_n", f"{w0:.4f} rad/s ({how})"), ("zeta", f"{z:g}"),
             ("I_total = Delta g GM_0 / omega_n^2", f"{inertia:.4g} kg m^2"),
             ("angle of vanishing stability", f"{math.degrees(model.vanishing_angle):.2f} deg")]
    return model, inertia, lines


def _wind_speeds(wind_speed, diagram):
    m, n = diagram.shape
    if wind_speed is None:
        return np.zeros((m, n))
    if callable(wind_speed):
        u = np.array([[wind_speed(float(h), float(t)) for t in diagram.tz] for h in diagram.hs], dtype=float)
    else:
        u = np.asarray(wind_speed, dtype=float)
        if u.ndim == 0:
            u = np.full((m, n), float(u))
    if u.shape != (m, n):
        raise ValueError(f"wind_speed has shape {u.shape}, not the scatter diagram's {(m, n)}; give one speed, one per "
                         "sea state, or a function of (hs, tz)")
    if not np.all(np.isfinite(u)) or np.any(u < 0):
        raise ValueError(f"every wind_speed must be finite and zero or positive [m/s], got {u.min():g} .. {u.max():g}")
    return u


def _roll_model_of(ship, inertia, *, kg, zeta, omega_n, kxx, draught, rho):
    """``(ship, inertia, report lines)``: a hull made a roll model on its GZ, a hull roll model taken at 0 kn, a
    roll model as it is."""
    from ..hull import Hull

    if isinstance(ship, Hull):
        if kg is None or zeta is None:
            raise ValueError("a hull needs its loading and damping for a roll model: pass kg= [m], zeta= and "
                             "omega_n= [rad/s] or kxx= [m]")
        if inertia is not None:
            raise ValueError("a hull brings its own total inertia (from omega_n); leave inertia= out")
        return dead_ship_roll_model(ship, kg=kg, zeta=zeta, omega_n=omega_n, kxx=kxx, draught=draught, rho=rho)
    if any(v is not None for v in (kg, zeta, omega_n, kxx, draught)):
        raise ValueError("kg=, zeta=, omega_n=, kxx= and draught= build the roll model of a hull; with a roll model "
                         "given as ship, leave them out")
    if hasattr(ship, "at_speed"):  # a hull roll model: the dead ship has no way, so its damping at zero speed
        ship = ship.at_speed(0.0)
        return ship, inertia, [("damping", f"the hull's at 0 kn (the ship has no way): zeta {ship.model.zeta:.5g}, "
                                           f"quadratic {ship.model.quadratic_damping:.4g} 1/rad")]
    return ship, inertia, []


def _sea_state_runs(ship, diagram, U, speeds, wind_of, failure_angle, options):
    """Counts and event probabilities per sea state, one :func:`shiproll.seaway.assess` per wind speed."""
    from ..seaway import ScatterDiagram, Wind, assess

    names = ("event_count", "realisations_used", "event_probability", "event_probability_lower",
             "event_probability_upper")
    p = diagram.probability
    run = p > 0
    cell = {k: np.full(diagram.shape, np.nan) for k in names}
    for u in speeds:
        mask = run & (U == u)
        sub = np.where(mask, p, 0.0)
        dg = ScatterDiagram(hs=diagram.hs, tz=diagram.tz, probability=sub / sub.sum(), spectrum=diagram.spectrum,
                            gamma=diagram.gamma)
        wind = Wind(speed=u, **wind_of) if u > 0 else None
        ds = assess(ship, dg, wind=wind, angles=None if failure_angle is None else [failure_angle], **options)
        for k in names:
            v = ds[f"capsize_{k}"].values if failure_angle is None else ds[k].values[..., 0]
            cell[k][mask] = v[mask]
    return cell


def _largest_contributions(diagram, U, cell, contrib, top):
    """Report lines of the ``top`` sea states contributing most to C."""
    p, n = diagram.probability, diagram.shape[1]
    cs, lo, hi = cell["event_probability"], cell["event_probability_lower"], cell["event_probability_upper"]
    lines = []
    for flat in np.argsort(-contrib, axis=None, kind="stable"):
        i, j = divmod(int(flat), n)
        if not p[i, j] > 0 or len(lines) >= top:
            continue
        lines.append((f"sea state Hs {diagram.hs[i]:g} m, Tz {diagram.tz[j]:g} s",
                      f"W {p[i, j]:.4g}, U {U[i, j]:g} m/s, C_S {cs[i, j]:.4g} [{lo[i, j]:.3g}, {hi[i, j]:.3g}] "
                      f"({int(cell['event_count'][i, j])} / {int(cell['realisations_used'][i, j])}), "
                      f"W C_S {contrib[i, j]:.4g}"))
    return lines


def _level2_dataset(diagram, U, cell, contrib, index, r0, exposure, fa):
    """The dataset of level 2 over ``(hs, tz)`` with the index, its bounds and the inputs, units on each."""
    import xarray as xr

    C, C_lo, C_hi = index
    hz = ("hs", "tz")
    nan = float("nan")
    data = {"sea_state_probability": (hz, diagram.probability, attrs("sea_state_probability")),
            "sea_state_wind_speed": (hz, U, attrs("sea_state_wind_speed")),
            "event_count": (hz, cell["event_count"], attrs("event_count")),
            "realisations_used": (hz, cell["realisations_used"], attrs("realisations_used")),
            "short_term_index": (hz, cell["event_probability"], attrs("short_term_index")),
            "short_term_index_lower": (hz, cell["event_probability_lower"], attrs("short_term_index_lower")),
            "short_term_index_upper": (hz, cell["event_probability_upper"], attrs("short_term_index_upper")),
            "short_term_contribution": (hz, contrib, attrs("short_term_contribution")),
            "dead_ship_index": ((), C, attrs("dead_ship_index")),
            "dead_ship_index_lower": ((), C_lo, attrs("dead_ship_index_lower")),
            "dead_ship_index_upper": ((), C_hi, attrs("dead_ship_index_upper")),
            "r_ds0": ((), nan if r0 is None else r0, attrs("r_ds0")),
            "exposure_time": ((), exposure, attrs("exposure_time")),
            "failure_angle": ((), nan if fa is None else fa, attrs("failure_angle"))}
    coords = {"hs": ("hs", diagram.hs, attrs("significant_wave_height")),
              "tz": ("tz", diagram.tz, attrs("zero_crossing_period"))}
    return xr.Dataset(data, coords=coords)


def dead_ship_level2(ship, diagram, *, exposure, realisations, seed=0, wind_speed=None, wind_area=None,
                     wind_lever=None, wind_coefficient=1.0, gusts=True, inertia=None, alpha0=1.0,
                     failure_angle=None, r_ds0=None, level=0.95, n_components=None, gust_components=None, top=5,
                     kg=None, zeta=None,
                     omega_n=None, kxx=None, draught=None, rho=1025.0, **run_options):
    """Dead-ship level 2: the long-term index ``C = sum W_i C_S,i`` with its bounds, every step reported.

    Parameters
    ----------
    ship : RollModel, HullRollModel or shiproll.hull.Hull
        The roll model; a hull is turned into one by :func:`dead_ship_roll_model` (then ``kg``, ``zeta`` and
        ``omega_n`` or ``kxx`` are needed, and ``draught``, ``rho`` apply).
    diagram : shiproll.seaway.ScatterDiagram
        Sea states and their weights ``W_i`` (the guideline's diagram was not found).
    exposure : float
        Exposure time in each sea state [s] (the guideline's was not found).
    realisations : int
        Realisations per sea state.
    seed : int
    wind_speed : float, array_like (len(hs), len(tz)) or callable, optional
        Mean beam wind speed [m/s]: one for all sea states, one per sea state, or ``f(hs, tz)``; none: no wind.
    wind_area, wind_lever, wind_coefficient, gusts
        Lateral windage area [m^2], heeling lever [m], moment coefficient and Davenport gusts of
        :class:`shiproll.seaway.Wind`.
    inertia : float, optional
        Total roll inertia [kg m^2] for the wind on a plain ``RollModel`` (a hull or ``HullRollModel`` brings its own).
    alpha0 : float
        Effective wave-slope coefficient (without a hull's F4).
    failure_angle : float, optional
        Roll angle [rad] whose exceedance is the failure; default capsize (the angle of vanishing stability).
    r_ds0 : float, optional
        The standard ``R_DS0``; without it the verdict is undetermined.
    level : float
        Confidence level of the intervals.
    n_components : int, optional
        Wave components per realisation; None: as many as make the roll statistics converge
        (:func:`shiproll.seaway.run`).
    gust_components : int, optional
        Gust components per realisation; None: chosen for the roll (:class:`shiproll.seaway.Wind`).
    top : int
        Sea states listed in the report, largest contribution ``W_i C_S,i`` first.
    run_options
        Passed on to :func:`shiproll.seaway.assess` (``warmup``, ``sample_dt``, ``store`` is refused where the
        wind differs between sea states).

    Returns
    -------
    CriterionResult
        ``dataset`` over ``(hs, tz)``: ``sea_state_probability``, ``sea_state_wind_speed``, ``event_count``,
        ``realisations_used``, ``short_term_index`` with ``_lower`` and ``_upper``, ``short_term_contribution``;
        scalars ``dead_ship_index`` with ``_lower`` and ``_upper``, ``r_ds0``, ``exposure_time``, ``failure_angle``.

    Examples
    --------
    >>> import shiproll as sr
    >>> d = sr.seaway.ScatterDiagram(hs=[1.0, 2.0], tz=[6.0], probability=[[0.7], [0.3]])
    >>> res = dead_ship_level2(sr.RollModel(1.0, zeta=0.1), d, exposure=60.0, realisations=4, n_components=16,
    ...                        failure_angle=0.05)
    >>> res.outcome, res.dataset.short_term_index.dims
    ('undetermined', ('hs', 'tz'))
    """
    from ..seaway import ScatterDiagram
    from ..seaway.scatter import long_term

    if not isinstance(diagram, ScatterDiagram):
        raise TypeError(f"diagram must be a shiproll.seaway.ScatterDiagram, got {type(diagram).__name__}")
    ship, inertia, model_lines = _roll_model_of(ship, inertia, kg=kg, zeta=zeta, omega_n=omega_n, kxx=kxx,
                                                draught=draught, rho=rho)
    r0 = None if r_ds0 is None else positive_float("r_ds0", r_ds0)
    fa = None if failure_angle is None else angle_within("failure_angle", failure_angle, math.pi)
    if wind_speed is None and (wind_area is not None or wind_lever is not None):
        raise ValueError("wind_area and wind_lever need wind_speed= [m/s] (one, one per sea state, or a function "
                         "of hs and tz); the guideline's was not found")
    U = _wind_speeds(wind_speed, diagram)
    p = diagram.probability
    run = p > 0
    speeds = sorted(set(U[run].tolist()))
    if len(speeds) > 1 and run_options.get("store") is not None:
        raise ValueError("store= keeps one run of one diagram; with a wind speed that differs between sea states "
                         "leave it out")
    m, n = diagram.shape
    wind_of = dict(area=wind_area, lever=wind_lever, drag_coefficient=wind_coefficient, gusts=gusts,
                   n_components=gust_components)
    cell = _sea_state_runs(ship, diagram, U, speeds, wind_of, fa, dict(
        exposure=exposure, realisations=realisations, seed=seed, alpha0=alpha0, inertia=inertia,
        n_components=n_components, level=level, **run_options))
    cs, lo, hi = cell["event_probability"], cell["event_probability_lower"], cell["event_probability_upper"]
    contrib = np.where(run, p * np.where(np.isfinite(cs), cs, 0.0), 0.0)
    C, C_lo, C_hi = (float(v) for v in long_term({"c": cs, "lo": lo, "hi": hi}, p).values())

    event = "capsize (the angle of vanishing stability)" if fa is None else f"|roll| >= {math.degrees(fa):.2f} deg"
    nf = [not_found("dead_ship_level2_exposure"), not_found("dead_ship_level2_index")]
    if wind_speed is None or np.any(U[run] > 0):
        nf.append(not_found("dead_ship_level2_wind"))
    band = f"[{C_lo:.4g}, {C_hi:.4g}]"
    pct = f"{100 * level:g} %"
    outcome, verdict, missing = against_standard("C", C, r0, "R_DS0")
    missing = ["r_ds0"] if missing else []
    unsettled = ((outcome == NOT_VULNERABLE and C_hi > r0) or (outcome == VULNERABLE and C_lo <= r0))
    verdict += f" ({pct} bounds {band}" + ("; the bounds straddle R_DS0: more realisations would settle it)"
                                            if unsettled else ")")

    steps = list(model_lines)
    from ..waves import ModelWithWaveMoment

    table = isinstance(ship, ModelWithWaveMoment)
    hull_f4 = hasattr(ship, "excitation_moment") or table
    steps.append(("wave roll moment", f"the hull's F4 / I_total ({'scenario table' if table else 'BEM'})" if hull_f4 else
                  f"effective wave slope, alpha0 = {float(alpha0):g} (no hull F4)"))
    steps += [("sea states", f"{int(run.sum())} of {m} x {n} with W_i > 0 ({diagram.spectrum} spectrum)"),
              ("exposure", f"{float(exposure):g} s per sea state ({float(exposure) / 3600.0:.3g} h)"),
              ("realisations", f"{int(realisations)} per sea state, seed {int(seed)}"),
              ("failure event", event),
              ("wind", "none" if not np.any(U[run] > 0) else
               (f"{speeds[0]:g} m/s in every sea state" if len(speeds) == 1 else
                f"{min(speeds):g} .. {max(speeds):g} m/s over the sea states") + f", A = {float(wind_area):g} m^2, "
               f"Z = {float(wind_lever):g} m, C_m = {float(wind_coefficient):g}, "
               f"{'Davenport gusts' if gusts else 'steady'}"),
              ("C_S,i", f"counted probability k / n within the exposure, {pct} Clopper-Pearson bounds")]
    steps += _largest_contributions(diagram, U, cell, contrib, int(top))
    steps += [("C = sum W_i C_S,i", f"{C:.6g}"), (f"bounds ({pct}, sums of the sea states')", band),
              ("R_DS0", "not given" if r0 is None else f"{r0:g} (given)")]
    ds = _level2_dataset(diagram, U, cell, contrib, (C, C_lo, C_hi), r0, float(exposure), fa)
    ds.attrs.update(criterion="dead-ship condition, level 2", outcome=outcome, realisations=int(realisations),
                    seed=int(seed), confidence_level=float(level), spectrum=diagram.spectrum, gamma=diagram.gamma,
                    n_components="converged" if n_components is None else int(n_components),
                    gust_components="converged" if gust_components is None else int(gust_components), event=event)
    return CriterionResult("dead-ship condition, level 2", ds, steps, outcome, verdict, nf, searched=SEARCHED,
                           missing=missing)
