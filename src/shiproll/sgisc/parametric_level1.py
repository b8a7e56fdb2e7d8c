"""Parametric roll, level 1: the relative swing of GM in a wave as long as the ship.

The ship is balanced (heave and trim free) in a longitudinal regular wave with the crest at positions spread
evenly over one wave length (:func:`shiproll.parametric.gz_in_waves`); from the upright GM in the wave

    Delta GM1 = (GM_max - GM_min) / 2,        ratio = Delta GM1 / GM_C

with ``GM_C`` the calm-water GM; the ship is not vulnerable at level 1 where ``ratio <= R_PR``. The wave, the
exact definition of ``Delta GM1``, the standard ``R_PR`` and the speed condition of the guideline were not
found in the sources available (:mod:`.guideline`): the wave and ``R_PR`` are arguments, and the report says
what was not found.
"""

from __future__ import annotations

import math

import numpy as np

from .._metadata import attrs
from .._validation import count, finite_float, nonnegative_float, positive_float
from ..parametric import gz_in_waves
from .guideline import not_found
from .result import NOT_VULNERABLE, UNDETERMINED, VULNERABLE, CriterionResult

from ..constants import KNOT  # noqa: E402  (re-exported for the reports)


def crest_positions(hull, wave_length, n):
    """``n`` crest positions evenly over one wave length, from the hull's aft end [m]."""
    x0 = float(np.min(hull.triangle_vertices[..., 0]))
    return x0 + np.arange(n) * wave_length / n


def delta_gm(gm_wave):
    """``(GM_max, GM_min, (GM_max - GM_min) / 2)`` of the upright GM over crest positions [m].

    Examples
    --------
    >>> delta_gm([1.0, 1.3, 1.1])
    (1.3, 1.0, 0.15000000000000002)
    """
    gm = np.asarray(gm_wave, float)
    if not np.all(np.isfinite(gm)):
        raise ValueError("the GM in the wave is NaN at some crest position (the hull could not be balanced); "
                         "lower the wave or check the hull's depth")
    hi, lo = float(gm.max()), float(gm.min())
    return hi, lo, 0.5 * (hi - lo)


