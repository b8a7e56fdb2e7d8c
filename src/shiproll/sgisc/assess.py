"""Each failure mode assessed in order: level 1, then level 2 where level 1 does not clear the ship.

Parametric roll (levels 1, 2 check 1 and check 2) and the dead-ship condition (level 1: the IS Code weather
criterion in place of the guideline's, which was not found; level 2 from the seaway statistics). The
criteria's values come as arguments or, once for all of them, from a :class:`~.standard.Standard` file; a value
given both ways is refused, and the assessment names the values that were missing in one line.
"""

from __future__ import annotations

import math

from .dead_ship_level2 import dead_ship_level2
from .parametric_level1 import parametric_level1
from .parametric_check2 import parametric_level2_check2
from .parametric_level2 import natural_frequency, parametric_level2_check1
from .result import NOT_VULNERABLE, Assessment
from .standard import LABELS, Standard


def from_standard(standard, name, given, value):
    """``given`` where the standard lacks ``name``, the standard's ``value`` where it is not given; refused where
    both are."""
    if standard is None or not standard.has(name):
        return given
    if given is not None:
        raise ValueError(f"{LABELS[name]} is given both as an argument and in the standard file {standard.path}; "
                         "give it once")
    return value


def _standard(standard):
    if standard is not None and not isinstance(standard, Standard):
        raise TypeError(f"standard must be a shiproll.sgisc.Standard (Standard.from_toml(path)), got "
                        f"{type(standard).__name__}")
    return standard


def assess_parametric_roll(hull, *, kg, service_speed, wave_height=None, zeta=None, omega_n=None, kxx=None,
                           r_pr=None, r_pr0=None, r_pr1=None, cases=None, draught=None, wave_length=None,
                           n_crests=16, n_crests_level2=8, n_speeds=21, rho=1025.0, always_level2=False,
                           roll_limit=None, quadratic_damping=0.0, periods=1000, n_speeds_check2=5, standard=None):
    """Level 1, then level 2 check 1 (where level 1 is not passed, or ``always_level2``), then check 2 (where
    check 1 is not passed, or ``always_level2``) of parametric roll.

    Parameters are those of :func:`~.parametric_level1.parametric_level1` (``wave_height``, ``wave_length``,
    ``r_pr``, ``n_crests``), :func:`~.parametric_level2.parametric_level2_check1` (``cases``, ``zeta``,
    ``omega_n`` or ``kxx``, ``r_pr0``, ``n_crests_level2``, ``n_speeds``) and
    :func:`~.parametric_check2.parametric_level2_check2` (``roll_limit``, ``r_pr1``, ``periods``,
    ``n_speeds_check2``; the roll model is ``RollModel(omega_n, zeta=zeta, quadratic_damping=quadratic_damping)``,
    or the hull roll model given as ``zeta``, with its damping at each speed); ``standard`` (a
    :class:`~.standard.Standard`) supplies ``r_pr``, the level 1 wave, ``r_pr0``, ``r_pr1``, the roll limit and
    the wave cases not given. Level 2 is left out, with a line saying why, where no wave cases are given, and
    check 2 where no roll limit is.

    Returns
    -------
    Assessment
        ``results`` (one :class:`~.result.CriterionResult` per level run), ``not_built`` and one line naming the
        standard's values that were missing.

    Examples
    --------
    >>> from shiproll.hull import Hull
    >>> box = Hull.box(length=40.0, beam=4.0, depth=4.0, n=(4, 2, 2))
    >>> a = assess_parametric_roll(box, kg=1.0, wave_height=0.4, service_speed=5.0, draught=2.0, n_crests=4)
    >>> [r.outcome for r in a.results], a.missing()
    (['undetermined'], ['r_pr', 'level2_cases'])
    """
    std = _standard(standard)
    L = hull.length
    r_pr = from_standard(std, "r_pr", r_pr, std and std.scalar("r_pr"))
    if std is not None and std.has("level1_wave"):
        if wave_height is not None or wave_length is not None:
            raise ValueError(f"the level 1 wave is given both as wave_height / wave_length and in the standard file "
                             f"{std.path}; give it once")
        wave_length = std.scalar("level1_wave", "length_over_L") * L
        wave_height = std.scalar("level1_wave", "height_over_L") * L
    if wave_height is None:
        raise ValueError("level 1 needs its wave: pass wave_height= [m] (and wave_length=), or give level1_wave in "
                         "the standard file")
    r_pr0 = from_standard(std, "r_pr0", r_pr0, std and std.scalar("r_pr0"))
    r_pr1 = from_standard(std, "r_pr1", r_pr1, std and std.scalar("r_pr1"))
    cases = from_standard(std, "level2_cases", cases, std and std.cases())
    roll_limit = from_standard(std, "check2_roll_limit", roll_limit,
                               std and std.has("check2_roll_limit") and math.radians(
                                   std.scalar("check2_roll_limit", "value_deg")))
    out = Assessment(standard=std)
    l1 = parametric_level1(hull, kg=kg, wave_height=wave_height, wave_length=wave_length, service_speed=service_speed,
                           r_pr=r_pr, draught=draught, n_crests=n_crests, rho=rho)
    out.results.append(l1)
    if l1.outcome != NOT_VULNERABLE or always_level2:
        if cases is None:
            out.not_built.append("level 2 check 1 left out: no wave cases")
            out.lacking.append("level2_cases")
        else:
            if zeta is None:
                raise ValueError("level 2 needs the roll damping: pass zeta= (a ratio, e.g. from a decay test, or a "
                                 "hull roll model for its damping at each speed)")
            c1 = parametric_level2_check1(
                hull, kg=kg, cases=cases, service_speed=service_speed, zeta=zeta, omega_n=omega_n, kxx=kxx,
                r_pr0=r_pr0, draught=draught, n_crests=n_crests_level2, n_speeds=n_speeds, rho=rho)
            out.results.append(c1)
            if c1.outcome != NOT_VULNERABLE or always_level2:
                if roll_limit is None:
                    out.not_built.append("level 2 check 2 left out: no roll limit")
                    out.lacking.append("check2_roll_limit")
                else:
                    if hasattr(zeta, "at_speed"):
                        model = zeta
                    else:
                        from ..model import RollModel

                        w0, _ = natural_frequency(float(c1.dataset.gm), omega_n=omega_n, kxx=kxx)
                        model = RollModel(w0, zeta=zeta, quadratic_damping=quadratic_damping)
                    out.results.append(parametric_level2_check2(
                        hull, kg=kg, model=model, cases=cases, service_speed=service_speed, roll_limit=roll_limit,
                        r_pr1=r_pr1, draught=draught, n_crests=max(16, n_crests_level2), n_speeds=n_speeds_check2,
                        periods=periods, rho=rho))
    return out


