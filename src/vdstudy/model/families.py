"""Force-element families: how each kind of element of a vehicle file becomes expressions of the force network.

Every element i has an argument s_i and its rate ṡ_i (vdstudy.model.kinematics) and one force T_i conjugate to
s_i. A family says how many internal states z an element has, whether it touches the road, and gives T_i and
the internal rates ż as expressions (vdstudy.model.network) of its inputs: laws, sums and ramps. A new family
(a law with memory: a hysteretic damper, a friction wedge) adds its internal states and its expressions here,
and both force paths (the Drake diagram and numpy) follow.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from vdstudy.model.network import Expression, NetworkBuilder

# A tire's force may not exceed this many times its largest stiffness rate × its compression: the continuous
# form of "no force without contact" (see `tire`).
TIRE_CONTACT_STIFFNESS_FACTOR = 1.0e6


@dataclass(frozen=True)
class ElementInputs:
    """The network inputs one element reads, as expressions."""

    argument: Expression  # s [m or rad]
    rate: Expression  # ṡ [m/s or rad/s]
    internal: tuple[Expression, ...]  # z, the element's internal states
    road: tuple[Expression, Expression] | None  # (height [m], rate [m/s]) of the road under a contact point
    load_factor: Expression  # λ [-]


@dataclass(frozen=True)
class Family:
    """A kind of force element: `force(element, inputs, network)` → (T, [ż, …]); with internal states,
    `at_rest(element)` → the offsets d with z = s − d force-free."""

    force: object
    internal_states: int = 0
    touches_road: bool = False
    at_rest: object = None


def _table(law):
    return None if law is None else law.as_table()


def two_laws(element, inputs: ElementInputs, network: NetworkBuilder):
    """T = stiffness(s) + damping(ṡ): springs, dampers, spring-dampers, joint springs."""
    stiffness = network.law(_table(getattr(element, "stiffness", None)), inputs.argument)
    return stiffness + network.law(_table(getattr(element, "damping", None)), inputs.rate), []


def tire(element, inputs: ElementInputs, network: NetworkBuilder):
    """Point-contact tire on the moving road: compression c = s + road height, its rate ċ = ṡ + road rate;
    T = min(max(0, stiffness(c) + damping(ċ)), max(0, k_c c)): never tensile, and no force without contact.

    k_c = TIRE_CONTACT_STIFFNESS_FACTOR × the largest stiffness rate: for c ≤ 0 the bound is 0 exactly; for c > 0
    it binds only while the damping force of a wheel landing at speed exceeds k_c c, over the first nanometres."""
    height, rate = inputs.road
    compression, compression_rate = inputs.argument + height, inputs.rate + rate
    x, f = element.stiffness.as_table()
    contact_stiffness = TIRE_CONTACT_STIFFNESS_FACTOR * max(float(np.max(np.abs(np.diff(f) / np.diff(x)))), 1.0)
    pushing = network.ramp(network.law((x, f), compression) + network.law(element.damping.as_table(), compression_rate))
    return network.minimum(pushing, network.ramp(compression * contact_stiffness)), []


def damper_behind_bushing(element, inputs: ElementInputs, network: NetworkBuilder):
    """Bushing in series with a damper, z the damper's own deflection: T = bushing(s − z), ż = damping⁻¹(T)."""
    (deflection,) = inputs.internal
    force = network.law(element.bushing.as_table(), inputs.argument - deflection)
    inverse = element.damping.as_table()[::-1]  # (force, rate): a passive damper's law is increasing
    return force, [network.law(inverse, force)]


def bushing_unloaded(element) -> list[float]:
    """The bushing's deflection at zero force: the damper's deflection at rest is s minus it."""
    x, f = element.bushing.as_table()
    return [float(np.interp(0.0, f, x))]


def applied_load(element, inputs: ElementInputs, network: NetworkBuilder):
    """T = λ: the load's velocity row maps it to generalized forces (vdstudy.model.kinematics.LoadMeasure)."""
    return inputs.load_factor, []


FAMILIES = {
    "spring": Family(two_laws),
    "damper": Family(two_laws),
    "spring_damper": Family(two_laws),
    "joint_spring": Family(two_laws),
    "tire_contact": Family(tire, touches_road=True),
    "bushing_in_series_with_damper": Family(damper_behind_bushing, internal_states=1, at_rest=bushing_unloaded),
    "applied_load": Family(applied_load),
}
