"""The `global_sensitivity:` block of a study: the factors, their distributions, the method and its sample."""

from __future__ import annotations

from typing import Literal

from pydantic import Field, model_validator

from vdstudy.factors import Factor, Output
from vdstudy.schema.findings import Finding
from vdstudy.schema.quantities import Length, Strict


class GlobalSensitivity(Strict):
    """Morris elementary effects or Sobol indices (SALib) of every selected per-case metric over the factors.

    morris: `samples` trajectories of `levels` levels, each len(factors) + 1 cases; uniform factors only.
    sobol: Saltelli's design on `samples` base points (a power of two), len(factors) + 2 cases each
    (2 len(factors) + 2 with `second_order`). Confidence intervals by `bootstrap` resamples at `confidence`.
    The nominal point and a one-at-a-time step of every factor (`relative_step`, eq. 5 of Polach & Hajžman 2008)
    are run beside, for the comparison of the rankings and `findings`. Morris' relative μ* = μ* · x0 / (R · |y0|)
    (x0 the factor's nominal value, R its range, y0 the output at the nominal point) is the global counterpart of
    |S|: both are |dy/dx| · x0 / |y0| for a model linear in the factor.
    """

    method: Literal["morris", "sobol"]
    factors: tuple[Factor, ...] = Field(min_length=2)
    samples: int = Field(ge=2, description="morris: trajectories; sobol: base sample, a power of two")
    levels: int = Field(default=4, ge=2, description="morris: grid levels")
    second_order: bool = False
    seed: int = 0
    bootstrap: int = Field(default=1000, ge=100)
    confidence: float = Field(default=0.95, gt=0, lt=1)
    relative_step: float = Field(default=0.1, gt=0, lt=1, description="the one-at-a-time comparison's step")
    outputs: tuple[Output, ...] = Field(default=(), description="default: every row of metrics.csv")
    near_zero: Length = Field(
        default=0.001,
        description="outputs whose nominal |y| is below this are not divided (relative μ*, |S|; lengths only)",
    )
    findings: tuple[Finding, ...] = Field(default=(), description="claims checked globally and one at a time")

    @model_validator(mode="after")
    def _sample(self):
        n = self.samples
        if self.method == "sobol" and n & (n - 1):
            raise ValueError(f"samples: a Sobol base sample is a power of two (got {n}; e.g. {1 << n.bit_length()})")
        if self.method == "morris" and any(f.distribution != "uniform" for f in self.factors):
            raise ValueError("factors: Morris screening samples uniform ranges (give low and high)")
        if self.method == "morris" and self.second_order:
            raise ValueError("second_order: Sobol indices only")
        labels = [f.label for f in self.factors]
        if len(set(labels)) != len(labels):
            raise ValueError(f"factors: each group (and part) once (got {labels})")
        return self
