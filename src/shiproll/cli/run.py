"""Running scenarios from the command line: ``shiproll simulate``, ``demo`` and ``tank``."""

from __future__ import annotations

import json
import math
import time
from pathlib import Path

import typer
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn
from rich.markup import escape
from rich.table import Table

from .._progress import status
from ._common import COMPILE_NOTE, console, engine_cached
from ._common import fail as _fail

def _examples_dir() -> Path:
    return Path(__file__).parents[1] / "examples"


def write_run(scenario, result, out: Path) -> dict:
    """Write ``result.nc``, ``summary.json`` and the PNG plots of one run into ``out``."""
    from ..plotting import simulation as plotting
    from ._common import agg, save_figure

    agg()

    out.mkdir(parents=True, exist_ok=True)
    result.to_netcdf(out / "result.nc")
    forces = getattr(result, "forces", None)   # a coupled run carries its forces: the model file is not read again
    omega = scenario.forcing_omega() if scenario.coupled is None else (
        math.nan if forces is None else forces.dominant_omega())
    summary = {"case": out.name, "scenario": scenario.name, **result.summary(2 * math.pi / omega if math.isfinite(omega) else None)}
    (out / "summary.json").write_text(json.dumps(summary, indent=2))
    if scenario.coupled is not None:   # every free dof over time, impacts marked on roll
        from ..plotting.coupled import motions

        save_figure(motions(result, title=scenario.name or None), out / "motions.png")
        return summary
    save_figure(plotting.time_history(result, title=scenario.name or None), out / "time_history.png")
    save_figure(plotting.phase_portrait(result, title=scenario.name or None, skip=0.0), out / "phase_portrait.png")
    return summary


def _status_word(code) -> str:
    """The run's status in words (``ran`` to the end, ``capsized``, ...), from the one table of codes."""
    from .. import status

    try:
        code = int(code)
    except (TypeError, ValueError):
        return str(code)
    return {status.DONE: "ran", status.CAPSIZED: "capsized"}.get(code, status.MEANINGS.get(code, str(code)))


def _per_period(summary) -> str:
    """Impacts per forcing period, or "-" for a run shorter than two forcing periods (a rate of one impact in a
    0.9 s run says nothing)."""
    rate = summary.get("impacts_per_forcing_period", float("nan"))
    periods = summary["impacts"] / rate if summary.get("impacts") and rate > 0 else math.inf  # the run's forcing periods
    return "-" if not math.isfinite(rate) or periods < 2.0 else f"{rate:.3f}"


def _summary_table(rows: list[dict]) -> Table:
    """One row per run; compact (two-line headers, no vertical rules) so it reads at 80 columns, and the case
    column never cut (also when the output is piped, where rich assumes 80 columns)."""
    from rich import box

    table = Table(title="shiproll runs", box=box.SIMPLE_HEAD, pad_edge=False, padding=(0, 1, 0, 0))
    widest = max([len(str(s["case"])) for s in rows] + [4])
    # a name longer than 20 characters folds onto a second line rather than losing its end
    table.add_column("case", justify="left", overflow="fold", min_width=min(widest, 20))
    for col in ("status", "roll\nmin\n[deg]", "roll\nmax\n[deg]", "impacts", "per\nperiod", "stuck\n[s]",
                "capsize\n[s]"):
        table.add_column(escape(col), justify="right" if col != "status" else "left", no_wrap=True)
    for s in rows:
        table.add_row(
            escape(str(s["case"])), escape(_status_word(s["status"])), f"{s['min_roll_angle_deg']:.2f}",
            f"{s['max_roll_angle_deg']:.2f}", str(s["impacts"]), _per_period(s),
            f"{s['stick_time_s']:.3f}", "-" if not s["capsized"] else f"{s['capsize_time_s']:.3f}",
        )
    return table


def simulate(
    scenario: Path = typer.Argument(..., help="scenario TOML file (angles in rad, or in deg where a key ends in _deg)"),
    output: Path = typer.Option(Path("shiproll-out"), "-o", "--output", help="folder for result.nc, summary.json and PNGs"),
    t_end: float = typer.Option(None, "--t-end", help="override the end time [s]"),
):
    """Simulate a scenario; write result.nc (NetCDF), summary.json and time-history / phase-portrait PNGs (a
    [coupled] scenario: every dof in result.nc and motions.png)."""
    from ..scenario import Scenario, ScenarioError

    try:
        sc = Scenario.load(scenario)
        if t_end is not None:
            if not (math.isfinite(t_end) and t_end > sc.simulation.t_start):
                _fail(f"--t-end {t_end:g} s must be later than the start of the run, t_start = "
                      f"{sc.simulation.t_start:g} s in {scenario.name}; give a later end time")
            sc = sc.model_copy(update={"simulation": sc.simulation.model_copy(update={"t_end": t_end})})
        note = sc.wave_moment_note()
        if note:
            console.print(escape(note))
        label = f"simulating {escape(sc.name or scenario.name)} ..."
        with status(label if engine_cached() else f"{COMPILE_NOTE}; {label}", console=console):
            started = time.perf_counter()
            result = sc.run()
            elapsed = time.perf_counter() - started
        summary = write_run(sc, result, output)
    except (ScenarioError, ValueError, TypeError, OSError, RuntimeError) as exc:
        _fail(str(exc))
    console.print(_summary_table([summary]))
    console.print(f"{result.message}; {elapsed:.3f} s of computing. Results in [bold]{output}[/]")
    if not result.success:
        raise typer.Exit(code=1)


