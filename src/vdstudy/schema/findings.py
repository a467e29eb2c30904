"""Claims a study states about its sensitivities (`findings:` of the sensitivity and global_sensitivity
kinds): one selection of parameters and extremes against another."""

from __future__ import annotations

from typing import Literal

from pydantic import Field

from vdstudy.schema.quantities import Strict


class Selection(Strict):
    """Some relative sensitivities: of these parameters, on these channels (default all), these extremes."""

    parameters: tuple[str, ...] = Field(min_length=1)
    channels: tuple[str, ...] = ()
    extremes: tuple[Literal["min", "max"], ...] = ()


class Finding(Strict):
    """A claim to check: the mean sensitivity measure over `larger` (|S|; globally: relative μ* or ST) exceeds
    `factor` × that over `smaller`."""

    claim: str
    larger: Selection
    smaller: Selection
    factor: float = Field(default=1.0, gt=0)
