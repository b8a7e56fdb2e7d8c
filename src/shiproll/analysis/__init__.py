"""Analysis of a roll record, measured or simulated.

Spectrum and Morlet scalogram, phase portrait, amplitude-velocity diagram, stroboscopic section, steady
state, and impacts against a barrier found in a measured angle record. Every function takes plain arrays
(times in s, angles in rad) and returns an :class:`xarray.Dataset` (or a small result object) whose
variables carry ``long_name`` and ``units``. Nothing here imports matplotlib.

For developers
--------------
One module a kind of analysis: :mod:`.spectral` (spectrum, scalogram), :mod:`.portraits` (phase portrait,
amplitude-velocity diagram, stroboscopic section), :mod:`.steady` (steady state of a record), :mod:`.impacts`
(impacts found in a measured angle) and :mod:`.wavelet`. They depend on the description layer only; the
Lyapunov exponent is loaded from the ensemble on first use, so a record analysis never compiles the engine.
"""

from .impacts import detect_impacts, impact_map, impacts_per_period
from .portraits import amplitude_velocity, phase_portrait, stroboscopic, velocity
from .spectral import noise_floor, spectrum
from .steady import SteadyState, steady_state
from .wavelet import period_to_scale, record_scales, scale_to_period, scalogram

__all__ = [
    "spectrum",
    "noise_floor",
    "scalogram",
    "record_scales",
    "velocity",
    "scale_to_period",
    "period_to_scale",
    "phase_portrait",
    "amplitude_velocity",
    "stroboscopic",
    "steady_state",
    "SteadyState",
    "detect_impacts",
    "impacts_per_period",
    "impact_map",
    "lyapunov",
]


def __getattr__(name):
    # the Lyapunov exponent needs the compiled ensemble kernels: load them only when asked for
    if name == "lyapunov":
        from ..ensemble.lyapunov import lyapunov

        return lyapunov
    raise AttributeError(f"module 'shiproll.analysis' has no attribute {name!r}")
