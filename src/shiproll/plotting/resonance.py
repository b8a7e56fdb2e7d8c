"""Plots of a HERM sweep (:func:`shiproll.resonance.herm_sweep`): response curve, phases, inertia, time traces.

Each function takes the sweep dataset and ``ax=`` (a new figure is made when None; ``traces`` makes its own
figure) and returns the figure; none calls ``show()``. matplotlib is imported inside the functions. Angles are
drawn in degrees, as people read them; the data stay in radians.
"""

from __future__ import annotations

import numpy as np

from ._axes import axes

__all__ = ["inertia_curve", "phase_curves", "response_curve", "traces"]

_STYLE = {"up": dict(marker="^", ls="-", color="C0"), "down": dict(marker="v", ls="--", color="C3")}


def _axes(ax, figsize=(6.4, 3.6)):
    return axes(ax, figsize)


def _level(ds) -> str:
    """The sweep's level: ``wave_amplitude`` for a sweep in regular waves, else ``moment``."""
    return "wave_amplitude" if "wave_amplitude" in ds.coords else "moment"


def _branches(ds):
    """``(label, dataset)`` per direction and moment level (or wave amplitude) of the sweep."""
    level = _level(ds)
    word = "wave amplitude" if level == "wave_amplitude" else "moment"
    dirs = list(ds["direction"].values) if "direction" in ds.dims else [str(ds["direction"].values)]
    moments = list(ds[level].values) if level in ds.dims else [float(ds[level].values)]
    unit = ds[level].attrs.get("units", "")
    for d in dirs:
        for m in moments:
            sub = ds
            if "direction" in ds.dims:
                sub = sub.sel(direction=d)
            if level in ds.dims:
                sub = sub.sel({level: m})
            label = f"sweep {d}" + (f", {word} {m:g} {unit}" if level in ds.dims else "")
            yield str(d), label, sub


def _branch_lines(ax, ds, name, scale=1.0):
    """``scale * ds[name]`` against frequency, one line per branch (direction and moment level)."""
    multi = _level(ds) in ds.dims
    for d, label, sub in _branches(ds):
        style = dict(_STYLE.get(d, {}))
        if multi:
            style.pop("color")
        ax.plot(sub["omega"], scale * sub[name], ms=3.5, lw=1.0, label=label, **style)


