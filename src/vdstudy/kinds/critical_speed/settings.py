"""The `critical_speed:` block of a study: variants, the speed range searched, the free runs that check it."""

from __future__ import annotations

from pydantic import Field, model_validator

from vdstudy.schema.errors import LocatedError
from vdstudy.schema.quantities import Length, Speed, Strict, Time
from vdstudy.schema.study import CoordinateOffset


class CriticalSpeed(Strict):
    """The lowest speed of `search` at which an oscillatory mode of the linearized vehicle is undamped, per
    variant, to `tolerance`; and free runs at `speeds` from `offsets`, whose rate of growth or decay of `channel`
    (judged while its amplitude stays below `linear_amplitude`) is compared with the eigenvalues'."""

    variants: tuple[str, ...] = Field(default=("base",), description="vehicle variants; 'base' is the file")
    search: tuple[Speed, Speed] = Field(description="lowest and highest speed searched, e.g. [20 km/h, 300 km/h]")
    tolerance: Speed = Field(default=0.1 / 3.6, description="bisection tolerance on the critical speed")
    speeds: tuple[Speed, ...] = Field(min_length=1, description="speeds of the free runs (time-domain check)")
    offsets: tuple[CoordinateOffset, ...] = Field(min_length=1, description="the free runs' initial offsets")
    channel: str = Field(description="a lateral displacement channel whose growth the free runs are judged by")
    linear_amplitude: Length = Field(description="the channel's amplitude up to which a run is judged linear")
    duration: Time

    @model_validator(mode="after")
    def _ranges(self):
        if not 0 < self.search[0] < self.search[1]:
            raise LocatedError(("search",), "search must be two increasing speeds above 0")
        if self.tolerance <= 0:
            raise LocatedError(("tolerance",), "tolerance must be positive")
        if any(s <= 0 for s in self.speeds) or list(self.speeds) != sorted(set(self.speeds)):
            raise LocatedError(("speeds",), "speeds must be positive, distinct and increasing")
        if self.linear_amplitude <= 0:
            raise LocatedError(("linear_amplitude",), "linear_amplitude must be positive")
        if self.duration <= 0:
            raise LocatedError(("duration",), "duration must be positive")
        return self
