import math
import shiproll as sr
from shiproll.plotting import simulation as plots

model = sr.RollModel.from_capsize_angle(4.2, math.radians(82), zeta=0.14, quadratic_damping=0.05, coulomb=0.84)
floe = sr.Barrier(math.radians(-10), restitution=0.5)
wind_and_wave = sr.SumExcitation([sr.ConstantMoment(-4.0), sr.HarmonicMoment(2.0, 1.5)])
res = sr.simulate(model, wind_and_wave, barrier=floe, y0=(0.0, 0.0), t_span=(0.0, 20.0))
stuck = sum(float(s["end"] - s["start"]) for s in res.sticks)
plots.time_history(res, title=f"{len(res.impacts)} impacts, stuck {stuck:.1f} s of 20 s")
