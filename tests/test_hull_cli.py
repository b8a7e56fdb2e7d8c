"""``shiproll hull``: files written, and a scenario that ``shiproll simulate`` takes as it is."""

import numpy as np
import pytest
from typer.testing import CliRunner

pytest.importorskip("capytaine")
meshio = pytest.importorskip("meshio")

from shiproll.cli import app  # noqa: E402
from shiproll.hull.generators import box_mesh  # noqa: E402
from shiproll.hull.mesh import triangulate  # noqa: E402
from shiproll.scenario import Scenario  # noqa: E402


def test_hull_command_writes_tables_plots_and_a_scenario(tmp_path, monkeypatch):
    monkeypatch.setenv("SHIPROLL_CACHE", str(tmp_path / "cache"))
    v, f = box_mesh(10.0, 4.0, 3.0, (8, 4, 3))
    meshio.write_points_cells(str(tmp_path / "barge.stl"), v, [("triangle", triangulate(f, v))], binary=True)
    out = tmp_path / "out"
    res = CliRunner().invoke(app, ["hull", str(tmp_path / "barge.stl"), "--draught", "1.0", "--kg", "1.4",
                                   "--kxx", "1.6", "--damping", "bem", "--n-omega", "3",
                                   "--wave-amplitude", "0.1", "--no-refine", "-o", str(out)])
    assert res.exit_code == 0, res.output
    for name in ("hydrostatics.csv", "gz.csv", "gz.png", "radiation.nc", "radiation.png", "roll_model.toml"):
        assert (out / name).is_file(), name
    gz = np.loadtxt(out / "gz.csv", delimiter=",", skiprows=1)
    assert gz[0, 0] == 0 and gz[-1, 0] == pytest.approx(180.0)
    sc = Scenario.load(out / "roll_model.toml")
    model, exc, _, _ = sc.build()
    gm = 0.5 + 16 / 12 - 1.4
    assert model.restoring.gm == pytest.approx(gm, rel=1e-3)
    assert exc is not None and exc.harmonics()[0, 1] == pytest.approx(model.omega_n)
    run = CliRunner().invoke(app, ["simulate", str(out / "roll_model.toml"), "-o", str(tmp_path / "sim")])
    assert run.exit_code == 0, run.output
    assert "GM" in (out / "hydrostatics.csv").read_text().upper()


def test_hull_command_refuses_a_mesh_without_draught(tmp_path):
    v, f = box_mesh(10.0, 4.0, 3.0, (2, 2, 2))
    meshio.write_points_cells(str(tmp_path / "b.stl"), v, [("triangle", triangulate(f, v))], binary=True)
    res = CliRunner().invoke(app, ["hull", str(tmp_path / "b.stl"), "--kg", "1.4", "--kxx", "1.6", "--damping", "bem",
                                   "-o", str(tmp_path / "o")])
    assert res.exit_code == 2 and "give --draught" in res.output


def test_hull_command_refuses_an_unknown_eddy_variant(tmp_path):
    v, f = box_mesh(10.0, 4.0, 3.0, (2, 2, 2))
    meshio.write_points_cells(str(tmp_path / "b.stl"), v, [("triangle", triangulate(f, v))], binary=True)
    res = CliRunner().invoke(app, ["hull", str(tmp_path / "b.stl"), "--draught", "1.0", "--kg", "1.4", "--kxx", "1.6",
                                   "--eddy", "f3", "-o", str(tmp_path / "o")])
    assert res.exit_code == 2 and "--eddy 'f3' is not known; use ikeda or cylinder-fit" in res.output
    res = CliRunner().invoke(app, ["hull", str(tmp_path / "b.stl"), "--draught", "1.0", "--kg", "1.4", "--kxx", "1.6",
                                   "--damping", "bem", "--eddy", "cylinder-fit", "-o", str(tmp_path / "o")])
    assert res.exit_code == 2 and "--eddy belongs to Ikeda's method" in " ".join(res.output.split())


def test_hull_command_writes_the_coupled_raos_the_python_call_gives(tmp_path, monkeypatch):
    """--raos: raos.nc over frequency, heading and dof, equal to sr.hull.raos on the same hull and loading."""
    import math

    import xarray as xr

    from shiproll.hull import Hull
    from shiproll.hull.seakeeping import raos

    monkeypatch.setenv("SHIPROLL_CACHE", str(tmp_path / "cache"))
    v, f = box_mesh(10.0, 4.0, 3.0, (8, 4, 3))
    stl = tmp_path / "barge.stl"
    meshio.write_points_cells(str(stl), v, [("triangle", triangulate(f, v))], binary=True)
    out = tmp_path / "out"
    res = CliRunner().invoke(app, ["hull", str(stl), "--draught", "1.0", "--kg", "1.4", "--kxx", "1.6", "--damping",
                                   "bem", "--n-omega", "3", "--raos", "--no-refine", "-o", str(out)])
    assert res.exit_code == 0, res.output
    assert "coupled RAOs (sway, heave, roll free) in raos.nc" in " ".join(res.output.split())
    with xr.open_dataset(out / "raos.nc", engine="h5netcdf") as ds:
        ds = ds.load()
    assert list(ds.dof.values) == ["sway", "heave", "roll"]
    np.testing.assert_allclose(np.degrees(ds.wave_heading.values), [0, 45, 90, 135, 180])
    assert ds.rao_amplitude.attrs["units"] and ds.rao_amplitude.attrs["long_name"]
    ref = raos(Hull.from_mesh(stl, draught=1.0), ds.omega.values, kg=1.4, kxx=1.6, heading=math.pi / 2,
               damping="none", refine=False, cache_dir=tmp_path / "cache2", progress=False)
    np.testing.assert_allclose(ds.rao_amplitude.sel(wave_heading=math.pi / 2, method="nearest").values,
                               ref.rao_amplitude.isel(wave_heading=0).values, rtol=1e-6)
    peak = float(ds.rao_amplitude.sel(dof="roll").isel(wave_heading=2).max())
    assert f"beam-sea roll peak {peak:.4g} rad/m" in " ".join(res.output.split())
