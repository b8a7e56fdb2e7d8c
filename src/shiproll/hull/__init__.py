"""From hull to roll model: hull geometry, hydrostatics, large-angle GZ, BEM radiation, scaling.

>>> from shiproll.hull import Hull
>>> h = Hull.box(length=10.0, beam=4.0, depth=3.0, draught=1.0)
>>> h.n_panels > 0
True

For developers: the geometry lives in ``mesh`` (reading, checks), ``sections`` (station forms, lofting),
``cuts`` (stations of a mesh), ``clipping`` (exact clipped integrals), ``hydrostatics``; potential flow in
``bem`` (Capytaine); viscous roll damping by Ikeda's component method in ``damping``; the roll model in
``rollmodel``; coupled motions in the frequency domain in ``seakeeping``, and Cummins' time-domain model of the
hull (:func:`cummins_model`, for :mod:`shiproll.coupled`) in ``cummins``. The command ``shiproll hull`` is :mod:`shiproll.cli.hull`.
"""

from .hull import Hull
from .scaling import froude_scale
from .sections import Sections

__all__ = ["Hull", "Sections", "froude_scale", "radiation", "convergence_study", "roll_model", "ikeda",
           "ikeda_simplified", "split_damping", "cummins_model", "cummins_section"]


def __getattr__(name):
    # Capytaine and the roll-model builder load on first use
    if name in ("radiation", "convergence_study"):
        from . import bem as _r

        return getattr(_r, name)
    if name == "roll_model":
        from .rollmodel import roll_model

        return roll_model
    if name in ("cummins_model", "cummins_section"):
        from . import cummins as _c

        return getattr(_c, name)
    if name in ("ikeda", "ikeda_simplified", "split_damping"):
        from . import damping as _d

        return getattr(_d, name)
    raise AttributeError(f"module 'shiproll.hull' has no attribute {name!r}")
