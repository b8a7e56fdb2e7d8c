"""``shiproll tank-study``: the reference tank experiments as a consistency study.

Holds the coefficients of Grace, Ibrahim & Pilipchuk (2011, Part II) fixed, calibrates the excitation level and
mean to each reported free envelope, maps capsize, impacts per period and peak roll against the excitation level
for every barrier angle with the ensemble, refines the band edges at -10 deg, runs the uncertainty bands and the
restoring-shape hypothesis, and writes into the output folder ``report.md`` (the verdict first), one NetCDF file
per outcome map (``map_<family>_<speed>.nc``, every variable with ``units`` and ``long_name``), its figure
(``map_<family>_<speed>.png``) and, with the bands, ``bands.png``. Registered on the main app by :func:`register`.
"""

from __future__ import annotations

from pathlib import Path

import typer

from ._common import COMPILE_NOTE, OutputFolder, agg, console, engine_cached, save_figure
from ._common import fail as _fail


def tank_study(
    output: OutputFolder = Path("shiproll-tank-study"),
    speed: list[float] = typer.Option(None, "--speed", help="motor speed [rad/s], 2.4 or 2.8 (repeat for both; "
                                      "default both)"),
    family: list[str] = typer.Option(None, "--family", help="excitation family: single, sloshing or calibrated "
                                     "(repeat; default all three)"),
    step: float = typer.Option(0.5, "--step", help="level step of the outcome maps [1/s^2]"),
    initial: bool = typer.Option(True, "--initial/--no-initial", help="also the grid of initial conditions (the "
                                 "share that capsizes)"),
    bands: bool = typer.Option(True, "--bands/--no-bands", help="run the uncertainty bands and the restoring-shape "
                               "hypothesis (motor speed 2.4 rad/s)"),
    seeds: int = typer.Option(5, "--seeds", help="seeds of the random restitution in the bands"),
    quick: bool = typer.Option(False, "--quick", help="a small run: motor speed 2.4 rad/s, single frequency, level "
                               "step 1, no initial conditions, no bands (seconds)"),
):
    """The paper's coefficients against both its observations: free envelopes and barrier cases."""
    import math

    from ..tank_study import FAMILIES, paper, run_study

    speeds = tuple(speed) if speed else paper.MOTOR_SPEEDS
    families = tuple(family) if family else tuple(FAMILIES)
    if quick:
        speeds, families, step, initial, bands = (2.4,), ("single",), max(step, 1.0), False, False
    for s in speeds:
        if s not in paper.ENVELOPES:
            _fail(f"--speed {s:g} has no reported free envelope; give 2.4 or 2.8 rad/s")
    for f in families:
        if f not in FAMILIES:
            _fail(f"--family {f} is not an excitation family of the study; give single, sloshing or calibrated")
    if not (math.isfinite(step) and step > 0):
        _fail(f"--step {step:g} must be a positive level step in 1/s^2, e.g. 0.5")
    if seeds < 1:
        _fail(f"--seeds {seeds} must be at least 1")
    if not engine_cached():
        console.print(COMPILE_NOTE, markup=False)
    result = run_study(speeds=speeds, families=families, step=step, initial=initial, bands=bands,
                       seeds=tuple(range(seeds)), progress=lambda line: console.print(line, markup=False,
                                                                                      highlight=False))
    output.mkdir(parents=True, exist_ok=True)
    (output / "report.md").write_text(result.report())
    agg()
    from ..plotting import tank_study as plots

    for (fam, s), ds in result.maps.items():
        stem = f"map_{fam}_{s:g}"
        ds.to_netcdf(output / f"{stem}.nc", engine="h5netcdf")
        save_figure(plots.outcome_map(ds, title=f"{FAMILIES[fam]}, motor speed {s:g} rad/s"), output / f"{stem}.png")
    if result.bands:
        save_figure(plots.band_chart(result.bands, title="band at -10 deg, motor speed 2.4 rad/s"),
                    output / "bands.png")
    for line in result.verdict():
        console.print(f"- {line}", markup=False, highlight=False)
    console.print(f"report.md, the maps (NetCDF, PNG) are in {output} ({result.elapsed:.0f} s)", markup=False,
                  highlight=False)


def register(app) -> None:
    """Add ``tank-study`` to the ``shiproll`` app."""
    app.command("tank-study")(tank_study)
