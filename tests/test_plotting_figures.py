"""Figures ready for a paper: no offset notation on axes whose units should scale, nothing drawn outside the
figure, a labelled natural frequency, no zero-valued components in a legend."""

import math
import re

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
import pytest  # noqa: E402
import xarray as xr  # noqa: E402

from shiproll.plotting import hull as hull_plots  # noqa: E402


def _inside(fig):
    """What of the drawn figure lies outside it: the overhang in pixels on each side (none for a figure that
    fits; a clipped title or label sticks out)."""
    fig.canvas.draw()
    tight = fig.get_tightbbox(fig.canvas.get_renderer()).transformed(fig.dpi_scale_trans)
    box = fig.bbox
    over = {"left": box.x0 - tight.x0, "right": tight.x1 - box.x1, "bottom": box.y0 - tight.y0, "top": tight.y1 - box.y1}
    return {k: v for k, v in over.items() if v > 1.0}


def _bem(scale):
    w = np.linspace(0.2, 0.6, 6)
    return xr.Dataset({"added_inertia": ("omega", scale * (1.0 + 1e-6 * w)),
                       "radiation_damping": ("omega", scale * 0.1 * w),
                       "excitation_moment_amplitude": ("omega", scale * 0.01 * w**2)}, coords={"omega": w})


class _Result:
    """The parts of a HullRollModel the plots read."""

    def __init__(self, zero_lift=True):
        self.amplitude = np.radians(np.linspace(2.0, 15.0, 6))
        a = self.amplitude
        self.damping = xr.Dataset({"friction": ("roll_amplitude", 1e8 + 0 * a), "eddy": ("roll_amplitude", 3e9 * a),
                                   "lift": ("roll_amplitude", 0 * a if zero_lift else 1e8 + 0 * a),
                                   "wave": ("roll_amplitude", 5e8 + 0 * a)})
        phi = np.radians(np.arange(0.0, 181.0, 5.0))
        self.gz = xr.Dataset({"gz": ("heel_angle", 2.0 * np.sin(2 * phi))}, coords={"heel_angle": phi})


def test_the_radiation_figure_labels_omega_n_and_writes_full_numbers():
    fig = hull_plots.radiation(_bem(2.0e10), omega_n=0.4, title="a very long hull name for a title")
    texts = [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
    assert any(t.startswith("omega_n = 0.4") for t in texts)
    assert not _inside(fig), _inside(fig)
    # an axis whose values differ by 1e-6 relative is not drawn as "1e-5 + 1" with an offset
    for ax in fig.axes:
        assert ax.yaxis.get_major_formatter().get_useOffset() is False


def test_the_damping_figure_leaves_zero_components_out_of_the_legend():
    fig = hull_plots.damping_components(_Result(), title="KVLCC2")
    labels = [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
    assert labels == ["friction", "eddy", "wave"] and "zero: lift" in fig.axes[0].get_title()
    assert fig.axes[0].yaxis.get_major_formatter().get_useOffset() is False
    assert not _inside(fig), _inside(fig)
    with pytest.raises(ValueError, match="has no Ikeda components"):
        r = _Result()
        r.damping = None
        hull_plots.damping_components(r)


def test_the_gz_figure_fits():
    fig = hull_plots.gz_curve(_Result(), title="KVLCC2")
    assert not _inside(fig) and math.isclose(fig.axes[0].get_xlim()[1], 189.0, rel_tol=0.05)


def test_the_checks_see_a_unitless_label_an_offset_and_a_legend_over_the_data():
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(4.0, 3.0), constrained_layout=True)
    x = np.linspace(0.0, 1.0, 50)
    ax.plot(x, 1.0 + 1e-6 * x, label="nearly constant")
    ax.set_xlabel("time")
    ax.legend(loc="center")
    assert _axis_problems(fig) == ["axes 0: x label 'time' without a unit in brackets",
                                   "axes 0: y axis numbered but unlabelled"]
    assert _additive_offsets(fig) and "data points under the legend" in _legend_overlaps(fig)[0]
    ax.set_xlabel("time [s]")
    ax.set_ylabel("roll angle [rad]")
    ax.ticklabel_format(axis="y", useOffset=False)
    ax.legend(loc="lower left", bbox_to_anchor=(0.0, 1.0))
    assert not _axis_problems(fig) and not _additive_offsets(fig) and not _legend_overlaps(fig)
    ax.imshow(np.eye(3), extent=(0, 1, 0, 1), aspect="auto")
    ax.legend(loc="center")
    assert any("over an image" in b for b in _legend_overlaps(fig))
    plt.close(fig)


def test_the_overhang_check_sees_a_clipped_title():
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(3.0, 2.0))
    ax.set_title("a title far too long for a figure this narrow, so it runs off both sides")
    assert {"left", "right"} <= set(_inside(fig))
    plt.close(fig)


