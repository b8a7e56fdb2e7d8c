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
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import numpy as np
import typer
from rich.table import Table

from .._progress import status
from ._common import Depth, HullSource, Kg, Lpp, OutputFolder, Rho, Units, console, options_command
from ._common import fail as _fail

if TYPE_CHECKING:
    import xarray as xr

    from ..hull.hull import Hull
    from ..hull.rollmodel import HullRollModel
    from ..waves import HullMomentTable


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


@dataclass(frozen=True, kw_only=True)
class HullOptions:
    """The options of ``shiproll hull``, as given (headings in degrees, the wave-moment band in multiples of
    omega_n)."""

    source: HullSource
    kg: Kg
    kxx: Annotated[float, typer.Option("--kxx", help="dry roll radius of gyration [m]")]
    speed: Annotated[float, typer.Option("--speed", help="forward speed [m/s]")] = 0.0
    bilge_keels: Annotated[str, typer.Option(
        "--bilge-keels", help="BREADTH,LENGTH of each bilge keel [m], in the order of sr.hull.BilgeKeels(breadth, "
                              "length)")] = None
    draught: Annotated[float, typer.Option(
        "--draught", help="draught [m] (default: the table's, or give --displacement)")] = None
    displacement: Annotated[float, typer.Option("--displacement", help="displacement mass [kg]")] = None
    depth: Depth = None
    units: Units = None
    lpp: Lpp = None
    n_girth: Annotated[int, typer.Option(
        "--n-girth", help="panels per half-section below the waterline (section table)")] = 24
    rho: Rho = 1025.0
    damping: Annotated[str, typer.Option(
        "--damping", help="ikeda (components + BEM wave) or bem (wave only)")] = "ikeda"
    eddy: Annotated[str, typer.Option(
        "--eddy", help="eddy-making coefficient: ikeda (1978) or cylinder-fit (refit on Ikeda's 16 measured "
                       "cylinders)")] = "ikeda"
    n_omega: Annotated[int, typer.Option(
        "--n-omega", help="frequencies of the A44/B44/F4 plots, 0.4 to 2 omega_n")] = 12
    wave_amplitude: Annotated[float, typer.Option(
        "--wave-amplitude", help="regular beam wave at omega_n in the scenario [m]; 0: a decay")] = 0.0
    wave_moment_band: Annotated[str, typer.Option(
        "--wave-moment-band", help="LO,HI: frequencies of the scenario's F4 table, in multiples of omega_n")] = "0.2,5"
    wave_moment_n: Annotated[int, typer.Option(
        "--wave-moment-n", help="frequencies of the scenario's F4 table")] = 40
    headings_deg: Annotated[str, typer.Option(
        "--headings-deg", help="wave headings of the scenario's F4 table [deg], comma-separated (90: beam seas from "
                               "starboard)")] = "90"
    raos: Annotated[bool, typer.Option(
        "--raos", help="also the coupled sway-heave-roll RAOs (raos.nc; six dofs with --kyy and --kzz) at the plot "
                       "frequencies and headings 0, 45, ..., 180 deg")] = False
    kyy: Annotated[float, typer.Option("--kyy", help="dry pitch radius of gyration [m] (with --raos or --coupled)")] = None
    kzz: Annotated[float, typer.Option("--kzz", help="dry yaw radius of gyration [m] (with --raos or --coupled)")] = None
    coupled: Annotated[bool, typer.Option(
        "--coupled", help="also the coupled time-domain model (coupled_model.nc: Cummins' equations with the memory "
                          "fitted, sway-heave-roll, six dofs with --kyy and --kzz) and a [coupled] scenario "
                          "(coupled.toml) for shiproll simulate")] = False
    refine: Annotated[bool, typer.Option(
        "--refine/--no-refine", help="subdivide BEM panels coarser than the highest frequency and the draught need "
                                     "(default: a mesh file's panels yes, a section table's no); the counts are "
                                     "printed")] = None
    output: OutputFolder = Path("shiproll-hull")


@dataclass(frozen=True)
class HullRun:
    """What ``shiproll hull`` computed: the roll model, the BEM at the plot frequencies, the scenario's F4 table
    and the coupled RAOs (None without ``--raos``)."""

    hull: Hull
    roll_model: HullRollModel
    bem: xr.Dataset
    wave_moment: HullMomentTable
    motions: xr.Dataset | None = None
    coupled: object = None


