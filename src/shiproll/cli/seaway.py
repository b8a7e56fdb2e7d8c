"""``shiproll seaway``: capsize and exceedance probabilities of a ship without way in irregular beam seas.

Registered on the main ``shiproll`` app by :func:`register`. Errors are one sentence and exit with code 2.
"""

from __future__ import annotations

import math
from pathlib import Path

import typer
from rich.markup import escape
from rich.table import Table

from .._progress import status
from ._common import RANGE_HELP, agg, console, fail, parse_range, save_figure

_CLI_WORDS = (("pass area= in m^2", "pass --wind-area in m^2"), ("pass lever= in m", "pass --wind-lever in m"),
              ("pass inertia= in kg m^2", "pass --inertia in kg m^2"), ("exposure=", "the exposure "),
              ("hs=", "--hs "), ("tp=", "--tp "), ("tz=", "--tz "), ("gamma=", "--gamma "))


def _words(message: str) -> str:
    for a, b in _CLI_WORDS:
        message = message.replace(a, b)
    return message


def _model(path: Path):
    import tomllib

    from ..scenario import Scenario, ScenarioError

    if not path.is_file():
        fail(f"{path}: no such scenario file; give the path of a .toml file with a [model] table")
    try:
        data = tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as exc:
        fail(f"{path}: not valid TOML ({exc}); fix the syntax at that place")
    if "model" not in data:
        fail(f"{path} has no [model] table; the seaway command simulates the model it describes")
    data = {"name": data.get("name", ""), "model": data["model"], "simulation": {"t_end": 1.0}}
    try:
        sc = Scenario.from_dict(data, source=str(path))
        return sc.name or path.stem, sc.model.ship()
    except (ScenarioError, ValueError, TypeError) as exc:
        fail(str(exc))


