"""Benchmark of the hull capability. Run: python benchmarks/bench_hull.py [--quick] [--girth]

1. Large-angle GZ of a hull of about 10k triangles (the KVLCC2 lofted through its 21 stations, full scale) at 37
   angles 0..180 deg with free sinkage, after JIT: the time to compare with the 1 s target; side by side, the same
   GZ at 5 of the angles the way one would without this module: Capytaine's mesh clipping and hydrostatics on
   the heeled mesh with a scipy root search for the draught, per angle, and the largest GZ difference.
2. Capytaine radiation + beam-sea diffraction at 20 frequencies on a hull of about 1000 wetted panels (with lid),
   no cache; then the same call again (read from the NetCDF cache).
3. ``RollModel.from_hull`` end to end on the KVLCC2 model (1:68), no cache: hydrostatics, GZ table, BEM
   fixed point for A44(omega_n), damping (Ikeda when ``shiproll.hull.damping`` is present, else BEM).

``--box`` prints instead the 12-triangle box STL (6 x 3 x 2 m, draught 1 m, KG 1 m) refined for the BEM against
quad meshes of the same box at 576, 1296 and 2304 wetted panels: A44, B44 and |F4| at 2.0 and 2.5 rad/s.

``--girth`` prints instead the KVLCC2 model's roll model against the BEM panels per half-section (12, 24, 48;
volume, GM, omega_n and Ikeda's components at 5 deg, 0 and 15.5 kn), the table of the user guide's hull page.
"""

from __future__ import annotations

import argparse
import math
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
TABLE = ROOT / "tests" / "data" / "kvlcc2-hull" / "sections.csv"


def kvlcc2(scale=1.0, **kw):
    from shiproll.hull import Hull
    from shiproll.hull.sections import read_sections

    return Hull.from_sections(read_sections(TABLE, lpp=320.0).scaled(1.0 / scale), depth=30.0 / scale, **kw)


def girth_rows(girths=(12, 24, 48), scale=68.0, cache_dir=None):
    """The KVLCC2 model's roll model against ``n_girth``: one dict a mesh (the hull page's table)."""
    import warnings

    from shiproll.constants import KNOT
    from shiproll.hull import froude_scale
    from shiproll.hull.rollmodel import roll_model

    rows = []
    for n in girths:
        hull = kvlcc2(scale, n_girth=n)
        row = dict(n_girth=n, panels=hull.n_bem_panels)
        for knots in (0.0, 15.5):
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")  # Capytaine's panel-size warning above 0.8 rad/s full scale
                r = roll_model(hull, kg=18.6 / scale, kxx=23.2 / scale, rho=1000.0, cache_dir=cache_dir,
                               speed=knots * KNOT / math.sqrt(scale), amplitude=np.radians([2.0, 5.0, 15.0]))
            c = r.damping.sel(roll_amplitude=math.radians(5.0))
            row[knots] = {k: float(c[k]) for k in ("friction", "eddy", "lift", "wave", "total")}
        row.update(volume=froude_scale(float(r.hydrostatics.displacement_volume), "volume", scale),
                   gm=froude_scale(r.gm, "length", scale), omega_n=r.omega_n)
        rows.append(row)
    return rows


