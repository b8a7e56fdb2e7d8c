"""Resonance under a harmonic roll moment: the HERM technique of numerical and physical tanks.

Two layers:

* signal primitives that work on any record, simulated or measured (:mod:`shiproll.resonance.harmonic`):
  fundamental-harmonic fits, phase shift and phase difference [deg], peak lags, total inertia at roll peaks,
  work per cycle and equivalent damping;
* external records (:mod:`shiproll.resonance.records`): :func:`herm_record` and :func:`read_herm_csv` report
  those quantities over the last N cycles of CFD or tank output as an ``xarray.Dataset``.

Sweeps and identification that run the simulator build on these:

* :func:`herm_sweep` (:mod:`~shiproll.resonance.sweep`): each frequency run to steady state with the compiled
  engine, up and down with the state carried over, one ``xarray.Dataset``; :func:`backbone` and
  :func:`hysteresis` (:mod:`~shiproll.resonance.branches`) for the branches of a nonlinear response;
* :func:`fit_response_curve`, :func:`fit_damping`, :func:`response_amplitude`
  (:mod:`~shiproll.resonance.identify`): an equivalent 1-DOF model from a response curve, damping from sweeps;
* :func:`harmonic_balance`, :func:`balance_moment`, :func:`one_term_moment` (:mod:`~shiproll.resonance.balance`):
  the steady periodic roll under a harmonic moment without time integration (multi-harmonic balance), an
  independent check of the simulated steady state;
* :func:`integrator_order_study` (:mod:`~shiproll.resonance.convergence`): Stern time-step study of the
  package's own integrator;
* plots in :mod:`shiproll.plotting.resonance` (matplotlib imported there, inside the functions).

For developers
--------------
:mod:`.harmonic` holds the signal primitives, :mod:`.sweep` and :mod:`._steady` the sweep on the package's own
model, :mod:`.branches` hysteresis and the backbone, :mod:`.balance` the harmonic balance, :mod:`.records` and
:mod:`.identify` the records of other solvers and tanks, :mod:`.convergence` the time-step study.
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
from .balance import BalanceSolution, balance_moment, harmonic_balance, one_term_moment
from .branches import backbone, hysteresis
from .convergence import integrator_order_study
from .identify import DampingFit, ResponseCurveFit, fit_damping, fit_response_curve, response_amplitude
from .sweep import herm_sweep

__all__ = [
    "BalanceSolution",
    "DampingFit",
    "Fundamental",
    "PeakInertia",
    "ResponseCurveFit",
    "backbone",
    "balance_moment",
    "dominant_omega",
    "equivalent_damping",
    "fit_damping",
    "fit_response_curve",
    "fundamental",
    "harmonic_balance",
    "herm_record",
    "herm_sweep",
    "hysteresis",
    "inertia_at_peaks",
    "integrator_order_study",
    "one_term_moment",
    "peak_lag",
    "peaks",
    "phase_difference",
    "phase_shift",
    "read_herm_csv",
    "response_amplitude",
    "work_per_cycle",
]