def seaway(
    scenario: Path = typer.Argument(..., help="scenario TOML file; its [model] is the ship (per unit inertia)"),
    hs: float = typer.Option(None, "--hs", help="significant wave height [m] (or --scatter)"),
    tp: float = typer.Option(None, "--tp", help="peak period [s] (or --tz)"),
    tz: float = typer.Option(None, "--tz", help="zero-crossing period [s] (or --tp)"),
    spectrum: str = typer.Option("jonswap", "--spectrum", help="jonswap or pm"),
    gamma: float = typer.Option(3.3, "--gamma", help="JONSWAP peak enhancement"),
    hours: float = typer.Option(..., "--hours", help="exposure time per realisation [h]"),
    realisations: int = typer.Option(100, "--realisations", help="independent realisations (wave phases)"),
    seed: int = typer.Option(0, "--seed", help="seed of all realisations"),
    alpha0: float = typer.Option(None, "--alpha0", help="effective wave-slope coefficient (default 1; for a model "
                                 "without the hull's F4)"),
    wind_speed: float = typer.Option(None, "--wind-speed", help="mean beam wind speed [m/s]"),
    wind_area: float = typer.Option(None, "--wind-area", help="lateral windage area [m^2]"),
    wind_lever: float = typer.Option(None, "--wind-lever", help="wind heeling lever [m]"),
    wind_coefficient: float = typer.Option(1.0, "--wind-coefficient", help="heeling-moment coefficient C_m"),
    gusts: bool = typer.Option(True, "--gusts/--no-gusts", help="Davenport gusts on the mean wind"),
    inertia: float = typer.Option(None, "--inertia", help="total roll inertia [kg m^2] (needed with wind)"),
    angles_deg: str = typer.Option(None, "--angles-deg", help=f"exceedance angles [deg]: {RANGE_HELP}"),
    components: int = typer.Option(None, "--components", help="wave components per realisation (default: as many "
                                   "as make the roll statistics converge)"),
    gust_components: int = typer.Option(None, "--gust-components", help="gust components per realisation (default: "
                                        "as many as make the roll statistics converge)"),
    level: float = typer.Option(0.95, "--level", help="confidence level of the intervals"),
    scatter: Path = typer.Option(None, "--scatter", help="scatter diagram CSV: header 'hs,TZ1,TZ2,...' (Tz in s), "
                                 "then rows 'HS,P1,P2,...' (Hs in m, probabilities summing to 1); instead of --hs"),
    store: Path = typer.Option(None, "--store", help="Zarr folder keeping each sea state of --scatter (a rerun resumes)"),
    scheduler: str = typer.Option(None, "--scheduler", help="dask scheduler address for the sea states of --scatter"),
    barrier_deg: float = typer.Option(None, "--barrier-deg", help="barrier angle [deg] (e.g. -20): impacts.nc too"),
    restitution: float = typer.Option(0.73, "--restitution", help="coefficient of restitution of the barrier"),
    restitution_scatter: float = typer.Option(0.0, "--restitution-scatter", help="standard deviation of e per impact"),
    output: Path = typer.Option(Path("shiproll-seaway"), "-o", "--output",
                                help="folder for seaway.nc, realisations.nc and exceedance.png"),
):
    """Realisations of a sea state (and beam wind): probability of capsize and of exceeding each angle."""
    from ..seaway import DeadShip, SeaState, Wind, exceedance, run

    from ..scenario import wave_moment_line
    from ..waves import ModelWithWaveMoment, TrueSlope

    name, model = _model(scenario)
    has_f4 = isinstance(model, ModelWithWaveMoment)
    if has_f4 and alpha0 is not None:
        fail(f"{scenario} carries the hull's wave moment (F4); --alpha0 belongs to the effective wave slope: leave it out")
    alpha0 = 1.0 if alpha0 is None else alpha0
    console.print(escape(wave_moment_line(has_f4, f"{TrueSlope.name} (alpha0 = {alpha0:g})")))
    wind_given = any(v is not None for v in (wind_speed, wind_area, wind_lever))
    if (scatter is None) == (hs is None):
        fail("give one sea state (--hs with --tp or --tz) or a scatter diagram (--scatter FILE), not both or none")
    try:
        if hours <= 0:
            fail(f"--hours {hours:g} is not positive; an event needs time to happen, pass the exposure in hours")
        angles = None if angles_deg is None else [math.radians(a) for a in parse_range("--angles-deg", angles_deg)]
        if scatter is not None:
            return _scatter(scatter, name, model, hours, realisations, seed, alpha0, inertia, angles, components,
                            level, store, scheduler, spectrum, gamma, output)
        sea = SeaState(hs=hs, tp=tp, tz=tz, spectrum=spectrum, gamma=gamma)
        wind = None
        if wind_given:
            if wind_speed is None:
                fail("--wind-area and --wind-lever need --wind-speed (the mean wind speed in m/s)")
            wind = Wind(speed=wind_speed, area=wind_area, lever=wind_lever, drag_coefficient=wind_coefficient,
                        gusts=gusts, n_components=gust_components)
        case = DeadShip(model, sea, wind=wind, alpha0=alpha0, inertia=inertia)
        with status(f"{realisations} realisations of {hours:g} h ...", console=console):
            ds = run(case, exposure=3600.0 * hours, realisations=realisations, seed=seed, angles=angles,
                     n_components=components)
        st = exceedance(ds, level=level)
        hits = None
        if barrier_deg is not None:
            hits = _impacts(case, barrier_deg, restitution, restitution_scatter, hours, realisations, seed,
                            components, level)
    except (ValueError, TypeError, ImportError) as exc:
        fail(_words(str(exc)))
    output.mkdir(parents=True, exist_ok=True)
    st.to_netcdf(output / "seaway.nc", engine="h5netcdf")
    ds.to_netcdf(output / "realisations.nc", engine="h5netcdf")
    agg()
    from ..plotting.seaway import exceedance_curve

    fig = exceedance_curve(st, title=f"{name}: Hs {sea.hs:g} m, Tp {sea.tp:.3g} s, {hours:g} h")
    png = save_figure(fig, output / "exceedance.png")
    console.print(_table(st, name))
    files = ["seaway.nc", "realisations.nc", png]
    if hits is not None:
        hits.to_netcdf(output / "impacts.nc", engine="h5netcdf")
        files.append("impacts.nc")
        console.print(f"impacts on the barrier at {barrier_deg:g} deg: {int(hits.impact_total.sum())} in "
                      f"{realisations} x {hours:g} h, {float(hits.impact_rate):.4g} per hour "
                      f"[{float(hits.impact_rate_lower):.4g}, {float(hits.impact_rate_upper):.4g}]")
    console.print(f"results ({', '.join(files)}) in [bold]{escape(str(output))}[/]")


