"""The tank set-up of Grace, Ibrahim & Pilipchuk (2011, Part II) with the coefficients the paper gives.

Nothing here is fitted. The model is the paper's: natural frequency 4.2 rad/s from its free-vibration test,
damping ratio 0.14, quadratic damping 0.05 1/rad, dry friction 0.84 1/s^2, restoring from the measured
82 deg capsize angle (:meth:`shiproll.RollModel.from_capsize_angle`), a port-side barrier at -40, -30, -20
or -10 deg with restitution 0.73 (scatter 0.05; the measured velocity law ``exp(-0.209 |v| - 0.0296 v^2)``).
The reported no-barrier roll ranges are -54..58 deg at motor speed 2.4 rad/s and -60..57 deg at 2.8 rad/s.

The variants that the uncertainty study needs are built here too: the static natural frequency 4.83 rad/s
(from the paper's measured GM, weight and inertia), other readings of the damping coefficients, and a family
of restoring curves through the same 82 deg zero (:func:`restoring_shape`), the last a hypothesis only.
"""

from __future__ import annotations

import math

from .._validation import finite_float, positive_float
from ..barrier import Barrier, ExponentialRestitution, RandomRestitution, ConstantRestitution
from ..model import RollModel

__all__ = ["OMEGA_N", "OMEGA_N_STATIC", "ZETA", "QUADRATIC_DAMPING", "COULOMB", "CAPSIZE_ANGLE", "RESTITUTION",
           "RESTITUTION_SCATTER", "EXPONENTIAL_LAW", "BARRIER_ANGLES", "MOTOR_SPEEDS", "ENVELOPES", "READING_SD",
           "TANK_DEPTH", "SLOSHING_OMEGA", "REFLECTED_OFFSET", "REFLECTION_RATIO", "REFLECTED_PHASE",
           "BREAKING_STEEPNESS", "DAMPING_READINGS", "PAPER_SHAPE", "paper_model", "restoring_shape", "barrier",
           "restitution_laws"]

#: natural frequency of the free-vibration test [rad/s]
OMEGA_N = 4.2
#: natural frequency from the measured GM, weight and inertia [rad/s]
OMEGA_N_STATIC = 4.83
ZETA = 0.14                 #: linear damping ratio [1]
QUADRATIC_DAMPING = 0.05    #: quadratic damping a [1/rad]
COULOMB = 0.84              #: dry friction of the shaft and encoder M_f [1/s^2]
CAPSIZE_ANGLE = math.radians(82.0)   #: measured capsize angle [rad]
RESTITUTION = 0.73          #: the tank's mean coefficient of restitution [1]
RESTITUTION_SCATTER = 0.05  #: its scatter from impact to impact (one standard deviation) [1]
EXPONENTIAL_LAW = (-0.209, -0.0296)  #: the measured law e(v) = exp(z1 |v| + z2 v^2), (z1 [s/rad], z2 [s^2/rad^2])
BARRIER_ANGLES = tuple(math.radians(a) for a in (-40.0, -30.0, -20.0, -10.0))  #: the barrier series [rad]
MOTOR_SPEEDS = (2.4, 2.8)   #: wave-maker motor speeds [rad/s]; the waves come at twice the motor speed
#: reported no-barrier roll range per motor speed [rad]: (smallest, largest)
ENVELOPES = {2.4: (math.radians(-54.0), math.radians(58.0)), 2.8: (math.radians(-60.0), math.radians(57.0))}
READING_SD = math.radians(1.0)  #: reading error of a reported roll angle (one standard deviation) [rad]
TANK_DEPTH = 0.89           #: water depth of the tank [m]
SLOSHING_OMEGA = 4.4        #: the tank's free-surface mode near the principal waves [rad/s], as reported
#: held, not reported: the reflected component sits this far above the principal wave [rad/s] ...
REFLECTED_OFFSET = 0.4
REFLECTION_RATIO = 0.3125   #: ... with this wave amplitude relative to the incident one [1] ...
REFLECTED_PHASE = math.radians(60.0)  #: ... and this phase [rad]
BREAKING_STEEPNESS = 0.142  #: deep-water limit of the wave steepness H / lambda (Michell); Miche: times tanh(k d)

#: readings of the printed damping: name -> (zeta factor, keep quadratic and dry friction)
DAMPING_READINGS = {
    "as printed": (1.0, True),                    # 2 zeta omega_n phi' + a phi'|phi'| + M_f sgn(phi')
    "zeta omega_n phi' (half the linear term)": (0.5, True),
    "zeta alone (0.14 as the whole damping)": (1.0, False),
}
#: the shape parameter of the paper's quintic in :func:`restoring_shape` (zeros at the capsize angle and at pi)
PAPER_SHAPE = -(CAPSIZE_ANGLE / math.pi) ** 2


