"""Identification of the roll model from tests, each returning a fit result in the style of lmfit.

* :func:`roll_decay` - free decay: release, offset, natural frequency, equivalent damping against amplitude,
  linear / quadratic / cubic / Coulomb parts, then a full simulation fit; ``.model`` is ready to simulate.
* :func:`damping_at` - the equivalent damping at one amplitude, fitted on the half cycles around it.
* :func:`find_release` - where a free decay starts (to predict a repeat run from its own release).
* :func:`restoring_from_capsize`, :func:`restoring_from_gz` - restoring from a capsize angle or a GZ table.
* :func:`wave_components` - frequency, amplitude, phase of the main components of a wave-gauge record;
  ``.excitation()`` gives the :class:`~shiproll.WaveExcitation`.
* :func:`restitution` - the exponential restitution law fitted to impacts; ``.law``, ``.random_law(seed)``.
* :func:`forced` - chosen coefficients fitted between simulated and measured forced roll.
* :func:`compare` - time-domain, peak-envelope, period and spectral errors of a prediction; ``.plot()``.
* :func:`response_curve` - an equivalent 1-DOF model fitted to a resonance response curve (the same function
  as :func:`shiproll.resonance.fit_response_curve`).
* :mod:`shiproll.identify.synthetic` - simulated records with noise and quantisation, for recovery tests.

Every result carries ``params``, ``stderr``, ``covar``, ``correl``, ``chisqr``, ``redchi``, ``aic``, ``bic``,
``success``, ``message`` and ``report()`` (:class:`FitResult`). Angles in rad, times in s.

For developers
--------------
One module a test: :mod:`.decay` (with :mod:`.decay_start`, :mod:`.decay_window`, :mod:`.decay_local`),
:mod:`.forced_roll`, :mod:`.waves`, :mod:`.restoring`, :mod:`.restitution_law`, :mod:`.comparison`; the fit
results in :mod:`.fitresult`; synthetic records for tests and examples in :mod:`.synthetic`; the scenario a
fit writes in :mod:`.scenario_out`. The simulation fits run the compiled engine through :mod:`._simfit`.
"""

import importlib

# names load on first use, so that the command line (``shiproll.cli.identify``) starts quickly
_WHERE = {
    "roll_decay": "decay", "damping_at": "decay_local", "LocalDamping": "decay_local", "find_release": "decay_start", "DecayFit": "decay", "DecayStart": "decay_start", "PARTS": "decay",
    "restoring_from_capsize": "restoring", "restoring_from_gz": "restoring", "RestoringFit": "restoring",
    "wave_components": "waves", "WaveFit": "waves",
    "restitution": "restitution_law", "RestitutionFit": "restitution_law",
    "forced": "forced_roll", "ForcedFit": "forced_roll", "FORCED_PARAMS": "forced_roll",
    "compare": "comparison", "Comparison": "comparison",
    "FitResult": "fitresult",
}
# names that live elsewhere in the package, loaded on first use too: alias -> (module, name there)
_ALIASES = {"response_curve": ("..resonance", "fit_response_curve")}

__all__ = [
    "roll_decay", "damping_at", "find_release", "restoring_from_capsize", "restoring_from_gz", "wave_components",
    "restitution", "forced", "compare", "response_curve",
    "FitResult", "DecayFit", "LocalDamping", "DecayStart", "RestoringFit", "WaveFit", "RestitutionFit", "ForcedFit", "Comparison",
    "PARTS", "FORCED_PARAMS",
]


def __getattr__(name):
    if name == "synthetic":
        return importlib.import_module(".synthetic", __name__)
    if name in _WHERE:
        value = getattr(importlib.import_module(f".{_WHERE[name]}", __name__), name)
        globals()[name] = value
        return value
    if name in _ALIASES:
        module, attr = _ALIASES[name]
        value = getattr(importlib.import_module(module, __name__), attr)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'shiproll.identify' has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(__all__))