def demo(
    output: Path = typer.Option(Path("shiproll-demo"), "-o", "--output", help="folder for the demo results"),
):
    """What the package does, in a minute: a ship against an ice floe (one impact per period; chattering and
    sticking that last), the tank set-up of the reference experiments, and a basin map of safe starts."""
    from ..scenario import Scenario

    files = sorted(_examples_dir().glob("*.toml"))
    rows, shows = [], []
    if not engine_cached():
        console.print(COMPILE_NOTE)
    with Progress(TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeRemainingColumn(),
                  console=console) as progress:
        task = progress.add_task("cases", total=len(files) + 1)
        for f in files:
            sc = Scenario.load(f)
            progress.update(task, description=f"{sc.name[:34]:34s}")
            rows.append(write_run(sc, sc.run(), output / f.stem))
            shows.append((f.stem, sc.shows))
            progress.advance(task)
        progress.update(task, description=f"{'basin map':34s}")
        basin = _demo_basins(_examples_dir() / DEMO_BASIN, output / "basin_map.png")
        progress.advance(task)
    console.print(_summary_table(rows))
    for stem, text in shows:
        if text:
            console.print(escape(f"{stem}: {text}"), soft_wrap=True)
    console.print(escape(basin), soft_wrap=True)
    console.print(f"Results (result.nc, summary.json, PNGs per case; basin_map.png) are in [bold]{output.resolve()}[/]")


#: the case whose basin of safe starts the demo maps
DEMO_BASIN = "floe_bouncing.toml"


def _demo_basins(path: Path, png: Path) -> str:
    """A 48 x 48 basin map of a scenario's starts (30 forcing periods each); returns the line the demo prints."""
    from .. import basins as bs
    from ..plotting import basins as plots
    from ..scenario import Scenario
    from ._common import agg, save_figure

    sc = Scenario.load(path)
    model, exc, barrier, _ = sc.build()
    ds = bs.compute(model, exc, barrier, phi=(math.radians(-10.0), math.radians(80.0), 48), dphi=(-6.0, 6.0, 48),
                    periods=30)
    agg()
    png.parent.mkdir(parents=True, exist_ok=True)
    save_figure(plots.basin_map(ds, title=sc.name), png)
    safe = float(ds.fraction.sel(outcome=[o for o in ds.outcome.values if o >= 0]).sum())
    return (f"{path.stem}: basin map of 48 x 48 starts (-10..80 deg, -6..6 rad/s, 30 periods each): "
            f"{100 * safe:.1f} % settle on the impacting orbit, the rest capsize ({png.name})")


def tank(
    length: float = typer.Option(..., "--length", help="inside length of the tank L [m]"),
    depth: float = typer.Option(..., "--depth", help="water depth H [m]"),
    modes: int = typer.Option(3, "--modes", help="how many modes of the seed paper's even-mode formula to reach"),
):
    """Free-surface natural frequencies of a rectangular tank, k = n pi / L for n = 1 .. 2 x modes, in
    [rad/s], Hz and s, with the flap wave-maker speed [rad/s] that excites each (waves at twice the motor
    speed); marks the even modes, the only ones the seed paper's formula lists."""
    from ..tank import free_surface_frequency

    try:
        ns = list(range(1, 2 * max(modes, 1) + 1))
        rows = [(n, free_surface_frequency(length, depth, n)) for n in ns]
    except ValueError as exc:
        _fail(str(exc))
    table = Table(title=escape(f"tank L = {length:g} m, H = {depth:g} m: free-surface modes k = n pi / L"))
    for col in ("n", "shape", "omega [rad/s]", "f [Hz]", "period [s]", "wave maker [rad/s]"):
        table.add_column(escape(col), justify="right" if col != "shape" else "left", no_wrap=col == "shape")
    for n, w in rows:
        shape = "antisymmetric" if n % 2 else f"symmetric (paper m={n // 2})"
        table.add_row(str(n), shape, f"{w:.4f}", f"{w / (2 * math.pi):.4f}", f"{2 * math.pi / w:.4f}", f"{w / 2:.4f}")
    console.print(table)
    console.print("odd n: antisymmetric modes, excited most by a rolling model or a wave maker at one end; even "
                  "n = 2 m: the modes omega_m^2 = (2 m pi / L) g tanh(2 m pi H / L) the seed paper lists.")


def register(app) -> None:
    """Add ``simulate``, ``demo`` and ``tank`` to the ``shiproll`` app."""
    app.command("simulate")(simulate)
    app.command("demo")(demo)
    app.command("tank")(tank)