def test_simulation_figures_show_the_capsize_and_keep_the_legend_off_the_trajectory():
    import shiproll as sr
    from shiproll.plotting import simulation as sim

    model = sr.RollModel.from_capsize_angle(4.2, math.radians(82), zeta=0.14)
    res = sr.simulate(model, sr.HarmonicMoment(30.0, 4.2), barrier=sr.Barrier(math.radians(-20), restitution=0.73),
                      y0=(0.0, 0.0), t_span=(0.0, 20.0))
    assert res.capsized
    fig = sim.time_history(res, title="capsize")
    ax = fig.axes[0]
    assert ax.get_xlim()[1] > res.capsize_time  # the mark is inside the frame, not on it
    assert any(t.get_text().startswith("capsize at ") for t in ax.get_legend().get_texts())
    assert not _inside(fig)
    fig = sim.phase_portrait(res, title="portrait")
    ax = fig.axes[0]
    fig.canvas.draw()
    legend = ax.get_legend().get_window_extent()
    assert legend.y0 >= ax.get_window_extent().y1 - 1  # above the axes, over no data
    assert not _inside(fig)


def test_the_inertia_curve_writes_full_numbers():
    from shiproll.plotting import resonance as res_plots
    from shiproll.resonance import herm_sweep

    import shiproll as sr

    ds = herm_sweep(sr.RollModel(1.0, zeta=0.1), [0.9, 1.0, 1.1], 0.01, direction="up")
    fig = res_plots.inertia_curve(ds)
    fig.canvas.draw()
    assert fig.axes[0].yaxis.get_offset_text().get_text() == ""


@pytest.mark.parametrize("script", sorted((__import__("pathlib").Path(__file__).parents[1] / "docs" / "gallery" /
                                           "floe_scripts").glob("*.py")), ids=lambda p: p.stem)
def test_the_gallery_scripts_draw_figures_that_fit(script):
    """The gallery's figures are drawn by these scripts at documentation build time; each draws one figure that
    fits its frame."""
    import matplotlib.pyplot as plt

    plt.close("all")
    exec(compile(script.read_text(), str(script), "exec"), {"__name__": "__gallery__"})
    figs = [plt.figure(n) for n in plt.get_fignums()]
    assert len(figs) == 1 and figs[0].axes
    assert not _inside(figs[0]), _inside(figs[0])
    plt.close("all")


# ------------------------------------------------------------------------------------------- every plot function
# Each public plot function of shiproll.plotting is drawn here from a small input (no BEM solve, a few runs of
# the engine at most) and checked for what a figure in a paper needs: nothing outside the figure, no additive
# offset on an axis, a unit on every axis label, no legend over the data it explains.

_CACHE = {}


def _once(name, build):
    """``build()`` once per test session (several figures share one sweep or one simulation)."""
    if name not in _CACHE:
        _CACHE[name] = build()
    return _CACHE[name]


def _sweep():
    import shiproll as sr

    return _once("sweep", lambda: sr.resonance.herm_sweep(sr.RollModel(1.0, zeta=0.1), [0.8, 1.0, 1.2], 0.01,
                                                          direction="both", trace_omegas=[1.0]))


def _decay():
    t = np.linspace(0.0, 20.0, 2001)
    return t, 0.2 * np.exp(-0.05 * t) * np.cos(2.0 * t)


def _capsizing_run():
    import shiproll as sr

    model = sr.RollModel.from_capsize_angle(4.2, math.radians(82), zeta=0.14)
    return _once("capsize", lambda: sr.simulate(model, sr.HarmonicMoment(30.0, 4.2),
                                                barrier=sr.Barrier(math.radians(-20), restitution=0.73),
                                                y0=(0.0, 0.0), t_span=(0.0, 20.0)))


