"""Second-generation intact stability criteria: parametric roll, levels 1 and 2.

The interim guidelines (MSC.1/Circ.1627, explanatory notes MSC.1/Circ.1652) define the procedures; their
formulas, constants and tables were not found in the sources available when this was written
(:mod:`~shiproll.sgisc.guideline` lists what was and what was not), so the package holds none of their values:
the user supplies them once, each with its source, in a TOML file (:class:`Standard`, ``Standard.from_toml``;
the empty template at :func:`template_path`) or as arguments, and a report names the values that were missing
in one line. Where the guideline's rule itself was not found the report says which rule the package used.

* :func:`parametric_level1` (:mod:`~shiproll.sgisc.parametric_level1`): ``Delta GM1 / GM_C`` from the GM of the
  hull balanced in a wave as long as the ship, against ``R_PR``;
* :func:`parametric_level2_check1` (:mod:`~shiproll.sgisc.parametric_level2`): ``C1 = sum W_i C_i`` over a
  :class:`WaveCases` table, ``C_i`` from the Floquet stability of each case over speed and heading
  (:mod:`~shiproll.sgisc.mathieu_case`), against ``R_PR0``;
* :func:`parametric_level2_check2` (:mod:`~shiproll.sgisc.parametric_check2`): ``C2 = sum W_i C_i``, ``C_i``
  from the steady roll of the nonlinear equation with the hull's GZ in the wave against a roll limit,
  against ``R_PR1``;
* :func:`assess_parametric_roll` (:mod:`~shiproll.sgisc.assess`): level 1, then level 2 check 1 where level 1
  does not clear the ship, as one :class:`Assessment` with ``report()``;
* :func:`weather_criterion` (:mod:`~shiproll.sgisc.weather`): the IS Code severe wind and rolling criterion,
  area ``b`` against area ``a`` on the hull's GZ curve; :func:`dead_ship_level1` runs it in place of the
  guideline's dead-ship level 1, which was not found;
* :func:`dead_ship_level2` (:mod:`~shiproll.sgisc.dead_ship_level2`): ``C = sum W_i C_S,i`` over a scatter
  diagram from :func:`shiproll.seaway.assess`, with its bounds, against ``R_DS0``;
  :func:`dead_ship_roll_model` makes the roll model of a hull for it;
* :func:`assess_dead_ship`: level 1, then level 2 where level 1 does not clear the ship;
* results: :class:`CriterionResult` (:mod:`~shiproll.sgisc.result`), each with an xarray ``dataset``,
  its ``steps``, ``not_found`` lines and the verdict.

Where the guidelines' own items were not found, the IS Code weather criterion stands in for dead-ship level 1
and the seaway statistics of :mod:`shiproll.seaway` give dead-ship level 2.

For developers
--------------
One module a level: :mod:`.parametric_level1`, :mod:`.parametric_level2` (check 1), :mod:`.parametric_check2`,
:mod:`.weather` (dead ship level 1, the IS Code weather criterion), :mod:`.dead_ship_level2`; :mod:`.assess`
runs them in order. The Mathieu chart of a wave case is :mod:`.mathieu_case`, on the encounter step of
:mod:`shiproll.parametric.encounter`; the standard the user supplies is :mod:`.standard`, what the sources gave
:mod:`.guideline`, a result and its outcome words :mod:`.result`, the wave cases :mod:`.wave_cases`.
"""

from .guideline import FOUND, NOT_FOUND
from .wave_cases import WaveCases
from .result import Assessment, CriterionResult
from .parametric_level1 import parametric_level1
from .parametric_level2 import parametric_level2_check1
from .parametric_check2 import parametric_level2_check2
from .weather import dead_ship_level1, weather_criterion
from .dead_ship_level2 import dead_ship_level2, dead_ship_roll_model
from .assess import assess_dead_ship, assess_parametric_roll
from .standard import Standard, template_path

__all__ = ["Assessment", "CriterionResult", "FOUND", "NOT_FOUND", "Standard", "template_path", "WaveCases", "assess_dead_ship",
           "assess_parametric_roll", "dead_ship_level1", "dead_ship_level2", "dead_ship_roll_model",
           "parametric_level1", "parametric_level2_check1", "parametric_level2_check2", "weather_criterion"]
