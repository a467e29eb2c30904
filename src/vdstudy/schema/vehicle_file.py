"""Read a vehicle file and its variants (element overrides and removals), each validated."""

from __future__ import annotations

from pathlib import Path

from pydantic import ValidationError

from vdstudy.schema.errors import InputError, error_lines, read_yaml, validate_file
from vdstudy.schema.vehicle import Vehicle, VehicleVariant

BASE_VARIANT = "base"  # in a variants study: the vehicle file as it is
COMBINE = "+"  # 'laden+bogie_18_100': the variants applied one after the other


def combined_variant(vehicle: Vehicle, name: str, path: Path | str = "") -> VehicleVariant:
    """The variant `name` of `vehicle`, or the variants joined by COMBINE applied in order as one: their element
    and body overrides merged key by key (a later one wins), their removals together."""
    variants = {v.name: v for v in vehicle.variants}
    parts = name.split(COMBINE)
    for part in parts:
        if part not in variants:
            raise InputError(f"{path}: variants: there is no variant {part!r} (there are {sorted(variants)})")
    if len(parts) == 1:
        return variants[name]
    elements, bodies, remove = {}, {}, []
    for variant in (variants[part] for part in parts):
        for key, override in variant.elements.items():
            elements[key] = {**elements.get(key, {}), **override}
        for key, override in variant.bodies.items():
            bodies[key] = {**bodies.get(key, {}), **override}
        remove += [r for r in variant.remove if r not in remove]
    return VehicleVariant(name=name, elements=elements, bodies=bodies, remove=tuple(remove))


def load_vehicle(path: str | Path, variant: str | None = None) -> Vehicle:
    """Load a vehicle file (every variant is validated too) or one of its variants, or several joined by COMBINE
    ('laden+bogie_18_100'); tables relative to it."""
    path = Path(path)
    data = read_yaml(path)
    vehicle = validate_file(Vehicle, path, data)
    if variant is not None:
        return _validate_variant(path, data, vehicle, combined_variant(vehicle, variant, path))
    for v in vehicle.variants:
        _validate_variant(path, data, vehicle, v)
    return vehicle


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
