"""Scenario files: a TOML description of model, excitation, barrier and run, validated with pydantic.

Angles in a scenario are in degrees where the key says ``_deg`` and in radians otherwise; unknown keys
are refused. Errors name the file, the dotted path of the key and the fix.

Example (``examples/tank_barrier_-20deg.toml``)::

    name = "tank, barrier at -20 deg"
    [model]
    omega_n = 4.2
    zeta = 0.14
    quadratic_damping = 0.05
    coulomb = 0.84
    capsize_angle_deg = 82
    [[excitation.waves.components]]
    amplitude = 0.25
    motor_speed = 2.4
    [barrier]
    angle_deg = -20
    restitution = 0.73
    [simulation]
    t_end = 60.0
"""

from __future__ import annotations

import math
import tomllib
from pathlib import Path
from typing import Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

from .barrier import Barrier, ExponentialRestitution, RandomRestitution, TabulatedRestitution
from .excitation import ConstantMoment, HarmonicMoment, IrregularSea, WaveComponent, WaveExcitation
from .model import GZCurve, RollModel
from .waves import HullMomentTable, ModelWithWaveMoment, TankSlope


class ScenarioError(ValueError):
    """A scenario file that cannot be used; the message says where and how to fix it."""


class _Spec(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


def _one_of(values: dict, names: tuple, required: bool = True):
    given = [n for n in names if values.get(n) is not None]
    if len(given) > 1 or (required and not given):
        raise ValueError(f"give exactly one of {', '.join(names)}; got {', '.join(given) or 'none'}")
    return given[0] if given else None


def _radians(name: str, value, limit: float, what: str):
    """A radian key's value, or an error naming the ``_deg`` key when it cannot be ``what`` in radians."""
    if value is not None and abs(value) > limit:
        raise ValueError(
            f"{name} = {value:g} is in radians, which makes {math.degrees(value):.0f} deg, beyond any {what} "
            f"(|{name}| <= {limit:.3g} rad); if you meant degrees write {name}_deg = {value:g}")
    return value


def _angle(values: dict, name: str, default=None):
    rad, deg = values.get(name), values.get(f"{name}_deg")
    if rad is not None and deg is not None:
        raise ValueError(f"give {name} [rad] or {name}_deg [deg], not both")
    if deg is not None:
        return math.radians(deg)
    return default if rad is None else rad


class GZTableSpec(_Spec):
    angle_deg: list[float] = Field(min_length=2, description="heel angles [deg]")
    gz: list[float] = Field(min_length=2, description="righting arm [m]")
    scale: float = Field(gt=0, description="displacement * g / inertia [1/(m s^2)]")


class WaveMomentSpec(_Spec):
    """The hull's roll excitation moment per unit wave amplitude, F4 about G, against frequency and heading."""

    total_inertia: float = Field(gt=0, description="I_total of the roll model [kg m^2]")
    omega: list[float] = Field(min_length=2, description="wave frequencies [rad/s], increasing")
    heading_deg: list[float] = Field([90.0], min_length=1, description="wave headings [deg], 90: beam seas from "
                                     "starboard to port")
    f4_real: list[list[float]] = Field(description="Re F4 [N m/m], one row per heading (Capytaine's exp(-i omega t): "
                                       "the moment Re(F4 a exp(-i omega t)) in the wave a cos(omega t) at G)")
    f4_imag: list[list[float]] = Field(description="Im F4 [N m/m], one row per heading")

    @model_validator(mode="after")
    def _shape(self):
        n, m = len(self.omega), len(self.heading_deg)
        for name in ("f4_real", "f4_imag"):
            rows = getattr(self, name)
            if len(rows) != m or any(len(r) != n for r in rows):
                raise ValueError(f"{name} needs {m} row(s) (one per heading) of {n} values (one per frequency)")
        if any(b <= a for a, b in zip(self.omega, self.omega[1:])) or self.omega[0] <= 0:
            raise ValueError("omega must be positive and increase strictly")
        return self

    def build(self) -> HullMomentTable:
        f4 = np.asarray(self.f4_real) + 1j * np.asarray(self.f4_imag)
        return HullMomentTable(self.omega, np.radians(self.heading_deg), f4, self.total_inertia)


class ModelSpec(_Spec):
    omega_n: float = Field(gt=0, description="natural frequency [rad/s]")
    zeta: float = Field(0.0, ge=0, description="linear damping ratio [1]")
    quadratic_damping: float = Field(0.0, ge=0, description="a [1/rad]")
    cubic_damping: float = Field(0.0, ge=0, description="b3 [s/rad^2]")
    coulomb: float = Field(0.0, ge=0, description="M_f [1/s^2]")
    capsize_angle: float | None = Field(None, gt=0, description="[rad], below pi")
    capsize_angle_deg: float | None = Field(None, gt=0, lt=180, description="[deg]")
    restoring: dict[int, float] | None = Field(None, description="{power: coefficient} beyond omega_n^2 phi")
    gz_table: GZTableSpec | None = None
    wave_moment: WaveMomentSpec | None = None

    @model_validator(mode="after")
    def _restoring_kind(self):
        _one_of(self.__dict__, ("capsize_angle", "capsize_angle_deg", "restoring", "gz_table"), required=False)
        _radians("capsize_angle", self.capsize_angle, math.pi, "capsize angle")
        return self

    def build(self) -> RollModel:
        damping = dict(zeta=self.zeta, quadratic_damping=self.quadratic_damping,
                       cubic_damping=self.cubic_damping, coulomb=self.coulomb)
        phic = _angle(self.__dict__, "capsize_angle")
        if phic is not None:
            return RollModel.from_capsize_angle(self.omega_n, phic, **damping)
        if self.gz_table is not None:
            g = self.gz_table
            return RollModel(self.omega_n, restoring=GZCurve(np.radians(g.angle_deg), g.gz, g.scale), **damping)
        return RollModel(self.omega_n, restoring=self.restoring, **damping)

    def ship(self):
        """The roll model, with its hull's wave moment where the scenario carries one
        (:class:`~shiproll.waves.ModelWithWaveMoment`)."""
        model = self.build()
        return model if self.wave_moment is None else ModelWithWaveMoment(model, self.wave_moment.build())


class _Phased(_Spec):
    """A phase in radians (``phase``) or degrees (``phase_deg``)."""

    phase: float | None = None
    phase_deg: float | None = None

    @model_validator(mode="after")
    def _phase_in_radians(self):
        _radians("phase", self.phase, 2 * math.pi, "phase")
        return self


class HarmonicSpec(_Phased):
    amplitude: float = Field(description="moment per unit inertia [1/s^2]")
    omega: float = Field(gt=0, description="[rad/s]")

    def build(self):
        return HarmonicMoment(self.amplitude, self.omega, _angle(self.__dict__, "phase", 0.0))


class WaveComponentSpec(_Spec):
    amplitude: float = Field(ge=0, description="wave amplitude [m]")
    omega: float | None = Field(None, gt=0, description="wave frequency [rad/s]")
    motor_speed: float | None = Field(None, gt=0, description="flap wave-maker speed N_m [rad/s]; waves at 2 N_m")
    phase: float | None = None
    phase_deg: float | None = None

    @model_validator(mode="after")
    def _frequency(self):
        _one_of(self.__dict__, ("omega", "motor_speed"))
        _radians("phase", self.phase, 2 * math.pi, "phase")
        return self

    def build(self):
        omega = self.omega if self.omega is not None else 2.0 * self.motor_speed
        return WaveComponent(self.amplitude, omega, _angle(self.__dict__, "phase", 0.0))


def _hull_moment(part, table):
    """The hull's wave moment at the part's heading, or None (the tank's slope formula)."""
    if table is None:
        if part.heading_deg is not None:
            raise ValueError("heading_deg selects a row of the hull's wave moment, which this model has none of "
                             "(model.wave_moment); leave heading_deg out")
        return None
    if part.alpha0 is not None or getattr(part, "omega_n", None) is not None:
        raise ValueError("alpha0 and omega_n belong to the tank's wave-slope formula; this model carries its hull's "
                         "F4 (model.wave_moment), which makes the moment: leave them out")
    return table.at(math.radians(90.0 if part.heading_deg is None else part.heading_deg))


class WavesSpec(_Spec):
    alpha0: float | None = Field(None, description="effective wave-slope coefficient [1] (default 1)")
    omega_n: float | None = Field(None, gt=0, description="[rad/s]; default: the model's")
    heading_deg: float | None = Field(None, description="wave heading [deg] of the hull's wave moment (default 90)")
    components: list[WaveComponentSpec] = Field(min_length=1)

    def build(self, table=None):
        moment = _hull_moment(self, table)
        return WaveExcitation([c.build() for c in self.components], 1.0 if self.alpha0 is None else self.alpha0,
                              self.omega_n, moment=moment)


class IrregularSpec(_Spec):
    hs: float = Field(gt=0, description="significant wave height [m]")
    tp: float = Field(gt=0, description="peak period [s]")
    spectrum: Literal["jonswap", "pm"] = "jonswap"
    gamma: float = Field(3.3, ge=1)
    n_components: int = Field(200, ge=1)
    seed: int = Field(0, ge=0)
    alpha0: float | None = Field(None, description="effective wave-slope coefficient [1] (default 1)")
    heading_deg: float | None = Field(None, description="wave heading [deg] of the hull's wave moment (default 90)")

    def build(self, table=None):
        moment = _hull_moment(self, table)
        return IrregularSea(self.hs, self.tp, self.spectrum, self.gamma, self.n_components, self.seed,
                            1.0 if self.alpha0 is None else self.alpha0, moment=moment)


class ExcitationSpec(_Spec):
    constant: float | None = Field(None, description="constant moment per unit inertia [1/s^2]")
    harmonic: list[HarmonicSpec] = []
    waves: WavesSpec | None = None
    irregular: IrregularSpec | None = None

    def build(self, table=None):
        """The excitation; ``table`` the model's :class:`~shiproll.waves.HullMomentTable` (or None)."""
        terms = [h.build() for h in self.harmonic]
        for part in (self.waves, self.irregular):
            if part is not None:
                terms.append(part.build(table))
        if self.constant is not None:
            terms.append(ConstantMoment(self.constant))
        if not terms:
            return None
        out = terms[0]
        for term in terms[1:]:
            out = out + term
        return out


class LawSpec(_Spec):
    law: Literal["exponential", "table"]
    z1: float | None = Field(None, le=0, description="[s/rad]")
    z2: float = Field(0.0, le=0, description="[s^2/rad^2]")
    speed: list[float] | None = Field(None, description="impact speeds [rad/s]")
    restitution: list[float] | None = None

    def build(self):
        if self.law == "exponential":
            if self.z1 is None:
                raise ValueError("the exponential law needs z1 [s/rad]")
            return ExponentialRestitution(self.z1, self.z2)
        if self.speed is None or self.restitution is None:
            raise ValueError("the table law needs speed [rad/s] and restitution lists")
        return TabulatedRestitution(self.speed, self.restitution)


class BarrierSpec(_Spec):
    angle: float | None = Field(None, description="[rad]")
    angle_deg: float | None = Field(None, description="[deg]")
    restitution: float | LawSpec = Field(0.73, description="constant e in [0, 1] or a law table")
    scatter: float = Field(0.0, ge=0, description="standard deviation of a random e [1]")
    seed: int = Field(0, ge=0)

    @model_validator(mode="after")
    def _angle_given(self):
        _one_of(self.__dict__, ("angle", "angle_deg"))
        _radians("angle", self.angle, math.pi / 2, "barrier angle")
        if isinstance(self.restitution, float) and not 0 <= self.restitution <= 1:
            raise ValueError(f"restitution={self.restitution} must lie in [0, 1]")
        return self

    def build(self):
        law = self.restitution if isinstance(self.restitution, float) else self.restitution.build()
        if self.scatter > 0:
            law = RandomRestitution(law, self.scatter, self.seed)
        return Barrier(_angle(self.__dict__, "angle"), law)


class SimulationSpec(_Spec):
    t_end: float = Field(gt=0, description="end time [s]")
    t_start: float = Field(0.0, description="[s]")
    initial_angle: float | None = None
    initial_angle_deg: float | None = None
    initial_velocity: float = Field(0.0, description="[rad/s]")
    output_step: float | None = Field(None, gt=0, description="[s]; default every step and event")
    rtol: float = Field(1e-8, gt=0)
    atol: float = Field(1e-10, gt=0)
    max_step: float = Field(math.inf, gt=0, description="[s]")
    formulation: Literal["event", "ivanov", "zhuravlev"] = "event"
    capsize_angle_deg: float | None = Field(None, gt=0, lt=180, description="user capsize threshold [deg]")
    max_steps: int = Field(2_000_000, ge=1)

    @model_validator(mode="after")
    def _times(self):
        _radians("initial_angle", self.initial_angle, math.pi, "roll angle")
        if self.t_end <= self.t_start:
            raise ValueError(f"t_end={self.t_end} must be after t_start={self.t_start}")
        return self

    def kwargs(self) -> dict:
        phi0 = _angle(self.__dict__, "initial_angle", 0.0)
        kw = dict(y0=(phi0, self.initial_velocity), t_span=(self.t_start, self.t_end), rtol=self.rtol,
                  atol=self.atol, max_step=self.max_step, formulation=self.formulation, max_steps=self.max_steps)
        if self.output_step is not None:
            n = int(math.floor((self.t_end - self.t_start) / self.output_step + 1e-9)) + 1
            kw["t_eval"] = self.t_start + self.output_step * np.arange(n)
        if self.capsize_angle_deg is not None:
            kw["capsize_angle"] = math.radians(self.capsize_angle_deg)
        return kw


class RollMomentSpec(_Phased):
    amplitude: float = Field(description="roll moment amplitude [N m]: amplitude sin(omega t + phase)")
    omega: float = Field(gt=0, description="[rad/s]")


class CoupledWaveSpec(_Phased):
    amplitude: float = Field(ge=0, description="wave amplitude [m]: amplitude cos(omega t + phase) at G")
    omega: float = Field(gt=0, description="[rad/s]")
    heading_deg: float = Field(90.0, description="direction the waves travel to [deg], 90: beam seas from starboard")


class CoupledIrregularSpec(_Spec):
    hs: float = Field(gt=0, description="significant wave height [m]")
    tp: float = Field(gt=0, description="peak period [s]")
    gamma: float = Field(3.3, ge=1)
    n_components: int = Field(200, ge=1)
    seed: int = Field(0, ge=0)
    heading_deg: float = Field(90.0, description="[deg]")


class CoupledSpec(_Spec):
    """A coupled model (Cummins' equations of a hull, written by ``shiproll hull --coupled``) and its forces."""

    model: str = Field(description="the coupled model's NetCDF file, relative to the scenario file")
    roll_moment: list[RollMomentSpec] = []
    waves: list[CoupledWaveSpec] = []
    irregular: CoupledIrregularSpec | None = None
    initial: dict[str, float] = Field({}, description="initial positions of the other dofs {dof: value} [m, rad]")

    def build(self, base: Path):
        """``(model, forces)`` with the model file read relative to ``base``."""
        from .coupled import CoupledModel

        path = Path(self.model)
        model = CoupledModel.from_netcdf(path if path.is_absolute() else base / path)
        forces = []
        for m in self.roll_moment:
            forces.append(model.roll_moment(m.amplitude, m.omega, _angle(m.__dict__, "phase", 0.0)))
        for w in self.waves:
            forces.append(model.regular_wave(w.amplitude, w.omega, math.radians(w.heading_deg),
                                             _angle(w.__dict__, "phase", 0.0)))
        if self.irregular is not None:
            i = self.irregular
            forces.append(model.irregular_sea(i.hs, i.tp, gamma=i.gamma, n_components=i.n_components, seed=i.seed,
                                              heading=math.radians(i.heading_deg)))
        total = None
        for f in forces:
            total = f if total is None else total + f
        return model, total


class Scenario(_Spec):
    """A whole scenario; ``Scenario.load(path)`` reads a TOML file, ``run()`` simulates it."""

    name: str = ""
    description: str = ""
    shows: str = Field("", description="what the case shows, in one sentence (printed by shiproll demo)")
    model: ModelSpec | None = None
    coupled: CoupledSpec | None = None
    excitation: ExcitationSpec = ExcitationSpec()
    barrier: BarrierSpec | None = None
    simulation: SimulationSpec
    base: str = Field("", exclude=True, description="the folder relative paths are read from (the file's own)")

    @model_validator(mode="after")
    def _one_model(self):
        if (self.model is None) == (self.coupled is None):
            raise ValueError("give exactly one of [model] (roll alone) and [coupled] (a coupled model file)")
        if self.coupled is not None:
            if self.excitation != ExcitationSpec():
                raise ValueError("[excitation] moves the roll-alone model; a [coupled] scenario takes its forces "
                                 "from [[coupled.roll_moment]], [[coupled.waves]] and [coupled.irregular]")
            if self.simulation.formulation != "event":
                raise ValueError("a [coupled] scenario runs the event formulation; drop simulation.formulation")
        return self

    @classmethod
    def load(cls, path) -> "Scenario":
        path = Path(path)
        if not path.is_file():
            raise ScenarioError(f"{path}: no such scenario file; give the path of a .toml file")
        try:
            data = tomllib.loads(path.read_text())
        except tomllib.TOMLDecodeError as exc:
            raise ScenarioError(f"{path}: not valid TOML ({exc}); fix the syntax at that place") from None
        data.setdefault("base", str(path.resolve().parent))
        return cls.from_dict(data, source=str(path))

    @classmethod
    def from_dict(cls, data: dict, source: str = "scenario") -> "Scenario":
        try:
            return cls.model_validate(data)
        except ValidationError as exc:
            raise ScenarioError(_explain(exc, source)) from None

    def build(self):
        """``(model, excitation, barrier, simulate kwargs)``; waves act through the model's wave moment where
        it carries one (``[model.wave_moment]``), otherwise through the tank's wave-slope formula."""
        if self.coupled is not None:
            raise ValueError("a [coupled] scenario has no roll-alone model to build; run it (Scenario.run) or read "
                             "its model with shiproll.coupled.CoupledModel.from_netcdf")
        table = None if self.model.wave_moment is None else self.model.wave_moment.build()
        return self.model.build(), self.excitation.build(table), (self.barrier.build() if self.barrier else None), \
            self.simulation.kwargs()

    def wave_moment_note(self) -> str | None:
        """One line saying which wave moment the scenario's waves use (None where it has no waves)."""
        parts = [p for p in (self.excitation.waves, self.excitation.irregular) if p is not None]
        if not parts:
            return None
        return wave_moment_line(self.model.wave_moment is not None,
                                TankSlope.name + f" (alpha0 = {parts[0].alpha0 if parts[0].alpha0 is not None else 1.0:g})")

    def run(self):
        """Simulate the scenario; returns a :class:`~shiproll.SimulationResult`, or for a ``[coupled]`` scenario a
        :class:`~shiproll.coupled.CoupledResult`."""
        if self.coupled is not None:
            return self._run_coupled()
        from .simulate import simulate

        model, excitation, barrier, kw = self.build()
        return simulate(model, excitation, barrier=barrier, **kw)

    def _run_coupled(self):
        from .coupled import simulate as coupled_simulate

        model, forces = self.coupled.build(Path(self.base or "."))
        kw = self.simulation.kwargs()
        phi0, dphi0 = kw.pop("y0")
        kw.pop("formulation")
        x0 = dict(self.coupled.initial, roll=phi0)
        return coupled_simulate(model, forces, barrier=self.barrier.build() if self.barrier else None, x0=x0,
                                v0={"roll": dphi0}, **kw)

    def forcing_omega(self) -> float:
        """Frequency of the largest harmonic term of the excitation [rad/s] (NaN if none)."""
        if self.coupled is not None:
            _, forces = self.coupled.build(Path(self.base or "."))
            return math.nan if forces is None else forces.dominant_omega()
        model, exc, _, _ = self.build()
        if exc is None:
            return math.nan
        h = exc.harmonics(model)
        h = h[h[:, 1] > 0]
        return float(h[np.argmax(np.abs(h[:, 0])), 1]) if len(h) else math.nan


def _allowed(loc: tuple) -> list[str]:
    cls = Scenario
    for part in loc[:-1]:
        if isinstance(part, int):
            continue
        field = cls.model_fields.get(part)
        if field is None:
            return []
        ann = field.annotation
        candidates = [a for a in getattr(ann, "__args__", (ann,)) if isinstance(a, type) and issubclass(a, BaseModel)]
        inner = [a for arg in getattr(ann, "__args__", ()) for a in getattr(arg, "__args__", ())
                 if isinstance(a, type) and issubclass(a, BaseModel)]
        found = candidates or inner
        if not found:
            return []
        cls = found[0]
    return sorted(cls.model_fields)


def _explain(exc: ValidationError, source: str) -> str:
    lines = []
    for err in exc.errors():
        loc = tuple(err["loc"])
        # pydantic reports a union's branches separately; keep the model branch of float | LawSpec
        loc = tuple(p for p in loc if p not in ("float", "LawSpec"))
        path = ".".join(str(p) for p in loc) or "(top level)"
        if err["type"] == "extra_forbidden":
            allowed = _allowed(loc)
            hint = f"unknown key; allowed keys here are: {', '.join(allowed)}" if allowed else "unknown key; remove it"
        elif err["type"] == "missing":
            hint = "required key is missing; add it"
        else:
            hint = err["msg"].removeprefix("Value error, ")
        lines.append(f"{source}: {path}: {hint}")
    return "\n".join(dict.fromkeys(lines))


def wave_moment_line(has_f4: bool, otherwise: str) -> str:
    """The one line a command prints about the wave moment it uses."""
    if has_f4:
        return "wave moment: the hull's F4 / I_total, from the scenario's [model.wave_moment] table"
    return f"wave moment: {otherwise}; the model carries no hull F4 ([model.wave_moment])"


def coupled_scenario(model, *, name, model_file, wave_amplitude=0.0, initial_angle_deg=5.0, periods=60) -> str:
    """The text of a ``[coupled]`` scenario for a coupled model file: a regular beam wave of ``wave_amplitude`` [m]
    at the natural roll frequency, or (0) a free decay from ``initial_angle_deg``."""
    import json

    w = model.natural_roll_frequency
    states = model.memory.order if model.memory else 0
    lines = [f"name = {json.dumps(name)}",
             f"description = {json.dumps(', '.join(model.dofs) + f' free; memory of {states} states')}",
             "[coupled]", f"model = {json.dumps(str(model_file))}"]
    if wave_amplitude > 0:
        lines += ["[[coupled.waves]]", f"amplitude = {float(wave_amplitude)!r}", f"omega = {w!r}", "heading_deg = 90.0"]
    lines += ["[simulation]", f"t_end = {periods * 2 * math.pi / w!r}", f"output_step = {2 * math.pi / w / 40!r}"]
    if wave_amplitude <= 0:
        lines.append(f"initial_angle_deg = {float(initial_angle_deg)!r}")
    return "\n".join(lines) + "\n"


def _floats(values) -> str:
    return "[" + ", ".join(repr(float(v)) for v in values) + "]"


def roll_model_scenario(result, *, name, wave_moment=None, wave_amplitude=0.0, initial_angle_deg=10.0,
                        periods=20.0) -> str:
    """The scenario file (this module's format) of a hull's roll model, with its wave moment.

    Parameters
    ----------
    result : shiproll.hull.rollmodel.HullRollModel
        The roll model (``model`` with a GZ restoring, ``gm``, ``total_inertia``).
    name : str
    wave_moment : shiproll.waves.HullMomentTable, optional
        The hull's F4 against frequency and heading, written as ``[model.wave_moment]``.
    wave_amplitude : float
        A regular beam wave [m] at the natural frequency as the excitation (through the wave moment when
        given, else its moment ``amplitude |F4| / I_total`` as a harmonic); 0: a roll decay from
        ``initial_angle_deg``.
    periods : float
        Natural periods simulated.

    Returns
    -------
    str
        TOML text that :meth:`Scenario.load` reads back.
    """
    m = result.model
    curve = m.restoring
    lines = [
        f"name = {name!r}".replace("'", '"'),
        f'description = "roll model from shiproll hull: GM {result.gm:.5g} m, I_total {result.total_inertia:.6g} kg m^2"',
        "", "[model]", f"omega_n = {m.omega_n!r}", f"zeta = {m.zeta!r}", f"quadratic_damping = {m.quadratic_damping!r}",
        "", "[model.gz_table]",
        "angle_deg = [" + ", ".join(f"{a:.6g}" for a in np.degrees(curve.angle)) + "]",
        "gz = " + _floats(curve.gz.tolist()), f"scale = {curve.scale!r}", "",
    ]
    if wave_moment is not None:
        f4 = np.atleast_2d(wave_moment.f4)
        lines += ["# the hull's roll excitation moment F4 about G per metre of wave amplitude [N m/m], Capytaine's",
                  "# convention: the moment is Re(F4 a exp(-i omega t)) in the wave a cos(omega t) at G",
                  "[model.wave_moment]", f"total_inertia = {float(wave_moment.total_inertia)!r}   # kg m^2",
                  f"omega = {_floats(wave_moment.omega)}   # rad/s",
                  f"heading_deg = {_floats(np.degrees(wave_moment.heading))}   # deg",
                  "f4_real = [" + ", ".join(_floats(r.real) for r in f4) + "]   # N m/m",
                  "f4_imag = [" + ", ".join(_floats(r.imag) for r in f4) + "]   # N m/m", ""]
    init = initial_angle_deg
    if wave_amplitude > 0:
        init = 0.0
        if wave_moment is not None:
            lines += ["[[excitation.waves.components]]   # a regular beam wave at the natural frequency",
                      f"amplitude = {float(wave_amplitude)!r}   # m", f"omega = {m.omega_n!r}   # rad/s", ""]
        else:
            xi = result.regular_wave(wave_amplitude, m.omega_n)
            lines += ["[[excitation.harmonic]]", f"amplitude = {xi.amplitude!r}", f"omega = {xi.omega!r}",
                      f"phase = {xi.phase!r}", ""]
    t_end = periods * 2 * math.pi / m.omega_n
    lines += ["[simulation]", f"t_end = {t_end:.6g}", f"initial_angle_deg = {init:g}",
              f"output_step = {m.natural_period / 100:.6g}", ""]
    return "\n".join(lines)


def load_scenario(path) -> Scenario:
    """Read and validate a scenario TOML file (see :class:`Scenario`)."""
    return Scenario.load(path)
