"""Cummins' equations of a floating body with nonlinear roll: the description the coupled integrator runs.

For the degrees of freedom kept free, ``x = (surge, sway, heave, roll, pitch, yaw)`` or a subset, about G:

    (M + A_inf) x'' + int_0^t K(t - tau) x'(tau) dtau + D x' + C x + N(phi, phi') = F(t)

``M`` the rigid-body mass matrix, ``A_inf`` the added mass at infinite frequency, ``K`` the retardation kernels
(the radiation memory, :class:`Memory`), ``D`` linear dampers, ``C`` the hydrostatic stiffness with any springs, and
on roll alone the nonlinear part ``N``: the righting moment ``Delta g GZ(phi)`` of the large-angle GZ curve in place
of ``C[roll, roll] phi``, Ikeda's viscous damping ``B1 phi' + B2 phi' |phi'|`` (+ ``B3 phi'^3``) and a dry-friction
moment. ``F(t)`` are wave forces from the hull's excitation (every dof) and any harmonic roll moment
(:class:`HarmonicForces`). A one-sided barrier on roll is given to :func:`shiproll.coupled.simulate`.

References: Cummins, W.E. (1962) "The impulse response function and ship motions", Schiffstechnik 9;
Ogilvie, T.F. (1964) "Recent progress toward the understanding and prediction of ship motions", 5th Symp. Naval
Hydrodynamics; Perez, T. & Fossen, T.I. (2008), Modeling, Identification and Control 29(1).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

from .._validation import finite_float, nonnegative_float, positive_float
from ..constants import G
from ..model import GZCurve, RollModel
from .memory import DEFAULT_MAX_ORDER, DEFAULT_TOLERANCE, KernelFit, fit_kernel

#: the rigid-body dofs about G, in order (translations in m, rotations in rad)
DOFS = ("surge", "sway", "heave", "roll", "pitch", "yaw")
#: a coupling kernel smaller than this fraction of its two diagonal kernels is left out of the memory
NEGLIGIBLE_COUPLING = 1e-3


def check_dofs(dofs) -> tuple:
    """Dof names in the order of :data:`DOFS`; one sentence for a name that is unknown or given twice."""
    if isinstance(dofs, str):
        dofs = (dofs,)
    names = [str(d).lower() for d in dofs]
    for d in names:
        if d not in DOFS:
            raise ValueError(f"{d!r} is not a rigid-body dof; use some of {', '.join(DOFS)}")
    twice = sorted({d for d in names if names.count(d) > 1})
    if twice:
        raise ValueError(f"the dof {twice[0]!r} is named twice; name each free dof once")
    if not names:
        raise ValueError(f"no dof is free; keep at least roll of {', '.join(DOFS)}")
    return tuple(d for d in DOFS if d in names)


def square(name, value, n, dofs) -> np.ndarray:
    """An (n, n) finite matrix over ``dofs`` (None: zeros), or one sentence on its shape."""
    if value is None:
        return np.zeros((n, n))
    arr = np.asarray(value, float)
    if arr.shape != (n, n):
        raise ValueError(f"{name} must be a {n} x {n} matrix over {', '.join(dofs)}, got shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} holds non-finite values")
    return arr.copy()


@dataclass(frozen=True)
class Memory:
    """The radiation memory as one linear system ``z' = a z + b x'``, ``mu = c z`` over the free dofs.

    Each retained ordered pair ``(i, j)`` of dofs has its own :class:`~shiproll.coupled.memory.KernelFit`, which
    drives ``mu_i`` from ``x_j'``. The kernels are symmetric in theory (reciprocity); a panel method's are so only as
    its mesh converges, so both orders of a coupling are fitted and the time domain answers as the frequency
    domain does.

    Attributes
    ----------
    dofs : tuple of str
    fits : dict
        ``{(dof_i, dof_j): KernelFit}``: the kernel of the force on ``dof_i`` from the velocity of ``dof_j``.

    Examples
    --------
    >>> import numpy as np
    >>> from shiproll.coupled import Memory
    >>> w = np.linspace(0.05, 8.0, 120)
    >>> K = 1j * w / ((0.4 + 1j * w) ** 2 + 4.0)                  # one kernel, roll-roll [N m s]
    >>> mem = Memory.fit(w, (K.imag / w)[:, None, None], K.real[:, None, None], np.zeros((1, 1)), ("roll",))
    >>> mem.order, [m.shape for m in mem.matrices()]
    (2, [(2, 2), (2, 1), (1, 2)])
    """

    dofs: tuple
    fits: dict = field(repr=False)

    @classmethod
    def fit(cls, omega, added_mass, damping, added_mass_inf, dofs, *, tol=DEFAULT_TOLERANCE,
            max_order=DEFAULT_MAX_ORDER, min_order=2, estimate_inf=False) -> "Memory":
        """Fit every non-negligible kernel of ``K(i w) = B(w) + i w (A(w) - A_inf)``.

        Parameters
        ----------
        omega : array_like
            Frequencies [rad/s] (n_omega,).
        added_mass, damping : array_like
            ``A(w)``, ``B(w)`` of shape (n_omega, n, n) over ``dofs``.
        added_mass_inf : array_like
            ``A_inf`` (n, n).
        dofs : sequence of str
        tol, max_order, min_order, estimate_inf
            As in :func:`~shiproll.coupled.memory.fit_kernel`: the order of each kernel rises until its error is at
            most ``tol``; with ``estimate_inf`` each kernel's fit also corrects ``A_inf`` (:attr:`correction`).
        """
        dofs = check_dofs(dofs)
        n = len(dofs)
        A = np.asarray(added_mass, float)
        B = np.asarray(damping, float)
        Ainf = np.asarray(added_mass_inf, float)
        w = np.asarray(omega, float)
        if A.shape != (w.size, n, n) or B.shape != A.shape or Ainf.shape != (n, n):
            raise ValueError(f"added_mass and damping must be (n_omega, {n}, {n}) and added_mass_inf ({n}, {n}); got "
                             f"{A.shape}, {B.shape}, {Ainf.shape}")
        if int(min_order) < 1:
            raise ValueError(f"the memory's order must be at least 1, got {min_order}")
        K = B + 1j * w[:, None, None] * (A - Ainf)
        size = np.abs(K).max(axis=0)
        fits = {}
        for i in range(n):
            for j in range(n):
                if size[i, j] == 0.0:
                    continue
                if i != j and size[i, j] < NEGLIGIBLE_COUPLING * math.sqrt(size[i, i] * size[j, j]):
                    continue
                fits[(dofs[i], dofs[j])] = fit_kernel(w, B[:, i, j], A[:, i, j] - Ainf[i, j], tol=tol,
                                                      max_order=max_order, min_order=min_order,
                                                      estimate_inf=estimate_inf)
        return cls(dofs=dofs, fits=fits)

    @property
    def correction(self) -> np.ndarray:
        """What the fits add to ``A_inf`` over :attr:`dofs` (zeros unless fitted with ``estimate_inf``)."""
        n = len(self.dofs)
        out = np.zeros((n, n))
        for (di, dj), f in self.fits.items():
            out[self.dofs.index(di), self.dofs.index(dj)] = f.correction
        return out

    @property
    def order(self) -> int:
        """The number of memory states."""
        return sum(f.order for f in self.fits.values())

    def matrices(self, dofs=None):
        """``(a, b, c)`` of the assembled system over ``dofs`` (default its own; pairs outside are dropped)."""
        dofs = self.dofs if dofs is None else tuple(dofs)
        blocks = [(dofs.index(di), dofs.index(dj), f) for (di, dj), f in self.fits.items()
                  if di in dofs and dj in dofs]
        m = sum(f.order for _, _, f in blocks)
        n = len(dofs)
        a = np.zeros((m, m))
        b = np.zeros((m, n))
        c = np.zeros((n, m))
        o = 0
        for i, j, f in blocks:   # mu_i += c z, z' = a z + b x_j'
            k = f.order
            a[o:o + k, o:o + k] = f.a
            b[o:o + k, j] = f.b
            c[i, o:o + k] = f.c
            o += k
        return a, b, c

    def blocks(self, dofs=None):
        """The realisation state by state, over ``dofs`` (default its own): ``(s, w, partner, b, source, c, target)``
        with ``z_m' = s[m] z_m + w[m] z_partner[m] + b[m] x'_source[m]`` and ``mu_target[m] += c[m] z_m`` (the
        block-diagonal form of :meth:`matrices`, which the compiled integrator steps in O(states))."""
        dofs = self.dofs if dofs is None else tuple(dofs)
        s, w, partner, b, source, c, target = ([] for _ in range(7))
        o = 0
        for (di, dj), f in self.fits.items():
            if di not in dofs or dj not in dofs:
                continue
            k = f.order
            for q in range(k):
                s.append(f.a[q, q])
                mate = q + 1 if (q + 1 < k and f.a[q, q + 1] != 0.0) else (q - 1 if q > 0 and f.a[q, q - 1] != 0.0
                                                                           else q)
                w.append(f.a[q, mate] if mate != q else 0.0)
                partner.append(o + mate)
                b.append(f.b[q])
                source.append(dofs.index(dj))
                c.append(f.c[q])
                target.append(dofs.index(di))
            o += k
        f64 = [np.asarray(x, float) for x in (s, w)]
        return (f64[0], f64[1], np.asarray(partner, np.int64), np.asarray(b, float), np.asarray(source, np.int64),
                np.asarray(c, float), np.asarray(target, np.int64))

    def report(self):
        """The order and errors of every fitted kernel as an ``xarray.Dataset`` over ``pair``."""
        import xarray as xr

        from .._metadata import attrs

        names = [f"{i}-{j}" for i, j in self.fits]
        fits = list(self.fits.values())
        return xr.Dataset(
            {"memory_order": ("pair", [f.order for f in fits], attrs("memory_order")),
             "memory_fit_error": ("pair", [f.error for f in fits], attrs("memory_fit_error")),
             "memory_damping_error": ("pair", [f.error_damping for f in fits], attrs("memory_damping_error")),
             "memory_added_mass_error": ("pair", [f.error_added_mass for f in fits],
                                         attrs("memory_added_mass_error")),
             "added_mass_inf_correction": ("pair", [f.correction for f in fits], attrs("added_mass_inf_correction"))},
            coords={"pair": ("pair", names, attrs("dof_pair"))})


@dataclass(frozen=True)
class HarmonicForces:
    """Harmonic forces on the free dofs: ``F_i(t) = sum_k Re(amplitude[k, i] exp(-i omega[k] t))`` [N, N m].

    The convention is Capytaine's (the wave crest at G at ``t = 0`` for a wave force); a roll moment
    ``M sin(omega t + phase)`` is the amplitude ``M (sin(phase) + i cos(phase))`` on roll. Forces add with ``+``.
    Make them with :meth:`CoupledModel.regular_wave`, :meth:`CoupledModel.irregular_sea` or
    :meth:`CoupledModel.roll_moment`.

    Examples
    --------
    >>> import numpy as np
    >>> from shiproll.coupled import HarmonicForces
    >>> f = HarmonicForces(("sway", "roll"), [1.0], [[0.0, 2.0j]])      # 2 sin(t) N m on roll
    >>> g = HarmonicForces(("sway", "roll"), [2.0], [[5.0, 0.0]])       # 5 cos(2 t) N on sway
    >>> np.round((f + g).at([0.0, np.pi / 2]), 6)
    array([[ 5.,  0.],
           [-5.,  2.]])
    """

    dofs: tuple
    omega: np.ndarray
    amplitude: np.ndarray
    elevation: np.ndarray = None   # complex wave amplitude of each row (0 for a moment), for the record

    def __post_init__(self):
        w = np.atleast_1d(np.asarray(self.omega, float))
        a = np.asarray(self.amplitude, complex).reshape(w.size, len(self.dofs))
        if np.any(~np.isfinite(w)) or np.any(w < 0) or np.any(~np.isfinite(a)):
            raise ValueError("forces need finite non-negative frequencies [rad/s] and finite amplitudes")
        e = np.zeros(w.size, complex) if self.elevation is None else np.asarray(self.elevation, complex).reshape(w.size)
        object.__setattr__(self, "omega", w)
        object.__setattr__(self, "amplitude", a)
        object.__setattr__(self, "elevation", e)

    def __add__(self, other):
        if not isinstance(other, HarmonicForces):
            return NotImplemented
        if other.dofs != self.dofs:
            raise ValueError(f"forces on {self.dofs} and {other.dofs} cannot be added; build both from one model")
        return HarmonicForces(self.dofs, np.concatenate([self.omega, other.omega]),
                              np.vstack([self.amplitude, other.amplitude]),
                              np.concatenate([self.elevation, other.elevation]))

    def dominant_omega(self) -> float:
        """The frequency of the largest row [rad/s] (NaN without rows)."""
        if self.omega.size == 0:
            return math.nan
        return float(self.omega[int(np.argmax(np.abs(self.amplitude).max(axis=1)))])

    def at(self, t) -> np.ndarray:
        """The forces at times ``t`` [s], shape ``t.shape + (n_dof,)`` [N, N m]."""
        t = np.asarray(t, float)
        ph = np.exp(-1j * np.multiply.outer(t, self.omega))
        return np.real(ph @ self.amplitude)

    def wave_elevation(self, t) -> np.ndarray:
        """The wave elevation at G [m] of the wave rows at times ``t`` [s]."""
        t = np.asarray(t, float)
        return np.real(np.exp(-1j * np.multiply.outer(t, self.omega)) @ self.elevation)


@dataclass(frozen=True)
class CoupledModel:
    """A floating body's coupled motions with nonlinear roll (Cummins' equations, see the module).

    Parameters
    ----------
    dofs : sequence of str
        The free dofs (roll among them), any of :data:`DOFS`.
    mass : array_like
        Rigid-body mass matrix over ``dofs`` [kg, kg m, kg m^2].
    added_mass : array_like
        Added mass at infinite frequency ``A_inf`` [kg, kg m, kg m^2].
    stiffness : array_like
        Hydrostatic stiffness with any springs [N/m, N/rad, N m/rad]; its roll-roll entry is the upright
        ``Delta g GM`` and is replaced by the GZ curve where one is given.
    displacement : float
        Displacement mass [kg] (the righting moment is ``displacement g GZ``).
    damping : array_like, optional
        Linear dampers [N s/m, N m s], e.g. Ikeda's linear viscous roll damping ``B1`` on roll-roll.
    memory : Memory, optional
        The radiation memory; None for none (constant added mass and damping only).
    gz : GZCurve or (angles [rad], gz [m]), optional
        The large-angle righting arm; None keeps the linear ``stiffness`` on roll.
    roll_quadratic_damping, roll_cubic_damping : float
        ``B2`` [N m s^2] and ``B3`` [N m s^3] of the viscous roll damping.
    friction_moment : float
        Dry-friction roll moment [N m].
    excitation : xarray.DataArray, optional
        Wave excitation per unit wave amplitude over ``omega``, ``wave_heading``, ``influenced_dof`` (complex,
        Capytaine's convention), for :meth:`regular_wave` and :meth:`irregular_sea`.
    name : str

    Examples
    --------
    Sway and roll of a small body, no memory, coupled by the inertia:

    >>> import numpy as np
    >>> from shiproll.coupled import CoupledModel
    >>> m = CoupledModel(("sway", "roll"), mass=np.diag([1000.0, 800.0]), added_mass=[[400.0, -50.0], [-50.0, 100.0]],
    ...                  stiffness=np.diag([0.0, 4000.0]), displacement=1000.0)
    >>> round(m.effective_roll_inertia, 2), round(m.natural_roll_frequency, 4)    # kg m^2, rad/s
    (898.21, 2.1103)
    """

    dofs: tuple
    mass: np.ndarray
    added_mass: np.ndarray
    stiffness: np.ndarray
    displacement: float
    damping: np.ndarray = None
    memory: Memory | None = None
    gz: GZCurve | None = None
    roll_quadratic_damping: float = 0.0
    roll_cubic_damping: float = 0.0
    friction_moment: float = 0.0
    excitation: object = field(default=None, repr=False)
    g: float = G
    name: str = "body"

    def __post_init__(self):
        dofs = check_dofs(self.dofs)
        if "roll" not in dofs:
            raise ValueError("the coupled model carries nonlinear roll: keep roll among the free dofs")
        n = len(dofs)
        object.__setattr__(self, "dofs", dofs)
        for name in ("mass", "added_mass", "stiffness", "damping"):
            object.__setattr__(self, name, square(name, getattr(self, name), n, dofs))
        total = self.mass + self.added_mass
        if np.any(np.linalg.eigvalsh(0.5 * (total + total.T)) <= 0):
            raise ValueError("mass + added_mass is not positive definite: a free dof has no inertia")
        object.__setattr__(self, "displacement", positive_float("displacement", self.displacement))
        for name in ("roll_quadratic_damping", "roll_cubic_damping", "friction_moment"):
            object.__setattr__(self, name, nonnegative_float(name, getattr(self, name)))
        object.__setattr__(self, "g", positive_float("g", self.g))
        if self.memory is not None:
            if not isinstance(self.memory, Memory):
                raise TypeError(f"memory must be a shiproll.coupled.Memory or None, got {type(self.memory).__name__}")
            missing = [d for d in dofs if d not in self.memory.dofs]
            if missing:
                raise ValueError(f"the memory was fitted without {', '.join(missing)}; fit it over every free dof")
        if self.gz is not None and not isinstance(self.gz, GZCurve):
            object.__setattr__(self, "gz", GZCurve(*self.gz))
        if self.gm <= 0:
            raise ValueError(f"the upright GM is {self.gm:.4g} m: roll has no restoring; check the stiffness or KG")

    # ------------------------------------------------------------------ derived
    @property
    def roll_index(self) -> int:
        return self.dofs.index("roll")

    @property
    def inertia(self) -> np.ndarray:
        """``M + A_inf`` [kg, kg m, kg m^2]."""
        return self.mass + self.added_mass

    @property
    def effective_roll_inertia(self) -> float:
        """``1 / [(M + A_inf)^-1]_roll,roll`` [kg m^2]: the inertia a pure roll moment meets with the others free."""
        r = self.roll_index
        return float(1.0 / np.linalg.inv(self.inertia)[r, r])

    @property
    def gm(self) -> float:
        """Upright metacentric height [m]: the GZ curve's slope, else ``C[roll, roll] / (displacement g)``."""
        if self.gz is not None:
            return float(self.gz.gm)
        r = self.roll_index
        return float(self.stiffness[r, r] / (self.displacement * self.g))

    @property
    def natural_roll_frequency(self) -> float:
        """``sqrt(Delta g GM / I_eff)`` [rad/s] with the effective roll inertia (no memory, no coupling springs)."""
        return math.sqrt(self.displacement * self.g * self.gm / self.effective_roll_inertia)

    def roll_model(self) -> RollModel:
        """Roll's own nonlinear terms per unit effective roll inertia (what the engine's roll physics reads)."""
        r = self.roll_index
        common = dict(displacement=self.displacement, inertia=self.effective_roll_inertia,
                      linear_damping=max(float(self.damping[r, r]), 0.0),
                      quadratic_damping=self.roll_quadratic_damping, cubic_damping=self.roll_cubic_damping,
                      friction_moment=self.friction_moment, g=self.g)
        if self.gz is not None:
            return RollModel.from_physical(gz=self.gz, **common)
        return RollModel.from_physical(gm=self.gm, **common)

    def held(self, *held) -> "CoupledModel":
        """The model with the dofs ``held`` fixed (removed): ``model.held("sway", "heave")``."""
        held = check_dofs(held) if held else ()
        if "roll" in held:
            raise ValueError("roll cannot be held: the coupled model carries nonlinear roll")
        keep = [i for i, d in enumerate(self.dofs) if d not in held]
        ix = np.ix_(keep, keep)
        exc = self.excitation
        dofs = tuple(self.dofs[i] for i in keep)
        if exc is not None:
            exc = exc.sel(influenced_dof=list(dofs))
        return replace(self, dofs=dofs, mass=self.mass[ix], added_mass=self.added_mass[ix],
                       stiffness=self.stiffness[ix], damping=self.damping[ix], excitation=exc)

    def to_netcdf(self, path):
        """Write the model to one NetCDF file (:mod:`shiproll.coupled.store`); returns the path.

        Examples
        --------
        >>> import numpy as np
        >>> from shiproll.coupled import CoupledModel
        >>> m = CoupledModel(("sway", "roll"), mass=np.diag([1e3, 800.0]), added_mass=np.diag([400.0, 100.0]),
        ...                  stiffness=np.diag([0.0, 4000.0]), displacement=1e3, friction_moment=2.0)
        >>> back = CoupledModel.from_netcdf(m.to_netcdf("sway_roll.nc"))
        >>> back.dofs, back.friction_moment, bool(np.array_equal(back.stiffness, m.stiffness))
        (('sway', 'roll'), 2.0, True)
        """
        from .store import write

        return write(self, path)

    @classmethod
    def from_netcdf(cls, path) -> "CoupledModel":
        """A model written by :meth:`to_netcdf`."""
        from .store import read

        kw = read(path)
        fits = kw.pop("memory_fits")
        return cls(memory=None if fits is None else Memory(dofs=kw["dofs"], fits=fits), **kw)

    def without_memory(self) -> "CoupledModel":
        """The model with constant added mass ``A_inf`` and no radiation memory."""
        return replace(self, memory=None)

    # ------------------------------------------------------------------ forces
    def roll_moment(self, amplitude, omega, phase=0.0) -> HarmonicForces:
        """A harmonic roll moment ``amplitude sin(omega t + phase)`` [N m] (HERM).

        Examples
        --------
        >>> import numpy as np
        >>> from shiproll.coupled import CoupledModel
        >>> m = CoupledModel(("roll",), mass=[[800.0]], added_mass=[[100.0]], stiffness=[[4000.0]], displacement=1e3)
        >>> f = m.roll_moment(50.0, 2.0)
        >>> np.round(f.at([0.0, np.pi / 4]), 6)     # N m
        array([[ 0.],
               [50.]])
        """
        a = finite_float("amplitude", amplitude)
        w = positive_float("omega", omega)
        ph = finite_float("phase", phase)
        amp = np.zeros((1, len(self.dofs)), complex)
        amp[0, self.roll_index] = a * (math.sin(ph) + 1j * math.cos(ph))
        return HarmonicForces(self.dofs, [w], amp)

    def wind_forces(self, wind, height, *, seed=0) -> HarmonicForces:
        """The beam wind's force on sway and its moment on roll, steady and gusting, for one gust seed.

        The wind (a :class:`shiproll.seaway.Wind`: speed, windage area, ``drag_coefficient``, Davenport gusts)
        pushes with ``F = 0.5 rho_air C A U^2`` (its heeling moment over its lever), to starboard: on sway ``-F``
        (sway is positive to port) and on roll ``F height``, ``height`` [m] the windage centre's height above G.
        The stability codes' lever runs to the underwater centre instead, because it stands for the water's
        reaction as well; here the hull's own hydrodynamics reacts. A steady force drifts a ship free in sway
        without damping of slow motions: give sway a spring or a damper (``springs=``, ``dampers=`` of the hull's
        model). Gust components as the wind draws them for this model's roll (``seed``).

        Examples
        --------
        >>> import numpy as np
        >>> from shiproll.coupled import CoupledModel
        >>> from shiproll.seaway import Wind
        >>> m = CoupledModel(("sway", "roll"), mass=np.diag([1e6, 3e7]), added_mass=np.diag([5e5, 5e6]),
        ...                  stiffness=np.diag([1e5, 4e7]), displacement=1e6)
        >>> f = m.wind_forces(Wind(speed=20.0, area=500.0, lever=8.0, gusts=False), height=10.0)
        >>> np.round(f.at([0.0]), 1)                  # N, N m
        array([[-122200., 1222000.]])
        """
        h = finite_float("height", height)
        lever = positive_float("wind lever", wind.lever)
        rows = [(wind.steady_moment / lever, 0.0, math.pi / 2)]          # a constant: a sin(0 t + pi/2)
        rows += [(m / lever, w, p) for m, w, p in wind.gust_components(seed, model=self.roll_model())]
        amp = np.zeros((len(rows), len(self.dofs)), complex)
        omega = np.zeros(len(rows))
        for k, (f, w, p) in enumerate(rows):          # f sin(w t + p) = Re(f (sin p + i cos p) exp(-i w t))
            c = f * (math.sin(p) + 1j * math.cos(p))
            if w == 0.0:
                c = complex(f, 0.0)
            omega[k] = w
            amp[k, self.roll_index] = c * h
            if "sway" in self.dofs:
                amp[k, self.dofs.index("sway")] = -c
        return HarmonicForces(self.dofs, omega, amp)

    def _excitation_at(self, omegas, heading):
        if self.excitation is None:
            raise ValueError("this model carries no wave excitation; build it from a hull (shiproll.hull.cummins_model) "
                             "or give excitation=")
        exc = self.excitation
        heads = exc.wave_heading.values
        j = int(np.argmin(np.abs(np.angle(np.exp(1j * (heads - heading))))))
        if abs(np.angle(np.exp(1j * (heads[j] - heading)))) > 1e-6:
            raise ValueError(f"the excitation holds headings {np.round(np.degrees(heads), 2).tolist()} deg, not "
                             f"{math.degrees(heading):.4g} deg; build the model with that heading")
        table = exc.isel(wave_heading=j).transpose("omega", "influenced_dof").sel(influenced_dof=list(self.dofs))
        w = table.omega.values
        lo, hi = float(w.min()), float(w.max())
        om = np.atleast_1d(np.asarray(omegas, float))
        if np.any(om < lo * (1 - 1e-9)) or np.any(om > hi * (1 + 1e-9)):
            raise ValueError(f"wave frequencies {om.min():.4g}-{om.max():.4g} rad/s leave the excitation's range "
                             f"{lo:.4g}-{hi:.4g} rad/s")
        vals = table.values
        out = np.empty((om.size, len(self.dofs)), complex)
        for i in range(len(self.dofs)):
            out[:, i] = np.interp(om, w, vals[:, i].real) + 1j * np.interp(om, w, vals[:, i].imag)
        return out

    def regular_wave(self, amplitude, omega, heading=math.pi / 2, phase=0.0) -> HarmonicForces:
        """The forces on every free dof of a regular wave ``amplitude cos(omega t + phase)`` at G [m, rad/s, rad].

        The excitation per unit amplitude is interpolated (real and imaginary parts) in the model's table.
        """
        a = nonnegative_float("amplitude", amplitude)
        w = positive_float("omega", omega)
        c = a * np.exp(-1j * finite_float("phase", phase))
        return HarmonicForces(self.dofs, [w], c * self._excitation_at([w], heading), [c])

    def irregular_sea(self, hs, tp, *, gamma=3.3, n_components=200, heading=math.pi / 2, seed=0) -> HarmonicForces:
        """The forces of a JONSWAP sea of significant height ``hs`` [m] and peak period ``tp`` [s]: components drawn
        by :func:`shiproll.waves.draw_components` (seeded), those outside the excitation's frequencies left out."""
        from ..waves import draw_components

        comp = draw_components(positive_float("hs", hs), positive_float("tp", tp), n_components, seed,
                               gamma=gamma)
        w = comp.omega
        table = self.excitation.omega.values if self.excitation is not None else w
        keep = (w >= table.min()) & (w <= table.max())
        c = comp.amplitude[keep] * np.exp(-1j * comp.phase[keep])
        return HarmonicForces(self.dofs, w[keep], c[:, None] * self._excitation_at(w[keep], heading), c)
