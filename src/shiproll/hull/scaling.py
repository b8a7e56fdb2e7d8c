"""Froude scaling between a model and its ship.

With the scale ``lambda`` (ship length / model length) and the densities of the two waters, a quantity of
dimension ``M^a L^b T^c`` scales by ``(rho_s/rho_m)^a' lambda^(...)``: lengths ``lambda``, times
``sqrt(lambda)``, masses and forces ``(rho_s/rho_m) lambda^3``, moments ``(rho_s/rho_m) lambda^4``, inertias
``(rho_s/rho_m) lambda^5``. Viscous parts (friction, part of the eddy and lift damping) do not follow Froude
scaling: the Reynolds number differs by ``lambda^1.5``.
"""

from __future__ import annotations

import numpy as np

from .._validation import positive_float

# kind: (power of the density ratio, power of lambda)
KINDS = {
    "length": (0, 1.0), "area": (0, 2.0), "volume": (0, 3.0), "time": (0, 0.5), "period": (0, 0.5),
    "frequency": (0, -0.5), "angular_velocity": (0, -0.5), "velocity": (0, 0.5), "acceleration": (0, 0.0),
    "angle": (0, 0.0), "angular_acceleration": (0, -1.0), "mass": (1, 3.0), "force": (1, 3.0),
    "moment": (1, 4.0), "inertia": (1, 5.0), "linear_damping": (1, 4.5), "quadratic_damping": (1, 5.0),
    "moment_per_wave_amplitude": (1, 3.0), "power": (1, 3.5),
}


def froude_scale(value, kind, scale, *, to="ship", rho_model=1000.0, rho_ship=1025.0):
    """Convert a model-scale value to ship scale (or back) by Froude's law.

    Parameters
    ----------
    value : float or array_like
        The value in SI units.
    kind : str
        One of ``length, area, volume, time, period, frequency, angular_velocity, velocity, acceleration,
        angle, angular_acceleration, mass, force, moment, inertia, linear_damping`` (N m s),
        ``quadratic_damping`` (N m s^2), ``moment_per_wave_amplitude``, ``power``.
    scale : float
        ``lambda`` = ship length / model length (> 1 for a model smaller than the ship).
    to : {"ship", "model"}
    rho_model, rho_ship : float
        Densities of the basin and of the sea [kg/m^3].

    Examples
    --------
    >>> round(froude_scale(2.469, "frequency", 68.0), 4)   # rad/s model -> ship
    0.2994
    """
    if kind not in KINDS:
        raise ValueError(f"kind={kind!r} is not known; use one of {', '.join(KINDS)}")
    if to not in ("ship", "model"):
        raise ValueError(f"to={to!r} must be 'ship' or 'model'")
    lam = positive_float("scale", scale)
    a, b = KINDS[kind]
    factor = (positive_float("rho_ship", rho_ship) / positive_float("rho_model", rho_model)) ** a * lam**b
    factor = factor if to == "ship" else 1.0 / factor
    out = np.asarray(value, float) * factor
    return float(out) if out.ndim == 0 else out
