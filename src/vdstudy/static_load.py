"""A static-load case: the equilibria under the applied loads stepped from zero to full, no time integration.

The equilibrium without the loads (load factor λ = 0) is solved first, then λ = 1/steps, 2/steps, …, 1, each
solve warm-started from the previous one. The case's histories hold one row per equilibrium, λ in column time_s.
"""

from __future__ import annotations

import numpy as np

from vdstudy.model.statics import Equilibrium, solve_static_equilibrium
from vdstudy.model.system import VehicleSystem


def load_factors(steps: int) -> np.ndarray:
    """λ = 0, 1/steps, …, 1."""
    return np.arange(steps + 1) / steps


def solve_load_steps(system: VehicleSystem, steps: int) -> list[Equilibrium]:
    """The static equilibrium at every load factor; the system's load factor is 1 afterwards."""
    equilibria: list[Equilibrium] = []
    for factor in load_factors(steps):
        system.forces.load_factor = factor
        equilibria.append(solve_static_equilibrium(system, start=equilibria[-1].q if equilibria else None))
    return equilibria


def static_load_run(system: VehicleSystem, steps: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, dict, dict]:
    """(load factors, rest states [q; 0; z] × factors, unloaded q, how the equilibria were solved, statistics)."""
    equilibria = solve_load_steps(system, steps)
    states = np.column_stack([system.rest_state(e.q) for e in equilibria])
    statics = {
        "method": "solved at every load factor, each from the previous equilibrium: "
        + ", ".join(sorted({e.method for e in equilibria})),
        "residual": max(e.residual for e in equilibria),
        "evaluations": sum(e.iterations for e in equilibria),
        "load_factors": load_factors(steps).tolist(),
        "residuals": [e.residual for e in equilibria],
    }
    return load_factors(steps), states, equilibria[0].q, statics, {"equilibria": len(equilibria)}
