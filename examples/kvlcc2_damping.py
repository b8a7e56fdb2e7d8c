"""KVLCC2 at model scale: Ikeda's roll damping from the section table against the damping identified from
the roll-decay records at 0 kn (runs 21337, 21338) and 15.5 kn (run 21340).

Usage::

    python examples/kvlcc2_damping.py [DATA_FOLDER] [--plot FIGURE.png] [--decay-plot DECAY.png]
                                      [--wave {bem,strip}] [--wave-damping B44] [--mesh {coarse,medium,fine}]
                                      [--convergence] [--end-effects]

``DATA_FOLDER`` (default ``tests/data/kvlcc2``, the shipped copies; ``.csv`` or ``.csv.gz``) holds the records;
the section table and the cylinder table are the copies in ``tests/data``. The script prints the error table of
the eddy formula on Ikeda's 16 cylinders, then for each speed the components at 5 degrees (plain Ikeda, the
multiplicative factor fitted on the cylinders and the f3 refit on the cylinders) against the identified damping:
``sr.identify.damping_at`` at 5 deg for B_e; the law of each whole decay (``sr.identify.roll_decay``) for the
B1 / B2 split. Then what the refit rests on: the refit over other powers p of R/d (:func:`refit_shapes`),
cylinder B's bilge radius (:func:`cylinder_b`) and the stations interpolated finer (:func:`station_resolution`).

Loading (full scale, README of the hull table): Lpp 320 m, volume 312,653 m^3, KG 18.6 m, GM 5.73 m, no bilge
keels; model scale 1:68 in fresh water (rho 1000 kg/m^3, nu 1.14e-6 m^2/s). The roll frequency is the
measured natural frequency of each run. Wave damping (``--wave bem``, the default when Capytaine is installed):
the 3D BEM radiation damping B44(omega) of the hull lofted through the same 21 stations (``sr.hull.radiation``,
with a lid, cached to NetCDF; mesh ``MESHES["medium"]``, 1196 panels), times Ikeda's speed factor at 15.5 kn.
``--convergence`` prints the Stern study over the three meshes of ``MESHES``, the Haskind check and the loft with
the table's bilge radii. ``--wave strip``: strip theory with a 2D source method on each section
(``shiproll.hull.damping.wave_strip``); it ignores the 3D end effects, large here (the roll wave is 2.15 ship
lengths long, k L = 2.92); ``--end-effects`` compares both on the hull stretched 2 and 4 times. The strip value and the Kawahara et al. (2009)
regression of Ikeda's strip-theory wave damping are printed beside it (C_m 0.998 is just outside its range).
``--decay-plot`` simulates the decay of the predicted model (natural frequency and GZ from the hull, damping of
plain Ikeda and of the f3 refit, BEM wave) over the measured records of runs 21337 and 21340.
"""

from __future__ import annotations

import argparse
import math
import warnings
from pathlib import Path

import numpy as np

import shiproll as sr
from shiproll.hull.damping import (CYLINDER_FIT, IKEDA_1978, EddyVariant, Sections, cylinder_table, ikeda,
                                 ikeda_simplified, read_sections, split_damping)
from shiproll.hull.damping.cylinders import predicted_hat, read_cylinders, table_summary
from shiproll.hull.damping.wave_strip import strip_wave_damping
from shiproll.io import read_record

ROOT = Path(__file__).resolve().parents[1]
DEFAULT = ROOT / "tests" / "data" / "kvlcc2"
SECTIONS = ROOT / "tests" / "data" / "kvlcc2-hull" / "sections.csv"
CYLINDERS = ROOT / "tests" / "data" / "ikeda-1978-cylinders" / "ikeda_sections.csv"
SCALE, RHO, NU, G = 68.0, 1000.0, 1.14e-6, 9.81
LPP, VOLUME, KG, GM, KXX, DEPTH = 320.0, 312653.0, 18.6, 5.73, 23.2, 30.0
MESHES = {"coarse": (12, 21), "medium": (18, 31), "fine": (27, 46)}  # (n_girth, n_length): ratio 1.5 each step
RUNS = {"21337": (0.0, None), "21338": (0.0, None), "21340": (15.5, 78.0)}  # speed [kn], end of the free decay [s]
PHI_5 = math.radians(5.0)
AMPLITUDES = np.radians(np.arange(1.0, 10.5, 0.5))  # the grid of the predictions; 5 deg is AMPLITUDES[I5]
I5 = 8


def model_sections() -> Sections:
    """The table's 21 stations at model scale, bilge radii included (what ``model_hull(...).sections`` holds)."""
    return read_sections(SECTIONS, lpp=LPP).scaled(1.0 / SCALE)


def record_path(folder: Path, run: str) -> Path:
    """``model_test_<run>.csv`` in ``folder``, or its gzipped copy."""
    plain = Path(folder) / f"model_test_{run}.csv"
    return plain if plain.is_file() else plain.with_name(plain.name + ".gz")


