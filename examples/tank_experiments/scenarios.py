"""Write the tank scenario files with the calibrated excitation.

``python examples/tank_experiments/scenarios.py`` calibrates both motor speeds (:mod:`calibration`) and
writes

* ``src/shiproll/examples/tank_*.toml`` - the demo's five cases (motor speed 2.4 rad/s: no barrier and the
  barrier at -40, -30, -20, -10 deg); ``examples/tank`` is a link to that folder;
* ``examples/tank_experiments/scenarios/tank_2.8_*.toml`` - the five cases at motor speed 2.8 rad/s (kept out
  of the demo, which runs in the time it always did).

Each file says in its comments what was fitted, from what, and what was assumed. Every run starts on the
settled no-barrier response (after the waves have been built up, :func:`calibration.settled_start`), at a
turning point on the starboard side: the wave phases are those of the calibration carried to that moment,
which becomes ``t = 0`` of the scenario.
"""

from __future__ import annotations

import math
import sys
import textwrap
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(HERE))

import calibration as cal  # noqa: E402

BARRIERS_DEG = (-40, -30, -20, -10)
RUN_LENGTH = 60.0  # s, as the demo always ran
#: what the case shows, for shiproll demo's table (the scenario's ``shows``)
SHOWS = {None: "the reference experiments' free roll, reached only with a moment far steeper than a tank wave "
               "(see shiproll tank-study)",
         "barrier": "the paper's model at the calibrated excitation capsizes after its first impacts, where the tank "
                    "model did not: its coefficients cannot explain both observations (see shiproll tank-study)"}
#: one sentence of the consistency study (shiproll.tank_study) per case: (motor speed, barrier angle [deg])
FINDINGS = {
    (2.4, None): (
        'this free roll needs a single 4.8 rad/s moment of 14.46 1/s^2 (simulated; harmonic balance 14.46), a'
        ' wave slope k a of 1.64 rad with h the wave amplitude as the paper says (0.82 rad with pi h / lambda'
        ' read as the slope), while a wave that does not break caps the free roll at 19 or 37 deg.'
    ),
    (2.4, -40): (
        'at the level of the free envelope every excitation family tried capsizes here; one impact per period'
        ' with the largest roll between 40 and 58 deg appears only near F = 8.5 1/s^2 (single frequency), '
        'where the free roll is about +/-40 deg.'
    ),
    (2.4, -30): (
        'at the level of the free envelope every excitation family tried capsizes here; one impact per period'
        ' without capsize needs F = 6.0 .. 9.5 1/s^2 (single frequency), where the free roll reaches only '
        'about +/-44 deg.'
    ),
    (2.4, -20): (
        'at the level of the free envelope every excitation family tried capsizes here; one impact per period'
        ' without capsize needs F = 4.0 .. 9.5 1/s^2 (single frequency), where the free roll reaches only '
        'about +/-44 deg.'
    ),
    (2.4, -10): (
        'the band of one impact per period without capsize ends at F = 13.26 1/s^2 (single frequency, '
        "resolved to 0.03), 3.8 standard errors below the 14.49 1/s^2 of the free envelope; with the tank's "
        '4.4 rad/s mode as the second component the case survives at its envelope level, but 67 % of the '
        'initial conditions capsize.'
    ),
    (2.8, None): (
        'this free roll needs a single 5.6 rad/s moment of 23.86 1/s^2, a wave slope k a of 2.71 rad with h '
        'the wave amplitude as the paper says (1.35 rad with pi h / lambda read as the slope), while a wave '
        'that does not break caps the free roll at 12 or 25 deg.'
    ),
    (2.8, -40): (
        'at the level of the free envelope every excitation family tried capsizes here; one impact per period'
        ' with the largest roll between 40 and 57 deg appears only near F = 13.5 1/s^2 (single frequency), '
        'where the free roll is about +/-40 deg.'
    ),
    (2.8, -30): (
        'at the level of the free envelope every excitation family tried capsizes here; one impact per period'
        ' without capsize needs F = 9.5 .. 11.5 1/s^2 (single frequency), where the free roll reaches only '
        'about +/-35 deg.'
    ),
    (2.8, -20): (
        'at the level of the free envelope every excitation family tried capsizes here; one impact per period'
        ' without capsize needs F = 6.5 .. 11.0 1/s^2 (single frequency), where the free roll reaches only '
        'about +/-34 deg.'
    ),
    (2.8, -10): (
        'at the level of the free envelope every excitation family tried capsizes here; no level gives one '
        'impact per period without capsize and a peak below the free roll.'
    ),
}

