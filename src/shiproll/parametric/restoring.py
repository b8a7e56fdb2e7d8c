"""The restoring of a ship passing a wave: GZ(phi, crest position) as a smooth, periodic law.

A table from :func:`~shiproll.parametric.gz_in_waves` over crest positions evenly spaced across one
wave length and heel angles from 0 becomes

    GZ(phi, x_c) = sum_p c_p(x_c) (phi / phi_max)^(2p - 1),

an odd polynomial in the heel (least squares at each crest position, the slope at 0 tied to the metacentric
GM in the wave by a heavily weighted row) whose coefficients are trigonometric (Fourier) interpolants in
the crest position. It is odd in ``phi`` (port and starboard alike) and exact for an odd polynomial of
degree up to ``2 P - 1``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

GM_WEIGHT = 1e3


@dataclass(frozen=True)
class WaveRestoring:
    """``GZ(phi, x_c)`` [m] of a ship in a regular longitudinal wave (build with :meth:`from_table`).

    Attributes
    ----------
    wave_length : float
        [m], the period in ``x_c``.
    phi_max : float
        Largest heel of the table [rad]; the law is not used beyond it.
    coefficients : ndarray, shape (P, M)
        Complex Fourier coefficients of ``c_p`` over ``exp(i m k x_c)``, ``m = 0 .. M-1`` (real part of
        the sum, the m > 0 terms doubled).

    Examples
    --------
    A GM of 1 m swinging by 30 % over a 100 m wave, linear in the heel:

    >>> import numpy as np, xarray as xr
    >>> xc, phi = np.arange(8) * 12.5, np.radians([0.0, 10.0, 20.0])
    >>> gm = 1.0 + 0.3 * np.cos(2 * np.pi * xc / 100.0)
    >>> ds = xr.Dataset({"gz_wave": (("crest_position", "heel_angle"), gm[:, None] * phi[None, :]),
    ...                  "gm_wave": ("crest_position", gm), "gm": ((), 1.0), "wave_length": ((), 100.0)},
    ...                 coords={"crest_position": xc, "heel_angle": phi})
    >>> law = WaveRestoring.from_table(ds)
    >>> round(float(law.gm(25.0)), 6), round(float(law(0.1, 0.0)), 6)
    (1.0, 0.13)
    """

    wave_length: float
    phi_max: float
    coefficients: np.ndarray
    origin: float

    @classmethod
    def from_table(cls, wave, degree=9):
        """Fit a :func:`gz_in_waves` dataset (crest positions evenly over one wave length, heels from 0).

        Examples
        --------
        >>> import numpy as np, xarray as xr
        >>> xc = np.arange(8) * 100.0 / 8
        >>> phi = np.radians(np.arange(0, 41, 5.0))
        >>> gm = 1.0 + 0.3 * np.cos(2 * np.pi * xc / 100.0)
        >>> ds = xr.Dataset({"gz_wave": (("crest_position", "heel_angle"), gm[:, None] * np.sin(phi)),
        ...                  "gm_wave": ("crest_position", gm), "wave_length": ((), 100.0)},
        ...                 coords={"crest_position": xc, "heel_angle": phi})
        >>> law = WaveRestoring.from_table(ds)
        >>> round(float(law(np.radians(20.0), 25.0)), 6)   # GM sin(phi) at a quarter wave length
        0.34202
        """
        lam = float(wave["wave_length"])
        xc = np.asarray(wave["crest_position"].values, float)
        phi = np.asarray(wave["heel_angle"].values, float)
        gz = np.asarray(wave["gz_wave"].values, float)
        gm = np.asarray(wave["gm_wave"].values, float)
        if np.isnan(gz).any() or np.isnan(gm).any():
            raise ValueError("the wave table has NaN (points where the hull could not be balanced); "
                             "lower the wave or the heel range of gz_in_waves")
        if xc.size >= 2 and abs((xc[-1] - xc[0]) - lam) < 1e-9 * lam:
            xc, gz, gm = xc[:-1], gz[:-1], gm[:-1]  # the end point repeats the start
        step = lam / xc.size
        if xc.size < 4 or not np.allclose(np.diff(xc), step, rtol=1e-6, atol=1e-9 * lam):
            raise ValueError(f"the crest positions must be evenly spaced over one wave length ({lam:g} m) with at "
                             f"least 4 of them, got {xc.size} from {xc[0]:g} to {xc[-1]:g} m; pass e.g. "
                             "x0 + np.arange(n) * wave_length / n")
        keep = phi > 0
        if keep.sum() < 2:
            raise ValueError("the wave table needs at least two heel angles above 0 for the roll law")
        phi, gz = phi[keep], gz[:, keep]
        pmax = float(phi.max())
        n_terms = max(1, min((int(degree) + 1) // 2, int(keep.sum())))
        powers = 2 * np.arange(n_terms) + 1
        basis = (phi[:, None] / pmax) ** powers[None, :]
        slope = np.zeros(n_terms)
        slope[0] = 1.0 / pmax  # d/dphi of (phi / phi_max) at 0
        a = np.vstack([basis, GM_WEIGHT * slope[None, :]])
        rhs = np.hstack([gz, GM_WEIGHT * gm[:, None]])  # (crest, heel + 1)
        coef, *_ = np.linalg.lstsq(a, rhs.T, rcond=None)  # (P, crest)
        spec = np.fft.rfft(coef, axis=1) / xc.size
        spec[:, 1:] *= 2.0
        if xc.size % 2 == 0:
            spec[:, -1] /= 2.0  # the Nyquist term is not doubled
        return cls(lam, pmax, spec, float(xc[0]))

    def coefficients_at(self, crest):
        """``c_p(x_c)`` [m], shape (P,)."""
        m = np.arange(self.coefficients.shape[1])
        ph = np.exp(1j * 2.0 * math.pi * m * (crest - self.origin) / self.wave_length)
        return (self.coefficients @ ph).real

    def __call__(self, phi, crest):
        """``GZ(phi, x_c)`` [m] (odd in ``phi``)."""
        c = self.coefficients_at(crest)
        x = np.asarray(phi, float) / self.phi_max
        powers = 2 * np.arange(c.size) + 1
        return np.sum(c * x[..., None] ** powers, axis=-1)

    def gm(self, crest):
        """Slope of the law at ``phi = 0`` [m]: the GM in the wave."""
        return float(self.coefficients_at(crest)[0]) / self.phi_max