def assess_dead_ship(hull, *, kg, level1, diagram=None, level2=None, always_level2=False, standard=None):
    """Dead-ship condition: level 1 (the IS Code weather criterion in its place), then level 2 where level 1
    does not clear the ship (or ``always_level2``).

    Parameters
    ----------
    hull : shiproll.hull.Hull
    kg : float
        Height of G above the keel [m].
    level1 : dict
        Keywords of :func:`~.weather.dead_ship_level1` (``lateral_area``, ``wind_lever``, ``theta1`` or
        ``x1, x2, k, s``, ``bilge_keel_area``, ``downflooding_angle``, ``draught``, ...).
    diagram : shiproll.seaway.ScatterDiagram, optional
        The sea states of level 2; without it (nor in the standard) level 2 is left out with a line saying why.
    level2 : dict, optional
        Keywords of :func:`~.dead_ship_level2.dead_ship_level2` (``exposure``, ``realisations``, ``zeta``,
        ``omega_n`` or ``kxx``, ``wind_speed``, ``r_ds0``, ...); the hull, ``kg`` and level 1's ``draught`` are
        passed on, and ``wind_area`` / ``wind_lever`` default to level 1's lateral area and lever. A
        ``roll_model`` key (a roll model with its hull's wave moment, as a roll-model scenario file holds it, or a
        ``HullRollModel``) is simulated instead of the roll model built from the hull's GZ; ``zeta``,
        ``omega_n`` and ``kxx`` then stay out.
    always_level2 : bool
        Run level 2 even where level 1 clears the ship.
    standard : Standard, optional
        Supplies the factor tables of level 1, the scatter diagram and ``R_DS0`` not given.

    Returns
    -------
    Assessment

    Examples
    --------
    >>> import math
    >>> from shiproll.hull import Hull
    >>> box = Hull.box(length=100.0, beam=20.0, depth=12.0, n=(2, 1, 1))
    >>> a = assess_dead_ship(box, kg=6.0, level1=dict(draught=5.0, lateral_area=700.0, wind_lever=9.5,
    ...                                                theta1=math.radians(20.0)))
    >>> [r.outcome for r in a.results]
    ['not vulnerable']
    """
    from .weather import dead_ship_level1

    std = _standard(standard)
    if not isinstance(level1, dict):
        raise TypeError(f"level1 must be a dict of dead_ship_level1 keywords, got {type(level1).__name__}")
    diagram = from_standard(std, "scatter_diagram", diagram, std and std.diagram())
    out = Assessment(standard=std)
    l1 = dead_ship_level1(hull, kg=kg, standard=std, **level1)
    out.results.append(l1)
    if l1.outcome != NOT_VULNERABLE or always_level2:
        if diagram is None:
            out.not_built.append("dead-ship level 2 left out: no scatter diagram")
            out.lacking.append("scatter_diagram")
        else:
            opts = dict(level2 or {})
            if "exposure" not in opts or "realisations" not in opts:
                raise ValueError("dead-ship level 2 needs exposure= [s] and realisations= in level2 (the guideline's "
                                 "exposure was not found)")
            opts["r_ds0"] = from_standard(std, "r_ds0", opts.get("r_ds0"), std and std.scalar("r_ds0"))
            if opts.get("wind_speed") is not None:
                opts.setdefault("wind_area", float(l1.dataset.lateral_area))
                opts.setdefault("wind_lever", float(l1.dataset.wind_lever))
            model = opts.pop("roll_model", None)
            if model is None:
                opts.setdefault("draught", float(l1.dataset.draught))
                out.results.append(dead_ship_level2(hull, diagram, kg=kg, **opts))
            else:
                out.results.append(dead_ship_level2(model, diagram, **opts))
    return out
