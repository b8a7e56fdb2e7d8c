"""What people write today: solve_ivp with terminal events and restarts, for the benchmarks only.

Handles the barrier (impact law at a terminal event), dry friction (a terminal event at phi' = 0
that flips the branch or starts a stick, and a release event while stuck) and capsize. It is written
independently of the engine from the equation of motion and the impact law.
"""

import math

import numpy as np
from scipy.integrate import solve_ivp


def run(model, excitation, barrier, y0, t_span, rtol, atol, method="RK45"):
    c1, a, b3, mf = model.linear_damping, model.quadratic_damping, model.cubic_damping, model.coulomb
    coeffs = model.polynomial()
    harm = excitation.harmonics(model)
    amp, om, ph = harm[:, 0], harm[:, 1], harm[:, 2]
    phib, e = barrier.angle, barrier.restitution.e
    cap = model.vanishing_angle

    def xi(t):
        return float(np.sum(amp * np.sin(om * t + ph)))

    def G(phi):
        return np.polynomial.polynomial.polyval(phi, coeffs)

    def flight(s):
        def rhs(t, y):
            return [y[1], xi(t) - G(y[0]) - c1 * y[1] - a * s * y[1] ** 2 - b3 * y[1] ** 3 - mf * s]
        return rhs

    def hit(t, y):
        return y[0] - phib
    hit.terminal, hit.direction = True, -1

    def capsize(t, y):
        return y[0] - cap
    capsize.terminal, capsize.direction = True, 1

    def turn(t, y):
        return y[1]
    turn.terminal = True

    t, y = t_span[0], np.array(y0, float)
    s = 1.0 if y[1] >= 0 else -1.0
    n_impacts = 0
    nfev = 0
    while t < t_span[1]:
        turn.direction = -s
        sol = solve_ivp(flight(s), (t, t_span[1]), y, method=method, rtol=rtol, atol=atol,
                        events=[hit, turn, capsize])
        nfev += sol.nfev
        if sol.status != 1:
            break
        which = [k for k, te in enumerate(sol.t_events) if len(te)][0]
        t = sol.t_events[which][0]
        y = sol.y_events[which][0].copy()
        if which == 2:
            break
        if which == 0:
            n_impacts += 1
            y = np.array([phib, -e * y[1]])
            s = 1.0
            continue
        f = xi(t) - G(y[0])
        y[1] = 0.0
        if abs(f) > mf:
            s = math.copysign(1.0, f)
            continue
        # stuck: wait for the release with an event on |xi - G| - M_f
        phi_s = y[0]

        def release(tt, yy):
            return abs(xi(tt) - G(phi_s)) - mf
        release.terminal, release.direction = True, 1
        sol = solve_ivp(lambda tt, yy: [0.0, 0.0], (t, t_span[1]), y, method=method, rtol=rtol, atol=atol,
                        events=[release], max_step=0.05)
        if sol.status != 1:
            break
        t = sol.t_events[0][0]
        s = math.copysign(1.0, xi(t) - G(phi_s))
    return n_impacts, nfev
