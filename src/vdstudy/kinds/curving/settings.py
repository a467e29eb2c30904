"""The `curving:` block of a study: the vehicle variants and speeds of its steady curving, and Nadal's flange
angle."""

from __future__ import annotations

import math

from pydantic import Field, model_validator

from vdstudy.schema.errors import LocatedError
from vdstudy.schema.quantities import Angle, Speed, Strict


class SteadyCurving(Strict):
    """Steady curving through the study's `curve` excitation: every variant at every speed, the curving equilibrium
    of every wheel-rail contact (its position and angle of attack relative to the track, its wheels' lateral forces
    and derailment quotients, its work of friction), and a run in the curve from there."""

    variants: tuple[str, ...] = Field(default=("base",), description="vehicle variants; 'base' is the file")
    speeds: tuple[Speed, ...] = Field(min_length=1, description="running speeds, e.g. [40 km/h, 80 km/h]")
    flange_angle: Angle = Field(
        default=math.radians(60.0), description="β of Nadal's limit, the flange's largest contact angle, e.g. '60 deg'"
    )

    @model_validator(mode="after")
    def _values(self):
        if any(s <= 0 for s in self.speeds) or list(self.speeds) != sorted(set(self.speeds)):
            raise LocatedError(("speeds",), "speeds must be positive, distinct and increasing")
        if not 0 < self.flange_angle < math.pi / 2:
            raise LocatedError(("flange_angle",), "flange_angle must lie between 0 and 90 deg")
        return self
