"""A coupled model in one NetCDF file: the matrices, the memory's poles and residues, the GZ curve, the excitation.

Written by :meth:`shiproll.coupled.CoupledModel.to_netcdf` (``shiproll hull --coupled``) and read back by
:meth:`~shiproll.coupled.CoupledModel.from_netcdf` (a ``[coupled]`` scenario), so that a hull's BEM and memory fit
are made once and the model travels as a file. Complex numbers are stored as real and imaginary parts.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .._metadata import attrs
from ..model import GZCurve
from .memory import KernelFit, _realisation

#: the file format's version (an attribute of the file)
FORMAT = 1


def to_dataset(model):
    """The :class:`~shiproll.coupled.CoupledModel` as an ``xarray.Dataset`` (see the module)."""
    import xarray as xr

    dofs = list(model.dofs)
    two = ("influenced_dof", "radiating_dof")
    data = {
        "mass_matrix": (two, model.mass, attrs("mass_matrix")),
        "added_mass_inf": (two, model.added_mass, attrs("added_mass_inf")),
        "stiffness_matrix": (two, model.stiffness, attrs("stiffness_matrix")),
        "damping_matrix": (two, model.damping, attrs("damping_matrix")),
    }
    coords = {"influenced_dof": ("influenced_dof", dofs, attrs("influenced_dof")),
              "radiating_dof": ("radiating_dof", dofs, attrs("radiating_dof"))}
    if model.gz is not None:
        coords["heel_angle"] = ("heel_angle", np.asarray(model.gz.angle, float), attrs("heel_angle"))
        data["gz"] = ("heel_angle", np.asarray(model.gz.gz, float), attrs("gz"))
    if model.memory is not None:
        fits = model.memory.fits
        names = [f"{i}-{j}" for i, j in fits]
        poles = np.concatenate([f.poles for f in fits.values()]) if fits else np.zeros(0, complex)
        res = np.concatenate([f.residues for f in fits.values()]) if fits else np.zeros(0, complex)
        coords["pair"] = ("pair", names, attrs("dof_pair"))
        data.update({
            "memory_order": ("pair", [f.order for f in fits.values()], attrs("memory_order")),
            "memory_fit_error": ("pair", [f.error for f in fits.values()], attrs("memory_fit_error")),
            "memory_damping_error": ("pair", [f.error_damping for f in fits.values()], attrs("memory_damping_error")),
            "memory_added_mass_error": ("pair", [f.error_added_mass for f in fits.values()],
                                        attrs("memory_added_mass_error")),
            "added_mass_inf_correction": ("pair", [f.correction for f in fits.values()],
                                          attrs("added_mass_inf_correction")),
            "memory_pole_real": ("memory_pole", poles.real, attrs("memory_pole_real")),
            "memory_pole_imag": ("memory_pole", poles.imag, attrs("memory_pole_imag")),
            "memory_residue_real": ("memory_pole", res.real, attrs("memory_residue_real")),
            "memory_residue_imag": ("memory_pole", res.imag, attrs("memory_residue_imag")),
        })
    if model.excitation is not None:
        exc = model.excitation.transpose("omega", "wave_heading", "influenced_dof").sel(influenced_dof=dofs)
        coords["omega"] = ("omega", exc.omega.values, attrs("omega"))
        coords["wave_heading"] = ("wave_heading", exc.wave_heading.values, attrs("wave_heading"))
        three = ("omega", "wave_heading", "influenced_dof")
        data["excitation_force_real"] = (three, exc.values.real, attrs("excitation_force_real"))
        data["excitation_force_imag"] = (three, exc.values.imag, attrs("excitation_force_imag"))
    ds = xr.Dataset(data, coords=coords)
    ds.attrs.update(title="shiproll coupled model (Cummins' equations with nonlinear roll)", format=FORMAT,
                    name=model.name, displacement=model.displacement, g=model.g,
                    roll_quadratic_damping=model.roll_quadratic_damping, roll_cubic_damping=model.roll_cubic_damping,
                    friction_moment=model.friction_moment, dofs=" ".join(dofs),
                    units_note="displacement kg, g m/s^2, roll_quadratic_damping N m s^2, roll_cubic_damping "
                               "N m s^3, friction_moment N m")
    return ds


def from_dataset(ds) -> dict:
    """The keyword arguments of :class:`~shiproll.coupled.CoupledModel` that :func:`to_dataset` wrote, with the
    memory as ``memory_fits`` (``{(dof_i, dof_j): KernelFit}`` or None)."""
    import xarray as xr

    if int(ds.attrs.get("format", -1)) != FORMAT:
        raise ValueError(f"not a shiproll coupled model file of format {FORMAT} (format {ds.attrs.get('format')!r}); "
                         "write it again with this version (shiproll hull --coupled)")
    dofs = tuple(str(d) for d in ds.influenced_dof.values)
    memory = None
    if "pair" in ds.coords:
        fits, o = {}, 0
        poles = ds.memory_pole_real.values + 1j * ds.memory_pole_imag.values
        res = ds.memory_residue_real.values + 1j * ds.memory_residue_imag.values
        for k, name in enumerate(ds.pair.values):
            i, j = str(name).split("-")
            n = int(ds.memory_order.values[k])
            p, r = poles[o:o + n], res[o:o + n]
            a, b, c = _realisation(p, r)
            fits[(i, j)] = KernelFit(p, r, a, b, c, float(ds.memory_fit_error.values[k]),
                                     float(ds.memory_damping_error.values[k]),
                                     float(ds.memory_added_mass_error.values[k]),
                                     float(ds.added_mass_inf_correction.values[k]))
            o += n
        memory = fits
    gz = GZCurve(ds.heel_angle.values, ds.gz.values) if "gz" in ds else None
    excitation = None
    if "excitation_force_real" in ds:
        excitation = xr.DataArray(ds.excitation_force_real.values + 1j * ds.excitation_force_imag.values,
                                  dims=("omega", "wave_heading", "influenced_dof"),
                                  coords={"omega": ds.omega.values, "wave_heading": ds.wave_heading.values,
                                          "influenced_dof": list(dofs)}, attrs=attrs("excitation_force"))
    a = ds.attrs
    return dict(dofs=dofs, mass=ds.mass_matrix.values, added_mass=ds.added_mass_inf.values,
                stiffness=ds.stiffness_matrix.values, damping=ds.damping_matrix.values,
                displacement=float(a["displacement"]), memory_fits=memory, gz=gz,
                roll_quadratic_damping=float(a["roll_quadratic_damping"]),
                roll_cubic_damping=float(a["roll_cubic_damping"]), friction_moment=float(a["friction_moment"]),
                excitation=excitation, g=float(a["g"]), name=str(a.get("name", "body")))


def write(model, path) -> Path:
    """Write the model to ``path`` (NetCDF-4, h5netcdf); returns the path."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    to_dataset(model).to_netcdf(path, engine="h5netcdf")
    return path


def read(path) -> dict:
    """The keyword arguments (:func:`from_dataset`) of a model written by :func:`write`."""
    import xarray as xr

    path = Path(path)
    if not path.is_file():
        raise ValueError(f"{path}: no such coupled model file; write one with shiproll hull --coupled")
    with xr.open_dataset(path, engine="h5netcdf") as ds:
        return from_dataset(ds.load())
