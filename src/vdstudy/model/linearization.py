"""The state matrix of a vehicle system about a state, by finite differences of the diagram's derivatives.

The force laws are tables, so Drake's AutoDiff linearization does not apply; central differences are used. At a
kink of a characteristic (a damper at v = 0) the central difference takes the mean of the two one-sided slopes.
"""

from __future__ import annotations

import numpy as np

from vdstudy.model.system import VehicleSystem


def state_matrix(system: VehicleSystem, x0: np.ndarray, step: float = 1e-6) -> np.ndarray:
    """A = ∂ẋ/∂x at x0 = [q; v; z] (central differences with `step` in SI units)."""
    context = system.diagram.CreateDefaultContext()
    n = x0.size
    columns = []
    for i in range(n):
        dx = np.zeros(n)
        dx[i] = step
        columns.append(
            (system.state_derivatives(context, x0 + dx) - system.state_derivatives(context, x0 - dx)) / (2 * step)
        )
    return np.column_stack(columns)
