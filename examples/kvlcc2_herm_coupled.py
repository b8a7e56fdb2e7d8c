"""KVLCC2 model (1:68) free in six degrees of freedom under a harmonic roll moment swept through roll resonance.

The ship's Cummins model comes from its section table and loading condition alone (``sr.hull.cummins_model``:
Capytaine for ``A(omega)``, ``B(omega)`` and ``A_inf``, the memory fitted as a state-space system, the large-angle GZ
curve, Ikeda's viscous damping). A harmonic roll moment (HERM) is swept through the natural frequency and each
frequency run to steady state (``sr.resonance.herm_sweep``); beside it the same sweep of the 1-dof roll model of
the same hull (``sr.RollModel.from_hull``, sway and heave held in its BEM solve). The coupled ship sways and yaws
with the roll, as free-floating models in the resonance tests do; the roll curve and its phase lag through 90 deg
are drawn side by side.

Usage::

    python examples/kvlcc2_herm_coupled.py [--plot FIGURE.png]
"""

from __future__ import annotations

import argparse
import logging
import math
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
TABLE = ROOT / "tests" / "data" / "kvlcc2-hull" / "sections.csv"
LAMBDA = 68.0
KG, KXX, KYY, KZZ, DEPTH = 18.6, 23.2, 80.0, 80.0, 30.0      # full scale [m]; KYY = KZZ = 0.25 Lpp
MOMENT = 0.6                                                  # roll moment amplitude, model scale [N m]
# model scale [rad/s]; above about 7 rad/s this 560-panel mesh gives noisy coefficients (B33 jumps by a factor 3 from
# one frequency to the next, the sway-roll coupling changes sign), which no causal memory follows
BEM_FREQUENCIES = np.linspace(0.3, 7.2, 24)


def hull():
    from shiproll.hull import Hull
    from shiproll.hull.sections import read_sections

    table = read_sections(TABLE, lpp=320.0).scaled(1.0 / LAMBDA)
    return Hull.from_sections(table, depth=DEPTH / LAMBDA, n_girth=12, name="KVLCC2 model 1:68")


def sweep(progress=False):
    """``(coupled sweep, 1-dof sweep, coupled model)`` of the study."""
    import shiproll as sr
    from shiproll.coupled import DOFS
    from shiproll.hull import cummins_model
    from shiproll.resonance import herm_sweep

    logging.getLogger("capytaine").setLevel(logging.ERROR)
    h = hull()
    load = dict(kg=KG / LAMBDA, kxx=KXX / LAMBDA)
    coupled = cummins_model(h, free=DOFS, kyy=KYY / LAMBDA, kzz=KZZ / LAMBDA, omegas=BEM_FREQUENCIES, rho=1000.0,
                            progress=progress, **load)
    single = sr.hull.roll_model(h, rho=1000.0, **load)
    w_n = coupled.natural_roll_frequency
    # dense through the resonance (the ship is lightly damped at rest), coarser on the flanks
    omegas = w_n * np.unique(np.round(np.r_[np.linspace(0.85, 1.15, 7), np.linspace(0.97, 1.03, 13)], 6))
    opts = dict(direction="up", capsize_angle=False, steady_rtol=1e-5, max_cycles=600, rtol=1e-8, atol=1e-10)
    cds = herm_sweep(coupled, omegas, MOMENT, inertia=coupled.effective_roll_inertia, **opts)
    sds = herm_sweep(single.model, omegas, MOMENT, inertia=single.total_inertia, **opts)
    return cds, sds, coupled


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plot", type=Path, default=None, help="write the sweep's figure here")
    args = parser.parse_args(argv)
    cds, sds, model = sweep(progress=True)
    errors = model.memory.report().memory_fit_error.values
    print(f"KVLCC2 1:68, six dofs free, {model.memory.order} memory states (fit errors {100 * errors.min():.2f} to "
          f"{100 * errors.max():.2f} % of each kernel's peak); roll moment {MOMENT} N m")
    print(" omega [rad/s]  roll coupled [deg]  roll alone [deg]  lag coupled [deg]  lag alone [deg]  sway [mm]  "
          "yaw [deg]")
    for k, w in enumerate(cds.omega.values):
        print(f"  {w:8.4f}     {math.degrees(cds.roll_amplitude[k]):10.3f}        {math.degrees(sds.roll_amplitude[k]):10.3f}"
              f"        {float(cds.phase_shift[k]):8.2f}          {float(sds.phase_shift[k]):8.2f}     "
              f"{1e3 * float(cds.sway_amplitude[k]):7.3f}   {math.degrees(cds.yaw_amplitude[k]):7.4f}")
    i, j = int(np.nanargmax(cds.roll_amplitude.values)), int(np.nanargmax(sds.roll_amplitude.values))
    print(f"peak: coupled {math.degrees(cds.roll_amplitude[i]):.2f} deg at {cds.omega.values[i]:.4f} rad/s, "
          f"roll alone {math.degrees(sds.roll_amplitude[j]):.2f} deg at {sds.omega.values[j]:.4f} rad/s")
    if args.plot is not None:
        import matplotlib

        matplotlib.use("Agg")
        from shiproll.plotting.coupled import sweep_motions

        fig = sweep_motions(cds[["roll_amplitude", "phase_shift", "sway_amplitude", "yaw_amplitude"]], sds,
                            title="KVLCC2 1:68, HERM: six dofs free against roll alone")
        fig.savefig(args.plot, dpi=150)
        print(f"figure written to {args.plot}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