def parametric_level1(hull, *, kg, wave_height, wave_length=None, service_speed=None, r_pr=None, draught=None,
                      n_crests=16, rho=1025.0, free_trim=True, speed=None):
    """Level 1 vulnerability check of parametric roll, with every step reported.

    Parameters
    ----------
    hull : shiproll.hull.Hull
        The hull (its ``length``, the Lpp where given, is the ship length ``L``).
    kg : float
        Height of G above the keel [m].
    wave_height : float
        Wave height ``H`` [m] (the guideline's value was not found: give it).
    wave_length : float, optional
        Wave length [m]; default the ship length ``L``.
    service_speed : float, optional
        Service speed [m/s], >= 0, reported (the guideline's speed condition was not found); the name checks 1
        and 2 use.
    speed : float, optional
        The old name of ``service_speed``, deprecated (it warns).
    r_pr : float, optional
        The standard ``R_PR`` [1]; without it the verdict is undetermined.
    draught : float, optional
        Calm-water draught [m]; default the hull's.
    n_crests : int
        Crest positions over one wave length (>= 4).
    rho : float
        Water density [kg/m^3].
    free_trim : bool
        Balance the trim in the wave (default) as well as the heave.

    Returns
    -------
    CriterionResult
        ``dataset`` with ``gm_wave`` over ``crest_position``, ``gm``, ``gm_wave_max``, ``gm_wave_min``,
        ``delta_gm``, ``delta_gm_ratio``, ``wave_length``, ``wave_height``, ``r_pr`` (NaN where not given),
        ``service_speed``; ``report()`` prints them.

    Examples
    --------
    >>> from shiproll.hull import Hull
    >>> box = Hull.box(length=40.0, beam=4.0, depth=4.0, n=(4, 2, 2))
    >>> res = parametric_level1(box, kg=1.0, wave_height=0.4, draught=2.0, n_crests=4, r_pr=0.17)
    >>> res.outcome
    'not vulnerable'
    """
    import xarray as xr

    kg = finite_float("kg", kg)
    L = positive_float("ship length", hull.length)
    lam = L if wave_length is None else positive_float("wave_length", wave_length)
    H = nonnegative_float("wave_height", wave_height)
    if speed is not None:
        import warnings

        if service_speed is not None:
            raise TypeError("give service_speed= only (speed= is its old name)")
        warnings.warn("parametric_level1(speed=) is now service_speed=, the name of checks 1 and 2", DeprecationWarning,
                      stacklevel=2)
        service_speed = speed
    U = None if service_speed is None else nonnegative_float("service_speed", service_speed)
    rpr = None if r_pr is None else positive_float("r_pr", r_pr)
    n = count("n_crests", n_crests, minimum=4)
    xc = crest_positions(hull, lam, n)
    wave = gz_in_waves(hull, wave_length=lam, wave_height=H, crest_positions=xc, heel_angles=[0.0],
                       draught=draught, kg=kg, rho=rho, free_trim=free_trim)
    gmc = float(wave["gm"])
    if gmc <= 0:
        raise ValueError(f"the calm-water GM is {gmc:.4g} m, not positive; the ship fails the calm-water criteria "
                         "before parametric roll: lower kg")
    hi, lo, dgm = delta_gm(wave["gm_wave"].values)
    ratio = dgm / gmc

    nf = [not_found("level1_delta_gm"), not_found("level1_simplified"), not_found("level1_speed")]
    missing = []
    if rpr is None:
        missing.append("r_pr")
        outcome, verdict = UNDETERMINED, f"Delta GM1 / GM_C = {ratio:.4f}; no standard R_PR was supplied"
    elif ratio <= rpr:
        outcome, verdict = NOT_VULNERABLE, f"Delta GM1 / GM_C = {ratio:.4f} <= R_PR = {rpr:g}"
    else:
        outcome, verdict = VULNERABLE, (f"Delta GM1 / GM_C = {ratio:.4f} > R_PR = {rpr:g}: assess at level 2")

    steps = [("ship length L", f"{L:.3f} m"),
             ("calm-water draught", f"{float(wave.attrs['draught']):.3f} m"),
             ("KG", f"{float(kg):.3f} m"),
             ("GM_C (calm water)", f"{gmc:.4f} m"),
             ("wave", f"lambda = {lam:.3f} m ({lam / L:.3f} L), H = {H:.4f} m ({H / L:.5f} L)"),
             ("crest positions", f"{n} over one wave length, heave and trim {'free' if free_trim else 'heave only'}"),
             ("GM in the wave", f"min {lo:.4f} m at x_c = {float(xc[int(np.argmin(wave['gm_wave'].values))]):.2f} m, "
                                f"max {hi:.4f} m at x_c = {float(xc[int(np.argmax(wave['gm_wave'].values))]):.2f} m"),
             ("Delta GM1 = (GM_max - GM_min) / 2", f"{dgm:.4f} m"),
             ("Delta GM1 / GM_C", f"{ratio:.5f}"),
             ("R_PR", "not given" if rpr is None else f"{rpr:g} (given)"),
             ("service speed", "not given" if U is None else f"{U:.3f} m/s ({U / KNOT:.2f} kn), not judged")]
    nan = float("nan")
    ds = xr.Dataset(
        {"gm_wave": (("crest_position",), wave["gm_wave"].values, attrs("gm_wave")),
         "gm": ((), gmc, attrs("gm")),
         "gm_wave_max": ((), hi, attrs("gm_wave_max")),
         "gm_wave_min": ((), lo, attrs("gm_wave_min")),
         "delta_gm": ((), dgm, attrs("delta_gm")),
         "delta_gm_ratio": ((), ratio, attrs("delta_gm_ratio")),
         "wave_length": ((), lam, attrs("wave_length")),
         "wave_height": ((), H, attrs("wave_height")),
         "r_pr": ((), nan if rpr is None else rpr, attrs("r_pr")),
         "service_speed": ((), nan if U is None else U, attrs("service_speed"))},
        coords={"crest_position": ("crest_position", xc, attrs("crest_position"))},
    )
    ds.attrs.update(criterion="parametric roll, level 1", outcome=outcome, kg=float(kg),
                    draught=float(wave.attrs["draught"]), hull=str(hull.name), free_trim=int(bool(free_trim)))
    return CriterionResult("parametric roll, level 1", ds, steps, outcome, verdict, nf, missing=missing)
