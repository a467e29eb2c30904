"""A study → its cases (each a fully resolved simulation), its duration and its extreme-value windows."""

from __future__ import annotations

import hashlib
import itertools
import json
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path

from vdstudy.identification.targets import read_targets
from vdstudy.scaling import group_rate
from vdstudy.schema import load_study
from vdstudy.schema.loader import LoadedStudy
from vdstudy.schema.vehicle import TireContact, Vehicle
from vdstudy.units import to_si, unit_scale

# Check cases rerun a case with one numerical or modelling choice changed; their names carry a suffix.
CHECK_SUFFIX = {"accuracy": "-tight", "kinematics": "-exact"}


@dataclass(frozen=True)
class Case:
    """One simulation of a study: solver accuracy, element kinematics and parameter-group scale factors."""

    name: str
    accuracy: float
    kinematics: str = "linearized"
    variant: str | None = None  # a variant of the vehicle file (variants studies); None: the file as it is
    mode: str | None = None  # the free-oscillation mode a critical-damping case starts
    speed: float | None = None  # m/s; a sweep's speed axis, else the study's speed
    scales: dict[str, float] = field(default_factory=dict)
    check_of: str | None = None  # the case this one reruns with `check` changed
    check: str | None = None  # "accuracy": 10× tighter accuracy; "kinematics": exact kinematics

    def describe_check(self) -> str:
        """What a check case changes, in words (for reports)."""
        return {"accuracy": f"at accuracy {self.accuracy:.0e}", "kinematics": "with exact kinematics"}[self.check]


@dataclass(frozen=True)
class Window:
    name: str
    start: float  # s
    end: float  # s


@dataclass(frozen=True)
class StudyPlan:
    loaded: LoadedStudy
    cases: tuple[Case, ...]
    duration: float  # s
    windows: tuple[Window, ...]

    @property
    def name(self) -> str:
        return self.loaded.name

    def timing(self, case: Case) -> tuple[float, tuple[Window, ...]]:
        """Duration [s] and windows of one case (a sweep's speed changes them)."""
        return _duration_and_windows(self.loaded, case.speed or self.loaded.study.speed)

    def speed(self, case: Case) -> float | None:
        return case.speed or self.loaded.study.speed

    @property
    def on_track(self) -> bool:
        excitation = self.loaded.study.excitation
        return excitation is not None and excitation.kind == "obstacle_track"

    def initial_offsets(self, case: Case) -> tuple:
        """The CoordinateOffset entries a case starts from: its mode's, the study's initial_offset, or none."""
        study = self.loaded.study
        if case.mode is not None:
            return next(m.offsets for m in study.critical_damping.modes if m.name == case.mode)
        return study.excitation.offsets if study.excitation.kind == "initial_offset" else ()

    @property
    def main_case(self) -> str | None:
        """The case the report's table and figure show (baseline, or a variants study's first variant)."""
        return self.cases[0].name if self.cases else None

    def case(self, name: str) -> Case:
        for case in self.cases:
            if case.name == name:
                return case
        raise KeyError(f"study {self.name!r} has no case {name!r}")

    def fingerprint(self, case: Case) -> str:
        """Everything of the study file that determines `case`'s result, as JSON (the simulate rule's params).

        The vehicle file and its tables are the rule's input files; the rest of the study file (title, reference,
        the sensitivity block beyond the case's scales, ...) does not rerun the case.
        """
        simulated = self.loaded.study.model_dump(mode="json", include={"speed", "excitation", "solver"})
        start = {
            "initial_offsets": [o.model_dump(mode="json") for o in self.initial_offsets(case)],
            "duration_s": self.timing(case)[0],
        }
        return json.dumps(
            {"case": asdict(case), "channels": self.loaded.channels, **simulated, **start}, sort_keys=True
        )

    def case_input_files(self) -> list[Path]:
        """The files every case's result depends on besides its fingerprint: the vehicle file and its tables."""
        other = {self.loaded.path, self.loaded.reference_path, *self.loaded.target_paths()}
        return [path for path in self.loaded.input_files() if path not in other]

    def inputs_hash(self, case: Case) -> str:
        """First 16 hex digits of the SHA-256 of the case's fingerprint and of its input files' content."""
        digest = hashlib.sha256(self.fingerprint(case).encode())
        for path in self.case_input_files():
            digest.update(path.read_bytes())
        return digest.hexdigest()[:16]


def wheelbase(vehicle: Vehicle) -> float:
    """Distance from the frontmost to the rearmost tire contact [m]."""
    xs = [e.wheel_center[0] for e in vehicle.force_elements if isinstance(e, TireContact)]
    return max(xs) - min(xs) if xs else 0.0


def _duration_and_windows(loaded: LoadedStudy, speed: float | None) -> tuple[float, tuple[Window, ...]]:
    """Run length [s] and extreme-value windows: one per obstacle, the random track after its fade-in, the
    whole free oscillation, or the load factors 0-1 of a static load (its "time")."""
    excitation = loaded.study.excitation
    if excitation is None:  # critical damping: every mode oscillates freely
        duration = loaded.study.critical_damping.duration
        return duration, (Window("free_oscillation", 0.0, duration),)
    if excitation.kind == "static_load":
        return 1.0, (Window("load", 0.0, 1.0),)
    if excitation.kind == "initial_offset":
        return excitation.duration, (Window("free_oscillation", 0.0, excitation.duration),)
    if excitation.kind == "random_track":
        duration = excitation.length / speed
        return duration, (Window("run", excitation.fade_in / speed, duration),)
    last = excitation.obstacles[-1]
    duration = (last.position + last.profile.length + wheelbase(loaded.vehicle) + excitation.run_out) / speed
    starts = [o.position / speed for o in excitation.obstacles]
    windows = tuple(
        Window(f"obstacle_{k + 1}", t0, t1)
        for k, (t0, t1) in enumerate(zip(starts, starts[1:] + [duration], strict=True))
    )
    return duration, windows


