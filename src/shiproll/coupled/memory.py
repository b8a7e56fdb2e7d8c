"""Radiation memory of a floating body: Ogilvie's relations, the retardation kernels and their state-space fit.

Cummins' equation replaces the frequency-dependent added mass and damping by the added mass at infinite frequency
``A_inf`` and a convolution with the retardation kernel ``K(t)`` (Cummins 1962; Ogilvie 1964):

    K(t) = (2 / pi) int_0^inf B(w) cos(w t) dw,        A(w) = A_inf - (1 / w) int_0^inf K(t) sin(w t) dt

so that the kernel's transfer function is ``K(i w) = B(w) + i w (A(w) - A_inf)``. The convolution
``mu(t) = int_0^t K(t - tau) x'(tau) dtau`` is replaced by a linear state-space system
``z' = A_m z + B_m x'``, ``mu = C_m z`` whose transfer function is fitted to ``K(i w)`` on the frequencies the
boundary-element solver gave, by vector fitting (Gustavsen & Semlyen 1999, "Rational approximation of frequency
domain responses by vector fitting", IEEE Trans. Power Delivery 14(3)), with the poles kept stable. The order
rises until the fit meets a stated error (Perez & Fossen 2008, "Time- vs. frequency-domain identification of
parametric radiation force models for marine structures at zero speed", Modeling, Identification and Control
29(1), compare the approaches). The memory then costs a few states per coupled pair of degrees of freedom, not a
convolution per step.

Examples
--------
A kernel of one damped mode, ``K(t) = exp(-a t) (cos(b t) - (a / b) sin(b t))`` (no damping of a steady
motion: ``K(i w) -> 0`` as ``w -> 0``), is recovered with two states:

>>> import numpy as np
>>> w = np.linspace(0.02, 12.0, 400)
>>> a, b = 0.6, 2.0
>>> K = 1j * w / ((a + 1j * w) ** 2 + b**2)          # its transfer function
>>> fit = fit_kernel(w, K.real, K.imag / w)            # B(w) and A(w) - A_inf
>>> fit.order, bool(fit.error < 1e-9)
(2, True)
>>> np.round(fit.kernel(np.array([0.0, 1.0])), 6)
array([ 1.      , -0.378096])
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .._validation import positive_float

#: the fit error (largest ``|K_fit(i w) - K(i w)|`` over the frequencies, relative to the largest ``|K(i w)|``) at
#: which the order stops rising, by default
DEFAULT_TOLERANCE = 0.005
#: the fit weighs each frequency by 1 / max(|K(i w)|, RELATIVE_FLOOR max |K|)
RELATIVE_FLOOR = 0.05
#: the highest order tried, by default
DEFAULT_MAX_ORDER = 20


@dataclass(frozen=True)
class KernelFit:
    """A state-space approximation ``z' = A z + B u``, ``y = C z`` of one retardation kernel.

    Attributes
    ----------
    poles, residues : ndarray of complex
        ``K(s) = sum_k residues[k] / (s - poles[k])`` (conjugate pairs both listed) [1/s and kernel units / s].
    a, b, c : ndarray
        The real realisation: ``a`` (n, n) [1/s], ``b`` (n,), ``c`` (n,) [kernel units / s].
    error : float
        Largest ``|K_fit(i w) - K(i w)|`` on the fitted frequencies over the largest ``|K(i w)|`` [1].
    error_damping, error_added_mass : float
        The same for ``B(w)`` (over the largest ``|B|``) and ``A(w) - A_inf`` (over its largest magnitude).
    correction : float
        What the fit adds to the given ``A_inf`` (``estimate_inf=True``; else 0) [added-mass units].

    Examples
    --------
    >>> import numpy as np
    >>> w = np.linspace(0.05, 8.0, 200)
    >>> K = 1j * w / ((0.4 + 1j * w) ** 2 + 2.0**2)
    >>> fit = fit_kernel(w, K.real, K.imag / w)
    >>> fit.order, fit.a.shape, np.round(fit.transfer([1.0]), 4)
    (2, (2, 2), array([0.0753+0.2974j]))
    """

    poles: np.ndarray
    residues: np.ndarray
    a: np.ndarray = field(repr=False)
    b: np.ndarray = field(repr=False)
    c: np.ndarray = field(repr=False)
    error: float
    error_damping: float
    error_added_mass: float
    correction: float = 0.0

    @property
    def order(self) -> int:
        """The number of states."""
        return int(self.poles.size)

    def transfer(self, omega) -> np.ndarray:
        """``K(i w)`` of the fit's memory (``B_fit = Re``, ``A_fit - A_inf - correction = Im / w``)."""
        s = 1j * np.asarray(omega, float)[..., None]
        return np.sum(self.residues / (s - self.poles), axis=-1)

    def kernel(self, t) -> np.ndarray:
        """The fit's impulse response ``K_fit(t)`` at times ``t >= 0`` [s]."""
        t = np.asarray(t, float)[..., None]
        return np.real(np.sum(self.residues * np.exp(self.poles * t), axis=-1))