def _impacting_run():
    """A steady run against a barrier at -0.2 rad: a dozen impacts."""
    import shiproll as sr

    return _once("impacting", lambda: sr.simulate(sr.RollModel(2.0, zeta=0.05), sr.HarmonicMoment(3.0, 1.8),
                                                  barrier=sr.Barrier(-0.2, 0.8), y0=(0.0, 0.0), t_span=(0.0, 30.0),
                                                  t_eval=np.linspace(0.0, 30.0, 3001)))


def _simulation_plots():
    from shiproll.plotting import simulation

    return simulation


def _soft():
    import shiproll as sr

    return sr.RollModel.from_capsize_angle(1.0, 1.2, zeta=0.1)


def _box(length):
    from shiproll.hull import Hull

    return _once(f"box{length}", lambda: Hull.box(length=length, beam=10.0, depth=10.0, n=(2, 1, 1)))


def _two_wave_cases():
    from shiproll.sgisc import WaveCases

    return WaveCases([200.0, 200.0], [2.0, 0.0], [0.3, 0.7], source="two cases by hand")


def _record_and_sweep_figures():
    """The record, resonance and parametric plots on small inputs (name -> a function drawing the figure)."""
    import shiproll as sr
    from shiproll.parametric import mathieu_chart
    from shiproll.plotting import parametric as P
    from shiproll.plotting import records as R
    from shiproll.plotting import resonance as Z

    t, phi = _decay()
    return {"records.overlay": lambda: R.overlay(t, phi, 1.01 * phi, title="overlay"),
            "records.time_history": lambda: R.time_history(t, phi, title="record", barrier_angle=-0.1),
            "records.spectrum": lambda: R.spectrum(sr.analysis.spectrum(t, phi), title="spectrum"),
            "records.phase_portrait": lambda: R.phase_portrait(t, phi, title="portrait", barrier_angle=-0.1),
            # the phase difference of a linear sweep sits at 180 deg to 1e-5: no "1e-5 + 1.8e2" offset
            "resonance.response_curve": lambda: Z.response_curve(_sweep(), backbone_model=sr.RollModel(1.0, zeta=0.1)),
            "resonance.phase_curves": lambda: Z.phase_curves(_sweep()),
            "resonance.traces": lambda: Z.traces(_sweep()),
            "resonance.inertia_curve": lambda: Z.inertia_curve(_sweep()),
            "parametric.mathieu_chart": lambda: P.mathieu_chart(mathieu_chart(np.linspace(0.5, 2.5, 21),
                                                                              np.linspace(0.0, 0.3, 7), 0.01))}


def _figure_records_scalogram():
    import shiproll as sr
    from shiproll.plotting import records

    t, phi = _decay()
    return records.scalogram(sr.analysis.scalogram(t[::2], phi[::2], scales=range(1, 65), units="rad"),
                             title="scalogram")


def _figure_records_impacts():
    import shiproll as sr
    from shiproll.plotting import records

    res = _impacting_run()
    table = sr.analysis.detect_impacts(res.t, res.phi, -0.2)
    assert table.sizes["impact"] >= 5
    return records.impacts(res.t, res.phi, table, title="impacts")


def _figure_records_restitution():
    import shiproll as sr
    from shiproll.plotting import records

    v = np.linspace(0.2, 2.0, 30)
    e = np.exp(-0.209 * v - 0.0296 * v**2) + np.random.default_rng(0).normal(0.0, 0.01, v.size)
    fit = sr.identify.restitution(v, e)
    return records.restitution(fit.speed, fit.data, law=fit.law, scatter=fit.scatter, title="restitution")


def _figure_basins_basin_map():
    import shiproll as sr
    from shiproll.plotting import basins

    ds = sr.basins.compute(_soft(), sr.HarmonicMoment(0.1, 0.9), phi=(-1.3, 1.3, 12), dphi=(-1.2, 1.2, 12),
                           periods=20)
    return basins.basin_map(ds, title="basins")


def _figure_basins_erosion_curve():
    import shiproll as sr
    from shiproll.plotting import basins

    ero = sr.basins.erosion(_soft(), sr.HarmonicMoment(0.05, 0.9), scales=[0.0, 1.0, 4.0], phi=(-1.3, 1.3, 10),
                            dphi=(-1.2, 1.2, 10), periods=30)
    return basins.erosion_curve(ero, title="erosion")