def model_hull(mesh="medium", table_radius=True):
    """The model hull (1:68) lofted through the 21 stations; ``mesh`` a key of :data:`MESHES` or (n_girth, n_length).

    ``table_radius=False``: loft forms chosen from the areas alone (no bilge radii) instead of the table's bilge
    radii (``r_b / sqrt(2)`` where it fits). Either way the hull's sections are the table's stations.
    """
    from shiproll.hull import Hull

    n_girth, n_length = MESHES[mesh] if isinstance(mesh, str) else mesh
    sec = model_sections()
    table = {"x": sec.x, "beam": sec.beam, "draught": sec.draught, "area": sec.area}
    if table_radius:
        table["bilge_radius"] = sec.bilge_radius
    return Hull.from_sections(table, depth=DEPTH / SCALE, lpp=LPP / SCALE, n_girth=n_girth, n_length=n_length,
                              name="KVLCC2 model 1:68")


def bem_wave_damping(omegas, mesh="medium", cache=True, cache_dir=None, hull=None):
    """Zero-speed 3D BEM roll radiation damping B44 [N m s] of the model at ``omegas`` [rad/s] (Capytaine).

    ``hull`` replaces ``model_hull(mesh)``. Returns the radiation Dataset (``radiation_damping``,
    ``added_inertia``, attribute ``panels``)."""
    hull = model_hull(mesh) if hull is None else hull
    return sr.hull.radiation(hull, np.atleast_1d(omegas), kg=KG / SCALE, rho=RHO, g=G,
                             excitation=False, cache=cache, cache_dir=cache_dir, progress=False)


def bem_convergence(omega, cache=True, cache_dir=None):
    """Stern et al. (2001) study of A44 and B44 at ``omega`` over the fine, medium and coarse meshes."""
    from shiproll.hull.bem import convergence_study

    hulls = [model_hull(m) for m in ("fine", "medium", "coarse")]
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", "stern: no theoretical order", UserWarning)  # C = 1, said where printed
        return convergence_study(hulls, omega, kg=KG / SCALE, ratio=1.5, rho=RHO, g=G, cache=cache, cache_dir=cache_dir)


def haskind_check(omega, mesh="medium", n_headings=16, cache=True, cache_dir=None) -> tuple:
    """B44 solved directly and from the excitation moment over ``n_headings`` by the Haskind relation [N m s]."""
    from shiproll.hull.bem import haskind_damping

    ds = sr.hull.radiation(model_hull(mesh), [omega], kg=KG / SCALE, rho=RHO, g=G, cache=cache, cache_dir=cache_dir,
                           heading=np.linspace(0.0, 2.0 * math.pi, n_headings, endpoint=False), progress=False)
    return float(ds.radiation_damping[0]), float(haskind_damping(ds)[0])


def end_effects(omega, stretch=(1, 2, 4), cache=True, cache_dir=None) -> list:
    """BEM against strip theory on the same lofted hull with its stations spread ``stretch`` times farther apart.

    The sections are unchanged; only the length grows (L/B 5.5, 11, 22), so the ratio BEM / strip shows the 3D
    end effects that strip theory leaves out (it tends to 1 only when the waves are short against the hull).
    Strip theory is run on the hull's own sections (``hull.sections``), the ones the mesh was lofted through.
    Returns a list of dicts: ``stretch``, ``kL``, ``panels``, ``bem``, ``strip`` [N m s].
    """
    from shiproll.hull import Hull
    from shiproll.hull.damping.sections import as_sections

    raw = np.genfromtxt(SECTIONS, delimiter=";", names=True)
    rows = []
    for f in stretch:
        table = {"x": raw["x"] / SCALE * f, "beam": raw["b"] / SCALE, "draught": raw["t"] / SCALE,
                 "area": raw["area"] / SCALE ** 2}
        hull = Hull.from_sections(table, depth=DEPTH / SCALE, lpp=f * LPP / SCALE, n_girth=MESHES["medium"][0],
                                  n_length=30 * f + 1, name=f"KVLCC2 model, length x {f}")
        ds = sr.hull.radiation(hull, [omega], kg=KG / SCALE, rho=RHO, g=G, excitation=False, cache=cache,
                               cache_dir=cache_dir, progress=False)
        sec = as_sections(hull)
        strip = strip_wave_damping(sec, omega, g_depth=float(sec.draught.max()) - KG / SCALE, rho=RHO, g=G)
        rows.append({"stretch": f, "kL": omega ** 2 / G * f * LPP / SCALE, "panels": int(ds.attrs["panels"]),
                     "bem": float(ds.radiation_damping[0]), "strip": float(strip)})
    return rows


def friction_details(omega, phi_a=PHI_5) -> dict:
    """The quantities of Kato's friction term at 0 kn: wetted surface, lever, Reynolds number, C_f."""
    from shiproll.hull.damping.friction import friction_coefficient, friction_lever, section_girth

    sec = model_sections()
    s_f = sec.integrate(section_girth(sec))
    c_b = sec.volume / (sec.length * sec.beam.max() * sec.draught.max())
    r_f = friction_lever(sec, sec.draught.max() - KG / SCALE, s_f, c_b)
    re_number = 0.512 * (r_f * phi_a) ** 2 * omega / NU
    return {"S_f": s_f, "r_f": r_f, "Re": re_number, "C_f": float(friction_coefficient(r_f, phi_a, omega, NU)),
            "C_f_laminar": 1.328 / math.sqrt(re_number)}


