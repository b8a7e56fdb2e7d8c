"""Plots of coupled seakeeping (:mod:`shiproll.hull.seakeeping`): predicted against measured roll RAOs.

matplotlib is imported inside the functions; phases are drawn in degrees, the data stay in radians.
"""

from __future__ import annotations

import math

import numpy as np

from ._axes import angle_scale

__all__ = ["rao_comparison"]

_MARKERS = (("o", "C3"), ("D", "none"), ("s", "none"), ("^", "none"))


def _wrapped(phase, half):
    """Phases wrapped to (-half, half] (``half`` 180 for degrees, pi for radians)."""
    p = np.asarray(phase, float)
    return half - np.mod(half - p, 2 * half)


def _broken(phase, half):
    """The phase curve with NaN where it wraps from +half to -half (no vertical strokes there)."""
    p = np.array(phase, float)
    p[1:][np.abs(np.diff(p)) > half] = np.nan
    return p


def rao_comparison(predicted, measured, *, transient_band=None, uncertainty=0.10, degrees=True, ax=None,
                   title=None):
    """Roll RAO per wave slope and roll phase, predicted (lines) against measured (points), one column a case.

    Parameters
    ----------
    predicted : mapping of str to xarray.Dataset
        Per case (the column title), a result of :func:`shiproll.hull.seakeeping.solve_motions` over
        ``omega``: its ``roll_rao_per_slope`` and the roll's ``rao_phase`` (first heading) are drawn.
    measured : mapping of str to mapping
        Per case (the same keys), arrays ``omega`` [rad/s], ``rao`` [rad/rad] and ``phase`` [rad] (the cos
        convention of ``rao_phase``: response ``cos(omega t + phase)`` for the wave elevation ``cos(omega t)``
        at the centre); optionally ``group``, one legend label per point (each group its own marker, the
        first filled: e.g. the wave height, or "doubtful").
    transient_band : (float, float), optional
        Frequencies [rad/s] where the measured values are transient (shaded).
    uncertainty : float
        Relative systematic uncertainty of the measured amplitudes, drawn as error bars (0 for none).
    degrees : bool
        Phases in degrees (else radians).
    ax : array of matplotlib Axes, optional
        Shape (2, number of cases): amplitudes on the first row, phases on the second.
    title : str, optional

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> import numpy as np, xarray as xr
    >>> w = np.linspace(3.0, 9.0, 30)
    >>> x = 1.0 / (1.0 - (w / 5.0) ** 2 - 0.1j * w / 5.0)
    >>> ds = xr.Dataset({"roll_rao_per_slope": (("omega", "wave_heading"), np.abs(x)[:, None]),
    ...                  "rao_phase": (("omega", "wave_heading", "dof"), -np.angle(x)[:, None, None])},
    ...                 coords={"omega": w, "dof": ["roll"]})
    >>> fig = rao_comparison({"case": ds}, {"case": {"omega": [4.0, 7.0], "rao": [2.5, 1.0], "phase": [-0.3, -2.9]}},
    ...                      transient_band=(4.8, 5.2))
    >>> len(fig.axes)
    2
    """
    import matplotlib.pyplot as plt

    cases = list(predicted)
    missing = [c for c in cases if c not in measured]
    if missing:
        raise ValueError(f"measured has no values for {', '.join(missing)}; give one entry per predicted case")
    k, unit = angle_scale(degrees)
    half = 180.0 if degrees else math.pi
    if ax is None:
        fig, axes = plt.subplots(2, len(cases), figsize=(3.5 * len(cases) + 0.4, 5.2), sharex="col",
                                 constrained_layout=True, squeeze=False)
    else:
        axes = np.asarray(ax).reshape(2, len(cases))
        fig = axes[0, 0].figure
    # one marker per group over all cases, so that one legend under the panels serves every column
    order = list(dict.fromkeys(g for c in cases for g in measured[c].get("group", ["measured"] *
                                                                        len(measured[c]["omega"]))))
    for j, case in enumerate(cases):
        ds, meas = predicted[case], measured[case]
        amp_ax, ph_ax = axes[0, j], axes[1, j]
        w = ds["omega"].values
        rao = ds["roll_rao_per_slope"].values.reshape(w.size, -1)[:, 0]
        ph = ds["rao_phase"].sel(dof="roll").values.reshape(w.size, -1)[:, 0]
        amp_ax.plot(w, rao, "-", color="C0", lw=1.3, label="predicted")
        ph_ax.plot(w, _broken(_wrapped(k * ph, half), half), "-", color="C0", lw=1.3)
        mw = np.asarray(meas["omega"], float)
        mr = np.asarray(meas["rao"], float)
        mp = _wrapped(k * np.asarray(meas["phase"], float), half)
        groups = list(meas.get("group", ["measured"] * mw.size))
        for g in dict.fromkeys(groups):
            sel = np.array([x == g for x in groups])
            marker, face = _MARKERS[order.index(g) % len(_MARKERS)]
            err = uncertainty * mr[sel] if uncertainty else None
            amp_ax.errorbar(mw[sel], mr[sel], yerr=err, fmt=marker, ms=4.5, color="C3", mfc=face, capsize=2,
                            lw=0.8, label=g)
            ph_ax.plot(mw[sel], mp[sel], marker, ms=4.5, color="C3", mfc=face)
        if uncertainty:
            amp_ax.plot([], [], " ", label=f"bars: +-{100 * uncertainty:.0f} % systematic")
        if transient_band is not None:
            for ax in (amp_ax, ph_ax):
                ax.axvspan(*transient_band, color="0.85", lw=0, zorder=0)
            amp_ax.fill_between([], [], color="0.85", label="transient in the flume")
        amp_ax.set_yscale("log")
        amp_ax.set_title(case, fontsize="medium")
        amp_ax.set_ylabel("roll / wave slope [rad/rad]")
        ph_ax.set_ylabel(f"roll phase [{unit}]")
        ph_ax.set_xlabel("wave frequency [rad/s]")
        ph_ax.set_ylim(-half, half)
        if degrees:
            ph_ax.set_yticks([-180, -90, 0, 90, 180])
        for ax in (amp_ax, ph_ax):
            ax.grid(True, lw=0.3, alpha=0.6)
    handles = {}
    for a in axes[0]:
        for h, lab in zip(*a.get_legend_handles_labels()):
            handles.setdefault(lab, h)
    fig.legend(handles.values(), handles.keys(), loc="outside lower center", ncols=min(len(handles), 3),
               fontsize="small", frameon=False)  # under the panels, over no point
    if title:
        fig.suptitle(title, fontsize="medium")
    return fig
