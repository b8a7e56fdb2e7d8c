"""Uncertainty bands: each assumption of the study changed in turn, the excitation calibrated again.

A variant changes one thing - the restitution (0.73 with its scatter, the measured velocity law), the
component besides the principal wave (the reflected one, the tank's 4.4 rad/s mode), the natural frequency
(4.2 rad/s from the free-vibration test against 4.83 rad/s from the measured GM, weight and inertia), the
reading of the damping coefficients - and the level and mean of the excitation are calibrated again to the
free envelope, so every variant meets the free roll. What is compared is what the barrier cases do at that
level: the band of one impact per period at -10 deg (:func:`~.maps.band_edges`) against the calibrated level,
and whether -40 deg has any level with one impact per period.

The restoring shape is a separate family of variants (:data:`SHAPES`): the paper fixes the curve only by its
slope at the upright and its zero at 82 deg; a fuller curve through the same zero is a **hypothesis** that
needs a measured restoring curve, never the reproduction, and choosing the shape that fits would be tuning.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from . import paper
from .envelope import calibrate
from .maps import band_edges, map_row, outcome_maps

__all__ = ["Variant", "SHAPES", "variants", "run_variant"]

#: restoring shapes of :func:`~.paper.restoring_shape` tried as a hypothesis (besides the paper's)
SHAPES = (0.0, 0.5, 1.0)


@dataclass(frozen=True)
class Variant:
    """One changed assumption: its group, label, model, family and restitution laws (several: seeds)."""

    group: str
    label: str
    model: object = field(repr=False)
    family: str = "single"
    laws: tuple = (paper.RESTITUTION,)
    hypothesis: bool = False


def variants(shapes=SHAPES, seeds=(0, 1, 2, 3, 4)) -> list[Variant]:
    """Every variant of the study, the reference first, the restoring-shape hypotheses last.

    Examples
    --------
    >>> from shiproll.tank_study.bands import variants
    >>> v = variants()
    >>> v[0].label, sum(x.hypothesis for x in v)
    ("the paper's coefficients, single frequency, e = 0.73", 3)
    """
    ref = paper.paper_model()
    out = [Variant("reference", "the paper's coefficients, single frequency, e = 0.73", ref)]
    for label, laws in paper.restitution_laws(seeds).items():
        if label != "e = 0.73":
            out.append(Variant("restitution", label, ref, laws=tuple(laws)))
    out.append(Variant("second component", "with the reflected component 0.4 rad/s above", ref, family="calibrated"))
    out.append(Variant("second component", "with the tank's 4.4 rad/s mode", ref, family="sloshing"))
    out.append(Variant("natural frequency", "omega_n = 4.83 rad/s (static: GM, weight, inertia)",
                       paper.paper_model(paper.OMEGA_N_STATIC)))
    for reading in list(paper.DAMPING_READINGS)[1:]:
        out.append(Variant("damping", f"damping read as {reading}", paper.paper_model(damping=reading)))
    for s in shapes:
        out.append(Variant("restoring shape (hypothesis)", f"restoring shape {s:g} through the 82 deg zero",
                           paper.paper_model(shape=s), hypothesis=True))
    return out


def run_variant(v: Variant, motor_speed=2.4, *, step=0.5, refine=16, top=1.6) -> dict:
    """Calibrate the variant to the free envelope and map its barrier cases up to ``top`` times that level.

    Returns
    -------
    dict
        ``variant``, ``fit`` (:class:`~.envelope.EnvelopeFit`), per law ``edges`` at -10 deg (list of
        :func:`~.maps.band_edges`), ``band_40`` (whether any level has one impact per period at -40 deg without
        capsize), ``at_envelope`` per barrier angle (capsized, impacts per period, peak [rad]).

    Examples
    --------
    >>> from shiproll.tank_study.bands import run_variant, variants
    >>> r = run_variant(variants()[0], step=2.0, refine=2)     # doctest: +SKIP
    """
    fit = calibrate(v.model, v.family, motor_speed)
    ratio = fit.constant / fit.level
    levels = np.union1d(np.arange(step, top * fit.level + 1e-9, step), [fit.level])
    b10, b40 = math.radians(-10.0), math.radians(-40.0)
    rows = []
    for law in v.laws:
        ds = outcome_maps(v.model, v.family, motor_speed, levels, restitution=law, constant_ratio=ratio, initial=False)
        k = int(np.argmin(np.abs(levels - fit.level)))
        at = {}
        for b in paper.BARRIER_ANGLES:
            r = map_row(ds, b)
            at[round(math.degrees(b))] = (bool(r.capsized[k]), float(r.impacts_per_period[k]), float(r.peak_angle[k]))
        r40 = map_row(ds, b40)
        one = (~r40.capsized.values) & (np.abs(r40.impacts_per_period.values - 1.0) < 0.05)
        rows.append({"edges": band_edges(v.model, v.family, motor_speed, b10, ds, restitution=law,
                                         constant_ratio=ratio, refine=refine),
                     "impact_levels_40": levels[one].tolist(), "at_envelope": at})
    return {"variant": v, "fit": fit, "laws": rows, "step": step}
