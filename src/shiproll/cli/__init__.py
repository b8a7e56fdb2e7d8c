"""The ``shiproll`` command line: one typer app, every command registered here, explicitly.

Units: angles in degrees on the command line where an option says ``-deg``, otherwise radians; times
in s; frequencies in rad/s unless named Hz. Ranges read ``start:stop:count`` or ``start:stop:step``
everywhere (:func:`shiproll.cli._common.parse_range`). Each module holds the commands of one
capability and a ``register(app)``; a module that fails to import is an error, never a missing command.
Command modules import only typer and rich at import time; the work is imported inside each command.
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

__all__ = ["app", "COMMAND_MODULES"]
