"""``shiproll seaway``: capsize and exceedance probabilities of a ship without way in irregular beam seas.

Registered on the main ``shiproll`` app by :func:`register`. Errors are one sentence and exit with code 2.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated

import typer
from rich.markup import escape
from rich.table import Table

from .._progress import status
from ._common import RANGE_HELP, agg, console, fail, options_command, parse_range, save_figure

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


@dataclass(frozen=True, kw_only=True)
class SeawayOptions:
    """The options of ``shiproll seaway``, as given (angles in degrees where the name says ``_deg``, the exposure
    in hours)."""

    scenario: Annotated[Path, typer.Argument(
        help="scenario TOML file; its [model] is the ship (per unit inertia)")]
    hs: Annotated[float, typer.Option("--hs", help="significant wave height [m] (or --scatter)")] = None
    tp: Annotated[float, typer.Option("--tp", help="peak period [s] (or --tz)")] = None
    tz: Annotated[float, typer.Option("--tz", help="zero-crossing period [s] (or --tp)")] = None
    spectrum: Annotated[str, typer.Option("--spectrum", help="jonswap or pm")] = "jonswap"
    gamma: Annotated[float, typer.Option("--gamma", help="JONSWAP peak enhancement")] = 3.3
    hours: Annotated[float, typer.Option("--hours", help="exposure time per realisation [h]")]
    realisations: Annotated[int, typer.Option(
        "--realisations", help="independent realisations (wave phases)")] = 100
    seed: Annotated[int, typer.Option("--seed", help="seed of all realisations")] = 0
    alpha0: Annotated[float, typer.Option(
        "--alpha0", help="effective wave-slope coefficient (default 1; for a model without the hull's F4)")] = None
    # beam wind
    wind_speed: Annotated[float, typer.Option("--wind-speed", help="mean beam wind speed [m/s]")] = None
    wind_area: Annotated[float, typer.Option("--wind-area", help="lateral windage area [m^2]")] = None
    wind_lever: Annotated[float, typer.Option("--wind-lever", help="wind heeling lever [m]")] = None
    wind_coefficient: Annotated[float, typer.Option(
        "--wind-coefficient", help="heeling-moment coefficient C_m")] = 1.0
    gusts: Annotated[bool, typer.Option("--gusts/--no-gusts", help="Davenport gusts on the mean wind")] = True
    inertia: Annotated[float, typer.Option(
        "--inertia", help="total roll inertia [kg m^2] (needed with wind)")] = None
    # statistics and the run
    angles_deg: Annotated[str, typer.Option("--angles-deg", help=f"exceedance angles [deg]: {RANGE_HELP}")] = None
    components: Annotated[int, typer.Option(
        "--components", help="wave components per realisation (default: as many as make the roll statistics "
                             "converge)")] = None
    gust_components: Annotated[int, typer.Option(
        "--gust-components", help="gust components per realisation (default: as many as make the roll statistics "
                                  "converge)")] = None
    level: Annotated[float, typer.Option("--level", help="confidence level of the intervals")] = 0.95
    # long term
    scatter: Annotated[Path, typer.Option(
        "--scatter", help="scatter diagram CSV: header 'hs,TZ1,TZ2,...' (Tz in s), then rows 'HS,P1,P2,...' (Hs in "
                          "m, probabilities summing to 1); instead of --hs")] = None
    store: Annotated[Path, typer.Option(
        "--store", help="Zarr folder keeping each sea state of --scatter (a rerun resumes)")] = None
    scheduler: Annotated[str, typer.Option(
        "--scheduler", help="dask scheduler address for the sea states of --scatter")] = None
    # a barrier
    barrier_deg: Annotated[float, typer.Option(
        "--barrier-deg", help="barrier angle [deg] (e.g. -20): impacts.nc too")] = None
    restitution: Annotated[float, typer.Option(
        "--restitution", help="coefficient of restitution of the barrier")] = 0.73
    restitution_scatter: Annotated[float, typer.Option(
        "--restitution-scatter", help="standard deviation of e per impact")] = 0.0
    output: Annotated[Path, typer.Option(
        "-o", "--output", help="folder for seaway.nc, realisations.nc and exceedance.png")] = Path("shiproll-seaway")

    @property
    def exposure(self) -> float:
        """The exposure of each realisation [s]."""
        return 3600.0 * self.hours


@options_command(SeawayOptions)
def seaway(o: SeawayOptions):
    """Realisations of a sea state (and beam wind): probability of capsize and of exceeding each angle."""
    name, model = _model(o.scenario)
    alpha0 = _alpha0(o, model)
    if (o.scatter is None) == (o.hs is None):
        fail("give one sea state (--hs with --tp or --tz) or a scatter diagram (--scatter FILE), not both or none")
    try:
        if o.hours <= 0:
            fail(f"--hours {o.hours:g} is not positive; an event needs time to happen, pass the exposure in hours")
        angles = None if o.angles_deg is None else [math.radians(a) for a in parse_range("--angles-deg", o.angles_deg)]
        if o.scatter is not None:
            return _scatter(o, name, model, alpha0, angles)
        case = _case(o, model, alpha0)
        ds, st, hits = _sea_state(o, case, angles)
    except (ValueError, TypeError, ImportError) as exc:
        fail(_words(str(exc)))
    _write_sea_state(o, name, case.sea, ds, st, hits)


def _alpha0(o: SeawayOptions, model) -> float:
    """The effective wave-slope coefficient (refused for a model with the hull's F4); the wave moment said."""
    from ..scenario import wave_moment_line
    from ..waves import ModelWithWaveMoment, TrueSlope

    has_f4 = isinstance(model, ModelWithWaveMoment)
    if has_f4 and o.alpha0 is not None:
        fail(f"{o.scenario} carries the hull's wave moment (F4); --alpha0 belongs to the effective wave slope: leave "
             "it out")
    alpha0 = 1.0 if o.alpha0 is None else o.alpha0
    console.print(escape(wave_moment_line(has_f4, f"{TrueSlope.name} (alpha0 = {alpha0:g})")))
    return alpha0


def _case(o: SeawayOptions, model, alpha0: float):
    """The ship in the sea state given, with the beam wind where one is given."""
    from ..seaway import DeadShip, SeaState, Wind

    sea = SeaState(hs=o.hs, tp=o.tp, tz=o.tz, spectrum=o.spectrum, gamma=o.gamma)
    wind = None
    if any(v is not None for v in (o.wind_speed, o.wind_area, o.wind_lever)):
        if o.wind_speed is None:
            fail("--wind-area and --wind-lever need --wind-speed (the mean wind speed in m/s)")
        wind = Wind(speed=o.wind_speed, area=o.wind_area, lever=o.wind_lever, drag_coefficient=o.wind_coefficient,
                    gusts=o.gusts, n_components=o.gust_components)
    return DeadShip(model, sea, wind=wind, alpha0=alpha0, inertia=o.inertia)


def _sea_state(o: SeawayOptions, case, angles):
    """``(realisations, statistics, impacts)`` of one sea state; the impacts None without a barrier."""
    from ..seaway import exceedance, run

    with status(f"{o.realisations} realisations of {o.hours:g} h ...", console=console):
        ds = run(case, exposure=o.exposure, realisations=o.realisations, seed=o.seed, angles=angles,
                 n_components=o.components)
    st = exceedance(ds, level=o.level)
    hits = _impacts(o, case) if o.barrier_deg is not None else None
    return ds, st, hits


def _write_sea_state(o: SeawayOptions, name: str, sea, ds, st, hits) -> None:
    """The statistics, the realisations, the exceedance plot (and the impacts) written; the table printed."""
    from ..plotting.seaway import exceedance_curve

    output = o.output
    output.mkdir(parents=True, exist_ok=True)
    st.to_netcdf(output / "seaway.nc", engine="h5netcdf")
    ds.to_netcdf(output / "realisations.nc", engine="h5netcdf")
    agg()
    fig = exceedance_curve(st, title=f"{name}: Hs {sea.hs:g} m, Tp {sea.tp:.3g} s, {o.hours:g} h")
    png = save_figure(fig, output / "exceedance.png")
    console.print(_table(st, name))
    files = ["seaway.nc", "realisations.nc", png]
    if hits is not None:
        hits.to_netcdf(output / "impacts.nc", engine="h5netcdf")
        files.append("impacts.nc")
        console.print(f"impacts on the barrier at {o.barrier_deg:g} deg: {int(hits.impact_total.sum())} in "
                      f"{o.realisations} x {o.hours:g} h, {float(hits.impact_rate):.4g} per hour "
                      f"[{float(hits.impact_rate_lower):.4g}, {float(hits.impact_rate_upper):.4g}]")
    console.print(f"results ({', '.join(files)}) in [bold]{escape(str(output))}[/]")


def _impacts(o: SeawayOptions, case):
    """The impacts on the barrier of ``--barrier-deg`` in the same realisations."""
    from ..barrier import Barrier, RandomRestitution
    from ..seaway import impacts

    law = RandomRestitution(o.restitution, o.restitution_scatter) if o.restitution_scatter > 0 else o.restitution
    with status(f"impacts: {o.realisations} realisations of {o.hours:g} h ...", console=console):
        return impacts(case, Barrier(math.radians(o.barrier_deg), law), exposure=o.exposure,
                       realisations=o.realisations, seed=o.seed, n_components=o.components, level=o.level)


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


def _scatter(o: SeawayOptions, name: str, model, alpha0: float, angles) -> None:
    """The long-term probabilities over the sea states of ``--scatter``, written and printed."""
    import dataclasses

    from ..seaway import assess

    diagram = dataclasses.replace(read_scatter(o.scatter), spectrum=o.spectrum, gamma=o.gamma)
    with status(f"{int((diagram.probability > 0).sum())} sea states x {o.realisations} realisations of "
                f"{o.hours:g} h ...", console=console):
        ds = assess(model, diagram, exposure=o.exposure, realisations=o.realisations, seed=o.seed, alpha0=alpha0,
                    inertia=o.inertia, angles=angles, n_components=o.components, level=o.level, store=o.store,
                    scheduler=o.scheduler)
    output, hours = o.output, o.hours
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
