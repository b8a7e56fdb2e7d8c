"""Benchmark of coupled seakeeping from the hull. Run: python benchmarks/bench_coupled.py [--quick]

1. ``sr.hull.raos`` on the KVLCC2 at full scale (about 1500 wetted panels, with a lid), 40 wave frequencies in
   beam seas, all six degrees of freedom free, Ikeda's viscous roll damping iterated to each wave's roll
   amplitude, no cache; side by side, the roll-only solve the 1-DOF roll model uses (``sr.hull.radiation``,
   sway restrained) at the same frequencies, and the same coupled call again from the cache.
2. ``RollModel.from_hull`` end to end on the KVLCC2 model (1:68), no cache, and the coupled roll model of the
   same hull (``coupled_roll_model``, sway and heave free in beam seas).

Everything is timed once in one run on the same machine; the printed ratios compare the rows of that run.
"""

from __future__ import annotations

import argparse
import math
import tempfile
import time
import warnings
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
TABLE = ROOT / "tests" / "data" / "kvlcc2-hull" / "sections.csv"


def kvlcc2(scale=1.0, **kw):
    from shiproll.hull import Hull
    from shiproll.hull.sections import read_sections

    return Hull.from_sections(read_sections(TABLE, lpp=320.0).scaled(1.0 / scale), depth=30.0 / scale, **kw)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="8 frequencies instead of 40")
    args = parser.parse_args(argv)
    import capytaine as cpt

    import shiproll as sr
    from shiproll.hull import radiation
    from shiproll.hull.bem import default_threads
    from shiproll.hull.seakeeping import DOFS, coupled_roll_model, raos

    cpt.set_logging("ERROR")
    warnings.simplefilter("ignore")  # Capytaine's panel-size note at the highest frequencies
    hull = kvlcc2(n_girth=18, n_length=34)
    omegas = np.linspace(0.2, 1.2, 8 if args.quick else 40)
    load = dict(kg=18.6, kxx=23.2, kyy=80.0, kzz=80.0)
    with tempfile.TemporaryDirectory() as cache:
        t0 = time.perf_counter()
        ds = raos(hull, omegas, free=DOFS, cache_dir=cache, progress=False, **load)
        t_cpl = time.perf_counter() - t0
        t0 = time.perf_counter()
        raos(hull, omegas, free=DOFS, cache_dir=cache, progress=False, **load)
        t_again = time.perf_counter() - t0
        t0 = time.perf_counter()
        radiation(hull, omegas, kg=18.6, cache_dir=cache, progress=False)
        t_roll = time.perf_counter() - t0
    roll = ds.rao_amplitude.sel(dof="roll", wave_heading=math.pi / 2).values
    i = int(np.nanargmax(roll))
    print(f"1. coupled RAOs, 6 dofs free, {omegas.size} frequencies, {ds.attrs['panels']} wetted panels + "
          f"{ds.attrs['lid_panels']} lid panels, {default_threads()} threads, no cache: {t_cpl:.1f} s "
          f"({t_cpl / omegas.size:.2f} s per frequency)")
    print(f"   roll-only solve at the same frequencies: {t_roll:.1f} s; coupled / roll-only {t_cpl / t_roll:.2f}x; "
          f"coupled from the cache {t_again:.2f} s")
    print(f"   roll RAO peak {math.degrees(roll[i]):.2f} deg/m at {omegas[i]:.3f} rad/s (GM {ds.attrs['gm']:.3f} m)")

    lam = 68.0
    model_hull = kvlcc2(scale=lam, n_girth=12)
    t0 = time.perf_counter()
    m = sr.RollModel.from_hull(model_hull, kg=18.6 / lam, kxx=23.2 / lam, rho=1000.0, cache=False)
    t_fh = time.perf_counter() - t0
    with tempfile.TemporaryDirectory() as cache:
        t0 = time.perf_counter()
        c = coupled_roll_model(model_hull, kg=18.6 / lam, kxx=23.2 / lam, rho=1000.0, cache_dir=cache,
                               progress=False)
        t_c = time.perf_counter() - t0
    print(f"2. RollModel.from_hull, KVLCC2 1:68 ({model_hull.n_bem_panels} BEM panels, Ikeda, no cache): {t_fh:.1f} s, "
          f"omega_n {m.omega_n:.4f} rad/s; coupled_roll_model (sway and heave free): {t_c:.1f} s "
          f"({t_c / t_fh:.2f}x), omega_n {c.model.omega_n:.4f} rad/s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