def _figure_basins_bifurcation_diagram():
    import shiproll as sr
    from shiproll.plotting import basins

    ds = sr.basins.bifurcation(sr.RollModel(2.0, zeta=0.1), sr.HarmonicMoment(1.0, 1.5), sr.Barrier(-0.3, 0.8),
                               parameter="amplitude", values=[0.2, 1.0, 2.5], transient=40, record=8)
    return basins.bifurcation_diagram(ds, title="bifurcation")


def _figure_parametric_risk_polar():
    from shiproll.hull import Hull
    from shiproll.parametric import risk_over_headings
    from shiproll.plotting import parametric

    table = {"x": [0, 15, 30, 45, 60], "beam": [10, 10, 9, 6, 2], "draught": [4, 4, 4, 3.5, 2],
             "area": [34, 36, 30, 15, 3]}
    ship = Hull.from_sections(table, depth=6.0, n_girth=10)
    risk = risk_over_headings(ship, 1.0, wave_length=60.0, wave_height=2.0, speed=[0.0, 1.0, 2.0, 3.0],
                              heading=np.radians([180.0, 150.0, 120.0, 30.0, 0.0]), kg=3.0, zeta=0.0)
    assert (risk.stable.values == 0).any() and (risk.stable.values == 1).any()
    return parametric.risk_polar(risk)


def _figure_seaway_exceedance_curve():
    import shiproll as sr
    from shiproll.plotting import seaway

    model = sr.RollModel(1.0, zeta=0.1, restoring={3: -1.0 / 0.6**2})
    case = sr.seaway.DeadShip(model, sr.seaway.SeaState(hs=2.2, tp=7.0))
    st = sr.seaway.exceedance(sr.seaway.run(case, exposure=300.0, realisations=8, seed=3, n_components=32))
    return seaway.exceedance_curve(st)


def _figure_sgisc_weather_criterion():
    from shiproll.plotting import sgisc
    from shiproll.sgisc import weather_criterion

    ds = weather_criterion(_box(100.0), kg=3.5, draught=5.0, lateral_area=500.0, wind_lever=10.0,
                           theta1=0.3).dataset
    return sgisc.weather_criterion(ds)


def _figure_sgisc_sea_states():
    import shiproll as sr
    from shiproll.plotting import sgisc
    from shiproll.sgisc import dead_ship_level2

    diagram = sr.seaway.ScatterDiagram(hs=[1.0, 3.0], tz=[6.0, 9.0], probability=[[0.4, 0.3], [0.2, 0.1]])
    ds = dead_ship_level2(sr.RollModel(0.6, zeta=0.04), diagram, failure_angle=math.radians(6.0), exposure=60.0,
                          realisations=12, seed=5, n_components=16).dataset
    return sgisc.sea_states(ds)


def _figure_sgisc_check1_cases():
    from shiproll.plotting import sgisc
    from shiproll.sgisc import parametric_level2_check1

    ds = parametric_level2_check1(_box(200.0), kg=3.0, cases=_two_wave_cases(), service_speed=5.0, zeta=0.001,
                                  omega_n=0.6, draught=5.0, n_crests=8, n_speeds=6).dataset
    return sgisc.check1_cases(ds)


def _figure_sgisc_check2_speeds():
    import shiproll as sr
    from shiproll.plotting import sgisc
    from shiproll.sgisc import parametric_level2_check2

    ds = parametric_level2_check2(_box(200.0), kg=3.0, model=sr.RollModel(0.6, zeta=0.002), cases=_two_wave_cases(),
                                  service_speed=5.0, roll_limit=math.radians(5.0), r_pr1=0.06, draught=5.0,
                                  n_crests=8, n_heels=5, n_speeds=2, max_heel=math.radians(40.0)).dataset
    return sgisc.check2_speeds(ds)


