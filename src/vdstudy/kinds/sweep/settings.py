"""The `sweep:` block of a study: the axes of a full-factorial grid (the study's metrics are tabulated per point)."""

from __future__ import annotations

from typing import Literal

from pydantic import Field, model_validator

from vdstudy.schema.quantities import Strict


class SweepAxis(Strict):
    """One axis of a full-factorial sweep: the driving speed, or the damping rate of a group's linear dampers."""

    kind: Literal["speed", "damping_rate"]
    label: str = Field(description="column name in sweep.csv and the report, e.g. 'beta' or 'speed'")
    group: str | None = Field(default=None, description="parameter group (damping_rate axes)")
    values: tuple[str, ...] = Field(min_length=1, description="with units, e.g. '17.5 kN s/m' or '40 km/h'")
    unit: str = Field(description="unit of the values in sweep.csv and the report, e.g. 'kN s/m'")

    @model_validator(mode="after")
    def _group(self):
        if (self.kind == "damping_rate") != (self.group is not None):
            raise ValueError("a damping_rate axis names its group; a speed axis does not")
        return self


class Sweep(Strict):
    """A full-factorial grid over the axes; one case per grid point; the study's `metrics:` per case."""

    axes: tuple[SweepAxis, ...] = Field(min_length=1, max_length=2)
    rational: str | None = Field(default=None, description="metric whose best rows give the rational range")
    rational_tolerance: float = Field(default=0.05, gt=0, description="within this fraction of the best mean")
