"""Resonance under a harmonic roll moment: the HERM technique of numerical and physical tanks (SPEC section 9).

Two layers:

* signal primitives that work on any record, simulated or measured (:mod:`shiproll.resonance.harmonic`):
  fundamental-harmonic fits, phase shift and phase difference [deg], peak lags, total inertia at roll peaks,
  work per cycle and equivalent damping;
* external records (:mod:`shiproll.resonance.records`): :func:`herm_record` and :func:`read_herm_csv` report
  those quantities over the last N cycles of CFD or tank output as an ``xarray.Dataset``.

Frequency sweeps that run the simulator (``herm_sweep``) build on these and live in their own module.
"""

from .harmonic import (
    Fundamental,
    PeakInertia,
    equivalent_damping,
    fundamental,
    inertia_at_peaks,
    peak_lag,
    peaks,
    phase_difference,
    phase_shift,
    work_per_cycle,
)
from .records import dominant_omega, herm_record, read_herm_csv

# --- sweeps that run the simulator -----------------------------------------------------------------------
# herm_sweep(model, omegas, moment, direction="both", cycles=4) -> Dataset over omega (SPEC section 12) is
# added here by the lead, e.g. ``from .sweep import herm_sweep``, and appended to __all__ below.

__all__ = [
    "Fundamental",
    "PeakInertia",
    "dominant_omega",
    "equivalent_damping",
    "fundamental",
    "herm_record",
    "inertia_at_peaks",
    "peak_lag",
    "peaks",
    "phase_difference",
    "phase_shift",
    "read_herm_csv",
    "work_per_cycle",
]
