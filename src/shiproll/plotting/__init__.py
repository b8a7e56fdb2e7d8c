"""Plots for papers, one module per capability, one axes helper (:mod:`._axes`) for all.

Every function takes ``ax=`` (a new figure is made when None) and returns the figure; none calls
``show()``; matplotlib is imported inside the functions. Angles are drawn in degrees unless
``degrees=False``; the data stay in radians.

* :mod:`.simulation` — a simulation result: ``time_history``, ``phase_portrait``;
* :mod:`.records` — measured records and fits: ``overlay``, ``spectrum``, ``scalogram``, ``impacts``, ...;
* :mod:`.resonance` — HERM sweeps: ``response_curve``, ``phase_curves``, ``inertia_curve``, ``traces``;
* :mod:`.basins` — global dynamics: ``basin_map``, ``erosion_curve``, ``bifurcation_diagram``;
* :mod:`.parametric` — parametric roll: ``mathieu_chart`` with the ship's operating points.
* :mod:`.seaway` — seaway statistics: ``exceedance_curve``.
* :mod:`.sgisc` — the stability criteria: ``weather_criterion``, ``sea_states``, ``check1_cases``, ``check2_speeds``;
* :mod:`.hull` — a hull's roll model: ``gz_curve``, ``radiation``, ``damping_components``;
* :mod:`.seakeeping` — coupled seakeeping: ``rao_comparison``, predicted against measured RAOs;
* :mod:`.tank_study` — the tank consistency study: ``outcome_map``, ``band_chart``, ``restoring_shapes``;
* :mod:`.coupled` — coupled motions in the time domain: ``motions`` (every dof over time), ``sweep_motions``
  (a HERM sweep of a coupled model beside the roll-alone one); both draw several panels, so they make their figure.

For developers
--------------
Every figure of the package is drawn here and nowhere else (a test enforces it): a new capability adds one
module with functions that take its results and return a figure, using :mod:`._axes` for the figure, the
angle scaling and the labels. The command line only selects the backend and saves.
"""

from . import basins, coupled, hull, parametric, records, resonance, seakeeping, seaway, sgisc, simulation, tank_study
from .simulation import phase_portrait, time_history

__all__ = ["basins", "coupled", "hull", "parametric", "records", "resonance", "seakeeping", "seaway", "sgisc", "simulation",
           "tank_study", "time_history", "phase_portrait"]
