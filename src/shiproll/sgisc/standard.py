"""The constants and tables of the second-generation intact stability criteria, supplied once in a TOML file.

The package holds none of the guidelines' values (:data:`shiproll.sgisc.NOT_FOUND`): a user who has the
guidelines (MSC.1/Circ.1627, MSC.1/Circ.1652) and the IS Code writes each value with its source into one
file and passes it to the checks (``Standard.from_toml(path)``, ``shiproll sgisc --standard FILE``). The
template (:func:`template_path`, ``shiproll sgisc --standard-template``) has every field and every field
empty. A field is empty where its ``value`` (or each of its columns) is ``""`` or ``[]``; a filled field
needs a non-empty ``source``. Tables are read by linear interpolation (:func:`numpy.interp`) and refused
outside their range.
"""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path

import numpy as np

#: Every field: (kind, columns, what it is). ``scalar`` fields have one ``value``; ``table`` fields have the
#: argument column first and the value column second; ``cases`` and ``diagram`` are tables of their own.
FIELDS: dict[str, tuple[str, tuple, str]] = {
    "r_pr": ("scalar", ("value",), "R_PR, the standard of parametric-roll level 1 [1]"),
    "level1_wave": ("scalar", ("length_over_L", "height_over_L"),
                    "the wave of parametric-roll level 1: its length and height over the ship length L [1]"),
    "r_pr0": ("scalar", ("value",), "R_PR0, the standard of parametric-roll level 2 check 1 [1]"),
    "r_pr1": ("scalar", ("value",), "R_PR1, the standard of parametric-roll level 2 check 2 [1]"),
    "check2_roll_limit": ("scalar", ("value_deg",), "the roll amplitude limit of level 2 check 2 [deg]"),
    "level2_cases": ("cases", ("wave_length", "wave_height", "weight"),
                     "the wave cases of parametric-roll level 2 (lengths [m], heights [m], weights summing to 1)"),
    "weather_x1": ("table", ("b_over_d", "x1"), "the IS Code weather criterion's factor X1 over B / d"),
    "weather_x2": ("table", ("c_b", "x2"), "the IS Code weather criterion's factor X2 over C_B"),
    "weather_k": ("table", ("ak_over_lb", "k"),
                  "the IS Code weather criterion's factor k over A_k / (L B) (A_k: the total bilge-keel area)"),
    "weather_s": ("table", ("roll_period", "s"), "the IS Code weather criterion's factor s over the roll period T [s]"),
    "dead_ship_level1_s": ("table", ("roll_period", "s"),
                           "the steepness factor s of dead-ship level 1 over the roll period T [s] (used there in "
                           "place of weather_s)"),
    "scatter_diagram": ("diagram", ("hs", "tz", "probability"),
                        "the wave scatter diagram of dead-ship level 2 (Hs [m], Tz [s], probabilities: one row per Hs)"),
    "r_ds0": ("scalar", ("value",), "R_DS0, the standard of dead-ship level 2 [1]"),
}

#: The short names a report uses for the fields.
LABELS = {"r_pr": "R_PR", "level1_wave": "the level 1 wave", "r_pr0": "R_PR0", "r_pr1": "R_PR1",
          "check2_roll_limit": "the check 2 roll limit", "level2_cases": "the level 2 wave cases and weights",
          "weather_x1": "the X1 table", "weather_x2": "the X2 table", "weather_k": "the k table",
          "weather_s": "the s table", "dead_ship_level1_s": "the dead-ship level 1 steepness table",
          "scatter_diagram": "the scatter diagram", "r_ds0": "R_DS0"}


def template_path() -> Path:
    """The template shipped with the package: every field, every field empty.

    Examples
    --------
    >>> template_path().name
    'standard_template.toml'
    """
    return Path(str(resources.files("shiproll.sgisc") / "standard_template.toml"))


def _empty(v) -> bool:
    return v is None or (isinstance(v, str) and v.strip() == "") or (isinstance(v, list) and len(v) == 0)


