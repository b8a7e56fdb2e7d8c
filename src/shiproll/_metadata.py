"""One table of variable metadata: every returned variable gets its ``long_name`` and ``units`` here.

Add a row when a new output variable appears; :func:`attrs` looks names up and refuses unknown ones,
so a variable without units cannot leave the package by accident.
"""

from __future__ import annotations

VARIABLES: dict[str, tuple[str, str]] = {
    # time histories
    "time": ("time", "s"),
    "roll_angle": ("roll angle, positive to starboard", "rad"),
    "roll_velocity": ("roll angular velocity", "rad/s"),
    "roll_acceleration": ("roll angular acceleration", "rad/s^2"),
    "excitation": ("roll excitation moment per unit total inertia", "rad/s^2"),
    "restoring": ("restoring moment per unit total inertia", "rad/s^2"),
    "moment": ("roll moment", "N m"),
    "wave_elevation": ("wave elevation", "m"),
    # impacts
    "impact": ("impact number", "1"),
    "impact_time": ("time of impact", "s"),
    "impact_angle": ("roll angle at impact", "rad"),
    "velocity_before": ("roll velocity just before impact", "rad/s"),
    "velocity_after": ("roll velocity just after impact", "rad/s"),
    "restitution": ("coefficient of restitution", "1"),
    # stick intervals
    "stick": ("stick interval number", "1"),
    "stick_start": ("start of stick interval", "s"),
    "stick_end": ("end of stick interval", "s"),
    "stick_angle": ("roll angle held while stuck", "rad"),
    "stick_kind": ("what holds the ship: friction or barrier", ""),
    # spectra and wavelets
    "omega": ("angular frequency", "rad/s"),
    "freq_hz": ("frequency", "Hz"),
    "amplitude": ("one-sided amplitude spectrum", "same as signal"),
    "scale": ("wavelet scale", "1"),
    "magnitude": ("wavelet coefficient magnitude", "same as signal"),
    "pseudo_frequency": ("wavelet pseudo-frequency", "Hz"),
    "pseudo_period": ("wavelet pseudo-period", "s"),
    "peak": ("spectral peak number, largest first", "1"),
    "peak_omega": ("angular frequency of the spectral peak", "rad/s"),
    "peak_freq_hz": ("frequency of the spectral peak", "Hz"),
    "peak_amplitude": ("amplitude of the spectral peak", "same as signal"),
    "coefficient": ("wavelet coefficient", "same as signal"),
    # portraits, sections and steady state (shiproll.analysis)
    "half_cycle": ("half-cycle number", "1"),
    "half_cycle_side": ("side of the half cycle: +1 above the centre, -1 below", "1"),
    "roll_amplitude": ("roll amplitude", "rad"),
    "amplitude_time": ("time of the largest excursion in the half cycle", "s"),
    "peak_velocity": ("largest roll velocity magnitude in the half cycle", "rad/s"),
    "section": ("stroboscopic sample number", "1"),
    "section_time": ("time of the stroboscopic sample", "s"),
    "cycle": ("cycle number", "1"),
    "cycle_start": ("start time of the cycle", "s"),
    "cycle_amplitude": ("half the peak-to-peak excursion over the cycle", "same as signal"),
    "cycle_mean": ("mean of the signal over the cycle", "same as signal"),
    "impact_sample": ("index of the record sample nearest the impact", "1"),
    "impact_phase": ("forcing phase at impact, in [0, 2 pi)", "rad"),
    "impact_count": ("number of impacts in the forcing period", "1"),
    "impacts_per_period": ("mean number of impacts per forcing period", "1"),
    # resonance, HERM (shiproll.resonance); roll_amplitude above is reused for the fundamental amplitude
    "roll_mean": ("mean roll angle", "rad"),
    "moment_amplitude": ("roll moment amplitude of the fundamental harmonic", "N m"),
    "phase_shift": ("phase shift, lag of roll behind moment (fundamental fit)", "deg"),
    "phase_shift_peaks": ("phase shift, lag of roll peaks behind moment peaks", "deg"),
    "phase_difference": ("phase difference, lag of roll acceleration behind roll (fundamental fit)", "deg"),
    "phase_difference_peaks": ("phase difference, lag of acceleration peaks behind roll peaks", "deg"),
    "total_inertia": ("total roll inertia (mass + added) at roll peaks", "kg m^2"),
    "work_per_cycle": ("work of the roll moment per forcing cycle", "J"),
    "equivalent_damping": ("linear equivalent roll damping", "N m s"),
}


def attrs(name: str) -> dict[str, str]:
    """Return ``{"long_name": ..., "units": ...}`` for a variable of the package.

    Parameters
    ----------
    name : str
        Variable name as it appears in returned datasets, e.g. ``"roll_angle"``.

    Examples
    --------
    >>> attrs("roll_angle")["units"]
    'rad'
    """
    try:
        long_name, units = VARIABLES[name]
    except KeyError:
        raise KeyError(
            f"variable {name!r} has no metadata; add it to shiproll._metadata.VARIABLES"
        ) from None
    return {"long_name": long_name, "units": units}
