"""Coupled motions in the time domain: Cummins' equations with nonlinear roll, the barrier and dry friction.

A :class:`CoupledModel` holds the free dofs' inertia (mass and added mass at infinite frequency), stiffness, linear
dampers, the radiation memory as a fitted state-space system (:class:`Memory`, :mod:`shiproll.coupled.memory`) and
roll's own nonlinear terms (the large-angle GZ curve, Ikeda's viscous damping, dry friction).
:func:`shiproll.hull.cummins_model` builds one from a hull and its loading condition; :func:`simulate` runs it with
wave forces and roll moments (:class:`HarmonicForces`) and a barrier on roll.

For developers
--------------
``memory`` fits kernels (numerics only), ``model`` describes the system and its forces, ``simulate`` packs it for
the compiled integrator :mod:`shiproll.engine.coupled`, which calls the engine's roll physics and contact rules.
"""

from .memory import KernelFit, fit_kernel, infinite_frequency_added_mass, retardation_kernel
from .model import DOFS, CoupledModel, HarmonicForces, Memory
from .simulate import CoupledResult, simulate

__all__ = ["DOFS", "CoupledModel", "CoupledResult", "HarmonicForces", "KernelFit", "Memory", "fit_kernel",
           "infinite_frequency_added_mass", "retardation_kernel", "simulate"]
