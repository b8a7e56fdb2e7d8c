"""The roll model per unit total inertia: damping, dry friction and restoring.

    phi'' + 2 zeta omega_n phi' + a phi'|phi'| + b3 phi'^3 + M_f sgn(phi') + G(phi) = xi(t)
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field, replace

import numpy as np
from ._validation import bounded, finite_array, finite_float, nonnegative_float, positive_float, ShiprollWarning
from .constants import G

G_STANDARD = G  # the package's gravity (shiproll.constants.G), under its former name


@dataclass(frozen=True)
class GZCurve:
    """A righting-arm (GZ) table, interpolated by a monotone cubic and extended antisymmetrically.

    Parameters
    ----------
    angle : array_like, shape (n,)
        Heel angles [rad], increasing, from 0 (added if missing) to beyond the range of interest.
    gz : array_like, shape (n,)
        Righting arm at those angles [m] (any length unit; ``scale`` turns it into ``G``).
    scale : float
        ``Delta / I_total`` [1/(m s^2)] so that ``G(phi) = scale * GZ(phi)``; ``displacement * g / I``.

    Outside the table the curve continues linearly with its end slope.

    Examples
    --------
    >>> import numpy as np, shiproll as sr
    >>> ang = np.radians([0, 10, 20, 30, 40, 50, 60, 70])
    >>> gz = np.array([0, 0.17, 0.33, 0.42, 0.40, 0.30, 0.15, -0.02])
    >>> curve = sr.GZCurve(ang, gz, scale=50.0)
    >>> round(float(np.degrees(curve.vanishing_angle)), 1)
    68.9
    """

    angle: np.ndarray
    gz: np.ndarray
    scale: float = 1.0
    _pchip: object = field(init=False, repr=False, compare=False)

    def __post_init__(self):
        from scipy.interpolate import PchipInterpolator

        ang = finite_array("GZCurve angle", self.angle, min_size=2)
        gz = finite_array("GZCurve gz", self.gz, min_size=2)
        if ang.shape != gz.shape:
            raise ValueError(f"GZCurve angle and gz need the same length, got {ang.size} and {gz.size}")
        if np.any(np.diff(ang) <= 0) or ang[0] < 0:
            raise ValueError("GZCurve angle must start at 0 or above and increase strictly; sort the table")
        if ang[-1] > 2 * math.pi:
            raise ValueError(
                f"GZCurve angle goes up to {ang[-1]:g} rad, which looks like degrees; pass np.radians(angle)"
            )
        scale = positive_float("GZCurve scale", self.scale)
        if ang[0] > 0:
            ang = np.concatenate([[0.0], ang])
            gz = np.concatenate([[0.0], gz])
        elif gz[0] != 0:
            raise ValueError(f"GZCurve gz at 0 rad must be 0 for an upright ship, got {gz[0]:g}")
        x = np.concatenate([-ang[:0:-1], ang])
        y = np.concatenate([-gz[:0:-1], gz])
        object.__setattr__(self, "angle", ang)
        object.__setattr__(self, "gz", gz)
        object.__setattr__(self, "scale", scale)
        object.__setattr__(self, "_pchip", PchipInterpolator(x, y, extrapolate=False))

    @property
    def gm(self) -> float:
        """Initial metacentric height ``dGZ/dphi`` at 0 [m/rad]."""
        return float(self._pchip.derivative()(0.0))

    @property
    def vanishing_angle(self) -> float:
        """First zero of GZ beyond the upright [rad] (``inf`` if the table never returns to zero)."""
        roots = self._pchip.roots(extrapolate=False)
        roots = roots[np.isfinite(roots) & (roots > 1e-9)]
        if roots.size:
            return float(roots.min())
        slope = float(self._pchip.derivative()(self.angle[-1]))
        if slope < 0 and self.gz[-1] > 0:
            return float(self.angle[-1] - self.gz[-1] / slope)
        return math.inf

    def packed(self):
        """``(breakpoints, coefficients, meta)`` for the compiled engine (see engine.physics)."""
        p = self._pchip
        d = p.derivative()
        lo, hi = p.x[0], p.x[-1]
        meta = np.array([1.0, self.scale, self.scale * p(lo), self.scale * d(lo),
                         self.scale * p(hi), self.scale * d(hi)])
        return np.ascontiguousarray(p.x), np.ascontiguousarray(p.c), meta


@dataclass(frozen=True)
class RollModel:
    """Roll equation per unit total (mass + added) inertia.

    Parameters
    ----------
    omega_n : float
        Undamped natural frequency [rad/s]; the linear restoring term is ``omega_n**2 phi``.
    zeta : float
        Linear damping ratio [1]; the term is ``2 zeta omega_n phi'``.
    quadratic_damping : float
        ``a`` in ``a phi'|phi'|`` [1/rad].
    cubic_damping : float
        ``b3`` in ``b3 phi'^3`` [s/rad^2].
    coulomb : float
        Dry-friction moment per unit inertia ``M_f`` [1/s^2]; the ship sticks while ``|xi - G| <= M_f``.
    restoring : None, dict or GZCurve
        ``None``: linear. A dict ``{power: coefficient}`` adds ``c_k phi^k`` (powers >= 2,
        coefficients in [1/(s^2 rad^(k-1))]) to ``omega_n**2 phi``. A :class:`GZCurve` replaces the
        whole restoring by ``scale * GZ(phi)`` (then ``omega_n`` should equal ``sqrt(scale * GM)``).

    Examples
    --------
    >>> import shiproll as sr
    >>> m = sr.RollModel.from_capsize_angle(4.2, 1.431, zeta=0.14)
    >>> round(m.vanishing_angle, 3)
    1.431
    >>> float(m.restoring_moment(0.0))
    0.0
    """

    omega_n: float
    zeta: float = 0.0
    quadratic_damping: float = 0.0
    cubic_damping: float = 0.0
    coulomb: float = 0.0
    restoring: dict | GZCurve | None = None

    def __post_init__(self):
        object.__setattr__(self, "omega_n", positive_float("omega_n", bounded("omega_n", self.omega_n, "rad/s")))
        for name in ("zeta", "quadratic_damping", "cubic_damping", "coulomb"):
            object.__setattr__(self, name, nonnegative_float(name, bounded(name, getattr(self, name), "")))
        r = self.restoring
        if r is None:
            r = {}
        if isinstance(r, dict):
            clean = {}
            for power, coef in r.items():
                if isinstance(power, str) and power.isdigit():
                    power = int(power)
                if not isinstance(power, (int, np.integer)) or isinstance(power, bool) or power < 2:
                    raise ValueError(
                        f"restoring power {power!r} is not allowed; use integer powers >= 2 "
                        "(the linear term is omega_n**2)"
                    )
                clean[int(power)] = bounded(f"restoring coefficient of phi^{power}", coef, "")
            object.__setattr__(self, "restoring", dict(sorted(clean.items())))
        elif isinstance(r, GZCurve):
            g1 = r.scale * r.gm
            if abs(g1 - self.omega_n**2) > 0.01 * self.omega_n**2:
                warnings.warn(
                    f"omega_n**2={self.omega_n**2:.4g} differs from the GZ curve's initial slope "
                    f"scale*GM={g1:.4g} 1/s^2 by more than 1 %; the curve is used for restoring and "
                    "omega_n for the damping ratio",
                    ShiprollWarning,
                    stacklevel=3,
                )
        else:
            raise TypeError(f"restoring must be None, a dict {{power: coefficient}} or a GZCurve, got {type(r).__name__}")

    # ------------------------------------------------------------------ constructors
    @classmethod
    def from_capsize_angle(cls, omega_n, capsize_angle, **damping) -> "RollModel":
        """Quintic restoring that vanishes at the capsize angle and at the inverted position.

        ``omega_n^2 + c3 x + c5 x^2 = 0`` at ``x = capsize_angle^2`` and ``x = pi^2``.

        Parameters
        ----------
        omega_n : float
            Natural frequency [rad/s].
        capsize_angle : float
            Measured capsize angle ``phi_c`` [rad], ``0 < phi_c < pi``.
        **damping
            ``zeta``, ``quadratic_damping``, ``cubic_damping``, ``coulomb``.
        """
        omega_n = positive_float("omega_n", bounded("omega_n", omega_n, "rad/s"))
        phic = finite_float("capsize_angle", capsize_angle)
        if 0 < phic < 1e-6:
            raise ValueError(f"capsize_angle={phic:g} rad is too small to be an angle of vanishing stability; give it in rad")
        if phic >= math.pi:
            hint = " (it looks like degrees: pass math.radians(...))" if phic > 2 * math.pi else ""
            raise ValueError(f"capsize_angle={phic} rad must lie between 0 and pi{hint}")
        if phic <= 0:
            raise ValueError(f"capsize_angle={phic} rad must be positive; give the angle on the free side")
        x1, x2 = phic**2, math.pi**2
        c5 = omega_n**2 / (x1 * x2)
        c3 = -c5 * (x1 + x2)
        return cls(omega_n, restoring={3: c3, 5: c5}, **damping)

    @classmethod
    def from_physical(cls, *, displacement, inertia, gm=None, gz=None, linear_damping=0.0,
                      quadratic_damping=0.0, cubic_damping=0.0, friction_moment=0.0,
                      g=G) -> "RollModel":
        """Build the model from physical quantities.

        Parameters
        ----------
        displacement : float
            Displacement mass [kg]; the righting moment is ``displacement * g * GZ``.
        inertia : float
            Total roll inertia, mass plus added [kg m^2].
        gm : float, optional
            Metacentric height [m] (linear restoring). Exactly one of ``gm`` and ``gz``.
        gz : GZCurve or (angles [rad], gz [m]), optional
            Righting-arm table; its ``scale`` is replaced by ``displacement * g / inertia``.
        linear_damping : float
            ``B1`` [N m s]. quadratic_damping ``B2`` [N m s^2], cubic_damping ``B3`` [N m s^3],
            friction_moment ``M_f I`` [N m].
        g : float
            Gravity [m/s^2].
        """
        disp = positive_float("displacement", displacement)
        inert = positive_float("inertia", inertia)
        g = positive_float("g", g)
        if (gm is None) == (gz is None):
            raise ValueError(
                f"give exactly one of gm and gz to from_physical, got gm={gm!r} and gz={'a table' if gz is not None else None}"
            )
        scale = disp * g / inert
        if gm is not None:
            gm = positive_float("gm", gm)
            omega_n = math.sqrt(scale * gm)
            restoring = None
        else:
            curve = gz if isinstance(gz, GZCurve) else GZCurve(*gz)
            curve = GZCurve(curve.angle, curve.gz, scale=scale)
            gm0 = curve.gm
            if gm0 <= 0:
                raise ValueError(f"the GZ table has a non-positive initial slope ({gm0:g} m/rad); check its sign")
            omega_n = math.sqrt(scale * gm0)
            restoring = curve
        b1 = nonnegative_float("linear_damping", linear_damping)
        return cls(
            omega_n,
            zeta=b1 / (2.0 * inert * omega_n),
            quadratic_damping=nonnegative_float("quadratic_damping", quadratic_damping) / inert,
            cubic_damping=nonnegative_float("cubic_damping", cubic_damping) / inert,
            coulomb=nonnegative_float("friction_moment", friction_moment) / inert,
            restoring=restoring,
        )

    @classmethod
    def from_hull(cls, hull, *, kg, kxx=None, inertia=None, speed=0.0, bilge_keels=None, amplitude=None,
                  **options) -> "RollModel":
        """Build the model from a hull and its loading condition.

        Parameters
        ----------
        hull : shiproll.hull.Hull
            The hull; ``displacement=`` [kg] or ``draught=`` [m] in ``options`` (default its design draught).
        kg : float
            Height of G above the keel [m].
        kxx, inertia : float
            Dry roll radius of gyration [m] or dry roll inertia [kg m^2]; exactly one.
        speed : float
            Forward speed [m/s] (a Froude number above 0.5 is refused as a likely speed in knots).
        bilge_keels : optional
            Passed to Ikeda's method.
        amplitude : (lo, hi) or array
            Roll amplitudes [rad] over which the equivalent damping is split into linear and quadratic parts.
        **options
            ``damping`` ("ikeda" or "bem"), ``eddy_variant`` (Ikeda's eddy coefficient by default,
            ``shiproll.hull.damping.CYLINDER_FIT`` for the refit on the 16 cylinders), ``displacement``, ``draught``,
            ``rho``, ``g``, ``nu``, ``lid``,
            ``cache``, ``cache_dir``, ``progress``. See :func:`shiproll.hull.rollmodel.roll_model`, which also
            returns every part (inertias, damping components, GZ table).

        ``I_total = I_dry + A44(omega_n)`` with ``omega_n^2 = Delta g GM / I_total`` solved together;
        restoring ``Delta g GZ(phi) / I_total``; damping from ``B1``, ``B2`` of the hull.
        """
        from .hull.rollmodel import DEFAULT_AMPLITUDE, from_hull

        return from_hull(hull, kg=kg, kxx=kxx, inertia=inertia, speed=speed, bilge_keels=bilge_keels,
                         amplitude=DEFAULT_AMPLITUDE if amplitude is None else amplitude, **options)

    # ------------------------------------------------------------------ derived quantities
    @property
    def linear_damping(self) -> float:
        """``2 zeta omega_n`` [1/s]."""
        return 2.0 * self.zeta * self.omega_n

    @property
    def natural_period(self) -> float:
        """Undamped natural period ``2 pi / omega_n`` [s]."""
        return 2.0 * math.pi / self.omega_n

    def polynomial(self) -> np.ndarray | None:
        """Restoring coefficients by power ``[c0, omega_n^2, c2, ...]``, or None for a GZ curve."""
        if isinstance(self.restoring, GZCurve):
            return None
        deg = max([1, *self.restoring])
        c = np.zeros(deg + 1)
        c[1] = self.omega_n**2
        for power, coef in self.restoring.items():
            c[power] += coef
        return c

    def restoring_moment(self, phi):
        """Restoring moment per unit inertia ``G(phi)`` [rad/s^2] for an angle or array [rad]."""
        from .engine.evaluate import restoring_array

        return restoring_array(np.asarray(phi, dtype=float), self)

    def potential(self, phi):
        """Potential energy per unit inertia ``int_0^phi G`` [rad^2/s^2]."""
        phi = np.asarray(phi, dtype=float)
        c = self.polynomial()
        if c is not None:
            anti = np.concatenate([[0.0], c / np.arange(1, c.size + 1)])
            return np.polynomial.polynomial.polyval(phi, anti)
        curve = self.restoring
        anti = curve._pchip.antiderivative()
        lo, hi = curve._pchip.x[0], curve._pchip.x[-1]
        inside = np.clip(phi, lo, hi)
        val = anti(inside) - anti(0.0)
        g_end = np.where(phi > hi, curve._pchip(hi), curve._pchip(lo))
        s_end = np.where(phi > hi, curve._pchip.derivative()(hi), curve._pchip.derivative()(lo))
        d = phi - inside
        return curve.scale * (val + g_end * d + 0.5 * s_end * d * d)

    @property
    def vanishing_angle(self) -> float:
        """Angle of vanishing stability on the starboard side: first zero of G above 0 [rad]."""
        return self._vanishing(+1)

    @property
    def vanishing_angle_port(self) -> float:
        """Angle of vanishing stability on the port side (negative) [rad], ``-inf`` if none."""
        return self._vanishing(-1)

    def _vanishing(self, side: int) -> float:
        if isinstance(self.restoring, GZCurve):
            return side * self.restoring.vanishing_angle
        c = self.polynomial()
        roots = np.polynomial.polynomial.polyroots(c[1:]) if c.size > 2 else np.array([])
        real = roots[np.abs(roots.imag) <= 1e-9 * np.maximum(1.0, np.abs(roots.real))].real
        cand = real[side * real > 1e-12]
        if cand.size == 0:
            return side * math.inf
        return float(cand[np.argmin(np.abs(cand))])

    def with_params(self, **changes) -> "RollModel":
        """A copy with some parameters changed, e.g. ``model.with_params(zeta=0.1)``."""
        return replace(self, **changes)

    def to_dict(self) -> dict:
        """Plain parameters (for reports and scenario files)."""
        out = {k: getattr(self, k) for k in ("omega_n", "zeta", "quadratic_damping", "cubic_damping", "coulomb")}
        if isinstance(self.restoring, dict):
            out["restoring"] = {str(k): v for k, v in self.restoring.items()}
        else:
            out["restoring"] = "GZ table"
        return out