def _impacts(case, barrier_deg, restitution, scatter, hours, realisations, seed, components, level):
    from ..barrier import Barrier, RandomRestitution
    from ..seaway import impacts

    law = RandomRestitution(restitution, scatter) if scatter > 0 else restitution
    with status(f"impacts: {realisations} realisations of {hours:g} h ...", console=console):
        return impacts(case, Barrier(math.radians(barrier_deg), law), exposure=3600.0 * hours,
                       realisations=realisations, seed=seed, n_components=components, level=level)


def read_scatter(path: Path):
    """A :class:`~shiproll.seaway.ScatterDiagram` from a CSV file (header ``hs,TZ1,...``; rows ``HS,P1,...``)."""
    import numpy as np

    from ..seaway import ScatterDiagram

    try:
        rows = [line.split(",") for line in path.read_text().splitlines() if line.strip() and not line.startswith("#")]
        head = rows[0]
        if head[0].strip().lower() != "hs":
            raise ValueError
        tz = np.array([float(x) for x in head[1:]])
        hs = np.array([float(r[0]) for r in rows[1:]])
        p = np.array([[float(x) for x in r[1:]] for r in rows[1:]])
    except OSError as exc:
        fail(f"{path}: cannot be read ({exc.strerror}); give the path of a scatter diagram CSV file")
    except (ValueError, IndexError):
        fail(f"{path} is no scatter diagram: its first line must read hs,TZ1,TZ2,... and each further line "
             "HS,P1,P2,... with as many numbers")
    return ScatterDiagram(hs=hs, tz=tz, probability=p)


def _scatter(path, name, model, hours, realisations, seed, alpha0, inertia, angles, components, level, store,
             scheduler, spectrum, gamma, output):
    import dataclasses

    from ..seaway import assess

    diagram = dataclasses.replace(read_scatter(path), spectrum=spectrum, gamma=gamma)
    with status(f"{int((diagram.probability > 0).sum())} sea states x {realisations} realisations of "
                f"{hours:g} h ...", console=console):
        ds = assess(model, diagram, exposure=3600.0 * hours, realisations=realisations, seed=seed, alpha0=alpha0,
                    inertia=inertia, angles=angles, n_components=components, level=level, store=store,
                    scheduler=scheduler)
    output.mkdir(parents=True, exist_ok=True)
    ds.to_netcdf(output / "scatter.nc", engine="h5netcdf")
    table = Table(title=escape(f"{name}: long-term, within {hours:g} h in each sea state"))
    for col in ("event", "probability", "bounds (sum of the sea states')"):
        table.add_column(escape(col), justify="left" if col == "event" else "right")
    for i, a in enumerate(ds.angle.values):
        table.add_row(f"|roll| > {math.degrees(a):g} deg", f"{float(ds.long_term_probability[i]):.4g}",
                      f"[{float(ds.long_term_probability_lower[i]):.3g}, {float(ds.long_term_probability_upper[i]):.3g}]")
    table.add_row("capsize", f"{float(ds.capsize_long_term_probability):.4g}",
                  f"[{float(ds.capsize_long_term_probability_lower):.3g}, {float(ds.capsize_long_term_probability_upper):.3g}]")
    console.print(table)
    console.print(f"results (scatter.nc) in [bold]{escape(str(output))}[/]")


def _table(st, name) -> Table:
    level = int(round(100 * float(st.attrs["confidence_level"])))
    hours = float(st.exposure) / 3600.0
    table = Table(title=escape(f"{name}: within {hours:g} h, {int(st.capsize_realisations_used)} realisations"))
    for col in ("event", "count", "probability", f"{level} % interval", "rate [1/h]", "rate constant (p)"):
        table.add_column(escape(col), justify="left" if col == "event" else "right")

    def row(label, get):
        p = get("rate_constancy_p_value")
        table.add_row(label, f"{int(get('event_count'))}", f"{get('event_probability'):.4g}",
                      f"[{get('event_probability_lower'):.3g}, {get('event_probability_upper'):.3g}]",
                      f"{3600.0 * get('event_rate'):.3g}", "-" if math.isnan(p) else f"{p:.3g}")

    for i, a in enumerate(st.angle.values):
        row(f"|roll| > {math.degrees(a):g} deg", lambda n, i=i: float(st[n].values[i]))
    row("capsize", lambda n: float(st[f"capsize_{n}"]))
    return table


def register(app) -> None:
    """Add the ``seaway`` command to the ``shiproll`` app."""
    app.command("seaway")(seaway)
