"""Plots of a hull's roll model (:func:`shiproll.hull.roll_model`): GZ, the BEM's A44, B44 and |F4| against
frequency, and Ikeda's damping components against amplitude. Each returns the figure; matplotlib is imported
inside the functions.
"""

from __future__ import annotations

import numpy as np

from ._axes import axes

__all__ = ["damping_components", "gz_curve", "radiation"]


def gz_curve(result, ax=None, title=None):
    """GZ [m] against heel [deg] at constant displacement.

    Parameters
    ----------
    result : HullRollModel
        From :func:`shiproll.hull.roll_model` (its ``gz`` table is drawn).
    ax : matplotlib Axes, optional
    title : str, optional

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, ax = axes(ax, (6.4, 3.8))
    gz = result.gz
    ax.plot(np.degrees(gz.heel_angle), gz.gz, "k-")
    ax.axhline(0, color="0.6", lw=0.8)
    ax.set_xlabel("heel angle [deg]")
    ax.set_ylabel("GZ [m]")
    ax.set_title(f"{title}: GZ at constant displacement" if title else "GZ at constant displacement")
    return fig


def radiation(bem, omega_n=None, title=None):
    """A44, B44 and |F4| (beam seas) against frequency, one panel each, the natural frequency marked.

    Parameters
    ----------
    bem : xarray.Dataset
        From :func:`shiproll.hull.radiation`.
    omega_n : float, optional
        Natural roll frequency [rad/s], drawn as a labelled dashed line.
    title : str, optional

    Returns
    -------
    matplotlib.figure.Figure
    """
    import matplotlib.pyplot as plt

    fig, panels = plt.subplots(3, 1, figsize=(6.4, 7.2), sharex=True, constrained_layout=True)
    w = bem.omega.values
    rows = (("added_inertia", "A44 [kg m^2]"), ("radiation_damping", "B44 [N m s]"),
            ("excitation_moment_amplitude", "|F4| [N m/m]"))
    for ax, (name, label) in zip(panels, rows):
        y = bem[name].values
        ax.plot(w, y if y.ndim == 1 else y[:, 0], "o-", ms=3, label=label.split(" [")[0])
        if omega_n is not None:
            ax.axvline(omega_n, color="0.5", ls="--", lw=0.8, label=f"omega_n = {omega_n:.4g} rad/s")
        ax.set_ylabel(label)
        ax.ticklabel_format(axis="y", style="sci", scilimits=(-3, 4), useOffset=False)
    panels[0].legend(fontsize="small", frameon=False)
    panels[-1].set_xlabel("omega [rad/s]")
    fig.suptitle(f"{title}: roll radiation and beam-sea excitation about G" if title
                 else "roll radiation and beam-sea excitation about G", fontsize="medium")
    return fig


def damping_components(result, ax=None, title=None):
    """Ikeda's equivalent linear damping components [N m s] stacked against roll amplitude [deg].

    Components that are zero at every amplitude (no bilge keels, no speed) are left out of the stack and
    named in the title instead of the legend.

    Parameters
    ----------
    result : HullRollModel
        From :func:`shiproll.hull.roll_model` with ``damping="ikeda"`` (its ``damping`` dataset).
    ax : matplotlib Axes, optional
    title : str, optional

    Returns
    -------
    matplotlib.figure.Figure
    """
    comp = result.damping
    if comp is None:
        raise ValueError("the roll model has no Ikeda components (damping='bem'); build it with damping='ikeda'")
    fig, ax = axes(ax, (6.4, 3.8))
    amp = np.degrees(result.amplitude)
    names = [n for n in ("friction", "eddy", "lift", "wave", "bilge_keel") if n in comp]
    values = {n: np.broadcast_to(np.asarray(comp[n], float), amp.shape) for n in names}
    shown = [n for n in names if np.any(values[n] != 0.0)]
    zero = [n for n in names if n not in shown]
    ax.stackplot(amp, *[values[n] for n in shown], labels=shown)
    ax.set_xlabel("roll amplitude [deg]")
    ax.set_ylabel("equivalent B44 [N m s]")
    ax.ticklabel_format(axis="y", style="sci", scilimits=(-3, 4), useOffset=False)
    head = f"{title}: Ikeda's components" if title else "Ikeda's components"
    ax.set_title(head + (f" (zero: {', '.join(zero)})" if zero else ""), fontsize="medium")
    ax.legend(loc="upper left", fontsize="small", frameon=False)
    return fig
