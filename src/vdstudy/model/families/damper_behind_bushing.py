"""Family `damper_behind_bushing`: a bushing in series with a damper, the damper's own deflection z its state."""

from __future__ import annotations

import numpy as np

from vdstudy.model.families.base import ElementInputs, Family
from vdstudy.model.network import NetworkBuilder


def force(element, inputs: ElementInputs, network: NetworkBuilder):
    """T = bushing(s − z), ż = damping⁻¹(T): the same force through both, the damper's rate from its law."""
    (deflection,) = inputs.internal
    force = network.law(element.bushing.as_table(), inputs.argument - deflection)
    inverse = element.damping.as_table()[::-1]  # (force, rate): a passive damper's law is increasing
    return force, [network.law(inverse, force)]


def bushing_unloaded(element) -> list[float]:
    """The bushing's deflection at zero force: the damper's deflection at rest is s minus it."""
    x, f = element.bushing.as_table()
    return [float(np.interp(0.0, f, x))]


FAMILY = Family(force, internal_states=1, at_rest=bushing_unloaded)
KINDS = ("bushing_in_series_with_damper",)