def _figure_seakeeping_rao_comparison():
    from shiproll.plotting import seakeeping

    w = np.linspace(3.0, 9.0, 40)
    x = 1.0 / (1.0 - (w / 5.0) ** 2 - 0.1j * w / 5.0)
    ds = xr.Dataset({"roll_rao_per_slope": (("omega", "wave_heading"), np.abs(x)[:, None]),
                     "rao_phase": (("omega", "wave_heading", "dof"), -np.angle(x)[:, None, None])},
                    coords={"omega": w, "dof": ["roll"]})
    meas = {"omega": [4.0, 5.0, 7.0, 8.0], "rao": [2.0, 4.0, 1.0, 0.5], "phase": [-0.3, -1.6, 3.0, -3.0],
            "group": ["H 2 cm", "H 2 cm", "H 4 cm", "H 4 cm"]}
    return seakeeping.rao_comparison({"loading A": ds, "loading B": ds}, {"loading A": meas, "loading B": meas},
                                     transient_band=(4.8, 5.2), title="roll RAO")


def _figure_tank_study_outcome_map():
    from shiproll.plotting import tank_study
    from shiproll.tank_study import paper_model
    from shiproll.tank_study.maps import outcome_maps

    ds = outcome_maps(paper_model(), "single", 2.4, [4.0, 8.0, 12.0, 16.0], n_angles=3, n_velocities=3)
    ds.attrs.update(envelope_level=9.0, envelope_level_sd=0.4, ceiling_amplitude_reading=14.0,
                    ceiling_slope_reading=11.0)
    return tank_study.outcome_map(ds, title="outcome map")


def _figure_tank_study_band_chart():
    from shiproll.plotting import tank_study
    from shiproll.tank_study import paper_model
    from shiproll.tank_study.bands import Variant
    from shiproll.tank_study.envelope import EnvelopeFit

    def row(label, level, edges, hypothesis=False, laws=1):
        fit = EnvelopeFit(family="single", motor_speed=2.4, level=level, level_sd=0.3, constant=0.0,
                          constant_sd=0.0, target=np.zeros(2), fitted=np.zeros(2), success=True, message="")
        return {"variant": Variant("group", label, paper_model(), hypothesis=hypothesis), "fit": fit,
                "laws": [{"edges": [{"lower": lo, "upper": hi} for lo, hi in edges]}] * laws}

    rows = [row("the paper's coefficients, single frequency, e = 0.73", 9.0, [(7.5, 11.0)]),
            row("e = 0.73 +/- 0.05", 9.2, [(7.0, 10.5), (12.0, 12.5)], laws=3),
            row("restoring shape 1 through the 82 deg zero", 8.1, [(6.0, 9.5)], hypothesis=True)]
    return tank_study.band_chart(rows, title="band at -10 deg")


def _figure_tank_study_restoring_shapes():
    from shiproll.plotting import tank_study
    from shiproll.tank_study import paper_model

    return tank_study.restoring_shapes([paper_model(), paper_model(shape=1.0)], ["the paper's", "fuller"],
                                       title="restoring")


def _coupled_sway_roll():
    from shiproll.coupled import CoupledModel

    return CoupledModel(("sway", "roll"), mass=np.diag([1e3, 800.0]), added_mass=[[400.0, -50.0], [-50.0, 100.0]],
                        stiffness=np.diag([300.0, 4000.0]), damping=np.diag([50.0, 150.0]), displacement=1e3)


def _figure_coupled_motions():
    from shiproll.coupled import simulate
    from shiproll.plotting import coupled

    m = _coupled_sway_roll()
    import shiproll as sr

    res = simulate(m, m.roll_moment(600.0, 2.0), barrier=sr.Barrier(-0.1, 0.7), t_span=(0.0, 20.0),
                   t_eval=np.linspace(0.0, 20.0, 801), capsize_angle=False)
    assert len(res.impacts) >= 3
    return coupled.motions(res, title="sway and roll")


def _figure_coupled_sweep_motions():
    from shiproll.plotting import coupled
    from shiproll.resonance import herm_sweep

    m = _coupled_sway_roll()
    w = m.natural_roll_frequency * np.array([0.8, 0.95, 1.0, 1.05, 1.2])
    ds = herm_sweep(m, w, 0.05, direction="up", capsize_angle=False, max_cycles=60, steady_rtol=1e-4)
    single = herm_sweep(m.roll_model(), w, 0.05, direction="up", capsize_angle=False, max_cycles=60, steady_rtol=1e-4)
    return coupled.sweep_motions(ds, single, title="HERM")