def retardation_kernel(omega, damping, t) -> np.ndarray:
    """``K(t) = (2 / pi) int B(w) cos(w t) dw`` by the trapezoidal rule on the given frequencies.

    The damping is taken to fall linearly to zero at ``w = 0`` below the lowest frequency given and to vanish above
    the highest: give frequencies up to where ``B`` has died away.

    Parameters
    ----------
    omega : array_like
        Increasing frequencies [rad/s].
    damping : array_like
        ``B(w)`` on them (any trailing shape, e.g. (n_omega, n_dof, n_dof)).
    t : array_like
        Times [s].

    Returns
    -------
    ndarray
        ``K`` of shape ``t.shape + damping.shape[1:]`` [damping units / s].

    Examples
    --------
    The damping of the kernel ``K(t) = exp(-a t) cos(b t)``, given up to 400 rad/s:

    >>> import numpy as np
    >>> w = np.linspace(1e-3, 400.0, 200001)
    >>> a, b = 0.6, 2.0
    >>> B = ((a + 1j * w) / ((a + 1j * w) ** 2 + b**2)).real
    >>> np.round(retardation_kernel(w, B, [0.0, 1.0]), 4)             # 1 and -0.2284, less the cut-off tail
    array([ 0.999 , -0.2284])
    """
    w = np.asarray(omega, float)
    b = np.asarray(damping, float)
    if w.ndim != 1 or w.size < 2 or np.any(np.diff(w) <= 0) or w[0] < 0:
        raise ValueError("omega must be increasing non-negative frequencies [rad/s], at least two")
    if b.shape[0] != w.size:
        raise ValueError(f"damping has {b.shape[0]} rows for {w.size} frequencies")
    if w[0] > 0:
        w = np.concatenate([[0.0], w])
        b = np.concatenate([np.zeros((1,) + b.shape[1:]), b])
    t = np.asarray(t, float)
    dw = np.diff(w)
    weights = np.zeros(w.size)
    weights[1:] += 0.5 * dw
    weights[:-1] += 0.5 * dw                                    # the trapezoidal rule's weights
    flat = b.reshape(w.size, -1)
    K = (2.0 / np.pi) * np.cos(np.multiply.outer(t.ravel(), w)) @ (weights[:, None] * flat)
    return K.reshape(t.shape + b.shape[1:])


def infinite_frequency_added_mass(omega, added_mass, damping, *, t_max=None, n_t=4000):
    """``A_inf`` by Ogilvie's relation, averaged over the given frequencies (where no solver gives it).

    ``A_inf = A(w) + (1 / w) int_0^T K(t) sin(w t) dt`` with the kernel of :func:`retardation_kernel`;
    the estimate at each frequency is averaged over the upper half of them.

    Examples
    --------
    >>> import numpy as np
    >>> w = np.linspace(0.01, 60.0, 6000)
    >>> a = 0.5
    >>> B = 2 * a / (a**2 + w**2)            # K(t) = 2 exp(-a t)
    >>> A = 3.0 - 2 / (a**2 + w**2)          # A_inf = 3
    >>> round(float(infinite_frequency_added_mass(w, A, B, t_max=40.0)), 3)
    3.0
    """
    w = np.asarray(omega, float)
    A = np.asarray(added_mass, float)
    if t_max is None:
        t_max = 40.0 * 2 * np.pi / max(w[w > 0].min(), 1e-3)
    t = np.linspace(0.0, positive_float("t_max", t_max), int(n_t))
    K = retardation_kernel(w, damping, t).reshape(t.size, -1)  # (n_t, pairs)
    integral = np.trapezoid(np.sin(np.multiply.outer(w, t))[:, :, None] * K[None], t, axis=1)
    est = A + (integral / w[:, None]).reshape(A.shape)
    upper = w >= np.median(w)
    return est[upper].mean(axis=0)


# ---------------------------------------------------------------------------------------------- vector fitting
def _basis(s, poles):
    """Real basis of the partial fractions over the poles: a real pole gives one column, a pair two."""
    cols = []
    k = 0
    while k < poles.size:
        p = poles[k]
        if p.imag == 0.0:
            cols.append(1.0 / (s - p))
            k += 1
        else:
            cols.append(1.0 / (s - p) + 1.0 / (s - np.conj(p)))
            cols.append(1j / (s - p) - 1j / (s - np.conj(p)))
            k += 2
    return np.column_stack(cols)


