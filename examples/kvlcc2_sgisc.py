"""KVLCC2 at full scale through the second-generation intact stability checks, every step printed.

The hull is lofted through the 21 stations of ``tests/data/kvlcc2-hull/sections.csv`` (MIT, see its README),
loaded as in the model tests (KG 18.6 m, KXX 23.2 m, depth 30 m); its roll model is the hull's own
(:func:`shiproll.hull.rollmodel.roll_model`: ``I_dry + A44(omega_n)`` from Capytaine, Ikeda's damping,
``F4`` for the beam seas), its damping taken at each speed evaluated (Ikeda's speed terms; dead ship at
0 kn). The guideline's own waves, tables and standards were not found (:mod:`shiproll.sgisc.guideline`), so
every one of them used here is marked as assumed, and the printout names the standard's values that were
missing once, at its end:

* parametric roll, level 1: a wave as long as the ship and ``H = 0.0167 L`` (assumed for this example, not the guideline's), service
  speed 15.5 kn; no ``R_PR``;
* level 2 checks 1 and 2: the ship's own wave (``lambda = L``, ``H = L / 60``, weight 1, illustrative), a service
  speed of 17 kn, ``R_PR0 = 0.06`` for check 1 and a 25 deg roll limit for check 2 (assumed for this example, not the guideline's); no
  ``R_PR1`` (check 2's standard);
* dead ship, level 1 (the IS Code weather criterion in the guideline's place): a windage of the freeboard
  (30 - 20.8 m) x 320 m and a 40 m x 20 m superstructure, ``theta1 = 20 deg`` (all assumed);
* dead ship, level 2: two by two sea states (Hs 8 and 14 m, Tz 10 and 13 s) with assumed weights, a 30 m/s beam
  wind with Davenport gusts, one hour in each, 20 realisations, failure at 25 deg.

Usage::

    python examples/kvlcc2_sgisc.py     # about two minutes on two cores, the first time (the BEM solves are cached)
"""

from __future__ import annotations

import logging
import math
from pathlib import Path

import numpy as np

import shiproll as sr
from shiproll.hull import Hull
from shiproll.hull.sections import read_sections
from shiproll.hull.rollmodel import roll_model
from shiproll.sgisc import (Assessment, WaveCases, dead_ship_level1, dead_ship_level2, parametric_level1,
                            parametric_level2_check1, parametric_level2_check2)

ROOT = Path(__file__).resolve().parents[1]
TABLE = ROOT / "tests" / "data" / "kvlcc2-hull" / "sections.csv"
L, KG, KXX, DEPTH = 320.0, 18.6, 23.2, 30.0
from shiproll.constants import KNOT  # noqa: E402  (m/s per knot)
FREEBOARD = DEPTH - 20.8
AREA = FREEBOARD * L + 40.0 * 20.0                                  # assumed windage [m^2]
CENTRE = (FREEBOARD * L * FREEBOARD / 2 + 800.0 * (FREEBOARD + 10.0)) / AREA   # above the waterline [m]
DIAGRAM = sr.seaway.ScatterDiagram(hs=[8.0, 14.0], tz=[10.0, 13.0], probability=[[0.4, 0.3], [0.2, 0.1]])  # assumed
WIND = 30.0  # assumed mean beam wind [m/s] in every sea state


def ship():
    """KVLCC2 at full scale from the table's 21 stations, bilge radii included."""
    return Hull.from_sections(read_sections(TABLE, lpp=L), depth=DEPTH, name="KVLCC2")


def run(hull=None, hull_model=None, *, realisations=20, exposure=3600.0):
    """Every criterion for the KVLCC2; returns ``(hull_model, {criterion: CriterionResult})``."""
    hull = ship() if hull is None else hull
    if hull_model is None:
        hull_model = roll_model(hull, kg=KG, kxx=KXX, damping="ikeda")
    model = hull_model.model
    own = WaveCases([L], [L / 60.0], [1.0], source="the ship's own wave (illustrative, not the guideline's)")
    out = {}
    out["level1"] = parametric_level1(hull, kg=KG, wave_height=0.0167 * L, service_speed=15.5 * KNOT)
    out["check1"] = parametric_level2_check1(hull, kg=KG, cases=own, service_speed=17.0 * KNOT, zeta=hull_model,
                                             n_crests=16, r_pr0=0.06)   # the damping at each speed
    out["check2"] = parametric_level2_check2(hull, kg=KG, model=hull_model, cases=own, service_speed=17.0 * KNOT,
                                             roll_limit=math.radians(25.0))
    out["dead1"] = dead_ship_level1(hull, kg=KG, lateral_area=AREA, area_centre_height=CENTRE,
                                    theta1=math.radians(20.0))
    lever = float(out["dead1"].dataset.wind_lever)
    out["dead2"] = dead_ship_level2(hull_model, DIAGRAM, exposure=exposure, realisations=realisations, seed=1,
                                    wind_speed=WIND, wind_area=AREA, wind_lever=lever,
                                    failure_angle=math.radians(25.0), n_components=200)
    return hull_model, out


def text(hull_model, out) -> str:
    """The printout: the roll model, then every report and the values missing, once (what the user guide's SGISC page shows)."""
    m = hull_model.model
    fast = hull_model.damping_at(15.5 * KNOT)
    parts = [f"KVLCC2 roll model from the hull: omega_n {m.omega_n:.4f} rad/s, zeta {m.zeta:.5f}, quadratic damping "
             f"{m.quadratic_damping:.4f} 1/rad at 0 kn (zeta {fast.zeta:.5f}, {fast.a:.4f} 1/rad at 15.5 kn), "
             f"GM {hull_model.gm:.4f} m, I_total {hull_model.total_inertia:.4e} kg m^2"]
    parts.append(Assessment(results=list(out.values())).report())
    return "\n\n".join(parts)


def main() -> int:
    # Capytaine warns that the panels (up to 13 m) are coarse for the shortest waves of the F4 grid (above about
    # 0.8 rad/s, lambda < 100 m); the roll responds near 0.3 rad/s and the seas' energy lies below 0.8 rad/s.
    logging.getLogger("capytaine").setLevel(logging.ERROR)
    print(text(*run()))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
