"""Physical quantities in input files: unit strings parsed with pint, converted to SI floats.

Every number a user writes carries its unit ("60 mm", "10 km/h", "1.2 kN s/m"). The parser checks the
dimension of the quantity against what the key expects and returns the value in SI base units.
"""

from __future__ import annotations

from functools import lru_cache

import pint

REGISTRY = pint.UnitRegistry(cache_folder=":auto:")  # the cache saves ~0.1 s per process
REGISTRY.define("kmh = kilometer / hour")

# Names used in schema fields and error messages → pint dimensionality and an example unit.
DIMENSIONS: dict[str, tuple[str, str]] = {
    "length": ("[length]", "mm"),
    "mass": ("[mass]", "kg"),
    "time": ("[time]", "s"),
    "speed": ("[length] / [time]", "km/h"),
    "acceleration": ("[length] / [time] ** 2", "m/s^2"),
    "force": ("[mass] * [length] / [time] ** 2", "kN"),
    "torque": ("[mass] * [length] ** 2 / [time] ** 2", "N m"),
    "stiffness": ("[mass] / [time] ** 2", "kN/m"),
    "damping": ("[mass] / [time]", "kN s/m"),
    "torsional_stiffness": ("[mass] * [length] ** 2 / [time] ** 2", "N m/rad"),
    "torsional_damping": ("[mass] * [length] ** 2 / [time]", "N m s/rad"),
    "inertia": ("[mass] * [length] ** 2", "kg m^2"),
    "angle": ("", "rad"),
    "angular_speed": ("1 / [time]", "rad/s"),
    "dimensionless": ("", "1"),
}


class UnitError(ValueError):
    """A quantity string that cannot be parsed or has the wrong dimension."""


@lru_cache(maxsize=4096)
def _parse(text: str) -> pint.Quantity:
    try:
        quantity = REGISTRY.Quantity(text)
    except Exception as exc:  # pint raises several unrelated exception types
        raise UnitError(f"cannot parse {text!r} as a quantity with a unit ({exc})") from None
    if not isinstance(quantity, pint.Quantity):
        raise UnitError(f"{text!r} has no unit")
    return quantity


def to_si(text: str | float | int, dimension: str) -> float:
    """Parse ``text`` (e.g. "60 mm") and return its value in SI units, checking ``dimension``.

    Plain numbers are accepted only for dimensionless quantities and angles in radians.
    """
    wanted, example = DIMENSIONS[dimension]
    if isinstance(text, bool):
        raise UnitError(f"expected a {dimension} such as '1 {example}', got {text!r}")
    if isinstance(text, int | float):
        if dimension in ("dimensionless", "angle"):
            return float(text)
        raise UnitError(f"{text!r} has no unit: write it as e.g. '{text} {example}' ({dimension})")
    quantity = _parse(str(text).strip())
    if REGISTRY.Quantity(1, quantity.units).dimensionality != REGISTRY.get_dimensionality(wanted):
        raise UnitError(
            f"{text!r} is not a {dimension.replace('_', ' ')} (its unit {quantity.units:~} is "
            f"{quantity.dimensionality}; expected something like '{example}')"
        )
    return float(quantity.to_base_units().magnitude)


def unit_scale(unit: str, dimension: str) -> float:
    """SI value of one ``unit`` (e.g. 'mm' → 0.001), checked against ``dimension``."""
    return to_si(f"1 {unit}", dimension)


def si_factor(unit: str) -> float:
    """SI value of one ``unit`` of any dimension (e.g. 'kN m/rad' → 1000.0); see unit_scale to check one."""
    return float(_parse(f"1 {unit}").to_base_units().magnitude)


def in_unit(text: str, unit: str) -> float:
    """The value of the quantity `text` ('40 mm') in `unit` ('m' → 0.04); a UnitError if their dimensions
    differ."""
    quantity = _parse(str(text).strip())
    try:
        return float(quantity.to(unit).magnitude)
    except pint.DimensionalityError:
        raise UnitError(f"{text!r} is not in a unit of the same kind as {unit!r}") from None


def near_zero_in(unit: str, near_zero: float) -> float:
    """The near-zero threshold `near_zero` [m] in `unit`; 0 for a unit that is not a length."""
    try:
        return near_zero / unit_scale(unit, "length")
    except UnitError:
        return 0.0
