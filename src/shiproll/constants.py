"""Physical constants: one value of each, used by every module of the package.

``G = 9.81 m/s^2`` is the acceleration of gravity the IMO stability codes write (IS Code 2008, Part A
2.3; MSC.1/Circ.1627), so the hull's hydrostatics, the criteria and the wave models share it. Every
function that uses gravity takes ``g=`` to use another value (standard gravity is 9.80665 m/s^2).

``KNOT`` is the international knot, one nautical mile (1852 m) per hour, in m/s: speeds enter the API in m/s
and reports print knots through it.

Examples
--------
>>> from shiproll.constants import G, KNOT
>>> G, round(15.5 * KNOT, 4)
(9.81, 7.9739)
"""

G = 9.81  # m/s^2
KNOT = 1852.0 / 3600.0  # m/s
