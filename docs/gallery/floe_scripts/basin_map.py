import math
import shiproll as sr
from shiproll.plotting import basins as plots

model = sr.RollModel.from_capsize_angle(4.2, math.radians(82), zeta=0.14, quadratic_damping=0.05, coulomb=0.84)
floe = sr.Barrier(math.radians(-10), restitution=0.73)
ds = sr.basins.compute(model, sr.HarmonicMoment(12.0, 4.8), floe, phi=(math.radians(-10), math.radians(80), 48),
                       dphi=(-6.0, 6.0, 48), periods=30)
plots.basin_map(ds, title="starts that settle on the impacting orbit")
