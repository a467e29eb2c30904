"""A case of a study (one simulation) and an extreme-value window of it."""

from __future__ import annotations

from dataclasses import dataclass, field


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
    """An interval of a case's run over which extremes are taken (e.g. one obstacle, the whole free decay)."""

    name: str
    start: float  # s
    end: float  # s
