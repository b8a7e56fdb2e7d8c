"""Command-line commands of the resonance laboratory: ``sweep``, ``herm`` and ``verify``.

Registered on the main ``shiproll`` app by :func:`register`. Errors are one sentence and exit with code 2.
"""

from __future__ import annotations

from rich.markup import escape

import json
import math
import warnings
import re
from pathlib import Path

import numpy as np
import typer
from rich.table import Table

from .._progress import status
from ._common import RANGE_HELP, Cycles, console, parse_range
from ._common import fail as _fail
from ._common import num as _num


def parse_omegas(text: str) -> np.ndarray:
    """Frequencies [rad/s] of ``--omega``: a range (``start:stop:count`` or ``start:stop:step``) or ``w1,w2,...``.

    Examples
    --------
    >>> parse_omegas("0.9:1.1:0.05").round(6).tolist()
    [0.9, 0.95, 1.0, 1.05, 1.1]
    >>> parse_omegas("1.2,1.4").tolist()
    [1.2, 1.4]
    """
    if ":" in text:
        return parse_range("--omega", text)
    try:
        return np.array([float(x) for x in text.split(",") if x.strip()])
    except ValueError:
        raise ValueError(f"--omega {text!r} is not a range ({RANGE_HELP}) or a comma list of numbers") from None


def sweep(
    scenario: Path = typer.Argument(..., help="scenario TOML file; its [model] is swept"),
    omega: str = typer.Option(..., "--omega", help=f"frequencies [rad/s]: {RANGE_HELP}, or w1,w2,..."),
    moment: list[float] = typer.Option([], "--moment", help="moment amplitude per unit inertia [1/s^2], or [N m] "
                                       "with --inertia; repeat for several"),
    wave_amplitude: list[float] = typer.Option([], "--wave-amplitude", help="regular beam waves of this amplitude "
                                               "[m] through the hull's F4 the scenario carries ([model.wave_moment]), "
                                               "instead of --moment; repeat for several"),
    inertia: float = typer.Option(None, "--inertia", help="total roll inertia [kg m^2]: moments in N m"),
    direction: str = typer.Option("both", "--direction", help="up, down or both"),
    cycles: Cycles = 4,
    max_cycles: int = typer.Option(400, "--max-cycles", help="cap on the cycles run at one frequency"),
    trace_omega: list[float] = typer.Option([], "--trace-omega", help="frequency [rad/s] whose time traces are "
                                            "plotted; repeat for several"),
    output: Path = typer.Option(Path("shiproll-sweep"), "-o", "--output", help="folder for sweep.nc and PNGs"),
):
    """HERM sweep of a harmonic roll moment, or of regular waves through the hull's F4: write sweep.nc and plots
    (response, phases, inertia, traces)."""
    from ..plotting import resonance as plots
    from ..resonance.sweep import herm_sweep
    from ..scenario import Scenario, ScenarioError

    if bool(moment) == bool(wave_amplitude):
        _fail("give the harmonic moment (--moment) or the regular waves' amplitude (--wave-amplitude), one of them")
    try:
        sc = Scenario.load(scenario)
        model = sc.model.build()
        if wave_amplitude and sc.model.wave_moment is None:
            raise ValueError(f"{scenario.name} carries no hull F4 ([model.wave_moment], written by shiproll hull): "
                             "give the moment with --moment")
        levels = moment or wave_amplitude
        wave = sc.model.ship() if wave_amplitude else None
        console.print(escape("moment: regular beam waves through the hull's F4 / I_total ([model.wave_moment])"
                             if wave is not None else "moment: the harmonic moment of --moment, the same at every "
                             "frequency" + ("; the hull's F4 is not used (--wave-amplitude uses it)"
                                            if sc.model.wave_moment is not None else "")))
        omegas = parse_omegas(omega)
        with status(f"sweeping {len(omegas)} frequencies ({direction}) ...", console=console):
            ds = herm_sweep(model, omegas, levels if len(levels) > 1 else levels[0], direction=direction,
                            cycles=cycles, inertia=inertia, max_cycles=max_cycles, trace_omegas=trace_omega or None,
                            wave_moment=wave)
    except (ScenarioError, ValueError, TypeError, OSError, RuntimeError) as exc:
        _fail(str(exc))
    output.mkdir(parents=True, exist_ok=True)
    ds.to_netcdf(output / "sweep.nc", engine="h5netcdf")
    from ._common import agg, save_figure

    agg()
    figures = {"response_curve.png": plots.response_curve(ds, backbone_model=model, title=sc.name or None),
               "phase_curves.png": plots.phase_curves(ds), "total_inertia.png": plots.inertia_curve(ds)}
    if trace_omega:
        figures["traces.png"] = plots.traces(ds)
    for name, fig in figures.items():
        save_figure(fig, output / name)
    console.print(_sweep_table(ds))
    console.print(f"{int(ds.attrs['failed_points'])} failed and {int(ds.attrs['unsteady_points'])} unsteady points; "
                  f"results (sweep.nc, {', '.join(figures)}) in [bold]{output}[/]")


