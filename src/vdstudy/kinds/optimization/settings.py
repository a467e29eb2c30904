"""The `optimization:` block of a study: design variables, the scenarios a trial is judged on, objectives,
constraints, the sampler and the trial budget."""

from __future__ import annotations

from typing import Literal

from pydantic import Field, model_validator

from vdstudy.factors import Output
from vdstudy.scaling import SIDE_SEPARATOR
from vdstudy.schema.errors import LocatedError
from vdstudy.schema.quantities import Speed, Strict


class Variable(Strict):
    """A design variable: a parameter group's scale factor (of its whole laws or one `part`), or its common linear
    rate in a unit (`unit`, e.g. 'kN s/m'), between `low` and `high`; on a grid of `step` if given."""

    group: str = Field(description="a parameter group of the vehicle file")
    part: Literal["whole", "rebound", "compression"] = "whole"
    low: float
    high: float
    step: float | None = Field(default=None, gt=0, description="the values lie on low + k·step (a grid)")
    log: bool = Field(default=False, description="sample the range on a log scale")
    unit: str | None = Field(default=None, description="the values are the group's linear rate in this unit")

    @model_validator(mode="after")
    def _range(self):
        if not self.low < self.high:
            raise ValueError(f"low must be below high (got {self.low:g} … {self.high:g})")
        if self.step is not None and self.log:
            raise ValueError("a variable on a grid (step) is not sampled on a log scale")
        return self

    @property
    def label(self) -> str:
        """Its name in tables and as a case scale: 'Sha_front', or 'Sha_rear@rebound' for one side."""
        return self.group if self.part == "whole" else f"{self.group}{SIDE_SEPARATOR}{self.part}"


class Scenario(Strict):
    """An excitation each trial is judged on: the excitation, channels, metrics and solver of another study file
    (its kind does not matter), at that study's speed or at `speed`."""

    name: str
    study: str = Field(description="a study file, relative to this one, on the same vehicle file")
    speed: Speed | None = Field(default=None, description="default: the study's speed")
    weight: float = Field(default=1.0, gt=0, description="its weight in an aggregate `mean`")


class Criterion(Strict):
    """Rows of the scenarios' metrics tables (a metric, optionally on some channels and windows only), reduced to
    one value per trial: per scenario the worst row, then over `scenarios` (default: all) the worst, or the mean
    weighted by the scenarios' weights."""

    metric: str
    channels: tuple[str, ...] = ()
    windows: tuple[str, ...] = ()
    scenarios: tuple[str, ...] = Field(default=(), description="names of scenarios (default: all)")
    aggregate: Literal["worst", "mean"] = "worst"

    @property
    def output(self) -> Output:
        return Output(metric=self.metric, channels=self.channels, windows=self.windows)


class Objective(Criterion):
    name: str = Field(description="its name in the tables and plots, e.g. 'a_w driver'")
    direction: Literal["minimize", "maximize"] = "minimize"


class Constraint(Criterion):
    """The criterion must stay at most `at_most` or at least `at_least`, a value in a unit of the output's kind
    ('70 mm'; a plain number for a ratio)."""

    name: str = Field(description="its name in the tables, e.g. 'rear air-spring stop'")
    at_most: str | float | None = None
    at_least: str | float | None = None

    @model_validator(mode="after")
    def _one_side(self):
        if (self.at_most is None) == (self.at_least is None):
            raise ValueError("a constraint gives either at_most or at_least (one of them)")
        return self

    @property
    def limit(self) -> str | float:
        return self.at_most if self.at_most is not None else self.at_least

    @property
    def side(self) -> str:
        return "at_most" if self.at_most is not None else "at_least"


class Optimization(Strict):
    """Design optimization by Optuna: `trials` designs chosen by `sampler` (tpe: Tree-structured Parzen
    Estimator, one or several objectives, with constraints; nsga2: NSGA-II, several objectives; random), asked in
    batches of `batch` that run in parallel, every trial's scenarios each one case. The sampler is seeded per trial
    from `seed` and the trial's number, so a run resumed after a kill asks the same designs."""

    variables: tuple[Variable, ...] = Field(min_length=1)
    scenarios: tuple[Scenario, ...] = Field(min_length=1)
    objectives: tuple[Objective, ...] = Field(min_length=1)
    constraints: tuple[Constraint, ...] = ()
    sampler: Literal["tpe", "nsga2", "random"] = "tpe"
    trials: int = Field(description="the trial budget; a rerun with a larger one goes on from the trials done")
    batch: int = Field(default=4, ge=1, description="trials asked at once and run in parallel")
    startup_trials: int = Field(default=10, ge=1, description="tpe: random trials before the model is used")
    population: int = Field(default=16, ge=2, description="nsga2: the population of a generation")
    seed: int = 0

    @model_validator(mode="after")
    def _consistent(self):
        if self.trials < 1:
            raise LocatedError(("trials",), f"the trial budget must be at least 1 (got {self.trials}: no trial runs)")
        for what, items in (
            ("variables", [v.label for v in self.variables]),
            ("scenarios", [s.name for s in self.scenarios]),
            ("objectives and constraints", [c.name for c in (*self.objectives, *self.constraints)]),
        ):
            if len(set(items)) != len(items):
                raise ValueError(f"{what}: names must be unique (got {items})")
        if self.sampler == "nsga2" and len(self.objectives) < 2:
            raise LocatedError(("sampler",), "nsga2 is for several objectives; use tpe for one")
        return self
