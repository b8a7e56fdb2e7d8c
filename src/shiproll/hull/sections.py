"""Stations of a hull: the table type, section forms (Lewis, rounded rectangle), the table reader and lofting.

The one home of the station geometry: :class:`Sections` is what :attr:`Hull.sections` returns and what
Ikeda's damping (:mod:`shiproll.hull.damping`, which adapts a few signatures in its ``sections`` module)
reads; :func:`read_table` / :func:`read_sections` read the package's own tables and the KVLCC2 layout.

A station is given by its waterline beam ``B``, its draught ``T`` (from the design waterline down to its
keel), its submerged area ``A`` (or area coefficient ``sigma = A / (B T)``) and, where known, a bilge
radius ``r``. Forms:

* **Lewis form** (conformal map of a circle, Lewis 1929): half-breadth and depth
  ``y = M[(1 + a1) sin t - a3 sin 3t]``, ``d = M[(1 - a1) cos t + a3 cos 3t]``, ``t`` in ``[0, pi/2]``,
  with ``H = B / (2T)``, ``a1 = (1 + a3)(H - 1)/(H + 1)`` and ``a3`` from the area coefficient
  (``c1 = 3 + 4 sigma/pi + (1 - 4 sigma/pi) ((H - 1)/(H + 1))^2``, ``a3 = (-c1 + 3 + sqrt(9 - 2 c1)) / c1``).
* **Rounded rectangle**: vertical sides, flat bottom, circular bilges of radius ``r``; area
  ``B T - 2 (1 - pi/4) r^2``.

Near ``sigma = 1`` a Lewis form bulges below the keel or beyond the half-beam; then (``form="auto"``) the
rounded rectangle with the radius that keeps the area is used instead.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np


FIELDS = ("x", "beam", "draught", "area", "bilge_radius")


@dataclass(frozen=True)
class Sections:
    """Stations of a hull at the design draught, arrays of equal length ordered by ``x``.

    The one station type of the package: what :meth:`Hull.from_sections` lofts, what
    :attr:`Hull.sections` returns (lofted or cut from a mesh) and what Ikeda's damping
    (:mod:`shiproll.hull.damping`) reads.

    Parameters
    ----------
    x : array_like
        Station positions [m], forward positive.
    beam : array_like
        Waterline beam of each section [m].
    draught : array_like
        Draught of each section, from the waterline to the section's keel [m].
    area : array_like
        Submerged section area (both sides) [m^2].
    bilge_radius : array_like, optional
        Bilge radius [m]; NaN where unknown (Lewis-form stations, cut meshes).
    length : float, optional
        Length between perpendiculars [m]; default ``x[-1] - x[0]`` (0 for a single station).
    form : tuple of str, optional
        ``"lewis"``, ``"rounded"`` or ``"mesh"`` per station where known (a lofted or cut hull). Only
        ``"mesh"`` stations (cut from a mesh, which may miss the waterline there) may hold NaN and an area
        above ``1.5 beam draught`` (a bulb below a fine waterline).

    Examples
    --------
    >>> s = Sections(x=[0, 1, 2], beam=[1, 1, 1], draught=[0.5, 0.5, 0.5], area=[0.5, 0.5, 0.5])
    >>> float(s.area_coefficient[0])
    1.0
    """

    x: np.ndarray
    beam: np.ndarray
    draught: np.ndarray
    area: np.ndarray
    bilge_radius: np.ndarray | None = None
    length: float | None = None
    form: tuple = ()

    def __post_init__(self):
        arrays = {}
        for name in FIELDS:
            value = getattr(self, name)
            if value is None and name == "bilge_radius":
                value = np.full(np.shape(self.x), np.nan)
            a = np.atleast_1d(np.asarray(value, dtype=float))
            if a.ndim != 1:
                raise ValueError(f"section field {name!r} must be one-dimensional, got shape {a.shape}")
            arrays[name] = a
        n = arrays["x"].size
        for name, a in arrays.items():
            if a.size != n:
                raise ValueError(f"section field {name!r} has {a.size} values but x has {n}; give one per station")
        form = tuple(self.form)
        if form and len(form) != n:
            raise ValueError(f"form has {len(form)} entries but x has {n}; give one per station")
        cut = np.array([f == "mesh" for f in form], dtype=bool) if form else np.zeros(n, dtype=bool)
        for name in ("beam", "draught", "area"):
            a = arrays[name]
            if np.any((~np.isfinite(a) | (a <= 0.0)) & ~(cut & np.isnan(a))):
                raise ValueError(f"section {name} must be finite and > 0 at every station, got {a}")
        bad = (arrays["area"] > 1.5 * arrays["beam"] * arrays["draught"]) & ~cut  # a cut bulb may be wider
        if np.any(bad):
            raise ValueError(f"section area exceeds 1.5 beam * draught at stations {np.flatnonzero(bad).tolist()}: "
                             "the area is of the whole section (both sides), in m^2, with the waterline beam")
        order = np.argsort(arrays["x"], kind="stable")
        arrays = {k: v[order] for k, v in arrays.items()}
        if np.any(np.diff(arrays["x"]) <= 0):
            raise ValueError("station positions x must be distinct; two stations share one x")
        for name, a in arrays.items():
            object.__setattr__(self, name, a)
        object.__setattr__(self, "form", tuple(form[i] for i in order) if form else ())
        # a single station (a cut for a check) has no span and keeps length 0 unless one is given
        length = float(arrays["x"][-1] - arrays["x"][0]) if self.length is None else float(self.length)
        if not (length > 0 or (self.length is None and n == 1)):
            raise ValueError(f"length must be > 0 m, got {length}")
        object.__setattr__(self, "length", length)

    @property
    def area_coefficient(self) -> np.ndarray:
        """Section area coefficient ``sigma = area / (beam draught)``, at most 1 (a section wider below the
        waterline than at it, e.g. a bulb, is treated as a rectangle by the section formulas)."""
        with np.errstate(divide="ignore", invalid="ignore"):
            return np.minimum(self.area / (self.beam * self.draught), 1.0)

    @property
    def half_beam_ratio(self) -> np.ndarray:
        """``H0 = beam / (2 draught)``."""
        return self.beam / (2.0 * self.draught)

    @property
    def volume(self) -> float:
        """Displaced volume from the section areas (trapezoidal rule) [m^3]."""
        return float(np.trapezoid(self.area, self.x))

    def integrate(self, per_length) -> float:
        """Integral over the stations (trapezoidal rule) of a per-unit-length quantity."""
        return float(np.trapezoid(np.asarray(per_length, dtype=float), self.x))

    def scaled(self, factor: float) -> "Sections":
        """The stations of a geometrically similar hull: lengths times ``factor``, areas times ``factor^2``
        (``factor = 1 / lambda`` for a model at scale ``1:lambda``).

        Examples
        --------
        >>> s = Sections(x=[0, 68], beam=[6.8, 6.8], draught=[3.4, 3.4], area=[20.0, 20.0]).scaled(1 / 68)
        >>> s.length, round(float(s.area[0]), 12)
        (1.0, 0.004325259516)
        """
        f = float(factor)
        if not (math.isfinite(f) and f > 0):
            raise ValueError(f"factor must be finite and > 0, got {factor!r}")
        return Sections(x=self.x * f, beam=self.beam * f, draught=self.draught * f, area=self.area * f * f,
                        bilge_radius=self.bilge_radius * f, length=self.length * f, form=self.form)

    def to_xarray(self):
        """The stations as an ``xarray.Dataset`` over ``station`` with units."""
        import xarray as xr

        from .._metadata import attrs

        data = {name: ("station", getattr(self, name), attrs(f"section_{name}"))
                for name in ("x", "beam", "draught", "area", "bilge_radius")}
        data["section_form"] = ("station", np.asarray(self.form or [""] * len(self.x)), attrs("section_form"))
        return xr.Dataset(data, coords={"station": np.arange(len(self.x))})


# ---------------------------------------------------------------------------------- section forms
def lewis_coefficients(beam, draught, sigma):
    """Lewis coefficients ``(M, a1, a3)`` of a section of beam ``B`` [m], draught ``T`` [m], area coefficient ``sigma``.

    The contour :func:`lewis_points` has half beam ``M (1 + a1 + a3)``, draught ``M (1 - a1 + a3)`` and area
    (both sides) ``(pi/2) M^2 (1 - a1^2 - 3 a3^2)``. Arrays broadcast; scalars give floats. Where no Lewis
    form has the area coefficient (``sigma`` above about 1.18 for ``H = 1``, beyond any real section) the
    square root of ``9 - 2 c1`` is taken as 0.

    Examples
    --------
    >>> M, a1, a3 = lewis_coefficients(2.0, 1.0, math.pi / 4)  # a half circle of radius 1
    >>> round(M, 12), round(a1, 12), round(a3, 12)
    (1.0, 0.0, 0.0)
    """
    beam, draught, sigma = (np.asarray(v, dtype=float) for v in (beam, draught, sigma))
    H = beam / (2.0 * draught)
    q = (H - 1.0) / (H + 1.0)
    c1 = 3.0 + 4.0 * sigma / math.pi + (1.0 - 4.0 * sigma / math.pi) * q * q
    a3 = (-c1 + 3.0 + np.sqrt(np.maximum(9.0 - 2.0 * c1, 0.0))) / c1
    a1 = (1.0 + a3) * q
    M = 0.5 * beam / (1.0 + a1 + a3)
    if np.ndim(M) == 0:
        return float(M), float(a1), float(a3)
    return M, a1, a3


def lewis_points(M, a1, a3, t):
    """Half-breadth and depth below the waterline ``(y, depth)`` [m] of a Lewis form at mapping angles ``t``
    (0 at the keel, pi/2 at the waterline); arrays broadcast."""
    y = M * ((1 + a1) * np.sin(t) - a3 * np.sin(3 * t))
    depth = M * ((1 - a1) * np.cos(t) + a3 * np.cos(3 * t))
    return y, depth


def lewis_contour(beam, draught, sigma, n=32):
    """Half-section of a Lewis form from the keel (y = 0) to the waterline (y = B/2); depth below waterline.

    ``n + 1`` points evenly spread in the mapping angle.

    Returns
    -------
    (y, depth) : ndarrays of shape (n + 1,)
    """
    M, a1, a3 = lewis_coefficients(beam, draught, sigma)
    return lewis_points(M, a1, a3, np.linspace(0.0, 0.5 * math.pi, n + 1))


def lewis_is_fair(beam, draught, sigma, n=64) -> bool:
    """True when the Lewis form stays inside the box ``B x T`` and its contour does not fold back."""
    y, depth = lewis_contour(beam, draught, sigma, n)
    inside = depth.max() <= draught * (1 + 1e-9) and y.max() <= 0.5 * beam * (1 + 1e-9)
    return bool(inside and np.all(np.diff(y) >= -1e-12 * beam) and np.all(np.diff(depth) <= 1e-12 * draught))


def rounded_contour(beam, draught, radius, n=32):
    """Half-section of a rounded rectangle (flat bottom, vertical side, bilge radius ``r``), keel to waterline.

    ``n + 1`` points spread evenly by arc length over bottom, bilge and side, on the exact curve (the
    strip computations' contour; a mesh takes :func:`rounded_panels`).
    """
    b = 0.5 * beam
    r = min(max(radius, 0.0), b, draught)
    lb, la, ls = b - r, 0.5 * math.pi * r, draught - r
    total = lb + la + ls
    s = np.linspace(0.0, total, n + 1)
    y = np.empty_like(s)
    depth = np.empty_like(s)
    bottom = s <= lb
    arc = (s > lb) & (s < lb + la)
    side = s >= lb + la
    y[bottom], depth[bottom] = s[bottom], draught
    th = (s[arc] - lb) / max(r, 1e-300)
    y[arc] = lb + r * np.sin(th)
    depth[arc] = draught - r + r * np.cos(th)
    y[side], depth[side] = b, draught - r - (s[side] - lb - la)
    return y, depth


def rounded_area(beam, draught, radius):
    """Area of the rounded rectangle [m^2]."""
    return beam * draught - 2.0 * (1.0 - math.pi / 4.0) * radius**2


def radius_for_area(beam, draught, area):
    """Bilge radius that gives a rounded rectangle the area ``A`` [m], NaN when none fits."""
    gap = beam * draught - area
    if gap < 0:
        return math.nan
    r = math.sqrt(gap / (2.0 * (1.0 - math.pi / 4.0)))
    return r if r <= min(0.5 * beam, draught) else math.nan


def _split(lengths, n):
    """Panels for each piece of a contour: one on every piece of positive length, then each further panel to
    the piece whose panels are longest (so the longest panel is as short as it can be); none on a piece of
    zero length."""
    lengths = np.asarray(lengths, float)
    live = lengths > 0.0
    if n < int(live.sum()):
        raise ValueError(f"n={n} panels cannot cover the {int(live.sum())} pieces of the section; give n >= {int(live.sum())}")
    out = live.astype(int)
    for _ in range(n - int(out.sum())):
        out[int(np.argmax(np.where(live, lengths / np.maximum(out, 1), -1.0)))] += 1
    return out


def rounded_panels(beam, draught, radius, n):
    """Half-section of a rounded rectangle as ``n`` panels, keel to waterline, with the area of the exact form.

    The panels are shared between bottom, bilge arc and side (one on each piece of positive length, then
    each further one to the piece whose panels are longest). The bilge's nodes, its two tangent points
    included, lie on a circle of the radius ``rho`` for which the polygon has the area of the rounded
    rectangle of radius ``r``: with ``m`` chords on the arc the polygon cuts ``rho^2 (1 - (m/2) sin(pi/(2m)))``
    from each corner, the exact form ``r^2 (1 - pi/4)``. The bottom stays flat at the draught and the side
    vertical at the half beam, so beam, draught and area are exact at every ``n`` (an inscribed polygon
    resampled evenly along the girth misses the tangent points and cuts the bilge).

    Returns
    -------
    (y, depth) : ndarrays of shape (n + 1,)
        Half-breadth [m] and depth below the waterline [m].

    Examples
    --------
    >>> y, d = rounded_panels(2.0, 1.0, 0.5, 6)
    >>> area = 2.0 * float(np.sum(0.5 * (y[1:] + y[:-1]) * (d[:-1] - d[1:])))
    >>> round(area, 12) == round(rounded_area(2.0, 1.0, 0.5), 12)
    True
    """
    b = 0.5 * beam
    r = min(max(radius, 0.0), b, draught)
    nb, na, ns = _split([b - r, 0.5 * math.pi * r, draught - r], int(n))
    rho = r * math.sqrt((1.0 - math.pi / 4.0) / (1.0 - 0.5 * na * math.sin(0.5 * math.pi / na))) if na else 0.0
    lb = b - rho
    th = np.linspace(0.0, 0.5 * math.pi, na + 1)
    y = np.concatenate([np.linspace(0.0, lb, nb + 1), (lb + rho * np.sin(th))[1:], np.full(ns, b)])
    depth = np.concatenate([np.full(nb + 1, draught), (draught - rho + rho * np.cos(th))[1:],
                            np.linspace(draught - rho, 0.0, ns + 1)[1:]])
    return y, depth


def _half_area(y, depth):
    """Area between a half-section polygon (keel to waterline) and the centre plane [m^2]."""
    return float(np.sum(0.5 * (y[1:] + y[:-1]) * (depth[:-1] - depth[1:])))


def _lewis_panels(beam, draught, sigma, n):
    """``n + 1`` points of a Lewis form, keel to waterline, spread evenly by arc length, with its area.

    The nodes are placed on the curve, then the interior ones are moved out along the curve's normal, each in
    proportion to the chord sags beside it, until the polygon has the form's area (keel and waterline points
    stay, so draught and beam are exact). A form that is not fair (:func:`lewis_is_fair`: it folds back or
    leaves the box ``B x T``) keeps its nodes on the curve.
    """
    M, a1, a3 = lewis_coefficients(beam, draught, sigma)
    t = np.linspace(0.0, 0.5 * math.pi, 64 * n + 1)
    yf, df = lewis_points(M, a1, a3, t)
    s = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(yf), np.diff(df)))])
    y, depth = lewis_points(M, a1, a3, np.interp(np.linspace(0.0, s[-1], n + 1), s, t))
    target = 0.5 * sigma * beam * draught  # half the area of the station
    if n < 2 or not lewis_is_fair(beam, draught, sigma):
        return y, depth
    # outward normal of the contour at the interior nodes (the curve runs from the keel up to the waterline)
    ty, td = y[2:] - y[:-2], depth[2:] - depth[:-2]
    norm = np.hypot(ty, td)
    ny, nd = -td / norm, ty / norm
    chord = np.hypot(np.diff(y), np.diff(depth))
    weight = chord[:-1] ** 2 + chord[1:] ** 2  # the sags grow with the chords' squares
    inner = (slice(1, -1),)
    free = np.ones(n - 1, dtype=bool)  # nodes not yet held at the keel's depth or the half beam
    for _ in range(8):
        deficit = target - _half_area(y, depth)
        gain = 0.5 * float(np.sum((weight * (chord[:-1] + chord[1:]))[free]))
        if gain <= 0.0 or abs(deficit) <= 1e-13 * target:
            break
        step = np.where(free, deficit / gain * weight, 0.0)
        y[inner] += step * ny
        depth[inner] += step * nd
        free &= (y[inner] < 0.5 * beam) & (depth[inner] < draught)
        np.clip(y, 0.0, 0.5 * beam, out=y)
        np.clip(depth, 0.0, draught, out=depth)
    return y, depth


def _keeps_area(beam, draught, area, radius) -> bool:
    """True when a round bilge of ``radius`` fits the section and the rounded rectangle has its area."""
    fits = math.isfinite(radius) and 0.0 <= radius <= min(draught, 0.5 * beam)
    sigma = area / (beam * draught)
    return fits and abs(2 * radius ** 2 * (1 - math.pi / 4) - beam * draught * (1 - sigma)) <= 1e-6 * beam * draught


def section_contour(beam, draught, area, radius=math.nan, *, form="auto", n=32, resample=True):
    """Half-section contour and the form used: ``(y, depth, form, radius)``, keel (y = 0) to waterline.

    Parameters
    ----------
    beam, draught, area : float
        Waterline beam [m], draught [m] and submerged area (both sides) [m^2] of the station.
    radius : float
        Bilge radius [m]; NaN where unknown.
    form : {"auto", "exact", "lewis", "rounded"}
        ``"auto"`` (lofting): the rounded rectangle where a bilge radius that fits is given; else the
        Lewis form if it is fair; else the rounded rectangle. The rounded rectangle always takes the radius
        that keeps the area (:func:`radius_for_area`; the table's own where the table is consistent), so
        every lofted station has its area.
        ``"exact"`` (Ikeda's strip computations): the rounded rectangle only where the radius fits and
        gives exactly the area, else the Lewis form, fair or not. ``"lewis"``, ``"rounded"``: that form.
    n : int
        Panels on the half-section (``n + 1`` points).
    resample : bool
        True (a mesh): the rounded rectangle as :func:`rounded_panels` (nodes at the bilge arc's tangent
        points), the Lewis form evenly by arc length, every point on the exact curve. False (Ikeda's strip
        computations): the rounded rectangle evenly by arc length, the Lewis form evenly in its mapping angle.

    Examples
    --------
    >>> y, d, used, r = section_contour(2.0, 1.0, math.pi / 2, n=4)  # a half circle
    >>> used, round(float(y[-1]), 12), round(float(d[0]), 12)
    ('lewis', 1.0, 1.0)
    """
    if form not in ("auto", "exact", "lewis", "rounded"):
        raise ValueError(f"form={form!r} is not known; use 'auto', 'exact', 'lewis' or 'rounded'")
    sigma = area / (beam * draught)
    fits = math.isfinite(radius) and 0 <= radius <= min(0.5 * beam, draught)

    def rounded(r):
        y, d = rounded_panels(beam, draught, r, n) if resample else rounded_contour(beam, draught, r, n)
        return y, d, "rounded", r

    def lewis():
        y, d = _lewis_panels(beam, draught, sigma, n) if resample else lewis_contour(beam, draught, sigma, n)
        return y, d, "lewis", math.nan

    if form == "exact":
        return rounded(radius) if _keeps_area(beam, draught, area, radius) else lewis()
    if form == "rounded" or (form == "auto" and fits):
        r = radius_for_area(beam, draught, area)  # the area rules; a given radius only chooses the form
        if math.isfinite(r):
            return rounded(r)
        if form == "rounded":
            raise ValueError(
                f"no rounded rectangle of beam {beam:g} m and draught {draught:g} m has the area {area:g} m^2; "
                "use form='lewis' for this station"
            )
        return lewis()
    if form == "auto" and not lewis_is_fair(beam, draught, sigma):
        r = radius_for_area(beam, draught, area)
        if math.isfinite(r):
            return rounded(r)
    return lewis()


def both_sides(y, depth):
    """A half-section (keel to waterline) as the whole section ``(y, z)`` [m], ``z`` up from the waterline,
    from the waterline at ``y = -B/2`` over the keel to the waterline at ``y = B/2`` (``2 n + 1`` points)."""
    return np.concatenate([-y[::-1], y[1:]]), -np.concatenate([depth[::-1], depth[1:]])


# ---------------------------------------------------------------------------------- tables
_ALIASES = {
    "x": ("x",),
    "beam": ("beam", "b", "bwl"),
    "draught": ("draught", "draft", "t"),
    "area": ("area", "a"),
    "area_coefficient": ("area_coefficient", "sigma", "cm"),
    "bilge_radius": ("bilge_radius", "r_bilge"),
}


def _columns(table):
    """The columns of a CSV path, Dataset, DataFrame, dict or object with the fields as attributes, and a
    name of the source for messages."""
    if isinstance(table, (str, Path)):
        path = Path(table)
        if not path.is_file():
            raise FileNotFoundError(f"no section table {path}; give a CSV with columns x, beam, draught, area")
        text = path.read_text()
        head = text.splitlines()[0] if text else ""
        sep = ";" if head.count(";") > head.count(",") else ","
        names = [h.strip() for h in head.split(sep)]
        rows = np.genfromtxt(path, delimiter=sep, skip_header=1, dtype=float, ndmin=2)
        return {n: rows[:, i] for i, n in enumerate(names)}, str(path)
    if hasattr(table, "data_vars"):
        cols = {k: np.asarray(v) for k, v in table.data_vars.items()}
        cols.update({k: np.asarray(v) for k, v in table.coords.items()})
    elif hasattr(table, "columns"):
        cols = {c: np.asarray(table[c]) for c in table.columns}
    elif isinstance(table, dict):
        cols = {k: np.asarray(v) for k, v in table.items()}
    elif all(hasattr(table, name) for name in ("x", "beam", "draught")):
        cols = {k: np.asarray(getattr(table, k)) for k in FIELDS + ("area_coefficient", "length")
                if getattr(table, k, None) is not None}
    else:
        raise TypeError(f"cannot read stations from a {type(table).__name__}; pass a CSV path, a dict or a DataFrame")
    return cols, "section table"


def read_table(table, *, within_box=True) -> dict:
    """Station columns from a CSV path (``,`` or ``;``), a dict of arrays, a DataFrame, a Dataset or an
    object with the fields as attributes, sorted by ``x``.

    Two layouts are understood, names case-insensitive:

    * the package's own: ``x``; ``beam``/``b``; ``draught``/``draft``/``t``; ``area``/``a`` or
      ``area_coefficient``/``sigma``/``cm``; optionally ``bilge_radius``/``r_bilge`` [m] and ``length``
      (Lpp [m], the first value used);
    * the KVLCC2 table (``no;area;x;t;b;r_b``) published by Alexandersson et al.: ``t`` is the draught, ``b``
      the beam and ``r_b`` counts the missing area of one bilge only, so the bilge radius is ``r_b / sqrt(2)``.
      Its values are used only where a round bilge fits (``r <= min(d, B/2)``); elsewhere NaN.

    Parameters
    ----------
    table : str, Path, dict, DataFrame, Dataset or object
    within_box : bool
        Reject a station whose area exceeds beam x draught (a lofted section must fit its box; Ikeda's
        formulas take such a section, a bulb, as a rectangle).

    Returns
    -------
    dict
        ``x``, ``beam``, ``draught``, ``area``, ``bilge_radius`` arrays, and ``length`` (a float) where given.

    Examples
    --------
    >>> st = read_table({"x": [0, 10], "beam": [4, 4], "draught": [2, 2], "area_coefficient": [0.9, 0.9]})
    >>> st["area"].tolist(), bool(np.isnan(st["bilge_radius"]).all())
    ([7.2, 7.2], True)
    """
    cols, source = _columns(table)
    lower = {k.lower(): v for k, v in cols.items()}
    length = None
    if "length" in lower:
        lv = np.asarray(lower.pop("length"), dtype=float).ravel()
        if np.isfinite(lv).any():
            length = float(lv[np.isfinite(lv)][0])
    lower = {k: np.asarray(v, float) for k, v in lower.items()}
    out = {}
    for key, names in _ALIASES.items():
        for n in names:
            if n in lower:
                out[key] = lower[n]
                break
    missing = [k for k in ("x", "beam", "draught") if k not in out]
    if missing or ("area" not in out and "area_coefficient" not in out):
        need = missing + ([] if ("area" in out or "area_coefficient" in out) else ["area (or area_coefficient)"])
        raise ValueError(f"{source}: the table has no column for {', '.join(need)}; columns found: {', '.join(cols)}")
    if "area" not in out:
        out["area"] = out["area_coefficient"] * out["beam"] * out["draught"]
    out.pop("area_coefficient", None)
    if "bilge_radius" not in out and "r_b" in lower:
        r = lower["r_b"] / math.sqrt(2.0)
        out["bilge_radius"] = np.where(r <= np.minimum(out["draught"], out["beam"] / 2.0), r, np.nan)
    out.setdefault("bilge_radius", np.full(out["x"].shape, np.nan))
    order = np.argsort(out["x"])
    out = {k: v[order] for k, v in out.items()}
    for k in ("beam", "draught", "area"):
        bad = ~(out[k] > 0)
        if bad.any():
            i = int(np.flatnonzero(bad)[0])
            raise ValueError(f"{source}: {k} must be positive at every station, got {out[k][i]:g} at x = {out['x'][i]:g} m")
    sigma = out["area"] / (out["beam"] * out["draught"])
    if within_box and np.any(sigma > 1.0 + 1e-9):
        i = int(np.argmax(sigma))
        raise ValueError(
            f"{source}: the section at x = {out['x'][i]:g} m has area {out['area'][i]:g} m^2, more than beam x draught "
            f"({out['beam'][i] * out['draught'][i]:g} m^2); check the units of area, beam and draught"
        )
    if np.any(np.diff(out["x"]) <= 0):
        raise ValueError(f"{source}: two stations share the same x; give each station once")
    if length is not None:
        out["length"] = length
    return out


def read_sections(table, *, lpp=None, length=None) -> Sections:
    """Read a section table (see :func:`read_table` for the layouts) as :class:`Sections`.

    Parameters
    ----------
    table : str or Path (a CSV), dict, DataFrame, Dataset or object with the fields
    lpp : float, optional
        Length between perpendiculars [m] (the name :meth:`~shiproll.hull.Hull.from_sections` and ``--lpp``
        use); default the ``length`` column, else the span of the stations.
    length : float, optional
        The old name of ``lpp``, deprecated (it warns).

    Examples
    --------
    >>> s = read_sections({"x": [0, 10], "beam": [4, 4], "draught": [2, 2], "area": [7.2, 7.2]})
    >>> s.length, round(s.volume, 6)
    (10.0, 72.0)
    """
    if length is not None:
        import warnings

        if lpp is not None:
            raise TypeError("give lpp= only (length= is its old name)")
        warnings.warn("read_sections(length=) is now read_sections(lpp=), the name Hull.from_sections and --lpp use",
                      DeprecationWarning, stacklevel=2)
        lpp = length
    st = read_table(table, within_box=False)
    return Sections(x=st["x"], beam=st["beam"], draught=st["draught"], area=st["area"],
                    bilge_radius=st["bilge_radius"], length=st.get("length") if lpp is None else lpp)


# ---------------------------------------------------------------------------------- lofting
def stations_between(stations: dict, n_length=None) -> dict:
    """The table's stations and, between them, stations whose beam, draught and area vary linearly in x.

    ``n_length`` stations in all (default: the table's), the table's own among them; the extra ones are
    shared between the intervals in proportion to their lengths. An interpolated station has a bilge radius
    (interpolated too) only between two stations that have one, so the form stays a rounded rectangle there;
    elsewhere it takes the form its own area calls for. The sectional area curve is thus piecewise linear
    between the table's stations - the curve whose integral is the trapezoidal volume of the table.

    Examples
    --------
    >>> st = {"x": np.array([0.0, 10.0]), "beam": np.array([2.0, 4.0]), "draught": np.array([1.0, 1.0]),
    ...       "area": np.array([1.5, 3.5]), "bilge_radius": np.array([np.nan, np.nan])}
    >>> stations_between(st, 3)["area"].tolist()
    [1.5, 2.5, 3.5]
    """
    xs = np.asarray(stations["x"], float)
    if n_length is None or int(n_length) <= xs.size:
        return {k: np.asarray(stations[k], float) for k in ("x", "beam", "draught", "area", "bilge_radius")}
    per = _split(np.diff(xs), int(n_length) - 1)
    x = np.concatenate([np.linspace(xs[i], xs[i + 1], per[i] + 1)[:-1] for i in range(xs.size - 1)] + [xs[-1:]])
    out = {k: np.interp(x, xs, np.asarray(stations[k], float)) for k in ("beam", "draught", "area")}
    radius = np.interp(x, xs, np.asarray(stations["bilge_radius"], float))  # NaN next to a station without one
    return dict(out, x=x, bilge_radius=radius)


def loft(stations: dict, *, draught, depth, n_girth=24, n_freeboard=4, form="auto", n_length=None):
    """A closed, outward-oriented triangle mesh through section contours, flat end caps, wall-sided above water.

    Every station of the mesh has the area, beam and draught it is given (:func:`rounded_panels`, and Lewis
    forms corrected to their area), so the mesh's volume converges to the trapezoidal volume of the table as
    stations are added (``n_length``) and does not depend on ``n_girth`` beyond the sags of Lewis forms.

    Parameters
    ----------
    stations : dict of arrays
        ``x``, ``beam``, ``draught``, ``area``, ``bilge_radius`` (from :func:`read_table`).
    draught : float
        Design draught [m]: the waterline is at ``z = draught``, the keel of the deepest station at 0.
    depth : float
        Height of the deck above the keel [m].
    n_girth : int
        Panels along each half-section below the waterline.
    n_freeboard : int
        Panels on each side between the waterline and the deck.
    n_length : int, optional
        Stations of the mesh (:func:`stations_between`; default: the table's).

    Returns
    -------
    (vertices, panels (quads, triangles repeating their last vertex), Sections)
        The sections are the table's own stations, not the mesh's.
    """
    table = stations
    stations = stations_between(table, n_length)
    xs_mesh = stations["x"]
    ys, zs, forms = [], [], []
    for i in range(xs_mesh.size):
        y, d, f, _ = section_contour(stations["beam"][i], stations["draught"][i], stations["area"][i],
                                     stations["bilge_radius"][i], form=form, n=n_girth)
        ys.append(y)
        zs.append(draught - d)
        forms.append(f)
    ys, zs = np.array(ys), np.array(zs)  # (n_st, n_girth + 1): keel centre to waterline
    # a full ring per station: keel centre -> port (y > 0) up to the deck -> deck centre -> starboard -> back
    fb = np.linspace(draught, depth, n_freeboard + 1)[1:]
    port_y = np.concatenate([ys, np.repeat(ys[:, -1:], n_freeboard, axis=1), np.zeros((len(xs_mesh), 1))], axis=1)
    port_z = np.concatenate([zs, np.broadcast_to(fb, (len(xs_mesh), n_freeboard)), np.full((len(xs_mesh), 1), depth)], axis=1)
    # ring: [keel, port..., deck centre, starboard (reversed, without keel and deck centre)]
    ring_y = np.concatenate([port_y, -port_y[:, -2:0:-1]], axis=1)
    ring_z = np.concatenate([port_z, port_z[:, -2:0:-1]], axis=1)
    n_st, p = ring_y.shape
    verts = np.stack([np.repeat(xs_mesh[:, None], p, axis=1), ring_y, ring_z], axis=-1).reshape(-1, 3)
    tris = []
    idx = np.arange(n_st * p).reshape(n_st, p)
    for i in range(n_st - 1):
        a, b = idx[i], idx[i + 1]
        a1, b1 = np.roll(a, -1), np.roll(b, -1)
        # consistent orientation; the whole mesh is flipped below if its volume comes out negative
        tris.append(np.stack([a, b, b1, a1], axis=1))
    tris = np.concatenate(tris)
    # end caps: fan around a centre vertex on the centre plane
    caps = []
    for end, sign in ((0, -1), (n_st - 1, +1)):
        c = len(verts)
        zc = 0.5 * (ring_z[end].min() + depth)
        verts = np.vstack([verts, [xs_mesh[end], 0.0, zc]])
        r = idx[end]
        r1 = np.roll(r, -1)
        fan = np.stack([np.full(p, c), r1, r, r], axis=1) if sign > 0 else np.stack([np.full(p, c), r, r1, r1], axis=1)
        caps.append(fan)
    tris = np.concatenate([tris] + caps)
    from .clipping import closed_volume
    from .mesh import triangulate

    if closed_volume(verts[triangulate(tris)]) < 0:
        tris = tris[:, ::-1]
    # the stations are the table's own (area, bilge radius, draught as given), whatever the mesh's polygons
    keep = np.searchsorted(xs_mesh, table["x"])
    sec = Sections(x=np.array(table["x"], float), beam=np.array(table["beam"], float),
                   draught=np.array(table["draught"], float), area=np.array(table["area"], float),
                   bilge_radius=np.array(table["bilge_radius"], float), form=tuple(forms[i] for i in keep))
    return verts, tris, sec
