"""Joints of a vehicle file: how a body moves relative to its parent, and the coordinates each joint has.

Every joint coordinate is zero in the design configuration.
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Discriminator, Field, model_validator

from vdstudy.schema.errors import LocatedError
from vdstudy.schema.quantities import Direction, Position, Strict

Coordinate = Literal["bounce", "roll", "pitch", "yaw", "axis", "longitudinal", "lateral"]


class _Joint(Strict):
    name: str
    parent: str = Field(description="body name or 'world'")
    child: str
    location: Position = Field(description="joint origin in the vehicle frame (design configuration)")
    source: str | None = None


class PrismaticJoint(_Joint):
    """A translation of the child along `axis` (parent frame)."""

    kind: Literal["prismatic"]
    axis: Direction = (0.0, 0.0, 1.0)


class RevoluteJoint(_Joint):
    """A rotation of the child about `axis` (parent frame) through the joint's location."""

    kind: Literal["revolute"]
    axis: Direction


class SphericalJoint(_Joint):
    """Three rotations (roll, pitch, yaw coordinates); add joint_spring elements for torsional stiffness."""

    kind: Literal["spherical"]


class WeldJoint(_Joint):
    """The child fixed to the parent."""

    kind: Literal["weld"]


class VerticalMotionJoint(_Joint):
    """Bounce (z), roll (about x) and/or pitch (about y) of the child about `location`, in that order."""

    kind: Literal["vertical_motion"]
    dofs: tuple[Literal["bounce", "roll", "pitch"], ...] = ("bounce", "roll", "pitch")

    @model_validator(mode="after")
    def _dofs(self):
        order = ["bounce", "roll", "pitch"]
        if (
            not self.dofs
            or len(set(self.dofs)) != len(self.dofs)
            or list(self.dofs) != sorted(self.dofs, key=order.index)
        ):
            raise LocatedError(("dofs",), "dofs must be a non-empty subset of [bounce, roll, pitch] in that order")
        return self


class PlanarJoint(_Joint):
    """Translation along x and y and yaw about z of the child (Drake's PlanarJoint): a model in plan view.

    Coordinates `longitudinal` and `lateral` [m] along the parent's x and y at `location`, `yaw` [rad] about z.
    """

    kind: Literal["planar"]


Joint = Annotated[
    PrismaticJoint | RevoluteJoint | SphericalJoint | WeldJoint | VerticalMotionJoint | PlanarJoint,
    Discriminator("kind"),
]


def joint_coordinates(joint) -> tuple[str, ...]:
    """The coordinate names of a joint (for joint springs, joint_coordinate channels and initial offsets)."""
    return {
        "prismatic": ("axis",),
        "revolute": ("axis",),
        "spherical": ("roll", "pitch", "yaw"),
        "weld": (),
        "vertical_motion": tuple(getattr(joint, "dofs", ())),
        "planar": ("longitudinal", "lateral", "yaw"),
    }[joint.kind]


def is_rotation(joint, coordinate: str) -> bool:
    """Whether a coordinate of the joint is an angle (else a translation)."""
    return coordinate in ("roll", "pitch", "yaw") or joint.kind == "revolute"
