"""The `identification:` block of a study: parameters to fit, the measured values to fit them to, and stages."""

from __future__ import annotations

from typing import Literal

from pydantic import Field, model_validator

from vdstudy.schema.errors import LocatedError
from vdstudy.schema.quantities import Strict


class IdentifiedParameter(Strict):
    """A factor on the laws of a parameter group of the vehicle file: the whole law, or one side of it.

    `rebound` scales the forces at positive deflection or velocity (extension) only, `compression` those at
    negative ones; the law must then be bilinear or a table.
    """

    name: str = Field(description="column and row name in identification.csv and the report")
    group: str = Field(description="parameter group of the vehicle file")
    part: Literal["whole", "rebound", "compression"] = "whole"
    initial: float = Field(default=1.0, gt=0, description="the factor the fit starts from")
    lower: float = Field(gt=0)
    upper: float = Field(gt=0)

    @model_validator(mode="after")
    def _bounds(self):
        if not self.lower <= self.initial <= self.upper or self.lower == self.upper:
            raise ValueError(
                f"need lower ≤ initial ≤ upper and lower < upper, got {self.lower}, {self.initial}, {self.upper}"
            )
        return self


class LoadColumn(Strict):
    """A column of the target table holding the load a stiffness target divides by (e.g. a bench moment)."""

    column: str
    unit: str = Field(description="unit of the column, e.g. 'kN m'")
    label: str | None = Field(default=None, description="heading in the report (default: the column name)")


class TargetColumn(Strict):
    """A column of the target table matched by a channel's extreme in a window, or by a metric of the study.

    With `load`, the model value is load / extreme (a stiffness, e.g. moment / rotation), else the extreme. With
    `metric` instead of `channel` and `extreme`, the model value is that metric of the study (its `metrics:`,
    e.g. K_dv) in the window.
    """

    column: str
    unit: str = Field(description="unit of the column's values, e.g. 'mm', 'kN m/rad' or '-' (a ratio)")
    label: str | None = Field(default=None, description="heading in the report (default: the column name)")
    channel: str | None = Field(default=None, description="with `extreme`: the channel")
    extreme: Literal["min", "max"] | None = None
    metric: str | None = Field(default=None, description="instead of channel and extreme: a metric of the study")
    window: str | None = Field(default=None, description="default: the case's only window")
    load: LoadColumn | None = None

    @model_validator(mode="after")
    def _what(self):
        if self.metric is None and (self.channel is None or self.extreme is None):
            raise ValueError("give a channel and its extreme (min or max), or a metric of the study")
        if self.metric is not None and (self.channel is not None or self.extreme is not None or self.load):
            raise ValueError("a metric target takes no channel, extreme or load")
        return self

    @property
    def quantity(self) -> str:
        """What the model value is: the extreme (min, max) or the metric's name."""
        return self.metric or self.extreme


class TargetSelection(Strict):
    """Some targets: of these windows, channels, extremes and table columns (each default: all)."""

    windows: tuple[str, ...] = ()
    channels: tuple[str, ...] = ()
    extremes: tuple[Literal["min", "max"], ...] = ()
    columns: tuple[str, ...] = ()
    derived: str | None = Field(
        default=None,
        description="for `validate`: how these targets follow from the fitted ones (e.g. 'φ = M / K_φ'); they are "
        "then compared as set `derived`, a check of the data's consistency, not as held out",
    )


class Targets(Strict):
    """Measured values of a data file (path relative to the study file).

    layout `extremes_table`: rows obstacle,value,<channel>,... (value min or max) in `unit`; obstacle k is the
    window obstacle_k, every cell one target. Layout `columns`: the rows matching `rows` (column = value),
    each listed column one target per row.
    """

    file: str
    layout: Literal["extremes_table", "columns"]
    unit: str | None = Field(default=None, description="extremes_table: unit of the cells, e.g. 'mm'")
    rows: dict[str, str | int | float] = Field(default_factory=dict, description="columns: row filter")
    columns: tuple[TargetColumn, ...] = ()
    weighting: Literal["absolute", "relative"] = Field(
        default="absolute", description="residual in the target's unit, or relative to the measured value"
    )
    fit: TargetSelection = Field(default=TargetSelection(), description="the targets fitted (default: all)")
    validate_on: TargetSelection | None = Field(
        default=None,
        alias="validate",
        description="held-out targets, only compared (default: none); with `derived`, targets that follow from the "
        "fitted ones",
    )

    @model_validator(mode="after")
    def _layout(self):
        if self.layout == "extremes_table" and (self.columns or self.rows or self.unit is None):
            raise LocatedError(("layout",), "layout extremes_table needs unit and takes no columns or rows")
        if self.layout == "columns" and (not self.columns or self.unit is not None):
            raise LocatedError(("layout",), "layout columns needs columns (each with its unit) and takes no unit")
        return self


class Stage(Strict):
    """One least-squares fit: its parameters on one vehicle variant against its targets.

    Stages run in order; the factors a stage identifies stay in force in the later stages.
    """

    name: str
    variant: str | None = Field(default=None, description="vehicle variant of the stage (default: the file)")
    parameters: tuple[IdentifiedParameter, ...] = Field(min_length=1)
    targets: Targets


class Identification(Strict):
    """Weighted least squares (scipy trust-region reflective, bounded), every evaluation a set of simulations.

    The Jacobian is a forward difference with step relative_step × factor (backward at an upper bound); its
    columns are simulated in parallel.
    """

    stages: tuple[Stage, ...] = Field(min_length=1)
    relative_step: float = Field(default=0.02, gt=0, lt=0.5)
    max_evaluations: int = Field(default=40, ge=2, description="objective evaluations per stage, Jacobians apart")
    tolerance: float = Field(default=1e-4, gt=0, lt=1, description="relative change of cost and factors to stop")
    confidence: float = Field(default=0.95, gt=0, lt=1, description="level of the reported confidence intervals")

    @model_validator(mode="after")
    def _unique(self):
        for what, names in (
            ("stage", [s.name for s in self.stages]),
            ("parameter", [p.name for s in self.stages for p in s.parameters]),
        ):
            duplicated = sorted({n for n in names if names.count(n) > 1})
            if duplicated:
                raise ValueError(f"{what} names must be unique; used twice: {duplicated}")
        return self
