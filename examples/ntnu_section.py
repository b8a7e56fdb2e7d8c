"""NTNU 2-D ship section in regular beam waves: coupled roll RAOs against the wave-flume measurements.

The model (Sundsdal, Greco, Hanssen and Lugni, NTNU 2025; data CC0, ``tests/data/ntnu-2d-section``) is a
rounded rectangle, B 0.40 m, draught 0.20 m, bilge radius 0.0512 m, that spans a 0.6 m wide flume of water
depth 1.0 m: the flow about it is two-dimensional. The section is solved here as a long prism per unit
length: Capytaine (3-D) on two prisms of the section, 1 m and 6 m long, and the difference of the two over
the 5 m added (:func:`shiproll.hull.seakeeping.per_unit_length`), so that the ends cancel. The loading is the
model's (46.8 kg over its 0.586 m, KG 0.106 m, roll radius of gyration 0.360 B; 0.303 kg more in sway),
with the flume's sway springs and the rig's dry sway damping. Roll damping was not measured: Ikeda's viscous
roll damping (friction and eddy making) is added to the radiation damping, equivalent-linear and iterated
to the roll amplitude of each run's wave. Nothing is fitted to the measurements.

Two cases are compared: scenario B (``3PPH``: sway, heave and roll free, sway on springs) and the sway-fixed
runs (``6PPH``: heave and roll free). Printed: GM, the natural roll periods with sway fixed and free, and
per run the measured roll RAO (roll amplitude over the wave slope ``k A``, camera roll), the predicted one
and their ratio, and the phases (roll against the incident wave elevation at the model's centre, cos
convention; positive roll lifts the downwave side). The measured amplitudes carry a systematic uncertainty
of about 10 % (camera against accelerometers, see the data's README); inside 4.95-5.42 rad/s the measured
roll is still growing through the reflection-free window, so those values are transient, not the steady
response: they are printed and drawn, not compared.

Usage::

    python examples/ntnu_section.py [--plot docs/_static/ntnu_section_raos.png] [--convergence]

The BEM results are cached (``$SHIPROLL_CACHE/bem`` or ``~/.cache/shiproll/bem``).
"""

from __future__ import annotations

import argparse
import csv
import math
from pathlib import Path

import numpy as np

from shiproll.hull import Hull
from shiproll.hull import seakeeping as sk

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / "tests" / "data" / "ntnu-2d-section" / "roll_rao.csv"

# model particulars (the data's README.txt)
BEAM, DRAUGHT, BILGE_RADIUS, DEPTH = 0.40, 0.20, 0.0512, 0.256   # [m]
KG = 0.106                        # static heel test [m]
KXX = 0.360 * BEAM                # dry roll radius of gyration about G (the roll axle is at G) [m]
MODEL_LENGTH = 0.586              # across the flume [m]
DISPLACEMENT = 46.8               # [kg]
SWAY_EXTRA_MASS = 0.303           # guide blocks and plate, moving in sway only [kg]
SWAY_SPRING = float(np.mean([59.21, 59.36, 59.43, 60.88]))   # static offset tests, 2 x 30 N/m nominal [N/m]
DRY_DAMPING = 8.70                # linear, sway; assumed the same in heave [N s/m]
WATER_DEPTH = 1.0                 # [m]
RHO, NU, G = 1000.0, 1.0e-6, 9.81  # fresh water (20 C)
# measured (decay tests, static heel test)
GM_MEASURED = 0.0629
T_ROLL_MEASURED = {"B": 1.26, "sway fixed": 1.28}
T_HEAVE_MEASURED = 1.17
TRANSIENT_BAND = (4.95, 5.42)      # [rad/s], as the README rounds it: the runs at 5.424 rad/s are inside
UNCERTAINTY = 0.10                 # systematic, roll amplitude (camera against accelerometers)