FIGURES = {
    "coupled.motions": _figure_coupled_motions,
    "coupled.sweep_motions": _figure_coupled_sweep_motions,
    "simulation.time_history": lambda: _simulation_plots().time_history(_capsizing_run(), title="capsize"),
    "simulation.phase_portrait": lambda: _simulation_plots().phase_portrait(_capsizing_run(), title="portrait"),
    "hull.gz_curve": lambda: hull_plots.gz_curve(_Result(), title="KVLCC2"),
    "hull.radiation": lambda: hull_plots.radiation(_bem(2.0e10), omega_n=0.4, title="KVLCC2"),
    "hull.damping_components": lambda: hull_plots.damping_components(_Result(), title="KVLCC2"),
    **_record_and_sweep_figures(),
    "records.scalogram": _figure_records_scalogram,
    "records.impacts": _figure_records_impacts,
    "records.restitution": _figure_records_restitution,
    "basins.basin_map": _figure_basins_basin_map,
    "basins.erosion_curve": _figure_basins_erosion_curve,
    "basins.bifurcation_diagram": _figure_basins_bifurcation_diagram,
    "parametric.risk_polar": _figure_parametric_risk_polar,
    "seaway.exceedance_curve": _figure_seaway_exceedance_curve,
    "sgisc.weather_criterion": _figure_sgisc_weather_criterion,
    "sgisc.sea_states": _figure_sgisc_sea_states,
    "sgisc.check1_cases": _figure_sgisc_check1_cases,
    "sgisc.check2_speeds": _figure_sgisc_check2_speeds,
    "seakeeping.rao_comparison": _figure_seakeeping_rao_comparison,
    "tank_study.outcome_map": _figure_tank_study_outcome_map,
    "tank_study.band_chart": _figure_tank_study_band_chart,
    "tank_study.restoring_shapes": _figure_tank_study_restoring_shapes,
}

#: public functions of the plotting modules that draw no figure, with what they are for
NOT_FIGURES = {"records.peak_marks": "the marker points and label offsets spectrum() draws (tested with it)"}


def _public_functions():
    """``module.function`` for every public function of each plotting module (its ``__all__`` and any public
    function defined there)."""
    import inspect

    import shiproll.plotting as plotting

    out = set()
    for mod_name in plotting.__all__:
        mod = getattr(plotting, mod_name)
        if not inspect.ismodule(mod):
            continue
        defined = {n for n, o in vars(mod).items() if inspect.isfunction(o) and not n.startswith("_")
                   and o.__module__ == mod.__name__}
        out |= {f"{mod_name}.{n}" for n in defined | set(getattr(mod, "__all__", ()))}
    return out


def test_every_public_plot_function_is_rendered_here():
    public = _public_functions()
    missing = public - set(FIGURES) - set(NOT_FIGURES)
    assert not missing, f"plot functions without a render case in FIGURES: {sorted(missing)}"
    stale = (set(FIGURES) | set(NOT_FIGURES)) - public
    assert not stale, f"render cases of functions that are not public plot functions: {sorted(stale)}"


_UNIT = re.compile(r"\[[^\]]+\]")  # "roll angle [deg]", "modulation h [1]"


def _numeric(text):
    """Whether a tick label is a number ("0.5", "−2", "$\\mathdefault{10^{-2}}$"), not a name."""
    bare = re.sub(r"\\mathdefault|\\times|[${}^\s]", "", text).replace("\u2212", "-")
    return bool(re.fullmatch(r"[-+0-9.eE]+", bare)) and any(ch.isdigit() for ch in bare)


def _axis_problems(fig):
    """Axis labels without a unit in brackets and axes with numbers but no label: ``['axes k: what', ...]``."""
    bad = []
    for k, ax in enumerate(fig.axes):
        for which in ("x", "y"):
            axis = getattr(ax, f"{which}axis")
            label = axis.get_label_text().strip()
            shown = [t.get_text() for t in axis.get_ticklabels() if t.get_visible() and t.get_text()]
            numeric = shown and all(_numeric(s) for s in shown)
            if ax.name == "polar":  # the caption under the polar axes names both the angle and the radius
                if which == "x" and not _UNIT.search(label):
                    bad.append(f"axes {k}: polar caption {label!r} without a unit")
                continue
            if label and not _UNIT.search(label):
                bad.append(f"axes {k}: {which} label {label!r} without a unit in brackets")
            if numeric and not label and not _shares_labelled(ax, which):
                bad.append(f"axes {k}: {which} axis numbered but unlabelled")
    return bad


