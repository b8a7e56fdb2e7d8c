"""Excitation families of the consistency study, and what a moment means as a tank wave.

Each family is a roll moment per unit inertia whose *level* is the amplitude ``F`` [1/s^2] of its principal
component at the wave frequency ``2 N_m`` (a flap wave maker at motor speed ``N_m`` makes two waves a
revolution), plus a constant moment ``c`` for the non-zero mean roll:

* ``"single"`` - one harmonic moment ``F`` at ``2 N_m``;
* ``"sloshing"`` - the principal moment and a second component at the tank's free-surface mode, 4.4 rad/s;
* ``"calibrated"`` - the principal moment and a reflected component 0.4 rad/s above it, the excitation the
  calibration of ``examples/tank_experiments`` fitted (its level and mean are fitted again here).

The second component of the two-component families has the wave amplitude :data:`~.paper.REFLECTION_RATIO`
times the incident one and the phase :data:`~.paper.REFLECTED_PHASE` (held, not reported), so through the
tank's slope formula its moment is ``F ratio (Omega_2 / Omega_1)^2``.

The tank's slope formula makes ``F = alpha0 omega_n^2 pi h / lambda`` (``lambda = 2 pi g / Omega^2``). The paper
calls ``h`` the wave amplitude; then the wave slope is ``k a = 2 pi h / lambda`` and the steepness
``H / lambda = 2 h / lambda``. Read instead as ``pi h / lambda`` being the slope itself (``h`` the wave
height), ``k a = pi h / lambda`` and ``H / lambda = h / lambda``. :func:`wave_reading` gives both, and
:func:`breaking_ceiling` the largest moment a wave that does not break can give under each.
"""

from __future__ import annotations

import math

from .._validation import finite_float, positive_float
from ..constants import G
from ..excitation import ConstantMoment, HarmonicMoment
from ..waves import wavelength
from . import paper

__all__ = ["FAMILIES", "SHORT", "family_excitation", "second_component", "wave_reading", "breaking_ceiling", "READINGS"]

#: family key -> description
FAMILIES = {
    "single": "single frequency",
    "sloshing": "principal wave and the tank's 4.4 rad/s mode",
    "calibrated": "principal wave and a reflected component 0.4 rad/s above (the calibrated excitation)",
}
#: family key -> short label (figure titles)
SHORT = {"single": "single frequency", "sloshing": "with the tank's 4.4 rad/s mode",
         "calibrated": "with the reflected component (calibrated)"}
#: the two readings of h in the slope formula: key -> words
READINGS = {"amplitude": "h the wave amplitude (as the paper says): k a = 2 pi h / lambda",
            "slope": "pi h / lambda read as the slope (h the wave height): k a = pi h / lambda"}


def _check_family(family):
    if family not in FAMILIES:
        raise ValueError(f"family={family!r} is not an excitation family of the study; choose one of {list(FAMILIES)}")
    return family


def second_component(family, motor_speed) -> tuple[float, float, float] | None:
    """``(omega [rad/s], moment ratio [1], phase [rad])`` of the family's second component, or None.

    Examples
    --------
    >>> from shiproll.tank_study.families import second_component
    >>> w, r, _ = second_component("calibrated", 2.4)
    >>> round(w, 2), round(r, 4)
    (5.2, 0.3668)
    """
    _check_family(family)
    w1 = 2.0 * positive_float("motor_speed", motor_speed)
    if family == "single":
        return None
    w2 = paper.SLOSHING_OMEGA if family == "sloshing" else w1 + paper.REFLECTED_OFFSET
    return w2, paper.REFLECTION_RATIO * (w2 / w1) ** 2, paper.REFLECTED_PHASE


def family_excitation(family, motor_speed, level, constant=0.0):
    """The family's roll moment at principal amplitude ``level`` [1/s^2] with a constant ``constant`` [1/s^2].

    The principal component is ``level cos(2 N_m t)`` (the slope formula's cosine), the second
    ``level ratio cos(Omega_2 t + phase)``.

    Parameters
    ----------
    family : str
        A key of :data:`FAMILIES`.
    motor_speed : float
        Wave-maker motor speed [rad/s].
    level : float
        Principal moment amplitude ``F`` [1/s^2].
    constant : float
        Constant moment [1/s^2].

    Returns
    -------
    Excitation

    Examples
    --------
    >>> from shiproll.tank_study.families import family_excitation
    >>> xi = family_excitation("single", 2.4, 10.0)
    >>> round(float(xi(0.0)), 6)
    10.0
    """
    w1 = 2.0 * positive_float("motor_speed", motor_speed)
    level = finite_float("level", level)
    constant = finite_float("constant", constant)
    exc = HarmonicMoment(level, w1, 0.5 * math.pi)
    second = second_component(family, motor_speed)
    if second is not None:
        w2, ratio, phase = second
        exc = exc + HarmonicMoment(level * ratio, w2, 0.5 * math.pi + phase)
    return exc + ConstantMoment(constant) if constant else exc


