"""The whole consistency study: calibration, outcome maps, band edges, uncertainty bands, the comparison, a verdict.

:func:`run_study` runs it; :meth:`StudyResult.report` writes it as Markdown: the verdict first (in numbers),
then the calibrations, the single-frequency check against the harmonic balance, what the calibrated moment
means as a tank wave under both readings of ``h``, the band edges at -10 deg, the outcome at the envelope
level, the qualitative comparison with what the paper reports, the uncertainty bands, and the restoring-shape
hypothesis as a separate, labelled result.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np

from . import paper
from .bands import SHAPES, run_variant, variants
from .envelope import MEASURE_UNITS, SETTLE_UNITS, build_up_unit, calibrate, settled_envelope, settled_run, \
    single_frequency_check
from .families import FAMILIES, breaking_ceiling, wave_reading
from .maps import band_edges, map_row, outcome_maps

__all__ = ["StudyResult", "run_study", "paper_window", "REPORTED"]

#: what the paper reports of the barrier cases, in words, by motor speed and barrier angle [deg]
REPORTED = {
    (2.4, -40): "one impact every wave period, no capsize; the largest positive roll lies between 40 deg and the "
                "free-roll maximum (58 deg)",
    (2.4, -30): "one impact every wave period, no capsize",
    (2.4, -20): "one impact every wave period, no capsize",
    (2.4, -10): "one impact every wave period, no capsize; the peak far below the free roll, the positive peak "
                "flattening for under half a second",
    (2.8, None): "impacts regular or irregular, no capsize; the response turns multi-frequency as the barrier "
                 "nears upright",
}


def _deg(x):
    return math.degrees(x)


def _span(a, b):
    return f"at F = {a:.2f}" if a == b else f"at F = {a:.2f} .. {b:.2f}"


def _intervals(levels, mask):
    out, start = [], None
    for k, flag in enumerate(mask):
        if flag and start is None:
            start = k
        if (not flag or k == len(mask) - 1) and start is not None:
            end = k if flag else k - 1
            out.append((float(levels[start]), float(levels[end])))
            start = None
    return out


def paper_window(ds, barrier_angle, motor_speed) -> list[tuple[float, float]]:
    """Level intervals [1/s^2] where the map shows what the paper reports at ``barrier_angle``.

    One impact per wave period (within 0.05) without capsize; at -40 deg also a largest positive roll between
    the barrier angle's magnitude and the reported free-roll maximum; at -10 deg also a peak below the free
    roll at the same level.

    Examples
    --------
    >>> import math
    >>> from shiproll.tank_study import paper_model
    >>> from shiproll.tank_study.maps import outcome_maps
    >>> from shiproll.tank_study.study import paper_window
    >>> ds = outcome_maps(paper_model(), "single", 2.4, [4.0, 8.0, 16.0], barriers=[None, math.radians(-10)],
    ...                   initial=False)
    >>> paper_window(ds, math.radians(-10), 2.4)
    [(4.0, 8.0)]
    """
    row, free = map_row(ds, barrier_angle), map_row(ds, None)
    ok = (~row.capsized.values) & (np.abs(row.impacts_per_period.values - 1.0) < 0.05)
    deg = round(_deg(barrier_angle))
    peak = row.peak_angle.values
    if deg == -40:
        ok &= (peak > abs(barrier_angle)) & (peak < paper.ENVELOPES[motor_speed][1])
    if deg == -10:
        ok &= (peak < free.peak_angle.values) | free.capsized.values
    return _intervals(ds.level.values, ok)


@dataclass
class StudyResult:
    """Everything :func:`run_study` computed; :meth:`report` writes it."""

    options: dict
    check: dict
    fits: dict
    readings: dict
    maps: dict
    edges: dict
    windows: dict
    at_envelope: dict
    dwell: dict
    bands: list
    elapsed: float = 0.0
    notes: list = field(default_factory=list)

    # ------------------------------------------------------------------ the verdict
    def verdict(self) -> list[str]:
        """The findings in plain sentences, with the numbers they rest on."""
        out = []
        for speed in self.options["speeds"]:
            fit = self.fits.get(("single", speed))
            if fit is None:
                continue
            caps = [(fam, deg) for (fam, sp, deg), v in self.at_envelope.items() if sp == speed and v["capsized"]]
            total = [(fam, deg) for (fam, sp, deg) in self.at_envelope if sp == speed]
            out.append(f"At motor speed {speed:g} rad/s the excitation calibrated to the free envelope capsizes the "
                       f"model in {len(caps)} of {len(total)} barrier cases (barrier angles x excitation families).")
            edges = self.edges.get(("single", speed, -10), [])
            if edges:
                e = edges[-1]
                sd = fit.level_sd
                gap = (fit.level - e["upper"]) / sd if sd > 0 else math.nan
                lo, hi = e.get("upper_free_lowest", math.nan), e.get("upper_free_peak", math.nan)
                inside = e["lower"] <= fit.level <= e["upper"]
                out.append(
                    f"Single frequency at -10 deg: one impact per period without capsize and a peak below the free "
                    f"roll for F = {e['lower']:.2f} .. {e['upper']:.2f} 1/s^2 (edges resolved to "
                    f"{e['upper_resolution']:.3f} 1/s^2; ended by {e['ended_by']}); the free envelope needs F = "
                    f"{fit.level:.2f} +/- {sd:.2f} 1/s^2, " +
                    ("inside the band." if inside else
                     f"{gap:.1f} standard errors above the band's end, where the free roll spans "
                     f"{_deg(lo):.1f} .. {_deg(hi):.1f} deg instead of {_deg(fit.target[0]):g} .. "
                     f"{_deg(fit.target[1]):g} deg."))
            w40 = {fam: self.windows.get((fam, speed, -40), []) for fam in self.options["families"]}
            meets = [fam for fam, w in w40.items() if any(a <= self.fits[(fam, speed)].level <= b for a, b in w)]
            out.append(f"At -40 deg the level of the free envelope shows the reported picture (one impact per "
                       f"period, the largest roll between 40 deg and the free maximum) for "
                       f"{'no excitation family' if not meets else 'the family ' + ', '.join(meets)}; it is "
                       "shown " +
                       "; ".join(f"with the {FAMILIES[f]} " + (" and ".join(_span(a, b) for a, b in w)
                                                                 if w else "at no level")
                                 for f, w in w40.items()) + ".")
        c = self.check
        out.append(f"The free roll of 56 deg needs a single {c['omega']:g} rad/s moment of {c['simulated']:.3f} 1/s^2 "
                   f"(simulated; harmonic balance {c['balance']:.3f}, one-term balance {c['one_term']:.2f}); the ship's "
                   f"free roll frequency at that amplitude is {c['backbone']:.2f} rad/s, far below the forcing.")
        r = self.readings.get(2.4)
        if r:
            out.append(f"With alpha0 = 1 the moment is pi h / lambda = {r['reading']['pi_h_over_lambda']:.2f} rad: a wave "
                       f"slope k a of {r['reading']['amplitude']['slope']:.2f} rad if h is the wave amplitude (as the "
                       f"paper says), {r['reading']['slope']['slope']:.2f} rad if pi h / lambda is read as the slope; "
                       f"a wave that does not break (steepness {r['reading']['breaking_steepness']:.3f} in the "
                       f"{paper.TANK_DEPTH:g} m tank) caps the moment at {r['ceiling']['amplitude']:.2f} or "
                       f"{r['ceiling']['slope']:.2f} 1/s^2 and the free roll at "
                       f"{_deg(r['ceiling_roll']['amplitude']):.1f} or {_deg(r['ceiling_roll']['slope']):.1f} deg.")
        if self.bands:
            ref = self.bands[0]
            changed = [b for b in self.bands[1:] if _outcome_changes(ref, b)]
            assumed = [b["variant"].label for b in changed if not b["variant"].hypothesis]
            hyp = [b["variant"].label for b in changed if b["variant"].hypothesis]
            no40 = all(b["laws"][0]["at_envelope"][-40][0] for b in self.bands)
            out.append("Of the assumptions, " + (", ".join(assumed) if assumed else "none") +
                       (" changes" if len(assumed) == 1 else " change") + " the outcome at -10 deg (whether the "
                       "calibrated level lies inside the band); " +
                       (f"of the restoring shapes (a hypothesis), {', '.join(hyp)} do. " if hyp else
                        "no restoring shape tried does. ") +
                       ("No variant keeps -40 deg from capsizing at the envelope level." if no40 else
                        "Some variant keeps -40 deg from capsizing at the envelope level."))
        consistent = self.consistent()
        out.append("Verdict: " + (
            "an excitation family meets both the free envelopes and every reported barrier case at its calibrated "
            "level." if consistent else
            "with the paper's coefficients held fixed, no excitation family tried meets both the free envelopes and "
            "the barrier observations: the level that gives the free roll capsizes the model at the barrier, or "
            "misses what the paper reports there, and the levels at which the barrier cases look as reported give a "
            "smaller free roll than measured. Changing the restoring curve's shape could move this, but choosing it "
            "to fit would be tuning: it needs a measured restoring curve."))
        return out

    def consistent(self) -> bool:
        """Whether some family, at its calibrated level, shows what the paper reports at every barrier angle of
        motor speed 2.4 rad/s (the speed with a description per angle)."""
        for fam in self.options["families"]:
            fit = self.fits.get((fam, 2.4))
            if fit is None:
                continue
            if all(any(a <= fit.level <= b for a, b in self.windows.get((fam, 2.4, round(_deg(x))), []))
                   for x in paper.BARRIER_ANGLES):
                return True
        return False

    # ------------------------------------------------------------------ the report
    def report(self) -> str:
        """The study as a Markdown document."""
        L = ["# The reference tank experiments: a consistency study", ""]
        L += ["## Verdict", ""] + [f"- {s}" for s in self.verdict()] + [""]
        L += self._calibration_lines()
        L += self._check_lines()
        L += self._reading_lines()
        L += self._edge_lines()
        L += self._envelope_lines()
        L += self._comparison_lines()
        L += self._band_lines()
        L += self._method_lines()
        return "\n".join(L) + "\n"

    def _calibration_lines(self) -> list[str]:
        """The fitted levels and constant moments."""
        L = ["## Calibration of the excitation to the free envelopes", "",
              "Level F (principal moment amplitude) and constant moment c fitted so that the settled free roll spans "
              f"the reported range; standard errors with each angle read to {_deg(paper.READING_SD):g} deg.", "",
              "| family | motor speed [rad/s] | reported [deg] | F [1/s^2] | c [1/s^2] | simulated [deg] |",
              "| --- | --- | --- | --- | --- | --- |"]
        for (fam, speed), f in self.fits.items():
            L.append(f"| {FAMILIES[fam]} | {speed:g} | {_deg(f.target[0]):g} .. {_deg(f.target[1]):g} | "
                     f"{f.level:.3f} +/- {f.level_sd:.3f} | {f.constant:+.3f} +/- {f.constant_sd:.3f} | "
                     f"{_deg(f.fitted[0]):.2f} .. {_deg(f.fitted[1]):.2f} |")
        return L

    def _check_lines(self) -> list[str]:
        """The single-frequency moment against the harmonic balance."""
        L = []
        c = self.check
        L += ["", "## The single-frequency moment for a 56 deg steady roll", "",
              "| method | moment [1/s^2] |", "| --- | --- |",
              f"| simulation (shiproll.simulate, waves built up, settled half range) | {c['simulated']:.4f} |",
              f"| harmonic balance, {c['balance_harmonics']} harmonics (shiproll.resonance.balance_moment) | "
              f"{c['balance']:.4f} |",
              f"| one-term harmonic balance (describing function) | {c['one_term']:.4f} |", "",
              f"Simulated against the harmonic balance: {100 * c['difference']:+.3f} %. The balanced motion "
              f"{'sticks' if c['balance_sticks'] else 'never sticks'} at its turning points. Free undamped roll "
              f"frequency at {_deg(c['half_range']):.0f} deg (backbone): {c['backbone']:.3f} rad/s.", ""]
        return L

    def _reading_lines(self) -> list[str]:
        """The calibrated moment as a tank wave under both readings of ``h``."""
        L = ["## The calibrated moment as a tank wave: the two readings of h", "",
              "The slope formula gives F = alpha0 omega_n^2 pi h / lambda. Read with h the wave amplitude (as the "
              "paper says), the wave slope is k a = 2 pi h / lambda and the steepness H / lambda = 2 h / lambda; read "
              "with pi h / lambda as the slope (h then the wave height), k a = pi h / lambda and H / lambda = "
              "h / lambda. With alpha0 = 1:", "",
              "| motor speed [rad/s] | F (single) [1/s^2] | pi h / lambda [rad] | k a, h the amplitude [rad] | "
              "k a, pi h / lambda the slope [rad] | H / lambda (amplitude / slope reading) | breaking H / lambda | "
              "ceiling F (amplitude / slope reading) [1/s^2] | deep water | free roll at the ceiling [deg] |",
              "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
        for speed, r in self.readings.items():
            w = r["reading"]
            L.append(f"| {speed:g} | {r['level']:.2f} | {w['pi_h_over_lambda']:.3f} | {w['amplitude']['slope']:.3f} | "
                     f"{w['slope']['slope']:.3f} | {w['amplitude']['steepness']:.3f} / {w['slope']['steepness']:.3f} | "
                     f"{w['breaking_steepness']:.3f} | {r['ceiling']['amplitude']:.2f} / {r['ceiling']['slope']:.2f} | "
                     f"{r['ceiling_deep']['amplitude']:.2f} / {r['ceiling_deep']['slope']:.2f} | "
                     f"+/-{_deg(r['ceiling_roll']['amplitude']):.1f} / +/-{_deg(r['ceiling_roll']['slope']):.1f} |")
        return L

    def _edge_lines(self) -> list[str]:
        """The band edges at -10 deg."""
        L = ["", "## Band edges at -10 deg", "",
              "Levels with one impact per period, no capsize and a peak below the free roll (waves built up from "
              "rest); each edge refined by the ensemble on a finer grid between the coarse levels.", "",
              "| family | motor speed [rad/s] | band [1/s^2] | resolution [1/s^2] | ended by | free roll at the upper "
              "edge [deg] | envelope level F [1/s^2] |", "| --- | --- | --- | --- | --- | --- | --- |"]
        for (fam, speed, deg), edges in self.edges.items():
            f = self.fits[(fam, speed)]
            for e in edges or [None]:
                if e is None:
                    L.append(f"| {FAMILIES[fam]} | {speed:g} | none | - | - | - | {f.level:.2f} |")
                    continue
                fr = (f"{_deg(e['upper_free_lowest']):.1f} .. {_deg(e['upper_free_peak']):.1f}"
                      if "upper_free_peak" in e else "-")
                L.append(f"| {FAMILIES[fam]} | {speed:g} | {e['lower']:.3f} .. {e['upper']:.3f} | "
                         f"{e['lower_resolution']:.3f} / {e['upper_resolution']:.3f} | {e['ended_by']} | {fr} | "
                         f"{f.level:.2f} |")
        return L

    def _envelope_lines(self) -> list[str]:
        """The outcome at the level of the free envelope."""
        L = ["", "## At the level of the free envelope", "",
              "| family | motor speed [rad/s] | barrier [deg] | outcome | impacts per period | peak [deg] | "
              "capsizing initial conditions |", "| --- | --- | --- | --- | --- | --- | --- |"]
        for (fam, speed, deg), v in self.at_envelope.items():
            outcome = f"capsize at t = {v['capsize_time']:.1f} s" if v["capsized"] else "survives"
            ipp = "-" if v["capsized"] else f"{v['impacts_per_period']:.2f}"
            pk = "-" if v["capsized"] else f"{_deg(v['peak']):.1f}"
            frac = "-" if math.isnan(v["capsize_fraction"]) else f"{v['capsize_fraction']:.0%}"
            L.append(f"| {FAMILIES[fam]} | {speed:g} | {deg} | {outcome} | {ipp} | {pk} | {frac} |")
        return L

    def _comparison_lines(self) -> list[str]:
        """The qualitative comparison with what the paper reports."""
        L = ["", "## Against what the paper reports (qualitative)", "",
              "| motor speed [rad/s] | barrier [deg] | the paper reports | the model at the envelope level | "
              "levels where the model shows the reported picture (single frequency) | free roll there [deg] |",
              "| --- | --- | --- | --- | --- | --- |"]
        for row in self.comparison_rows():
            L.append("| " + " | ".join(row) + " |")
        return L

    def _band_lines(self) -> list[str]:
        """The uncertainty bands and the restoring-shape hypothesis (none without bands)."""
        L = []
        if self.bands:
            for hyp in (False, True):
                rows = [b for b in self.bands if b["variant"].hypothesis == hyp or b["variant"].group == "reference"]
                L += ["", "## Restoring shape through the 82 deg zero: a hypothesis, not the reproduction" if hyp else
                      "## Uncertainty bands: each assumption changed, the excitation calibrated again", ""]
                if hyp:
                    L += ["G = omega_n^2 phi (1 - u)(1 + s u), u = (phi / 82 deg)^2; the paper's quintic is s = "
                          f"{paper.PAPER_SHAPE:.3f}. The paper fixes the curve only by its slope and its zero; the "
                          "shape needs a measured restoring curve, and choosing it to fit would be tuning.", ""]
                L += ["| assumption | variant | envelope level F [1/s^2] | band at -10 deg [1/s^2] (resolution) | "
                      "inside the band | -40 deg: levels with one impact per period | outcome at F: -40 / -30 / -20 / "
                      "-10 deg |", "| --- | --- | --- | --- | --- | --- | --- |"]
                for b in rows:
                    L.append(_band_row(b))
        return L

    def _method_lines(self) -> list[str]:
        """How the study was computed, and its notes."""
        L = ["", "## Method", "",
              f"Outcome maps: sr.ensemble.run_systems (lockstep RK4, 128 steps per principal period), every barrier "
              f"angle and level one system; waves built up over {len(self.options.get('ramp', (0.5, 0.75, 0.9)))} "
              f"stages from rest, then {SETTLE_UNITS} build-up units of settling and {MEASURE_UNITS} of measuring. "
              f"Initial conditions: a grid over the accessible range released into the full moment; the share that "
              f"capsizes is the uncertainty of a finite record. Level step {self.options['step']:g} 1/s^2. "
              f"Computed in {self.elapsed:.0f} s."]
        L += [f"- {n}" for n in self.notes]
        return L

    def comparison_rows(self) -> list[list[str]]:
        """Rows of the qualitative comparison table (strings)."""
        rows = []
        for speed in self.options["speeds"]:
            angles = [round(_deg(b)) for b in paper.BARRIER_ANGLES]
            for deg in angles:
                key = (speed, deg) if (speed, deg) in REPORTED else (speed, None)
                if key not in REPORTED:
                    continue
                outs = []
                for fam in self.options["families"]:
                    v = self.at_envelope.get((fam, speed, deg))
                    if v is None:
                        continue
                    outs.append(f"{fam}: " + ("capsize" if v["capsized"] else
                                              f"{v['impacts_per_period']:.2f} impacts/period, peak {_deg(v['peak']):.0f}"))
                w = self.windows.get(("single", speed, deg), [])
                ds = self.maps.get(("single", speed))
                free = []
                if ds is not None:
                    fr = map_row(ds, None)
                    for a, b in w:
                        k = int(np.argmin(np.abs(ds.level.values - b)))
                        free.append(f"{_deg(float(fr.lowest_angle[k])):.0f} .. {_deg(float(fr.peak_angle[k])):.0f}")
                extra = ""
                if deg == -10 and speed in self.dwell:
                    d = self.dwell[speed]
                    extra = (f"; at F = {d['level']:.2f} the positive peak stays within 1 deg of its top for "
                             f"{d['dwell']:.2f} s (free roll: {d['free_dwell']:.2f} s)")
                if speed == 2.8 and ds is not None:
                    r = map_row(ds, math.radians(deg))
                    hit = (~r.capsized.values) & (r.impacts_per_period.values > 0)
                    per = r.response_period.values[hit]
                    if per.size:
                        extra += (f"; surviving impact motions: {int(np.sum(per == 1))} levels period-1, "
                                  f"{int(np.sum(per > 1))} period-q > 1, {int(np.sum(per == 0))} not periodic")
                rows.append([f"{speed:g}", str(deg), REPORTED[key], "; ".join(outs),
                             (", ".join(_span(a, b)[3:] for a, b in w) if w else "none") + extra,
                             ", ".join(free) if free else "-"])
        return rows


def _outcome_changes(ref, b):
    """Whether a variant moves the calibrated level into the -10 deg band (the reference has it outside)."""
    def inside(r):
        f = r["fit"].level
        return any(e["lower"] <= f <= e["upper"] for e in r["laws"][0]["edges"])
    return inside(b) != inside(ref)


def _band_row(b):
    v, f = b["variant"], b["fit"]
    edges, inside, l40, at = [], [], [], []
    for law in b["laws"]:
        for e in law["edges"]:
            res = "end of grid" if math.isnan(e["upper_resolution"]) else f"{e['upper_resolution']:.3f}"
            edges.append(f"{e['lower']:.2f} .. {e['upper']:.2f} ({res})")
        inside.append(any(e["lower"] <= f.level <= e["upper"] for e in law["edges"]))
        l40.append(law["impact_levels_40"])
        at.append(" / ".join("capsize" if c else f"{i:.2f}, {_deg(p):.0f} deg" for c, i, p in law["at_envelope"].values()))
    n = len(b["laws"])
    in_txt = "yes" if all(inside) else ("no" if not any(inside) else f"{sum(inside)} of {n} seeds")
    lv = [x for x in l40 if x]
    l40_txt = (f"F = {min(min(x) for x in lv):.1f} .. {max(max(x) for x in lv):.1f}" if lv else "none")
    uniq = list(dict.fromkeys(edges))
    edge_txt = "; ".join(uniq[:2]) + (f" (and {len(uniq) - 2} more seeds)" if len(uniq) > 2 else "") if uniq else "none"
    return (f"| {v.group} | {v.label} | {f.level:.2f} +/- {f.level_sd:.2f} | {edge_txt} | {in_txt} | {l40_txt} | "
            f"{sorted(set(at))[0] if len(set(at)) == 1 else '; '.join(sorted(set(at)))} |")


def _dwell(model, fit, level, speed):
    """Time per period the positive peak stays within 1 deg of its top [s], at -10 deg and without a barrier."""
    import numpy as np

    out = []
    for angle in (math.radians(-10.0), None):
        res, t_full = settled_run(model, "single", speed, level, fit.constant / fit.level * level,
                                  paper.barrier(angle), t_eval=None)
        if res is None:
            return None
        unit = build_up_unit("single", speed)
        t0 = t_full + SETTLE_UNITS * unit
        T1 = math.pi / speed
        tt = np.arange(t0, res.t[-1], 1e-3)
        phi = np.interp(tt, res.t, res.phi)
        top = phi.max()
        out.append(float(np.sum(phi > top - math.radians(1.0))) * 1e-3 / ((tt[-1] - tt[0]) / T1))
    return {"level": level, "dwell": out[0], "free_dwell": out[1]}


def run_study(*, speeds=paper.MOTOR_SPEEDS, families=tuple(FAMILIES), step=0.5, top=1.4, initial=True, bands=True,
              shapes=SHAPES, seeds=(0, 1, 2, 3, 4), refine=16, harmonics=15, progress=None) -> StudyResult:
    """Run the consistency study.

    Parameters
    ----------
    speeds : sequence of float
        Motor speeds [rad/s] (keys of :data:`~.paper.ENVELOPES`).
    families : sequence of str
        Excitation families (:data:`~.families.FAMILIES`).
    step : float
        Level step of the maps [1/s^2].
    top : float
        The maps run up to ``top`` times the largest calibrated level.
    initial : bool
        Also the initial-condition group of the maps (capsizing fraction).
    bands : bool
        Run the uncertainty bands (motor speed 2.4 rad/s, single frequency).
    shapes : sequence of float
        Restoring shapes of the hypothesis.
    seeds : sequence of int
        Seeds of the random restitution.
    refine : int
        Levels between coarse levels when the band edges are refined.
    harmonics : int
        Harmonics of the balance of the single-frequency check.
    progress : callable, optional
        Called with a line of text as each part starts.

    Returns
    -------
    StudyResult

    Examples
    --------
    >>> from shiproll.tank_study import run_study
    >>> r = run_study(speeds=(2.4,), families=("single",), step=2.0, initial=False, bands=False)  # doctest: +SKIP
    >>> print(r.report())                                                                          # doctest: +SKIP
    """
    say = progress or (lambda s: None)
    started = time.perf_counter()
    model = paper.paper_model()
    say("single-frequency check: simulation against the harmonic balance")
    check = single_frequency_check(model, 2.4, harmonics=harmonics)
    fits, readings, maps, edges, windows, at_env, dwell = {}, {}, {}, {}, {}, {}, {}
    for speed in speeds:
        for fam in families:
            say(f"calibrating the level and mean to the free envelope: {FAMILIES[fam]}, motor speed {speed:g} rad/s")
            fits[(fam, speed)] = calibrate(model, fam, speed)
        f = fits.get(("single", speed)) or calibrate(model, "single", speed)
        w = 2.0 * speed
        ceiling = breaking_ceiling(w)
        roll = {k: 0.5 * float(np.diff(settled_envelope(model, "single", speed, v))[0]) for k, v in ceiling.items()}
        readings[speed] = {"level": f.level, "reading": wave_reading(f.level, w), "ceiling": ceiling,
                           "ceiling_deep": breaking_ceiling(w, depth=math.inf), "ceiling_roll": roll}
    for speed in speeds:
        for fam in families:
            fit = fits[(fam, speed)]
            levels = np.union1d(np.arange(step, top * fit.level + 1e-9, step), [fit.level])
            say(f"outcome maps: {FAMILIES[fam]}, motor speed {speed:g} rad/s, {len(levels)} levels x "
                f"{len(paper.BARRIER_ANGLES) + 1} barrier settings (ensemble)")
            ratio = fit.constant / fit.level
            ds = outcome_maps(model, fam, speed, levels, constant_ratio=ratio, initial=initial)
            ds.attrs["envelope_level"], ds.attrs["envelope_level_sd"] = fit.level, fit.level_sd
            ds.attrs["envelope_constant"] = fit.constant
            ceil = breaking_ceiling(2.0 * speed)
            ds.attrs["ceiling_amplitude_reading"], ds.attrs["ceiling_slope_reading"] = ceil["amplitude"], ceil["slope"]
            maps[(fam, speed)] = ds
            k = int(np.argmin(np.abs(levels - fit.level)))
            for b in paper.BARRIER_ANGLES:
                deg = round(_deg(b))
                r = map_row(ds, b)
                at_env[(fam, speed, deg)] = {
                    "capsized": bool(r.capsized[k]), "capsize_time": float(r.capsize_time[k]),
                    "impacts_per_period": float(r.impacts_per_period[k]), "peak": float(r.peak_angle[k]),
                    "capsize_fraction": float(r.capsize_fraction[k]) if "capsize_fraction" in r else math.nan}
                windows[(fam, speed, deg)] = paper_window(ds, b, speed)
            if fam == "single" or speed == 2.4:
                say(f"band edges at -10 deg: {FAMILIES[fam]}, motor speed {speed:g} rad/s")
                edges[(fam, speed, -10)] = band_edges(model, fam, speed, math.radians(-10.0), ds,
                                                      constant_ratio=ratio, refine=refine)
            if fam == "single" and edges[(fam, speed, -10)]:
                dwell[speed] = _dwell(model, fit, edges[(fam, speed, -10)][-1]["upper"], speed)
    band_rows = []
    if bands:
        for v in variants(shapes, seeds):
            say(f"uncertainty band: {v.group}: {v.label}")
            band_rows.append(run_variant(v, 2.4, step=step, refine=refine))
    out = StudyResult({"speeds": tuple(speeds), "families": tuple(families), "step": step, "initial": initial},
                      check, fits, readings, maps, edges, windows, at_env, dwell, band_rows)
    out.elapsed = time.perf_counter() - started
    return out
