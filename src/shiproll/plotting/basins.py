"""Figures of global dynamics: basin maps, erosion curves, bifurcation diagrams.

Each function takes an ``ax`` (or makes a figure) and returns the figure; nothing is shown.
matplotlib is imported inside the functions.
"""

from __future__ import annotations

import numpy as np

from ._axes import axes

__all__ = ["basin_map", "bifurcation_diagram", "erosion_curve"]

_SPECIAL = {-3: ("beyond barrier", "#d9d9d9"), -2: ("undecided", "#ffffff"), -1: ("capsize", "#303030")}


def _axes(ax, figsize=(6.0, 4.8)):
    return axes(ax, figsize)


def basin_map(ds, ax=None, title=None, mark_attractors=True):
    """Basin map coloured by attractor (capsize dark, undecided white), attractor points marked.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import shiproll as sr
    >>> m = sr.RollModel.from_capsize_angle(1.0, 1.2, zeta=0.05)
    >>> ds = sr.basins.compute(m, sr.HarmonicMoment(0.05, 0.9), phi=(-1.0, 1.0, 12), dphi=(-1.0, 1.0, 12),
    ...                        periods=30)
    >>> fig = basin_map(ds, title="a 12 x 12 basin map")
    >>> [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
    ['undecided', 'capsize', 'attractor 0']
    >>> import matplotlib.pyplot as plt
    >>> plt.close(fig)
    """
    from matplotlib.colors import ListedColormap
    from matplotlib.patches import Patch

    fig, ax = _axes(ax)
    label = np.asarray(ds.label.values)
    n_att = int(ds.sizes.get("attractor", 0))
    palette = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#bcbd22",
               "#17becf", "#7f7f7f"]
    codes = [-3, -2, -1] + list(range(n_att))
    colours = [_SPECIAL[c][1] for c in (-3, -2, -1)] + [palette[k % len(palette)] for k in range(n_att)]
    index = np.searchsorted(codes, label)
    phi, dphi = ds.initial_angle.values, ds.initial_velocity.values
    extent = [np.degrees(phi[0]), np.degrees(phi[-1]), dphi[0], dphi[-1]]
    ax.imshow(index, origin="lower", aspect="auto", extent=extent, cmap=ListedColormap(colours),
              vmin=-0.5, vmax=len(codes) - 0.5, interpolation="nearest")
    handles = []
    for k, c in enumerate(codes):
        if (label == c).any():
            name = _SPECIAL[c][0] if c < 0 else f"attractor {c}"
            handles.append(Patch(facecolor=colours[k], edgecolor="k", linewidth=0.5, label=name))
    if mark_attractors and n_att:
        for a in range(n_att):
            ax.plot(np.degrees(ds.attractor_angle.values[a]), ds.attractor_velocity.values[a], "o",
                    ms=6, mfc=palette[a % len(palette)], mec="w", mew=1.5, ls="none")
    ax.set_xlabel("initial roll angle [deg]")
    ax.set_ylabel("initial roll velocity [rad/s]")
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, frameon=False,
              borderaxespad=0.0)  # beside the map, over no cell
    if title:
        ax.set_title(title)
    return fig


def erosion_curve(ero, ax=None, title=None):
    """GIM, integrity factor and LIM against the amplitude factor."""
    fig, ax = _axes(ax, (6.0, 4.0))
    x = ero.amplitude_scale.values
    for name, style in (("gim", "o-"), ("integrity_factor", "s-"), ("lim", "^-")):
        ax.plot(x, ero[name].values, style, label=ero[name].attrs["long_name"].split(":")[0])
    ax.set_xlabel("factor on the excitation amplitude [1]")
    ax.set_ylabel("integrity [1]")
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    if title:
        ax.set_title(title)
    return fig


def bifurcation_diagram(ds, ax=None, title=None, impacts=True):
    """Stroboscopic roll angle (and impact velocities) against the swept parameter, up and down."""
    import matplotlib.pyplot as plt

    if ax is None:
        rows = 2 if impacts else 1
        fig, axes = plt.subplots(rows, 1, figsize=(7.0, 3.2 * rows), sharex=True, constrained_layout=True,
                                 squeeze=False)
        axes = axes[:, 0]
    else:
        fig, axes = ax.figure, [ax]
    x = ds.parameter.values
    colours = {"up": "#1f77b4", "down": "#d62728"}
    for d in ds.direction.values:
        sub = ds.sel(direction=d)
        xs = np.repeat(x, sub.sizes["sample"])
        axes[0].plot(xs, np.degrees(sub.section_angle.values.ravel()), ".", ms=2, color=colours.get(str(d), "k"),
                     label=f"sweep {d}")
        if impacts and len(axes) > 1:
            xi = np.repeat(x, sub.sizes["impact"])
            axes[1].plot(xi, np.abs(sub.impact_velocity.values.ravel()), ".", ms=2, color=colours.get(str(d), "k"))
    axes[0].set_ylabel("stroboscopic roll angle [deg]")
    axes[0].legend(fontsize=8, markerscale=4)
    if len(axes) > 1:
        axes[1].set_ylabel("impact speed [rad/s]")
    axes[-1].set_xlabel(f"{ds.parameter.attrs['long_name']} [{ds.parameter.attrs['units']}]")
    if title:
        axes[0].set_title(title)
    return fig
