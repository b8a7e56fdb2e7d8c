"""Verification and validation of simulations after Stern et al. (2001).

Three solutions ``S1`` (fine), ``S2``, ``S3`` (coarse) with refinement ratio ``r`` give the convergence
ratio ``R = (S2 - S1) / (S3 - S2)``: monotonic convergence (``0 < R < 1``) yields an observed order, a
Richardson error estimate and an uncertainty ``U``; oscillatory convergence (``R < 0``) yields ``U`` from the
band of the three; divergence (``R >= 1``) yields none. :func:`combine` adds iteration, grid and time-step
uncertainties in quadrature and :func:`validate` compares the simulation with data.

Reference: F. Stern, R. V. Wilson, H. W. Coleman, E. G. Paterson (2001), *Comprehensive approach to
verification and validation of CFD simulations - Part 1*, J. Fluids Eng. 123, 793-802.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Callable, Sequence
from dataclasses import dataclass

from ._validation import finite_float, positive_float, ShiprollWarning

__all__ = [
    "SternResult",
    "ValidationResult",
    "combine",
    "stern",
    "stern_from_sequence",
    "time_step_study",
    "validate",
]

_NAN = float("nan")
_COLUMNS = ("S1", "S2", "S3", "R", "p", "delta", "U", "U %")


@dataclass(frozen=True)
class SternResult:
    """Outcome of a three-solution convergence study (Stern et al. 2001).

    Attributes
    ----------
    s1, s2, s3 : float
        Fine, medium and coarse solutions, in the units of the quantity.
    ratio : float
        Refinement ratio ``r`` > 1 (coarse step / fine step).
    eps21, eps32 : float
        Solution changes ``S2 - S1`` and ``S3 - S2``.
    R : float
        Convergence ratio ``eps21 / eps32`` (NaN when both changes are zero).
    kind : str
        ``"monotonic"``, ``"oscillatory"``, ``"divergent"`` or ``"converged"`` (the two finest solutions agree
        exactly).
    p, order : float
        Observed order of accuracy and the order used for ``delta`` and ``C`` (``p`` unless one was passed);
        NaN unless monotonic.
    theoretical_order : float
        ``p_th`` used in ``C`` (equal to ``order`` when none was given, which makes ``C = 1``).
    delta, C : float
        Richardson error estimate of ``S1`` (0 when converged) and correction factor; NaN unless monotonic.
    U, U_percent : float
        Numerical uncertainty of ``S1`` (units of the quantity; NaN when divergent) and ``100 U / |S1|``.
    corrected : float
        Corrected solution ``S_C = S1 - delta`` (NaN unless monotonic or converged).
    message : str
        One sentence saying what was found.
    """

    s1: float
    s2: float
    s3: float
    ratio: float
    eps21: float
    eps32: float
    R: float
    kind: str
    p: float
    order: float
    theoretical_order: float
    delta: float
    C: float
    U: float
    U_percent: float
    corrected: float
    message: str

    def row(self) -> tuple[float, ...]:
        """Return ``(S1, S2, S3, R, p, delta, U, U %)``, the row a journal table wants."""
        return (self.s1, self.s2, self.s3, self.R, self.p, self.delta, self.U, self.U_percent)

    def table(self, fmt: str = ".4g", header: bool = True) -> str:
        """Return the result as a fixed-width text table.

        Parameters
        ----------
        fmt : str, optional
            Format specification of each number, e.g. ``".4g"`` (default) or ``".3e"``.
        header : bool, optional
            Include the header line ``S1 S2 S3 R p delta U U %``; pass False to stack rows of several studies.

        Examples
        --------
        >>> print(stern(1.0, 1.01, 1.05, 2.0, theoretical_order=2.0).table())  # doctest: +NORMALIZE_WHITESPACE
                S1          S2          S3           R           p       delta           U         U %
                 1        1.01        1.05        0.25           2    0.003333    0.003667      0.3667
        """
        cells = [format(v, fmt) for v in self.row()]
        lines = ["".join(f"{c:>12}" for c in _COLUMNS)] if header else []
        lines.append("".join(f"{c:>12}" for c in cells))
        return "\n".join(lines)

    def __str__(self) -> str:
        return f"{self.table()}\n{self.message}"


@dataclass(frozen=True)
class ValidationResult:
    """Comparison of a simulation ``S`` with data ``D`` (Stern et al. 2001).

    Attributes
    ----------
    data, simulation, u_data, u_sn : float
        ``D``, ``S``, data uncertainty ``U_D`` and numerical uncertainty ``U_SN`` (units of the quantity).
    E, E_percent : float
        Comparison error ``D - S`` and ``100 E / D`` (NaN when ``D == 0``).
    U_V : float
        Validation uncertainty ``sqrt(U_D**2 + U_SN**2)`` (NaN when ``U_SN`` is NaN).
    validated : bool
        ``|E| <= U_V``; False when ``U_V`` is NaN.
    message : str
        One sentence with the verdict.
    """

    data: float
    simulation: float
    E: float
    E_percent: float
    u_data: float
    u_sn: float
    U_V: float
    validated: bool
    message: str

    def __str__(self) -> str:
        return self.message


def _uncertainty(delta: float, C: float) -> float:
    one_minus_c = abs(1.0 - C)
    if one_minus_c < 0.125:
        return (9.6 * one_minus_c**2 + 1.1) * abs(delta)
    return (2.0 * one_minus_c + 1.0) * abs(delta)


def _percent(U: float, s1: float) -> float:
    return 100.0 * U / abs(s1) if s1 != 0.0 and math.isfinite(U) else _NAN


def stern(s1, s2, s3, ratio, order=None, theoretical_order=None) -> SternResult:
    """Convergence study of three solutions after Stern et al. (2001).

    Parameters
    ----------
    s1, s2, s3 : float
        Fine, medium and coarse solutions (same units), from steps ``h``, ``r h`` and ``r**2 h``.
    ratio : float
        Refinement ratio ``r`` > 1 between consecutive steps (grid spacing or time step).
    order : float, optional
        Order of accuracy to use for ``delta`` and ``C`` instead of the observed order ``p`` (monotonic case
        only); ``p`` is still reported as observed.
    theoretical_order : float, optional
        Theoretical order ``p_th`` of the method for the correction factor ``C``. Give it: None uses the order
        itself, which gives ``C = 1`` and ``U = 1.1 |delta|`` (too small when the observed order exceeds the
        formal one), and warns.

    Returns
    -------
    SternResult
        Convergence kind, observed order, error estimate, uncertainty ``U`` (units of the quantity) and a
        printable table row.

    Examples
    --------
    >>> res = stern(1.0, 1.01, 1.05, ratio=2.0, theoretical_order=2.0)
    >>> res.kind, round(res.p, 6), round(res.U, 6)
    ('monotonic', 2.0, 0.003667)
    """
    s1 = finite_float("s1", s1)
    s2 = finite_float("s2", s2)
    s3 = finite_float("s3", s3)
    ratio = finite_float("ratio", ratio)
    if ratio <= 1.0:
        raise ValueError(
            f"ratio must be greater than 1, got {ratio}; pass the refinement ratio coarse step / fine step, e.g. 2"
        )
    if order is not None:
        order = positive_float("order", order)
    if theoretical_order is not None:
        theoretical_order = positive_float("theoretical_order", theoretical_order)

    eps21, eps32 = s2 - s1, s3 - s2
    common = dict(s1=s1, s2=s2, s3=s3, ratio=ratio, eps21=eps21, eps32=eps32)
    nan_fields = dict(p=_NAN, order=_NAN, theoretical_order=_NAN if theoretical_order is None else theoretical_order,
                      delta=_NAN, C=_NAN)

    if eps21 == 0.0:
        R = 0.0 if eps32 != 0.0 else _NAN
        what = "all three solutions agree" if eps32 == 0.0 else "the two finest solutions agree"
        return SternResult(**common, R=R, kind="converged", **{**nan_fields, "delta": 0.0}, U=0.0,
                           U_percent=0.0 if s1 != 0.0 else _NAN, corrected=s1,
                           message=f"converged: {what} exactly, so the numerical uncertainty is 0")
    R = eps21 / eps32 if eps32 != 0.0 else math.copysign(math.inf, eps21)

    if R < -1.0:
        return SternResult(**common, R=R, kind="divergent", **nan_fields, U=_NAN, U_percent=_NAN, corrected=_NAN,
                           message=f"oscillatory divergence (R = {R:.4g} < -1): the oscillation grows under "
                                   "refinement, so no uncertainty can be given; refine further or check the solutions")
    if R < 0.0:
        upper, lower = max(s1, s2, s3), min(s1, s2, s3)
        U = 0.5 * (upper - lower)
        return SternResult(**common, R=R, kind="oscillatory", **nan_fields, U=U, U_percent=_percent(U, s1),
                           corrected=_NAN,
                           message=f"oscillatory convergence (R = {R:.4g}): U = (S_U - S_L)/2 = {U:.4g}")
    if R >= 1.0:
        return SternResult(**common, R=R, kind="divergent", **nan_fields, U=_NAN, U_percent=_NAN, corrected=_NAN,
                           message=f"divergence (R = {R:.4g}): no uncertainty can be given; "
                                   "refine further or check the solutions")

    p = math.log(eps32 / eps21) / math.log(ratio)
    used = p if order is None else order
    p_th = used if theoretical_order is None else theoretical_order
    rp_1 = ratio**used - 1.0
    delta = eps21 / rp_1
    C = rp_1 / (ratio**p_th - 1.0)
    U = _uncertainty(delta, C)
    assumed = ""
    if theoretical_order is None:
        assumed = (f"; C = 1 because no theoretical order was given (p_th taken as {used:.4g}): U may be too small, "
                   "give the formal order of the scheme (theoretical_order=)")
        warnings.warn(f"stern: no theoretical order given, so C = 1 and U = 1.1 |delta| = {U:.4g}; with the formal "
                      "order of the scheme U can be several times larger: pass theoretical_order=",
                      ShiprollWarning, stacklevel=2)
    return SternResult(**common, R=R, kind="monotonic", p=p, order=used, theoretical_order=p_th, delta=delta, C=C,
                       U=U, U_percent=_percent(U, s1), corrected=s1 - delta,
                       message=f"monotonic convergence (R = {R:.4g}): order p = {p:.4g}, delta = {delta:.4g}, "
                               f"C = {C:.4g}, U = {U:.4g}{assumed}")


def stern_from_sequence(values: Sequence[float], ratio, order=None, theoretical_order=None) -> SternResult:
    """Run :func:`stern` on solutions listed from the finest to the coarsest.

    Parameters
    ----------
    values : sequence of float
        Solutions ordered fine to coarse, each step ``ratio`` times the previous one; only the three finest
        (the first three) are used.
    ratio, order, theoretical_order
        As in :func:`stern`.

    Examples
    --------
    >>> stern_from_sequence([1.0, 1.02, 0.99], 2.0).kind
    'oscillatory'
    """
    try:
        vals = [v for v in values]
    except TypeError:
        raise TypeError(f"values must be a sequence of solutions, got {type(values).__name__}") from None
    if len(vals) < 3:
        raise ValueError(
            f"a Stern study needs three solutions (fine, medium, coarse), got {len(vals)}; run one more refinement"
        )
    return stern(vals[0], vals[1], vals[2], ratio, order=order, theoretical_order=theoretical_order)


def time_step_study(run: Callable[[float], float], dt, ratio=2.0, theoretical_order=None,
                    order=None) -> SternResult:
    """Time-step convergence study: call ``run`` at ``dt``, ``dt * r`` and ``dt * r**2``.

    Parameters
    ----------
    run : callable
        ``run(dt) -> float``: the quantity of interest (e.g. a steady roll amplitude in rad) from a computation
        with time step (or ``max_step``) ``dt`` [s]. Nothing else about the computation is assumed.
    dt : float
        Finest time step [s], > 0.
    ratio : float, optional
        Refinement ratio ``r`` > 1 (default 2).
    theoretical_order, order : float, optional
        As in :func:`stern`; pass the formal order of the integrator as ``theoretical_order``.

    Returns
    -------
    SternResult
        With ``s1 = run(dt)``, ``s2 = run(dt r)``, ``s3 = run(dt r**2)``; ``U`` is the time-step uncertainty
        ``U_T`` to pass to :func:`combine`.

    Examples
    --------
    >>> res = time_step_study(lambda h: 1.0 + 0.5 * h**2, dt=0.01, theoretical_order=2)
    >>> res.kind, round(res.p, 6)
    ('monotonic', 2.0)
    """
    if not callable(run):
        raise TypeError(f"run must be a callable run(dt) -> float, got {type(run).__name__}")
    dt = positive_float("dt", dt)
    ratio = finite_float("ratio", ratio)
    if ratio <= 1.0:
        raise ValueError(
            f"ratio must be greater than 1, got {ratio}; pass the refinement ratio coarse step / fine step, e.g. 2"
        )
    values = []
    for step in (dt, dt * ratio, dt * ratio**2):
        out = run(step)
        try:
            values.append(finite_float(f"run({step:g})", out))
        except (TypeError, ValueError):
            raise ValueError(
                f"run({step:g}) returned {out!r}; run must return a finite number for every time step"
            ) from None
    return stern(*values, ratio, order=order, theoretical_order=theoretical_order)


def combine(*uncertainties) -> float:
    """Numerical uncertainty ``U_SN = sqrt(U_I**2 + U_G**2 + U_T**2)``.

    Parameters
    ----------
    *uncertainties : float or SternResult
        Iteration, grid, time-step (any number of) uncertainties >= 0 in the units of the quantity; a
        :class:`SternResult` contributes its ``U``. A NaN (e.g. from a divergent study) makes the result NaN.

    Examples
    --------
    >>> combine(0.003, 0.004)
    0.005
    """
    if not uncertainties:
        raise ValueError("combine needs at least one uncertainty; pass e.g. combine(U_I, U_G, U_T)")
    total = 0.0
    for i, u in enumerate(uncertainties):
        u = u.U if isinstance(u, SternResult) else u
        try:
            u = float(u)
        except (TypeError, ValueError):
            raise TypeError(f"uncertainty {i} must be a real number or a SternResult, got {u!r}") from None
        if math.isnan(u):
            return _NAN
        if not math.isfinite(u) or u < 0.0:
            raise ValueError(f"uncertainty {i} must be finite and >= 0, got {u}; pass |U|")
        total += u * u
    return math.sqrt(total)


def validate(data, simulation, u_data, u_sn) -> ValidationResult:
    """Validate a simulation against data: ``E = D - S`` against ``U_V = sqrt(U_D**2 + U_SN**2)``.

    Parameters
    ----------
    data : float
        Measured value ``D``.
    simulation : float
        Simulated value ``S`` (same units).
    u_data : float
        Data uncertainty ``U_D`` >= 0.
    u_sn : float or SternResult
        Numerical uncertainty ``U_SN`` >= 0 (e.g. from :func:`combine`); NaN means unknown, and then the
        simulation cannot be validated.

    Returns
    -------
    ValidationResult
        ``validated`` is True when ``|E| <= U_V``.

    Examples
    --------
    >>> res = validate(data=0.30, simulation=0.29, u_data=0.01, u_sn=0.005)
    >>> res.validated, round(res.E_percent, 3)
    (True, 3.333)
    """
    D = finite_float("data", data)
    S = finite_float("simulation", simulation)
    U_D = combine(finite_float("u_data", u_data))
    U_SN = combine(u_sn)
    E = D - S
    E_percent = 100.0 * E / D if D != 0.0 else _NAN
    U_V = math.hypot(U_D, U_SN) if math.isfinite(U_SN) else _NAN
    if math.isnan(U_V):
        ok = False
        msg = f"E = {E:.4g} cannot be judged: the numerical uncertainty is unknown (NaN), so U_V cannot be given"
    else:
        ok = abs(E) <= U_V
        verdict = "validated" if ok else "not validated"
        msg = f"{verdict} at the U_V = {U_V:.4g} level: |E| = {abs(E):.4g} ({E_percent:.3g} % of D)"
    return ValidationResult(data=D, simulation=S, E=E, E_percent=E_percent, u_data=U_D, u_sn=U_SN, U_V=U_V,
                            validated=ok, message=msg)
