"""Pieces every command-line module shares: the console, one-sentence errors, numbers for JSON, figures,
record loading, the one syntax of ranges, the options several commands take (``Annotated`` types, one help
text each) and :func:`options_command` (a command whose options are one frozen dataclass)."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Annotated

import numpy as np
import typer
from rich.console import Console
from rich.markup import escape

#: off a terminal (a pipe, a log, a batch job) tables are not wrapped at rich's 80 columns: they take the width
#: they need, up to this many
LOG_WIDTH = 240


def _console() -> Console:
    probe = Console()
    return probe if probe.is_terminal else Console(width=LOG_WIDTH)


console = _console()


# options that several commands take with the same meaning and help: a parameter (or an options field) annotated
# with one of these gets its default after ``=`` (none: required), e.g. ``kg: Kg`` or ``rho: Rho = 1025.0``

#: the hull of ``hull`` and ``sgisc``: a mesh file or a table of stations
HullSource = Annotated[Path, typer.Argument(help="closed hull mesh (STL, OBJ, GDF, ...) or CSV table of stations")]
Kg = Annotated[float, typer.Option("--kg", help="height of G above the keel [m]")]
Depth = Annotated[float, typer.Option("--depth", help="deck height above the keel [m] for a section table")]
Units = Annotated[str, typer.Option("--units", help="length unit of a mesh file: m, cm, mm, ft, in (default: m); a "
                                                    "section table is in metres")]
Lpp = Annotated[float, typer.Option("--lpp", help="length between perpendiculars [m] (default: waterline length)")]
Rho = Annotated[float, typer.Option("--rho", help="water density [kg/m^3]")]
#: the columns of a roll record (``analyze``, ``identify ...``)
TimeColumn = Annotated[str, typer.Option("--time-column", help="column holding the time [s]")]
AngleColumn = Annotated[str, typer.Option("--angle-column", help="column holding the roll angle")]
AngleUnits = Annotated[str, typer.Option("--angle-units", help="unit of the angle column: rad or deg")]
NanPolicy = Annotated[str, typer.Option("--nan-policy", help="missing values: raise, drop or interpolate")]
#: the scenario of the global-dynamics commands (``basins``, ``erosion``, ``bifurcation``)
ScenarioFile = Annotated[Path, typer.Argument(help="scenario TOML file")]
#: the initial conditions of a basin map (``basins``, ``erosion``)
PhiDeg = Annotated[str, typer.Option("--phi-deg", help="initial roll angles start:stop [deg]")]
Dphi = Annotated[str, typer.Option("--dphi", help="initial roll velocities start:stop [rad/s] (default -3:3)")]
DphiDeg = Annotated[str, typer.Option("--dphi-deg", help="initial roll velocities start:stop [deg/s], instead of "
                                                         "--dphi")]
Tile = Annotated[int, typer.Option("--tile", help="tile side in cells")]
#: the steady cycles a response is measured on (``sweep``, ``herm``)
Cycles = Annotated[int, typer.Option("--cycles", help="last forcing cycles analysed")]
#: where a command writes its files, said in one of two ways
OutputFolder = Annotated[Path, typer.Option("-o", "--output", help="output folder")]
ResultsFolder = Annotated[Path, typer.Option("-o", "--output", help="folder for the results")]


def fail(message: str) -> None:
    """Print one sentence as an error and exit with code 2 (the sentence as it is: ``[hull]`` is not markup)."""
    console.print(f"[bold red]error:[/] {escape(message)}")
    raise typer.Exit(code=2)


def engine_cached() -> bool:
    """Whether numba's cache holds the compiled engine (so a run starts in seconds, not after a compile).

    Looks for the cache index of the integrator kernel; True when that cannot be told (never a false alarm).
    """
    import os

    try:
        from ..engine.integrate import integrate

        return os.path.exists(integrate._cache._cache_file._index_path)
    except Exception:  # numba internals moved: say nothing rather than something wrong
        return True


COMPILE_NOTE = ("first run: compiling the simulation engine with numba (several seconds, once; later runs "
                "load it from the cache)")


def num(x) -> float | None:
    """``float(x)``, or None where it is not finite (JSON has no NaN or inf)."""
    x = float(x)
    return x if math.isfinite(x) else None


def agg() -> None:
    """Select matplotlib's non-interactive Agg backend (commands write PNG files)."""
    import matplotlib

    matplotlib.use("Agg")


def save_figure(fig, path: Path) -> str:
    """Save a matplotlib figure as PNG at ``path`` and close it; returns the file name."""
    import matplotlib.pyplot as plt

    fig.savefig(path, dpi=150)
    plt.close(fig)
    return path.name


def cli_words(message: str) -> str:
    """A message of the Python API said in the words of the command line (options, not keyword arguments)."""
    import re

    message = re.sub(r"nan_policy='(\w+)'", r"--nan-policy \1", message)
    message = message.replace("resample=True", "--resample")
    message = re.sub(r"restoring='(\w+)'", r"--restoring \1", message)
    message = re.sub(r"units=\{'[^']*': 'deg'\}", "--angle-units deg", message)
    message = re.sub(r"np\.radians\(\w+\)|math\.radians\([^)]*\)", "--angle-units deg", message)
    return message


