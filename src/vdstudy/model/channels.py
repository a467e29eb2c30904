"""Monitored channels computed from sampled states: deflections and displacements relative to static, and
accelerations (vdstudy.model.accelerations)."""

from __future__ import annotations

import numpy as np

from vdstudy.model.kinematics import KINEMATICS, JointCoordinate, PointPair
from vdstudy.model.plant import PlantModel
from vdstudy.model.system import VehicleSystem
from vdstudy.schema.vehicle import AccelerationChannel, ElementChannel, JointCoordinateChannel, channel_dimension
from vdstudy.units import unit_scale


def channel_values(
    system: VehicleSystem,
    names: tuple[str, ...],
    times: np.ndarray,
    states: np.ndarray,
    q_static: np.ndarray,
    elements: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None,
    rates: np.ndarray | None = None,
) -> dict[str, np.ndarray]:
    """Values of the named channels in their own units at `times` [s]; `states` is [q; v; z] × samples;
    `elements`: ElementForces.evaluate(times, states) if the caller has it already; `rates`: the states' time
    derivatives, if the caller has them (acceleration channels then take v̇ from them)."""
    vehicle, forces, nq = system.vehicle, system.forces, system.nq
    q = states[:nq]
    s, sd, element_force = elements if elements is not None else forces.evaluate(times, states)
    s_static, _, _ = forces.evaluate(np.zeros(1), system.rest_state(q_static)[:, None])
    index = {name: i for i, name in enumerate(forces.names)}
    displacements = _measured_channels(system, names, q, q_static)
    accelerations = [c for c in map(vehicle.channel, names) if isinstance(c, AccelerationChannel)]
    if accelerations:
        from vdstudy.model.accelerations import point_accelerations

        displacements |= point_accelerations(system, accelerations, times, states, rates)
    out = {}
    for name in names:
        channel = vehicle.channel(name)
        if isinstance(channel, ElementChannel):
            i = index[channel.measure]
            si = {
                "element_deflection": s[i] - s_static[i, 0],
                "element_velocity": sd[i],
                "element_force": element_force[i],
            }[channel.kind]
        else:
            si = displacements[name]
        out[name] = si / unit_scale(channel.unit, channel_dimension(channel, vehicle))
    return out


def _measured_channels(system: VehicleSystem, names, q: np.ndarray, q_static: np.ndarray) -> dict[str, np.ndarray]:
    """Relative-displacement [m] and joint-coordinate [m, rad] channels from static equilibrium, with the system's
    kinematics."""
    channels = [system.vehicle.channel(n) for n in names]
    channels = [c for c in channels if not isinstance(c, ElementChannel | AccelerationChannel)]
    if not channels:
        return {}
    measures = [channel_measure(system.plant_model, c) for c in channels]
    kinematics = KINEMATICS[system.kinematics](measures, system.plant_model)
    states = np.vstack([np.column_stack([q_static, q]), np.zeros((system.nq, q.shape[1] + 1))])
    values, _ = kinematics.evaluate(states)
    values = values[: len(channels)]
    return {c.name: values[k, 1:] - values[k, 0] for k, c in enumerate(channels)}


def channel_measure(model: PlantModel, channel) -> PointPair | JointCoordinate:
    """What a relative_displacement or joint_coordinate channel measures."""
    if isinstance(channel, JointCoordinateChannel):
        return JointCoordinate(*model.coordinate_index[(channel.joint, channel.coordinate)])
    return PointPair(channel.a, channel.b, channel.direction)


def tire_lift_off(system: VehicleSystem, times: np.ndarray, force: np.ndarray) -> dict[str, dict]:
    """Per tire: total time off the road [s], the samples with zero contact force (the tire carries nothing, also
    while still compressed but rebounding faster than its damping lets it push), and the number of lift-offs;
    `force`: every element's force at every sample (ElementForces.evaluate)."""
    step = float(times[1] - times[0]) if times.size > 1 else 0.0
    result = {}
    for i in system.forces.tire_index:
        off = force[i] <= 0.0
        result[system.forces.names[i]] = {
            "time_off_s": float(off.sum() * step),
            "lift_offs": int(np.count_nonzero(off[1:] & ~off[:-1]) + (1 if off.size and off[0] else 0)),
        }
    return result
