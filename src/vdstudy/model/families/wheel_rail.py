"""Family `wheel_rail`: the creep forces of a wheelset's two wheels on the rails (vdstudy.schema.elements.
WheelRailContact), from the creepages of its contact points at the running speed."""

from __future__ import annotations

import numpy as np

from vdstudy.model.families.base import ElementInputs, Family
from vdstudy.model.network import NetworkBuilder
from vdstudy.schema.elements import WheelRailContact

LINEAR_UP_TO = 0.01  # u = fξ/(μN) below which the table is the linear law f ξ exactly (Kalker's coefficient)


def saturation(u: np.ndarray) -> np.ndarray:
    """Johnson and Vermeulen's creep-force saturation F/(μN) of the normalised creepage u = fξ/(μN) ≥ 0:
    u − u²/3 + u³/27 up to u = 3, then 1 (full sliding). (Shen, Hedrick and Elkins 1983, Vehicle System
    Dynamics 12, their eq. for the heuristic saturation of Kalker's linear forces.)"""
    u = np.minimum(u, 3.0)
    return u - u**2 / 3.0 + u**3 / 27.0


def creep_law(coefficient: float, limit: float) -> tuple[np.ndarray, np.ndarray]:
    """(creepage ξ [-], creep force [N]) table of one wheel and direction: slope `coefficient` f [N] at zero,
    saturating at `limit` μN [N]; odd in ξ, flat beyond sliding.

    The first point lies on the tangent (u = LINEAR_UP_TO, a deviation from the cubic of u²/3 = 3e-5 μN), so that
    small creepages, and a linearization about a straight run, see Kalker's coefficient itself."""
    u = np.concatenate([[LINEAR_UP_TO], np.geomspace(0.03, 0.3, 5)[:-1], np.linspace(0.3, 3.0, 19), [6.0]])
    force = np.concatenate([[LINEAR_UP_TO], saturation(u[1:])])
    u, force = np.concatenate([-u[::-1], [0.0], u]), np.concatenate([-force[::-1], [0.0], force])
    return u * limit / coefficient, force * limit


def force(element: WheelRailContact, inputs: ElementInputs, network: NetworkBuilder):
    """T of each measure = the creep law of its creepage, ξx = u̇/V ∓ γ y/r0 ∓ bκ (left, right) and
    ξy = ẏc/V − ψ, with y and ψ the contact points' mean lateral displacement and yaw (ψ = (u_right − u_left)/(2b))
    relative to the track under the wheelset (curvature κ: at x_c it lies κ x_c²/2 to the side and turns by κ x_c);
    the flange law of y adds its force to the lateral measure of the wheel on that side."""
    if inputs.speed <= 0.0:
        raise ValueError(
            f"force element {element.name!r}: a wheel-rail contact needs a running speed above 0 (its creepages "
            "are relative to it); give the study a speed"
        )
    lateral_left, lateral_right, longitudinal_left, longitudinal_right = inputs.arguments
    rates = dict(zip(WheelRailContact.PARTS, inputs.rates, strict=True))
    b, r0, speed, curvature = element.contact_half_distance, element.rolling_radius, inputs.speed, inputs.curvature
    x = element.center[0]
    lateral = 0.5 * (lateral_left + lateral_right) - 0.5 * curvature * x**2
    yaw = (longitudinal_right - longitudinal_left) * (0.5 / b) - curvature * x
    limit = element.friction_coefficient * element.wheel_load
    longitudinal_law = creep_law(element.creep_coefficients.longitudinal, limit)
    lateral_law = creep_law(element.creep_coefficients.lateral, limit)
    radius_term = lateral * (element.conicity / r0) + b * curvature
    creepages = {
        "lateral_left": (rates["lateral_left"] * (1.0 / speed) - yaw, lateral_law),
        "lateral_right": (rates["lateral_right"] * (1.0 / speed) - yaw, lateral_law),
        "longitudinal_left": (rates["longitudinal_left"] * (1.0 / speed) - radius_term, longitudinal_law),
        "longitudinal_right": (rates["longitudinal_right"] * (1.0 / speed) + radius_term, longitudinal_law),
    }
    forces = {part: network.law(law, creepage) for part, (creepage, law) in creepages.items()}
    if element.flange is not None:  # on the left wheel when the wheelset is to the left, else on the right one
        flange = network.law(element.flange.as_table(), lateral)
        forces["lateral_left"] = forces["lateral_left"] + network.ramp(flange)
        forces["lateral_right"] = forces["lateral_right"] - network.ramp(-flange)
    return tuple(forces[part] for part in WheelRailContact.PARTS), []


FAMILY = Family(force, parts=WheelRailContact.PARTS)
KINDS = ("wheel_rail_contact",)