@dataclass(frozen=True)
class Standard:
    """The criteria's values that a user supplies, each with its source.

    Parameters
    ----------
    values : dict
        Field name (one of :data:`FIELDS`) -> its columns as read (numbers, lists).
    sources : dict
        Field name -> where the value comes from.
    path : str, optional
        The file it was read from.

    Examples
    --------
    >>> std = Standard({"r_pr0": {"value": 0.5}}, {"r_pr0": "a fictitious value for this example"})
    >>> std.scalar("r_pr0"), std.missing(["r_pr0", "r_pr1"])
    (0.5, ['r_pr1'])
    """

    values: dict = field(default_factory=dict)
    sources: dict = field(default_factory=dict)
    path: str | None = None

    def __post_init__(self):
        for name in self.values:
            if name not in FIELDS:
                raise ValueError(f"{name!r} is not a field of the standard; the fields are {', '.join(FIELDS)}")
            if _empty(self.sources.get(name)):
                raise ValueError(f"the standard's {name} has a value but no source; write where it comes from "
                                 f"(document, clause, table) in its source field")

    # ------------------------------------------------------------------ reading
    @classmethod
    def from_toml(cls, path) -> "Standard":
        """Read a standard file (the template's layout: one table per field with its columns and ``source``).

        Empty fields are left out; a field with some columns filled and others empty, or a value with no source,
        is refused with a sentence naming it.

        Examples
        --------
        >>> import tempfile
        >>> p = Path(tempfile.mkdtemp()) / "std.toml"
        >>> _ = p.write_text('[r_ds0]\\nvalue = 0.25\\nsource = "fictitious, for this example"\\n')
        >>> Standard.from_toml(p).scalar("r_ds0")
        0.25
        """
        p = Path(path)
        try:
            data = tomllib.loads(p.read_text())
        except FileNotFoundError:
            raise FileNotFoundError(f"the standard file {p} does not exist; copy the template "
                                    f"(shiproll sgisc --standard-template) and fill it") from None
        except tomllib.TOMLDecodeError as exc:
            raise ValueError(f"the standard file {p} is not valid TOML: {exc}") from None
        values, sources = {}, {}
        for name, body in data.items():
            if name not in FIELDS:
                raise ValueError(f"{p}: [{name}] is not a field of the standard; the fields are {', '.join(FIELDS)}")
            if not isinstance(body, dict):
                raise ValueError(f"{p}: {name} must be a table [{name}] with its columns and a source")
            cols = FIELDS[name][1]
            filled = [c for c in cols if not _empty(body.get(c))]
            if not filled:
                continue
            if len(filled) < len(cols):
                empty = [c for c in cols if c not in filled]
                raise ValueError(f"{p}: [{name}] is partly filled: {', '.join(empty)} empty; fill every column or "
                                 "none")
            values[name] = {c: body[c] for c in cols}
            sources[name] = body.get("source", "")
        std = cls(values, sources, str(p))
        for name in values:  # each field is checked where it is read, so a bad one is named now
            kind = FIELDS[name][0]
            if kind == "scalar":
                for c in FIELDS[name][1]:
                    std.scalar(name, c)
            elif kind == "table":
                std.table(name)
            elif kind == "cases":
                std.cases()
            else:
                std.diagram()
        return std

    # ------------------------------------------------------------------ access
    def has(self, name) -> bool:
        """Whether the field is filled."""
        return name in self.values

    def missing(self, names) -> list:
        """The fields among ``names`` that are not filled, in order."""
        return [n for n in names if n not in self.values]

    def scalar(self, name, column="value"):
        """A scalar field's number, or None where it is empty."""
        if name not in self.values:
            return None
        v = self.values[name][column]
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise ValueError(f"the standard's {name}.{column} must be a finite number, got {v!r}")
        return float(v)

    def table(self, name):
        """``(x, y)`` arrays of a table field (x increasing), or None where it is empty."""
        if name not in self.values:
            return None
        cx, cy = FIELDS[name][1]
        try:
            x = np.asarray(self.values[name][cx], float)
            y = np.asarray(self.values[name][cy], float)
        except (TypeError, ValueError):
            raise ValueError(f"the standard's {name} columns must be lists of numbers") from None
        if x.ndim != 1 or x.shape != y.shape or x.size < 1:
            raise ValueError(f"the standard's {name} needs {cx} and {cy} of the same length, got {x.size} and {y.size}")
        if not (np.all(np.isfinite(x)) and np.all(np.isfinite(y))) or np.any(np.diff(x) <= 0):
            raise ValueError(f"the standard's {name}.{cx} must be finite and increasing")
        return x, y

    def lookup(self, name, x) -> float:
        """A table field read at ``x`` by linear interpolation; refused outside the table, None where empty."""
        t = self.table(name)
        if t is None:
            return None
        xs, ys = t
        cx = FIELDS[name][1][0]
        if not xs[0] - 1e-12 <= x <= xs[-1] + 1e-12:
            raise ValueError(f"{cx} = {x:.4g} lies outside the standard's {name} table ({xs[0]:g} .. {xs[-1]:g}); "
                             "extend the table")
        return float(np.interp(x, xs, ys))

    def cases(self):
        """The level 2 wave cases as a :class:`~shiproll.sgisc.WaveCases`, or None."""
        if "level2_cases" not in self.values:
            return None
        from .wave_cases import WaveCases

        v = self.values["level2_cases"]
        return WaveCases(v["wave_length"], v["wave_height"], v["weight"], source=self.sources["level2_cases"])

    def diagram(self):
        """The scatter diagram as a :class:`shiproll.seaway.ScatterDiagram` (Pierson-Moskowitz), or None."""
        if "scatter_diagram" not in self.values:
            return None
        from ..seaway import ScatterDiagram

        v = self.values["scatter_diagram"]
        return ScatterDiagram(hs=v["hs"], tz=v["tz"], probability=v["probability"])

    def described(self, name) -> str:
        """``"(given in the standard: <source>)"`` for a report line."""
        return f"(standard: {self.sources[name]})"


def missing_line(names, standard=None) -> str:
    """The one line a report gives for the values it lacked, or ``""`` where none is missing.

    Examples
    --------
    >>> missing_line(["r_pr", "r_pr0"])
    'missing (no standard file given): R_PR, R_PR0; supply them once in a standard file (shiproll sgisc --standard-template)'
    """
    names = list(dict.fromkeys(names))
    if not names:
        return ""
    where = "no standard file given" if standard is None or standard.path is None and not standard.values else (
        f"not in the standard file {standard.path}" if standard.path else "not in the standard given")
    return (f"missing ({where}): {', '.join(LABELS[n] for n in names)}; supply them once in a standard file "
            "(shiproll sgisc --standard-template)")
