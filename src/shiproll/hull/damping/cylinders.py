"""Ikeda's (1978) 16 measured two-dimensional cylinders: the error table of the eddy formula and its refit.

The table (``tests/data/ikeda-1978-cylinders/ikeda_sections.csv``, digitised by Alexandersson et al., MIT)
gives per cylinder the eddy part of the measured damping. The quantity Ikeda's formula predicts is the
equivalent linear ``B_E0_hat = (4 / (3 pi)) L d^4 omega_hat phi_a C_R / (V B^2)`` (column ``B_E0_HAT``; the
digitisers' ``B_E_star_hat`` is the same divided by ``8 / (3 pi)``).

:data:`CYLINDER_FIT` is a variant fitted **only** on these 16 points: Ikeda's sharpness factor
``f3 = 1 + 4 exp(-1.65e5 (1 - sigma)^2)`` rewritten in terms of the bilge radius,
``f3 = 1 + a exp(-w (R/d)^2)``, with ``a`` and ``w`` from least squares of ``log(C_R predicted / measured)``.
It fits the cylinders as well as Ikeda's form (same rms log error) but does not let the area coefficient of a
real, rounded-bilge section (``sigma`` set by R and H0) stand in for the sharpness of the bilge.
"""

from __future__ import annotations

import csv
import math
from pathlib import Path

import numpy as np

from .eddy import IKEDA_1978, EddyVariant, eddy_coefficient

# fitted by fit_cylinder_variant() on the 16 cylinders (tests check that a refit returns these)
CYLINDER_FIT = EddyVariant(amplitude=3.665524, width=175.80836, on="bilge_radius",
                           name="f3 on the bilge radius, fitted on Ikeda's 16 cylinders")


def read_cylinders(path, bilge_radius: dict | None = None) -> dict[str, np.ndarray]:
    """The cylinder table as arrays: ``model, phi_a, omega_hat, beam, draught, length, volume, sigma,
    g_depth, bilge_radius, measured`` (``B_E0_HAT``), ``c_r`` (measured C_R); ``g_depth`` is the table's
    ``OG/d`` times the draught, the depth of the roll axis below the waterline [m] (``og``, the same array, is its
    old name, kept for one release).

    ``bilge_radius``: ``{model: R [m]}`` replacing the table's bilge radius of those cylinders (e.g.
    ``{"B": 0.015}``, what cylinder B's sigma implies), to see how much a fit rests on one entry."""
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"cylinder table {path} not found (tests/data/ikeda-1978-cylinders/ikeda_sections.csv)")
    with path.open() as fh:
        rows = list(csv.DictReader(fh))
    f = lambda key: np.array([float(r[key]) if r[key] != "" else math.nan for r in rows])  # noqa: E731
    beam, d, sigma = f("beam"), f("T"), f("sigma")
    r_b = f("R")
    estimate = np.sqrt(np.maximum(beam * d * (1 - sigma), 0) / (2 * (1 - math.pi / 4)))
    r_b = np.where(np.isfinite(r_b), r_b, np.minimum(estimate, np.minimum(d, beam / 2)))
    model = np.array([r["model"] for r in rows])
    for name, value in (bilge_radius or {}).items():
        if name not in model:
            raise ValueError(f"bilge_radius names cylinder {name!r}, which is not in the table ({', '.join(sorted(set(model)))})")
        r_b = np.where(model == name, float(value), r_b)
    return {"model": model, "phi_a": f("phi_a"), "omega_hat": f("omega_hat"),
            "beam": beam, "draught": d, "length": f("L_pp"), "volume": f("Disp"), "sigma": sigma,
            "g_depth": f("OG/d") * d, "og": f("OG/d") * d, "bilge_radius": r_b, "measured": f("B_E0_HAT"),
            "c_r": f("C_r")}


def predicted_hat(cyl: dict, variant: EddyVariant = IKEDA_1978) -> np.ndarray:
    """``B_E0_hat`` predicted for each cylinder."""
    c_r = eddy_coefficient(cyl["beam"], cyl["draught"], cyl["sigma"], cyl["bilge_radius"], cyl["g_depth"], variant)
    return (4.0 / (3.0 * math.pi) * cyl["length"] * cyl["draught"] ** 4 * cyl["omega_hat"] * cyl["phi_a"] * c_r
            / (cyl["volume"] * cyl["beam"] ** 2))