@options_command(HullOptions)
def hull(o: HullOptions):
    """From a hull and its loading condition to the roll model: hydrostatics, GZ, A44/B44/F4, damping, scenario TOML."""
    if o.eddy not in ("ikeda", "cylinder-fit"):
        _fail(f"--eddy {o.eddy!r} is not known; use ikeda or cylinder-fit")
    if o.damping == "bem" and o.eddy != "ikeda":
        _fail("--eddy belongs to Ikeda's method; use --damping ikeda or drop --eddy")
    try:
        run = _compute(o, _bilge_keels(o.bilge_keels))
    except (ValueError, TypeError, FileNotFoundError, ImportError) as exc:
        _fail(str(exc))
    _write(o, run)
    _print_summary(o, run)


def _bilge_keels(text):
    """``--bilge-keels BREADTH,LENGTH`` as the roll model takes it (None without)."""
    if not text:
        return None
    parts = [float(x) for x in text.split(",")]
    if len(parts) != 2:
        raise ValueError(f"--bilge-keels {text!r} needs BREADTH,LENGTH in metres, e.g. 0.4,40")
    if parts[0] >= parts[1]:
        raise ValueError(f"--bilge-keels {text}: a keel {parts[0]:g} m broad and {parts[1]:g} m long? the order is "
                         f"BREADTH,LENGTH (as sr.hull.BilgeKeels(breadth, length)): give {parts[1]:g},{parts[0]:g}")
    return {"breadth": parts[0], "length": parts[1]}


def _compute(o: HullOptions, bk) -> HullRun:
    """The hull loaded, its roll model, the BEM at the plot frequencies, the F4 table and the RAOs asked for."""
    from ..hull.bem import radiation

    h = load_hull(o.source, units=o.units, depth=o.depth, draught=o.draught, lpp=o.lpp, n_girth=o.n_girth)
    if o.draught is None and o.displacement is None and h.draught is None:
        raise ValueError("a mesh has no design draught: give --draught [m] or --displacement [kg]")
    r = _roll_model(o, h, bk)
    omegas = np.linspace(0.4, 2.0, max(int(o.n_omega), 2)) * r.omega_n
    bem = radiation(r.hull, omegas, kg=o.kg, draught=r.draught, rho=o.rho, refine=o.refine, progress=True)
    table = _wave_moment_table(r, o.wave_moment_band, o.wave_moment_n, o.headings_deg)
    return HullRun(h, r, bem, table, _raos(o, r, omegas, bk) if o.raos else None,
                   _coupled(o, r, bk) if o.coupled else None)


def _coupled(o: HullOptions, r, bk):
    """The hull's Cummins model (six dofs with --kyy and --kzz, else sway, heave and roll)."""
    from ..coupled import DOFS
    from ..hull.cummins import cummins_model
    from ..hull.seakeeping import BEAM_SEA_DOFS

    six = o.kyy is not None and o.kzz is not None
    return cummins_model(r.hull, kg=o.kg, kxx=o.kxx, kyy=o.kyy, kzz=o.kzz, draught=r.draught, rho=o.rho,
                         free=DOFS if six else BEAM_SEA_DOFS, speed=o.speed, bilge_keels=bk, refine=o.refine,
                         damping="ikeda" if o.damping == "ikeda" else "none")


def _roll_model(o: HullOptions, h, bk):
    """The roll model of the hull in its loading condition (BEM at the natural frequency)."""
    from ..hull.rollmodel import roll_model

    with status("building the roll model (BEM at the natural frequency) ...", console=console):
        try:
            return roll_model(h, kg=o.kg, kxx=o.kxx, speed=o.speed, bilge_keels=bk, draught=o.draught,
                              displacement=o.displacement, rho=o.rho, damping=o.damping, refine=o.refine,
                              eddy_variant=o.eddy if o.damping == "ikeda" else None)
        except ModuleNotFoundError as exc:
            if "ikeda" in str(exc):
                raise ValueError("Ikeda's damping is not available in this installation; use --damping bem") from None
            raise


def _raos(o: HullOptions, r, omegas, bk):
    """The coupled RAOs at ``omegas`` and headings 0, 45, ..., 180 deg (six dofs with --kyy and --kzz)."""
    from ..hull.seakeeping import BEAM_SEA_DOFS, DOFS
    from ..hull.seakeeping import raos as coupled_raos

    six = o.kyy is not None and o.kzz is not None
    return coupled_raos(r.hull, omegas, kg=o.kg, kxx=o.kxx, kyy=o.kyy, kzz=o.kzz, draught=r.draught, rho=o.rho,
                        heading=np.radians([0.0, 45.0, 90.0, 135.0, 180.0]),
                        free=DOFS if six else BEAM_SEA_DOFS, bilge_keels=bk,
                        wave_amplitude=o.wave_amplitude if o.wave_amplitude > 0 else None,
                        damping="ikeda" if o.damping == "ikeda" else "none", refine=o.refine)


