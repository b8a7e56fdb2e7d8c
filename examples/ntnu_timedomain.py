"""NTNU 2-D ship section in the time domain: Cummins' equations driven by the measured incident wave.

The section of ``examples/ntnu_section.py`` (Sundsdal, Greco, Hanssen and Lugni, NTNU 2025; data CC0,
``tests/data/ntnu-2d-section``) as a coupled time-domain model per unit length
(:func:`shiproll.hull.cummins.cummins_section`): ``A(w)``, ``B(w)``, the wave excitation and ``A_inf`` from
Capytaine on two prisms of the section, differenced over the length added; the radiation memory fitted as a
state-space system; Ikeda's viscous roll damping (linear and quadratic) per unit length; the flume's sway springs
(scenario B, ``3PPH``) or sway held (``6PPH``). Nothing is fitted to the roll records.

Near roll resonance (4.95-5.42 rad/s) the measured roll is still growing through the reflection-free window, so a
steady RAO does not describe it. There the model is driven by the measured incident wave: the records of wave
probes 2-4 (4.95, 5.20 and 5.50 m from the wavemaker, upwave of the model at 7.00 m) are split, frequency by
frequency, into the waves travelling to and from the model by least squares (Mansard and Funke 1980, "The
measurement of incident and reflected spectra using a least squares method", Proc. 17th ICCE), the incident one
carried to the model's centre with the finite-depth dispersion relation, and each of its Fourier components
within the band of the excitation table becomes a regular wave on the model. The simulation starts at rest before
the wavemaker moves; the roll is compared cycle by cycle over the reflection-free window of the data's table:
peak-to-peak per cycle (camera roll, and the roll from the two vertical accelerometers) and the phase per cycle
(accelerometer roll: it shares the wave probes' clock, the camera does not).

Away from resonance the model runs in regular waves of each run's amplitude until steady; its first-harmonic roll
per wave slope is compared with the measured RAO (camera roll, +-10 % systematic uncertainty).

Usage::

    python examples/ntnu_timedomain.py [--plot docs/_static/ntnu_timedomain.png]

The BEM results are cached (``$SHIPROLL_CACHE/bem`` or ``~/.cache/shiproll/bem``).
"""

from __future__ import annotations

import argparse
import csv
import gzip
import importlib.util
import math
from pathlib import Path

import numpy as np

from shiproll.coupled import simulate
from shiproll.hull.bem import wavenumber
from shiproll.hull.cummins import cummins_section

ROOT = Path(__file__).resolve().parents[1]
RUNS = ROOT / "tests" / "data" / "ntnu-2d-section" / "runs"