def _realify(M):
    """Stack real and imaginary parts of a complex least-squares system."""
    return np.vstack([M.real, M.imag])


def _relocate(s, f, poles, slope, weight):
    """One vector-fitting iteration: the zeros of the weight function are the new poles. ``slope``: the fitted
    function has a term ``e s`` besides its partial fractions."""
    phi = _basis(s, poles)
    n = phi.shape[1]
    extra = [s[:, None]] if slope else []
    lhs = np.hstack([phi, *extra, -f[:, None] * phi])
    ww = np.concatenate([weight, weight])
    coef, *_ = np.linalg.lstsq(ww[:, None] * _realify(lhs), ww * np.concatenate([f.real, f.imag]), rcond=None)
    ct = coef[n + len(extra):]
    # the zeros of sigma(s) = 1 + sum ct phi: eigenvalues of A - b ct^T in the real block form of the poles
    a, bvec, _ = _realisation(poles, np.zeros(poles.size, complex))
    z = np.linalg.eigvals(a - np.outer(bvec, ct))
    z = np.where(z.real > 0, -np.conj(z), z)                  # keep the poles stable (flip them)
    z = np.where(z.real == 0, z - 1e-9 * np.abs(z) - 1e-12, z)
    return _ordered(z)


def _ordered(z):
    """Real poles first, then each pair with the positive imaginary part first."""
    tol = 1e-9 * np.maximum(np.abs(z), 1e-300)
    real = np.sort(z[np.abs(z.imag) <= tol].real).astype(complex)
    upper = z[z.imag > tol]
    upper = upper[np.argsort(upper.imag)]
    out = [real]
    for p in upper:
        out.append(np.array([p, np.conj(p)]))
    return np.concatenate(out) if out else z


def _residues(s, f, poles, slope, weight, static=True):
    """Least-squares residues on fixed poles: the complex residue of every pole, and the slope ``e`` (0 without).

    ``static``: the kernel's transfer function vanishes at ``w = 0`` (no damping of a steady motion), held by a
    heavily weighted equation (the fitted frequencies do not reach 0, and a free fit leaves there a spurious
    damping of slow motions, of a dof without stiffness above all).
    """
    phi = _basis(s, poles)
    if slope:
        phi = np.hstack([phi, s[:, None]])
    ww = np.concatenate([weight, weight])
    lhs = ww[:, None] * _realify(phi)
    rhs = ww * np.concatenate([f.real, f.imag])
    if static:
        at0 = _basis(np.zeros(1, complex), poles)
        if slope:
            at0 = np.hstack([at0, np.zeros((1, 1))])
        big = 1e4 * math.sqrt(s.size) * float(weight.max())
        lhs = np.vstack([lhs, big * at0.real])
        rhs = np.concatenate([rhs, [0.0]])
    coef, *_ = np.linalg.lstsq(lhs, rhs, rcond=None)
    res = np.zeros(poles.size, complex)
    k = j = 0
    while k < poles.size:
        if poles[k].imag == 0.0:
            res[k] = coef[j]
            k += 1
            j += 1
        else:
            res[k] = coef[j] + 1j * coef[j + 1]
            res[k + 1] = np.conj(res[k])
            k += 2
            j += 2
    return res, (float(coef[-1]) if slope else 0.0)


def _realisation(poles, residues):
    """Real ``(a, b, c)`` of ``sum residues / (s - poles)``: 2x2 blocks for the pairs."""
    n = poles.size
    a = np.zeros((n, n))
    b = np.zeros(n)
    c = np.zeros(n)
    k = 0
    while k < n:
        p, r = poles[k], residues[k]
        if p.imag == 0.0:
            a[k, k], b[k], c[k] = p.real, 1.0, r.real
            k += 1
        else:
            a[k:k + 2, k:k + 2] = [[p.real, p.imag], [-p.imag, p.real]]
            b[k:k + 2] = [2.0, 0.0]
            c[k:k + 2] = [r.real, r.imag]
            k += 2
    return a, b, c


