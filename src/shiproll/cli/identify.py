"""``shiproll identify decay|waves|restitution|forced``: fitted values with errors, an overlay plot, fit.json and a
scenario file that reproduces the fit (checked by loading it back)."""

from __future__ import annotations

import json
import math
import warnings
from pathlib import Path

import typer
from rich.markup import escape
from rich.table import Table

from ._common import agg as _agg
from ._common import (AngleColumn, AngleUnits, NanPolicy, ResultsFolder, TimeColumn, cli_words, console, fail,
                      load_angle_record, save_figure)
from ..identify import scenario_out as so

identify_app = typer.Typer(help="Identify the model from measured records: free decay, waves, restitution, forced roll; "
                           "angles in rad unless an option ends in -deg.",
                           no_args_is_help=True)

def _split(text: str) -> tuple:
    return tuple(p.strip() for p in text.split(",") if p.strip())


def _print_fit(fit, title: str) -> None:
    tab = Table(title=escape(title))
    for col in ("parameter", "value", "std. error", "rel. error", "units", "in degrees"):
        tab.add_column(col, justify="left" if col in ("parameter", "units") else "right")
    for name, value in fit.params.items():
        err = fit.stderr.get(name, 0.0)
        varied = name in fit.var_names or name in fit.derived
        rel = f"{100 * abs(err / value):.2f} %" if varied and value and math.isfinite(err) else "-"
        unit = fit.units.get(name, "")
        deg = f"{math.degrees(value):.4g} deg" if unit == "rad" else ""  # angles as the notes give them
        tab.add_row(name, f"{value:.6g}", f"{err:.3g}" if varied else "fixed", rel, escape(unit), deg)
    console.print(tab)
    console.print(escape(f"{fit.message}; reduced chi-square {fit.redchi:.4g} over {fit.ndata} points"))
    for note in getattr(fit, "notes", ()):
        console.print(f"[yellow]note:[/] {escape(cli_words(str(note)))}")


def _finish(out: Path, fit, files: list, extra: dict | None = None) -> None:
    data = {**fit.to_dict(), **(extra or {}), "files": files}
    (out / "fit.json").write_text(json.dumps(data, indent=2))
    console.print(f"fit.json and {', '.join(files)} in [bold]{out}[/]")


def _base(path: Path | None):
    if path is None:
        return None
    from ..scenario import Scenario, ScenarioError

    try:
        return Scenario.load(path)
    except ScenarioError as exc:
        fail(cli_words(str(exc)))


def _strip(d):
    if isinstance(d, dict):
        return {k: _strip(v) for k, v in d.items() if v is not None and v != []}
    if isinstance(d, list):
        return [_strip(x) for x in d]
    return d


def _write(out: Path, name: str, data: dict, comment: str) -> str:
    from ..scenario import ScenarioError

    try:
        so.write_scenario(out / name, data, comment)
    except ScenarioError as exc:  # a bug here, not the user's: say so plainly
        fail(f"the scenario written to {out / name} does not load back ({exc}); please report this")
    return name


