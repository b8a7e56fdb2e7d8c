"""The :class:`Hull`: a closed surface in ship axes, with its stations, hydrostatics and GZ curve."""

from __future__ import annotations

import hashlib
from dataclasses import dataclass, field, replace

import numpy as np

from .._validation import heel_angles, positive_float, ShiprollWarning
from . import hydrostatics as hs
from .mesh import checked_surface, read
from .sections import Sections, loft, read_table
from ..constants import G

def _warn_radii(st, name):
    """Warn where a table's bilge radius does not give its station's area (the loft keeps the area)."""
    from .sections import radius_for_area

    given = np.asarray(st["bilge_radius"], float)
    implied = np.array([radius_for_area(b, d, a) for b, d, a in zip(st["beam"], st["draught"], st["area"])])
    off = np.isfinite(given) & (np.abs(implied - given) > 0.01 * given)
    if off.any():
        import warnings

        rows = ", ".join(f"x = {x:g} m: {g:.4g} m given, {r:.4g} m from the area"
                         for x, g, r in zip(st["x"][off], given[off], implied[off]))
        warnings.warn(f"{name}: the bilge radii of {int(off.sum())} stations do not give their areas ({rows}); the "
                      "loft keeps the areas, Ikeda's damping uses the radii given", ShiprollWarning, stacklevel=3)


# the hydrostatic surface of a hull from sections: stations every quarter of the table's spacing (beam,
# draught and area linear in between, as the trapezoidal volume of the table has them), at least this girth
HYDROSTATIC_SUBDIVISION = 4
HYDROSTATIC_GIRTH = 24


