"""Plots of coupled motions: every free dof side by side over time, and a coupled HERM sweep against a 1-dof one.

Each function returns the figure and never calls ``show()``. Rotations are drawn in degrees, translations in metres.
"""

from __future__ import annotations

import math

from ._axes import legend_below

__all__ = ["motions", "sweep_motions"]

_ROTATIONS = ("roll", "pitch", "yaw")


def _label(dof: str, degrees: bool) -> str:
    if dof in _ROTATIONS:
        return f"{dof} [{'deg' if degrees else 'rad'}]"
    return f"{dof} [m]"


def motions(result, dofs=None, degrees=True, title=None):
    """The time histories of the free dofs, one panel each over a shared time axis, impacts marked on roll.

    Parameters
    ----------
    result : shiproll.coupled.CoupledResult
    dofs : sequence of str, optional
        The dofs drawn (default all free ones, in the order of ``result.dofs``).
    degrees : bool
        Rotations in degrees (default) or radians.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> import numpy as np
    >>> from shiproll.coupled import CoupledModel, simulate
    >>> from shiproll.plotting.coupled import motions
    >>> m = CoupledModel(("sway", "roll"), mass=np.diag([1e3, 800.0]), added_mass=[[400.0, -50.0], [-50.0, 100.0]],
    ...                  stiffness=np.diag([300.0, 4000.0]), damping=np.diag([50.0, 150.0]), displacement=1e3)
    >>> res = simulate(m, m.roll_moment(100.0, 2.0), t_span=(0.0, 20.0), t_eval=np.linspace(0, 20, 401))
    >>> len(motions(res).axes)
    2
    """
    import matplotlib.pyplot as plt

    dofs = list(result.dofs if dofs is None else dofs)
    unknown = [d for d in dofs if d not in result.dofs]
    if unknown:
        raise ValueError(f"{', '.join(unknown)} not free in this result; draw some of {', '.join(result.dofs)}")
    fig, axs = plt.subplots(len(dofs), 1, sharex=True, figsize=(7.0, 1.2 + 1.3 * len(dofs)), constrained_layout=True,
                            squeeze=False)
    for ax, d in zip(axs[:, 0], dofs):
        k = math.degrees(1.0) if (degrees and d in _ROTATIONS) else 1.0
        ax.plot(result.t, k * result.position(d), lw=0.9, color="C0")
        ax.set_ylabel(_label(d, degrees))
        ax.margins(x=0)
        if d == "roll" and len(result.impacts):
            ax.plot(result.impacts["time"], k * result.impacts["angle"], "v", ms=3.5, color="C3",
                    label=f"impacts ({len(result.impacts)})")
    axs[-1, 0].set_xlabel("time [s]")
    marked = [ax for ax in axs[:, 0] if ax.get_legend_handles_labels()[0]]
    if marked:   # under the lowest panel, never over the motions
        legend_below(axs[-1, 0], ncols=2, handles=marked[0].get_legend_handles_labels()[0],
                     labels=marked[0].get_legend_handles_labels()[1])
    if title:
        axs[0, 0].set_title(title, loc="left", fontsize="medium")
    return fig


def sweep_motions(coupled, single=None, degrees=True, title=None):
    """A HERM sweep of a coupled model: roll's amplitude and phase lag against frequency (beside a 1-dof sweep of the
    same ship when given), and the other dofs' amplitudes.

    Parameters
    ----------
    coupled : xarray.Dataset
        :func:`shiproll.resonance.herm_sweep` of a :class:`shiproll.coupled.CoupledModel` (one direction, one
        moment).
    single : xarray.Dataset, optional
        The sweep of the 1-dof roll model, drawn dashed.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> import numpy as np
    >>> from shiproll.coupled import CoupledModel
    >>> from shiproll.resonance import herm_sweep
    >>> from shiproll.plotting.coupled import sweep_motions
    >>> m = CoupledModel(("sway", "roll"), mass=np.diag([1e3, 800.0]), added_mass=[[400.0, -50.0], [-50.0, 100.0]],
    ...                  stiffness=np.diag([300.0, 4000.0]), damping=np.diag([50.0, 150.0]), displacement=1e3)
    >>> ds = herm_sweep(m, [1.9, 2.1, 2.3], 0.05, direction="up", capsize_angle=False)
    >>> len(sweep_motions(ds).axes)
    3
    """
    import matplotlib.pyplot as plt

    others = [str(v)[: -len("_amplitude")] for v in coupled.data_vars
              if str(v).endswith("_amplitude") and str(v) not in ("roll_amplitude", "moment_amplitude",
                                                                   "roll_peak_amplitude")]
    fig, axs = plt.subplots(2 + len(others), 1, sharex=True, figsize=(6.4, 2.2 + 1.5 * (1 + len(others))),
                            constrained_layout=True)
    k = math.degrees(1.0) if degrees else 1.0
    unit = "deg" if degrees else "rad"
    w = coupled.omega.values
    axs[0].plot(w, k * coupled.roll_amplitude.values, "o-", ms=3, color="C0", label="coupled")
    axs[1].plot(w, coupled.phase_shift.values, "o-", ms=3, color="C0")
    if single is not None:
        axs[0].plot(single.omega.values, k * single.roll_amplitude.values, "s--", ms=3, color="C1",
                    label="roll alone")
        axs[1].plot(single.omega.values, single.phase_shift.values, "s--", ms=3, color="C1")
    axs[0].set_ylabel(f"roll amplitude [{unit}]")
    axs[1].set_ylabel("roll lag [deg]")
    axs[1].axhline(90.0, color="0.6", lw=0.8, ls=":")
    for ax, d in zip(axs[2:], others):
        s = k if (degrees and d in _ROTATIONS) else 1.0
        ax.plot(w, s * coupled[f"{d}_amplitude"].values, "o-", ms=3, color="C2")
        ax.set_ylabel(f"{d} amplitude [{_label(d, degrees).split('[')[1]}")
    axs[-1].set_xlabel("frequency of the roll moment [rad/s]")
    for ax in axs:
        ax.margins(x=0.02)
    if title:
        axs[0].set_title(title, loc="left", fontsize="medium")
    if single is not None:   # the roll curves named under the lowest panel
        handles, labels = axs[0].get_legend_handles_labels()
        legend_below(axs[-1], ncols=2, handles=handles, labels=labels)
    return fig