@identify_app.command("decay")
def decay(
    record: Path = typer.Argument(..., help="CSV record of a free-decay test"),
    angle_column: AngleColumn = "phi", angle_units: AngleUnits = "rad", time_column: TimeColumn = "time",
    nan_policy: NanPolicy = "raise",
    parts: str = typer.Option("linear,quadratic", "--parts", help="damping parts: linear, quadratic, cubic, coulomb"),
    restoring: str = typer.Option("linear", "--restoring", help="linear, or cubic to fit restoring_3 too"),
    release: float = typer.Option(None, "--release", help="release time [s]; found from the record by default"),
    t_end: float = typer.Option(None, "--t-end", help="last time used [s]"),
    refine: bool = typer.Option(True, "--refine/--no-refine", help="fit the simulated decay to the record"),
    at_deg: float = typer.Option(None, "--at-deg", help="also the equivalent damping ratio at this roll amplitude "
                                 "[deg], fitted on the half cycles within a factor 1.41 of it"),
    output: ResultsFolder = Path("shiproll-decay"),
):
    """Free decay: natural frequency and damping with errors; overlay plot and a scenario that reproduces it."""
    from ..identify import damping_at, roll_decay

    t, phi, ds = load_angle_record(record, angle_column, angle_units, time_column, nan_policy, degrees_is_error=True)
    try:
        with warnings.catch_warnings():  # the same sentence is printed below as a note
            warnings.filterwarnings("ignore", message="the residual is structured")
            fit = roll_decay(t, phi, parts=_split(parts), restoring=restoring, release=release, t_end=t_end,
                             refine=refine)
        local = None
        if at_deg is not None:
            if not (math.isfinite(at_deg) and 0.0 < at_deg < 90.0):
                fail(f"--at-deg {at_deg:g} must be a roll amplitude between 0 and 90 deg")
            local = damping_at(t, phi, math.radians(at_deg), parts=_split(parts), release=release, t_end=t_end)
    except ValueError as exc:
        fail(cli_words(str(exc)))
    _print_fit(fit, f"free decay {record.name}")
    extra = {"offset_rad": fit.offset, "damped_omega_rad_s": fit.damped_omega}
    if local is not None:
        whole = fit.equivalent_damping_ratio(local.amplitude)
        console.print(f"{escape(local.sentence())}; the law fitted to the whole decay gives {whole:.6f} there")
        extra.update({"at_deg": at_deg, "equivalent_damping_ratio_at": local.equivalent_damping_ratio,
                      "equivalent_damping_ratio_at_stderr": local.stderr,
                      "equivalent_damping_ratio_at_window_s": [local.start, local.stop],
                      "equivalent_damping_ratio_whole_law": whole})
    output.mkdir(parents=True, exist_ok=True)
    _agg()
    files = [save_figure(fit.plot(title=f"{record.name}: free decay"), output / "decay_fit.png")]
    data = {"name": f"free decay identified from {record.name}",
            "description": f"roll angles from the offset {fit.offset:.6g} rad of the record; release at "
                           f"t = {fit.release_time:.6g} s",
            "model": so.model_table(fit.model),
            "simulation": so.simulation_table(fit.release_time, float(fit.t[-1]), fit.release_angle, 0.0,
                                              float(ds.attrs["sampling_interval"]))}
    files.append(_write(output, "scenario.toml", data, f"shiproll identify decay {record.name}: reproduces the fit"))
    _finish(output, fit, files, extra)


@identify_app.command("waves")
def waves(
    gauge: Path = typer.Argument(..., help="CSV record of a wave gauge"),
    column: str = typer.Option("eta", "--column", help="column holding the wave elevation"),
    units: str = typer.Option("m", "--units", help="unit of that column: m, cm or mm"),
    time_column: TimeColumn = "time",
    n: int = typer.Option(2, "--n", help="number of wave components"),
    alpha0: float = typer.Option(1.0, "--alpha0", help="effective wave-slope coefficient of the scenario"),
    omega_n: float = typer.Option(None, "--omega-n", help="natural frequency [rad/s] of a bare model for the scenario"),
    base: Path = typer.Option(None, "--scenario", help="scenario whose model and run the waves are put into"),
    output: ResultsFolder = Path("shiproll-waves"),
):
    """Wave components of a gauge record; writes the scenario (with --scenario or --omega-n) or waves.toml."""
    from ..io import read_record
    from ..identify import wave_components

    try:
        ds = read_record(gauge, columns={"wave_elevation": column}, units={column: units}, time=time_column)
        fit = wave_components(ds.time.values, ds.wave_elevation.values, n=n)
    except (OSError, ValueError) as exc:
        fail(cli_words(str(exc)))
    _print_fit(fit, f"wave components of {gauge.name}")
    output.mkdir(parents=True, exist_ok=True)
    _agg()
    files = [save_figure(fit.plot(title=f"{gauge.name}: {n} components"), output / "waves_fit.png")]
    waves_tab = so.waves_table(fit.excitation(alpha0=alpha0))
    sc = _base(base)
    t = ds.time.values
    if sc is not None or omega_n is not None:
        data = _strip(sc.model_dump()) if sc is not None else {
            "model": {"omega_n": omega_n}, "simulation": so.simulation_table(t[0], t[-1], 0.0, 0.0)}
        data["name"] = f"waves identified from {gauge.name}"
        data["excitation"] = {"waves": waves_tab}
        files.append(_write(output, "scenario.toml", data, f"shiproll identify waves {gauge.name}"))
    else:
        text = so.dumps({"excitation": {"waves": waves_tab}},
                        f"waves identified from {gauge.name}; paste into a scenario (or pass --scenario / --omega-n)")
        (output / "waves.toml").write_text(text)
        files.append("waves.toml")
    _finish(output, fit, files)