def _section_example():
    spec = importlib.util.spec_from_file_location("ntnu_section", Path(__file__).with_name("ntnu_section.py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


ex = _section_example()
#: wave probes used for the separation: distance from the wavemaker [m] (the data's README)
PROBES = {"WP_2 [m]": 4.95, "WP_3 [m]": 5.20, "WP_4 [m]": 5.50}
X_MODEL = 7.00                 # the model's centre [m]
ACC_ARM = 0.12995              # the vertical accelerometers' distance from the centreline [m]
ACC_SIGN = -1.0                # (SB - PS) / (2 arm) is minus the camera roll (positive lifts the downwave side)
#: the Fourier components kept: this band about each run's frequency, within the excitation table
BAND = (0.6, 1.6)
#: BEM frequencies of the time-domain model: the memory's band (below the prisms' first irregular frequency,
#: near 9.2 rad/s: no lid, as in the frequency-domain validation) and the measured runs' frequencies
OMEGAS = tuple(np.unique(np.round(np.concatenate([np.linspace(0.8, 9.0, 42),
                                                  [w for w in ex.MEASURED_OMEGAS if w < 9.0]]), 4)))
N_GIRTH, LENGTHS = 16, (1.0, 4.0)
ROLL_AMPLITUDES = (0.01, 0.3)  # [rad], the range Ikeda's damping is split into B1 and B2 over
RESONANCE_RUNS = ("3031_2", "3041_2", "3061_1", "3061_2", "6041_1", "6041_2", "6061_1")
#: the memory's fit: the order of each kernel rises until its error is at most this (of the kernel's peak); the
#: package's default 0.02 leaves the steady roll up to 1.8 % off the frequency domain's on this section
MEMORY_TOL, MEMORY_MAX_ORDER = 0.005, 20
STEADY_PERIODS = 150           # periods simulated for a steady RAO; the last 20 are fitted


# ---------------------------------------------------------------------------------------------- the model
def section_model(case, omegas=OMEGAS, *, n_girth=N_GIRTH, lengths=LENGTHS, dx=ex.DX, damping_frequency=None,
                  cache_dir=None, n_threads=None, progress=True):
    """The coupled model per unit length of one case ("B": sway on springs; "sway fixed": sway held)."""
    M, _, _, _ = ex.loading()
    prisms = [ex.prism(L, n_girth, dx) for L in lengths]
    s = ex.SCENARIOS["B"]
    model = cummins_section(*prisms, kg=ex.KG, kxx=ex.KXX, mass=M, omegas=omegas, water_depth=ex.WATER_DEPTH,
                            springs=s["springs"], dampers=s["dampers"], damping_frequency=damping_frequency,
                            roll_amplitude=ROLL_AMPLITUDES, tol=MEMORY_TOL, max_order=MEMORY_MAX_ORDER, rho=ex.RHO,
                            g=ex.G, nu=ex.NU, lid=False,
                            cache_dir=cache_dir, n_threads=n_threads, progress=progress)
    return model.held("sway") if case == "sway fixed" else model


def with_damping_at(model, omega):
    """The model with Ikeda's ``B1``, ``B2`` of the section at ``omega`` [rad/s] (per unit length)."""
    from dataclasses import replace

    from shiproll.hull.rollmodel import ikeda_damping

    hull = ex.prism(1.0)
    _, b1, b2 = ikeda_damping(hull, omega, np.linspace(*ROLL_AMPLITUDES, 8), 0.0, speed=0.0, kg=ex.KG, rho=ex.RHO,
                              nu=ex.NU, g=ex.G)
    r = model.roll_index
    D = model.damping.copy()
    D[r, r] = b1 / hull.length   # the rig has no damper on roll
    return replace(model, damping=D, roll_quadratic_damping=b2 / hull.length)


# ---------------------------------------------------------------------------------------------- the records
def table():
    """The rows of the data's ``roll_rao.csv`` by run name (``"3031_2"``)."""
    with open(ex.DATA, newline="") as f:
        return {r["file"][:-4]: r for r in csv.DictReader(f)}


def load_run(run):
    """One trimmed record (``runs/<run>.csv.gz``): a dict of arrays by column name, time ``"t"`` [s]."""
    with gzip.open(RUNS / f"{run}.csv.gz", "rt", newline="") as f:
        reader = csv.reader(f)
        head = next(reader)
        data = np.array([[float(v) for v in row] for row in reader])
    out = {h: data[:, j] for j, h in enumerate(head)}
    out["t"] = out.pop("Time [s]")
    return out


def spectrum(t, x, n_fft):
    """Complex amplitudes ``X`` and frequencies ``w`` [rad/s] with ``x(t) = Re sum X exp(-i w t)`` on the samples
    (uniform ``t``; the record zero-padded to ``n_fft`` samples, so the sum repeats every ``n_fft dt``)."""
    dt = float(np.mean(np.diff(t)))
    X = np.fft.rfft(x, n_fft)
    w = 2 * math.pi * np.fft.rfftfreq(n_fft, dt)
    amp = 2.0 * np.conj(X) / n_fft
    amp[0] /= 2.0
    return w, amp * np.exp(1j * w * t[0])   # referred to t = 0 of the clock


def separate(t, records, positions, *, g=ex.G, water_depth=ex.WATER_DEPTH, taper=2.0, pad=2.0):
    """Incident and reflected waves from probes along the flume, frequency by frequency (least squares).

    Each probe's Fourier component is ``A_I exp(i k x) + A_R exp(-i k x)`` (``exp(-i w t)`` in time, ``x`` from
    the wavemaker, ``k`` of the finite-depth dispersion relation); ``A_I``, ``A_R`` are the least-squares fit over
    the probes. The records are tapered over the last ``taper`` [s] and zero-padded to ``pad`` times their length,
    so that carrying the waves along the flume does not wrap the record's end onto its start.

    Returns ``(w, A_I, A_R, condition)``: frequencies [rad/s], the complex amplitudes at ``x = 0`` [m] and the
    condition number of each frequency's least-squares problem.
    """
    dt = float(np.mean(np.diff(t)))
    n = t.size
    ramp = np.ones(n)
    m = int(round(taper / dt))
    ramp[n - m:] = 0.5 * (1 + np.cos(np.linspace(0, math.pi, m)))
    n_fft = int(2 ** math.ceil(math.log2(pad * n)))
    Z = []
    for x in records:
        w, a = spectrum(t, np.asarray(x) * ramp, n_fft)
        Z.append(a)
    Z = np.array(Z)                                # (probe, omega)
    xs = np.asarray(positions, float)
    k = np.zeros_like(w)
    k[1:] = wavenumber(w[1:], g, water_depth)[0]
    kx = np.multiply.outer(k, xs)                              # (omega, probe)
    E = np.stack([np.exp(1j * kx), np.exp(-1j * kx)], axis=-1)  # (omega, probe, 2)
    sol = np.einsum("wij,jw->wi", np.linalg.pinv(E[1:]), Z[:, 1:])
    a_i = np.concatenate([[0.0], sol[:, 0]])
    a_r = np.concatenate([[0.0], sol[:, 1]])
    cond = np.concatenate([[np.inf], np.linalg.cond(E[1:])])
    return w, a_i, a_r, cond


def incident_at_model(run, data=None, *, band=BAND):
    """The measured incident wave at the model's centre as Fourier components within ``band`` times the run's
    frequency: ``(w [rad/s], c [m])`` with ``eta(t) = Re sum c exp(-i w t)`` on the DAQ clock."""
    row = table()[run]
    data = load_run(run) if data is None else data
    w, a_i, _, _ = separate(data["t"], [data[p] for p in PROBES], list(PROBES.values()))
    w0 = float(row["omega_rad_s"])
    keep = (w >= band[0] * w0) & (w <= band[1] * w0)
    k = wavenumber(w[keep], ex.G, ex.WATER_DEPTH)[0]
    return w[keep], a_i[keep] * np.exp(1j * k * X_MODEL)


def elevation(w, c, t):
    """``Re sum c exp(-i w t)`` at times ``t`` [s]."""
    return np.real(np.exp(-1j * np.multiply.outer(np.asarray(t, float), w)) @ c)


def accelerometer_roll(data, w0, *, band=BAND):
    """The roll from the two vertical accelerometers [rad]: their difference over the arm, integrated twice in the
    frequency domain within ``band`` times ``w0`` (the DAQ clock, as the wave probes)."""
    t = data["t"]
    acc = ACC_SIGN * (data["ACC_Heave_SB [m/s2]"] - data["ACC_HEAVE_PS [m/s2]"]) / (2 * ACC_ARM)
    n_fft = int(2 ** math.ceil(math.log2(2 * t.size)))
    w, a = spectrum(t, acc - acc.mean(), n_fft)
    keep = (w >= band[0] * w0) & (w <= band[1] * w0)
    return elevation(w[keep], -a[keep] / w[keep] ** 2, t)


def first_harmonic(t, x, omega):
    """``Z`` with ``x ~ Re(Z exp(-i omega t)) + a + b t`` by least squares (amplitude ``|Z|``, cos-convention
    phase ``-angle(Z)``)."""
    t = np.asarray(t, float)
    tm = t - t.mean()
    X = np.column_stack([np.cos(omega * t), np.sin(omega * t), np.ones_like(t), tm])
    c, *_ = np.linalg.lstsq(X, np.asarray(x, float), rcond=None)
    return complex(c[0], c[1])


# ---------------------------------------------------------------------------------------------- near resonance
def drive(model, w, c):
    """:class:`~shiproll.coupled.HarmonicForces` of the wave components ``c`` [m] at ``w`` [rad/s] on ``model``
    (each a regular beam wave, the excitation per unit amplitude interpolated in the model's table)."""
    forces = None
    for wi, ci in zip(w, c):
        f = model.regular_wave(abs(ci), wi, phase=-float(np.angle(ci)))
        forces = f if forces is None else forces + f
    return forces


def cycles(t, x, start, omega, n):
    """Per cycle of ``2 pi / omega`` from ``start``: peak-to-peak and first-harmonic ``Z`` (:func:`first_harmonic`)."""
    T = 2 * math.pi / omega
    ptp, Z = [], []
    for i in range(n):
        sel = (t >= start + i * T) & (t < start + (i + 1) * T)
        ptp.append(float(np.ptp(x[sel])))
        Z.append(first_harmonic(t[sel], x[sel], omega))
    return np.array(ptp), np.array(Z)


def resonance_run(run, case=None, model=None, *, dt_out=0.02, **model_kw):
    """One run near resonance: the model driven by the measured incident wave from rest before the wavemaker
    starts, and the roll per cycle over the reflection-free window, measured and simulated.

    Returns a dict: ``t``, the measured ``roll_camera`` and ``roll_acc`` and the ``roll_model`` [rad] over the
    record; per cycle ``ptp_camera``, ``ptp_acc``, ``ptp_model`` [rad] and ``phase_model_minus_acc`` [rad]; the
    window, the run's frequency and the number of wave components.
    """
    row = table()[run]
    case = case or ("B" if row["scenario"] == "3PPH" else "sway fixed")
    w0 = float(row["omega_rad_s"])
    if model is None:
        model = section_model(case, **model_kw)
    model = with_damping_at(model, w0)
    data = load_run(run)
    w, c = incident_at_model(run, data)
    t = data["t"]
    t_out = np.arange(t[0], t[-1], dt_out)
    res = simulate(model, drive(model, w, c), t_span=(t[0], t_out[-1]), t_eval=t_out, capsize_angle=False)
    if res.status != 0:
        raise RuntimeError(f"{run}: {res.message}")
    phi = np.interp(t, res.t, res.phi)
    start, end = float(row["window_start_s"]), float(row["window_end_s"])
    n = int(round(float(row["n_periods"])))
    acc = accelerometer_roll(data, w0)
    cam = data["Roll [rad]"]
    p_cam, _ = cycles(t, cam, start, w0, n)
    p_acc, z_acc = cycles(t, acc, start, w0, n)
    p_mod, z_mod = cycles(t, phi, start, w0, n)
    return dict(run=run, case=case, omega=w0, window=(start, end), n_components=w.size, t=t, roll_camera=cam,
                roll_acc=acc, roll_model=phi, wave=elevation(w, c, t), ptp_camera=p_cam, ptp_acc=p_acc,
                ptp_model=p_mod, phase_model_minus_acc=np.angle(z_acc / z_mod), front=float(row["t_front_at_model_s"]))


# ---------------------------------------------------------------------------------------------- away from resonance
def steady_rao(model, omega, wave_amplitude, *, periods=STEADY_PERIODS, fitted=20, points=40):
    """The steady roll in a regular wave of ``wave_amplitude`` [m] at ``omega`` [rad/s], from rest: the first
    harmonic over the last ``fitted`` of ``periods`` periods, as ``(roll per wave slope, cos-convention phase
    against the wave elevation at G [rad], amplitude [rad], the same over the ``fitted`` periods before)``."""
    model = with_damping_at(model, omega)
    T = 2 * math.pi / omega
    t_end = periods * T
    t = np.linspace(t_end - 2 * fitted * T, t_end, 2 * fitted * points + 1)
    res = simulate(model, model.regular_wave(wave_amplitude, omega), t_span=(0.0, t_end), t_eval=t,
                   capsize_angle=False)
    if res.status != 0:
        raise RuntimeError(res.message)
    late, early = t >= t_end - fitted * T, t < t_end - fitted * T
    z, z_before = first_harmonic(t[late], res.phi[late], omega), first_harmonic(t[early], res.phi[early], omega)
    k = float(wavenumber(omega, ex.G, ex.WATER_DEPTH)[0][0])
    return abs(z) / (k * wave_amplitude), ex.wrap(-float(np.angle(z))), abs(z), abs(z_before)


def steady_comparison(models, rows=None):
    """Per measured run outside the transient band (and not doubtful): the time-domain RAO against the measured.

    ``models``: ``{"B": model, "sway fixed": model}``. Returns dicts of :func:`examples.ntnu_section.measurements`
    with ``td_rao``, ``td_ratio``, ``td_phase``, ``td_phase_error`` [rad] and ``td_drift`` (the relative change
    of the roll amplitude between the last two fitted spans: how steady the run is)."""
    rows = ex.measurements() if rows is None else rows
    out = []
    for r in rows:
        if r["transient"] or r["doubtful"]:
            continue
        rao, phase, amp, before = steady_rao(models[r["case"]], r["omega"], r["wave_amplitude"])
        out.append(dict(r, td_rao=rao, td_ratio=rao / r["rao"], td_phase=phase,
                        td_phase_error=ex.wrap(phase - r["phase"]),
                        td_drift=abs(amp / before - 1)))
    return out


# ---------------------------------------------------------------------------------------------- report
def models(**model_kw):
    """Both cases' models: ``{"B": sway on springs, "sway fixed": sway held}`` (one BEM, one memory fit)."""
    b = section_model("B", **model_kw)
    return {"B": b, "sway fixed": b.held("sway")}


def report(cases, runs=RESONANCE_RUNS, *, n_girth=N_GIRTH, lengths=LENGTHS, cache_dir=None):
    """The printed comparison (what ``docs/validation.md`` shows) and the results behind it."""
    lines = []
    b = cases["B"]
    rep = b.memory.report()
    lines.append(f"memory: {b.memory.order} states; fit error per kernel (" + ", ".join(
        f"{p} {e:.3f}" for p, e in zip(rep.pair.values, rep.memory_fit_error.values)) + ")")
    lines.append(f"natural roll frequency (A_inf, no memory): B {b.natural_roll_frequency:.4f} rad/s, sway fixed "
                 f"{cases['sway fixed'].natural_roll_frequency:.4f} rad/s")
    lines.append("")
    lines.append("| run | case | omega | cycles | camera p-p, first / last | model / camera per cycle | "
                 "model / accelerometers per cycle | phase model - accelerometers [deg] | note |")
    lines.append("|---|---|---|---|---|---|---|---|---|")
    flags = table()
    resonance = []
    for run in runs:
        r = resonance_run(run, model=cases["B" if run.startswith("3") else "sway fixed"])
        resonance.append(r)
        rc, ra = r["ptp_model"] / r["ptp_camera"], r["ptp_model"] / r["ptp_acc"]
        ph = np.degrees(r["phase_model_minus_acc"])
        note = "camera clock offset" if "camera_time_base_offset" in flags[run]["flags"] else ""
        lines.append(f"| {run} | {r['case']} | {r['omega']:.3f} | {rc.size} | {r['ptp_camera'][0]:.3f} / "
                     f"{r['ptp_camera'][-1]:.3f} | {rc.min():.3f}-{rc.max():.3f} | {ra.min():.3f}-{ra.max():.3f} | "
                     f"{ph.min():+.1f} to {ph.max():+.1f} | {note} |")
    lines.append("")
    steady = steady_comparison(cases)
    hydro = ex.coefficients(OMEGAS, n_girth=n_girth, lengths=lengths, cache_dir=cache_dir, progress=False)
    M, C, visc, _ = ex.loading()
    fd = {r["file"]: r for r in ex.comparison(hydro, M, C, visc, [r for r in steady])}
    lines.append("| case | run | omega | H | measured | time domain | ratio | frequency domain | phase meas. | "
                 "phase time domain | diff. |")
    lines.append("|---|---|---|---|---|---|---|---|---|---|---|")
    for r in steady:
        r["fd_rao"] = fd[r["file"]]["predicted"]
        lines.append(f"| {r['case']} | {r['file'][:-4]} | {r['omega']:.3f} | {r['wave_height']:.3f} | {r['rao']:.3f} | "
                     f"{r['td_rao']:.3f} | {r['td_ratio']:.3f} | {r['fd_rao']:.3f} | {math.degrees(r['phase']):.1f} | "
                     f"{math.degrees(r['td_phase']):.1f} | {math.degrees(r['td_phase_error']):+.1f} |")
    return "\n".join(lines), resonance, steady


def figure(resonance, path, shown=("3031_2", "6041_1")):
    """The figure of ``docs/validation.md``: two runs' roll against time, and every run's peak-to-peak per cycle."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 2, figsize=(10.5, 6.4), constrained_layout=True)
    by_run = {r["run"]: r for r in resonance}
    for ax, run in zip(axes[0], shown):
        r = by_run[run]
        t = r["t"]
        sel = t >= r["front"] - 2.0
        ax.axvspan(*r["window"], color="0.9", label="reflection-free window")
        ax.plot(t[sel], np.degrees(r["roll_camera"][sel]), color="C0", lw=1.0, label="measured (camera)")
        ax.plot(t[sel], np.degrees(r["roll_acc"][sel]), color="C0", lw=0.8, ls=":", label="measured (accelerometers)")
        ax.plot(t[sel], np.degrees(r["roll_model"][sel]), color="C3", lw=1.0, label="Cummins model")
        ax2 = ax.twinx()
        ax2.plot(t[sel], 1000 * r["wave"][sel], color="0.5", lw=0.6)
        ax2.set_ylabel("incident wave at the model [mm]", color="0.4")
        ax2.set_ylim(-60, 60)
        ax.set_ylim(-20, 20)
        ax.set_xlabel("time [s]")
        ax.set_ylabel("roll [deg]")
        ax.set_title(f"{run} ({r['case']}, {r['omega']:.3f} rad/s)", fontsize=10)
    axes[0, 0].legend(loc="lower left", fontsize=7, ncol=2)
    for ax, case in zip(axes[1], ("B", "sway fixed")):
        for j, r in enumerate(x for x in resonance if x["case"] == case):
            n = np.arange(1, r["ptp_model"].size + 1)
            color = f"C{j}"
            ax.plot(n, np.degrees(r["ptp_model"]), color=color, lw=1.2, label=f"{r['run']} model")
            ax.plot(n, np.degrees(r["ptp_camera"]), "o", color=color, ms=4, label=f"{r['run']} camera")
            ax.plot(n, np.degrees(r["ptp_acc"]), "s", mfc="none", color=color, ms=4)
        ax.set_xlabel("cycle in the reflection-free window")
        ax.set_ylabel("roll peak to peak [deg]")
        ax.set_title(f"{case}: model (lines), camera (dots), accelerometers (squares)", fontsize=10)
        ax.legend(fontsize=7, ncol=2)
    fig.suptitle("NTNU 2-D section near roll resonance: Cummins model driven by the measured incident wave")
    fig.savefig(path, dpi=72)
    plt.close(fig)
    return path


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n-girth", type=int, default=N_GIRTH, help="panels per half-section below the waterline")
    parser.add_argument("--lengths", type=float, nargs=2, default=LENGTHS, help="the two prisms' lengths [m]")
    parser.add_argument("--plot", type=Path, default=None, help="write the figure here (PNG)")
    args = parser.parse_args(argv)
    lengths = tuple(args.lengths)
    cases = models(n_girth=args.n_girth, lengths=lengths)
    text, resonance, _ = report(cases, n_girth=args.n_girth, lengths=lengths)
    print(f"NTNU 2-D section, Cummins' equations per unit length: prisms {lengths[0]:g} m and {lengths[1]:g} m, "
          f"{args.n_girth} panels a half-section, {len(OMEGAS)} frequencies {OMEGAS[0]:g}-{OMEGAS[-1]:g} rad/s, "
          f"water depth {ex.WATER_DEPTH} m")
    print(text)
    if args.plot is not None:
        print(f"figure written to {figure(resonance, args.plot)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
