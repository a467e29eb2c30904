"""Excitation `curve`: steady running through a circular curve with cant, from the static equilibrium there; one
window, the whole run. The track is perfect (no irregularities), so the run holds the curving equilibrium unless
the vehicle is unstable; the curve acts through the model (vdstudy.model.curving), not through a road."""

from __future__ import annotations

import math

from vdstudy.cases import Window

ROAD = None  # a level road under any tire
WINDOWS = "extremes are taken over the whole run in the curve"


def timing(excitation, speed, vehicle) -> tuple[float, tuple[Window, ...]]:
    """The study's duration, one window."""
    return excitation.duration, (Window("curve", 0.0, excitation.duration),)


def curving(excitation):
    """The curve as the model takes it (vdstudy.model.curving.Curving)."""
    from vdstudy.model.curving import Curving

    sign = 1.0 if excitation.side == "left" else -1.0
    return Curving(sign / excitation.radius, math.asin(excitation.cant / excitation.rail_spacing))


def describe(excitation) -> str:
    """One sentence for the report."""
    return (
        f"steady running through a {excitation.side}-hand curve of radius {excitation.radius:g} m with "
        f"{excitation.cant * 1e3:g} mm cant, from the curving equilibrium (perfect track)"
    )