def _impacts_from(path: Path, barrier_deg, angle_column, angle_units, time_column):
    """Velocities and e of a detect_impacts table, read from an impacts CSV or detected in a roll record."""
    from ..io import read_record

    if not path.is_file():
        fail(f"{path} does not exist or is not a file; give the path of an impacts CSV or of a roll record")
    lines = path.read_text().splitlines()
    head = lines[0] if lines else ""
    if "velocity_before" in head and "restitution" in head:
        try:
            ds = read_record(path, columns={"velocity_before": "velocity_before", "restitution": "restitution"},
                             resample=False)
        except (OSError, ValueError) as exc:
            fail(cli_words(str(exc)))
        return ds.velocity_before.values, ds.restitution.values, None, None
    if barrier_deg is None:
        fail(f"{path} is a roll record (no velocity_before and restitution columns); pass --barrier-deg to detect "
             "the impacts")
    from ..analysis import detect_impacts

    t, phi, _ = load_angle_record(path, angle_column, angle_units, time_column, degrees_is_error=True)
    try:
        table = detect_impacts(t, phi, math.radians(barrier_deg))
    except ValueError as exc:
        fail(cli_words(str(exc)))
    return table.velocity_before.values, table.restitution.values, table, (t, phi)


@identify_app.command("restitution")
def restitution(
    source: Path = typer.Argument(..., help="impacts CSV (velocity_before, restitution) or a roll record"),
    barrier_deg: float = typer.Option(None, "--barrier-deg", help="barrier angle [deg] to detect impacts in a record"),
    angle_column: AngleColumn = "phi", angle_units: AngleUnits = "rad", time_column: TimeColumn = "time",
    terms: str = typer.Option("z1,z2", "--terms", help="coefficients of e = exp(z1|v| + z2 v^2) to fit"),
    scatter: bool = typer.Option(False, "--random/--no-random", help="write the random law with the measured scatter"),
    base: Path = typer.Option(None, "--scenario", help="scenario whose barrier gets the fitted law"),
    output: ResultsFolder = Path("shiproll-restitution"),
):
    """Restitution law from impacts; writes the scenario (with --scenario) or barrier.toml."""
    from ..identify import restitution as fit_restitution

    v, e, table, rec = _impacts_from(source, barrier_deg, angle_column, angle_units, time_column)
    try:
        fit = fit_restitution(table if table is not None else v, None if table is not None else e,
                              terms=_split(terms))
    except ValueError as exc:
        fail(cli_words(str(exc)))
    _print_fit(fit, f"restitution from {source.name}")
    console.print(f"e over {fit.data.size} impacts: mean {fit.mean:.4f}, std {fit.std:.4f}, scatter about the law "
                    f"{fit.scatter:.4f}")
    output.mkdir(parents=True, exist_ok=True)
    _agg()
    files = [save_figure(fit.plot(title=source.name), output / "restitution.png")]
    if table is not None:
        from ..plotting import records as pr

        files.append(save_figure(pr.impacts(*rec, table, title=source.name), output / "impacts.png"))
    law = fit.random_law(seed=0) if scatter else fit.law
    sc = _base(base)
    angle = math.radians(barrier_deg) if barrier_deg is not None else (sc.barrier.build().angle if sc and sc.barrier
                                                                       else None)
    if sc is not None and angle is not None:
        data = _strip(sc.model_dump())
        data["barrier"] = so.barrier_table(angle, law)
        data["name"] = f"{sc.name} with the restitution law of {source.name}".strip()
        files.append(_write(output, "scenario.toml", data, f"shiproll identify restitution {source.name}"))
    elif angle is not None:
        (output / "barrier.toml").write_text(so.dumps({"barrier": so.barrier_table(angle, law)},
                                                      f"restitution law from {source.name}; paste into a scenario"))
        files.append("barrier.toml")
    _finish(output, fit, files, {"mean": fit.mean, "std": fit.std, "scatter": fit.scatter})


