"""KVLCC2 at model scale (1:68): the roll model from the section table and the loading condition alone.

The hull is lofted through the 21 stations of ``tests/data/kvlcc2-hull/sections.csv`` (MIT, see its README),
scaled to the model; the loading condition is the one of the model tests (KG 18.6 m, KXX 23.2 m full scale,
fresh water). The deck is put at the published KVLCC2 depth of 30 m (it only matters for large-angle GZ).
The natural frequency then comes from ``I_dry + A44(omega_n)`` (Capytaine, with a lid) and the GZ slope,
and is compared with the frequency identified from the measured decay of run 21337.

Usage::

    python examples/kvlcc2_from_hull.py [--n-girth 12] [--plot FIGURE.png]

With ``shiproll.hull.damping`` installed the damping is Ikeda's (printed by component at 5 degrees); without
it, the BEM wave damping alone (far too little for a real ship: the viscous parts are missing).
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import numpy as np

import shiproll as sr
from shiproll.hull import Hull, froude_scale
from shiproll.hull.sections import read_sections
from shiproll.hull.rollmodel import roll_model
from shiproll.io import read_record

ROOT = Path(__file__).resolve().parents[1]
TABLE = ROOT / "tests" / "data" / "kvlcc2-hull" / "sections.csv"
FULL_RECORD = ROOT.parent / "shared" / "data" / "kvlcc2-roll-decay" / "model_test_21337.csv"
SUBSET = ROOT / "tests" / "data" / "kvlcc2" / "model_test_21337_roll_24-44s.csv"
LAMBDA = 68.0
KG, KXX, DEPTH, GM_README, VOLUME_README = 18.6, 23.2, 30.0, 5.73, 312653.0


def model_hull(n_girth=12):
    """The model hull (1:68) from the table's 21 stations, bilge radii included; Ikeda's damping is computed on
    these stations whatever ``n_girth`` (the panels of the BEM)."""
    table = read_sections(TABLE, lpp=320.0).scaled(1.0 / LAMBDA)
    return Hull.from_sections(table, depth=DEPTH / LAMBDA, n_girth=n_girth, name="KVLCC2 model 1:68")


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n-girth", type=int, default=12, help="panels per half-section below the waterline")
    parser.add_argument("--plot", type=Path, default=None, help="write GZ and the decay overlay here")
    args = parser.parse_args(argv)
    hull = model_hull(args.n_girth)
    try:
        import shiproll.hull.damping  # noqa: F401

        damping = "ikeda"
    except ModuleNotFoundError:
        damping = "bem"
    r = roll_model(hull, kg=KG / LAMBDA, kxx=KXX / LAMBDA, damping=damping, rho=1000.0, progress=True)
    record = FULL_RECORD if FULL_RECORD.is_file() else SUBSET
    ds = read_record(record, columns={"roll_angle": "phi"})
    fit = sr.identify.roll_decay(ds.time.values, ds.roll_angle.values, parts=("linear", "quadratic"))
    measured = fit.params["omega_n"]
    h = r.hydrostatics
    print(f"KVLCC2 model 1:68 from {TABLE.name}: {hull.n_bem_panels} BEM panels ({args.n_girth} a half-section), "
          f"{hull.n_panels} triangles for hydrostatics, sections {', '.join(sorted(set(hull.sections.form)))}")
    print(f"  volume {froude_scale(float(h.displacement_volume), 'volume', LAMBDA):.0f} m^3 full scale "
          f"(README {VOLUME_README:.0f}), GM {froude_scale(r.gm, 'length', LAMBDA):.3f} m (README {GM_README})")
    print(f"  I_dry {r.dry_inertia:.4g} kg m^2, A44(omega_n) {r.added_inertia:.4g} kg m^2 "
          f"({100 * r.added_inertia / r.dry_inertia:.1f} % of I_dry), BEM iterations {len(r.iterations)}")
    print(f"  natural frequency: predicted {r.omega_n:.4f} rad/s, identified from run 21337 ({record.name}) "
          f"{measured:.4f} rad/s, error {100 * (r.omega_n / measured - 1):+.2f} %")
    print(f"  damping ({damping}): B1 {r.linear_damping:.4g} N m s, B2 {r.quadratic_damping:.4g} N m s^2, "
          f"zeta {r.model.zeta:.4f}, a {r.model.quadratic_damping:.4f} 1/rad; identified zeta "
          f"{fit.params['zeta']:.4f}, a {fit.params['quadratic_damping']:.4f} 1/rad")
    if r.damping is not None:
        at5 = r.damping.interp(roll_amplitude=math.radians(5.0)) if "roll_amplitude" in r.damping.dims else r.damping
        for name in ("friction", "eddy", "lift", "wave", "bilge_keel", "total"):
            if name in at5:
                print(f"    {name:10s} {float(at5[name]):.4g} N m s at 5 deg")
    print(f"  angle of vanishing stability {math.degrees(r.model.vanishing_angle):.1f} deg")
    if args.plot is not None:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        t, phi = ds.time.values, ds.roll_angle.values
        i0 = int(np.argmax(np.abs(phi[: len(phi) // 2])))
        sim = sr.simulate(r.model, None, y0=(phi[i0] - np.median(phi), 0.0), t_span=(0.0, t[-1] - t[i0]),
                          t_eval=t[i0:] - t[i0])
        fig, (a1, a2) = plt.subplots(2, 1, figsize=(7, 7))
        a1.plot(np.degrees(r.gz.heel_angle), r.gz.gz * LAMBDA, "k-")
        a1.set_xlabel("heel angle [deg]")
        a1.set_ylabel("GZ, full scale [m]")
        a2.plot(t[i0:] - t[i0], np.degrees(phi[i0:] - np.median(phi)), "k-", lw=0.8, label="measured 21337")
        a2.plot(sim.t, np.degrees(sim.phi), "r--", lw=0.8, label=f"predicted ({damping} damping)")
        a2.set_xlabel("time [s]")
        a2.set_ylabel("roll [deg]")
        a2.legend()
        fig.tight_layout()
        fig.savefig(args.plot, dpi=150)
        print(f"figure written to {args.plot}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
