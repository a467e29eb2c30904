"""Plausibility checks of a simulated case: results a vehicle cannot produce are caught, not tabulated.

A case that fails one is recorded as `implausible` (not `complete`) with the check's name and where it failed:
- `tire_pulls`: a tire's normal force is tensile (a tire can only push; the force law clamps it at zero);
- `compressed_through`: a two-point element is compressed to zero length or through it (its ends crossed);
- `growing`: the motion is still growing at the end of the run, the peak deviation of the joint coordinates from
  the static equilibrium over the last tenth of the run above GROWTH times its peak before (an unstable model or
  integration, e.g. negative damping); judged only where that last peak exceeds FLOOR, and not for a static load.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from vdstudy.model.system import VehicleSystem
from vdstudy.schema.elements import TwoPointElement

GROWTH = 10.0  # -: the last tenth's peak deviation over the earlier peak that counts as growing
FLOOR = 1e-3  # m or rad: a smaller deviation is not judged (a motion fading in from rest)
LAST = 0.1  # the share of the run judged for growth


@dataclass(frozen=True)
class Finding:
    """A failed plausibility check: which (`check`) and where, in words (`message`)."""

    check: str
    message: str


def design_length(element) -> float:
    """Length [m] of a two-point element along its design direction in the design configuration (0 for others)."""
    if not isinstance(element, TwoPointElement):
        return 0.0
    span = np.subtract(element.b.point, element.a.point)
    direction = np.asarray(element.direction if element.direction is not None else span, dtype=float)
    norm = np.linalg.norm(direction)
    return float(span @ direction) / norm if norm > 0.0 else 0.0


def _first(times: np.ndarray, bad: np.ndarray) -> float:
    return float(times[np.argmax(bad)])


def tire_pulls(system: VehicleSystem, times: np.ndarray, force: np.ndarray) -> list[Finding]:
    findings = []
    for i in system.forces.tire_index:
        bad = force[i] < 0.0
        if bad.any():
            findings.append(
                Finding(
                    "tire_pulls",
                    f"tire {system.forces.names[i]!r} pulls on the road: {force[i].min():.4g} N (first at "
                    f"t = {_first(times, bad):.4f} s); a tire's normal force cannot be tensile",
                )
            )
    return findings


def compressed_through(system: VehicleSystem, times: np.ndarray, deflection: np.ndarray) -> list[Finding]:
    findings = []
    for i, owner in enumerate(system.forces.owner):
        element = system.vehicle.force_elements[owner]
        length = design_length(element)
        bad = length + deflection[i] <= 0.0
        if length > 1e-9 and bad.any():
            findings.append(
                Finding(
                    "compressed_through",
                    f"force element {element.name!r} is compressed by {-deflection[i].min() * 1e3:.1f} mm, through "
                    f"its whole length of {length * 1e3:.1f} mm (first at t = {_first(times, bad):.4f} s)",
                )
            )
    return findings


def growing(times: np.ndarray, deviation: np.ndarray) -> list[Finding]:
    """`deviation`: the joint coordinates' deviation from the static equilibrium, (coordinates, samples)."""
    size = np.linalg.norm(deviation, axis=0)
    last = times >= times[0] + (1.0 - LAST) * (times[-1] - times[0])
    if last.all() or size[last].max() <= FLOOR:
        return []
    before, after = size[~last].max(), size[last].max()
    if after <= GROWTH * before:
        return []
    return [
        Finding(
            "growing",
            f"the motion grows without bound: the joint coordinates' deviation from the static equilibrium reaches "
            f"{after:.3g} over the last {LAST:.0%} of the run, {after / max(before, 1e-300):.3g} times its peak "
            f"before ({before:.3g}; m and rad)",
        )
    ]


def findings(
    system: VehicleSystem, times: np.ndarray, deflection: np.ndarray, force: np.ndarray, deviation: np.ndarray | None
) -> list[Finding]:
    """Every failed check of a run from every element's deflection and force at every sample
    (ElementForces.evaluate) and the joint coordinates' deviation from the static equilibrium (None for a
    static-load run: its 'times' are load factors, its deviation grows by design)."""
    result = tire_pulls(system, times, force) + compressed_through(system, times, deflection)
    if deviation is not None:
        result += growing(times, deviation)
    return result
