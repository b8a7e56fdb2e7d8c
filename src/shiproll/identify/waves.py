"""Wave components of a wave-gauge record: FFT peaks refined by nonlinear least squares."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import least_squares

from .._validation import finite_float
from ..analysis.spectral import spectrum
from ..excitation import WaveComponent, WaveExcitation
from ..constants import G
from . import _checks
from .fitresult import FitResult, covariance

__all__ = ["wave_components", "WaveFit"]


@dataclass(kw_only=True)
class WaveFit(FitResult):
    """A :class:`FitResult` of ``eta(t) = mean + sum_i h_i cos(Omega_i t + eps_i)``.

    Parameters are ``mean`` [m] and, for component ``i`` (1 = largest), ``amplitude_i`` [m], ``omega_i``
    [rad/s] and ``phase_i`` [rad, in (-pi, pi], relative to ``t = 0`` of the record's clock].

    Attributes
    ----------
    components : list of WaveComponent
        The fitted components, largest first.
    t, data, best_fit : ndarray
        Record times [s], measured and fitted elevation [m].

    Examples
    --------
    >>> import numpy as np, shiproll as sr
    >>> t = np.arange(0.0, 20.0, 0.02)
    >>> eta = 0.02 + 0.16 * np.cos(4.8 * t) + 0.05 * np.cos(5.2 * t + 1.0)
    >>> fit = sr.identify.wave_components(t, eta, n=2)
    >>> fit.var_names
    ['mean', 'amplitude_1', 'omega_1', 'phase_1', 'amplitude_2', 'omega_2', 'phase_2']
    >>> round(fit.params["mean"], 6), round(fit.components[1].omega, 6)
    (0.02, 5.2)
    >>> xi = fit.excitation(alpha0=0.8, omega_n=4.2)   # the roll moment of these waves in the tank
    >>> len(xi.components), xi.alpha0
    (2, 0.8)
    """

    components: list
    t: np.ndarray = field(repr=False)
    data: np.ndarray = field(repr=False)
    best_fit: np.ndarray = field(repr=False)

    def excitation(self, alpha0: float = 1.0, omega_n: float | None = None, g: float = G) -> WaveExcitation:
        """The roll excitation of these waves by the tank's wave-slope model (see :class:`~shiproll.WaveExcitation`).

        Parameters
        ----------
        alpha0 : float
            Effective wave-slope coefficient [1].
        omega_n : float, optional
            Natural frequency [rad/s]; None takes the simulated model's.
        g : float
            Gravity [m/s^2].
        """
        return WaveExcitation(tuple(self.components), alpha0=alpha0, omega_n=omega_n, g=g)

    def plot(self, ax=None, title=None):
        """Measured against fitted elevation (:func:`shiproll.plotting.records.overlay`); returns the figure."""
        from ..plotting.records import overlay

        return overlay(self.t, self.data, self.best_fit, ax=ax, labels=("wave gauge", f"{len(self.components)} components"),
                       title=title, degrees=False, ylabel="wave elevation [m]")


def _model(x, tc, n):
    out = np.full(tc.size, x[0])
    for i in range(n):
        h, w, e = x[1 + 3 * i: 4 + 3 * i]
        out += h * np.cos(w * tc + e)
    return out


def _jac(x, tc, n):
    jac = np.empty((tc.size, x.size))
    jac[:, 0] = 1.0
    for i in range(n):
        h, w, e = x[1 + 3 * i: 4 + 3 * i]
        arg = w * tc + e
        c, s = np.cos(arg), np.sin(arg)
        jac[:, 1 + 3 * i] = c
        jac[:, 2 + 3 * i] = -h * tc * s
        jac[:, 3 + 3 * i] = -h * s
    return jac


def wave_components(t, eta, n: int = 2, *, min_separation: float | None = None) -> WaveFit:
    """Frequency, amplitude and phase of the ``n`` main components of a wave-gauge record.

    The largest peaks of the amplitude spectrum (refined between bins, :func:`shiproll.analysis.spectrum`) and
    the phases of the Fourier sums at those frequencies start a nonlinear least-squares fit of
    ``mean + sum_i h_i cos(Omega_i t + eps_i)`` to the record (analytic Jacobian, times centred in the record
    for conditioning, phases then referred to ``t = 0``). Standard errors come from ``inv(J^T J) s^2``.

    Parameters
    ----------
    t : array_like, shape (m,)
        Times [s], uniformly sampled.
    eta : array_like, shape (m,)
        Wave elevation [m].
    n : int
        Number of components.
    min_separation : float, optional
        Least frequency difference between components [rad/s]; default one spectral bin, ``2 pi / T_record``.
        Closer components cannot be told apart in a record this long. Components are found one at a time in
        the spectrum of what the previous ones leave, and a peak must stand five times above the median
        of that spectrum (the noise).

    Returns
    -------
    WaveFit
        ``components`` (list of :class:`~shiproll.WaveComponent`), ``excitation(alpha0, omega_n)``, ``params``,
        ``stderr``, ``report()``.

    Examples
    --------
    >>> import numpy as np, shiproll as sr
    >>> t = np.arange(0.0, 60.0, 0.02)
    >>> eta = 0.16 * np.cos(4.8 * t) + 0.05 * np.cos(5.2 * t + 1.0)
    >>> fit = sr.identify.wave_components(t, eta, n=2)
    >>> [(round(c.amplitude, 4), round(c.omega, 4), round(c.phase, 4)) for c in fit.components]
    [(0.16, 4.8, 0.0), (0.05, 5.2, 1.0)]
    """
    t, eta = _checks.record(t, eta, "eta", min_size=8)
    dt = float(np.median(np.diff(t)))
    if np.ptp(eta) == 0.0:
        raise ValueError("eta is constant, so the record holds no waves; pass the wave-elevation column of the gauge")
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 1:
        raise ValueError(f"n must be a positive integer (the number of wave components), got {n!r}")
    span = float(t[-1] - t[0] + dt)
    sep = 2.0 * math.pi / span if min_separation is None else finite_float("min_separation", min_separation)
    tmid = 0.5 * (t[0] + t[-1])
    tc = t - tmid
    x = np.array([float(eta.mean())])
    sol = None
    for k in range(n):
        rest = eta - _model(x, tc, k)
        spec = spectrum(t, rest, n_peaks=2 * n + 2, prominence=None)
        floor = 5.0 * float(np.median(spec.amplitude.values[1:]))  # noise peaks stay below this
        new = [(w, a) for w, a in zip(spec.peak_omega.values, spec.peak_amplitude.values)
               if a > floor and all(abs(w - x[2 + 3 * i]) >= sep for i in range(k))]
        if not new:
            raise ValueError(f"the spectrum of eta shows {k} separate peak(s) above its noise but n={n} components "
                             f"were asked for; pass a smaller n or a longer record (peaks closer than {sep:.3g} "
                             "rad/s merge)")
        w, a = new[0]
        x = np.concatenate([x, [a, w, float(np.angle(np.dot(rest, np.exp(-1j * w * tc))))]])
        if k == 0:
            x0 = x.copy()
        else:
            x0 = np.concatenate([x0, x[-3:]])
        sol = least_squares(lambda z, m=k + 1: _model(z, tc, m) - eta, x,
                            jac=lambda z, m=k + 1: _jac(z, tc, m), method="lm", xtol=1e-12, ftol=1e-12, gtol=1e-12)
        x = sol.x
    x = sol.x.copy()
    cov_c = covariance(sol.jac, sol.fun)
    # refer phases to t = 0: eps = eps_c - Omega t_mid, and keep amplitudes positive
    trans = np.eye(x.size)
    for i in range(n):
        j = 1 + 3 * i
        trans[j + 2, j + 1] = -tmid
        if x[j] < 0:
            x[j], x[j + 2] = -x[j], x[j + 2] + math.pi
        x[j + 2] = x[j + 2] - x[j + 1] * tmid
    cov = trans @ cov_c @ trans.T
    order = np.argsort([-x[1 + 3 * i] for i in range(n)])
    names, values, idx = ["mean"], [x[0]], [0]
    for rank, i in enumerate(order, 1):
        j = 1 + 3 * i
        phase = math.remainder(float(x[j + 2]), 2.0 * math.pi)
        names += [f"amplitude_{rank}", f"omega_{rank}", f"phase_{rank}"]
        values += [x[j], x[j + 1], phase]
        idx += [j, j + 1, j + 2]
    cov = cov[np.ix_(idx, idx)]
    x0s = x0[idx].copy()
    for k in range(n):
        x0s[3 + 3 * k] = math.remainder(x0s[3 + 3 * k] - x0s[2 + 3 * k] * tmid, 2.0 * math.pi)
    err = np.sqrt(np.clip(np.diag(cov), 0.0, None))
    units = {nm: ("m" if nm == "mean" or nm.startswith("amplitude") else "rad/s" if nm.startswith("omega") else "rad")
             for nm in names}
    comps = [WaveComponent(values[1 + 3 * k], values[2 + 3 * k], values[3 + 3 * k]) for k in range(n)]
    return WaveFit(method="wave components", var_names=names, params=dict(zip(names, map(float, values))),
                   stderr=dict(zip(names, map(float, err))), init_params=dict(zip(names, map(float, x0s))),
                   units=units, covar=cov, residual=-sol.fun, ndata=int(t.size), nvarys=len(names), nfev=int(sol.nfev),
                   success=bool(sol.success), message=f"nonlinear least squares of {n} components: {sol.message.rstrip('.')}",
                   components=comps, t=t, data=eta, best_fit=eta + sol.fun)