def _fit_order(s, f, order, iterations, slope=False, weight=None):
    wmax = float(np.abs(s).max())
    wmin = float(np.abs(s).min())
    beta = np.linspace(max(wmin, 1e-3 * wmax), wmax, order // 2)
    poles = np.concatenate([[complex(-bb / 100.0, bb), complex(-bb / 100.0, -bb)] for bb in beta]) if order > 1 \
        else np.array([complex(-0.5 * (wmin + wmax), 0.0)])
    if order % 2 == 1 and order > 1:
        poles = np.concatenate([[complex(-wmax, 0.0)], poles])
    weight = np.ones(s.size) if weight is None else weight
    for _ in range(iterations):
        poles = _relocate(s, f, poles, slope, weight)
    return (poles, *_residues(s, f, poles, slope, weight))


def fit_kernel(omega, damping, added_mass_change, *, tol=DEFAULT_TOLERANCE, max_order=DEFAULT_MAX_ORDER,
               min_order=2, iterations=20, estimate_inf=False) -> KernelFit:
    """Fit a stable state-space model to ``K(i w) = B(w) + i w (A(w) - A_inf)`` of one pair of dofs.

    Parameters
    ----------
    omega : array_like
        Frequencies [rad/s] of the boundary-element solution (positive).
    damping : array_like
        ``B(w)`` on them [N s/m, N m s, ...].
    added_mass_change : array_like
        ``A(w) - A_inf`` on them [kg, kg m^2, ...].
    tol : float
        The order rises (``min_order``, ``min_order + 1``, ...) until the fit's error (largest
        ``|K_fit - K|`` over the largest ``|K|`` on the frequencies) is at most ``tol``.
    max_order : int
        Highest order tried; if none meets ``tol`` the best is returned (its error says so).
    iterations : int
        Pole relocations of vector fitting per order.
    estimate_inf : bool
        Fit ``A_inf`` too: the data's ``A_inf`` is corrected by the ``correction`` that makes them best fit a causal
        kernel (the fitted function gains a term ``i w correction``, which belongs to the added mass, not the
        memory). A panel method's ``A(w)``, ``B(w)`` and ``A_inf`` agree with Ogilvie's relations only as its mesh
        converges; on a coarse mesh the correction is a fraction of a per cent of ``A_inf`` and the fit is better.

    Returns
    -------
    KernelFit

    Examples
    --------
    A kernel of two modes: the order rises until the error is below ``tol``.

    >>> import numpy as np
    >>> w = np.linspace(0.05, 8.0, 200)
    >>> s = 1j * w
    >>> K = s / ((0.4 + s) ** 2 + 4.0) + 0.3 * s / ((0.9 + s) ** 2 + 12.0)
    >>> fit = fit_kernel(w, K.real, K.imag / w, tol=1e-6)
    >>> fit.order, bool(fit.error < 1e-6)
    (4, True)
    """
    w = np.asarray(omega, float)
    B = np.asarray(damping, float)
    dA = np.asarray(added_mass_change, float)
    if w.ndim != 1 or w.size < 4 or np.any(w <= 0) or np.any(~np.isfinite(w)):
        raise ValueError("fitting the memory needs at least 4 positive finite frequencies [rad/s]")
    if B.shape != w.shape or dA.shape != w.shape:
        raise ValueError(f"damping and added_mass_change must have one value per frequency ({w.size})")
    if not (np.all(np.isfinite(B)) and np.all(np.isfinite(dA))):
        raise ValueError("the damping or added mass holds non-finite values (a failed BEM frequency?)")
    tol = positive_float("tol", tol)
    if int(min_order) < 1:
        raise ValueError(f"the memory's order must be at least 1, got min_order={min_order}")
    if int(max_order) < int(min_order):
        raise ValueError(f"max_order={max_order} is below min_order={min_order}")
    K = B + 1j * w * dA
    scale = float(np.abs(K).max())
    if scale == 0.0:
        raise ValueError("the kernel is zero at every frequency: there is no memory to fit")
    s = 1j * w
    f = K / scale
    # relative weights with a floor: the small kernel at low frequencies (slow motions, a dof without stiffness)
    # is fitted as closely, relative to itself, as the peak
    weight = 1.0 / np.maximum(np.abs(f), RELATIVE_FLOOR)
    best = None
    for order in range(int(min_order), int(max_order) + 1):
        poles, res, e = _fit_order(s, f, order, int(iterations), bool(estimate_inf), weight)
        fitted = np.sum(res / (s[:, None] - poles), axis=1) + e * s
        err = float(np.abs(fitted - f).max())
        if best is None or err < best[0]:
            best = (err, poles, res, e)
        if err <= tol:
            break
    err, poles, res, e = best
    res = res * scale
    e = e * scale
    a, b, c = _realisation(poles, res)
    fitted = np.sum(res / (s[:, None] - poles), axis=1) + e * s
    eb = float(np.abs(fitted.real - B).max() / max(np.abs(B).max(), 1e-300))
    ea = float(np.abs(fitted.imag / w - dA).max() / max(np.abs(dA).max(), 1e-300))
    return KernelFit(poles=poles, residues=res, a=a, b=b, c=c, error=err, error_damping=eb, error_added_mass=ea,
                     correction=float(e))
