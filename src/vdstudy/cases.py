"""A case of a study (one simulation) and an extreme-value window of it."""

from __future__ import annotations

from dataclasses import dataclass, field, replace


@dataclass(frozen=True)
class Window:
    """An interval of a case's run over which extremes are taken (e.g. one obstacle, the whole free decay)."""

    name: str
    start: float  # s
    end: float  # s


@dataclass(frozen=True)
class Offset:
    """An initial offset of one joint coordinate from the static equilibrium, e.g. ('body', 'bounce', '20 mm')."""

    joint: str
    coordinate: str
    offset: str  # with its unit


@dataclass(frozen=True)
class Case:
    """One simulation of a study, fully resolved: solver accuracy, element kinematics, parameter-group scale
    factors, the vehicle variant, the speed, the run length, the extreme-value windows, the initial offsets and
    the output step.

    A kind creates its cases from the study's baseline case; `vdstudy.plan.resolved` then fills in speed,
    duration, windows and offsets from the study, so every consumer reads them here.
    """

    name: str
    accuracy: float
    kinematics: str = "linearized"
    variant: str | None = None  # a variant of the vehicle file (variants studies); None: the file as it is
    mode: str | None = None  # the free-oscillation mode a critical-damping case starts
    speed: float | None = None  # m/s; a sweep's speed axis, else the study's speed
    scales: dict[str, float] = field(default_factory=dict)
    check_of: str | None = None  # the case this one reruns with `check` changed
    check: str | None = None  # "accuracy": 10× tighter accuracy and output step; "kinematics": exact kinematics
    output_step: float = 0.0  # s: the time step of the sampled histories (0: not resolved yet)
    duration: float = 0.0  # s: the run length (a static load: its load factors 0-1)
    windows: tuple[Window, ...] = ()
    offsets: tuple[Offset, ...] = ()  # from its kind (e.g. its mode's) or the study's initial_offset excitation

    def describe_check(self) -> str:
        """What a check case changes, in words (for reports)."""
        return {
            "accuracy": f"at accuracy {self.accuracy:.0e}, output every {self.output_step * 1e3:g} ms",
            "kinematics": "with exact kinematics",
        }[self.check]


def variant_speed_name(variant: str, speed: float) -> str:
    """Name of a case of one vehicle variant at one speed [m/s], e.g. 'stage1.v120' (the speed in km/h)."""
    return f"{variant}.v{speed * 3.6:g}"


def variant_speed_cases(baseline: Case, variants, speeds) -> list[Case]:
    """The baseline case at every variant × speed [m/s], variants outermost (`variant_speed_name`)."""
    return [
        replace(baseline, name=variant_speed_name(variant, speed), variant=variant, speed=speed)
        for variant in variants
        for speed in speeds
    ]
