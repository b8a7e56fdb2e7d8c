"""Scenario files that reproduce a fit: tables in the schema of :mod:`shiproll.scenario`, written as TOML and
checked by loading them back with :meth:`shiproll.scenario.Scenario.load`."""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np

from ..barrier import ConstantRestitution, ExponentialRestitution, RandomRestitution, TabulatedRestitution
from ..excitation import WaveExcitation
from ..model import GZCurve, RollModel

__all__ = ["model_table", "waves_table", "barrier_table", "simulation_table", "dumps", "write_scenario"]


def model_table(model: RollModel) -> dict:
    """``[model]`` of a scenario for ``model`` (polynomial restoring as ``[model.restoring]``, or a GZ table)."""
    out = {k: float(getattr(model, k)) for k in ("omega_n", "zeta", "quadratic_damping", "cubic_damping", "coulomb")}
    r = model.restoring
    if isinstance(r, GZCurve):
        out["gz_table"] = {"angle_deg": [float(a) for a in np.degrees(r.angle)], "gz": [float(g) for g in r.gz],
                           "scale": float(r.scale)}
    elif r:
        out["restoring"] = {str(k): float(v) for k, v in r.items()}
    return out


def waves_table(excitation: WaveExcitation) -> dict:
    """``[excitation.waves]`` for a :class:`~shiproll.WaveExcitation`."""
    out = {"alpha0": float(excitation.alpha0)}
    if excitation.omega_n is not None:
        out["omega_n"] = float(excitation.omega_n)
    out["components"] = [{"amplitude": float(c.amplitude), "omega": float(c.omega), "phase": float(c.phase)}
                         for c in excitation.components]
    return out


def _law(law):
    if isinstance(law, ConstantRestitution):
        return float(law.e)
    if isinstance(law, ExponentialRestitution):
        return {"law": "exponential", "z1": float(law.z1), "z2": float(law.z2)}
    if isinstance(law, TabulatedRestitution):
        return {"law": "table", "speed": [float(v) for v in law.speed], "restitution": [float(e) for e in law.restitution]}
    raise TypeError(f"a scenario cannot hold a {type(law).__name__} restitution law; use a constant, exponential or table law")


def barrier_table(angle: float, law) -> dict:
    """``[barrier]`` at ``angle`` [rad] with a restitution law (a :class:`~shiproll.RandomRestitution` keeps its
    scatter and seed)."""
    out = {"angle": float(angle)}
    if isinstance(law, RandomRestitution):
        out.update(restitution=_law(law.law), scatter=float(law.scatter), seed=int(law.seed))
    else:
        out["restitution"] = _law(law if not isinstance(law, (int, float)) else ConstantRestitution(law))
    return out


def simulation_table(t_start: float, t_end: float, initial_angle: float, initial_velocity: float = 0.0,
                     output_step: float | None = None) -> dict:
    """``[simulation]``: times [s], initial state [rad, rad/s] and output step [s]."""
    out = {"t_start": float(t_start), "t_end": float(t_end), "initial_angle": float(initial_angle),
           "initial_velocity": float(initial_velocity)}
    if output_step is not None:
        out["output_step"] = float(output_step)
    return out


_BARE = re.compile(r"^[A-Za-z0-9_-]+$")


def _key(k) -> str:
    k = str(k)
    return k if _BARE.match(k) else '"' + k.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, np.integer)):
        return str(int(v))
    if isinstance(v, (float, np.floating)):
        v = float(v)
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_value(x) for x in v) + "]"
    raise TypeError(f"cannot write {type(v).__name__} to TOML")


def _emit(data: dict, prefix: str, lines: list) -> None:
    tables, arrays = [], []
    for k, v in data.items():
        if v is None:
            continue
        if isinstance(v, dict):
            tables.append((k, v))
        elif isinstance(v, list) and v and all(isinstance(x, dict) for x in v):
            arrays.append((k, v))
        else:
            lines.append(f"{_key(k)} = {_value(v)}")
    for k, v in tables:
        name = f"{prefix}{_key(k)}"
        if any(not isinstance(x, (dict, list)) for x in v.values()) or not v:
            lines += ["", f"[{name}]"]
        _emit(v, name + ".", lines)
    for k, v in arrays:
        name = f"{prefix}{_key(k)}"
        for item in v:
            lines += ["", f"[[{name}]]"]
            _emit(item, name + ".", lines)


def dumps(data: dict, comment: str = "") -> str:
    """TOML text of nested dicts, lists of dicts (arrays of tables), numbers, strings and lists."""
    lines = [f"# {line}" if line else "#" for line in comment.splitlines()]
    _emit(data, "", lines)
    return "\n".join(lines).lstrip("\n") + "\n"


def write_scenario(path, data: dict, comment: str = ""):
    """Write a scenario TOML file and load it back (:meth:`Scenario.load`) to check it; returns the Scenario."""
    from ..scenario import Scenario

    path = Path(path)
    path.write_text(dumps(data, comment))
    return Scenario.load(path)
