"""``shiproll sgisc HULL``: second-generation intact stability checks: parametric roll and the dead-ship condition.

Parametric roll (``--speed --wave-height``, level 1 and level 2 checks 1 and 2, check 2 with
``--roll-limit-deg``) and the dead-ship condition (``--wind-area``:
level 1, the IS Code weather criterion in place of the guideline's, which was not found; level 2 with
``--scatter``) are each run where their options are given. Writes into the output folder ``report.txt`` (every
step, each guideline item that was not found, the verdicts), one NetCDF file per level run
(``parametric_level1.nc``, ``parametric_level2_check1.nc``, ``parametric_level2_check2.nc``, ``dead_ship_level1.nc``, ``dead_ship_level2.nc``),
every variable with ``units`` and ``long_name``, for parametric level 2 ``parametric_level2_check1.png`` (the wave
cases on the Mathieu chart) and ``parametric_level2_check2.png`` (the steady roll over speed), for dead-ship level 1 ``dead_ship_level1.png`` (GZ, the wind levers and the areas
a and b) and for dead-ship level 2 ``dead_ship_level2.png`` (C_S of each sea state with its bounds). The
guideline's own waves, standards, tables and wind were not found in the sources available
(:mod:`shiproll.sgisc.guideline`): give them as options; a missing standard leaves the verdict undetermined and
the report says so. Registered on the main app by :func:`register`; self-contained.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated

import typer

from .._progress import status
from ._common import console
from ._common import fail as _fail
from ._common import Depth, HullSource, Kg, Lpp, OutputFolder, Rho, Units, options_command
from .hull import load_hull

FILES = {"parametric roll, level 1": "parametric_level1.nc",
         "parametric roll, level 2 check 1": "parametric_level2_check1.nc",
         "parametric roll, level 2 check 2": "parametric_level2_check2.nc",
         "dead-ship condition, level 1": "dead_ship_level1.nc",
         "dead-ship condition, level 2": "dead_ship_level2.nc"}

# the API's words for an argument, said as the option that gives it
_CLI_WORDS = (("supply them once in a standard file (shiproll sgisc --standard-template)",
               "supply them once with --standard FILE (the empty file: shiproll sgisc --standard-template), or as "
               "options"),
              ("pass r_pr0=", "give --r-pr0"), ("pass r_pr=", "give --r-pr"),
              ("pass cases=WaveCases(...)", "give --cases FILE.csv"),
              ("pass wave_length= and wave_height=", "give --wave-length and --wave-height"),
              ("pass lateral_area= in m^2", "give --wind-area [m^2]"),
              ("pass x1=, x2=, k=, s= read from the code (or theta1=)", "give --x1, --x2, --k, --s read from the "
                                                                        "code (or --theta1-deg)"),
              ("pass them), or pass theta1= [rad]", "give them as --x1, --x2, --k, --s), or give --theta1-deg"),
              ("theta1= [rad] or the factors x1, x2, k, s", "--theta1-deg or --x1, --x2, --k, --s"),
              ("pass roll_limit= [rad]", "give --roll-limit-deg"), ("pass r_ds0=", "give --r-ds0"), ("pass diagram=", "give --scatter FILE.csv"),
              ("pass exposure= [s]", "give --hours"),
              ("pass wind_speed= (one value, one per sea state, or a function of Hs, Tz)", "give --wind-speed [m/s]"),
              ("omega_n=", "--omega-n"), ("kxx=", "--kxx"), ("zeta=", "--zeta"),
              ("lateral_area", "--wind-area"), ("wind_pressure", "--wind-pressure"), ("wind_lever", "--wind-lever"))


def _words(message: str) -> str:
    for a, b in _CLI_WORDS:
        message = message.replace(a, b)
    return message


@dataclass(frozen=True)
class SgiscOptions:
    """The options of ``shiproll sgisc``, as given (angles in degrees where the name says ``_deg``)."""

    source: HullSource = None
    kg: Kg = None
    standard: Annotated[Path, typer.Option(
        "--standard", help="TOML file of the criteria's constants and tables, each with its source (copy the "
                           "template of --standard-template and fill it)")] = None
    standard_template: Annotated[bool, typer.Option(
        "--standard-template", help="print the empty standard file (every field, every field empty) and stop: "
                                    "shiproll sgisc --standard-template > standard.toml")] = False
    # parametric roll
    speed: Annotated[float, typer.Option("--speed", help="service speed [m/s] (parametric roll)")] = None
    wave_height: Annotated[float, typer.Option(
        "--wave-height", help="wave height of parametric-roll level 1 [m] (the guideline's was not found: give "
                              "it)")] = None
    wave_length: Annotated[float, typer.Option(
        "--wave-length", help="wave length of level 1 [m] (default: the ship length)")] = None
    r_pr: Annotated[float, typer.Option(
        "--r-pr", help="standard R_PR of level 1 (not found in the sources: give it)")] = None
    cases: Annotated[Path, typer.Option(
        "--cases", help="CSV of level 2 wave cases: wave_length,wave_height,weight")] = None
    r_pr0: Annotated[float, typer.Option("--r-pr0", help="standard R_PR0 of level 2 check 1")] = None
    r_pr1: Annotated[float, typer.Option("--r-pr1", help="standard R_PR1 of level 2 check 2")] = None
    zeta: Annotated[float, typer.Option("--zeta", help="linear roll damping ratio (level 2)")] = None
    kxx: Annotated[float, typer.Option(
        "--kxx", help="roll radius of gyration [m] for omega_n = sqrt(g GM) / kxx")] = None
    omega_n: Annotated[float, typer.Option(
        "--omega-n", help="natural roll frequency [rad/s] (instead of --kxx)")] = None
    roll_limit_deg: Annotated[float, typer.Option(
        "--roll-limit-deg", help="roll amplitude limit of level 2 check 2 [deg] (not found in the sources: give it; "
                                 "without it check 2 is left out)")] = None
    quadratic_damping: Annotated[float, typer.Option(
        "--quadratic-damping", help="quadratic roll damping a [1/rad] of level 2 check 2 (beside --zeta)")] = 0.0
    periods: Annotated[int, typer.Option("--periods", help="encounter periods of each run of level 2 check 2")] = 1000
    always_level2: Annotated[bool, typer.Option(
        "--always-level2", help="run level 2 even where level 1 clears the ship")] = False
    # the hull
    draught: Annotated[float, typer.Option("--draught", help="draught [m] (default: the table's)")] = None
    depth: Depth = None
    units: Units = None
    lpp: Lpp = None
    n_crests: Annotated[int, typer.Option("--n-crests", help="crest positions over the wave length of level 1")] = 16
    # dead ship, level 1
    wind_area: Annotated[float, typer.Option(
        "--wind-area", help="dead ship: projected lateral (windage) area above the waterline [m^2] (runs the "
                            "dead-ship condition)")] = None
    wind_lever: Annotated[float, typer.Option(
        "--wind-lever", help="dead ship: Z [m], the centre of the lateral area to the centre of the underwater "
                             "lateral area (about half the draught)")] = None
    wind_pressure: Annotated[float, typer.Option(
        "--wind-pressure", help="dead ship: wind pressure P of lw1 [Pa]")] = 504.0
    theta1_deg: Annotated[float, typer.Option(
        "--theta1-deg", help="dead ship: roll-back angle theta1 [deg] (or --x1 --x2 --k --s)")] = None
    x1: Annotated[float, typer.Option(
        "--x1", help="dead ship: factor X1 (B/d) of theta1, from the code's table")] = None
    x2: Annotated[float, typer.Option(
        "--x2", help="dead ship: factor X2 (C_B) of theta1, from the code's table")] = None
    k: Annotated[float, typer.Option("--k", help="dead ship: factor k (bilge and bar keels) of theta1")] = None
    s: Annotated[float, typer.Option(
        "--s", help="dead ship: factor s (roll period T) of theta1, from the code's table")] = None
    downflooding_deg: Annotated[float, typer.Option(
        "--downflooding-deg", help="dead ship: downflooding angle theta_f [deg]")] = None
    # dead ship, level 2
    scatter: Annotated[Path, typer.Option(
        "--scatter", help="dead ship level 2: scatter diagram CSV, header 'hs,TZ1,TZ2,...' then rows 'HS,P1,P2,...' "
                          "(probabilities summing to 1)")] = None
    hours: Annotated[float, typer.Option("--hours", help="dead ship level 2: exposure in each sea state [h]")] = None
    realisations: Annotated[int, typer.Option(
        "--realisations", help="dead ship level 2: realisations per sea state")] = 100
    seed: Annotated[int, typer.Option("--seed", help="dead ship level 2: seed of all realisations")] = 0
    wind_speed: Annotated[float, typer.Option(
        "--wind-speed", help="dead ship level 2: mean beam wind speed [m/s] in every sea state (the guideline's was "
                             "not found)")] = None
    wind_coefficient: Annotated[float, typer.Option(
        "--wind-coefficient", help="dead ship level 2: heeling-moment coefficient C_m of the wind")] = 1.0
    gusts: Annotated[bool, typer.Option(
        "--gusts/--no-gusts", help="dead ship level 2: Davenport gusts on the wind")] = True
    failure_deg: Annotated[float, typer.Option(
        "--failure-deg", help="dead ship level 2: failure angle [deg] (default: capsize at the angle of vanishing "
                              "stability)")] = None
    r_ds0: Annotated[float, typer.Option(
        "--r-ds0", help="dead ship level 2: standard R_DS0 (not found: give it)")] = None
    components: Annotated[int, typer.Option(
        "--components", help="dead ship level 2: wave components per realisation (default: as many as make the roll "
                             "statistics converge)")] = None
    gust_components: Annotated[int, typer.Option(
        "--gust-components", help="dead ship level 2: gust components per realisation (default: chosen for the "
                                  "roll)")] = None
    roll_model: Annotated[Path, typer.Option(
        "--roll-model", help="dead ship level 2: the roll-model scenario written by shiproll hull (roll_model.toml): "
                             "its damping and the hull's wave moment F4 are simulated, instead of --zeta and the "
                             "effective wave slope")] = None
    rho: Rho = 1025.0
    output: OutputFolder = Path("shiproll-sgisc")

    @property
    def parametric(self) -> bool:
        """Whether parametric roll is asked for."""
        return self.speed is not None or self.wave_height is not None

    @property
    def dead_ship(self) -> bool:
        """Whether the dead-ship condition is asked for."""
        return self.wind_area is not None or any(v is not None for v in (
            self.wind_lever, self.theta1_deg, self.x1, self.x2, self.k, self.s, self.downflooding_deg, self.scatter))


def _radians(deg):
    return None if deg is None else math.radians(deg)


@options_command(SgiscOptions)
def sgisc(o: SgiscOptions):
    """Parametric roll (level 1, level 2 checks 1 and 2) and the dead-ship condition (levels 1, 2) of the second-generation
    intact stability criteria."""
    from ..sgisc import Assessment, WaveCases, template_path

    if o.standard_template:
        typer.echo(template_path().read_text(), nl=False)
        return
    std = _standard(o)
    has_diagram = o.scatter is not None or (std is not None and std.has("scatter_diagram"))
    _check_options(o, std, has_diagram)
    diagram = None
    if o.scatter is not None:
        from .seaway import read_scatter

        diagram = read_scatter(o.scatter)
    result = Assessment(standard=std)
    try:
        table = WaveCases.from_csv(o.cases) if o.cases is not None else None
        h = load_hull(o.source, units=o.units, depth=o.depth, draught=o.draught, lpp=o.lpp)
        if o.draught is None and h.draught is None:
            raise ValueError("a mesh has no design draught: give --draught [m]")
        if o.parametric:
            _add(result, _parametric_roll(o, h, std, table))
        if o.dead_ship:
            _add(result, _dead_ship(o, h, std, diagram, has_diagram))
    except (ValueError, TypeError, FileNotFoundError, OSError) as exc:
        _fail(_words(str(exc)))  # fail() prints the sentence as it is
    _write(o.output, result)


def _standard(o: SgiscOptions):
    """The hull and KG are given; the standard file read (None without one)."""
    from ..sgisc import Standard

    if o.source is None or o.kg is None:
        _fail("give the hull (a mesh or a CSV table of stations) and --kg [m]; or --standard-template for the empty "
              "standard file")
    if o.standard is None:
        return None
    try:
        return Standard.from_toml(o.standard)
    except (ValueError, FileNotFoundError) as exc:
        _fail(str(exc))  # fail() prints the sentence as it is


def _check_options(o: SgiscOptions, std, has_diagram: bool) -> None:
    """One sentence and exit code 2 where the options given do not make a check."""
    std_wave = std is not None and std.has("level1_wave")
    if not o.parametric and not o.dead_ship:
        _fail("nothing to check: give --speed and --wave-height (parametric roll) and/or --wind-area (dead ship)")
    if o.parametric and (o.speed is None or (o.wave_height is None and not std_wave)):
        _fail("parametric roll needs both --speed [m/s] and --wave-height [m] (or the level 1 wave in --standard)")
    if o.dead_ship and o.wind_lever is None:
        _fail("the dead-ship condition needs --wind-lever [m]: Z, from the centre of the lateral area to the centre "
              "of the underwater lateral area (about half the draught)")
    for name, value in (("--theta1-deg", o.theta1_deg), ("--downflooding-deg", o.downflooding_deg),
                        ("--failure-deg", o.failure_deg), ("--roll-limit-deg", o.roll_limit_deg)):
        if value is not None and not 0.0 < value <= 90.0:
            _fail(f"{name} {value:g} must lie in (0, 90] degrees")
    level2_only = [name for name, v in (("--hours", o.hours), ("--wind-speed", o.wind_speed),
                                        ("--failure-deg", o.failure_deg), ("--r-ds0", o.r_ds0)) if v is not None]
    if not has_diagram and level2_only:
        _fail(f"{', '.join(level2_only)} belong to dead-ship level 2: give its sea states with --scatter FILE.csv")
    if has_diagram and o.hours is None:
        _fail("dead-ship level 2 needs the exposure: give --hours (the guideline's exposure time was not found)")
    if o.hours is not None and o.hours <= 0:
        _fail(f"--hours {o.hours:g} is not positive; an event needs time to happen, pass the exposure in hours")


def _add(result, part) -> None:
    result.results += part.results
    result.not_built += part.not_built
    result.lacking += part.lacking


def _parametric_roll(o: SgiscOptions, h, std, table):
    """Levels 1 and 2 of parametric roll."""
    from ..sgisc import assess_parametric_roll

    if (table is not None or (std is not None and std.has("level2_cases"))) and o.omega_n is None and o.kxx is None:
        raise ValueError("level 2 needs the natural roll frequency: give --omega-n [rad/s] or --kxx [m]")
    with status("balancing the hull in the waves ...", console=console):
        return assess_parametric_roll(h, kg=o.kg, wave_height=o.wave_height, wave_length=o.wave_length,
                                      service_speed=o.speed, r_pr=o.r_pr, cases=table, r_pr0=o.r_pr0, r_pr1=o.r_pr1,
                                      zeta=o.zeta, standard=std,
                                      omega_n=o.omega_n, kxx=o.kxx, draught=o.draught, n_crests=o.n_crests,
                                      rho=o.rho, always_level2=o.always_level2,
                                      roll_limit=_radians(o.roll_limit_deg),
                                      quadratic_damping=o.quadratic_damping, periods=o.periods)


def _dead_ship(o: SgiscOptions, h, std, diagram, has_diagram: bool):
    """Levels 1 and 2 of the dead-ship condition."""
    from ..sgisc import assess_dead_ship

    level1 = dict(lateral_area=o.wind_area, wind_lever=o.wind_lever, wind_pressure=o.wind_pressure,
                  theta1=_radians(o.theta1_deg), x1=o.x1, x2=o.x2, k=o.k, s=o.s,
                  downflooding_angle=_radians(o.downflooding_deg), draught=o.draught, rho=o.rho)
    level2 = _dead_ship_level2(o) if has_diagram else None
    with status("dead-ship condition ...", console=console):
        return assess_dead_ship(h, kg=o.kg, level1=level1, diagram=diagram, level2=level2,
                                always_level2=o.always_level2, standard=std)


def _dead_ship_level2(o: SgiscOptions) -> dict:
    """The run options of dead-ship level 2: the roll-model file's model, or the damping and frequency given."""
    common = dict(exposure=3600.0 * o.hours, realisations=o.realisations, seed=o.seed)
    if o.roll_model is not None:
        from ..scenario import Scenario

        model = Scenario.load(o.roll_model).model.ship()
        if not hasattr(model, "total_inertia"):
            raise ValueError(f"{o.roll_model.name} carries no hull F4 ([model.wave_moment]) and so no total "
                             "inertia: write it with shiproll hull, or give --zeta and --omega-n instead")
        if o.zeta is not None:
            raise ValueError("--zeta and --roll-model both give the damping of dead-ship level 2: give one")
        return dict(**common, roll_model=model,
                    wind_speed=o.wind_speed, wind_coefficient=o.wind_coefficient, gusts=o.gusts, r_ds0=o.r_ds0,
                    failure_angle=_radians(o.failure_deg),
                    n_components=o.components, gust_components=o.gust_components)
    if o.zeta is None or (o.omega_n is None and o.kxx is None):
        raise ValueError("dead-ship level 2 simulates the hull's roll: give --zeta and --omega-n "
                         "[rad/s] or --kxx [m]")
    return dict(**common, zeta=o.zeta,
                omega_n=o.omega_n, kxx=o.kxx, wind_speed=o.wind_speed, wind_coefficient=o.wind_coefficient,
                gusts=o.gusts, r_ds0=o.r_ds0,
                failure_angle=_radians(o.failure_deg),
                n_components=o.components, gust_components=o.gust_components, rho=o.rho)


def _write(output: Path, result) -> None:
    """The report, one NetCDF file per level run and the figures into ``output``; the report printed."""
    output.mkdir(parents=True, exist_ok=True)
    text = _words(result.report())
    (output / "report.txt").write_text(text + "\n")
    from ..plotting import sgisc as plots
    from ._common import agg, save_figure

    agg()
    drawn = {"parametric roll, level 2 check 1": plots.check1_cases,
             "parametric roll, level 2 check 2": plots.check2_speeds,
             "dead-ship condition, level 1": plots.weather_criterion,
             "dead-ship condition, level 2": plots.sea_states}
    for r in result.results:
        r.dataset.to_netcdf(output / FILES[r.criterion], engine="h5netcdf")
        if r.criterion in drawn:
            save_figure(drawn[r.criterion](r.dataset), output / FILES[r.criterion].replace(".nc", ".png"))
    from rich.markup import escape

    console.print(escape(text))
    console.print(f"Results in [bold]{output}[/]")


def register(app) -> None:
    """Add the ``sgisc`` command to the ``shiproll`` app."""
    app.command("sgisc")(sgisc)
