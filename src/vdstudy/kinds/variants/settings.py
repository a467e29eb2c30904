"""The `variants:` block of a study: named variants of the vehicle file run side by side, and claims."""

from __future__ import annotations

from typing import Literal

from pydantic import Field

from vdstudy.schema.quantities import Strict
from vdstudy.schema.study import ChannelGroup


class VariantSelection(Strict):
    """Extremes of some variants (default all), channels (default all) and extremes (default min and max)."""

    variants: tuple[str, ...] = ()
    channels: tuple[str, ...] = ()
    extremes: tuple[Literal["min", "max"], ...] = ()


class Variants(Strict):
    """Named variants of the vehicle file (its `variants:`), run side by side; 'base' is the file as it is."""

    cases: tuple[str, ...] = Field(min_length=1)
    findings: tuple[VariantFinding, ...] = ()
    groups: tuple[ChannelGroup, ...] = Field(default=(), description="channel groups of the agreement table")


class VariantFinding(Strict):
    """A claim to check on a variants study: metric(larger) > factor × metric(smaller).

    metric mean_absolute_extreme: mean |extreme| [mm] of the selected variants, channels and extremes;
    mean_absolute_difference: mean |ours − reference| [mm] of the selection.
    """

    claim: str
    metric: Literal["mean_absolute_extreme", "mean_absolute_difference"]
    larger: VariantSelection
    smaller: VariantSelection
    factor: float = Field(default=1.0, gt=0)