def capytaine_available() -> bool:
    import importlib.util

    return importlib.util.find_spec("capytaine") is not None


def identified(folder: Path) -> dict:
    """Per run: omega_n, the damping law of the whole decay (zeta, quadratic, B1, B2) and B_e at 5 deg [N m s].

    ``B_e = 2 zeta_eq omega_n I``, ``I = Delta GM / omega_n^2``, with ``zeta_eq`` the equivalent damping ratio at
    5 deg of ``sr.identify.damping_at`` (fitted on the half cycles within a factor 1.41 of 5 deg); ``B_e_law``
    is the whole decay's law evaluated at 5 deg, ``B1 + (8 / 3 pi) omega_n phi_a B2``, for comparison.
    """
    delta_gm = RHO * G * VOLUME / SCALE ** 3 * GM / SCALE
    out = {}
    for run, (knots, t_end) in RUNS.items():
        rec = read_record(record_path(folder, run), columns={"roll_angle": "phi"})
        t, phi = rec.time.values, rec.roll_angle.values
        fit = sr.identify.roll_decay(t, phi, t_end=t_end)
        local = sr.identify.damping_at(t, phi, PHI_5, t_end=t_end)
        w, z, a = fit.params["omega_n"], fit.params["zeta"], fit.params["quadratic_damping"]
        inertia = delta_gm / w ** 2
        b1, b2 = 2.0 * z * w * inertia, a * inertia
        z5 = local.equivalent_damping_ratio
        out[run] = {"knots": knots, "omega_n": w, "zeta": z, "quadratic_damping": a, "inertia": inertia,
                    "B1": b1, "B2": b2, "zeta_5": z5, "zeta_5_stderr": local.stderr, "local": local,
                    "B_e": 2.0 * z5 * w * inertia, "B_e_law": b1 + 8.0 / (3.0 * math.pi) * w * PHI_5 * b2}
    return out


def factor_variant() -> EddyVariant:
    """Ikeda's C_R times one factor fitted on the cylinders (geometric mean of measured / predicted)."""
    cyl = read_cylinders(CYLINDERS)
    factor = float(np.exp(np.mean(np.log(cyl["measured"] / predicted_hat(cyl)))))
    return EddyVariant(factor=factor, name=f"Ikeda x {factor:.4f} (factor fitted on the cylinders)")


def predictions(meas: dict, phi=AMPLITUDES, wave="bem", mesh="medium", cache=True, cache_dir=None) -> dict:
    """Ikeda's components at each speed for the three eddy variants.

    ``wave``: ``"bem"`` (3D BEM B44 of the hull on ``mesh`` at each speed's roll frequency, zero speed, then
    Ikeda's speed factor), ``"strip"`` (strip theory on the sections) or a number, the zero-speed B44_W [N m s]
    of the model at the roll frequency (used at both speeds).
    """
    sec = model_sections()
    kg = KG / SCALE
    variants = {"plain": IKEDA_1978, "factor": factor_variant(), "f3_refit": CYLINDER_FIT}
    groups = (("0 kn", ("21337", "21338")), ("15.5 kn", ("21340",)))
    omegas = {label: float(np.mean([meas[r]["omega_n"] for r in runs])) for label, runs in groups}
    bem = None
    if isinstance(wave, str) and wave == "bem":
        bem = bem_wave_damping(sorted(set(omegas.values())), mesh=mesh, cache=cache, cache_dir=cache_dir)
    elif isinstance(wave, str) and wave != "strip":
        raise ValueError(f"wave={wave!r} is not known; use 'bem', 'strip' or a zero-speed B44 in N m s")
    out = {}
    for label, runs in groups:
        w = omegas[label]
        speed = meas[runs[0]]["knots"] * 1852.0 / 3600.0 / math.sqrt(SCALE)
        common = dict(kg=kg, speed=speed, rho=RHO, nu=NU, g=G)
        strip = strip_wave_damping(sec, w, g_depth=sec.draught.max() - kg, rho=RHO, g=G)
        if bem is not None:
            w0 = float(bem.radiation_damping.sel(omega=w).values)
            source = f"3D BEM (Capytaine, {bem.attrs['panels']} panels, lid), zero speed"
        elif wave == "strip":
            w0, source = strip, None
        else:
            w0, source = float(wave), "wave_damping given (BEM, zero speed)"
        out[label] = {}
        for name, v in variants.items():
            out[label][name] = ikeda(sec, w, np.asarray(phi), eddy_variant=v, wave_damping=w0, **common)
            if source is None:
                source = "strip theory, 2D source method on each section (no BEM), zero speed"
            out[label][name].attrs["wave_source"] = source
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UserWarning)  # C_m 0.998 outside the regression's range
            out[label]["kawahara_wave"] = ikeda(sec, w, np.asarray(phi), wave_estimate="kawahara", **common)
        out[label]["strip_wave"] = strip
        out[label]["wave_zero_speed"] = w0
        out[label]["measured"] = float(np.mean([meas[r]["B_e"] for r in runs]))
        out[label]["runs"] = runs
        out[label]["speed"] = speed
    return out