def _write(o: HullOptions, run: HullRun) -> None:
    """The tables, the NetCDF files, the plots and the roll-model scenario into the output folder."""
    from ..hull.bem import to_netcdf
    from ..scenario import roll_model_scenario

    output, r, name = o.output, run.roll_model, run.hull.name
    output.mkdir(parents=True, exist_ok=True)
    with open(output / "hydrostatics.csv", "w") as f:
        f.write("quantity,value,units,long_name\n")
        for k, v in r.hydrostatics.data_vars.items():
            f.write(f"{k},{float(v):.10g},{v.attrs['units']},\"{v.attrs['long_name']}\"\n")
    gz = r.gz
    np.savetxt(output / "gz.csv", np.column_stack([np.degrees(gz.heel_angle.values), gz.gz.values]),
               delimiter=",", header="heel_angle_deg,gz_m", comments="", fmt="%.10g")
    to_netcdf(run.bem, output / "radiation.nc")
    _plots(output, r, run.bem, name)
    if run.motions is not None:
        to_netcdf(run.motions, output / "raos.nc")
    if run.coupled is not None:
        from ..scenario import coupled_scenario

        run.coupled.to_netcdf(output / "coupled_model.nc")
        (output / "coupled.toml").write_text(coupled_scenario(run.coupled, name=f"{name}: coupled model",
                                                              model_file="coupled_model.nc",
                                                              wave_amplitude=o.wave_amplitude))
    text = roll_model_scenario(r, name=f"{name}: roll model", wave_moment=run.wave_moment,
                               wave_amplitude=o.wave_amplitude)
    (output / "roll_model.toml").write_text(text)


def _print_summary(o: HullOptions, run: HullRun) -> None:
    """The roll model's table, the RAOs' roll peak and where the files are."""
    from rich.markup import escape

    r, bem, motions, output = run.roll_model, run.bem, run.motions, o.output
    refined = f", refined from {bem.attrs['mesh_panels']}" if bem.attrs.get("refined") else ""
    table = Table(title=f"{run.hull.name}: roll model ({r.hull.n_panels} mesh panels, {bem.attrs['panels']} wetted "
                        f"in the BEM{refined})")
    table.add_column("quantity")
    table.add_column("value", justify="right")
    rows = [("displacement [kg]", f"{r.displacement:.6g}"), ("draught [m]", f"{r.draught:.5g}"),
            ("GM [m]", f"{r.gm:.5g}"), ("I_dry [kg m^2]", f"{r.dry_inertia:.6g}"),
            ("A44(omega_n) [kg m^2]", f"{r.added_inertia:.6g}"), ("omega_n [rad/s]", f"{r.omega_n:.5g}"),
            ("B44 wave [N m s]", f"{r.wave_damping:.5g}"), ("zeta", f"{r.model.zeta:.4g}"),
            ("quadratic_damping [1/rad]", f"{r.model.quadratic_damping:.4g}"),
            ("vanishing angle [deg]", f"{math.degrees(r.model.vanishing_angle):.1f}")]
    for label, value in rows:
        table.add_row(escape(label), value)
    console.print(table)
    if motions is not None:
        beam_sea = motions.sel(wave_heading=math.pi / 2, method="nearest")
        i = int(np.argmax(beam_sea.rao_amplitude.sel(dof="roll").values))
        console.print(f"coupled RAOs ({', '.join(motions.attrs['free_dofs'].split())} free) in raos.nc; beam-sea roll "
                      f"peak {float(beam_sea.rao_amplitude.sel(dof='roll')[i]):.4g} rad/m at "
                      f"{float(motions.omega[i]):.4g} rad/s")
    if run.coupled is not None:
        m = run.coupled
        errors = m.memory.report().memory_fit_error.values
        console.print(escape(f"coupled model ({', '.join(m.dofs)} free, {m.memory.order} memory states, fit error "
                             f"at most {100 * errors.max():.2f} % of each kernel's peak) in coupled_model.nc; "
                             f"natural roll frequency with A_inf {m.natural_roll_frequency:.4g} rad/s"))
        console.print(f"simulate it with: shiproll simulate {output / 'coupled.toml'}")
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