@identify_app.command("forced")
def forced(
    record: Path = typer.Argument(..., help="CSV record of the roll in waves"),
    base: Path = typer.Option(..., "--scenario", help="scenario with the starting model (and the waves if no gauge)"),
    gauge: Path = typer.Option(None, "--gauge", help="CSV wave-gauge record; its waves replace the scenario's"),
    wave_column: str = typer.Option("eta", "--wave-column", help="wave-elevation column of the gauge"),
    wave_units: str = typer.Option("m", "--wave-units", help="unit of that column"),
    n: int = typer.Option(2, "--n", help="number of wave components in the gauge"),
    params: str = typer.Option("quadratic_damping,coulomb", "--params", help="coefficients to fit"),
    angle_column: AngleColumn = "phi", angle_units: AngleUnits = "rad", time_column: TimeColumn = "time",
    nan_policy: NanPolicy = "raise",
    output: ResultsFolder = Path("shiproll-forced"),
):
    """Forced roll: chosen coefficients fitted to the record under the identified waves; writes the scenario."""
    from ..io import read_record
    from ..identify import forced as fit_forced, wave_components

    sc = _base(base)
    try:
        model, excitation, barrier, _ = sc.build()
    except (ValueError, TypeError) as exc:
        fail(f"{base}: {exc}")
    t, phi, ds = load_angle_record(record, angle_column, angle_units, time_column, nan_policy, degrees_is_error=True)
    try:
        if gauge is not None:
            g = read_record(gauge, columns={"wave_elevation": wave_column}, units={wave_column: wave_units},
                            time=time_column)
            excitation = wave_components(g.time.values, g.wave_elevation.values, n=n)
        if excitation is None:
            fail(f"{base} has no excitation and no --gauge was given; give the waves one way or the other")
        with warnings.catch_warnings():  # the same sentence is printed below as a note
            warnings.filterwarnings("ignore", message="the residual is structured")
            fit = fit_forced(t, phi, excitation, model, params=_split(params), barrier=barrier)
    except ValueError as exc:
        fail(cli_words(str(exc)))
    _print_fit(fit, f"forced roll {record.name}")
    output.mkdir(parents=True, exist_ok=True)
    _agg()
    files = [save_figure(fit.plot(title=f"{record.name}: forced roll"), output / "forced_fit.png")]
    data = _strip(sc.model_dump())
    data["name"] = f"forced roll identified from {record.name}"
    data["model"] = so.model_table(fit.model)
    if gauge is not None or "alpha0" in fit.var_names:
        data["excitation"] = {"waves": so.waves_table(fit.excitation)}
    data["simulation"] = so.simulation_table(float(t[0]), float(t[-1]), fit.y0[0], fit.y0[1],
                                             float(ds.attrs["sampling_interval"]))
    files.append(_write(output, "scenario.toml", data, f"shiproll identify forced {record.name}"))
    _finish(output, fit, files)


def register(app) -> None:
    """Add the ``identify`` sub-commands to the ``shiproll`` app."""
    app.add_typer(identify_app, name="identify")
