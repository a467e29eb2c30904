"""Static equilibrium: the joint coordinates at which gravity and the element forces balance (v = 0).

Solved, not settled: Newton-type root finding (scipy `root`, hybrid method) on the generalized accelerations
at zero velocity on the flat road, starting from the design configuration (or a given guess). The result is
accepted on the residual generalized forces M(q)·v̇, so that a light body (a damper's auxiliary mass) does not
dominate the tolerance, relative to the forces that act: the weight (where gravity does work) and the applied
loads. The largest residual force is returned so every case can state how well the equilibrium was met.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import root

from vdstudy.model.system import VehicleSystem
from vdstudy.schema.vehicle import AppliedLoad


class StaticEquilibriumError(RuntimeError):
    """The solver found no static equilibrium (the vehicle has no stable rest position)."""


@dataclass(frozen=True)
class Equilibrium:
    q: np.ndarray  # joint coordinates [m, rad]
    residual: float  # largest remaining generalized force [N, N m]
    iterations: int


def force_scale(system: VehicleSystem, plant_context) -> float:
    """The largest of the total weight (if gravity does work on some coordinate), the applied loads at the
    current load factor (moments per metre) and 1 N: the static tolerance is relative to it [N]."""
    vehicle = system.vehicle
    system.plant.SetPositions(plant_context, np.zeros(system.nq))
    gravity_works = np.any(system.plant.CalcGravityGeneralizedForces(plant_context) != 0)
    weight = vehicle.gravity * sum(b.mass for b in vehicle.bodies) if gravity_works else 0.0
    loads = [e for e in vehicle.force_elements if isinstance(e, AppliedLoad)]
    applied = abs(system.forces.load_factor) * sum(np.linalg.norm(e.force) + np.linalg.norm(e.moment) for e in loads)
    return max(weight, applied, 1.0)


def solve_static_equilibrium(
    system: VehicleSystem, relative_tolerance: float = 1e-8, start: np.ndarray | None = None
) -> Equilibrium:
    """Solve for the rest configuration from `start` (default the design configuration); the residual force must
    be below relative_tolerance × the force scale (`force_scale`)."""
    context = system.diagram.CreateDefaultContext()
    plant_context = system.plant.GetMyContextFromRoot(context)
    nq, nv = system.nq, system.plant.num_velocities()

    start = np.zeros(nq) if start is None else start

    def accelerations(step):  # of q = start + step; dampers in series with bushings are force-free at rest
        return system.state_derivatives(context, system.rest_state(start + step))[nq : nq + nv]

    tolerance = relative_tolerance * force_scale(system, plant_context)

    def largest_residual_force(step) -> float:
        return float(np.max(np.abs(system.plant.CalcMassMatrix(plant_context) @ accelerations(step))))

    # solved for the step from the start: finite-difference steps relative to a tiny coordinate of a warm start
    # (1e-17 m) would be lost in rounding
    solution = root(accelerations, np.zeros(nq), method="hybr", options={"xtol": 1e-13, "maxfev": 200 * (nq + 1)})
    residual = largest_residual_force(solution.x)
    if not residual <= tolerance:
        # hybr can stall where a tire just touches at the design configuration (a kink of its law);
        # Levenberg-Marquardt from the same start gets past it
        fallback = root(accelerations, np.zeros(nq), method="lm", options={"xtol": 1e-15, "ftol": 1e-15})
        fallback_residual = largest_residual_force(fallback.x)
        if fallback_residual < residual or not np.isfinite(residual):
            solution, residual = fallback, fallback_residual
    if not residual <= tolerance:  # also a NaN residual
        raise StaticEquilibriumError(
            f"no static equilibrium found: largest residual generalized force {residual:.3g} N after "
            f"{solution.nfev} evaluations ({solution.message}); check the supports (tires, springs) and preloads"
        )
    return Equilibrium(q=start + solution.x, residual=residual, iterations=int(solution.nfev))
