"""Parametric roll in longitudinal waves.

* :func:`mathieu_chart` (:mod:`~shiproll.parametric.mathieu`): Floquet stability chart of the linearised,
  damped Mathieu equation over ``(omega_e / omega_n, h)``;
* :func:`gz_in_waves` (:mod:`~shiproll.parametric.wave`): GM and GZ of a hull balanced (heave and trim) in a
  longitudinal regular wave, over crest positions and heel angles; the clipping by the wave surface is in
  :mod:`~shiproll.parametric.wave_clip` (compiled in ``_wave_kernels``);
* :func:`encounter_frequency`, :func:`gm_modulation`, :func:`operating_points`
  (:mod:`~shiproll.parametric.encounter`): ``omega - omega^2 U cos(mu) / g``, the GM swing ``h``, the
  ship's points on the chart over speed and heading;
* :func:`risk_over_headings` (:mod:`~shiproll.parametric.risk`): the Floquet growth rate over speed and
  heading, each heading with the wave length it shows along the ship;
* :func:`simulate_parametric` (:mod:`~shiproll.parametric.nonlinear`): the nonlinear roll with the restoring
  of the hull in the wave (:class:`WaveRestoring`, :mod:`~shiproll.parametric.restoring`), steady amplitude,
  integrated by the compiled engine;
* :func:`wave_modulation` (:mod:`~shiproll.parametric.modulation`): that restoring as the engine takes it, a
  :class:`~shiproll.RollModel` with the restoring averaged over the wave plus a
  :class:`~shiproll.RestoringModulation` at the encounter frequency (for ``sr.simulate`` and ``sr.ensemble``).

For developers: the monodromy matrices are compiled in ``_floquet``.
"""

from .mathieu import floquet_multipliers, mathieu_chart
from .wave import gz_in_waves
from .encounter import encounter_frequency, gm_modulation, operating_points, wave_frequency
from .nonlinear import simulate_parametric
from .risk import risk_over_headings
from .restoring import WaveRestoring
from .modulation import wave_modulation

__all__ = ["WaveRestoring", "encounter_frequency", "floquet_multipliers", "gm_modulation", "gz_in_waves", "mathieu_chart",
           "operating_points", "risk_over_headings", "simulate_parametric", "wave_frequency",
           "wave_modulation"]