TEMPLATE = """\
# Tank set-up of the reference experiments (Grace, Ibrahim & Pilipchuk 2011, Part II): a ship
# model rolling in waves from a flap wave maker{barrier_words}.
# Units: rad, s; keys ending in _deg are in degrees.
#
# Model: the paper's coefficients (fixed). Excitation: calibrated by examples/tank_experiments/calibration.py from
# the reported no-barrier roll range at motor speed {speed:g} rad/s, {lo:g} to {hi:g} deg (the settled, modulated
# response reaches {fit_lo:.2f} and {fit_hi:.2f} deg). Fitted (standard errors with the range read to {sd:g} deg):
#   alpha0 = {alpha0:.4f} +/- {alpha0_err:.4f} against the nominal incident amplitude {h1:g} m (only alpha0 * h enters),
#   constant moment = {c:.4f} +/- {c_err:.4f} 1/s^2 (the non-zero mean roll).
# Held, assumed (the paper's wave analysis was not available): a reflected component {offset:g} rad/s above the
# principal wave, {ratio:g} times its amplitude, at {phase:g} deg.
# With alpha0 = 1 this moment is a wave of slope {slope:.1f} deg, {height:.2f} m high in the {depth:g} m deep tank
# (steepness {steep:.3f}; waves break near {limit:.3f}): no tank wave is that steep, so alpha0 >= {a_break:.2f} even
# for a breaking wave (see the user guide, "Reproducing the reference tank experiments").
# The run starts on the settled response at a starboard turning point (the waves built up over {ramp} beats).
{finding}
name = "{name}"
description = "omega_n 4.2 rad/s, zeta 0.14, a 0.05, M_f 0.84 1/s^2, capsize at 82 deg{e_words}; waves at {w1:g} rad/s (wave maker at {speed:g} rad/s) plus a reflected component at {w2:g} rad/s, calibrated excitation"
shows = "{shows}"

[model]
omega_n = 4.2             # rad/s
zeta = 0.14               # linear damping ratio
quadratic_damping = 0.05  # 1/rad
coulomb = 0.84            # dry friction of shaft and encoder, 1/s^2
capsize_angle_deg = 82    # restoring from the measured capsize angle

[excitation]
constant = {c:.5f}        # 1/s^2, fitted (non-zero mean roll)

[excitation.waves]
alpha0 = {alpha0:.5f}          # effective wave-slope coefficient, fitted

# The phases below are those of the calibration (0 and {phase:g} deg at the start of the build-up) carried
# to t = 0 here, which is t = {t0:.4f} s of the calibration run: the run starts on the settled response.
[[excitation.waves.components]]   # incident wave: flap wave maker at {speed:g} rad/s -> waves at {w1:g} rad/s
amplitude = {h1:g}          # m, nominal
motor_speed = {speed:g}         # rad/s
phase_deg = {phase1:.6f}

[[excitation.waves.components]]   # reflected component (assumed frequency, amplitude ratio and phase)
amplitude = {h2:g}         # m
omega = {w2:g}               # rad/s
phase_deg = {phase2:.6f}
{barrier_block}
[simulation]
t_end = {run:g}              # s
initial_angle_deg = {phi0:.4f} # on the settled no-barrier response, at a starboard turning point
initial_velocity = 0.0    # rad/s
output_step = 0.005       # s
"""

BARRIER_BLOCK = """
[barrier]
angle_deg = {angle}            # port side
restitution = 0.73        # tank average
"""


