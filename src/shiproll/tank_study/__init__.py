"""The reference tank experiments as a consistency study.

Grace, Ibrahim & Pilipchuk (2011, Part II) measured a ship model rolling in a tank against a one-sided
barrier. This package asks whether the paper's own model explains both of its observations: the free roll
envelopes and the barrier cases. It holds the paper's coefficients fixed (:mod:`.paper`), calibrates only the
excitation level and mean to each free envelope (:mod:`.envelope`), and predicts the barrier cases as outcome
maps over the excitation level computed with the ensemble kernel (:mod:`.maps`), with the uncertainty of each
assumption (:mod:`.bands`) and a qualitative comparison with what the paper reports (:mod:`.study`).

For developers
--------------
:mod:`.paper` holds the paper's coefficients and variants, :mod:`.families` the excitation families and the
readings of ``h``, :mod:`.envelope` the calibration, :mod:`.maps` the outcome maps from the ensemble,
:mod:`.bands` the uncertainty bands, :mod:`.study` the whole study with its report; plots in
:mod:`shiproll.plotting.tank_study`, the command in :mod:`shiproll.cli.tank_study`.
"""

from .paper import paper_model, restoring_shape
from .families import FAMILIES, breaking_ceiling, family_excitation, wave_reading
from .envelope import EnvelopeFit, calibrate, settled_envelope, single_frequency_check
from .maps import outcome_maps, simulated_point
from .study import StudyResult, run_study

__all__ = ["paper_model", "restoring_shape", "FAMILIES", "family_excitation", "wave_reading", "breaking_ceiling",
           "EnvelopeFit", "calibrate", "settled_envelope", "single_frequency_check", "outcome_maps",
           "simulated_point", "StudyResult", "run_study"]
