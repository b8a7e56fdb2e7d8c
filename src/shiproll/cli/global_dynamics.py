"""Command line of global dynamics: ``shiproll basins``, ``shiproll erosion``, ``shiproll bifurcation``.

Registered by :mod:`shiproll.cli` through ``register(app)``. Angles are in degrees where an option
says ``-deg``, otherwise in radians; velocities in rad/s.
"""

from __future__ import annotations

from rich.markup import escape

import math
import warnings
import time
from pathlib import Path

import typer

from .._progress import status
from ._common import RANGE_HELP, Dphi, DphiDeg, PhiDeg, ScenarioFile, Tile, agg, console, parse_range, save_figure
from ._common import fail as _fail


def _grid(text):
    try:
        a, b = (int(x) for x in text.lower().split("x"))
    except ValueError:
        raise ValueError(f"--grid {text!r} must read NxM (angles x velocities), e.g. 400x400") from None
    if a < 2 or b < 2:
        raise ValueError(f"--grid {text!r} needs at least 2 cells per side, e.g. 400x400")
    return a, b


def _load(scenario):
    from ..scenario import Scenario

    model, exc, barrier, _ = Scenario.load(scenario).build()
    return model, exc, barrier


def _attractor_table(ds, itg=None):
    from rich.table import Table

    from ..ensemble import REGIMES

    table = Table(title="attractors and outcomes")
    for col in ("label", "regime", "period", "impacts/cycle", "lyapunov [1/s]", "fraction"):
        table.add_column(escape(col), justify="right")
    frac = dict(zip(ds.outcome.values.tolist(), ds.fraction.values.tolist()))
    for a in range(ds.sizes.get("attractor", 0)):
        table.add_row(str(a), REGIMES[int(ds.regime[a])], str(int(ds.period[a])), f"{float(ds.impacts_per_cycle[a]):.2f}",
                      f"{float(ds.lyapunov_exponent[a]):.3g}", f"{frac.get(a, 0.0):.4f}")
    table.add_row("-1", "capsize", "", "", "", f"{frac.get(-1, 0.0):.4f}")
    table.add_row("-2", "undecided", "", "", "", f"{frac.get(-2, 0.0):.4f}")
    return table


def _verify_one(output) -> bool:
    """Check one basin store against its digests: a line per damaged tile and a summary; True when intact."""
    from .. import basins as bs

    try:
        report, grid = bs.verify(output)
    except (ValueError, OSError) as exc_:
        _fail(str(exc_))
    for line in report.lines(grid):
        console.print(f"[bold red]damaged:[/] {line}")
    state = "finished" if report.finished and not report.todo else f"{len(report.todo)} tiles still to compute"
    console.print(f"{output}: {len(report.ok)} of {report.n_tiles} tiles match their digests; {state}"
                  + (f"; {len(report.repaired_flags)} lost tile_done flags (rewritten on the next run)"
                     if report.repaired_flags else ""))
    return report.intact


def _verify(output):
    """``shiproll basins --verify``: one line per damaged tile, exit 1 when there is one."""
    if not _verify_one(output):
        raise typer.Exit(code=1)


def _verify_erosion(output: Path):
    """``shiproll erosion --verify``: every per-scale store of the folder, exit 1 when one is damaged."""
    stores = sorted((output / "stores").glob("*.zarr"))
    if not stores:
        _fail(f"{output / 'stores'} holds no basin stores (*.zarr); give the -o folder of an erosion run")
    intact = [_verify_one(s) for s in stores]
    console.print(f"{sum(intact)} of {len(stores)} stores intact")
    if not all(intact):
        raise typer.Exit(code=1)


def velocity_range(dphi, dphi_deg):
    """The initial roll velocities [rad/s] of ``--dphi`` [rad/s] or ``--dphi-deg`` [deg/s] (one of them)."""
    if dphi is not None and dphi_deg is not None:
        raise ValueError("give the initial roll velocities once: --dphi [rad/s] or --dphi-deg [deg/s]")
    if dphi_deg is not None:
        lo, hi = parse_range("--dphi-deg", dphi_deg, bounds_only=True)
        return math.radians(float(lo)), math.radians(float(hi))
    lo, hi = parse_range("--dphi", "-3:3" if dphi is None else dphi, bounds_only=True)
    return float(lo), float(hi)


