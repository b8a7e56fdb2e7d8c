"""One frequency of a HERM sweep: run the compiled simulator to steady state and analyse the last cycles.

:func:`run_to_steady` integrates whole forcing cycles in blocks, starting at forcing phase 0 (so that every
block, and every frequency of a sweep, starts where the moment is zero and rising), until the amplitude and the
mean of consecutive cycles agree within a tolerance, or a cap on cycles is reached. :func:`analyse` turns the
last cycles into the HERM quantities with the signal primitives of
:mod:`shiproll.resonance.harmonic`. Failures are returned as data (a status and a reason), never raised.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import numpy as np

from ..excitation import HarmonicMoment
from ..simulate import simulate
from .harmonic import _vertex, equivalent_damping, fundamental, inertia_at_peaks, peak_lag, phase_difference
from .harmonic import phase_shift, work_per_cycle

#: quantities of one frequency, in the order they appear in the sweep dataset
QUANTITIES = ("roll_amplitude", "roll_mean", "roll_peak_amplitude", "moment_amplitude", "phase_shift",
              "phase_shift_peaks", "phase_difference", "phase_difference_peaks", "total_inertia",
              "work_per_cycle", "equivalent_damping")


@dataclass
class SteadyRun:
    """Outcome of :func:`run_to_steady` at one frequency.

    ``t, phi, dphi, acc`` hold the last ``cycles`` forcing cycles (``cycles * samples_per_cycle + 1``
    samples, the window starting at forcing phase 0); they are None when the run failed.
    """

    status: int                 # 0 ran, 1 capsized, < 0 failure of the integrator, -10 bad problem
    reason: str                 # '' when steady, else why not (or why it failed)
    steady: bool
    cycles_run: int
    end_state: tuple | None     # (phi, dphi) at the end (a coupled model's whole state), to start the next frequency
    t: np.ndarray | None = None
    phi: np.ndarray | None = None
    dphi: np.ndarray | None = None
    acc: np.ndarray | None = None
    others: dict | None = None  # a coupled model's other dofs over the window: {dof: position}


def is_coupled(model) -> bool:
    """Whether ``model`` is a :class:`shiproll.coupled.CoupledModel` (roll among other dofs)."""
    from ..coupled import CoupledModel

    return isinstance(model, CoupledModel)


def roll_part(model):
    """The :class:`~shiproll.RollModel` whose restoring and friction the analysis reads: the model itself, or a
    coupled model's roll per unit effective roll inertia."""
    return model.roll_model() if is_coupled(model) else model


def start_state(model, y0):
    """The state a sweep starts from: ``(phi, dphi)``, or a coupled model's whole state with roll at ``y0``."""
    if not is_coupled(model):
        return y0
    n = len(model.dofs)
    m = model.memory.order if model.memory is not None else 0
    state = np.zeros(2 * n + m)
    state[model.roll_index], state[n + model.roll_index] = y0
    return state


def _block(model, m0, omega, state, t_eval, barrier, sim):
    """One block of whole cycles: ``(status, message, t, phi, dphi, acc, end_state, others)``."""
    if not is_coupled(model):
        res = simulate(model, HarmonicMoment(m0, omega), barrier=barrier, y0=state, t_span=(t_eval[0], t_eval[-1]),
                       t_eval=t_eval, **sim)
        if res.status != 0 or res.t.size != t_eval.size:
            return res.status, res.message, None, None, None, None, None, None
        return 0, "", res.t, res.phi, res.dphi, res.roll_acceleration(), (float(res.phi[-1]), float(res.dphi[-1])), {}
    from ..coupled import simulate as coupled_simulate

    n = len(model.dofs)
    r = model.roll_index
    forces = model.roll_moment(m0 * model.effective_roll_inertia, omega)
    res = coupled_simulate(model, forces, barrier=barrier, x0=state[:n], v0=state[n:2 * n], z0=state[2 * n:],
                           t_span=(t_eval[0], t_eval[-1]), t_eval=t_eval, **sim)
    if res.status != 0 or res.t.size != t_eval.size:
        return res.status, res.message, None, None, None, None, None, None
    others = {d: res.x[i] for i, d in enumerate(model.dofs) if i != r}
    return 0, "", res.t, res.phi, res.dphi, res.accelerations()[r], res.end_state, others


def _cycle_stats(phi: np.ndarray, spc: int) -> tuple[np.ndarray, np.ndarray]:
    """Half peak-to-peak amplitude and mean of each whole cycle of ``spc`` samples (+ the closing sample)."""
    n = (phi.size - 1) // spc
    body = phi[: n * spc].reshape(n, spc)
    closed = np.concatenate([body, phi[spc::spc][:n, None]], axis=1)
    return 0.5 * (closed.max(axis=1) - closed.min(axis=1)), body.mean(axis=1)


def _steady_change(amps, means, cycles, atol) -> float:
    """Largest change of amplitude or mean between consecutive cycles of the last ``cycles + 1``, relative."""
    a = np.asarray(amps[-(cycles + 1):])
    m = np.asarray(means[-(cycles + 1):])
    scale = max(float(a.max()), atol)
    return float(max(np.abs(np.diff(a)).max(), np.abs(np.diff(m)).max()) / scale)