def wave_reading(moment, omega, omega_n=paper.OMEGA_N, alpha0=1.0, depth=paper.TANK_DEPTH, g=G) -> dict:
    """What a moment amplitude of the slope formula stands for as a wave, under both readings of ``h``.

    Parameters
    ----------
    moment : float
        Moment amplitude per unit inertia [1/s^2].
    omega : float
        Wave frequency [rad/s].
    omega_n : float
        Natural frequency in the formula [rad/s].
    alpha0 : float
        Effective wave-slope coefficient [1] (1: the slope acts in full).
    depth : float
        Water depth [m] for the breaking limit (Miche: ``0.142 tanh(k d)``).
    g : float
        Gravity [m/s^2].

    Returns
    -------
    dict
        ``pi_h_over_lambda`` [rad]; per reading (``"amplitude"``, ``"slope"``): ``slope`` ``k a`` [rad],
        ``steepness`` ``H / lambda`` [1]; ``breaking_steepness`` [1] in the tank.

    Examples
    --------
    >>> from shiproll.tank_study.families import wave_reading
    >>> r = wave_reading(14.46, 4.8)
    >>> round(r["pi_h_over_lambda"], 3), round(r["amplitude"]["slope"], 3), round(r["slope"]["slope"], 3)
    (0.82, 1.639, 0.82)
    """
    m = finite_float("moment", moment)
    w = positive_float("omega", omega)
    x = abs(m) / (positive_float("alpha0", alpha0) * positive_float("omega_n", omega_n) ** 2)
    k_d = 2.0 * math.pi / wavelength(w, g, positive_float("depth", depth))
    return {
        "pi_h_over_lambda": x,
        "amplitude": {"slope": 2.0 * x, "steepness": 2.0 * x / math.pi},
        "slope": {"slope": x, "steepness": x / math.pi},
        "breaking_steepness": paper.BREAKING_STEEPNESS * math.tanh(k_d * depth),
    }


def breaking_ceiling(omega, omega_n=paper.OMEGA_N, alpha0=1.0, depth=paper.TANK_DEPTH, g=G) -> dict:
    """Largest moment amplitude [1/s^2] a wave that does not break gives through the slope formula.

    The breaking wave of the tank (steepness ``H / lambda_d = 0.142 tanh(k_d d)``, ``lambda_d`` the wavelength in
    the water depth ``d``) has the height ``H``; the formula takes ``h / lambda`` with the deep-water ``lambda``,
    so ``pi h / lambda`` is ``pi (H / 2) / lambda`` if ``h`` is the wave amplitude and ``pi H / lambda`` if
    ``pi h / lambda`` is read as the slope. ``depth = inf`` gives the deep-water ceilings.

    Returns
    -------
    dict
        ``{"amplitude": moment, "slope": moment}`` [1/s^2].

    Examples
    --------
    >>> import math
    >>> from shiproll.tank_study.families import breaking_ceiling
    >>> c = breaking_ceiling(4.8, depth=math.inf)
    >>> round(c["amplitude"], 2), round(c["slope"], 2)
    (3.93, 7.87)
    """
    w = positive_float("omega", omega)
    d = float(depth)
    lam = 2.0 * math.pi * g / w**2
    lam_d = wavelength(w, g, d)
    k_d = 2.0 * math.pi / lam_d
    limit = paper.BREAKING_STEEPNESS * (math.tanh(k_d * d) if math.isfinite(d) else 1.0)
    height = limit * lam_d
    scale = positive_float("alpha0", alpha0) * positive_float("omega_n", omega_n) ** 2
    return {"amplitude": scale * math.pi * 0.5 * height / lam, "slope": scale * math.pi * height / lam}