def load_angle_record(path: Path, angle_column: str, angle_units: str, time_column: str, nan_policy: str = "raise",
                      resample: bool = False, *, degrees_is_error: bool = False):
    """``(t, phi, dataset)`` of a roll record, angles in rad; errors leave as one sentence and exit code 2.

    A record read as radians that reaches more than 2 pi is surely in degrees: with ``degrees_is_error`` (the
    identification commands) that ends the command, otherwise a note says so; both name ``--angle-units deg``.
    """
    import warnings

    from ..io import read_record

    if angle_units not in ("rad", "deg"):
        fail(f"--angle-units {angle_units!r} is not known; use rad or deg")
    if nan_policy not in ("raise", "drop", "interpolate"):
        fail(f"--nan-policy {nan_policy!r} is not known; use raise, drop or interpolate")
    try:
        with warnings.catch_warnings():
            warnings.filterwarnings("ignore", message=".*looks like degrees")
            ds = read_record(path, columns={"roll_angle": angle_column}, units={angle_column: angle_units},
                             time=time_column, nan_policy=nan_policy, resample=True if resample else None)
    except (OSError, ValueError) as exc:
        fail(cli_words(str(exc)))
    phi = ds.roll_angle.values
    top = float(np.nanmax(np.abs(phi)))
    if angle_units == "rad" and top > 2 * math.pi:
        sentence = (f"{path.name}: column {angle_column!r} reaches {top:.4g}, which is no roll angle in rad but "
                    f"looks like degrees; pass --angle-units deg")
        if degrees_is_error:
            fail(sentence)
        console.print(f"[yellow]note:[/] {escape(sentence)}")
    return ds.time.values, phi, ds


RANGE_HELP = ("start:stop:count (count values, both ends included) or start:stop:step (a step written with a "
              "decimal point, e.g. 0.1 or 1.0)")


def parse_range(option: str, text: str, *, bounds_only: bool = False) -> np.ndarray:
    """The values of a range option, in the one syntax of every command.

    ``start:stop:count`` (an integer third part: that many values from start to stop, both included) or
    ``start:stop:step`` (a third part with a decimal point or exponent: start, start + step, ... up to stop,
    stop included when on the grid); ``start:stop`` where ``bounds_only`` (an interval, returned as its
    two ends). Raises ValueError with one sentence naming the option.

    Examples
    --------
    >>> parse_range("--omega", "0.9:1.1:0.05").round(6).tolist()
    [0.9, 0.95, 1.0, 1.05, 1.1]
    >>> parse_range("--scale", "0:1:5").tolist()
    [0.0, 0.25, 0.5, 0.75, 1.0]
    >>> parse_range("--phi-deg", "-40:40", bounds_only=True).tolist()
    [-40.0, 40.0]
    """
    form = "start:stop" if bounds_only else RANGE_HELP
    parts = str(text).split(":")
    try:
        vals = [float(x) for x in parts]
    except ValueError:
        raise ValueError(f"{option} {text!r} must read {form}") from None
    if not all(math.isfinite(v) for v in vals):
        raise ValueError(f"{option} {text!r} must hold finite numbers; it reads {form}")
    if bounds_only:
        if len(vals) != 2 or not vals[1] > vals[0]:
            raise ValueError(f"{option} {text!r} must read {form} with start < stop")
        return np.array(vals)
    if len(vals) != 3:
        raise ValueError(f"{option} {text!r} must read {form}")
    start, stop, third = vals
    if not stop >= start:
        raise ValueError(f"{option} {text!r} needs start <= stop")
    if any(ch in parts[2] for ch in ".eE"):
        if not third > 0:
            raise ValueError(f"{option} {text!r}: the step {parts[2]} must be positive")
        n = int(math.floor((stop - start) / third + 1e-9)) + 1
        return start + third * np.arange(n)
    count = int(third)
    if count < 1:
        raise ValueError(f"{option} {text!r}: the count {parts[2]} must be at least 1")
    if count == 1:
        return np.array([start])
    return np.linspace(start, stop, count)


def options_command(options_type):
    """Make ``body(options)`` a command whose parameters are the fields of the frozen dataclass ``options_type``.

    Each field is annotated ``Annotated[type, typer.Option(...)]`` (or ``typer.Argument``) with its default
    after ``=`` (none: the option is required; declare the dataclass ``kw_only`` to put a required field after
    one with a default), or has a ``typer.Option(...)`` object as its default; typer reads them, in field
    order, as it reads a function's parameters, and the command hands ``body`` one ``options_type`` holding
    the values given. The command's help is ``body``'s docstring. A group of options that travels together so
    stays one object from the command line to the functions that use it.
    """
    import dataclasses
    import functools
    import inspect
    import typing

    hints = typing.get_type_hints(options_type, include_extras=True)
    signature = inspect.Signature([
        inspect.Parameter(f.name, inspect.Parameter.KEYWORD_ONLY, annotation=hints[f.name],
                          default=inspect.Parameter.empty if f.default is dataclasses.MISSING else f.default)
        for f in dataclasses.fields(options_type)
    ])

    def decorate(body):
        def command(**values):
            return body(options_type(**values))

        functools.update_wrapper(command, body, assigned=("__module__", "__name__", "__qualname__", "__doc__"),
                                 updated=())
        command.__signature__ = signature
        return command

    return decorate
