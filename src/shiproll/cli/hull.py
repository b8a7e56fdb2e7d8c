"""``shiproll hull MESH_OR_TABLE``: from a hull and its loading condition to a roll model and its parts.

Writes into the output folder: ``hydrostatics.csv``, ``gz.csv`` and ``gz.png``, ``radiation.nc`` and
``radiation.png`` (A44, B44, |F4| against frequency), with ``--raos`` ``raos.nc`` (coupled RAOs), ``damping.png`` (Ikeda's components against
amplitude, stacked, when Ikeda's method is used) and ``roll_model.toml``, a scenario that
``shiproll simulate`` takes as it is (a roll decay, or regular beam waves with ``--wave-amplitude``); it carries
the hull's wave moment F4 against frequency and heading (``[model.wave_moment]``, written by
:func:`shiproll.scenario.roll_model_scenario`), which ``simulate``, ``seaway`` and ``sgisc`` use.
Registered on the main app by :func:`register`; self-contained.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import typer
from rich.table import Table

from .._progress import status
from ._common import console
from ._common import fail as _fail


# the options of every command that loads a hull (``hull``, ``sgisc``)
SOURCE = typer.Argument(..., help="closed hull mesh (STL, OBJ, GDF, ...) or CSV table of stations")
KG = typer.Option(..., "--kg", help="height of G above the keel [m]")
DEPTH = typer.Option(None, "--depth", help="deck height above the keel [m] for a section table")
UNITS = typer.Option(None, "--units", help="length unit of a mesh file: m, cm, mm, ft, in (default: m); a section "
                     "table is in metres")
LPP = typer.Option(None, "--lpp", help="length between perpendiculars [m] (default: waterline length)")
RHO = typer.Option(1025.0, "--rho", help="water density [kg/m^3]")


def load_hull(source: Path, *, units=None, depth=None, draught=None, lpp=None, n_girth=24):
    """A Hull from a mesh file or a CSV section table (by the file's extension).

    ``units`` (default m) applies to a mesh file only and is refused for a table; a table without ``depth`` gets
    the deck at 1.5 times its draught, and a line says so.
    """
    from ..hull.hull import Hull

    if source.suffix.lower() in (".csv", ".txt"):
        if units is not None:
            raise ValueError(f"--units applies to mesh files only; a section table is read in metres, so drop "
                             f"--units {units}")
        h = Hull.from_sections(source, depth=depth, lpp=lpp, n_girth=n_girth)
        if depth is None:
            console.print(f"depth: 1.5 x draught = 1.5 x {h.draught:.4g} m = {h.depth:.4g} m assumed; give --depth",
                          highlight=False, soft_wrap=True)
        return h
    return Hull.from_mesh(source, units=units or "m", draught=draught, lpp=lpp)


def _plots(out: Path, result, bem, title):
    from ..plotting import hull as plots
    from ._common import agg, save_figure

    agg()
    save_figure(plots.gz_curve(result, title=title), out / "gz.png")
    save_figure(plots.radiation(bem, result.omega_n, title=title), out / "radiation.png")
    if result.damping is not None:
        save_figure(plots.damping_components(result, title=title), out / "damping.png")


def hull(
    source: Path = SOURCE,
    kg: float = KG,
    kxx: float = typer.Option(..., "--kxx", help="dry roll radius of gyration [m]"),
    speed: float = typer.Option(0.0, "--speed", help="forward speed [m/s]"),
    bilge_keels: str = typer.Option(None, "--bilge-keels", help="BREADTH,LENGTH of each bilge keel [m], in the order of "
                                    "sr.hull.BilgeKeels(breadth, length)"),
    draught: float = typer.Option(None, "--draught", help="draught [m] (default: the table's, or give --displacement)"),
    displacement: float = typer.Option(None, "--displacement", help="displacement mass [kg]"),
    depth: float = DEPTH,
    units: str = UNITS,
    lpp: float = LPP,
    n_girth: int = typer.Option(24, "--n-girth", help="panels per half-section below the waterline (section table)"),
    rho: float = RHO,
    damping: str = typer.Option("ikeda", "--damping", help="ikeda (components + BEM wave) or bem (wave only)"),
    eddy: str = typer.Option("ikeda", "--eddy", help="eddy-making coefficient: ikeda (1978) or cylinder-fit (refit on "
                             "Ikeda's 16 measured cylinders)"),
    n_omega: int = typer.Option(12, "--n-omega", help="frequencies of the A44/B44/F4 plots, 0.4 to 2 omega_n"),
    wave_amplitude: float = typer.Option(0.0, "--wave-amplitude", help="regular beam wave at omega_n in the scenario [m]; 0: a decay"),
    wave_moment_band: str = typer.Option("0.2,5", "--wave-moment-band", help="LO,HI: frequencies of the scenario's F4 "
                                         "table, in multiples of omega_n"),
    wave_moment_n: int = typer.Option(40, "--wave-moment-n", help="frequencies of the scenario's F4 table"),
    headings_deg: str = typer.Option("90", "--headings-deg", help="wave headings of the scenario's F4 table [deg], "
                                     "comma-separated (90: beam seas from starboard)"),
    raos: bool = typer.Option(False, "--raos", help="also the coupled sway-heave-roll RAOs (raos.nc; six dofs with "
                              "--kyy and --kzz) at the plot frequencies and headings 0, 45, ..., 180 deg"),
    kyy: float = typer.Option(None, "--kyy", help="dry pitch radius of gyration [m] (with --raos)"),
    kzz: float = typer.Option(None, "--kzz", help="dry yaw radius of gyration [m] (with --raos)"),
    refine: bool = typer.Option(None, "--refine/--no-refine", help="subdivide BEM panels coarser than the highest "
                                "frequency and the draught need (default: a mesh file's panels yes, a section "
                                "table's no); the counts are printed"),
    output: Path = typer.Option(Path("shiproll-hull"), "-o", "--output", help="output folder"),
):
    """From a hull and its loading condition to the roll model: hydrostatics, GZ, A44/B44/F4, damping, scenario TOML."""
    from ..hull.bem import radiation
    from ..hull.rollmodel import roll_model

    bk = None
    if eddy not in ("ikeda", "cylinder-fit"):
        _fail(f"--eddy {eddy!r} is not known; use ikeda or cylinder-fit")
    if damping == "bem" and eddy != "ikeda":
        _fail("--eddy belongs to Ikeda's method; use --damping ikeda or drop --eddy")
    try:
        if bilge_keels:
            parts = [float(x) for x in bilge_keels.split(",")]
            if len(parts) != 2:
                raise ValueError(f"--bilge-keels {bilge_keels!r} needs BREADTH,LENGTH in metres, e.g. 0.4,40")
            if parts[0] >= parts[1]:
                raise ValueError(f"--bilge-keels {bilge_keels}: a keel {parts[0]:g} m broad and {parts[1]:g} m long? "
                                 f"the order is BREADTH,LENGTH (as sr.hull.BilgeKeels(breadth, length)): give "
                                 f"{parts[1]:g},{parts[0]:g}")
            bk = {"breadth": parts[0], "length": parts[1]}
        h = load_hull(source, units=units, depth=depth, draught=draught, lpp=lpp, n_girth=n_girth)
        if draught is None and displacement is None and h.draught is None:
            raise ValueError("a mesh has no design draught: give --draught [m] or --displacement [kg]")
        with status("building the roll model (BEM at the natural frequency) ...", console=console):
            try:
                r = roll_model(h, kg=kg, kxx=kxx, speed=speed, bilge_keels=bk, draught=draught,
                               displacement=displacement, rho=rho, damping=damping, refine=refine,
                               eddy_variant=eddy if damping == "ikeda" else None)
            except ModuleNotFoundError as exc:
                if "ikeda" in str(exc):
                    raise ValueError("Ikeda's damping is not available in this installation; use --damping bem") from None
                raise
        omegas = np.linspace(0.4, 2.0, max(int(n_omega), 2)) * r.omega_n
        bem = radiation(r.hull, omegas, kg=kg, draught=r.draught, rho=rho, refine=refine, progress=True)
        table = _wave_moment_table(r, wave_moment_band, wave_moment_n, headings_deg)
        motions = None
        if raos:
            from ..hull.seakeeping import BEAM_SEA_DOFS, DOFS
            from ..hull.seakeeping import raos as coupled_raos

            six = kyy is not None and kzz is not None
            motions = coupled_raos(r.hull, omegas, kg=kg, kxx=kxx, kyy=kyy, kzz=kzz, draught=r.draught, rho=rho,
                                   heading=np.radians([0.0, 45.0, 90.0, 135.0, 180.0]),
                                   free=DOFS if six else BEAM_SEA_DOFS, bilge_keels=bk,
                                   wave_amplitude=wave_amplitude if wave_amplitude > 0 else None,
                                   damping="ikeda" if damping == "ikeda" else "none", refine=refine)
    except (ValueError, TypeError, FileNotFoundError, ImportError) as exc:
        _fail(str(exc))
    output.mkdir(parents=True, exist_ok=True)
    hyd = r.hydrostatics
    with open(output / "hydrostatics.csv", "w") as f:
        f.write("quantity,value,units,long_name\n")
        for k, v in hyd.data_vars.items():
            f.write(f"{k},{float(v):.10g},{v.attrs['units']},\"{v.attrs['long_name']}\"\n")
    gz = r.gz
    np.savetxt(output / "gz.csv", np.column_stack([np.degrees(gz.heel_angle.values), gz.gz.values]),
               delimiter=",", header="heel_angle_deg,gz_m", comments="", fmt="%.10g")
    from ..hull.bem import to_netcdf

    to_netcdf(bem, output / "radiation.nc")
    _plots(output, r, bem, h.name)
    if motions is not None:
        to_netcdf(motions, output / "raos.nc")
    from ..scenario import roll_model_scenario

    text = roll_model_scenario(r, name=f"{h.name}: roll model", wave_moment=table, wave_amplitude=wave_amplitude)
    (output / "roll_model.toml").write_text(text)
    refined = f", refined from {bem.attrs['mesh_panels']}" if bem.attrs.get("refined") else ""
    table = Table(title=f"{h.name}: roll model ({r.hull.n_panels} mesh panels, {bem.attrs['panels']} wetted in the "
                        f"BEM{refined})")
    table.add_column("quantity")
    table.add_column("value", justify="right")
    rows = [("displacement [kg]", f"{r.displacement:.6g}"), ("draught [m]", f"{r.draught:.5g}"),
            ("GM [m]", f"{r.gm:.5g}"), ("I_dry [kg m^2]", f"{r.dry_inertia:.6g}"),
            ("A44(omega_n) [kg m^2]", f"{r.added_inertia:.6g}"), ("omega_n [rad/s]", f"{r.omega_n:.5g}"),
            ("B44 wave [N m s]", f"{r.wave_damping:.5g}"), ("zeta", f"{r.model.zeta:.4g}"),
            ("quadratic_damping [1/rad]", f"{r.model.quadratic_damping:.4g}"),
            ("vanishing angle [deg]", f"{math.degrees(r.model.vanishing_angle):.1f}")]
    from rich.markup import escape

    for label, value in rows:
        table.add_row(escape(label), value)
    console.print(table)
    if motions is not None:
        beam_sea = motions.sel(wave_heading=math.pi / 2, method="nearest")
        i = int(np.argmax(beam_sea.rao_amplitude.sel(dof="roll").values))
        console.print(f"coupled RAOs ({', '.join(motions.attrs['free_dofs'].split())} free) in raos.nc; beam-sea roll peak "
                      f"{float(beam_sea.rao_amplitude.sel(dof='roll')[i]):.4g} rad/m at {float(motions.omega[i]):.4g} rad/s")
    console.print(f"Results in [bold]{output}[/]; simulate with: shiproll simulate {output / 'roll_model.toml'}")


def _wave_moment_table(r, band, n, headings):
    """The hull's F4 over ``band`` (LO,HI in multiples of omega_n) at ``n`` frequencies and each heading [deg]."""
    from ..waves import HullMomentTable

    try:
        lo, hi = (float(x) for x in band.split(","))
        heads = [math.radians(float(x)) for x in headings.split(",")]
    except ValueError:
        raise ValueError(f"--wave-moment-band {band!r} needs LO,HI (multiples of omega_n, e.g. 0.2,5) and "
                         f"--headings-deg {headings!r} numbers in degrees separated by commas") from None
    if not 0.0 < lo < hi or int(n) < 2:
        raise ValueError(f"--wave-moment-band {band} needs 0 < LO < HI and --wave-moment-n at least 2, got n = {n}")
    grid = np.linspace(lo, hi, int(n)) * r.omega_n
    f4 = np.array([r.excitation_moment(grid, h) for h in heads])
    return HullMomentTable(grid, np.array(heads), f4, r.total_inertia)


def register(app) -> None:
    """Add the ``hull`` command to the ``shiproll`` app."""
    app.command("hull")(hull)