def restoring_shape(shape, omega_n=OMEGA_N, capsize_angle=CAPSIZE_ANGLE) -> dict:
    """Restoring terms of ``G = omega_n^2 phi (1 - u) (1 + shape u)``, ``u = (phi / phi_c)^2``.

    Every member has the slope ``omega_n^2`` at the upright and its zero at the capsize angle ``phi_c``; the
    paper's quintic (second zero at ``pi``) is ``shape = -(phi_c / pi)^2`` (:data:`PAPER_SHAPE`); larger values
    make the curve fuller at mid angles (``shape = 0`` is the cubic through ``phi_c``). A hypothesis for
    the study only: choosing the shape that reproduces an observation would be tuning, and the curve needs
    measuring.

    Parameters
    ----------
    shape : float
        The shape parameter [1], > -1 (so that ``G`` stays positive between 0 and ``phi_c``).
    omega_n : float
        Natural frequency [rad/s].
    capsize_angle : float
        Zero of the curve [rad].

    Returns
    -------
    dict
        ``{3: c3, 5: c5}`` for :class:`~shiproll.RollModel` ``restoring=``.

    Examples
    --------
    >>> import math, shiproll as sr
    >>> from shiproll.tank_study.paper import PAPER_SHAPE, restoring_shape
    >>> m = sr.RollModel.from_capsize_angle(4.2, math.radians(82))
    >>> r = restoring_shape(PAPER_SHAPE)
    >>> bool(abs(r[3] - m.restoring[3]) < 1e-12 and abs(r[5] - m.restoring[5]) < 1e-12)
    True
    """
    beta = finite_float("shape", shape)
    if beta <= -1.0:
        raise ValueError(f"shape={beta:g} must exceed -1, or the curve changes sign before the capsize angle")
    w2 = positive_float("omega_n", omega_n) ** 2
    pc2 = positive_float("capsize_angle", capsize_angle) ** 2
    return {3: w2 * (beta - 1.0) / pc2, 5: -w2 * beta / pc2**2}


def paper_model(omega_n=OMEGA_N, *, damping="as printed", shape=None) -> RollModel:
    """The paper's tank model; optionally another natural frequency, damping reading or restoring shape.

    Parameters
    ----------
    omega_n : float
        Natural frequency [rad/s]: :data:`OMEGA_N` (free-vibration test) or :data:`OMEGA_N_STATIC`.
    damping : str
        A key of :data:`DAMPING_READINGS`.
    shape : float, optional
        Restoring shape of :func:`restoring_shape` (a hypothesis); None: the paper's quintic.

    Returns
    -------
    RollModel

    Examples
    --------
    >>> from shiproll.tank_study import paper_model
    >>> m = paper_model()
    >>> round(m.omega_n, 2), round(m.zeta, 2), round(m.coulomb, 2)
    (4.2, 0.14, 0.84)
    """
    if damping not in DAMPING_READINGS:
        raise ValueError(f"damping={damping!r} is not a reading of the paper's damping; choose one of "
                         f"{list(DAMPING_READINGS)}")
    factor, rest = DAMPING_READINGS[damping]
    omega_n = positive_float("omega_n", omega_n)
    extra = dict(zeta=ZETA * factor, quadratic_damping=QUADRATIC_DAMPING if rest else 0.0,
                 coulomb=COULOMB if rest else 0.0)
    if shape is None:
        return RollModel.from_capsize_angle(omega_n, CAPSIZE_ANGLE, **extra)
    return RollModel(omega_n, restoring=restoring_shape(shape, omega_n), **extra)


def restitution_laws(seeds=(0, 1, 2, 3, 4)) -> dict:
    """The restitution cases of the experiments: name -> list of laws (one per seed where random).

    Examples
    --------
    >>> from shiproll.tank_study.paper import restitution_laws
    >>> sorted(restitution_laws(seeds=(0,)))
    ['e = 0.68', 'e = 0.73', 'e = 0.73 +/- 0.05 (random)', 'e = 0.78', 'e(v) measured']
    """
    base = ConstantRestitution(RESTITUTION)
    return {
        "e = 0.73": [base],
        "e = 0.68": [ConstantRestitution(RESTITUTION - RESTITUTION_SCATTER)],
        "e = 0.78": [ConstantRestitution(RESTITUTION + RESTITUTION_SCATTER)],
        "e = 0.73 +/- 0.05 (random)": [RandomRestitution(base, RESTITUTION_SCATTER, seed=int(s)) for s in seeds],
        "e(v) measured": [ExponentialRestitution(*EXPONENTIAL_LAW)],
    }


def barrier(angle, restitution=RESTITUTION) -> Barrier:
    """A port-side barrier at ``angle`` [rad] (None: no barrier) with the paper's restitution.

    Examples
    --------
    >>> import math
    >>> from shiproll.tank_study.paper import barrier
    >>> round(math.degrees(barrier(math.radians(-10)).angle), 6), barrier(None)
    (-10.0, None)
    """
    return None if angle is None else Barrier(float(angle), restitution)