# the section as a long prism: two lengths, the ends cancel in the difference
# (the flow is uniform along the prism, so the stations can be far apart: 0.2 m changes the RAOs by under 0.4 %
# from 0.1 m; the girth is what converges slowly, see docs/validation.md). No lid: the first irregular frequency
# of the prisms' interior is near 9.2 rad/s, above every run but the doubtful one at 9.908 rad/s.
PRISMS = (1.0, 6.0)
N_GIRTH, DX = 24, 0.2
SCENARIOS = {
    "B": dict(series="3PPH", title="scenario B: sway, heave, roll free, sway springs",
              free=("sway", "heave", "roll"), springs={"sway": SWAY_SPRING / MODEL_LENGTH},
              dampers={"sway": DRY_DAMPING / MODEL_LENGTH, "heave": DRY_DAMPING / MODEL_LENGTH}),
    "sway fixed": dict(series="6PPH", title="sway fixed: heave and roll free",
                       free=("heave", "roll"), springs=None, dampers={"heave": DRY_DAMPING / MODEL_LENGTH}),
}
# frequencies of the measured runs (the runs of one frequency differ by under 1e-4 rad/s) and a few between
MEASURED_OMEGAS = (4.144, 5.074, 5.192, 5.424, 5.860, 6.063, 7.003, 7.832, 8.570, 9.908)
CURVE_OMEGAS = (3.5, 4.0, 4.5, 4.75, 5.0, 5.25, 5.5, 6.5, 8.0, 9.0)
OMEGAS = tuple(sorted(MEASURED_OMEGAS + CURVE_OMEGAS))
#: the mesh study: 8 to 32 panels a half-section at the frequencies of one run per case and frequency
CONVERGENCE_GIRTHS = (8, 16, 24, 32)
CONVERGENCE_RUNS = ("3012_1.csv", "3101_3.csv", "3111_2.csv", "6081_1.csv", "6101_2.csv", "6121_1.csv")
CONVERGENCE_OMEGAS = (4.144, 4.75, 5.0, 5.860, 7.003, 7.832, 8.570)   # 4.75 and 5.0 bracket the roll modes
#: the run whose separated incident wave failed (k * 0.30 m near pi, near the second sloshing mode; README)
DOUBTFUL = {"3142_1.csv"}


def section_area():
    """Submerged area of the section [m^2]: the rectangle less its two bilge corners."""
    return BEAM * DRAUGHT - 2 * BILGE_RADIUS**2 * (1 - math.pi / 4)


def prism(length, n_girth=N_GIRTH, dx=DX):
    """The section as a prism ``length`` long [m], ``n_girth`` panels a half-section, stations ``dx`` apart."""
    a = section_area()
    table = {"x": [-length / 2, length / 2], "beam": [BEAM, BEAM], "draught": [DRAUGHT, DRAUGHT],
             "area": [a, a], "bilge_radius": [BILGE_RADIUS, BILGE_RADIUS]}
    return Hull.from_sections(table, depth=DEPTH, n_girth=n_girth, n_length=int(round(length / dx)) + 1,
                              n_freeboard=2, name=f"NTNU section, prism {length:g} m")


def coefficients(omegas=OMEGAS, *, n_girth=N_GIRTH, dx=DX, lengths=PRISMS, water_depth=WATER_DEPTH, lid=False,
                 cache=True, cache_dir=None, n_threads=None, progress=True):
    """Added mass, radiation damping and wave excitation per unit length of the section (sway, heave, roll)."""
    out = []
    for length in lengths:
        out.append(sk.hydrodynamics(prism(length, n_girth, dx), omegas, kg=KG, dofs=sk.BEAM_SEA_DOFS, rho=RHO,
                                    g=G, water_depth=water_depth, lid=lid, cache=cache, cache_dir=cache_dir,
                                    n_threads=n_threads, progress=progress))
    return sk.per_unit_length(out[0], out[1], lengths[0], lengths[1])


def loading():
    """Mass and hydrostatic stiffness matrices per unit length (sway, heave, roll), Ikeda's viscous damping and GM.

    The rigid-body mass is the model's, per metre of its length; the stiffness and GM come from the section
    (the hull's exact hydrostatics at the draught, per unit length of a prism).
    """
    hull = prism(1.0)
    m = DISPLACEMENT / MODEL_LENGTH
    M = sk.mass_matrix(m, kxx=KXX, dofs=sk.BEAM_SEA_DOFS).copy()
    M.loc[dict(influenced_dof="sway", radiating_dof="sway")] += SWAY_EXTRA_MASS / MODEL_LENGTH
    C = sk.hydrostatic_stiffness(hull, kg=KG, rho=RHO, g=G, dofs=sk.BEAM_SEA_DOFS) / hull.length
    visc = sk.viscous_roll_damping(hull, kg=KG, rho=RHO, nu=NU, g=G, scale=1.0 / hull.length)
    gm = float(hull.hydrostatics(kg=KG, rho=RHO, g=G).gm)
    return M, C, visc, gm


def measurements(path=DATA):
    """The measured runs with a camera roll RAO: dicts of the columns used, omega [rad/s], phases in radians."""
    rows = []
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            if not r["roll_rao"]:
                continue   # 3102_4: no camera motions
            case = next(k for k, s in SCENARIOS.items() if s["series"] == r["scenario"])
            w = float(r["omega_rad_s"])
            rows.append(dict(case=case, file=r["file"], omega=w, wave_amplitude=float(r["wave_amplitude_m"]),
                             wave_height=float(r["wave_height_nominal_m"]), rao=float(r["roll_rao"]),
                             rao_acc=float(r["roll_rao_acc"]), phase=math.radians(float(r["roll_phase_deg_vs_wave"])),
                             transient=in_transient_band(w), doubtful=r["file"] in DOUBTFUL))
    return rows