def midship_sensitivity(omega) -> dict:
    """Eddy damping at 5 deg with the table's sections and with their area coefficient capped at 0.995 (the
    loading condition's midship coefficient), for Ikeda's formula and the cylinder refit; ``("c_r_mid", name)``:
    the eddy coefficient C_R of the fullest table section."""
    from shiproll.hull.damping import eddy_coefficient
    from shiproll.hull.damping.sections import bilge_radius

    sec = model_sections()
    i = int(np.argmax(sec.area))
    capped = np.where(sec.area_coefficient > 0.995, 0.995 * sec.beam * sec.draught, sec.area)
    alt = Sections(sec.x, sec.beam, sec.draught, capped, np.full(sec.x.size, np.nan), length=sec.length)
    out = {}
    for label, s in (("table", sec), ("capped", alt)):
        for name, v in (("plain", IKEDA_1978), ("f3_refit", CYLINDER_FIT)):
            ds = ikeda(s, omega, PHI_5, kg=KG / SCALE, rho=RHO, nu=NU, g=G, wave_damping=0.0, eddy_variant=v)
            out[label, name] = float(ds.eddy[0])
            if label == "table":
                out["c_r_mid", name] = float(eddy_coefficient(sec.beam[i], sec.draught[i], sec.area_coefficient[i],
                                                              bilge_radius(sec)[i], sec.draught.max() - KG / SCALE,
                                                              v)[0])
    return out


def zero_speed_eddy(omega, wave, variant, sections=None) -> tuple:
    """Eddy and total damping at 5 deg, 0 kn [N m s] with the eddy ``variant`` and zero-speed wave ``wave``."""
    sec = model_sections() if sections is None else sections
    ds = ikeda(sec, omega, PHI_5, kg=KG / SCALE, rho=RHO, nu=NU, g=G, wave_damping=wave, eddy_variant=variant)
    return float(ds.eddy[0]), float(ds.total[0])


def refit_shapes(omega, wave, exponents=(1.0, 2.0, 3.0, 4.0, 6.0, None)) -> list:
    """The refit ``f3 = 1 + a exp(-w (R/d)^p)`` on the 16 cylinders for each power ``p`` (None: p fitted too),
    applied to the model at 0 kn: rows of ``p, a, w, rms_log`` (on the cylinders), ``f3_b`` (at cylinder B's
    R/d), ``f3_mid`` (amidships), ``eddy``, ``total`` [N m s]."""
    from shiproll.hull.damping.cylinders import fit_cylinder_variant, rms_log_error
    from shiproll.hull.damping.sections import bilge_radius

    cyl, sec = read_cylinders(CYLINDERS), model_sections()
    mid = int(np.argmax(sec.area))
    rd = float(bilge_radius(sec)[mid] / sec.draught[mid])
    b = int(np.flatnonzero(cyl["model"] == "B")[0])
    rd_b = float(cyl["bilge_radius"][b] / cyl["draught"][b])
    rows = []
    for p in exponents:
        v = fit_cylinder_variant(CYLINDERS, exponent=p)
        eddy, total = zero_speed_eddy(omega, wave, v, sec)
        rows.append({"p": v.exponent, "free": p is None, "a": v.amplitude, "w": v.width,
                     "rms_log": rms_log_error(cyl, v), "f3_b": float(v.f3(cyl["sigma"][b], rd_b)), "f3_mid": float(v.f3(sec.area_coefficient[mid], rd)),
                     "eddy": eddy, "total": total})
    return rows


def cylinder_b(omega, wave) -> dict:
    """Cylinder B's bilge radius: the table's, and the ones its sigma and its volume imply; the p = 2 refit with
    the radius from sigma, applied to the model at 0 kn (``eddy``, ``total`` [N m s], ``variant``)."""
    from shiproll.hull.damping.cylinders import fit_cylinder_variant, implied_bilge_radius

    cyl = read_cylinders(CYLINDERS)
    i = int(np.flatnonzero(cyl["model"] == "B")[0])
    radii = {k: float(v[i]) for k, v in implied_bilge_radius(cyl).items()}
    v = fit_cylinder_variant(CYLINDERS, exponent=2.0, bilge_radius={"B": radii["sigma"]})
    eddy, total = zero_speed_eddy(omega, wave, v)
    return {"sigma": float(cyl["sigma"][i]), "volume": float(cyl["volume"][i]), "radius": radii, "variant": v,
            "eddy": eddy, "total": total}


