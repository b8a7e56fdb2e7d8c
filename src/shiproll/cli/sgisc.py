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
from pathlib import Path

import typer

from .._progress import status
from ._common import console
from ._common import fail as _fail
from .hull import DEPTH, LPP, RHO, UNITS, load_hull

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


def sgisc(
    source: Path = typer.Argument(None, help="closed hull mesh (STL, OBJ, GDF, ...) or CSV table of stations"),
    kg: float = typer.Option(None, "--kg", help="height of G above the keel [m]"),
    standard: Path = typer.Option(None, "--standard", help="TOML file of the criteria's constants and tables, each "
                                  "with its source (copy the template of --standard-template and fill it)"),
    standard_template: bool = typer.Option(False, "--standard-template", help="print the empty standard file (every "
                                           "field, every field empty) and stop: shiproll sgisc --standard-template "
                                           "> standard.toml"),
    speed: float = typer.Option(None, "--speed", help="service speed [m/s] (parametric roll)"),
    wave_height: float = typer.Option(None, "--wave-height", help="wave height of parametric-roll level 1 [m] (the "
                                      "guideline's was not found: give it)"),
    wave_length: float = typer.Option(None, "--wave-length", help="wave length of level 1 [m] (default: the ship length)"),
    r_pr: float = typer.Option(None, "--r-pr", help="standard R_PR of level 1 (not found in the sources: give it)"),
    cases: Path = typer.Option(None, "--cases", help="CSV of level 2 wave cases: wave_length,wave_height,weight"),
    r_pr0: float = typer.Option(None, "--r-pr0", help="standard R_PR0 of level 2 check 1"),
    r_pr1: float = typer.Option(None, "--r-pr1", help="standard R_PR1 of level 2 check 2"),
    zeta: float = typer.Option(None, "--zeta", help="linear roll damping ratio (level 2)"),
    kxx: float = typer.Option(None, "--kxx", help="roll radius of gyration [m] for omega_n = sqrt(g GM) / kxx"),
    omega_n: float = typer.Option(None, "--omega-n", help="natural roll frequency [rad/s] (instead of --kxx)"),
    roll_limit_deg: float = typer.Option(None, "--roll-limit-deg", help="roll amplitude limit of level 2 check 2 "
                                         "[deg] (not found in the sources: give it; without it check 2 is left out)"),
    quadratic_damping: float = typer.Option(0.0, "--quadratic-damping", help="quadratic roll damping a [1/rad] of "
                                            "level 2 check 2 (beside --zeta)"),
    periods: int = typer.Option(1000, "--periods", help="encounter periods of each run of level 2 check 2"),
    always_level2: bool = typer.Option(False, "--always-level2", help="run level 2 even where level 1 clears the ship"),
    draught: float = typer.Option(None, "--draught", help="draught [m] (default: the table's)"),
    depth: float = DEPTH,
    units: str = UNITS,
    lpp: float = LPP,
    n_crests: int = typer.Option(16, "--n-crests", help="crest positions over the wave length of level 1"),
    wind_area: float = typer.Option(None, "--wind-area", help="dead ship: projected lateral (windage) area above "
                                    "the waterline [m^2] (runs the dead-ship condition)"),
    wind_lever: float = typer.Option(None, "--wind-lever", help="dead ship: Z [m], the centre of the lateral area "
                                     "to the centre of the underwater lateral area (about half the draught)"),
    wind_pressure: float = typer.Option(504.0, "--wind-pressure", help="dead ship: wind pressure P of lw1 [Pa]"),
    theta1_deg: float = typer.Option(None, "--theta1-deg", help="dead ship: roll-back angle theta1 [deg] (or --x1 "
                                     "--x2 --k --s)"),
    x1: float = typer.Option(None, "--x1", help="dead ship: factor X1 (B/d) of theta1, from the code's table"),
    x2: float = typer.Option(None, "--x2", help="dead ship: factor X2 (C_B) of theta1, from the code's table"),
    k: float = typer.Option(None, "--k", help="dead ship: factor k (bilge and bar keels) of theta1"),
    s: float = typer.Option(None, "--s", help="dead ship: factor s (roll period T) of theta1, from the code's table"),
    downflooding_deg: float = typer.Option(None, "--downflooding-deg", help="dead ship: downflooding angle "
                                           "theta_f [deg]"),
    scatter: Path = typer.Option(None, "--scatter", help="dead ship level 2: scatter diagram CSV, header "
                                 "'hs,TZ1,TZ2,...' then rows 'HS,P1,P2,...' (probabilities summing to 1)"),
    hours: float = typer.Option(None, "--hours", help="dead ship level 2: exposure in each sea state [h]"),
    realisations: int = typer.Option(100, "--realisations", help="dead ship level 2: realisations per sea state"),
    seed: int = typer.Option(0, "--seed", help="dead ship level 2: seed of all realisations"),
    wind_speed: float = typer.Option(None, "--wind-speed", help="dead ship level 2: mean beam wind speed [m/s] in "
                                     "every sea state (the guideline's was not found)"),
    wind_coefficient: float = typer.Option(1.0, "--wind-coefficient", help="dead ship level 2: heeling-moment "
                                           "coefficient C_m of the wind"),
    gusts: bool = typer.Option(True, "--gusts/--no-gusts", help="dead ship level 2: Davenport gusts on the wind"),
    failure_deg: float = typer.Option(None, "--failure-deg", help="dead ship level 2: failure angle [deg] "
                                      "(default: capsize at the angle of vanishing stability)"),
    r_ds0: float = typer.Option(None, "--r-ds0", help="dead ship level 2: standard R_DS0 (not found: give it)"),
    components: int = typer.Option(None, "--components", help="dead ship level 2: wave components per realisation "
                                   "(default: as many as make the roll statistics converge)"),
    gust_components: int = typer.Option(None, "--gust-components", help="dead ship level 2: gust components per "
                                        "realisation (default: chosen for the roll)"),
    roll_model: Path = typer.Option(None, "--roll-model", help="dead ship level 2: the roll-model scenario written "
                                    "by shiproll hull (roll_model.toml): its damping and the hull's wave moment F4 "
                                    "are simulated, instead of --zeta and the effective wave slope"),
    rho: float = RHO,
    output: Path = typer.Option(Path("shiproll-sgisc"), "-o", "--output", help="output folder"),
):
    """Parametric roll (level 1, level 2 checks 1 and 2) and the dead-ship condition (levels 1, 2) of the second-generation
    intact stability criteria."""
    from ..sgisc import Assessment, Standard, WaveCases, assess_dead_ship, assess_parametric_roll, template_path

    if standard_template:
        typer.echo(template_path().read_text(), nl=False)
        return
    if source is None or kg is None:
        _fail("give the hull (a mesh or a CSV table of stations) and --kg [m]; or --standard-template for the empty "
              "standard file")
    std = None
    if standard is not None:
        try:
            std = Standard.from_toml(standard)
        except (ValueError, FileNotFoundError) as exc:
            _fail(str(exc))  # fail() prints the sentence as it is
    std_wave = std is not None and std.has("level1_wave")
    std_diagram = std is not None and std.has("scatter_diagram")
    parametric = speed is not None or wave_height is not None
    dead_ship = wind_area is not None or any(v is not None for v in (wind_lever, theta1_deg, x1, x2, k, s,
                                                                        downflooding_deg, scatter))
    has_diagram = scatter is not None or std_diagram
    if not parametric and not dead_ship:
        _fail("nothing to check: give --speed and --wave-height (parametric roll) and/or --wind-area (dead ship)")
    if parametric and (speed is None or (wave_height is None and not std_wave)):
        _fail("parametric roll needs both --speed [m/s] and --wave-height [m] (or the level 1 wave in --standard)")
    if dead_ship and wind_lever is None:
        _fail("the dead-ship condition needs --wind-lever [m]: Z, from the centre of the lateral area to the centre "
              "of the underwater lateral area (about half the draught)")
    for name, value in (("--theta1-deg", theta1_deg), ("--downflooding-deg", downflooding_deg),
                        ("--failure-deg", failure_deg), ("--roll-limit-deg", roll_limit_deg)):
        if value is not None and not 0.0 < value <= 90.0:
            _fail(f"{name} {value:g} must lie in (0, 90] degrees")
    level2_only = [name for name, v in (("--hours", hours), ("--wind-speed", wind_speed), ("--failure-deg", failure_deg),
                                        ("--r-ds0", r_ds0)) if v is not None]
    if not has_diagram and level2_only:
        _fail(f"{', '.join(level2_only)} belong to dead-ship level 2: give its sea states with --scatter FILE.csv")
    if has_diagram and hours is None:
        _fail("dead-ship level 2 needs the exposure: give --hours (the guideline's exposure time was not found)")
    if hours is not None and hours <= 0:
        _fail(f"--hours {hours:g} is not positive; an event needs time to happen, pass the exposure in hours")
    diagram = None
    if scatter is not None:
        from .seaway import read_scatter

        diagram = read_scatter(scatter)
    result = Assessment(standard=std)
    try:
        table = WaveCases.from_csv(cases) if cases is not None else None
        h = load_hull(source, units=units, depth=depth, draught=draught, lpp=lpp)
        if draught is None and h.draught is None:
            raise ValueError("a mesh has no design draught: give --draught [m]")
        if parametric and (table is not None or (std is not None and std.has("level2_cases"))) and omega_n is None \
                and kxx is None:
            raise ValueError("level 2 needs the natural roll frequency: give --omega-n [rad/s] or --kxx [m]")
        if parametric:
            with status("balancing the hull in the waves ...", console=console):
                part = assess_parametric_roll(h, kg=kg, wave_height=wave_height, wave_length=wave_length,
                                              service_speed=speed, r_pr=r_pr, cases=table, r_pr0=r_pr0, r_pr1=r_pr1,
                                              zeta=zeta, standard=std,
                                              omega_n=omega_n, kxx=kxx, draught=draught, n_crests=n_crests,
                                              rho=rho, always_level2=always_level2,
                                              roll_limit=None if roll_limit_deg is None else math.radians(roll_limit_deg),
                                              quadratic_damping=quadratic_damping, periods=periods)
            result.results += part.results
            result.not_built += part.not_built
            result.lacking += part.lacking
        if dead_ship:
            level1 = dict(lateral_area=wind_area, wind_lever=wind_lever, wind_pressure=wind_pressure,
                          theta1=None if theta1_deg is None else math.radians(theta1_deg), x1=x1, x2=x2, k=k, s=s,
                          downflooding_angle=None if downflooding_deg is None else math.radians(downflooding_deg),
                          draught=draught, rho=rho)
            level2 = None
            if has_diagram and roll_model is not None:
                from ..scenario import Scenario

                model = Scenario.load(roll_model).model.ship()
                if not hasattr(model, "total_inertia"):
                    raise ValueError(f"{roll_model.name} carries no hull F4 ([model.wave_moment]) and so no total "
                                     "inertia: write it with shiproll hull, or give --zeta and --omega-n instead")
                if zeta is not None:
                    raise ValueError("--zeta and --roll-model both give the damping of dead-ship level 2: give one")
                level2 = dict(exposure=3600.0 * hours, realisations=realisations, seed=seed, roll_model=model,
                              wind_speed=wind_speed, wind_coefficient=wind_coefficient, gusts=gusts, r_ds0=r_ds0,
                              failure_angle=None if failure_deg is None else math.radians(failure_deg),
                              n_components=components, gust_components=gust_components)
            elif has_diagram:
                if zeta is None or (omega_n is None and kxx is None):
                    raise ValueError("dead-ship level 2 simulates the hull's roll: give --zeta and --omega-n "
                                     "[rad/s] or --kxx [m]")
                level2 = dict(exposure=3600.0 * hours, realisations=realisations, seed=seed, zeta=zeta,
                              omega_n=omega_n, kxx=kxx, wind_speed=wind_speed, wind_coefficient=wind_coefficient,
                              gusts=gusts, r_ds0=r_ds0,
                              failure_angle=None if failure_deg is None else math.radians(failure_deg),
                              n_components=components, gust_components=gust_components, rho=rho)
            with status("dead-ship condition ...", console=console):
                part = assess_dead_ship(h, kg=kg, level1=level1, diagram=diagram, level2=level2,
                                        always_level2=always_level2, standard=std)
            result.results += part.results
            result.not_built += part.not_built
            result.lacking += part.lacking
    except (ValueError, TypeError, FileNotFoundError, OSError) as exc:
        _fail(_words(str(exc)))  # fail() prints the sentence as it is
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
