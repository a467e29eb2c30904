"""Static equilibrium: the joint coordinates at which gravity and the element forces balance (v = 0).

Solved, not settled: Newton-type root finding (scipy `root`, hybrid method) on the generalized accelerations
at zero velocity on the flat road, starting from the design configuration (or a given guess). The result is
accepted on the residual generalized forces M(q)·v̇, so that a light body (a damper's auxiliary mass) does not
dominate the tolerance, relative to the forces that act: the weight (where gravity does work) and the applied
loads. The largest residual force is returned so every case can state how well the equilibrium was met.

Where the root finders stall from the start (a tire that just touches the road there while a changed preload
pushes its wheel down: its force law has a kink at zero and is flat beyond), the vehicle is first let settle
for a few seconds with extra damping on the frozen, flat road, and the root is solved from there.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import root

from vdstudy.model.kinematics import KINEMATICS, element_measures
from vdstudy.model.plausibility import design_length
from vdstudy.model.system import VehicleSystem
from vdstudy.schema.elements import AppliedLoad

# hybr first; Levenberg-Marquardt where hybr stalls at a just-touching tire (a kink of its law); options per nq
ROOT_FINDERS = {
    "hybr": lambda nq: {"xtol": 1e-13, "maxfev": 200 * (nq + 1)},
    "lm": lambda nq: {"xtol": 1e-15, "ftol": 1e-15},
}
SETTLED = "settled 3 s with extra damping, then scipy root (hybr)"


class StaticEquilibriumError(RuntimeError):
    """The solver found no static equilibrium (the vehicle has no stable rest position)."""


@dataclass(frozen=True)
class Equilibrium:
    q: np.ndarray  # joint coordinates [m, rad]
    residual: float  # largest remaining generalized force [N, N m]
    iterations: int
    method: str = "scipy root (hybr)"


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
    best = None
    for method, options in ROOT_FINDERS.items():
        solution = root(accelerations, np.zeros(nq), method=method, options=options(nq))
        residual = largest_residual_force(solution.x)
        if best is None or residual < best[2] or not np.isfinite(best[2]):
            best = (f"scipy root ({method})", solution, residual)
        if residual <= tolerance:
            break
    method, solution, residual = best
    if not residual <= tolerance:
        relaxed = root(
            accelerations, settle(system, context, start) - start, method="hybr", options=ROOT_FINDERS["hybr"](nq)
        )
        relaxed_residual = largest_residual_force(relaxed.x)
        if relaxed_residual < residual or not np.isfinite(residual):
            method, solution, residual = SETTLED, relaxed, relaxed_residual
    if not residual <= tolerance:  # also a NaN residual
        raise StaticEquilibriumError(
            f"no static equilibrium found: largest residual generalized force {residual:.3g} N after "
            f"{solution.nfev} evaluations ({solution.message}); check the supports (tires, springs) and preloads"
        )
    check_lengths(system, start + solution.x)
    return Equilibrium(q=start + solution.x, residual=residual, iterations=int(solution.nfev), method=method)


def check_lengths(system: VehicleSystem, q: np.ndarray) -> None:
    """Raise StaticEquilibriumError if a two-point element is compressed to zero length or through it at q: the
    balance of forces found there is not a state the vehicle can be in (e.g. a spring too soft for its load).

    Judged on the span's projection on the element's design direction (linearized kinematics), which an element
    turned inside out makes negative also where its exact length, a distance, is positive again."""
    kinematics = system.forces.kinematics
    if system.kinematics != "linearized":
        kinematics = KINEMATICS["linearized"](element_measures(system.vehicle, system.plant_model), system.plant_model)
    deflection = kinematics.q_rows @ q
    for owner, s in zip(system.forces.owner, deflection, strict=True):
        element = system.vehicle.force_elements[owner]
        length = design_length(element)
        if length > 1e-9 and length + s <= 0.0:
            raise StaticEquilibriumError(
                f"no physical static equilibrium: force element {element.name!r} would be compressed by "
                f"{-s * 1e3:.1f} mm, through its whole length of {length * 1e3:.1f} mm; it cannot carry its load"
            )


def settle(system: VehicleSystem, context, start: np.ndarray, seconds: float = 3.0, damping: float = 5.0) -> np.ndarray:
    """Joint coordinates after `seconds` [s] of motion from rest at `start` on the road frozen at t = 0, with an
    extra velocity damping of `damping` [1/s] on every coordinate: a start inside the root finders' reach."""
    nq, nv = system.nq, system.plant.num_velocities()

    def rates(_, x):  # dampers in series with bushings stay force-free: the extra damping settles
        state = system.rest_state(x[:nq])
        state[nq : nq + nv] = x[nq:]
        derivative = system.state_derivatives(context, state)
        return np.concatenate([derivative[:nq], derivative[nq : nq + nv] - damping * x[nq:]])

    motion = solve_ivp(rates, (0.0, seconds), np.concatenate([start, np.zeros(nv)]), rtol=1e-4, atol=1e-9)
    return motion.y[:nq, -1]