def station_resolution(omega, refine=10) -> dict:
    """Eddy term at 5 deg, 0 kn [N m s] on the 21 stations and on beam, draught and area interpolated linearly
    ``refine`` times finer between them (bilge radius then from the area), plain Ikeda and the f3 refit."""
    sec = model_sections()
    x = np.concatenate([np.linspace(sec.x[i], sec.x[i + 1], refine, endpoint=False) for i in range(sec.x.size - 1)]
                       + [sec.x[-1:]])
    fine = Sections(x, np.interp(x, sec.x, sec.beam), np.interp(x, sec.x, sec.draught), np.interp(x, sec.x, sec.area),
                    np.full(x.size, np.nan), length=sec.length)
    return {(label, name): zero_speed_eddy(omega, 0.0, v, s)[0]
            for label, s in (("table", sec), ("fine", fine))
            for name, v in (("plain", IKEDA_1978), ("f3_refit", CYLINDER_FIT))}


def simplified(meas: dict) -> dict:
    """The simplified method (Kawahara et al. 2009) at 5 deg from the main particulars (C_m 0.995: outside)."""
    out = {}
    for label, runs in (("0 kn", ("21337", "21338")), ("15.5 kn", ("21340",))):
        w = float(np.mean([meas[r]["omega_n"] for r in runs]))
        speed = meas[runs[0]]["knots"] * 1852.0 / 3600.0 / math.sqrt(SCALE)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UserWarning)
            out[label] = ikeda_simplified(w, PHI_5, length=LPP / SCALE, beam=58.0 / SCALE, draught=20.8 / SCALE,
                                          block_coefficient=VOLUME / (LPP * 58.0 * 20.8), midship_coefficient=0.995,
                                          kg=KG / SCALE, speed=speed, rho=RHO, nu=NU, g=G)
    return out