def _shares_labelled(ax, which):
    """Whether an axes sharing ``which`` with ``ax`` labels it (a column of panels labels the lowest x only)."""
    group = ax.get_shared_x_axes() if which == "x" else ax.get_shared_y_axes()
    return any(getattr(o, f"get_{which}label")() for o in group.get_siblings(ax) if o is not ax)


def _data_points(ax):
    """Display coordinates of the data of ``ax``: line vertices and scatter offsets (not lines of two points,
    which are reference lines across the axes, nor shaded areas or images)."""
    from matplotlib.collections import PathCollection

    def finite(xy):
        xy = np.ma.filled(np.ma.asarray(xy, dtype=float), np.nan).reshape(-1, 2)
        return xy[np.all(np.isfinite(xy), axis=1)]

    pts = [line.get_transform().transform(finite(line.get_xydata())) for line in ax.get_lines()
           if line.get_visible() and len(line.get_xydata()) > 2]
    pts += [c.get_offset_transform().transform(finite(c.get_offsets())) for c in ax.collections
            if isinstance(c, PathCollection) and c.get_visible()]
    return [p for p in pts if len(p)]


def _legend_overlaps(fig):
    """Data points drawn under a legend of an axes or of the figure: ``['axes k: n points', ...]``."""
    fig.canvas.draw()
    bad = []
    legends = [(k, ax.get_legend(), [ax]) for k, ax in enumerate(fig.axes)]
    legends += [("figure", legend, fig.axes) for legend in fig.legends]
    for k, legend, over in legends:
        if legend is None:
            continue
        box = legend.get_window_extent()
        n = sum(int(np.sum((p[:, 0] > box.x0) & (p[:, 0] < box.x1) & (p[:, 1] > box.y0) & (p[:, 1] < box.y1)))
                for ax in over for p in _data_points(ax))
        if n:
            bad.append(f"{'axes ' if k != 'figure' else ''}{k}: {n} data points under the legend")
        if any(im.get_window_extent().overlaps(box) for ax in over for im in ax.images):
            bad.append(f"{'axes ' if k != 'figure' else ''}{k}: the legend over an image (a map, every cell data)")
        texts = [t for ax in over for t in _texts(ax) if t.get_window_extent().overlaps(box)]
        if texts:
            bad.append(f"{'axes ' if k != 'figure' else ''}{k}: the legend over {[t.get_text() for t in texts]}")
    return bad


def _texts(ax):
    """The labels of ``ax`` a legend must leave readable: tick labels, axis labels, titles."""
    from matplotlib.text import Text

    out = [ax.xaxis.label, ax.yaxis.label, *ax.get_xticklabels(), *ax.get_yticklabels()]
    out += [c for c in ax.get_children() if isinstance(c, Text)]  # the titles and any text written in the axes
    return [t for t in out if t.get_visible() and t.get_text()]


def _additive_offsets(fig):
    """Axes that write their ticks as an offset plus small numbers ("1e-5 + 1")."""
    from matplotlib.ticker import ScalarFormatter

    fig.canvas.draw()
    bad = []
    for k, ax in enumerate(fig.axes):
        for which in ("x", "y"):
            fmt = getattr(ax, f"{which}axis").get_major_formatter()
            if isinstance(fmt, ScalarFormatter) and fmt.offset != 0:
                bad.append(f"axes {k} {which}: {getattr(ax, f'{which}axis').get_offset_text().get_text()!r}")
    return bad


@pytest.mark.parametrize("name", sorted(FIGURES))
def test_each_plot_function_draws_a_figure_ready_for_a_paper(name):
    import matplotlib.pyplot as plt

    fig = FIGURES[name]()
    try:
        assert fig.axes, name
        assert not _inside(fig), (name, _inside(fig))
        assert not _additive_offsets(fig), (name, _additive_offsets(fig))
        assert not _axis_problems(fig), (name, _axis_problems(fig))
        assert not _legend_overlaps(fig), (name, _legend_overlaps(fig))
    finally:
        plt.close(fig)
