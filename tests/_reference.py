"""An independent reference: scipy's solve_ivp with a terminal barrier event and restarts.

Only for tests and benchmarks. It knows nothing of the engine: the right-hand side is written out
here again from SPEC 3, friction excluded (a plain sign() would be wrong there, see SPEC 3).
"""

import math

import numpy as np
from scipy.integrate import solve_ivp


def roll_rhs(model, excitation):
    c1, a, b3 = model.linear_damping, model.quadratic_damping, model.cubic_damping
    coeffs = model.polynomial()
    harm = excitation.harmonics(model) if excitation is not None else np.zeros((0, 3))
    amp, om, ph = harm[:, 0], harm[:, 1], harm[:, 2]

    def rhs(t, y):
        phi, v = y
        xi = float(np.sum(amp * np.sin(om * t + ph)))
        g = np.polynomial.polynomial.polyval(phi, coeffs)
        return [v, xi - g - c1 * v - a * v * abs(v) - b3 * v**3]

    return rhs


def solve_with_barrier(model, excitation, barrier, y0, t_span, method="DOP853", rtol=1e-12, atol=1e-14,
                       max_impacts=100_000):
    """Event-and-restart loop; returns (sol pieces, impacts [(t, v_before, v_after)])."""
    rhs = roll_rhs(model, excitation)
    pieces, impacts = [], []
    t0, y = t_span[0], np.array(y0, dtype=float)
    events = []
    if barrier is not None:
        phib, e = barrier.angle, barrier.restitution.e

        def hit(t, y):
            return y[0] - phib

        hit.terminal = True
        hit.direction = -1
        events = [hit]
    while t0 < t_span[1] and len(impacts) < max_impacts:
        sol = solve_ivp(rhs, (t0, t_span[1]), y, method=method, rtol=rtol, atol=atol, events=events,
                        dense_output=True)
        pieces.append(sol)
        if sol.status != 1:
            break
        te, ye = sol.t_events[0][0], sol.y_events[0][0]
        vplus = -e * ye[1]
        impacts.append((te, ye[1], vplus))
        t0, y = te, np.array([phib, vplus])
        if abs(vplus) < 1e-9:
            break
    return pieces, np.array(impacts).reshape(-1, 3)


def evaluate(pieces, t):
    """Piecewise dense output at times t."""
    out = np.full((2, len(t)), math.nan)
    for sol in pieces:
        lo, hi = sol.t[0], sol.t[-1]
        m = (t >= lo) & (t <= hi)
        if m.any():
            out[:, m] = sol.sol(t[m])
    return out