def predicted_decays(meas: dict, folder: Path, mesh="medium", variants=("plain", "f3_refit"), cache=True,
                     cache_dir=None) -> dict:
    """Simulated decays of the predicted model against the records of runs 21337 (0 kn) and 21340 (15.5 kn).

    The model is predicted from the hull and the loading alone: ``sr.hull.roll_model`` gives the natural
    frequency (I_dry + A44, GZ slope), the GZ restoring and the BEM B44 at that frequency; Ikeda's damping at that
    frequency (each eddy variant, BEM wave, speed factor at 15.5 kn) is split into B1 and B2 over 1-10 deg.
    Each simulation starts at the record's first peak at rest. Returns, per run, the measured time and roll
    (about the median of the decay) and per variant the simulated roll [rad], plus the predicted omega_n.
    """
    import dataclasses

    r = sr.hull.roll_model(model_hull(mesh), kg=KG / SCALE, kxx=KXX / SCALE, damping="bem", rho=RHO, g=G, nu=NU,
                           cache=cache, cache_dir=cache_dir)
    sec = model_sections()
    out = {"omega_n": r.omega_n, "total_inertia": r.total_inertia, "wave_damping": r.wave_damping}
    eddy = {"plain": IKEDA_1978, "factor": factor_variant(), "f3_refit": CYLINDER_FIT}
    for run in ("21337", "21340"):
        knots, t_end = RUNS[run]
        rec = read_record(record_path(folder, run), columns={"roll_angle": "phi"})
        t, phi = rec.time.values, rec.roll_angle.values
        keep = t <= (t_end if t_end is not None else t[-1])
        t, phi = t[keep], phi[keep]
        i0 = int(np.argmax(np.abs(phi[: len(phi) // 2] - np.median(phi))))
        offset = float(np.median(phi[i0:]))
        tt, measured = t[i0:] - t[i0], phi[i0:] - offset
        speed = knots * 1852.0 / 3600.0 / math.sqrt(SCALE)
        entry = {"time": tt, "measured": measured, "knots": knots}
        for name in variants:
            ds = ikeda(sec, r.omega_n, AMPLITUDES, kg=KG / SCALE, speed=speed, rho=RHO, nu=NU, g=G,
                       eddy_variant=eddy[name], wave_damping=r.wave_damping)
            b1, b2 = split_damping(r.omega_n, ds.roll_amplitude.values, ds.total.values)
            model = dataclasses.replace(r.model, zeta=b1 / (2.0 * r.total_inertia * r.omega_n),
                                        quadratic_damping=b2 / r.total_inertia)
            sim = sr.simulate(model, None, y0=(float(measured[0]), 0.0), t_span=(0.0, float(tt[-1])), t_eval=tt)
            entry[name] = np.asarray(sim.phi)
        out[run] = entry
    return out


def plot_decays(decays: dict, path: Path) -> None:
    """Measured and simulated decays, one panel per run (Agg backend)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    labels = {"plain": "Ikeda 1978", "factor": "factor on cylinders", "f3_refit": "f3 refit on cylinders"}
    fig, axes = plt.subplots(2, 1, figsize=(8, 6.5))
    for ax, run in zip(axes, ("21337", "21340")):
        d = decays[run]
        ax.plot(d["time"], np.degrees(d["measured"]), "k-", lw=0.9, label=f"measured {run}")
        for name, style in (("plain", "b:"), ("factor", "g-."), ("f3_refit", "r--")):
            if name in d:
                ax.plot(d["time"], np.degrees(d[name]), style, lw=0.9, label=f"predicted, {labels[name]}")
        ax.set_title(f"KVLCC2 1:68, {d['knots']:g} kn: predicted model (omega_n {decays['omega_n']:.4f} rad/s) "
                     "against the record", fontsize=9)
        ax.set_xlabel("time [s]")
        ax.set_ylabel("roll [deg]")
        ax.legend(fontsize=8, loc="upper right")
    fig.tight_layout()
    fig.savefig(path, dpi=150)
    plt.close(fig)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folder", nargs="?", type=Path, default=DEFAULT, help="folder with model_test_213xx.csv")
    parser.add_argument("--plot", type=Path, default=None, help="write the stacked components plot here")
    parser.add_argument("--wave", choices=("bem", "strip"), default="bem" if capytaine_available() else "strip",
                        help="wave damping: 3D BEM of the lofted hull (default with Capytaine) or strip theory")
    parser.add_argument("--wave-damping", type=float, default=None,
                        help="zero-speed wave damping B44_W of the model at omega_n [N m s] (overrides --wave)")
    parser.add_argument("--mesh", choices=tuple(MESHES), default="medium", help="BEM mesh (see MESHES)")
    parser.add_argument("--convergence", action="store_true", help="Stern study of B44 over the three meshes")
    parser.add_argument("--end-effects", action="store_true",
                        help="BEM against strip theory on the hull stretched to 2 and 4 times its length")
    parser.add_argument("--decay-plot", type=Path, default=None,
                        help="write the simulated decays of the predicted model over the records here")
    args = parser.parse_args(argv)
    if not record_path(args.folder, "21337").is_file():
        parser.error(f"no KVLCC2 records in {args.folder}; pass the folder that holds model_test_21337.csv(.gz)")
    if args.wave == "bem" and not capytaine_available():
        parser.error("--wave bem needs Capytaine (pip install 'shiproll[hull]'); or use --wave strip")

    print("Eddy damping of Ikeda's 16 cylinders, B_E0_hat = B_E / (rho V B^2) sqrt(B / (2 g)):")
    print(f"{'model':>5} {'phi_a':>6} {'w_hat':>6} {'measured':>10} {'Ikeda':>10} {'error':>8} "
          f"{'f3 refit':>10} {'error':>8}")
    plain, refit = cylinder_table(CYLINDERS), cylinder_table(CYLINDERS, CYLINDER_FIT)
    for p, r in zip(plain, refit):
        print(f"{p['model']:>5} {p['phi_a']:6.2f} {p['omega_hat']:6.3f} {p['measured']:10.5f} {p['predicted']:10.5f} "
              f"{100 * p['error']:+7.1f}% {r['predicted']:10.5f} {100 * r['error']:+7.1f}%")
    for name, rows in (("Ikeda", plain), ("f3 refit", refit)):
        s = table_summary(rows)
        print(f"  {name}: median |error| {100 * s['median_abs_error']:.1f} %, mean |error| "
              f"{100 * s['mean_abs_error']:.1f} %, rms log error {s['rms_log']:.3f}, r^2 {s['r2']:.3f}")

    meas = identified(args.folder)
    print("\nIdentified from the records, I = Delta GM / omega_n^2: law of the whole decay (sr.identify.roll_decay) "
          "and B_e = 2 zeta_eq omega_n I at 5 deg from sr.identify.damping_at (half cycles within x1.41 of 5 deg):")
    for run, m in meas.items():
        print(f"  {run} ({m['knots']:g} kn): omega_n {m['omega_n']:.4f} rad/s, whole decay: zeta {m['zeta']:.5f}, "
              f"quadratic {m['quadratic_damping']:.4f} 1/rad, B1 {m['B1']:.4f} N m s, B2 {m['B2']:.4f} N m s^2, "
              f"B_e(5 deg) {m['B_e_law']:.4f}; local at 5 deg: zeta_eq {m['zeta_5']:.6f} +/- {m['zeta_5_stderr']:.6f} "
              f"({m['local'].half_cycles} half cycles), B_e {m['B_e']:.4f} N m s")
    wave = args.wave if args.wave_damping is None else args.wave_damping
    pred = predictions(meas, wave=wave, mesh=args.mesh)
    print("\nZero-speed wave (radiation) damping of the model at the roll frequency [N m s]:")
    for label, p in pred.items():
        print(f"  {label}: omega {p['plain'].attrs['omega']:.4f} rad/s, used {p['wave_zero_speed']:.4f} "
              f"({p['plain'].attrs['wave_source']}); strip theory on the sections {p['strip_wave']:.4f}, "
              f"BEM / strip {p['wave_zero_speed'] / p['strip_wave']:.3f}")
    w0 = pred["0 kn"]["plain"].attrs["omega"]
    k_l = w0 ** 2 / G * LPP / SCALE
    print(f"  k L = {k_l:.2f} at {w0:.4f} rad/s: the radiated wave is {2 * math.pi / k_l:.2f} ship lengths long")
    f = friction_details(w0)
    print(f"  friction (Kato) at 5 deg, 0 kn: S_f {f['S_f']:.4f} m^2 from the girths, r_f {f['r_f']:.4f} m, "
          f"Re {f['Re']:.0f}, C_f {f['C_f']:.4f} (laminar part {f['C_f_laminar']:.4f})")
    if args.convergence:
        w0 = pred["0 kn"]["plain"].attrs["omega"]
        study = bem_convergence(w0)
        print(f"  mesh convergence at {w0:.4f} rad/s, panels {', '.join(str(n) for n in study['panels'])} "
              "(fine to coarse, refinement ratio 1.5; Stern et al. 2001 with C = 1, no theoretical order):")
        for name in ("radiation_damping", "added_inertia"):
            r = study[name]
            print(f"    {name}: {r.s1:.4f}, {r.s2:.4f}, {r.s3:.4f}; R {r.R:.3f} ({r.kind}), p {r.p:.2f}, "
                  f"U {r.U:.4f} ({r.U_percent:.1f} % of the finest), Richardson estimate {r.corrected:.4f}")
        direct, haskind = haskind_check(w0, mesh=args.mesh)
        print(f"  Haskind relation ({args.mesh} mesh, F4 over 16 headings): B44 {haskind:.4f} against "
              f"{direct:.4f} solved directly ({100 * (haskind / direct - 1):+.1f} %)")
        alt = float(bem_wave_damping([w0], hull=model_hull(args.mesh, table_radius=False)).radiation_damping[0])
        print(f"  section forms: lofted from the areas alone (no bilge radii) B44 {alt:.4f} ({100 * (alt / direct - 1):+.1f} %)")
    if args.end_effects:
        print("  3D end effects: the same stations spread over 1, 2 and 4 times the length, strip theory on the "
              "hull's own sections:")
        for row in end_effects(pred["0 kn"]["plain"].attrs["omega"]):
            print(f"    length x {row['stretch']} (k L {row['kL']:.2f}, {row['panels']} panels): BEM {row['bem']:.4f}, "
                  f"strip {row['strip']:.4f} N m s, BEM / strip {row['bem'] / row['strip']:.3f}")

    print("\nKVLCC2 model 1:68, equivalent linear roll damping at 5 deg [N m s]:")
    print(f"{'speed':>8} {'variant':>9} {'friction':>9} {'eddy':>9} {'lift':>9} {'wave':>9} {'total':>9} "
          f"{'measured':>9} {'error':>8}")
    for label, p in pred.items():
        for name in ("plain", "factor", "f3_refit"):
            ds = p[name]
            comp = [float(ds[c][I5]) for c in ("friction", "eddy", "lift", "wave", "total")]
            err = comp[-1] / p["measured"] - 1.0
            print(f"{label:>8} {name:>9} " + " ".join(f"{c:9.4f}" for c in comp)
                  + f" {p['measured']:9.4f} {100 * err:+7.1f}%")
    print(f"  measured: mean of runs {', '.join(pred['0 kn']['runs'])} at 0 kn, run 21340 at 15.5 kn")
    print(f"  factor variant: {pred['0 kn']['factor'].attrs['eddy_variant']}")
    print(f"  wave: {pred['0 kn']['plain'].attrs['wave_source']}; Ikeda's speed factor at 15.5 kn "
          f"{pred['15.5 kn']['plain'].attrs['wave_speed_factor']:.3f}")
    print(f"  the Kawahara et al. regression gives wave {float(pred['0 kn']['kawahara_wave'].wave[0]):.4f} (0 kn), "
          f"{float(pred['15.5 kn']['kawahara_wave'].wave[0]):.4f} (15.5 kn) N m s")
    print("\nLinear and quadratic parts, B_e = B1 + (8 / (3 pi)) omega phi_a B2 fitted from 1 to 10 deg "
          "(split_damping):")
    for label, p in pred.items():
        ds = p["f3_refit"]
        b1, b2 = split_damping(ds.attrs["omega"], ds.roll_amplitude.values, ds.total.values)
        ident = [meas[r] for r in p["runs"]]
        print(f"  {label}: f3 refit B1 {b1:.4f} N m s, B2 {b2:.4f} N m s^2; identified (law of the whole decay) "
              + ", ".join(f"{r}: B1 {m['B1']:.4f}, B2 {m['B2']:.4f}" for r, m in zip(p["runs"], ident)))

    sens = midship_sensitivity(pred["0 kn"]["plain"].attrs["omega"])
    print("\nSensitivity of the eddy term at 0 kn, 5 deg, to the midship area coefficient (table 0.998 -> 0.995):")
    for name in ("plain", "f3_refit"):
        print(f"  {name}: {sens['table', name]:.4f} -> {sens['capped', name]:.4f} N m s "
              f"(C_R of the midship section {sens['c_r_mid', name]:.4f})")
    w0, wave0, m0 = pred["0 kn"]["plain"].attrs["omega"], pred["0 kn"]["wave_zero_speed"], pred["0 kn"]["measured"]
    print("\nShape of the refit: f3 = 1 + a exp(-w (R/d)^p) fitted on the 16 cylinders for each p, 0 kn, 5 deg "
          f"(measured {m0:.4f} N m s):")
    print(f"{'p':>6} {'a':>8} {'w':>12} {'rms log':>8} {'f3 B':>7} {'f3 mid':>7} {'eddy':>8} {'total':>8} {'error':>8}")
    for r in refit_shapes(w0, wave0):
        p_label = f"{r['p']:.2f}*" if r["free"] else f"{r['p']:g}"
        print(f"{p_label:>6} {r['a']:8.4f} {r['w']:12.5g} {r['rms_log']:8.4f} {r['f3_b']:7.3f} {r['f3_mid']:7.3f} {r['eddy']:8.4f} "
              f"{r['total']:8.4f} {100 * (r['total'] / m0 - 1):+7.1f}%")
    print("  (* p fitted with a and w; the package keeps p = 2)")
    cb = cylinder_b(w0, wave0)
    rad = cb["radius"]
    print(f"  cylinder B: R {100 * rad['table']:.2f} cm in the table; its sigma {cb['sigma']:.3f} implies "
          f"{100 * rad['sigma']:.2f} cm, its volume {cb['volume']:.5f} m^3 {100 * rad['volume']:.2f} cm; p = 2 refit "
          f"with R from sigma: a {cb['variant'].amplitude:.3f}, w {cb['variant'].width:.2f}, eddy {cb['eddy']:.4f}, "
          f"total {cb['total']:.4f} N m s ({100 * (cb['total'] / m0 - 1):+.1f} %)")
    res = station_resolution(w0)
    print("  stations: geometry interpolated 10 times finer between the 21 stations: eddy "
          + ", ".join(f"{n} {res['table', n]:.4f} -> {res['fine', n]:.4f} ({100 * (res['fine', n] / res['table', n] - 1):+.1f} %)"
                      for n in ("plain", "f3_refit")) + " N m s")
    simp = simplified(meas)
    print("\nSimplified method (Kawahara et al. 2009), C_b 0.810, C_m 0.995 (outside its range 0.9-0.99), 5 deg:")
    for label, ds in simp.items():
        total = float(ds.total[0])
        print(f"  {label}: " + ", ".join(f"{c} {float(ds[c][0]):.4f}" for c in ("friction", "eddy", "lift", "wave"))
              + f", total {total:.4f} N m s, error {100 * (total / pred[label]['measured'] - 1):+.1f} %")

    if args.plot is not None:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        phi = AMPLITUDES
        fig, axes = plt.subplots(1, 2, figsize=(10, 4), sharey=True)
        for ax, (label, runs) in zip(axes, (("0 kn", ("21337", "21338")), ("15.5 kn", ("21340",)))):
            full = pred[label]["f3_refit"]
            parts = ["friction", "eddy", "lift", "wave"]
            ax.stackplot(np.degrees(phi), [full[c].values for c in parts], labels=parts, alpha=0.8)
            for run, style in zip(runs, ("k--", "k:")):
                m = meas[run]
                ax.plot(np.degrees(phi), m["B1"] + 8 / (3 * np.pi) * m["omega_n"] * phi * m["B2"], style,
                        label=f"identified {run} (law of the whole decay)")
                ax.plot([5.0], [m["B_e"]], "o", color="k" if style == "k--" else "0.5", ms=4,
                        label=f"damping_at 5 deg, {run}")
            wave_kind = "BEM" if "BEM" in full.attrs["wave_source"] else "strip"
            ax.set_title(f"KVLCC2 1:68, {label} (eddy: f3 refit on cylinders, wave: {wave_kind})", fontsize=10)
            ax.set_xlabel("roll amplitude [deg]")
        axes[0].set_ylabel("equivalent linear B44 [N m s]")
        axes[0].legend(loc="upper left", fontsize=8)
        axes[1].legend(loc="upper left", fontsize=8)
        fig.tight_layout()
        fig.savefig(args.plot, dpi=150)
        print(f"\nstacked components written to {args.plot}")
    if args.decay_plot is not None:
        decays = predicted_decays(meas, args.folder, mesh=args.mesh)
        plot_decays(decays, args.decay_plot)
        print(f"\npredicted model: omega_n {decays['omega_n']:.4f} rad/s, I_total {decays['total_inertia']:.4f} "
              f"kg m^2, BEM B44 {decays['wave_damping']:.4f} N m s; decays written to {args.decay_plot}")
        for run in ("21337", "21340"):
            d = decays[run]
            last = d["time"] >= d["time"][-1] - 10.0
            top = {k: math.degrees(np.abs(d[k][last]).max()) for k in ("measured", "plain", "f3_refit")}
            print(f"  {run}: largest roll in the last 10 s of the decay ({d['time'][-1]:.0f} s from "
                  f"{math.degrees(abs(d['measured'][0])):.2f} deg): measured {top['measured']:.2f}, "
                  f"predicted plain {top['plain']:.2f}, f3_refit {top['f3_refit']:.2f} deg")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
