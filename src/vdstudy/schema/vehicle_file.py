"""Read a vehicle file and its variants (element overrides and removals), each validated."""

from __future__ import annotations

from pathlib import Path

from pydantic import ValidationError

from vdstudy.schema.errors import InputError, error_lines, read_yaml, validate_file
from vdstudy.schema.vehicle import Vehicle

BASE_VARIANT = "base"  # in a variants study: the vehicle file as it is


def load_vehicle(path: str | Path, variant: str | None = None) -> Vehicle:
    """Load a vehicle file (every variant is validated too) or one of its variants; tables relative to it."""
    path = Path(path)
    data = read_yaml(path)
    vehicle = validate_file(Vehicle, path, data)
    variants = {v.name: v for v in vehicle.variants}
    if variant is not None and variant not in variants:
        raise InputError(f"{path}: variants: there is no variant {variant!r} (there are {sorted(variants)})")
    chosen = {variant: variants[variant]} if variant is not None else variants
    loaded = {name: _validate_variant(path, data, vehicle, v) for name, v in chosen.items()}
    return loaded[variant] if variant is not None else vehicle


_GEOMETRY_KEYS = ("name", "a", "b", "direction", "body", "wheel_center", "source")


def _validate_variant(path: Path, data: dict, vehicle: Vehicle, variant) -> Vehicle:
    """The vehicle with the variant's element overrides and removals, validated; it keeps the parameter groups
    that apply and the channels whose element it keeps."""
    elements = []
    for element in data["force_elements"]:
        if element["name"] in variant.remove:
            continue
        override = variant.elements.get(element["name"], {})
        if override.get("kind", element.get("kind")) != element.get("kind"):  # a new kind keeps only the geometry
            element = {k: v for k, v in element.items() if k in _GEOMETRY_KEYS}
        elements.append({**element, **override})
    bodies = [{**body, **variant.bodies.get(body["name"], {})} for body in data["bodies"]]
    variant_data = {
        **data,
        "bodies": bodies,
        "force_elements": elements,
        "channels": [c for c in data.get("channels", []) if c.get("element") not in variant.remove],
        "variants": [],
        "name": f"{data['name']}:{variant.name}",
    }
    try:
        candidate = Vehicle.model_validate(
            variant_data | {"parameter_groups": []}, context={"base_dir": str(path.parent)}
        )
    except ValidationError as exc:
        lines = error_lines(exc.errors(), variant_data)
        raise InputError("\n".join(f"{path}: variant {variant.name!r}: {line}" for line in lines)) from None
    laws = {e.name: e for e in candidate.force_elements}
    groups = [
        g
        for g in vehicle.parameter_groups
        if all(m.element in laws and getattr(laws[m.element], m.law, None) for m in g.members)
    ]
    return candidate.model_copy(update={"parameter_groups": tuple(groups)})
