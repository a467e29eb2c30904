"""The `sensitivity:` block of a study: one-at-a-time relative sensitivities, a step study and claims."""

from __future__ import annotations

from typing import Literal

from pydantic import Field, model_validator

from vdstudy.schema.findings import Finding
from vdstudy.schema.quantities import Length, Strict
from vdstudy.schema.study import ChannelGroup


class StepStudy(Strict):
    """Relative sensitivities of one parameter for several steps, to show where the difference is reliable."""

    parameter: str
    steps: tuple[float, ...] = Field(min_length=2)

    @model_validator(mode="after")
    def _steps(self):
        if any(not 0 < step < 1 for step in self.steps):
            raise ValueError("every step must be a relative change between 0 and 1 (e.g. 0.01 for 1 %)")
        return self


class Sensitivity(Strict):
    """One-at-a-time relative sensitivities (Polach & Hajžman 2008, eq. 5) of every monitored extreme.

    S_j = (y(p0 + Δp_j) − y(p0)) / Δp_j · p_j0 / y(p0), with Δp_j = relative_step · p_j0 a scaling of the whole
    characteristic of parameter group j; `central` differences use y(p0 + Δp_j) − y(p0 − Δp_j) over 2 Δp_j.
    """

    parameters: tuple[str, ...] = Field(min_length=1, description="parameter groups of the vehicle file")
    relative_step: float = Field(default=0.1, gt=0, lt=1)
    scheme: Literal["forward", "central"] = "forward"
    near_zero: Length = Field(
        default=0.001,
        description="baselines |y| below this are flagged, not divided (length channels; other quantities: where 0)",
    )
    step_study: StepStudy | None = None
    findings: tuple[Finding, ...] = ()
    groups: tuple[ChannelGroup, ...] = Field(default=(), description="report figures; default: all channels in one")