def _sweep_table(ds) -> Table:
    table = Table(title="HERM sweep: peak response per branch")
    for col in ("branch", "omega at peak [rad/s]", "amplitude [deg]", "phase shift [deg]", "jump [rad/s]"):
        table.add_column(escape(col), justify="right" if col != "branch" else "left")
    level = "wave_amplitude" if "wave_amplitude" in ds.coords else "moment"
    stack = [d for d in ("direction", level) if d in ds.dims]
    flat = ds.stack(branch=stack) if stack else ds.expand_dims(branch=[0])
    for b in range(flat.sizes["branch"]):
        sub = flat.isel(branch=b)
        amp = sub["roll_peak_amplitude"].values
        if not np.isfinite(amp).any():
            continue
        i = int(np.nanargmax(amp))
        label = (f"{sub['direction'].values}, wave amplitude {float(sub[level]):g} m" if level == "wave_amplitude"
                 else f"{sub['direction'].values}, moment {float(sub[level]):g}")
        jump = float(sub["jump_omega"]) if "jump_omega" in sub else math.nan
        table.add_row(label, f"{float(sub['omega'][i]):.4g}", f"{math.degrees(amp[i]):.3f}",
                      f"{float(sub['phase_shift'][i]):.2f}", "-" if not math.isfinite(jump) else f"{jump:.4g}")
    return table


def herm(
    record: Path = typer.Argument(..., help="CSV file with a header line (time, moment, roll columns)"),
    time: str = typer.Option("time", "--time", help="time column [s]"),
    moment: str = typer.Option("moment", "--moment", help="roll moment column [N m]"),
    roll: str = typer.Option("roll", "--roll", help="roll angle column"),
    acceleration: str = typer.Option(None, "--acceleration", help="roll acceleration column (else differentiated)"),
    roll_units: str = typer.Option("rad", "--roll-units", help="rad or deg, for roll and acceleration"),
    restoring: str = typer.Option(None, "--restoring", help="restoring moment column [N m] (for the inertia)"),
    stiffness: float = typer.Option(None, "--stiffness", help="linear restoring C [N m/rad] (for the inertia)"),
    omega: float = typer.Option(None, "--omega", help="forcing frequency [rad/s]; default from the moment"),
    cycles: Cycles = 4,
    output: Path = typer.Option(None, "-o", "--output", help="JSON file (default RECORD.herm.json)"),
):
    """HERM quantities of a CFD or tank record: print a table and write JSON."""
    from ..resonance import read_herm_csv

    if restoring is not None and stiffness is not None:
        _fail(f"give --restoring {restoring} or --stiffness {stiffness:g}, not both")
    rest = restoring if restoring is not None else (None if stiffness is None else (lambda phi: stiffness * phi))
    try:
        ds = read_herm_csv(record, time=time, moment=moment, roll=roll, acceleration=acceleration,
                           roll_units=roll_units, omega=omega, restoring=rest, cycles=cycles)
    except (ValueError, TypeError, OSError, RuntimeError) as exc:
        _fail(re.sub(r"pass (\w+)=<column name>", lambda m: f"pass --{m.group(1)} <column name>", str(exc)))
    table = Table(title=escape(f"HERM record {record.name}: last {ds.attrs['cycles']} cycles"))
    table.add_column("quantity")
    table.add_column("value", justify="right")
    table.add_column("units")
    out = {"record": str(record), "omega": float(ds.omega), "cycles": int(ds.attrs["cycles"]),
           "notes": ds.attrs["notes"], "quantities": {}}
    table.add_row("omega", f"{float(ds.omega):.6g}", "rad/s")
    for name, var in ds.data_vars.items():
        value = float(var)
        shown, unit = value, var.attrs["units"]
        if unit == "rad":
            shown, unit = math.degrees(value), "deg"
        table.add_row(name, f"{shown:.6g}", unit)
        out["quantities"][name] = {"value": _num(value), "units": var.attrs["units"],
                                   "long_name": var.attrs["long_name"]}
    console.print(table)
    if ds.attrs["notes"]:
        console.print(f"notes: {ds.attrs['notes']}")
    path = output or record.with_suffix(".herm.json")
    path.write_text(json.dumps(out, indent=2))
    console.print(f"written to [bold]{path}[/]")