def capytaine_gz(hull, phi, kg):
    """GZ by Capytaine's clipping of the heeled mesh and a brentq draught search (the way without this module).

    The clipped faces are integrated exactly (fan triangles, ``int y (z - z0) dA`` by the vertex formula), so
    the comparison checks the clipping and the re-floating, not a quadrature rule.
    """
    import capytaine as cpt
    from scipy.optimize import brentq

    def integrals(mesh, z):
        try:
            wet = mesh.clipped(origin=(0, 0, z), normal=(0, 0, 1))
        except Exception:  # noqa: BLE001 - nothing left below z
            return 0.0, 0.0
        if wet.nb_faces == 0:
            return 0.0, 0.0
        f = np.asarray(wet.faces)
        v = wet.vertices - np.array([0.0, 0.0, z])
        vol = my = 0.0
        for a, b, c in ((0, 1, 2), (0, 2, 3)):
            keep = (f[:, c] != f[:, b]) & (f[:, c] != f[:, a])
            p0, p1, p2 = v[f[keep, a]], v[f[keep, b]], v[f[keep, c]]
            an = 0.5 * np.cross(p1 - p0, p2 - p0)[:, 2]          # projected area, signed
            sy, sz = p0[:, 1] + p1[:, 1] + p2[:, 1], p0[:, 2] + p1[:, 2] + p2[:, 2]
            vol += np.sum(an * sz / 3.0)                          # int z n_z dS
            yz = p0[:, 1] * p0[:, 2] + p1[:, 1] * p1[:, 2] + p2[:, 1] * p2[:, 2]
            my += np.sum(an * (yz + sy * sz) / 12.0)              # int y z n_z dS
        return vol, my

    mesh = cpt.Mesh(hull.vertices, hull.panels, auto_check=False)
    vol0 = integrals(mesh, hull.draught)[0]
    out = []
    for p in phi:
        c, s = math.cos(p), math.sin(p)
        R = np.array([[1, 0, 0], [0, c, -s], [0, s, c]])
        heeled = cpt.Mesh(hull.vertices @ R.T, hull.panels, auto_check=False)
        lo, hi = heeled.vertices[:, 2].min(), heeled.vertices[:, 2].max()
        z = brentq(lambda z: integrals(heeled, z)[0] - vol0, lo + 1e-6, hi - 1e-6, xtol=1e-12)
        vol, my = integrals(heeled, z)
        g = R @ np.array([0, 0, kg])
        out.append(g[1] - my / vol)
    return np.array(out)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="5 frequencies instead of 20 in part 2")
    parser.add_argument("--only-gz", action="store_true", help="part 1 only")
    parser.add_argument("--only-forms", action="store_true", help="part 4 only")
    parser.add_argument("--girth", action="store_true", help="the KVLCC2 roll model against the panels per half-section")
    parser.add_argument("--box", action="store_true", help="the 12-triangle box refined, against quad meshes")
    args = parser.parse_args(argv)
    import capytaine as cpt

    cpt.set_logging("ERROR")
    if args.box:
        return box_study()
    if args.girth:
        print("KVLCC2 1:68 against n_girth (volume, GM full scale; damping at 5 deg model scale [N m s])")
        print("| n_girth | BEM panels | volume [m^3] | GM [m] | omega_n [rad/s] | friction | eddy | wave (BEM) | "
              "total 0 kn | total 15.5 kn |")
        for r in girth_rows():
            z, f = r[0.0], r[15.5]
            print(f"| {r['n_girth']} | {r['panels']} | {r['volume']:,.0f} | {r['gm']:.4f} | {r['omega_n']:.4f} | "
                  f"{z['friction']:.4f} | {z['eddy']:.4f} | {z['wave']:.4f} | {z['total']:.4f} | {f['total']:.4f} |")
        return 0
    import shiproll as sr
    from shiproll.hull import radiation
    from shiproll.hull.bem import default_threads

    if args.only_forms:
        return forms()
    # 1 ------------------------------------------------------------------ GZ
    hull = kvlcc2(n_girth=24, n_length=100)
    phi = np.radians(np.arange(0.0, 181.0, 5.0))
    hull.gz(phi, kg=18.6)  # JIT
    best = math.inf
    for _ in range(5):
        t0 = time.perf_counter()
        curve = hull.gz(phi, kg=18.6)
        best = min(best, time.perf_counter() - t0)
    print(f"1. GZ, {hull.n_panels} triangles ({len(hull.panels)} panels), {phi.size} angles 0..180 deg: "
          f"{best:.3f} s (best of 5; target < 1 s); vanishing angle {math.degrees(curve.vanishing_angle):.2f} deg")
    sub = np.radians([10.0, 30.0, 50.0, 70.0, 90.0])
    t0 = time.perf_counter()
    ref = capytaine_gz(hull, sub, 18.6)
    t_cpt = time.perf_counter() - t0
    ours = hull.gz_table(sub, kg=18.6).gz.values
    t0 = time.perf_counter()
    hull.gz_table(sub, kg=18.6)
    t_ours = time.perf_counter() - t0
    print(f"   same 5 angles: shiproll {t_ours:.3f} s, Capytaine clip + brentq {t_cpt:.2f} s, ratio {t_cpt / t_ours:.0f}x; "
          f"largest GZ difference {np.max(np.abs(ref - ours)):.2e} m")
    from shiproll.hull import Hull

    box = Hull.box(10.0, 4.0, 3.0, draught=1.0, n=(10, 8, 6))
    ang = np.radians([10.0, 30.0, 60.0])
    diff = np.max(np.abs(capytaine_gz(box, ang, 1.4) - box.gz_table(ang, kg=1.4).gz.values))
    print(f"   box barge (planar panels), 10/30/60 deg: largest GZ difference {diff:.1e} m")
    if args.only_gz:
        return 0

    # 2 ------------------------------------------------------------------ BEM
    bem_hull = kvlcc2(n_girth=16, n_length=32)
    omegas = np.linspace(0.15, 1.0, 5 if args.quick else 20)
    with tempfile.TemporaryDirectory() as cache:
        t0 = time.perf_counter()
        ds = radiation(bem_hull, omegas, kg=18.6, cache_dir=cache, progress=False)
        t_bem = time.perf_counter() - t0
        t0 = time.perf_counter()
        again = radiation(bem_hull, omegas, kg=18.6, cache_dir=cache, progress=False)
        t_again = time.perf_counter() - t0
    print(f"2. BEM roll radiation + beam-sea diffraction, {omegas.size} frequencies, {ds.attrs['panels']} wetted panels "
          f"+ {ds.attrs['lid_panels']} lid panels, {default_threads()} threads: {t_bem:.1f} s "
          f"({t_bem / omegas.size:.2f} s per frequency); from the cache {t_again:.3f} s (from_cache={again.attrs['from_cache']})")

    # 3 ------------------------------------------------------------------ from_hull
    lam = 68.0
    model_hull = kvlcc2(scale=lam, n_girth=12)
    try:
        import shiproll.hull.damping  # noqa: F401

        damping = "ikeda"
    except ModuleNotFoundError:
        damping = "bem"
    from shiproll.hull import froude_scale
    from shiproll.hull.rollmodel import roll_model
    from shiproll.io import read_record

    t0 = time.perf_counter()
    m = sr.RollModel.from_hull(model_hull, kg=18.6 / lam, kxx=23.2 / lam, damping=damping, rho=1000.0, cache=False)
    t_fh = time.perf_counter() - t0
    print(f"3. RollModel.from_hull, KVLCC2 1:68 ({model_hull.n_panels} triangles, damping={damping}, no cache): "
          f"{t_fh:.1f} s; omega_n {m.omega_n:.4f} rad/s")
    with tempfile.TemporaryDirectory() as cache:
        r = roll_model(model_hull, kg=18.6 / lam, kxx=23.2 / lam, damping=damping, rho=1000.0, cache_dir=cache)
    rec = ROOT.parent / "shared" / "data" / "kvlcc2-roll-decay" / "model_test_21337.csv"
    rec = rec if rec.is_file() else ROOT / "tests" / "data" / "kvlcc2" / "model_test_21337_roll_24-44s.csv"
    ds = read_record(rec, columns={"roll_angle": "phi"})
    measured = sr.identify.roll_decay(ds.time.values, ds.roll_angle.values, parts=("linear", "quadratic")).params["omega_n"]
    print(f"   volume {froude_scale(float(r.hydrostatics.displacement_volume), 'volume', lam):.0f} m^3 and GM "
          f"{froude_scale(r.gm, 'length', lam):.3f} m full scale, A44 / I_dry {100 * r.added_inertia / r.dry_inertia:.1f} %, "
          f"omega_n predicted {r.omega_n:.4f} vs identified {measured:.4f} rad/s ({rec.name}): "
          f"{100 * (r.omega_n / measured - 1):+.2f} %; wave-only zeta {r.model.zeta:.4f}")
    return forms()


