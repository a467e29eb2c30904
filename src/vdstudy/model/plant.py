"""Vehicle file → Drake MultibodyPlant (continuous) with the file's bodies and joints.

Body frames sit at the centre of mass, aligned with the vehicle axes in the design configuration; every joint
frame sits at the joint's `location`, so all joint coordinates are zero in the design configuration.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from pydrake.math import RigidTransform
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import (
    BallRpyJoint,
    FixedOffsetFrame,
    PlanarJoint,
    PrismaticJoint,
    RevoluteJoint,
    RotationalInertia,
    SpatialInertia,
    WeldJoint,
)

from vdstudy.schema.vehicle import WORLD, Vehicle

# Axis of each coordinate of a vertical_motion joint, vehicle frame.
_AXES = {"bounce": (0.0, 0.0, 1.0), "roll": (1.0, 0.0, 0.0), "pitch": (0.0, 1.0, 0.0)}
# The coordinates of Drake joints with several, in their order in q and v.
_MULTIPLE = {"rpy": ("roll", "pitch", "yaw"), "planar": ("longitudinal", "lateral", "yaw")}


@dataclass
class PlantModel:
    """A finalized plant plus the maps from the vehicle file's names to Drake objects and indices."""

    plant: MultibodyPlant
    body_origin: dict[str, np.ndarray]  # vehicle-frame position of each body frame origin (its COM) [m]
    coordinate_index: dict[tuple[str, str], tuple[int, int]]  # (joint, coordinate) → (q index, v index)

    def frame(self, body: str):
        return self.plant.world_frame() if body == WORLD else self.plant.GetBodyByName(body).body_frame()

    def origin(self, body: str) -> np.ndarray:
        return np.zeros(3) if body == WORLD else self.body_origin[body]


def build_plant(vehicle: Vehicle, gravity=None) -> PlantModel:
    """Create and finalize the MultibodyPlant of `vehicle` (time_step = 0: continuous); `gravity` [m/s²], the
    gravity vector in the vehicle frame, defaults to the vehicle's g along −z (a curve tilts and adds to it)."""
    plant = MultibodyPlant(time_step=0.0)
    plant.mutable_gravity_field().set_gravity_vector([0.0, 0.0, -vehicle.gravity] if gravity is None else gravity)
    origin = {}
    for body in vehicle.bodies:
        i = body.inertia
        rotational = (
            RotationalInertia(i.ixx, i.iyy, i.izz, i.ixy, i.ixz, i.iyz) if i is not None else RotationalInertia(0, 0, 0)
        )
        plant.AddRigidBody(
            name=body.name,
            M_BBo_B=SpatialInertia.MakeFromCentralInertia(body.mass, [0.0, 0.0, 0.0], rotational),
        )
        origin[body.name] = np.array(body.center_of_mass)

    def frame_at(body: str, location, name: str):
        base = plant.world_frame() if body == WORLD else plant.GetBodyByName(body).body_frame()
        offset = np.asarray(location) - (np.zeros(3) if body == WORLD else origin[body])
        return plant.AddFrame(_fixed_frame(name, base, offset))

    joints_created = []  # (vehicle joint name, coordinate name, drake joint)
    for joint in vehicle.joints:
        parent = frame_at(joint.parent, joint.location, f"{joint.name}_parent")
        child = frame_at(joint.child, joint.location, f"{joint.name}_child")
        if joint.kind == "prismatic":
            joints_created.append((joint.name, "axis", PrismaticJoint(joint.name, parent, child, joint.axis)))
        elif joint.kind == "revolute":
            joints_created.append((joint.name, "axis", RevoluteJoint(joint.name, parent, child, joint.axis)))
        elif joint.kind == "spherical":
            joints_created.append((joint.name, "rpy", BallRpyJoint(joint.name, parent, child)))
        elif joint.kind == "planar":
            joints_created.append((joint.name, "planar", PlanarJoint(joint.name, parent, child)))
        elif joint.kind == "weld":
            plant.AddJoint(WeldJoint(joint.name, parent, child, RigidTransform()))
        elif joint.kind == "vertical_motion":
            chain = [parent]
            for dof in joint.dofs[:-1]:
                link = plant.AddRigidBody(f"{joint.name}_{dof}_link", SpatialInertia.Zero())
                chain.append(link.body_frame())
            chain.append(child)
            for dof, inboard, outboard in zip(joint.dofs, chain[:-1], chain[1:], strict=True):
                cls = PrismaticJoint if dof == "bounce" else RevoluteJoint
                joints_created.append((joint.name, dof, cls(f"{joint.name}_{dof}", inboard, outboard, _AXES[dof])))
    joints_created = [(name, coordinate, plant.AddJoint(j)) for name, coordinate, j in joints_created]
    plant.Finalize()
    coordinate_index = {}
    for name, coordinate, drake_joint in joints_created:
        if coordinate in _MULTIPLE:
            for k, c in enumerate(_MULTIPLE[coordinate]):
                coordinate_index[(name, c)] = (
                    drake_joint.position_start() + k,
                    drake_joint.velocity_start() + k,
                )
        else:
            coordinate_index[(name, coordinate)] = (
                drake_joint.position_start(),
                drake_joint.velocity_start(),
            )
    if plant.num_positions() != plant.num_velocities():
        raise AssertionError("joint kinds with nq ≠ nv are not supported by the force system")
    return PlantModel(plant=plant, body_origin=origin, coordinate_index=coordinate_index)


def _fixed_frame(name, base, offset):
    return FixedOffsetFrame(name, base, RigidTransform(np.asarray(offset, dtype=float)))