def start_state(fit):
    """``(t_start, phi0)``: the largest starboard turning point in the first beat after settling."""
    model = cal.tank_model()
    res = cal.settled_run(model, fit.excitation_args)
    tb = cal.beat_period(fit.motor_speed)
    t0 = res.t[0] + cal.SETTLE_BEATS * tb
    beat = (res.t >= t0) & (res.t < t0 + tb)
    i = np.flatnonzero(beat)[np.argmax(res.phi[beat])]
    return float(res.t[i]), float(np.degrees(res.phi[i]))


def render(fit, angle=None):
    """The text of one scenario file for the calibrated ``fit`` and a barrier at ``angle`` [deg] (or none)."""
    p, e, ph = fit.params, fit.stderr, fit.physical
    t0, phi0 = start_state(fit)
    speed = fit.motor_speed
    where = "no barrier" if angle is None else f"barrier at {angle} deg"
    label = f"tank set-up, {where}" + ("" if speed == 2.4 else f", motor speed {speed:g} rad/s")
    return TEMPLATE.format(
        barrier_words=", next to a rigid barrier standing in for an ice floe" if angle is not None else ", no barrier",
        speed=speed, lo=fit.target_deg[0], hi=fit.target_deg[1], fit_lo=fit.fitted_deg[0], fit_hi=fit.fitted_deg[1],
        sd=cal.READING_SD_DEG, alpha0=p["alpha0"], alpha0_err=e["alpha0"], h1=cal.H1, c=p["constant"],
        c_err=e["constant"], offset=cal.REFLECTED_OFFSET, ratio=p["reflection_ratio"], phase=p["reflected_phase_deg"],
        slope=ph["wave_slope_deg"][0], height=ph["wave_height_tank"][0], depth=cal.TANK_DEPTH,
        steep=ph["steepness"][0], limit=ph["breaking_steepness"][0], a_break=ph["alpha0_at_breaking"][0],
        ramp=len(cal.RAMP), name=label, e_words="" if angle is None else ", e 0.73", w1=p["omega_1"],
        w2=p["omega_2"], h2=round(p["reflection_ratio"] * cal.H1, 6),
        barrier_block="" if angle is None else BARRIER_BLOCK.format(angle=angle),
        t0=t0, run=RUN_LENGTH, phi0=phi0, phase1=shifted_phase(p["omega_1"], 0.0, t0),
        phase2=shifted_phase(p["omega_2"], p["reflected_phase_deg"], t0), finding=finding_lines(speed, angle),
        shows=SHOWS[None if angle is None else "barrier"])


def finding_lines(speed, angle) -> str:
    """The case's sentence of the consistency study as comment lines."""
    text = "Consistency study (shiproll tank-study, see the user guide): " + FINDINGS[(speed, angle)]
    return "\n".join("# " + line for line in textwrap.wrap(text, 110))


def shifted_phase(omega, phase_deg, t0):
    """Phase [deg, 0..360) of ``cos(omega (t + t0) + phase)`` written as ``cos(omega t + shifted)``."""
    return math.degrees(omega * t0 + math.radians(phase_deg)) % 360.0


def folder_for(speed) -> Path:
    """The demo's folder (``examples/tank`` links to it) for 2.4 rad/s; this example's own for 2.8 rad/s."""
    return ROOT / "src" / "shiproll" / "examples" if speed == 2.4 else HERE / "scenarios"


def file_name(speed, angle):
    prefix = "tank" if speed == 2.4 else f"tank_{speed:g}"
    return f"{prefix}_no_barrier.toml" if angle is None else f"{prefix}_barrier_{angle}deg.toml"


def write_all(fits=None) -> list[Path]:
    """Write every scenario file; returns their paths."""
    fits = fits or {s: cal.calibrate(s) for s in sorted(cal.ENVELOPE_DEG)}
    written = []
    for speed, fit in fits.items():
        for angle in (None, *BARRIERS_DEG):
            text = render(fit, angle)
            path = folder_for(speed) / file_name(speed, angle)
            path.write_text(text)
            written.append(path)
    return written


if __name__ == "__main__":
    for path in write_all():
        print(path.relative_to(ROOT))