def basins(
    scenario: ScenarioFile,
    grid: str = typer.Option("200x200", "--grid", help="cells: angles x velocities, e.g. 400x400"),
    phi_deg: PhiDeg = "-40:40",
    dphi: Dphi = None,
    dphi_deg: DphiDeg = None,
    periods: int = typer.Option(100, "--periods", help="forcing periods each cell may take to settle"),
    phase_deg: float = typer.Option(0.0, "--phase-deg", help="forcing phase of the section [deg]"),
    tile: Tile = 64,
    scheduler: str = typer.Option(None, "--scheduler", help="dask.distributed scheduler ADDRESS (default: local, all cores)"),
    output: Path = typer.Option(Path("basins.zarr"), "-o", "--output", help="Zarr store (resumes a killed run)"),
    overwrite: bool = typer.Option(False, "--overwrite", help="start again in a store that holds other settings"),
    verify: bool = typer.Option(False, "--verify", help="only check the store -o against its digests (exit 1 if damaged)"),
):
    """Basin map over initial roll angle and velocity: Zarr store, PNG map and a summary table."""
    if verify:
        _verify(output)
        return
    from .. import basins as bs
    from ..plotting import basins as plots
    from ..scenario import ScenarioError

    try:
        n_phi, n_v = _grid(grid)
        lo, hi = parse_range("--phi-deg", phi_deg, bounds_only=True)
        vlo, vhi = velocity_range(dphi, dphi_deg)
        model, exc, barrier = _load(scenario)
        started = time.perf_counter()
        ds = bs.compute(model, exc, barrier, phi=(math.radians(lo), math.radians(hi), n_phi), dphi=(vlo, vhi, n_v),
                        periods=periods, phase=math.radians(phase_deg), scheduler=scheduler, store=output,
                        tile=tile, progress=True, overwrite=overwrite)
        elapsed = time.perf_counter() - started
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            itg = bs.integrity(ds)
    except (ScenarioError, ValueError, TypeError, ImportError, RuntimeError) as exc_:
        _fail(str(exc_))
    except (OSError, TimeoutError) as exc_:
        _fail(f"{type(exc_).__name__}: {exc_}; check the path, the disk and the scheduler, then rerun (the store keeps finished tiles)")
    png = output.with_suffix(".png")
    agg()
    save_figure(plots.basin_map(ds, title=f"{scenario.stem}: {n_phi}x{n_v} cells, {periods} periods"), png)
    console.print(_attractor_table(ds))
    console.print(f"GIM {float(itg.gim):.3f}, integrity factor {float(itg.integrity_factor):.3f}, "
                  f"LIM {float(itg.lim):.3f}; {elapsed:.1f} s. Store [bold]{output}[/], map [bold]{png}[/]")
    console.print(escape(f"reference of GIM, IF and LIM: {itg.attrs['reference']}"))
    for note in [itg.attrs.get("note")] + [str(w.message) for w in caught]:
        if note:
            console.print(f"[yellow]note:[/] {escape(note)}")


