import math
import shiproll as sr
from shiproll.plotting import simulation as plots

model = sr.RollModel.from_capsize_angle(4.2, math.radians(82), zeta=0.14, quadratic_damping=0.05, coulomb=0.84)
floe = sr.Barrier(math.radians(-10), restitution=0.73)
res = sr.simulate(model, sr.HarmonicMoment(12.0, 4.8), barrier=floe, y0=(0.0, 0.0), t_span=(0.0, 60.0))
plots.phase_portrait(res, skip=30.0, title="the settled orbit (after 30 s)")
