"""Physical constants: one value of each, used by every module of the package.

``G = 9.81 m/s^2`` is the acceleration of gravity the IMO stability codes write (IS Code 2008, Part A
2.3; MSC.1/Circ.1627), so the hull's hydrostatics, the criteria and the wave models share it. Every
function that uses gravity takes ``g=`` to use another value (standard gravity is 9.80665 m/s^2).

``KNOT`` is the international knot, one nautical mile (1852 m) per hour, in m/s: speeds enter the API in m/s
and reports print knots through it.

Words used with one meaning across :mod:`shiproll.hull`, :mod:`shiproll.seaway`, :mod:`shiproll.sgisc` and
:mod:`shiproll.parametric`:

* ``OG = KG - d`` [m], the height of G above the waterline (``d`` the draught): positive when G is above the
  waterline, negative below it, as the weather criterion writes it (IS Code 2008, Part A 2.3). Ikeda's damping
  formulas are written in the depth of G below the waterline, ``d - KG = -OG``, which they call ``g_depth``.
* A wave's height ``H`` and its amplitude ``a = H / 2`` [m]: ``wave_height`` where the criteria give heights
  (the parametric-roll checks), ``wave_amplitude`` (or ``amplitude`` on a wave object) where the motion is
  driven by one wave; the name says which.
* Rates of events carry their unit in their ``units`` attribute: ``event_rate`` of the seaway statistics in 1/s
  (it multiplies an exposure in seconds), ``impact_rate`` of barrier impacts in 1/h, as the reports print them.

Examples
--------
>>> from shiproll.constants import G, KNOT
>>> G, round(15.5 * KNOT, 4)
(9.81, 7.9739)
"""

G = 9.81  # m/s^2
KNOT = 1852.0 / 3600.0  # m/s