def verify(
    solutions: list[float] = typer.Argument(..., help="S1 (fine) S2 S3 (coarse); with negative values put the options first, then -- and the values"),
    ratio: float = typer.Option(..., "--ratio", help="refinement ratio r > 1 (coarse step / fine step)"),
    data: float = typer.Option(None, "--data", help="measured value D for validation"),
    u_data: float = typer.Option(0.0, "--u-data", help="data uncertainty U_D (units of the quantity)"),
    order_th: float = typer.Option(None, "--order-th", help="theoretical order p_th for the correction factor"),
    output: Path = typer.Option(None, "--json", help="also write the results to this JSON file"),
):
    """Verify three solutions with the Stern (2001) procedure, validate against data: the journal table."""
    from ..verification import stern_from_sequence, validate

    try:
        if len(solutions) != 3:
            fix = "run one more refinement" if len(solutions) < 3 else "pass only the three finest"
            raise ValueError(f"verify needs three solutions S1 S2 S3 (fine to coarse), got {len(solutions)}; {fix}")
        with warnings.catch_warnings():  # the message printed below says the same in CLI words
            warnings.filterwarnings("ignore", message="stern: no theoretical order given")
            res = stern_from_sequence(solutions, ratio, theoretical_order=order_th)
        val = None if data is None else validate(data, res.s1, u_data, res.U)
    except (ValueError, TypeError, OSError, RuntimeError) as exc:
        _fail(str(exc))
    table = Table(title=f"verification, r = {ratio:g} ({res.kind})")
    for col in ("S1", "S2", "S3", "R", "p", "delta", "U", "U %"):
        table.add_column(escape(col), justify="right")
    table.add_row(*(f"{v:.5g}" for v in res.row()))
    console.print(table)
    console.print(escape(res.message.replace("(theoretical_order=)", "(--order-th)")))
    out = {"kind": res.kind, "message": res.message, **{k: _num(v) for k, v in zip(
        ("S1", "S2", "S3", "R", "p", "delta", "U", "U_percent"), res.row())}, "C": _num(res.C)}
    if val is not None:
        vt = Table(title="validation")
        for col in ("D", "S", "E", "E %", "U_D", "U_SN", "U_V", "validated"):
            vt.add_column(escape(col), justify="right")
        vt.add_row(*(f"{v:.5g}" for v in (val.data, val.simulation, val.E, val.E_percent, val.u_data, val.u_sn,
                                          val.U_V)), "yes" if val.validated else "no")
        console.print(vt)
        console.print(val.message)
        out["validation"] = {"D": val.data, "S": val.simulation, "E": _num(val.E), "E_percent": _num(val.E_percent),
                             "U_D": val.u_data, "U_SN": _num(val.u_sn), "U_V": _num(val.U_V),
                             "validated": bool(val.validated), "message": val.message}
    if output is not None:
        output.write_text(json.dumps(out, indent=2))


def register(app) -> None:
    """Add the ``sweep``, ``herm`` and ``verify`` commands to the ``shiproll`` app."""
    app.command("sweep")(sweep)
    app.command("herm")(herm)
    # negative solutions (-0.5 -0.51 -0.55) are values, not options
    app.command("verify", context_settings={"ignore_unknown_options": True})(verify)
