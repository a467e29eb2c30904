"""Acceleration channels: the absolute acceleration of body points from the plant's own accelerations.

At every sample the diagram's time derivative gives the generalized accelerations v̇ (the force system and the
road at that time), and the point's acceleration in the world is a_P = J_P(q) v̇ + J̇_P(q, v) v (Drake's
translational Jacobian and bias acceleration), projected on the channel's direction: fixed in the world, or
fixed in the body and turning with it. No positions are differentiated.
"""

from __future__ import annotations

import numpy as np
from pydrake.multibody.tree import JacobianWrtVariable

from vdstudy.model.system import VehicleSystem


def point_accelerations(system: VehicleSystem, channels, times: np.ndarray, states: np.ndarray) -> dict:
    """{name: acceleration [m/s²] at each sample} of the AccelerationChannel `channels`; `states` is [q; v; z] ×
    samples at `times` [s]."""
    plant, model, nq = system.plant, system.plant_model, system.nq
    context = system.diagram.CreateDefaultContext()
    plant_context = plant.GetMyContextFromRoot(context)
    world = plant.world_frame()
    points = [
        (model.frame(c.at.body), (np.asarray(c.at.point) - model.origin(c.at.body)).reshape(3, 1), c) for c in channels
    ]
    out = {c.name: np.empty(times.size) for c in channels}
    for j, t in enumerate(times):
        v_dot = system.state_derivatives(context, states[:, j], float(t))[nq : 2 * nq]
        for frame, p_BoP_B, channel in points:
            jacobian = plant.CalcJacobianTranslationalVelocity(
                plant_context, JacobianWrtVariable.kV, frame, p_BoP_B, world, world
            )
            bias = plant.CalcBiasTranslationalAcceleration(
                plant_context, JacobianWrtVariable.kV, frame, p_BoP_B, world, world
            )[:, 0]
            direction = np.asarray(channel.direction)
            if channel.axes == "body":
                direction = frame.CalcRotationMatrixInWorld(plant_context).matrix() @ direction
            out[channel.name][j] = direction @ (jacobian @ v_dot + bias)
    return out
