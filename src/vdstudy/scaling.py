"""Parameter groups as a study scales them: factors on whole force laws or on one side of them."""

from __future__ import annotations

from vdstudy.schema.vehicle import Vehicle

SIDE_SEPARATOR = "@"  # in case scales: 'Sha_rear@rebound' scales the rebound side of the group's laws


def scaled_vehicle(vehicle: Vehicle, scales: dict[str, float]) -> Vehicle:
    """The vehicle with the force laws of the named parameter groups multiplied by their factors.

    A key 'group@rebound' or 'group@compression' scales only that side of the group's laws.
    """
    if not scales:
        return vehicle
    elements = {e.name: e for e in vehicle.force_elements}
    groups = {g.name: g for g in vehicle.parameter_groups}
    for key, factor in scales.items():
        group_name, _, part = key.partition(SIDE_SEPARATOR)
        for member in groups[group_name].members:
            element = elements[member.element]
            law = getattr(element, member.law)
            law = law.scaled_side(factor, part) if part else law.scaled(factor)
            elements[member.element] = element.model_copy(update={member.law: law})
    return vehicle.model_copy(update={"force_elements": tuple(elements[e.name] for e in vehicle.force_elements)})


def group_members(vehicle: Vehicle, group: str) -> list:
    """(element name, force law) of every member of a parameter group, in member order."""
    members = next(g for g in vehicle.parameter_groups if g.name == group).members
    return [(m.element, getattr(vehicle.element(m.element), m.law)) for m in members]


def group_rate(vehicle: Vehicle, group: str) -> float:
    """The common linear rate [SI] of a parameter group's laws (a sweep sets it by scaling)."""
    rates = {law.model_dump().get("rate") for _, law in group_members(vehicle, group)}
    if len(rates) != 1 or None in rates:
        raise ValueError(f"parameter group {group!r}: a damping_rate axis needs linear laws of one common rate")
    return rates.pop()


def total_damping(vehicle: Vehicle, group: str) -> float:
    """Sum of the linear damping rates [N s/m] of the group's members (at scale 1)."""
    total = 0.0
    for element, law in group_members(vehicle, group):
        if law.kind != "linear":
            raise ValueError(f"critical damping needs linear damper laws; {element!r} has a {law.kind} law")
        total += law.rate
    return total