def response_curve(ds, ax=None, backbone_model=None, title=None):
    """Roll amplitude against frequency, sweep up and down (jumps marked); optionally the backbone.

    Parameters
    ----------
    ds : xarray.Dataset
        Result of :func:`herm_sweep`.
    ax : matplotlib Axes, optional
    backbone_model : RollModel, optional
        Draw its backbone (free undamped roll frequency against amplitude) over the sweep's amplitudes.
    title : str, optional

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, ax = _axes(ax)
    _branch_lines(ax, ds, "roll_peak_amplitude", np.degrees(1.0))
    if "jump_omega" in ds:
        for w in np.ravel(ds["jump_omega"].values):
            if np.isfinite(w):
                ax.axvline(w, color="0.6", lw=0.8, ls=":")
    if backbone_model is not None:
        from ..resonance.branches import backbone

        top = float(np.nanmax(ds["roll_peak_amplitude"].values))
        amps = np.linspace(top / 50.0, top, 50)
        ax.plot(backbone(backbone_model, amps), np.degrees(amps), color="k", lw=0.8, label="backbone")
    ax.set_xlabel("forcing frequency [rad/s]")
    ax.set_ylabel("roll amplitude [deg]")
    ax.set_title(title or "response curve (half peak-to-peak roll)")
    ax.legend(fontsize="small")
    return fig


def phase_curves(ds, title=None):
    """Phase shift moment -> roll and phase difference roll -> acceleration [deg] against frequency.

    Both the fundamental-harmonic values (lines) and the peak-lag values (markers) are drawn.

    Returns
    -------
    matplotlib.figure.Figure
    """
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 1, figsize=(6.4, 5.2), sharex=True, constrained_layout=True)
    multi = _level(ds) in ds.dims
    for ax, name, ref in ((axes[0], "phase_shift", 90.0), (axes[1], "phase_difference", 180.0)):
        for d, label, sub in _branches(ds):
            style = dict(_STYLE.get(d, {}))
            color = None if multi else style["color"]
            ax.plot(sub["omega"], sub[name], ls=style["ls"], color=color, lw=1.0, label=f"{label} (fit)")
            ax.plot(sub["omega"], sub[f"{name}_peaks"], marker=style["marker"], ls="none", ms=3.0, color=color,
                    label=f"{label} (peaks)")
        ax.axhline(ref, color="0.6", lw=0.8, ls=":")
        ax.ticklabel_format(axis="y", style="plain", useOffset=False)  # 180.00001 deg, not "1e-5 + 1.8e2"
        ax.set_ylabel(f"{ds[name].attrs.get('long_name', name).split(',')[0]} [deg]")
    axes[0].legend(fontsize="x-small", ncol=2)
    axes[1].set_xlabel("forcing frequency [rad/s]")
    fig.suptitle(title or "phase shift and phase difference")
    return fig


def inertia_curve(ds, ax=None, title=None):
    """Total inertia estimated at roll peaks against frequency.

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, ax = _axes(ax)
    _branch_lines(ax, ds, "total_inertia")
    ax.ticklabel_format(axis="y", style="plain", useOffset=False)  # 1.00001, not "1e-5 + 1"
    ax.set_xlabel("forcing frequency [rad/s]")
    ax.set_ylabel(f"total inertia [{ds['total_inertia'].attrs.get('units', '')}]")
    ax.set_title(title or "total inertia at roll peaks")
    ax.legend(fontsize="small")
    return fig


def traces(ds, title=None):
    """Time traces of moment, roll and scaled roll acceleration over the analysed cycles.

    One panel per traced frequency (``herm_sweep(..., trace_omegas=...)``); the moment and the acceleration are
    scaled to the roll amplitude so that the three phases can be compared by eye; the first direction and moment
    level of the dataset are drawn.

    Returns
    -------
    matplotlib.figure.Figure
    """
    import matplotlib.pyplot as plt

    if "trace_omega" not in ds.dims:
        raise ValueError("the sweep has no time traces; run herm_sweep(..., trace_omegas=[...]) to keep some")
    sub = ds
    for dim in ("direction", _level(ds)):
        if dim in sub.dims:
            sub = sub.isel({dim: 0})
    n = sub.sizes["trace_omega"]
    fig, axes = plt.subplots(n, 1, figsize=(6.4, 2.2 * n + 0.6), squeeze=False, constrained_layout=True)
    for k, ax in enumerate(axes[:, 0]):
        tr = sub.isel(trace_omega=k)
        t = tr["trace_time"].values
        roll = np.degrees(tr["trace_roll_angle"].values)
        size = np.nanmax(np.abs(roll)) if np.isfinite(roll).any() else 1.0
        for name, label, color in (("trace_moment", "moment (scaled)", "C2"),
                                   ("trace_roll_acceleration", "roll acceleration (scaled)", "C1")):
            x = tr[name].values
            peak = np.nanmax(np.abs(x)) if np.isfinite(x).any() and np.nanmax(np.abs(x)) > 0 else 1.0
            ax.plot(t, x * size / peak, color=color, lw=0.9, label=label)
        ax.plot(t, roll, color="C0", lw=1.2, label="roll angle [deg]")
        ax.set_title(f"omega = {float(tr['trace_omega']):.4g} rad/s", fontsize="small")
        ax.set_ylabel("roll angle [deg]")
    axes[-1, 0].set_xlabel("time since the start of the analysed cycles [s]")
    fig.legend(*axes[0, 0].get_legend_handles_labels(), loc="outside lower center", ncols=3, fontsize="x-small",
               frameon=False)  # under the panels, over no trace
    fig.suptitle(title or "moment, roll and acceleration over the last cycles")
    return fig
