"""Excitation `static_load`: the static equilibrium under the vehicle's applied loads, raised step by step.

No time integration (vdstudy.static_load solves it): the load factor 0-1 stands in for time; window 'load'.
"""

from __future__ import annotations

from vdstudy.cases import Window
from vdstudy.schema.study import StaticLoad

ROAD = None  # a level road
WINDOWS = "extremes are taken over the load steps, from unloaded to full load (window 'load')"


def timing(excitation: StaticLoad, speed, vehicle) -> tuple[float, tuple[Window, ...]]:
    """Load factors 0-1 in place of time."""
    return 1.0, (Window("load", 0.0, 1.0),)


def describe(excitation: StaticLoad) -> str:
    """One sentence for the report."""
    return (
        f"static equilibrium under the vehicle's applied loads, raised to full load in {excitation.steps} "
        "steps (no time integration); channels relative to the unloaded equilibrium"
    )
