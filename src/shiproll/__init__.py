"""shiproll: ship roll dynamics with impacts, sticking, capsize, resonance and identification.

>>> import shiproll as sr
>>> model = sr.RollModel(omega_n=1.0, zeta=0.05)
>>> res = sr.simulate(model, sr.HarmonicMoment(0.1, 1.0), y0=(0.0, 0.0), t_span=(0.0, 10.0))
>>> res.status
0
"""

from .barrier import (
    Barrier,
    ConstantRestitution,
    ExponentialRestitution,
    RandomRestitution,
    RestitutionLaw,
    TabulatedRestitution,
)
from .excitation import (
    ConstantMoment,
    Excitation,
    HarmonicMoment,
    IrregularSea,
    RestoringModulation,
    SumExcitation,
    TabulatedExcitation,
    WaveComponent,
    WaveExcitation,
)
from ._validation import ShiprollWarning
from .model import GZCurve, RollModel
from .result import SimulationResult
from .simulate import simulate

from ._version import __version__

__all__ = [
    "Barrier", "ConstantMoment", "ConstantRestitution", "Excitation", "ExponentialRestitution", "GZCurve",
    "HarmonicMoment", "IrregularSea", "RandomRestitution", "RestitutionLaw", "RestoringModulation", "RollModel",
    "ShiprollWarning", "SimulationResult", "SumExcitation", "TabulatedExcitation", "TabulatedRestitution",
    "WaveComponent", "WaveExcitation", "simulate",
]


def __getattr__(name):
    # submodules with heavier imports load on first use: sr.io, sr.analysis, sr.identify, ...
    import importlib

    if name in ("io", "analysis", "identify", "resonance", "verification", "basins", "tank", "plotting",
                "scenario", "ensemble", "status", "hull", "cli", "parametric", "seaway", "sgisc", "waves", "constants",
                "tank_study", "coupled"):
        return importlib.import_module(f".{name}", __name__)
    raise AttributeError(f"module 'shiproll' has no attribute {name!r}")