def make_plan(path: str | Path) -> StudyPlan:
    loaded = load_study(path)
    study = loaded.study
    baseline = Case(name="baseline", accuracy=study.solver.accuracy, kinematics=study.kinematics, variant=study.variant)
    if study.variants is not None:  # one case per variant; the checks rerun the first
        main = [replace(baseline, name=name, variant=name) for name in study.variants.cases]
    elif study.critical_damping is not None:
        main = critical_damping_cases(baseline, study.critical_damping)
    elif study.sweep is not None:
        main = sweep_cases(baseline, loaded)
    elif study.identification is not None:  # the fit decides its cases: one identify job runs them
        main = []
    else:
        main = [baseline, *perturbed_cases(baseline, study)]
    cases = main + check_cases(main[:1], study)
    duration, windows = _duration_and_windows(loaded, (cases[0].speed if cases else None) or study.speed)
    plan = StudyPlan(loaded=loaded, cases=tuple(cases), duration=duration, windows=windows)
    if study.identification is not None:
        check_targets(plan)
    return plan


def check_targets(plan: StudyPlan) -> None:
    """Read every identification stage's targets, so that a bad target file fails before any job runs."""
    for k in range(len(plan.loaded.study.identification.stages)):
        stage_targets(plan, k)


def stage_targets(plan: StudyPlan, k: int):
    """The targets of identification stage k (a DataFrame), checked against the windows and the channels."""
    stage = plan.loaded.study.identification.stages[k]
    vehicle = plan.loaded.vehicle_for(stage.variant)
    key = f"identification.stages[{k}]"
    return read_targets(plan.loaded.path, key, stage, vehicle, [w.name for w in plan.windows])


def sweep_cases(baseline: Case, loaded: LoadedStudy) -> list[Case]:
    """One case per point of the full-factorial grid, named from the axis labels and values ('beta17.5-speed40')."""
    axes = loaded.study.sweep.axes
    cases = []
    for point in itertools.product(*(axis_values(axis, loaded) for axis in axes)):
        case = replace(
            baseline, name="-".join(f"{a.label}{shown:g}" for a, (_, shown, _) in zip(axes, point, strict=True))
        )
        for axis, (value, _, scale) in zip(axes, point, strict=True):
            case = (
                replace(case, speed=value)
                if axis.kind == "speed"
                else replace(case, scales={**case.scales, axis.group: scale})
            )
        cases.append(case)
    return cases


def axis_values(axis, loaded: LoadedStudy) -> list[tuple[float, float, float]]:
    """(SI value, value in the axis unit, scale factor on the group) for every value of a sweep axis."""
    dimension = "speed" if axis.kind == "speed" else "damping"
    unit = unit_scale(axis.unit, dimension)
    rate = group_rate(loaded.vehicle, axis.group) if axis.kind == "damping_rate" else 1.0
    return [(to_si(v, dimension), to_si(v, dimension) / unit, to_si(v, dimension) / rate) for v in axis.values]


def critical_damping_name(loading: str, mode: str, scale: float) -> str:
    """Case name of one free oscillation, e.g. 'empty.Z.x0.5'."""
    return f"{loading}.{mode}.x{scale:g}"


def critical_damping_cases(baseline: Case, settings) -> list[Case]:
    """Every loading × mode × damping scale of a critical-damping study."""
    return [
        replace(
            baseline,
            name=critical_damping_name(loading, mode.name, scale),
            variant=loading,
            mode=mode.name,
            scales={settings.damping_group: scale},
        )
        for loading in settings.loadings
        for mode in settings.modes
        for scale in settings.scales
    ]


def perturbation_name(parameter: str, relative_step: float) -> str:
    """Case name of a parameter group scaled by 1 + relative_step, e.g. 'Sha_front+0.1', 'Sha_front-0.1'."""
    return f"{parameter}{relative_step:+g}"


def perturbed_cases(baseline: Case, study) -> list[Case]:
    """A sensitivity study's cases: each parameter at +step (and −step for central), and the step study."""
    if study.sensitivity is None:
        return []
    settings = study.sensitivity
    signs = (1, -1) if settings.scheme == "central" else (1,)
    wanted = [(p, settings.relative_step) for p in settings.parameters]
    if settings.step_study is not None:
        wanted += [(settings.step_study.parameter, step) for step in settings.step_study.steps]
    cases = {}
    for parameter, step in wanted:
        for sign in signs:
            name = perturbation_name(parameter, sign * step)
            cases[name] = replace(baseline, name=name, scales={parameter: 1 + sign * step})
    return list(cases.values())


def check_cases(cases: list[Case], study) -> list[Case]:
    """The accuracy check (10× tighter accuracy) and, for linearized studies, the exact-kinematics check."""
    checks = []
    for case in cases:
        if study.verify_accuracy:
            tighter = case.accuracy / 10
            checks.append(
                replace(
                    case,
                    name=case.name + CHECK_SUFFIX["accuracy"],
                    accuracy=tighter,
                    check_of=case.name,
                    check="accuracy",
                )
            )
        if study.verify_kinematics and case.kinematics == "linearized":
            checks.append(
                replace(
                    case,
                    name=case.name + CHECK_SUFFIX["kinematics"],
                    kinematics="exact",
                    check_of=case.name,
                    check="kinematics",
                )
            )
    return checks
