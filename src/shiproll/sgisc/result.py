"""The result of one criterion: every intermediate quantity, the items not found, the verdict."""

from __future__ import annotations

from dataclasses import dataclass, field

from .guideline import CIRCULAR
from .standard import missing_line

NOT_VULNERABLE = "not vulnerable"
VULNERABLE = "vulnerable"
UNDETERMINED = "undetermined"


def against_standard(name, value, standard, standard_name):
    """``(outcome, verdict, missing)`` of an index ``value`` against a standard ``<=`` (``missing``: the standard).

    Examples
    --------
    >>> against_standard("C1", 0.3, 0.06, "R_PR0")
    ('vulnerable', 'C1 = 0.3 > R_PR0 = 0.06', False)
    >>> against_standard("C1", 0.0, None, "R_PR0")[0]
    'undetermined'
    """
    if standard is None:
        return UNDETERMINED, f"{name} = {value:.6g}; no standard {standard_name} was supplied", True
    if value <= standard:
        return NOT_VULNERABLE, f"{name} = {value:.6g} <= {standard_name} = {standard:g}", False
    return VULNERABLE, f"{name} = {value:.6g} > {standard_name} = {standard:g}", False


@dataclass
class CriterionResult:
    """One level of one failure mode, as a reviewer reads it.

    Attributes
    ----------
    criterion : str
        E.g. ``"parametric roll, level 1"``.
    dataset : xarray.Dataset
        Every intermediate quantity, each variable with ``units`` and ``long_name``.
    steps : list of (str, str)
        The computation in order: what, and its value with units.
    outcome : str
        ``"not vulnerable"``, ``"vulnerable"`` or ``"undetermined"`` (a standard was not found nor given).
    verdict : str
        One sentence: the outcome and what follows from it.
    not_found : list of str
        The package's rules in place of the guideline's, which were not found (one line each).
    searched : str
        Where they were searched for (printed under them).
    missing : list of str
        The fields of the standard (:data:`shiproll.sgisc.standard.FIELDS`) the verdict lacked, said in one line.

    Examples
    --------
    >>> import math
    >>> from shiproll.hull import Hull
    >>> from shiproll.sgisc import weather_criterion
    >>> box = Hull.box(length=100.0, beam=20.0, depth=12.0, n=(2, 1, 1))
    >>> res = weather_criterion(box, kg=6.0, draught=5.0, lateral_area=700.0, wind_lever=9.5,
    ...                         theta1=math.radians(20.0))
    >>> res.criterion, res.outcome, res.passed
    ('IS Code weather criterion', 'not vulnerable', True)
    >>> dict(res.steps)["GM"]
    '3.1667 m'
    >>> res.dataset.steady_wind_heeling_lever.attrs["units"]
    'm'
    >>> print(res.report().splitlines()[-1])
      verdict: not vulnerable - area b = 1.31370 >= area a = 0.20845 m rad (b / a = 6.302)
    """

    criterion: str
    dataset: object
    steps: list = field(default_factory=list)
    outcome: str = UNDETERMINED
    verdict: str = ""
    not_found: list = field(default_factory=list)
    searched: str = CIRCULAR
    missing: list = field(default_factory=list)
    standard: object = field(default=None, repr=False)

    @property
    def passed(self):
        """``True`` (not vulnerable), ``False`` (vulnerable) or ``None`` (undetermined)."""
        return {NOT_VULNERABLE: True, VULNERABLE: False}.get(self.outcome)

    def report(self, missing=True) -> str:
        """Plain-text report: the steps, the package's rules where the guideline's were not found, the values
        missing (one line; left out with ``missing=False``, as :class:`Assessment` says them once), the verdict.

        Examples
        --------
        >>> r = CriterionResult("demo", None, [("a", "1 m")], "undetermined", "no standard.", ["rule: x"],
        ...                     missing=["r_pr0"])
        >>> print(r.report())
        demo
          a: 1 m
          rule: x
            (searched for in MSC.1/Circ.1627 (interim guidelines, 2020), explanatory notes MSC.1/Circ.1652 (2023))
          missing (no standard file given): R_PR0; supply them once in a standard file (shiproll sgisc --standard-template)
          verdict: undetermined - no standard.
        """
        width = max((len(k) for k, _ in self.steps), default=0)
        lines = [self.criterion]
        lines += [f"  {k + ':':<{width + 1}} {v}" for k, v in self.steps]
        lines += [f"  {line}" for line in self.not_found]
        if self.not_found:
            lines.append(f"    (searched for in {self.searched})")
        if missing and self.missing:
            lines.append("  " + missing_line(self.missing, self.standard))
        lines.append(f"  verdict: {self.outcome} - {self.verdict}")
        return "\n".join(lines)


@dataclass
class Assessment:
    """Several criteria in order (level 1, then level 2 where level 1 does not clear the ship).

    Attributes
    ----------
    results : list of CriterionResult
        The criteria computed, in order.
    not_built : list of str
        The levels left out, one line each with the reason.
    standard : shiproll.sgisc.Standard or None
        The standard file the values came from.
    lacking : list of str
        Fields of the standard a level was left out for.

    Examples
    --------
    >>> from shiproll.hull import Hull
    >>> from shiproll.sgisc import assess_parametric_roll
    >>> box = Hull.box(length=40.0, beam=4.0, depth=4.0, n=(4, 2, 2))
    >>> a = assess_parametric_roll(box, kg=1.0, wave_height=0.4, service_speed=5.0, draught=2.0, n_crests=4)
    >>> list(a.to_datasets()), a.not_built
    (['parametric roll, level 1'], ['level 2 check 1 left out: no wave cases'])
    >>> print(a.report().splitlines()[-1])
    missing (no standard file given): R_PR, the level 2 wave cases and weights; supply them once in a standard file (shiproll sgisc --standard-template)
    """

    results: list = field(default_factory=list)
    not_built: list = field(default_factory=list)
    standard: object = None
    lacking: list = field(default_factory=list)

    def missing(self) -> list:
        """The standard's fields any criterion lacked (or a level left out for), in order, each once."""
        return list(dict.fromkeys([n for r in self.results for n in r.missing] + list(self.lacking)))

    def report(self) -> str:
        """Every criterion's report, the values taken from the standard with their sources, and one line naming
        the values that were missing."""
        parts = [r.report(missing=False) for r in self.results]
        std = self.standard
        if std is not None and std.values:
            from .standard import LABELS

            parts.append(f"values from the standard file {std.path}:\n" + "\n".join(
                f"  {LABELS[n]}: {std.sources[n]}" for n in std.values))
        if self.not_built:
            parts.append("left out of this assessment:\n" + "\n".join(f"  {line}" for line in self.not_built))
        gone = self.missing()
        if gone:
            parts.append(missing_line(gone, std))
        return "\n\n".join(parts)

    def to_datasets(self) -> dict:
        """``{criterion: dataset}``."""
        return {r.criterion: r.dataset for r in self.results}