def cylinder_table(path, variant: EddyVariant = IKEDA_1978) -> list[dict]:
    """Per cylinder: model, amplitude, omega_hat, measured and predicted ``B_E0_hat`` and the relative error."""
    cyl = read_cylinders(path)
    pred = predicted_hat(cyl, variant)
    return [{"model": str(m), "phi_a": float(p), "omega_hat": float(w), "measured": float(a),
             "predicted": float(b), "error": float(b / a - 1.0)}
            for m, p, w, a, b in zip(cyl["model"], cyl["phi_a"], cyl["omega_hat"], cyl["measured"], pred)]


def table_summary(rows: list[dict]) -> dict:
    """rms of log(predicted/measured), mean |error|, r^2 of predicted against measured."""
    meas = np.array([r["measured"] for r in rows])
    pred = np.array([r["predicted"] for r in rows])
    ss_res = np.sum((meas - pred) ** 2)
    ss_tot = np.sum((meas - meas.mean()) ** 2)
    return {"rms_log": float(np.sqrt(np.mean(np.log(pred / meas) ** 2))),
            "mean_abs_error": float(np.mean(np.abs(pred / meas - 1.0))),
            "median_abs_error": float(np.median(np.abs(pred / meas - 1.0))),
            "r2": float(1.0 - ss_res / ss_tot)}


def implied_bilge_radius(cyl: dict) -> dict[str, np.ndarray]:
    """The bilge radius [m] a rounded rectangle with two equal bilges needs to have the cylinder's area: from its
    area coefficient ``sigma`` and from its volume (``sigma = V / (L B d)``); beside the table's ``R``."""
    bd = cyl["beam"] * cyl["draught"]
    radius = lambda sigma: np.sqrt(np.maximum(bd * (1.0 - sigma), 0.0) / (2.0 * (1.0 - math.pi / 4)))  # noqa: E731
    return {"table": cyl["bilge_radius"], "sigma": radius(cyl["sigma"]),
            "volume": radius(cyl["volume"] / (cyl["length"] * bd))}


def rms_log_error(cyl: dict, variant: EddyVariant) -> float:
    """rms of ``log(C_R predicted / C_R measured)`` over the cylinders: what :func:`fit_cylinder_variant` minimises."""
    c_r = eddy_coefficient(cyl["beam"], cyl["draught"], cyl["sigma"], cyl["bilge_radius"], cyl["g_depth"], variant)
    return float(np.sqrt(np.mean(np.log(c_r / cyl["c_r"]) ** 2)))


def fit_cylinder_variant(path, exponent: float | None = 2.0, bilge_radius: dict | None = None) -> EddyVariant:
    """Refit ``f3 = 1 + a exp(-w (R/d)^p)`` on the 16 cylinders (least squares in log C_R).

    ``exponent``: the power ``p`` held fixed (2, the form of Ikeda's f3 and of :data:`CYLINDER_FIT`), or
    ``None`` to fit it with ``a`` and ``w`` (bounded to 0.5-10). ``bilge_radius`` as in :func:`read_cylinders`.

    Examples
    --------
    >>> from pathlib import Path
    >>> table = Path("tests/data/ikeda-1978-cylinders/ikeda_sections.csv")
    >>> v = fit_cylinder_variant(table) if table.is_file() else CYLINDER_FIT
    >>> round(v.amplitude, 3), v.exponent
    (3.666, 2.0)
    """
    from scipy.optimize import least_squares

    cyl = read_cylinders(path, bilge_radius)

    def variant(q):
        p = q[2] if exponent is None else exponent
        return EddyVariant(amplitude=q[0], width=q[1], on="bilge_radius", exponent=float(p))

    def residual(q):
        v = variant(q)
        return np.log(eddy_coefficient(cyl["beam"], cyl["draught"], cyl["sigma"], cyl["bilge_radius"],
                                       cyl["g_depth"], v)
                      / cyl["c_r"])

    if exponent is None:
        fit = least_squares(residual, [4.0, 176.0, 2.0], bounds=([0.0, 0.0, 0.5], [np.inf, np.inf, 10.0]),
                            xtol=1e-12, ftol=1e-12)
    else:
        if not exponent > 0.0:
            raise ValueError(f"exponent={exponent!r} must be a positive power of R/d (2 is Ikeda's form)")
        w0 = 100.0 ** (exponent / 2.0)
        fit = least_squares(residual, [4.0, w0], x_scale=[4.0, w0], bounds=(0.0, np.inf), xtol=1e-12, ftol=1e-12)
    v = variant(fit.x)
    name = CYLINDER_FIT.name if v.exponent == 2.0 else f"f3 = 1 + a exp(-w (R/d)^{v.exponent:.3g}), fitted on the cylinders"
    return EddyVariant(amplitude=float(v.amplitude), width=float(v.width), on="bilge_radius",
                       exponent=float(v.exponent), name=name)
