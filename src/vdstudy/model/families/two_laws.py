"""Family `two_laws`: T = stiffness(s) + damping(ṡ), for springs, dampers, spring-dampers and joint springs."""

from __future__ import annotations

from vdstudy.model.families.base import ElementInputs, Family, table_of
from vdstudy.model.network import NetworkBuilder


def force(element, inputs: ElementInputs, network: NetworkBuilder):
    """T = stiffness(s) + damping(ṡ), either law absent for a pure spring or damper; no internal state."""
    stiffness = network.law(table_of(getattr(element, "stiffness", None)), inputs.argument)
    return stiffness + network.law(table_of(getattr(element, "damping", None)), inputs.rate), []


FAMILY = Family(force)
KINDS = ("spring", "damper", "spring_damper", "joint_spring")