def box_study() -> int:
    """The 12-triangle box, refined by default, against quad meshes of the same box."""
    from shiproll.hull import Hull, radiation

    L, B, D = 6.0, 3.0, 2.0
    v = np.array([[x, y, z] for x in (-L / 2, L / 2) for y in (-B / 2, B / 2) for z in (0, D)])
    quads = [(0, 2, 6, 4), (1, 5, 7, 3), (0, 4, 5, 1), (2, 3, 7, 6), (0, 1, 3, 2), (4, 6, 7, 5)]
    tri = np.array([t for a, b, c, d in quads for t in ((a, b, c), (a, c, d))])
    om = [2.0, 2.5]
    rows = [("12 triangles, refined", Hull.from_mesh((v, tri), draught=1.0))]
    rows += [(f"quads {n}", Hull.box(L, B, D, draught=1.0, n=n)) for n in ((24, 12, 8), (36, 18, 12), (48, 24, 16))]
    print("box 6 x 3 x 2 m, draught 1 m, KG 1 m, no lid; at 2.0 / 2.5 rad/s")
    print("| mesh | wetted panels | A44 [kg m^2] | B44 [N m s] | abs(F4) [N m/m] |")
    for name, h in rows:
        ds = radiation(h, om, kg=1.0, lid=False, cache=False, progress=False)
        a, b, f = ds.added_inertia.values, ds.radiation_damping.values, np.abs(ds.excitation_moment.values).ravel()
        print(f"| {name} | {ds.attrs['panels']} | {a[0]:.1f} / {a[1]:.1f} | {b[0]:.2f} / {b[1]:.2f} | "
              f"{f[0]:.1f} / {f[1]:.1f} |")
    return 0