def run_to_steady(model, m0, omega, y0, *, cycles, samples_per_cycle, steady_rtol, steady_atol, max_cycles,
                  barrier=None, **sim) -> SteadyRun:
    """Integrate whole cycles of ``m0 sin(omega t)`` from ``y0`` until steady (see the module docstring).

    The steady-state test compares the last ``cycles + 1`` cycles: the half peak-to-peak amplitude and the
    mean of consecutive cycles must agree within ``max(steady_rtol * amplitude, steady_atol)``.
    """
    period = 2.0 * math.pi / omega
    spc = samples_per_cycle
    state = y0 if is_coupled(model) else (float(y0[0]), float(y0[1]))
    amps: list[float] = []
    means: list[float] = []
    keep: list[tuple] = []              # sample blocks (t, phi, dphi, acc) covering at least the last cycles
    done = 0
    change = math.inf
    block = max(cycles, 1)
    while done < max_cycles:
        n = min(block, max_cycles - done)
        t_eval = period * (done + np.arange(n * spc + 1) / spc)
        try:
            with warnings.catch_warnings():  # the state is this run's own (a large roll), not a user's angle
                warnings.filterwarnings("ignore", message="initial roll angle .* looks like degrees")
                status, message, t, phi, dphi, acc, end, others = _block(model, m0, omega, state, t_eval, barrier, sim)
        except ValueError as err:
            return SteadyRun(-10, f"cannot simulate: {err}", False, done, None)
        if t is None:
            return SteadyRun(status if status != 0 else -10, message, False, done + n, None)
        a, m = _cycle_stats(phi, spc)
        amps += a.tolist()
        means += m.tolist()
        keep.append((t, phi, dphi, acc, *others.values()))
        keep = keep[-(cycles // n + 2):]
        names = list(others)
        state = end
        done += n
        if len(amps) > cycles:
            change = _steady_change(amps, means, cycles, steady_atol / max(steady_rtol, 1e-300))
            if change <= steady_rtol:
                break
    steady = change <= steady_rtol
    reason = "" if steady else (f"not steady after {done} cycles (the cap max_cycles): amplitude or mean still "
                                f"changes by {change:.2g} relative from cycle to cycle")
    window = [np.concatenate([blk[i][(1 if k else 0):] for k, blk in enumerate(keep)]) for i in range(len(keep[0]))]
    cut = window[0].size - (cycles * spc + 1)
    if cut < 0:
        return SteadyRun(-10, f"only {done} cycles could be run but {cycles} are analysed; raise max_cycles",
                         False, done, state)
    t, phi, dphi, acc, *rest = (x[cut:] for x in window)
    return SteadyRun(0, reason, steady, done, state, t, phi, dphi, acc, dict(zip(names, rest)))


def _peak_amplitude(t, phi) -> float:
    """Half the peak-to-peak roll, the extremes refined by a parabola through three samples."""
    out = []
    for sign in (1.0, -1.0):
        i = int(np.argmax(sign * phi))
        i = min(max(i, 1), phi.size - 2)
        _, w = _vertex(t[i - 1:i + 2], sign * phi[i - 1:i + 2])
        out.append(float(w @ phi[i - 1:i + 2]))
    return 0.5 * (out[0] - out[1])


def analyse(run: SteadyRun, model, m0, omega, scale, cycles) -> tuple[dict, list[str]]:
    """HERM quantities over the window of a successful run; a quantity that cannot be formed is NaN.

    ``scale`` is the total inertia [kg m^2] when moments are physical, 1 per unit inertia. Returns the values by
    name (see :data:`QUANTITIES`) and the notes explaining any NaN.
    """
    t, phi, dphi, acc = run.t, run.phi, run.dphi, run.acc
    notes: list[str] = []
    out = dict.fromkeys(QUANTITIES, math.nan)
    moment = scale * m0 * np.sin(omega * t)
    for dof, x in (run.others or {}).items():   # a coupled model's other dofs: their fundamental and its lag
        other = fundamental(t, x, omega)
        out[f"{dof}_amplitude"] = other.amplitude
        out[f"{dof}_phase_shift"] = phase_shift(t, moment, x, omega) if other.amplitude > 0 else math.nan
    model = roll_part(model)
    fit = fundamental(t, phi, omega)
    out.update(roll_amplitude=fit.amplitude, roll_mean=fit.mean, roll_peak_amplitude=_peak_amplitude(t, phi),
               moment_amplitude=scale * abs(m0))
    out["work_per_cycle"] = work_per_cycle(t, moment, dphi, omega, cycles=cycles)
    if fit.amplitude <= 1e-12 * max(1.0, abs(fit.mean)) or np.ptp(phi) == 0.0:
        notes.append("the ship did not roll (the moment does not overcome dry friction), so phases, inertia and "
                     "damping are undefined")
        return out, notes

    def attempt(name, fn, *args):
        try:
            out[name] = fn(*args)
        except (ValueError, ZeroDivisionError, FloatingPointError) as err:
            notes.append(f"{name}: {err}")

    out["phase_shift"] = phase_shift(t, moment, phi, omega)
    out["phase_difference"] = phase_difference(t, phi, acc, omega)
    attempt("phase_shift_peaks", peak_lag, t, moment, phi, omega)
    attempt("phase_difference_peaks", peak_lag, t, phi, acc, omega)
    # dry friction makes phi'' jump by 2 M_f where the velocity reverses, i.e. at the roll peaks; the peak value
    # is then taken as the mean of the two one-sided limits, which is the acceleration without the friction term
    acc_peaks = acc + model.coulomb * np.sign(dphi) if model.coulomb else acc
    with np.errstate(divide="ignore", invalid="ignore"):
        attempt("total_inertia", lambda: inertia_at_peaks(t, moment, lambda p: scale * float(model.restoring_moment(p)),
                                                          acc_peaks, phi, omega).mean)
    attempt("equivalent_damping", equivalent_damping, out["work_per_cycle"], fit.amplitude, omega)
    return out, notes
