"""Command line for measured records: ``shiproll analyze`` and the ``shiproll identify ...`` commands.

Registered by :mod:`shiproll.cli`. Angles on the command line are in degrees where an option
ends in ``-deg``; the record's angle unit is given by ``--angle-units``.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import numpy as np
import typer
from rich.markup import escape
from rich.table import Table

from ._common import AngleColumn, AngleUnits, TimeColumn, console, fail, load_angle_record, options_command, save_figure
from ._common import agg as _agg
from ._common import num as _num

if TYPE_CHECKING:
    import xarray as xr

    from ..analysis.steady import SteadyState


@dataclass(frozen=True, kw_only=True)
class AnalyzeOptions:
    """The options of ``shiproll analyze``, as given (the barrier in degrees)."""

    record: Annotated[Path, typer.Argument(help="CSV record with a header line")]
    angle_column: AngleColumn = "phi"
    angle_units: AngleUnits = "rad"
    time_column: TimeColumn = "time"
    barrier_deg: Annotated[float, typer.Option(
        "--barrier-deg", help="barrier angle [deg]: detect and mark impacts")] = None
    period: Annotated[float, typer.Option(
        "--period", help="forcing period [s]: steady state and impacts per period")] = None
    max_scale: Annotated[int, typer.Option(
        "--max-scale", help="largest wavelet scale (1..N); by default up to twice the dominant period")] = None
    nan_policy: Annotated[str, typer.Option(
        "--nan-policy", help="raise, drop or interpolate missing values")] = "raise"
    resample: Annotated[bool, typer.Option("--resample", help="interpolate onto a uniform time grid")] = False
    output: Annotated[Path, typer.Option(
        "-o", "--output", help="folder for report.json and PNGs")] = Path("shiproll-analysis")

    @property
    def barrier_angle(self) -> float | None:
        """The barrier angle [rad], None without a barrier."""
        return math.radians(self.barrier_deg) if self.barrier_deg is not None else None


@dataclass(frozen=True)
class RecordAnalysis:
    """A roll record and what ``shiproll analyze`` found in it (angles in rad)."""

    t: np.ndarray
    phi: np.ndarray
    record: xr.Dataset
    spectrum: xr.Dataset
    scalogram: xr.Dataset
    velocity_method: str
    impacts: xr.Dataset | None
    steady: SteadyState | None


@options_command(AnalyzeOptions)
def analyze(o: AnalyzeOptions):
    """Analyse a roll record: spectrum, scalogram, phase portrait, impacts; writes report.json and PNGs."""
    t, phi, ds = load_angle_record(o.record, o.angle_column, o.angle_units, o.time_column, o.nan_policy, o.resample)
    if o.max_scale is not None and o.max_scale < 1:
        fail(f"--max-scale must be at least 1, got {o.max_scale}")
    if o.period is not None and not o.period > 0:
        fail(f"--period must be positive [s], got {o.period}")
    try:
        a = _analyse(o, t, phi, ds)
    except ValueError as exc:
        fail(str(exc))
    o.output.mkdir(parents=True, exist_ok=True)
    _agg()
    report = _report(o, a)
    report["files"] += _figures(o, a)
    if a.impacts is not None:
        report["impacts"] = _impacts_report(o, a, report["files"])
    if a.steady is not None:
        st = a.steady
        report["steady_state"] = {"steady": bool(st.steady), "start_time_s": _num(st.start_time),
                                  "amplitude_rad": _num(st.amplitude), "mean_rad": _num(st.mean),
                                  "message": st.message}
    (o.output / "report.json").write_text(json.dumps(report, indent=2))
    _print_analysis(report, o.output)


def _analyse(o: AnalyzeOptions, t, phi, ds) -> RecordAnalysis:
    """The spectrum, the scalogram, the velocity's method, the impacts and the steady state of the record."""
    from .. import analysis

    spec = analysis.spectrum(t, phi, n_peaks=3)
    scales = analysis.record_scales(t, phi) if o.max_scale is None else np.arange(1, o.max_scale + 1)
    scal = analysis.scalogram(t, phi, scales=scales, method="fft", units=ds.roll_angle.attrs.get("units", "rad"))
    speed_how = analysis.velocity(t, phi)[1]
    table = analysis.detect_impacts(t, phi, o.barrier_angle) if o.barrier_deg is not None else None
    steady = analysis.steady_state(t, phi, o.period) if o.period is not None else None
    return RecordAnalysis(t, phi, ds, spec, scal, speed_how, table, steady)


def _report(o: AnalyzeOptions, a: RecordAnalysis) -> dict:
    """The record's summary: samples, angles, spectral peaks, the scalogram's ridge (and what it misses)."""
    t, phi, spec, scal = a.t, a.phi, a.spectrum, a.scalogram
    report = {
        "source": str(o.record), "samples": int(t.size),
        "sampling_interval_s": float(a.record.attrs["sampling_interval"]), "duration_s": float(t[-1] - t[0]),
        "roll_angle_rad": {"min": float(phi.min()), "max": float(phi.max()), "mean": float(phi.mean()),
                           "std": float(phi.std())},
        "spectrum_peaks": [{"omega_rad_s": float(w), "freq_hz": float(w / (2 * math.pi)), "amplitude_rad": float(amp),
                            "prominence_rad": float(p)}
                           for w, amp, p in zip(spec.peak_omega.values, spec.peak_amplitude.values,
                                              spec.peak_prominence.values)],
        "spectrum_noise_floor_rad": float(spec.attrs["noise_floor"]),
        "phase_portrait_velocity": a.velocity_method,
        "scalogram": {"scales": [1, float(scal.scale[-1])], "n_scales": int(scal.sizes["scale"]), "wavelet": "morl",
                      "ridge_pseudo_period_s": float(scal.pseudo_period[int(scal.magnitude.mean("time").argmax("scale"))])},
        "files": [],
    }
    note = _scalogram_note(a)
    if note is not None:
        report["scalogram"]["note"] = note
    return report