def in_transient_band(omega):
    """Whether the measured roll at ``omega`` [rad/s] is still growing through the window (the README's band)."""
    return TRANSIENT_BAND[0] <= round(omega, 2) <= TRANSIENT_BAND[1]


def wrap(phase):
    """A phase [rad] wrapped to (-pi, pi]."""
    return math.pi - (math.pi - phase) % (2 * math.pi)


def natural_periods(hydro, M, C):
    """Natural roll period per case and the heave period [s], undamped, each mode at its own A(omega)."""
    out = {}
    for case, s in SCENARIOS.items():
        nf = sk.natural_frequencies(hydro, M, C, free=s["free"], springs=s["springs"])
        periods = dict(zip((str(d) for d in nf.dominant_dof.values), nf.natural_period.values))
        out[case] = float(periods["roll"])
        out["heave"] = float(periods["heave"])
    return out


def predict(hydro, M, C, visc, case, wave_amplitude):
    """:func:`~shiproll.hull.seakeeping.solve_motions` of one case at the frequencies of ``hydro``."""
    s = SCENARIOS[case]
    return sk.solve_motions(hydro, M, C, free=s["free"], springs=s["springs"], dampers=s["dampers"], viscous=visc,
                            wave_amplitude=wave_amplitude)


def comparison(hydro, M, C, visc, rows=None):
    """Per measured run: the predicted roll RAO per wave slope and phase at the run's frequency and wave."""
    rows = measurements() if rows is None else rows
    omegas = hydro.omega.values
    out = []
    for r in rows:
        i = int(np.argmin(np.abs(omegas - r["omega"])))
        if abs(omegas[i] - r["omega"]) > 1e-3:
            raise ValueError(f"no BEM frequency within 1e-3 rad/s of run {r['file']} ({r['omega']:.5f} rad/s)")
        res = predict(hydro.isel(omega=[i]), M, C, visc, r["case"], r["wave_amplitude"])
        rao = float(res.roll_rao_per_slope[0, 0])
        phase = wrap(float(res.rao_phase.sel(dof="roll")[0, 0]))
        out.append(dict(r, predicted=rao, ratio=rao / r["rao"], predicted_phase=phase,
                        phase_error=wrap(phase - r["phase"]), roll_amplitude=float(res.roll_amplitude[0, 0]),
                        viscous_damping=float(res.viscous_roll_damping[0, 0])))
    return out


def curves(hydro, M, C, visc, wave_amplitude=0.012, n=400):
    """Predicted RAOs of both cases on a fine frequency grid, the coefficients interpolated (cubic) in omega."""
    w = np.linspace(float(hydro.omega.min()), float(hydro.omega.max()), n)
    fine = hydro.sortby("omega").interp(omega=w, method="cubic")
    fine.attrs = hydro.attrs
    return {case: predict(fine, M, C, visc, case, wave_amplitude) for case in SCENARIOS}


def figure(hydro, M, C, visc, table, path):
    """The comparison figure (amplitudes and phases, both cases) written to ``path``."""
    import matplotlib

    matplotlib.use("Agg")
    from shiproll.plotting.seakeeping import rao_comparison

    pred = curves(hydro, M, C, visc)
    meas = {}
    for case, s in SCENARIOS.items():
        # the smaller waves first (filled markers), the larger and the doubtful run after them (open)
        rows = sorted((r for r in table if r["case"] == case), key=lambda r: (r["doubtful"], r["wave_height"]))
        meas[s["title"]] = dict(omega=[r["omega"] for r in rows], rao=[r["rao"] for r in rows],
                                phase=[r["phase"] for r in rows],
                                group=[f"{s['series']}, doubtful" if r["doubtful"] else
                                       f"{s['series']}, H {r['wave_height']:.3f} m" for r in rows])
    fig = rao_comparison({SCENARIOS[c]["title"]: ds for c, ds in pred.items()}, meas, transient_band=(TRANSIENT_BAND[0] - 0.005, TRANSIENT_BAND[1] + 0.005),
                         uncertainty=UNCERTAINTY,
                         title="NTNU 2-D section: predicted (lines, Capytaine + Ikeda, H 0.024 m) against measured roll")
    fig.savefig(path, dpi=90)
    return path


