"""Plant + force system wired into one Drake diagram, with the static equilibrium solved."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from pydrake.systems.framework import Diagram, DiagramBuilder

from vdstudy.excitations.obstacle_track import TrackRoad
from vdstudy.model.forces import ElementForces, force_system
from vdstudy.model.kinematics import KINEMATICS, element_measures
from vdstudy.model.plant import PlantModel, build_plant
from vdstudy.schema.vehicle import Vehicle


@dataclass
class VehicleSystem:
    """Everything needed to simulate one vehicle on one road at one speed."""

    vehicle: Vehicle
    kinematics: str  # "linearized" or "exact"
    plant_model: PlantModel
    forces: ElementForces
    diagram: Diagram

    @property
    def plant(self):
        return self.plant_model.plant

    @property
    def nq(self) -> int:
        return self.plant.num_positions()

    def rest_state(self, q: np.ndarray) -> np.ndarray:
        """Full continuous state [q; v = 0; z] with every damper-in-series internal state force-free."""
        return np.concatenate([q, np.zeros(self.plant.num_velocities()), self.forces.internal_at_rest(q)])

    def state_derivatives(self, context, x: np.ndarray, t: float = 0.0) -> np.ndarray:
        """Time derivative of the continuous state [q; v] at time t [s] (uses and modifies `context`)."""
        context.SetTime(t)
        context.SetContinuousState(x)
        return self.diagram.EvalTimeDerivatives(context).CopyToVector()


def build_system(
    vehicle: Vehicle, road: TrackRoad | None = None, speed: float = 0.0, kinematics: str = "linearized"
) -> VehicleSystem:
    """Build the diagram: MultibodyPlant ← ForceSystem(plant state), road moving at `speed` [m/s]."""
    builder = DiagramBuilder()
    plant_model = build_plant(vehicle)
    plant = builder.AddSystem(plant_model.plant)
    element_kinematics = KINEMATICS[kinematics](element_measures(vehicle, plant_model), plant_model)
    forces = ElementForces(vehicle, element_kinematics, road, speed, plant.num_positions())
    forces_system = builder.AddSystem(force_system(forces, plant.num_positions(), plant.num_velocities()))
    builder.Connect(plant.get_state_output_port(), forces_system.state_port())
    builder.Connect(forces_system.get_output_port(0), plant.get_applied_generalized_force_input_port())
    builder.ExportOutput(plant.get_state_output_port(), "state")
    diagram = builder.Build()
    # The diagram's continuous state is the plant's [q; v] followed by the force system's z (build order).
    context = diagram.CreateDefaultContext()
    probe = np.arange(diagram.num_continuous_states(), dtype=float)
    context.SetContinuousState(probe)
    plant_state = plant.GetMyContextFromRoot(context).get_continuous_state_vector().CopyToVector()
    if not np.array_equal(plant_state, probe[: plant_state.size]):
        raise AssertionError("unexpected order of the diagram's continuous state")
    return VehicleSystem(
        vehicle=vehicle, kinematics=kinematics, plant_model=plant_model, forces=forces, diagram=diagram
    )
