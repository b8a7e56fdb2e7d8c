"""Viscous roll damping by Ikeda's component method.

``ikeda(hull, omega, phi_a, kg=...)`` returns the equivalent linear roll damping ``B44`` [N m s] and its
components (friction, eddy making, lift, wave, bilge keels) over the roll amplitude; ``ikeda_simplified`` is
the regression of Kawahara, Maekawa & Ikeda (2009); ``split_damping`` separates ``B1`` and ``B2``.

Conventions: radians, SI units; ``OG = KG - d`` is the height of G above the waterline, as
:mod:`shiproll.constants` defines it; Ikeda's formulas are written in the depth of G below it,
``g_depth = d - KG = -OG``, the sign each published formula needs applied in its module.

For developers
--------------
One module a component: :mod:`.friction`, :mod:`.eddy` (with the cylinder data of :mod:`.cylinders`),
:mod:`.lift`, :mod:`.wave` and :mod:`.wave_strip`, :mod:`.bilge_keel`; :mod:`.method` sums them over the
hull's sections (:mod:`.sections`, the hull's own stations), :mod:`.simplified` is the regression.
"""

from ..sections import Sections, read_sections
from .bilge_keel import BilgeKeels
from .cylinders import CYLINDER_FIT, cylinder_table, fit_cylinder_variant, read_cylinders
from .eddy import IKEDA_1978, EddyVariant, eddy_coefficient
from .method import ikeda, ikeda_simplified, split_damping
from .sections import lewis_coefficients

__all__ = [
    "BilgeKeels", "CYLINDER_FIT", "EddyVariant", "IKEDA_1978", "Sections", "cylinder_table", "eddy_coefficient",
    "fit_cylinder_variant", "ikeda", "ikeda_simplified", "lewis_coefficients", "read_cylinders", "read_sections",
    "split_damping",
]
