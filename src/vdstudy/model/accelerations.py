"""Acceleration channels: the absolute acceleration of body points from the plant's own accelerations.

At every sample each body's spatial acceleration comes from the generalized accelerations v̇: those the integrator
recorded (its time derivatives at the steps' ends, interpolated between them with the states' Hermite segments,
vdstudy.model.step_record), by the plant's kinematics alone (Drake's CalcSpatialAccelerationsFromVdot); without
them (the load steps of a static load, a single state), from the plant's forward dynamics under the force
system's forces and the road at that time (EvalBodySpatialAccelerationInWorld), which costs a derivative
evaluation per sample. A point P fixed on body B accelerates as a_P = a_Bo + α × r + ω × (ω × r), r = p_BoP in
world axes, projected on the channel's direction: fixed in the world, or fixed in the body and turning with it.
No positions are differentiated.
"""

from __future__ import annotations

import numpy as np

from vdstudy.model.system import VehicleSystem


def point_accelerations(
    system: VehicleSystem, channels, times: np.ndarray, states: np.ndarray, rates: np.ndarray | None = None
) -> dict:
    """{name: acceleration [m/s²] at each sample} of the AccelerationChannel `channels`; `states` is [q; v; z] ×
    samples at `times` [s], `rates` their time derivatives (or None: from the forward dynamics)."""
    plant, model = system.plant, system.plant_model
    context = system.diagram.CreateDefaultContext()
    plant_context = plant.GetMyContextFromRoot(context)
    bodies = list(dict.fromkeys(c.at.body for c in channels))
    index = {body: k for k, body in enumerate(bodies)}
    drake_bodies = [plant.GetBodyByName(body) for body in bodies]
    # per sample and body: rotation R_WB (3 × 3), angular velocity ω and acceleration α, origin acceleration a_Bo
    rotation = np.empty((times.size, len(bodies), 3, 3))
    kinematics = np.empty((times.size, len(bodies), 3, 3))  # rows: ω, α, a_Bo
    system.set_state(context, states[:, 0], float(times[0]))  # and the load factor, the same at every sample
    nq, nv = plant.num_positions(), plant.num_velocities()
    for j, t in enumerate(times):
        context.SetTime(float(t))
        context.SetContinuousState(states[:, j])
        if rates is not None:
            accelerations = plant.CalcSpatialAccelerationsFromVdot(plant_context, rates[nq : nq + nv, j])
        for k, body in enumerate(drake_bodies):
            rotation[j, k] = plant.EvalBodyPoseInWorld(plant_context, body).rotation().matrix()
            kinematics[j, k, 0] = plant.EvalBodySpatialVelocityInWorld(plant_context, body).rotational()
            if rates is None:
                acceleration = plant.EvalBodySpatialAccelerationInWorld(plant_context, body)
            else:
                acceleration = accelerations[int(body.index())]
            kinematics[j, k, 1], kinematics[j, k, 2] = acceleration.rotational(), acceleration.translational()
    out = {}
    for c in channels:
        k = index[c.at.body]
        r = rotation[:, k] @ (np.asarray(c.at.point) - model.origin(c.at.body))  # p_BoP in world, samples × 3
        omega, alpha, origin = kinematics[:, k, 0], kinematics[:, k, 1], kinematics[:, k, 2]
        a = origin + np.cross(alpha, r) + np.cross(omega, np.cross(omega, r))
        direction = rotation[:, k] @ np.asarray(c.direction) if c.axes == "body" else np.asarray(c.direction)
        out[c.name] = np.einsum("ij,ij->i", np.broadcast_to(direction, a.shape), a)
    return out
