"""The `critical_damping:` block of a study: loadings, modes of free oscillation and the damper-scale sweep."""

from __future__ import annotations

from pydantic import Field, model_validator

from vdstudy.schema.errors import LocatedError
from vdstudy.schema.quantities import Strict, Time
from vdstudy.schema.study import CoordinateOffset


class Mode(Strict):
    """A mode of free oscillation: the initial offsets that start it and the channel whose decay is judged."""

    name: str
    offsets: tuple[CoordinateOffset, ...] = Field(min_length=1)
    channel: str = Field(description="a displacement channel (relative to static equilibrium) of the mode")


class CriticalDamping(Strict):
    """The smallest total damping at which each mode's free oscillation is aperiodic, per loading.

    Every loading × mode × scale is one free oscillation with the dampers of `damping_group` scaled; a case is
    aperiodic when it overshoots the static equilibrium by less than `overshoot_tolerance` × its initial offset.
    """

    damping_group: str = Field(description="parameter group of all the car's dampers (linear laws)")
    loadings: tuple[str, ...] = Field(default=("base",), description="vehicle variants; 'base' is the file")
    modes: tuple[Mode, ...] = Field(min_length=1)
    scales: tuple[float, ...] = Field(min_length=2, description="factors on the dampers of the sweep, > 0")
    duration: Time
    overshoot_tolerance: float = Field(default=1e-3, gt=0, lt=1)
    recommended: tuple[float, float] = Field(default=(0.25, 0.35), description="fractions of critical")

    @model_validator(mode="after")
    def _scales(self):
        if any(s <= 0 for s in self.scales) or list(self.scales) != sorted(set(self.scales)):
            raise LocatedError(("scales",), "scales must be positive, distinct and increasing")
        if self.duration <= 0:
            raise LocatedError(("duration",), "duration must be positive")
        return self
