"""The stations as Ikeda's formulas see them: bilge radii by Ikeda's rule, Lewis coefficients from ``H0``,
whole-section contours, and the conversion of whatever the user passes into :class:`Sections`.

The station type, the Lewis form, the section contours and the table reader live in
:mod:`shiproll.hull.sections` (one implementation for lofting and damping); this module only adapts their
signatures to the ones the damping formulas are written in.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import replace
from pathlib import Path

import numpy as np

from ..sections import Sections, both_sides, read_sections
from ..sections import lewis_coefficients as _lewis_coefficients
from ..sections import section_contour as _section_contour

__all__ = ["Sections", "as_sections", "bilge_radius", "lewis_coefficients", "read_sections", "section_contour"]


def g_depth_given(g_depth, og, where: str):
    """The depth of G below the waterline ``d - KG`` [m] from ``g_depth=``, or from ``og=``, its old name.

    Examples
    --------
    >>> g_depth_given(0.3, None, "eddy_damping")
    0.3
    """
    if og is not None:
        if g_depth is not None:
            raise TypeError(f"give {where} g_depth= only (og= is its old name)")
        warnings.warn(f"{where}(og=) is now g_depth=, the depth of G below the waterline (d - KG, that is -OG with "
                      "OG = KG - d as shiproll.constants defines it)", DeprecationWarning, stacklevel=3)
        return og
    if g_depth is None:
        raise TypeError(f"{where} needs g_depth= [m], the depth of G below the waterline (d - KG)")
    return g_depth


def bilge_radius(sections: Sections) -> np.ndarray:
    """Bilge radius of each section [m]: the given one, else from the missing area of two round bilges.

    ``2 R^2 (1 - pi/4) = B d (1 - sigma)``, limited to ``min(d, B/2)`` (Ikeda's rule).

    Examples
    --------
    >>> s = Sections(x=[0, 1], beam=[2, 2], draught=[1, 1], area=[2 - 2 * 0.25 * (1 - math.pi / 4)] * 2)
    >>> [round(float(r), 6) for r in bilge_radius(s)]
    [0.5, 0.5]
    """
    b, d, sigma = sections.beam, sections.draught, sections.area_coefficient
    estimate = np.sqrt(np.maximum(b * d * (1.0 - sigma), 0.0) / (2.0 * (1.0 - math.pi / 4.0)))
    given = sections.bilge_radius
    r = np.where(np.isfinite(given), given, estimate)
    return np.minimum(r, np.minimum(d, b / 2.0))


def lewis_coefficients(h0, sigma):
    """Lewis-form coefficients ``(a1, a3)`` from ``H0 = B/(2d)`` and the area coefficient ``sigma``
    (:func:`shiproll.hull.sections.lewis_coefficients` of a section of beam ``2 H0`` and draught 1).

    The contour ``y = M ((1 + a1) sin(psi) - a3 sin(3 psi))``, ``z = -M ((1 - a1) cos(psi) + a3 cos(3 psi))``,
    ``psi`` from the keel, has half beam ``M (1 + a1 + a3)``, draught ``M (1 - a1 + a3)`` and area coefficient
    ``pi (1 - a1^2 - 3 a3^2) / (4 ((1 + a3)^2 - a1^2))``.

    Examples
    --------
    >>> a1, a3 = lewis_coefficients(1.0, math.pi / 4)  # a circle
    >>> round(float(a1), 12), round(float(a3), 12)
    (0.0, 0.0)
    """
    _, a1, a3 = _lewis_coefficients(2.0 * np.asarray(h0, dtype=float), 1.0, sigma)
    return a1, a3


def section_contour(beam, draught, area, r_bilge, n=60):
    """Contour of a section: points ``(y, z)`` [m] from the port waterline over the keel to the starboard one.

    A rounded rectangle where a round bilge of radius ``r_bilge`` fits ``beam``, ``draught`` and ``area``
    exactly (a Lewis form with an area coefficient near 1 bulges and dips below the keel), otherwise the Lewis
    form of the section (:func:`shiproll.hull.sections.section_contour` with ``form="exact"``, not
    resampled). ``2 n + 1`` points, ``n`` panels a side.
    """
    y, depth, _, _ = _section_contour(beam, draught, area, r_bilge, form="exact", n=n, resample=False)
    return both_sides(y, depth)


def as_sections(hull) -> Sections:
    """Sections of ``hull``: a :class:`Sections`, an object with ``.sections`` and ``.length`` (a
    :class:`~shiproll.hull.Hull`), a mapping (dict, DataFrame) with the fields and ``length``, or a CSV path.

    A hull's stations are taken with its length; stations cut from a mesh that miss the waterline are
    refused here (Ikeda's formulas need every station).
    """
    if isinstance(hull, Sections):
        sec = replace(hull, form=()) if hull.form else hull
    elif hasattr(hull, "sections") and not isinstance(hull, (str, Path)):
        sec, length = hull.sections, getattr(hull, "length", None)
        if isinstance(sec, Sections):
            sec = sec if length is None else replace(sec, length=length, form=())
        else:
            sec = read_sections(sec, lpp=length)
    else:
        try:
            sec = read_sections(hull)
        except TypeError as exc:
            raise TypeError(f"cannot read sections from {type(hull).__name__}: give a Sections, a hull with "
                            ".sections and .length, a dict or table with x, beam, draught, area, bilge_radius, "
                            "length, or a CSV path") from exc
    if sec.x.size < 2:
        raise ValueError(f"Ikeda's method integrates over the stations and needs at least two, got {sec.x.size}")
    return sec