def _scalogram_note(a: RecordAnalysis) -> str | None:
    """What to pass where the main spectral period lies beyond the scalogram's largest pseudo-period."""
    from ..analysis import period_to_scale

    spec, scal = a.spectrum, a.scalogram
    if not spec.sizes["peak"]:
        return None
    main_period = 2 * math.pi / float(spec.peak_omega[0])
    if not main_period > float(scal.pseudo_period[-1]):
        return None
    need = int(math.ceil(1.5 * float(period_to_scale(main_period, float(a.record.attrs["sampling_interval"])))))
    return (f"the main spectral period {main_period:.3g} s lies beyond the largest pseudo-period "
            f"{float(scal.pseudo_period[-1]):.3g} s of scales 1..{float(scal.scale[-1]):g}; pass --max-scale {need} "
            "(or leave it out) to see it")


def _figures(o: AnalyzeOptions, a: RecordAnalysis) -> list[str]:
    """The time history, spectrum, scalogram and phase portrait as PNG files; their names."""
    from ..plotting import records as pr

    t, phi, name, out, barrier = a.t, a.phi, o.record.name, o.output, o.barrier_angle
    return [save_figure(pr.time_history(t, phi, title=name, barrier_angle=barrier), out / "time_history.png"),
            save_figure(pr.spectrum(a.spectrum, title=name), out / "spectrum.png"),
            save_figure(pr.scalogram(a.scalogram, title=name), out / "scalogram.png"),
            save_figure(pr.phase_portrait(t, phi, title=name, barrier_angle=barrier), out / "phase_portrait.png")]


def _impacts_report(o: AnalyzeOptions, a: RecordAnalysis, files: list) -> dict:
    """The impacts' summary; their table (impacts.csv) and figure written and added to ``files``."""
    from .. import analysis
    from ..plotting import records as pr

    table = a.impacts
    e = table.restitution.values
    out = {"barrier_angle_rad": o.barrier_angle, "count": int(e.size), "rejected": int(table.attrs["n_rejected"]),
           "restitution_mean": _num(e.mean()) if e.size else None,
           "restitution_std": _num(e.std(ddof=1)) if e.size > 1 else None}
    _write_impacts_csv(table, o.output / "impacts.csv")
    files.append("impacts.csv")
    files.append(save_figure(pr.impacts(a.t, a.phi, table, title=o.record.name), o.output / "impacts.png"))
    if o.period is not None and e.size:
        ipp = analysis.impacts_per_period(table.impact_time.values, o.period, t_start=a.t[0], t_end=a.t[-1])
        out["impacts_per_period"] = float(ipp.impacts_per_period)
    return out


def _write_impacts_csv(table, path: Path) -> None:
    cols = ("impact_time", "impact_angle", "velocity_before", "velocity_after", "restitution")
    header = "time,angle,velocity_before,velocity_after,restitution"
    rows = np.column_stack([table[c].values for c in cols]) if table.sizes["impact"] else np.zeros((0, 5))
    lines = [header] + [",".join(repr(float(x)) for x in row) for row in rows]
    path.write_text("\n".join(lines) + "\n")


def _print_analysis(report: dict, output: Path) -> None:
    tab = Table(title=escape(f"record {Path(report['source']).name}"))
    tab.add_column("quantity")
    tab.add_column("value", justify="right")
    tab.add_row("samples / duration", f"{report['samples']} / {report['duration_s']:.3f} s")
    r = report["roll_angle_rad"]
    tab.add_row("roll min / max \\[deg]", f"{math.degrees(r['min']):.3f} / {math.degrees(r['max']):.3f}")
    for k, p in enumerate(report["spectrum_peaks"], 1):
        tab.add_row(f"spectral peak {k}", f"{p['omega_rad_s']:.4f} rad/s, {math.degrees(p['amplitude_rad']):.3f} deg")
    tab.add_row("scalogram ridge", f"{report['scalogram']['ridge_pseudo_period_s']:.3f} s pseudo-period")
    if "impacts" in report:
        i = report["impacts"]
        mean = "-" if i["restitution_mean"] is None else f"{i['restitution_mean']:.3f}"
        tab.add_row("impacts / mean e", f"{i['count']} / {mean}")
    if "steady_state" in report:
        tab.add_row("steady state", escape(report["steady_state"]["message"]))
    console.print(tab)
    if "note" in report["scalogram"]:
        console.print(f"note: {escape(report['scalogram']['note'])}")
    console.print(f"report.json and {len(report['files'])} files in [bold]{output}[/]")


def register(app) -> None:
    """Add ``analyze`` to the ``shiproll`` typer app."""
    app.command("analyze")(analyze)