def erosion(
    scenario: ScenarioFile,
    amplitude_scale: str = typer.Option("0.2:2:10", "--amplitude-scale", help=f"factors on the excitation: {RANGE_HELP}"),
    grid: str = typer.Option("100x100", "--grid", help="cells per basin map: angles x velocities"),
    phi_deg: PhiDeg = "-40:40",
    dphi: Dphi = None,
    dphi_deg: DphiDeg = None,
    periods: int = typer.Option(60, "--periods", help="forcing periods per cell"),
    tile: Tile = 64,
    scheduler: str = typer.Option(None, "--scheduler", help="dask.distributed scheduler ADDRESS"),
    output: Path = typer.Option(Path("erosion"), "-o", "--output", help="folder for erosion.nc, erosion.png, stores"),
    verify: bool = typer.Option(False, "--verify", help="only check the stores in -o against their digests (exit 1 if "
                                "one is damaged)"),
):
    """Erosion profile: integrity of the safe basin against the excitation amplitude (NetCDF + PNG)."""
    if verify:
        _verify_erosion(output)
        return
    import numpy as np

    from .. import basins as bs
    from ..plotting import basins as plots
    from ..scenario import ScenarioError

    try:
        n_phi, n_v = _grid(grid)
        scales = parse_range("--amplitude-scale", amplitude_scale)
        lo, hi = parse_range("--phi-deg", phi_deg, bounds_only=True)
        vlo, vhi = velocity_range(dphi, dphi_deg)
        model, exc, barrier = _load(scenario)
        output.mkdir(parents=True, exist_ok=True)
        ero = bs.erosion(model, exc, barrier, scales=scales, phi=(math.radians(lo), math.radians(hi), n_phi),
                         dphi=(vlo, vhi, n_v), periods=periods, store=output / "stores", scheduler=scheduler,
                         tile=tile, progress=True)
    except (ScenarioError, ValueError, TypeError, ImportError, RuntimeError) as exc_:
        _fail(str(exc_))
    except (OSError, TimeoutError) as exc_:
        _fail(f"{type(exc_).__name__}: {exc_}; check the path, the disk and the scheduler, then rerun (the stores keep finished tiles)")
    ero.to_netcdf(output / "erosion.nc", engine="h5netcdf")
    agg()
    save_figure(plots.erosion_curve(ero, title=scenario.stem), output / "erosion.png")
    for s, g, f in zip(ero.amplitude_scale.values, ero.gim.values, ero.integrity_factor.values):
        console.print(f"scale {s:7.3f}   GIM {g:6.3f}   IF {f:6.3f}")
    console.print(escape(f"reference of GIM and IF: {ero.attrs['reference']}"))
    console.print(f"Results in [bold]{output}[/]")


def bifurcation(
    scenario: ScenarioFile,
    parameter: str = typer.Option(..., "--parameter", help="amplitude | omega | barrier | restitution"),
    value_range: str = typer.Option(None, "--range", help=f"values (factor, rad/s, rad or 1 by parameter): {RANGE_HELP}"),
    range_deg: str = typer.Option(None, "--range-deg", help=f"barrier angles in degrees (for --parameter barrier): {RANGE_HELP}"),
    transient: int = typer.Option(100, "--transient", help="forcing periods left out at each step"),
    record: int = typer.Option(20, "--record", help="forcing periods recorded at each step"),
    output: Path = typer.Option(Path("bifurcation"), "-o", "--output", help="folder for bifurcation.nc and .png"),
):
    """Bifurcation diagram: the parameter swept up and down with the state carried over (NetCDF + PNG)."""
    import numpy as np

    from .. import basins as bs
    from ..plotting import basins as plots
    from ..scenario import ScenarioError

    try:
        if (value_range is None) == (range_deg is None):
            raise ValueError(f"give exactly one of --range and --range-deg, each {RANGE_HELP}")
        values = parse_range("--range" if range_deg is None else "--range-deg", value_range or range_deg)
        n = values.size
        if range_deg is not None:
            if parameter != "barrier":
                raise ValueError(f"--range-deg is for --parameter barrier, got --parameter {parameter}; use --range")
            values = np.radians(values)
        model, exc, barrier = _load(scenario)
        with status(f"sweeping {parameter} over {n} values, up and down ...", console=console):
            ds = bs.bifurcation(model, exc, barrier, parameter=parameter, values=values, transient=transient,
                                record=record)
    except (ScenarioError, ValueError, TypeError, OSError, RuntimeError) as exc_:
        _fail(str(exc_))
    output.mkdir(parents=True, exist_ok=True)
    ds.to_netcdf(output / "bifurcation.nc", engine="h5netcdf")
    agg()
    save_figure(plots.bifurcation_diagram(ds, title=scenario.stem), output / "bifurcation.png")
    console.print(f"{n} steps each way; results in [bold]{output}[/]")


def register(app) -> None:
    """Add ``basins``, ``erosion`` and ``bifurcation`` to the ``shiproll`` command line."""
    app.command("basins")(basins)
    app.command("erosion")(erosion)
    app.command("bifurcation")(bifurcation)
