"""The `uncertainty:` block of a study: factors with their scatter, the sampling, the statistics and limits."""

from __future__ import annotations

from typing import Literal

from pydantic import Field, model_validator

from vdstudy.factors import Factor, Output
from vdstudy.schema.quantities import Strict


class Limit(Strict):
    """A limit of some outputs (rows of metrics.csv, selected as an output is): the probability that a case's
    value exceeds `above` (or falls below `below`), a value with the output's kind of unit ('40 mm')."""

    label: str | None = Field(default=None, description="its name in the report, e.g. 'air-spring travel stop'")
    metric: str
    channels: tuple[str, ...] = ()
    windows: tuple[str, ...] = ()
    above: str | None = None
    below: str | None = None

    @model_validator(mode="after")
    def _one_side(self):
        if (self.above is None) == (self.below is None):
            raise ValueError("a limit gives either above or below (one of them)")
        return self

    @property
    def output(self) -> Output:
        return Output(metric=self.metric, channels=self.channels, windows=self.windows)

    @property
    def value(self) -> str:
        return self.above if self.above is not None else self.below


class Uncertainty(Strict):
    """Propagation of parameter scatter (e.g. manufacturing tolerances) to every selected per-case metric.

    `samples` cases drawn by `sampling`: monte_carlo (independent draws), latin_hypercube, or sobol (a scrambled
    Sobol sequence; `samples` a power of two); each uniform draw is mapped through the factor's distribution.
    Confidence intervals by `bootstrap` resamples at `confidence` (treating the cases as independent draws, which
    overstates them for latin_hypercube and sobol); exceedance probabilities with Clopper-Pearson intervals.
    """

    sampling: Literal["monte_carlo", "latin_hypercube", "sobol"] = "monte_carlo"
    factors: tuple[Factor, ...] = Field(min_length=1)
    samples: int = Field(ge=8)
    seed: int = 0
    percentiles: tuple[float, ...] = Field(default=(5.0, 50.0, 95.0))
    bootstrap: int = Field(default=1000, ge=100)
    confidence: float = Field(default=0.95, gt=0, lt=1)
    outputs: tuple[Output, ...] = Field(default=(), description="default: every row of metrics.csv")
    limits: tuple[Limit, ...] = ()

    @model_validator(mode="after")
    def _sample(self):
        n = self.samples
        if self.sampling == "sobol" and n & (n - 1):
            raise ValueError(f"samples: a Sobol sequence takes a power of two (got {n}; e.g. {1 << n.bit_length()})")
        if any(not 0 < p < 100 for p in self.percentiles):
            raise ValueError("percentiles: each between 0 and 100 (exclusive)")
        labels = [f.label for f in self.factors]
        if len(set(labels)) != len(labels):
            raise ValueError(f"factors: each group (and part) once (got {labels})")
        return self
