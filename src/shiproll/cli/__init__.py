"""The ``shiproll`` command line: one typer app, every command registered here, explicitly.

Units: angles in degrees on the command line where an option says ``-deg``, otherwise radians; times
in s; frequencies in rad/s unless named Hz. Ranges read ``start:stop:count`` or ``start:stop:step``
everywhere (:func:`shiproll.cli._common.parse_range`). Each module holds the commands of one
capability and a ``register(app)``; a module that fails to import is an error, never a missing command.
Command modules import only typer and rich at import time; the work is imported inside each command.

For developers
--------------
One module a capability, each with its commands and a ``register(app)``: :mod:`.run` (simulate, demo, tank),
:mod:`.records`, :mod:`.identify`, :mod:`.resonance`, :mod:`.global_dynamics` (basins, erosion),
:mod:`.hull`, :mod:`.seaway`, :mod:`.sgisc`, :mod:`.tank_study`. What they share (the console, one-sentence
errors, ranges, saving figures, the options several commands take as ``Annotated`` types, and
``options_command``, which makes a command of a frozen dataclass of options) is in :mod:`._common`; plots are
drawn by :mod:`shiproll.plotting`, scenario files written by :mod:`shiproll.scenario`. Nothing below imports the
command line.
"""

from __future__ import annotations

import typer

from . import global_dynamics, hull, identify, records, resonance, run, seaway, sgisc, tank_study

app = typer.Typer(
    help="Ship roll dynamics: impacts against a barrier, sticking, capsize, resonance. "
    "Angles in rad unless an option ends in -deg; time in s; frequencies in rad/s.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_show_locals=False,
    rich_markup_mode=None,
)

COMMAND_MODULES = (run, records, identify, resonance, global_dynamics, hull, seaway, sgisc, tank_study)
for _module in COMMAND_MODULES:
    _module.register(app)


def _show(message, category, filename, lineno, file=None, line=None):
    """``warnings.showwarning`` of the command line: the package's warnings as one line each."""
    from .._validation import ShiprollWarning

    if issubclass(category, ShiprollWarning):
        from rich.markup import escape

        from ._common import console

        console.print(escape(f"warning: {message}"))
    else:
        _show.original(message, category, filename, lineno, file, line)


@app.callback()
def _warnings_as_lines() -> None:
    """The package's warnings reach a command's user as one line each (``warning: ...``), never as an error."""
    import warnings

    from .._validation import ShiprollWarning

    if warnings.showwarning is not _show:  # once: a second command in one process must not wrap it again
        _show.original = warnings.showwarning
        warnings.showwarning = _show
    warnings.simplefilter("default", ShiprollWarning)