def report(hydro, M, C, visc, gm):
    """The printed comparison (what ``docs/validation.md`` shows)."""
    periods = natural_periods(hydro, M, C)
    table = comparison(hydro, M, C, visc)
    lines = [f"GM {gm:.5f} m (measured {GM_MEASURED}, {100 * (gm / GM_MEASURED - 1):+.2f} %)"]
    for case in SCENARIOS:
        t, want = periods[case], T_ROLL_MEASURED[case]
        lines.append(f"natural roll period, {case}: {t:.4f} s (measured {want}, {100 * (t / want - 1):+.2f} %)")
    lines.append(f"natural heave period: {periods['heave']:.4f} s (measured {T_HEAVE_MEASURED}, "
                 f"{100 * (periods['heave'] / T_HEAVE_MEASURED - 1):+.2f} %)")
    lines.append("")
    lines.append("| case | run | omega | H | measured | predicted | ratio | phase meas. | phase pred. | diff. | note |")
    lines.append("|---|---|---|---|---|---|---|---|---|---|---|")
    for r in table:
        note = "transient" if r["transient"] else ("doubtful" if r["doubtful"] else "")
        lines.append(f"| {r['case']} | {r['file'][:-4]} | {r['omega']:.3f} | {r['wave_height']:.3f} | {r['rao']:.3f} | "
                     f"{r['predicted']:.3f} | {r['ratio']:.3f} | {math.degrees(r['phase']):.1f} | "
                     f"{math.degrees(r['predicted_phase']):.1f} | {math.degrees(r['phase_error']):+.1f} | {note} |")
    return "\n".join(lines), periods, table


def convergence(n_girths=CONVERGENCE_GIRTHS, *, cache_dir=None, progress=True):
    """The mesh study (what ``docs/validation.md`` shows): natural roll periods and RAOs against the girth panels.

    The example's own mesh is taken at all of :data:`OMEGAS` (the same BEM as the comparison); the others at
    :data:`CONVERGENCE_OMEGAS`, which hold the same neighbours of the roll modes. Returns the table's text and
    per panel count the natural roll periods and the predicted RAOs of the runs (by file).
    """
    M, C, visc, _ = loading()
    rows = [r for r in measurements() if r["file"] in CONVERGENCE_RUNS]
    lines = ["| panels a half-section | panels, 1 m / 6 m prism | T roll, B | T roll, sway fixed | "
             + " | ".join(f"{r['case']} {r['omega']:.3f}" for r in rows) + " |",
             "|---" * (4 + len(rows)) + "|"]
    values = {}
    for n in n_girths:
        omegas = OMEGAS if n == N_GIRTH else CONVERGENCE_OMEGAS
        hydro = coefficients(omegas, n_girth=n, cache_dir=cache_dir, progress=progress)
        periods = natural_periods(hydro, M, C)
        table = comparison(hydro, M, C, visc, rows)
        lines.append(f"| {n} | {hydro.attrs['panels_short']} / {hydro.attrs['panels']} | {periods['B']:.4f} | "
                     f"{periods['sway fixed']:.4f} | " + " | ".join(f"{r['predicted']:.4f}" for r in table) + " |")
        values[n] = dict(periods, **{r["file"]: r["predicted"] for r in table})
    return "\n".join(lines), values


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n-girth", type=int, default=N_GIRTH, help="panels per half-section below the waterline")
    parser.add_argument("--dx", type=float, default=DX, help="spacing of the prisms' stations [m]")
    parser.add_argument("--plot", type=Path, default=None, help="write the RAO comparison figure here (PNG)")
    parser.add_argument("--convergence", action="store_true",
                        help="also print the mesh study (8 to 32 panels a half-section; about 10 min on 2 cores)")
    args = parser.parse_args(argv)
    hydro = coefficients(n_girth=args.n_girth, dx=args.dx)
    M, C, visc, gm = loading()
    text, _, table = report(hydro, M, C, visc, gm)
    print(f"NTNU 2-D section per unit length: prisms {PRISMS[0]:g} m and {PRISMS[1]:g} m, "
          f"{hydro.attrs['panels_short']} and {hydro.attrs['panels']} panels ({args.n_girth} a half-section, "
          f"stations {args.dx:g} m apart, no lid), "
          f"water depth {WATER_DEPTH} m; measured amplitudes +-{100 * UNCERTAINTY:.0f} % systematic")
    print(text)
    if args.plot is not None:
        print(f"figure written to {figure(hydro, M, C, visc, table, args.plot)}")
    if args.convergence:
        print()
        print("roll RAO per wave slope against the mesh (stations 0.2 m apart, no lid):")
        print(convergence()[0])
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
