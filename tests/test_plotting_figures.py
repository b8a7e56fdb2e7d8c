"""Figures ready for a paper: no offset notation on axes whose units should scale, nothing drawn outside the
figure, a labelled natural frequency, no zero-valued components in a legend."""

import math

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


def _record_and_sweep_figures():
    """The record, resonance and parametric plots on small inputs (name -> figure)."""
    import shiproll as sr
    from shiproll.parametric import mathieu_chart
    from shiproll.plotting import parametric as P
    from shiproll.plotting import records as R
    from shiproll.plotting import resonance as Z

    t = np.linspace(0.0, 20.0, 2001)
    phi = 0.2 * np.exp(-0.05 * t) * np.cos(2.0 * t)
    ds = sr.resonance.herm_sweep(sr.RollModel(1.0, zeta=0.1), [0.8, 1.0, 1.2], 0.01, direction="both",
                                 trace_omegas=[1.0])
    return {"records.overlay": R.overlay(t, phi, 1.01 * phi, title="overlay"),
            "records.time_history": R.time_history(t, phi, title="record", barrier_angle=-0.1),
            "records.spectrum": R.spectrum(sr.analysis.spectrum(t, phi), title="spectrum"),
            "records.phase_portrait": R.phase_portrait(t, phi, title="portrait", barrier_angle=-0.1),
            "resonance.response_curve": Z.response_curve(ds, backbone_model=sr.RollModel(1.0, zeta=0.1)),
            "resonance.phase_curves": Z.phase_curves(ds),
            "resonance.traces": Z.traces(ds),
            "parametric.mathieu_chart": P.mathieu_chart(mathieu_chart(np.linspace(0.5, 2.5, 21),
                                                                      np.linspace(0.0, 0.3, 7), 0.01))}


def test_record_sweep_and_chart_figures_fit_and_write_full_numbers():
    """Nothing outside the figure, and no offset notation ("1e-5 + 1.8e2") on an axis of nearly equal values
    (the phase difference of a linear sweep sits at 180 deg to 1e-5)."""
    import matplotlib.pyplot as plt

    for name, fig in _record_and_sweep_figures().items():
        fig.canvas.draw()
        assert not _inside(fig), (name, _inside(fig))
        offsets = [ax.yaxis.get_offset_text().get_text() for ax in fig.axes]
        assert not any("+" in o for o in offsets), (name, offsets)
        plt.close(fig)
