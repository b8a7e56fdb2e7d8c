"""Bifurcation diagrams, erosion profiles, parameter changes and the figures of global dynamics."""

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest

import shiproll as sr
from shiproll import basins
from shiproll.plotting import basins as bplots
from shiproll.basins.sweep import ScaledExcitation, with_parameter

M = sr.RollModel(2.0, zeta=0.1)
EXC = sr.HarmonicMoment(1.0, 1.5)
BAR = sr.Barrier(-0.3, 0.8)


@pytest.fixture(scope="module")
def sweep():
    return basins.bifurcation(M, EXC, BAR, parameter="amplitude", values=[0.2, 1.0, 2.5], transient=40, record=8)


def test_bifurcation_up_and_down(sweep):
    assert sweep.section_angle.dims == ("direction", "parameter", "sample")
    assert list(sweep.direction.values) == ["up", "down"]
    # weak forcing stays off the barrier, strong forcing impacts once per period
    assert (sweep.regime.sel(parameter=0.2).values == 0).all()
    assert (sweep.regime.sel(parameter=2.5).values == 1).all()
    assert np.isfinite(sweep.impact_velocity.sel(parameter=2.5)).sum() >= 8
    assert np.isnan(sweep.impact_velocity.sel(parameter=0.2)).all()
    for name in ("section_angle", "impact_velocity", "regime", "period"):
        assert {"long_name", "units"} <= set(sweep[name].attrs)


def test_bifurcation_barrier_and_restitution_parameters():
    ds = basins.bifurcation(M, sr.HarmonicMoment(2.5, 1.5), BAR, parameter="barrier", values=[-0.5, -0.2],
                            direction="up", transient=30, record=6)
    assert ds.sizes["direction"] == 1 and ds.parameter.attrs["units"] == "rad"
    ds = basins.bifurcation(M, sr.HarmonicMoment(2.5, 1.5), BAR, parameter="restitution", values=[0.5, 0.9],
                            direction="down", transient=30, record=6, lyapunov=False)
    assert (ds.regime.values >= 0).all()


def test_parameter_changes():
    m, e, b = with_parameter(M, EXC, BAR, "omega", 3.0)
    assert e.harmonics(m)[0, 1] == pytest.approx(3.0) and e.harmonics(m)[0, 0] == 1.0
    assert with_parameter(M, EXC, BAR, "barrier", -0.1)[2].angle == -0.1
    assert with_parameter(M, EXC, BAR, "restitution", 0.5)[2].restitution.e == 0.5
    assert ScaledExcitation(EXC, 2.0)(0.3) == pytest.approx(2.0 * EXC(0.3))
    with pytest.raises(ValueError, match="parameter must be one of"):
        with_parameter(M, EXC, BAR, "mass", 1.0)
    with pytest.raises(ValueError, match="needs a barrier"):
        with_parameter(M, EXC, None, "barrier", -0.1)
    with pytest.raises(ValueError, match="direction must be 'both', 'up' or 'down'"):
        basins.bifurcation(M, EXC, BAR, parameter="amplitude", values=[1.0], direction="sideways")


def test_erosion_profile_starts_at_one_and_erodes():
    soft = sr.RollModel.from_capsize_angle(1.0, 1.2, zeta=0.1)
    ero = basins.erosion(soft, sr.HarmonicMoment(0.05, 0.9), scales=[0.0, 1.0, 4.0], phi=(-1.3, 1.3, 14),
                         dphi=(-1.2, 1.2, 14), periods=30)
    assert float(ero.gim[0]) == pytest.approx(1.0)
    assert float(ero.integrity_factor[-1]) < float(ero.integrity_factor[0])
    assert ero.fraction.sum("outcome").values == pytest.approx(np.ones(3))
    with pytest.raises(ValueError, match="scales must be a 1-D list"):
        basins.erosion(soft, EXC, scales=[-1.0], phi=(-1, 1, 4), dphi=(-1, 1, 4))


def test_figures(sweep):
    soft = sr.RollModel.from_capsize_angle(1.0, 1.2, zeta=0.1)
    ds = basins.compute(soft, sr.HarmonicMoment(0.1, 0.9), phi=(-1.3, 1.3, 12), dphi=(-1.2, 1.2, 12), periods=20)
    for fig in (bplots.basin_map(ds, title="t"), bplots.bifurcation_diagram(sweep)):
        assert fig.axes and fig.axes[-1].get_xlabel()
        matplotlib.pyplot.close(fig)
    with pytest.warns(sr.ShiprollWarning, match="is set by undecided cells"):  # 10 periods leave cells undecided
        ero = basins.erosion(soft, sr.HarmonicMoment(0.05, 0.9), scales=[0.5, 1.0], phi=(-1.3, 1.3, 8),
                             dphi=(-1.2, 1.2, 8), periods=10, reference="separatrix")
    fig = bplots.erosion_curve(ero)
    assert fig.axes[0].get_lines()
    matplotlib.pyplot.close(fig)
