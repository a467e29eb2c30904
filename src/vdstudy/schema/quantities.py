"""Pydantic field types for quantities with units: each validates a unit string and stores SI floats."""

from __future__ import annotations

import math
from typing import Annotated

from pydantic import BaseModel, BeforeValidator, ConfigDict, WithJsonSchema

from vdstudy.units import DIMENSIONS, to_si


def _scalar(dimension: str):
    example = DIMENSIONS[dimension][1]

    def parse(value):
        return to_si(value, dimension)

    return Annotated[
        float,
        BeforeValidator(parse),
        WithJsonSchema(
            {
                **({"type": ["string", "number"]} if dimension in ("angle", "dimensionless") else {"type": "string"}),
                "description": f"{dimension.replace('_', ' ')} with its unit, e.g. '1.5 {example}'",
            }
        ),
    ]


def _vector(dimension: str):
    """A 3-vector of one dimension: '[1.2, 0, 0.5] m' or a list of three unit strings."""
    example = DIMENSIONS[dimension][1]

    def parse(value):
        if isinstance(value, str) and value.strip().startswith("["):
            body, _, unit = value.strip()[1:].partition("]")
            items = [f"{part.strip()} {unit.strip()}" for part in body.split(",")]
        elif isinstance(value, list | tuple):
            items = list(value)
        else:
            raise ValueError(f"expected a 3-vector such as '[0, 0, 0.5] {example}', got {value!r}")
        if len(items) != 3:
            raise ValueError(f"expected 3 components, got {len(items)}")
        return tuple(to_si(item, dimension) for item in items)

    return Annotated[
        tuple[float, float, float],
        BeforeValidator(parse),
        WithJsonSchema(
            {
                "description": f"3-vector ({dimension}) in the vehicle frame (x forward, y left, z up), "
                f"e.g. '[1.2, 0, 0.5] {example}'",
                "anyOf": [
                    {"type": "string"},
                    {"type": "array", "items": {"type": "string"}, "minItems": 3, "maxItems": 3},
                ],
            }
        ),
    ]


def _direction(value):
    numbers = isinstance(value, list | tuple) and all(type(c) in (int, float) and math.isfinite(c) for c in value)
    if not numbers or len(value) != 3:
        raise ValueError(f"expected a direction [x, y, z] of three numbers, got {value!r}")
    norm = math.hypot(*(float(c) for c in value))  # no overflow of the squares of huge components
    if norm == 0 or not math.isfinite(norm):
        raise ValueError(f"a direction must be a non-zero vector of finite length, got {value!r}")
    return tuple(float(c) / norm for c in value)


Length = _scalar("length")
Mass = _scalar("mass")
Time = _scalar("time")
Speed = _scalar("speed")
Acceleration = _scalar("acceleration")
Angle = _scalar("angle")
Force = _scalar("force")
Stiffness = _scalar("stiffness")
Damping = _scalar("damping")
Inertia = _scalar("inertia")
Position = _vector("length")
ForceVector = _vector("force")
TorqueVector = _vector("torque")
Direction = Annotated[
    tuple[float, float, float],
    BeforeValidator(_direction),
    WithJsonSchema({"type": "array", "items": {"type": "number"}, "minItems": 3, "maxItems": 3}),
]


class Strict(BaseModel):
    """Base of every file model: unknown keys are errors, models are immutable."""

    model_config = ConfigDict(extra="forbid", frozen=True)