def forms() -> int:
    """4. The KVLCC2 model with Lewis forms at every station against the automatic choice (rounded midship)."""
    from shiproll.hull.rollmodel import roll_model

    lam = 68.0
    rows = {}
    import warnings

    for form in ("auto", "lewis"):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # the Lewis hull dips below the keel: G is kept at the same height
            h = kvlcc2(scale=lam, n_girth=12, form=form)
        dip = h.draught - 20.8 / lam          # the keel moved down by the dip: G stays 18.6 m above the table's keel
        with tempfile.TemporaryDirectory() as cache:
            rows[form] = roll_model(h, kg=18.6 / lam + dip, kxx=23.2 / lam, damping="bem", rho=1000.0, cache_dir=cache)
        rows[form + "_dip"] = dip * lam
    a, b = rows["auto"], rows["lewis"]
    print(f"4. KVLCC2 1:68, section forms auto (rounded midship) vs Lewis everywhere (dipping {rows['lewis_dip']:.2f} m "
          f"below the keel at full scale): GM {a.gm * lam:.3f} vs {b.gm * lam:.3f} m "
          f"full scale, A44 {a.added_inertia:.4g} vs {b.added_inertia:.4g} kg m^2 ({100 * (b.added_inertia / a.added_inertia - 1):+.0f} %), "
          f"B44 {a.wave_damping:.4g} vs {b.wave_damping:.4g} N m s ({100 * (b.wave_damping / a.wave_damping - 1):+.0f} %), "
          f"omega_n {a.omega_n:.4f} vs {b.omega_n:.4f} rad/s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
