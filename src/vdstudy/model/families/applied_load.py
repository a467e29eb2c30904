"""Family `applied_load`: a load that grows with the load factor λ of a static-load run."""

from __future__ import annotations

from vdstudy.model.families.base import ElementInputs, Family
from vdstudy.model.network import NetworkBuilder


def force(element, inputs: ElementInputs, network: NetworkBuilder):
    """T = λ: the load's velocity row maps it to generalized forces (vdstudy.model.kinematics.LoadMeasure)."""
    return inputs.load_factor, []


FAMILY = Family(force)
KINDS = ("applied_load",)