@dataclass(frozen=True)
class Hull:
    """A closed hull surface in ship axes (x forward, y to port, z up, keel at z = 0) [m].

    Build one with :meth:`from_mesh`, :meth:`from_sections`, :meth:`box` or :meth:`cylinder`.

    Attributes
    ----------
    vertices : ndarray, shape (n, 3)
        Vertex coordinates [m].
    triangles : ndarray of int, shape (m, 3)
        Faces, counter-clockwise seen from outside (outward normals).
    draught : float or None
        Design draught [m] (the waterline ``z = draught``) where known.
    name : str
    panels : ndarray of int, shape (p, 4)
        The faces as read or generated (quads, triangles repeating their last vertex), for the BEM; they index
        ``bem_vertices`` where that is given, else ``vertices``.
    bem_vertices : ndarray, shape (q, 3), optional
        A hull from a section table keeps two surfaces: the panels the BEM solves on (``n_girth``, ``n_length``)
        and a finer loft of the same stations for hydrostatics and GZ (``vertices``, ``triangles``), so that
        only BEM results depend on the panel count.
    lpp : float or None
        Length between perpendiculars [m] where given; :attr:`length` falls back on the waterline length.
    cad_panels : bool
        The panels are a file's (:meth:`from_mesh`), not generated for the BEM: the BEM refines those that are
        coarser than it needs (:mod:`shiproll.hull.refine`) unless told not to.

    Examples
    --------
    >>> from shiproll.hull import Hull
    >>> h = Hull.box(length=10.0, beam=4.0, depth=3.0, draught=1.0)
    >>> round(float(h.hydrostatics(kg=1.0)["gm"]), 4)  # KB + BM - KG = 0.5 + 16/12 - 1
    0.8333
    """

    vertices: np.ndarray
    triangles: np.ndarray
    draught: float | None = None
    name: str = "hull"
    panels: np.ndarray | None = field(default=None, repr=False, compare=False)
    lpp: float | None = None
    _sections: Sections | None = field(default=None, repr=False, compare=False)
    bem_vertices: np.ndarray | None = field(default=None, repr=False, compare=False)
    cad_panels: bool = field(default=False, repr=False, compare=False)
    _cache: dict = field(default_factory=dict, repr=False, compare=False)

    # ------------------------------------------------------------------ constructors
    @classmethod
    def from_mesh(cls, path_or_mesh, *, draught=None, units="m", flip_normals=False, mirror=False, lpp=None,
                  name=None) -> "Hull":
        """Read a closed hull surface (STL, OBJ, GDF, ... or a Capytaine / meshio / trimesh mesh).

        Parameters
        ----------
        path_or_mesh : str, Path, mesh object or (vertices, faces)
        draught : float, optional
            Design draught [m], used for :attr:`sections` and as the default of the other methods.
        units : {"m", "cm", "mm", "ft", "in"}
            Length unit of the file; coordinates are converted to metres.
        flip_normals : bool
            Reverse every face (for a file whose normals point into the hull).
        mirror : bool
            The file holds one side (y >= 0 or y <= 0), open along the centre plane: add its mirror image.
        lpp : float, optional
            Length between perpendiculars [m] (default: the length of the design waterline).

        The mesh is translated so that its lowest point (the keel) is at z = 0. It must be closed
        (every edge shared by two faces) with outward normals; otherwise a ``ValueError`` says what to fix.
        """
        v, f = read(path_or_mesh)
        if flip_normals:
            f = f[:, ::-1]
        if mirror:
            v = np.asarray(v, float)
            f = np.concatenate([f, f[:, ::-1] + len(v)])
            v = np.concatenate([v, v * np.array([1.0, -1.0, 1.0])])
        src = str(path_or_mesh) if isinstance(path_or_mesh, (str,)) or hasattr(path_or_mesh, "suffix") else "mesh"
        v, tri, pan = checked_surface(v, f, units=units, source=src)
        hull = cls(v, tri, None, name or (getattr(path_or_mesh, "stem", None) or "hull"), pan,
                   None if lpp is None else positive_float("lpp", lpp), cad_panels=True)
        return hull.at_draught(draught) if draught is not None else hull

    @classmethod
    def from_sections(cls, table, *, depth=None, lpp=None, n_girth=24, n_freeboard=4, n_length=None, form="auto",
                      name="hull from sections") -> "Hull":
        """Loft a closed hull through a table of stations.

        Parameters
        ----------
        table : CSV path, dict of arrays, DataFrame or Dataset
            Columns ``x`` [m], ``beam`` [m] (waterline), ``draught`` [m] (waterline to the section's keel),
            ``area`` [m^2] or ``area_coefficient`` [1], and optionally ``bilge_radius`` [m] (NaN where unknown);
            or the KVLCC2 layout ``no;area;x;t;b;r_b`` (see :func:`~shiproll.hull.sections.read_table`).
        depth : float, optional
            Deck height above the keel [m]; sides are vertical above the waterline. Default 1.5 times the
            draught (give the real depth for large-angle GZ).
        lpp : float, optional
            Length between perpendiculars [m] (default: the table's ``length``, else from the first to the
            last station).
        n_girth, n_freeboard : int
            BEM panels per half-section below and above the waterline.
        n_length : int, optional
            Stations of the BEM mesh, the table's among them, beam, draught and area interpolated linearly
            between them (default: the table's).
        form : {"auto", "lewis", "rounded"}
            Section form (see :mod:`shiproll.hull.sections`): ``"auto"`` uses a rounded rectangle where a bilge
            radius is given, a Lewis form where it is fair, a rounded rectangle keeping the area where not.

        The design draught is the largest station draught; the deepest keel is at z = 0.

        The stations (:attr:`sections`, what Ikeda's damping integrates over) are the table's own. Every
        lofted station keeps its area, beam and draught exactly (:func:`~shiproll.hull.sections.loft`).
        Hydrostatics and GZ are computed on a finer loft of the same stations (every quarter of the table's
        spacing, at least :data:`HYDROSTATIC_GIRTH` panels a half-section), whose volume is within a few
        1e-4 of the table's trapezoidal volume; only the BEM uses the ``n_girth`` x ``n_length`` panels, so
        only BEM results change with them.

        Examples
        --------
        >>> h = Hull.from_sections({"x": [0.0, 10.0], "beam": [4.0, 4.0], "draught": [2.0, 2.0],
        ...                         "area": [7.0, 7.0], "bilge_radius": [1.53, 1.53]}, depth=3.0, n_girth=12)
        >>> round(float(h.hydrostatics()["displacement_volume"]), 9)  # the table's 10 m x 7 m^2, whatever n_girth
        70.0
        """
        st = read_table(table)
        draught = float(st["draught"].max())
        depth = 1.5 * draught if depth is None else positive_float("depth", depth)
        if depth <= draught:
            raise ValueError(f"depth={depth:g} m must be above the draught {draught:g} m; give the deck height above the keel")
        _warn_radii(st, name)
        n_girth = int(n_girth)
        fine_stations = max(HYDROSTATIC_SUBDIVISION * (st["x"].size - 1) + 1, int(n_length or 0))
        surfaces = []
        for girth, stations in ((max(n_girth, HYDROSTATIC_GIRTH), fine_stations), (n_girth, n_length)):
            v, tri, sec = loft(st, draught=draught, depth=depth, n_girth=girth, n_freeboard=int(n_freeboard),
                               form=form, n_length=stations)
            surfaces.append((v, tri))
        (vh, th), (vb, tb) = surfaces
        zh, zb = float(vh[:, 2].min()), float(vb[:, 2].min())
        if min(zh, zb) < -1e-9 * draught:
            import warnings

            warnings.warn(
                f"the section forms dip {-min(zh, zb):.4g} m below the keel (Lewis forms with an area coefficient "
                "near 1); the keel is moved to the lowest point and the waterline kept where the table has it; "
                "use form='auto' or give bilge radii",
                ShiprollWarning, stacklevel=2)
        draught -= min(zh, 0.0)
        v, tri, _ = checked_surface(vh, th, source=name)  # keel at z = 0: the hydrostatic surface's lowest point
        vb, _, pan = checked_surface(vb, tb, source=name)
        vb = vb + [0.0, 0.0, zb - zh]  # the BEM panels in the same axes
        lpp = st.get("length") if lpp is None else lpp  # the table's own Lpp where it has one
        if lpp is not None:
            sec = replace(sec, length=positive_float("lpp", lpp))
        return cls(v, tri, draught, name, pan, None if lpp is None else positive_float("lpp", lpp), sec,
                   bem_vertices=vb)

    @classmethod
    def box(cls, length, beam, depth, *, draught=None, n=(10, 8, 6), name="box barge") -> "Hull":
        """A box barge, ``n = (nx, ny, nz)`` panels along length, beam and depth, keel at z = 0, centred at x = 0."""
        from .generators import box_mesh

        v, f = box_mesh(positive_float("length", length), positive_float("beam", beam), positive_float("depth", depth), n)
        v, tri, pan = checked_surface(v, f, source=name)
        hull = cls(v, tri, None, name, pan)
        return hull.at_draught(draught) if draught is not None else hull

    @classmethod
    def cylinder(cls, length, radius, *, draught=None, n_theta=64, n_length=10, name="circular cylinder") -> "Hull":
        """A horizontal circular cylinder along x (flat ends), axis at z = radius, centred at x = 0."""
        from .generators import cylinder_mesh

        v, f = cylinder_mesh(positive_float("length", length), positive_float("radius", radius), int(n_theta), int(n_length))
        v, tri, pan = checked_surface(v, f, source=name)
        hull = cls(v, tri, None, name, pan)
        return hull.at_draught(draught) if draught is not None else hull

    def at_draught(self, draught) -> "Hull":
        """A copy with the design draught set [m] (sections are cut again for a mesh hull)."""
        draught = self._check_draught(draught)
        keep = self._sections if (self._sections is not None and self.draught == draught) else None
        return replace(self, draught=draught, _sections=keep, _cache={})

    # ------------------------------------------------------------------ geometry
    @property
    def triangle_vertices(self) -> np.ndarray:
        """``(m, 3, 3)`` coordinates of each triangle [m]."""
        if "tri" not in self._cache:
            self._cache["tri"] = np.ascontiguousarray(self.vertices[self.triangles])
        return self._cache["tri"]

    @property
    def n_panels(self) -> int:
        """Number of triangles of the surface that hydrostatics and GZ integrate over."""
        return int(len(self.triangles))

    @property
    def n_bem_panels(self) -> int:
        """Number of panels the BEM is given (before it keeps the wetted ones)."""
        return int(len(self.panels)) if self.panels is not None else self.n_panels

    @property
    def depth(self) -> float:
        """Height of the highest point above the keel [m]."""
        return float(self.vertices[:, 2].max())

    @property
    def volume(self) -> float:
        """Volume enclosed by the whole hull [m^3]."""
        from .clipping import closed_volume

        return closed_volume(self.triangle_vertices)

    @property
    def length(self) -> float:
        """Length between perpendiculars [m]: ``lpp`` where given, else the length of the design waterline
        (the stations' span for a hull from sections, the mesh length if there is no draught)."""
        if self.lpp is not None:
            return self.lpp
        if self.draught is None:
            return float(np.ptp(self.vertices[:, 0]))
        s = self.sections
        if s.form and s.form[0] != "mesh":
            return float(s.x[-1] - s.x[0])
        wet = self.vertices[self.vertices[:, 2] <= self.draught + 1e-9 * self.depth]
        return float(np.ptp(wet[:, 0]))

    @property
    def beam(self) -> float:
        """Largest waterline beam of the stations [m]."""
        return float(np.nanmax(self.sections.beam))

    @property
    def sections(self) -> Sections:
        """Per-station ``x``, ``beam``, ``draught``, ``area``, ``bilge_radius`` at the design draught."""
        if self._sections is not None:
            return self._sections
        if self.draught is None:
            raise ValueError("this hull has no design draught; use hull.at_draught(T) first")
        if "sections" not in self._cache:
            from .cuts import cut_sections

            x0, x1 = self.vertices[:, 0].min(), self.vertices[:, 0].max()
            x = np.linspace(x0, x1, 23)[1:-1]
            self._cache["sections"] = cut_sections(self.triangle_vertices, x, self.draught)
        return self._cache["sections"]

    def digest(self) -> str:
        """A hash of the mesh (for caches)."""
        h = hashlib.sha256()
        h.update(np.round(self.vertices, 9).tobytes())
        h.update(np.ascontiguousarray(self.triangles, dtype=np.int64).tobytes())
        if self.panels is not None:
            h.update(np.ascontiguousarray(self.panels, dtype=np.int64).tobytes())
        if self.bem_vertices is not None:
            h.update(np.round(self.bem_vertices, 9).tobytes())
        return h.hexdigest()

    def to_capytaine(self):
        """The hull surface as a ``capytaine.Mesh`` in hull axes (its quality check is skipped: this hull
        was checked closed and outward on entry; lofted quads are slightly non-planar by construction)."""
        import capytaine as cpt

        faces = self.panels if self.panels is not None else self.triangles[:, [0, 1, 2, 2]]
        verts = self.vertices if self.bem_vertices is None else self.bem_vertices
        return cpt.Mesh(verts, faces, name=self.name, auto_check=False)

    # ------------------------------------------------------------------ hydrostatics
    def _check_draught(self, draught) -> float:
        T = positive_float("draught", draught)
        if T >= self.depth:
            raise ValueError(
                f"draught={T:g} m is at or above the depth of the hull ({self.depth:g} m, its highest point above "
                "the keel); give a smaller draught, or a hull with its deck"
            )
        return T

    def _resolve_draught(self, draught, displacement, rho):
        if draught is not None and displacement is not None:
            raise ValueError(f"give draught or displacement, not both (got draught={draught}, displacement={displacement})")
        if displacement is not None:
            mass = positive_float("displacement", displacement)
            vol = mass / positive_float("rho", rho)
            if vol >= self.volume:
                raise ValueError(
                    f"displacement={mass:g} kg needs {vol:g} m^3, more than the whole hull holds ({self.volume:g} m^3); "
                    "check the units (kg, not tonnes) and rho"
                )
            return hs.draught_for_volume(self.triangle_vertices, vol)
        if draught is None:
            if self.draught is None:
                raise ValueError("give draught=... [m] or displacement=... [kg]; this hull has no design draught")
            return self.draught
        return self._check_draught(draught)

    def hydrostatics(self, *, draught=None, displacement=None, kg=None, rho=1025.0, g=G):
        """Upright hydrostatics at a draught or a displacement.

        Parameters
        ----------
        draught : float, optional
            Draught [m] (keel to waterline); default the design draught.
        displacement : float, optional
            Displacement mass [kg]; the draught is found by root finding. At most one of the two.
        kg : float, optional
            Height of the centre of gravity above the keel [m]; gives GM.
        rho, g : float
            Water density [kg/m^3] and gravity [m/s^2].

        Returns
        -------
        xarray.Dataset
            Scalars with units: ``draught``, ``displacement_volume``, ``displacement``, ``lcb``, ``kb``,
            ``waterplane_area``, ``lcf``, ``bm``, ``bml``, ``km``, ``kg``, ``gm``, ``gml``, ``roll_stiffness``, ...
            A negative GM gives a warning with the angle of loll.
        """
        import xarray as xr

        from .._metadata import attrs

        T = self._resolve_draught(draught, displacement, rho)
        vals = hs.hydrostatics_values(self.triangle_vertices, T, None if kg is None else float(kg), rho, g)
        if kg is not None and vals["gm"] < 0:
            phi = np.radians(np.arange(0.0, 181.0, 2.0))
            gz = hs.gz_values(self.triangle_vertices, phi, vals["displacement_volume"], float(kg))["gz"]
            vals["loll_angle"] = hs.warn_negative_gm(vals["gm"], phi, gz)
        ds = xr.Dataset({k: ((), v, attrs(k)) for k, v in vals.items()})
        ds.attrs.update(hull=self.name, rho=rho, g=g, panels=self.n_panels)
        return ds

    def gz_table(self, phi, *, displacement=None, draught=None, kg, rho=1025.0, free_trim=False, lcg=None):
        """GZ with the re-floated waterplane at each heel angle, as a Dataset over ``heel_angle``.

        Parameters as in :meth:`gz`. Variables: ``gz`` [m], ``sinkage`` (change of the plane offset along
        its normal from the upright draught [m]), ``buoyancy_y``, ``buoyancy_z`` (centre of buoyancy in hull
        axes [m]), ``volume`` [m^3], ``trim`` [rad, bow down; zero unless ``free_trim``].
        """
        import xarray as xr

        from .._metadata import attrs

        phi = heel_angles("heel angles", phi)
        if kg is None:
            raise ValueError("gz needs kg=... [m], the height of G above the keel")
        T = self._resolve_draught(draught, displacement, rho)
        vol = float(hs.upright(self.triangle_vertices, T)["volume"])
        out = hs.gz_values(self.triangle_vertices, phi, vol, float(kg), free_trim=free_trim, xg=lcg)
        ds = xr.Dataset(
            {"gz": ("heel_angle", out["gz"], attrs("gz")),
             "sinkage": ("heel_angle", out["offset"] - T, attrs("sinkage")),
             "buoyancy_y": ("heel_angle", out["centre"][:, 1], attrs("buoyancy_y")),
             "buoyancy_z": ("heel_angle", out["centre"][:, 2], attrs("buoyancy_z")),
             "volume": ("heel_angle", out["volume"], attrs("displacement_volume")),
             "trim": ("heel_angle", out["trim"], attrs("trim"))},
            coords={"heel_angle": ("heel_angle", phi, attrs("heel_angle"))},
        )
        ds.attrs.update(draught=T, kg=float(kg), displacement=rho * vol, rho=rho, hull=self.name,
                        free_trim=int(bool(free_trim)))
        return ds

    def gz(self, phi=None, *, displacement=None, draught=None, kg, rho=1025.0, free_trim=False, lcg=None):
        """Large-angle righting arm at constant displacement, free sinkage, trim held or free.

        Parameters
        ----------
        phi : array_like, optional
            Heel angles [rad] in ``[0, pi]``; default 0 to 180 degrees in steps of 5 (37 angles).
        displacement : float, optional
            Displacement mass [kg]; or ``draught`` [m] of the upright ship (default the design draught).
        kg : float
            Height of G above the keel [m] (G on the centre plane).
        rho : float
            Water density [kg/m^3] (used with ``displacement``).
        free_trim : bool
            Let the hull trim at each heel so that B stays below G longitudinally (G at ``x = lcg`` [m],
            default the upright LCB, i.e. no trim upright); default: the upright trim is held.

        Returns
        -------
        GZCurve
            With ``scale = 1``; :meth:`RollModel.from_physical` or ``from_hull`` set ``Delta g / I``.
            ``curve.vanishing_angle`` is the angle of vanishing stability. GM < 0 warns with the angle of loll.

        Examples
        --------
        >>> import numpy as np
        >>> from shiproll.hull import Hull
        >>> h = Hull.box(length=10.0, beam=4.0, depth=3.0)
        >>> curve = h.gz(np.radians([0, 10, 20]), draught=1.0, kg=1.0)
        >>> round(float(curve.gz[1]), 6)   # wall-sided: sin(phi) (GM + BM tan^2(phi) / 2)
        0.148306
        """
        from ..model import GZCurve

        if phi is None:
            phi = np.radians(np.arange(0.0, 181.0, 5.0))
        ds = self.gz_table(phi, displacement=displacement, draught=draught, kg=kg, rho=rho, free_trim=free_trim, lcg=lcg)
        ang = ds.heel_angle.values
        gz = ds.gz.values
        if ang[0] == 0:
            gz = gz.copy()
            gz[0] = 0.0
        order = np.argsort(ang)
        ang, gz = ang[order], gz[order]
        if gz.size > 1 and ang[0] == 0 and gz[1] < 0:
            gm = hs.hydrostatics_values(self.triangle_vertices, float(ds.attrs["draught"]), float(kg), rho)["gm"]
            if gm < 0:
                hs.warn_negative_gm(gm, ang, gz)
        return GZCurve(ang, gz)
