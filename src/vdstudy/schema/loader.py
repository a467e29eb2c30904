"""Read and validate vehicle and study files; every failure names the file and the key."""

from __future__ import annotations

import json
import re
from dataclasses import dataclass, field, replace
from pathlib import Path

import yaml
from pydantic import ValidationError

from vdstudy.schema.study import Study
from vdstudy.schema.vehicle import Vehicle, channel_dimension, is_rotation, joint_coordinates
from vdstudy.units import UnitError, to_si, unit_scale

BASE_VARIANT = "base"  # in a variants study: the vehicle file as it is


class InputError(ValueError):
    """Invalid input file: the message names the file, the key and what is wrong."""


def _walk(loc: tuple, data) -> tuple[list, object]:
    """The user's key path of a pydantic error location, and the part of the file it points at.

    Pydantic inserts its own names into locations (discriminator tags such as 'linear', model names such as
    'SpringTable', 'tagged-union[...]', 'function-after[...]'). A location part is kept when it is a key or an
    index of the data at that point, or when it names a key that is missing there (lower-case field names).
    """
    parts: list = []
    node = data
    for part in loc:
        if isinstance(node, list) and isinstance(part, int):
            parts.append(part)
            node = node[part] if 0 <= part < len(node) else None
        elif isinstance(node, dict) and part in node:
            parts.append(part)
            node = node[part]
        elif isinstance(part, str) and (
            (isinstance(node, dict) and part == node.get("kind")) or not part.isidentifier() or not part.islower()
        ):
            continue  # a pydantic-internal name, not a key of the file
        else:
            parts.append(part)
            node = None
    return parts, node


def _format_path(parts: list) -> str:
    path = ""
    for part in parts:
        if not isinstance(part, str):
            path += f"[{part}]"
            continue
        key = part if re.fullmatch(r"[\w+-]+", part) else json.dumps(part)  # e.g. "a: b", "\u2028"
        path += f".{key}" if path else key
    return path or "(top level)"


# Vehicle-level cross-checks name what they are about: "joint 'front': parent 'x' is not a body".
_SECTIONS = {
    "body": "bodies",
    "joint": "joints",
    "force element": "force_elements",
    "channel": "channels",
    "parameter group": "parameter_groups",
    "variant": "variants",
}
_NAMED = re.compile(r"^(?P<what>body|joint|force element|channel|parameter group|variant) '(?P<name>[^']*)'")
_TWICE = re.compile(r"^(?P<section>[a-z_]+): the name '(?P<name>[^']*)' is used twice")
_RESERVED = re.compile(r"^'(?P<name>[^']*)' is reserved and cannot name a body")


def _find_value(node, value, parts: list) -> list | None:
    """Key path below `node` of the first string equal to `value` (names excluded)."""
    items = node.items() if isinstance(node, dict) else enumerate(node) if isinstance(node, list) else ()
    for key, child in items:
        if key == "name":
            continue
        if child == value:
            return [*parts, key]
        found = _find_value(child, value, [*parts, key])
        if found:
            return found
    return None


def _index_of(data: dict, section: str, name: str, last: bool = False) -> int | None:
    items = data.get(section)
    if not isinstance(items, list):
        return None
    hits = [i for i, item in enumerate(items) if isinstance(item, dict) and item.get("name") == name]
    return (hits[-1] if last else hits[0]) if hits else None


def _refine(parts: list, node, message: str, data) -> tuple[list, str]:
    """Point a model-level message at the key it is about; strip what the key path then says."""
    if not parts and isinstance(data, dict):
        if match := _TWICE.match(message):
            i = _index_of(data, match["section"], match["name"], last=True)
            if i is not None:
                return [match["section"], i, "name"], message[match.end("section") + 2 :]
        if match := _RESERVED.match(message):
            i = _index_of(data, "bodies", match["name"])
            if i is not None:
                return ["bodies", i, "name"], message
        if match := _NAMED.match(message):
            section = _SECTIONS[match["what"]]
            i = _index_of(data, section, match["name"])
            if i is not None:
                item = data[section][i]
                # the key holding the last value the message quotes, e.g. parent 'chassis' → .parent
                found = [_find_value(item, q, []) for q in re.findall(r"'([^']*)'", message[match.end() :])]
                below = next((f for f in reversed(found) if f), [])
                return [section, i, *below], message
        first = message.split(" ", 1)[0]
        if (first in data and first in _SECTIONS.values()) or message.startswith(f"{first} is required"):
            return [first], message
        if (block := re.search(r"\b([a-z_]+): block", message)) and block[1] in data:  # "a sensitivity: block ..."
            return [block[1]], message
    if isinstance(node, dict):
        if message.startswith("table file ") and "file" in node:
            return [*parts, "file"], message
        first = re.match(r"[a-z_]+", message)
        if first and len(first[0]) > 1 and first[0] in node and message[first.end() : first.end() + 1] == " ":
            return [*parts, first[0]], message
    return parts, message


def _short(value) -> str:
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def _describe(error: dict) -> str:
    """What is wrong, in the file's terms (no pydantic type names)."""
    kind, message = error["type"], error["msg"].removeprefix("Value error, ")
    if kind == "extra_forbidden":
        return "unknown key (check its spelling against docs/ and schemas/)"
    if kind == "union_tag_invalid":
        return f"unknown kind {error['ctx']['tag']!r}; {error['ctx']['expected_tags']} are known"
    if kind == "union_tag_not_found":
        return "required key 'kind' is missing (it says which kind of item this is)"
    if kind == "missing":
        return "required key is missing"
    if kind == "literal_error":
        return f"{_short(error['input'])} is not allowed; expected {error['ctx']['expected']}"
    if kind in ("model_type", "model_attributes_type", "dict_type"):
        return f"expected a mapping of keys, got {_short(error['input'])}"
    if kind in ("tuple_type", "list_type"):
        return f"expected a list, got {_short(error['input'])}"
    if kind == "too_short":
        return f"needs at least {error['ctx']['min_length']} item(s)"
    if message.startswith("Input should"):
        return f"{message} (got {_short(error['input'])})"
    return message


def _messages(errors: list[dict], data) -> list[str]:
    """`<key path>: <what is wrong>` for every error, without duplicates and follow-on errors."""
    lines = []
    for error in errors:
        loc = error["loc"]
        # a list whose item failed also reports itself as too short ("after validation"): that is noise
        if error["type"] == "too_short" and any(
            other is not error and other["loc"][: len(loc)] == loc and len(other["loc"]) > len(loc) for other in errors
        ):
            continue
        parts, node = _walk(loc, data)
        parts, message = _refine(parts, node, _describe(error), data)
        lines.append(f"{_format_path(parts)}: {message}")
    return list(dict.fromkeys(lines))


def _read_yaml(path: Path) -> dict:
    if not path.is_file():
        raise InputError(f"{path}: file does not exist")
    try:
        data = yaml.safe_load(path.read_text())
    except yaml.YAMLError as exc:
        raise InputError(f"{path}: not valid YAML ({exc})") from None
    if not isinstance(data, dict):
        raise InputError(f"{path}: expected a mapping of keys at the top level")
    return data


def _validate(model, path: Path, data: dict):
    try:
        return model.model_validate(data, context={"base_dir": str(path.parent)})
    except ValidationError as exc:
        raise InputError("\n".join(f"{path}: {line}" for line in _messages(exc.errors(), data))) from None


def load_vehicle(path: str | Path, variant: str | None = None) -> Vehicle:
    """Load a vehicle file (every variant is validated too) or one of its variants; tables relative to it."""
    path = Path(path)
    data = _read_yaml(path)
    vehicle = _validate(Vehicle, path, data)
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
        lines = _messages(exc.errors(), variant_data)
        raise InputError("\n".join(f"{path}: variant {variant.name!r}: {line}" for line in lines)) from None
    laws = {e.name: e for e in candidate.force_elements}
    groups = [
        g
        for g in vehicle.parameter_groups
        if all(m.element in laws and getattr(laws[m.element], m.law, None) for m in g.members)
    ]
    return candidate.model_copy(update={"parameter_groups": tuple(groups)})


@dataclass(frozen=True)
class LoadedStudy:
    """A validated study with its resolved vehicle and the files it depends on."""

    path: Path
    study: Study
    vehicle_path: Path
    vehicle: Vehicle
    variants: dict[str, Vehicle] = field(default_factory=dict)  # the vehicle file's variants this study runs

    def vehicle_for(self, variant: str | None) -> Vehicle:
        """The vehicle of a case: the file as it is (None or 'base'), or one of its variants."""
        return self.vehicle if variant in (None, BASE_VARIANT) else self.variants[variant]

    @property
    def name(self) -> str:
        return self.study.name or self.path.stem

    @property
    def channels(self) -> tuple[str, ...]:
        return self.study.channels or tuple(c.name for c in self.vehicle.channels)

    @property
    def reference_path(self) -> Path | None:
        return self.path.parent / self.study.reference.file if self.study.reference else None

    def input_files(self) -> list[Path]:
        """Every file whose content the study's results depend on."""
        files = [self.path, self.vehicle_path]
        base = self.vehicle_path.parent
        elements = [e for vehicle in (self.vehicle, *self.variants.values()) for e in vehicle.force_elements]
        for element in elements:
            for law_name in ("stiffness", "damping", "bushing"):
                law = getattr(element, law_name, None)
                if law is not None and law.kind == "table":
                    files.append(base / law.file)
        if self.reference_path:
            files.append(self.reference_path)
        files += self.target_paths()
        return sorted(set(files), key=str)

    def target_paths(self) -> list[Path]:
        """The measured-value files of an identification study's stages."""
        stages = self.study.identification.stages if self.study.identification else ()
        return [self.path.parent / stage.targets.file for stage in stages]


def load_study(path: str | Path) -> LoadedStudy:
    """Load a study file and the vehicle it names; cross-checks channels and referenced files."""
    path = Path(path)
    study = _validate(Study, path, _read_yaml(path))
    vehicle_path = path.parent / study.vehicle
    if not vehicle_path.is_file():
        raise InputError(f"{path}: vehicle: file {str(vehicle_path)!r} does not exist")
    vehicle = load_vehicle(vehicle_path)
    known = {c.name for c in vehicle.channels}
    for i, name in enumerate(study.channels):
        if name not in known:
            raise InputError(
                f"{path}: channels[{i}]: {name!r} is not a channel of {vehicle_path} (it has {sorted(known)})"
            )
    loaded = LoadedStudy(path=path, study=study, vehicle_path=vehicle_path, vehicle=vehicle)
    if loaded.reference_path and not loaded.reference_path.is_file():
        raise InputError(f"{path}: reference.file: {str(loaded.reference_path)!r} does not exist")
    if study.sensitivity is not None:
        _check_sensitivity(path, loaded)
    if study.excitation is not None and study.excitation.kind == "initial_offset":
        _check_offsets(path, loaded, study.excitation.offsets, "excitation.offsets")
    if study.variants is not None:
        loaded = _with_variants(path, loaded, study.variants.cases, "variants.cases")
        _check_variant_findings(path, loaded)
    if study.critical_damping is not None:
        loaded = _check_critical_damping(path, loaded)
    if study.sweep is not None:
        _check_sweep(path, loaded)
    if study.variant is not None:
        loaded = _with_variants(path, loaded, [study.variant], "variant")
    if study.identification is not None:
        loaded = _check_identification(path, loaded)
    return loaded


def _check_identification(path: Path, loaded: LoadedStudy) -> LoadedStudy:
    """Stage variants exist, parameters scale parameter groups of them, target files and channels exist."""
    stages = loaded.study.identification.stages
    for k, stage in enumerate(stages):
        key = f"identification.stages[{k}]"
        if stage.variant is not None:
            loaded = _with_variants(path, loaded, [stage.variant], f"{key}.variant")
            # this stage's groups and those identified before it, which stay in force
            scaled = [p.group for earlier in stages[: k + 1] for p in earlier.parameters]
            check_variant_keeps(path, loaded, stage.variant, f"{key}.variant", groups=scaled)
        vehicle = loaded.vehicle_for(stage.variant)
        groups = {g.name: g for g in vehicle.parameter_groups}
        for i, parameter in enumerate(stage.parameters):
            if parameter.group not in groups:
                raise InputError(
                    f"{path}: {key}.parameters[{i}].group: {parameter.group!r} is not a parameter group of "
                    f"{loaded.vehicle_path} (variant {stage.variant or BASE_VARIANT}; it has {sorted(groups)})"
                )
            for member in groups[parameter.group].members:
                law = getattr(vehicle.element(member.element), member.law)
                if parameter.part != "whole" and law.kind not in ("bilinear", "table"):
                    raise InputError(
                        f"{path}: {key}.parameters[{i}].part: {parameter.part} scaling needs bilinear or table laws, "
                        f"but element {member.element!r} has a {law.kind} {member.law} law"
                    )
        file = path.parent / stage.targets.file
        if not file.is_file():
            raise InputError(f"{path}: {key}.targets.file: {str(file)!r} does not exist")
        for i, column in enumerate(stage.targets.columns):
            if column.channel not in loaded.channels:
                raise InputError(f"{path}: {key}.targets.columns[{i}].channel: {column.channel!r} is not monitored")
    return loaded


def _check_sweep(path: Path, loaded: LoadedStudy) -> None:
    """Axis groups exist with one common linear rate, values and units fit the axis, metric channels exist."""
    settings, vehicle = loaded.study.sweep, loaded.vehicle
    groups = {g.name: g for g in vehicle.parameter_groups}
    for k, axis in enumerate(settings.axes):
        key = f"sweep.axes[{k}]"
        dimension = "speed" if axis.kind == "speed" else "damping"
        if axis.kind == "damping_rate":
            if axis.group not in groups:
                raise InputError(
                    f"{path}: {key}.group: {axis.group!r} is not a parameter group of {loaded.vehicle_path}"
                )
            laws = [getattr(vehicle.element(m.element), m.law) for m in groups[axis.group].members]
            if any(law.kind != "linear" for law in laws) or len({law.rate for law in laws}) != 1:
                raise InputError(f"{path}: {key}.group: {axis.group!r} must hold linear laws of one common rate")
        try:
            unit_scale(axis.unit, dimension)
            for value in axis.values:
                to_si(value, dimension)
        except UnitError as exc:
            raise InputError(f"{path}: {key}: {exc}") from None
    for k, metric in enumerate(settings.metrics):
        for i, channel in enumerate(metric.channels):
            if channel not in loaded.channels:
                raise InputError(f"{path}: sweep.metrics[{k}].channels[{i}]: {channel!r} is not monitored")
            if loaded.vehicle.channel(channel).kind != "element_force":
                raise InputError(
                    f"{path}: sweep.metrics[{k}].channels[{i}]: {channel!r} is not a force channel; a dynamic "
                    "coefficient divides by the static force"
                )
    if settings.rational is not None and settings.rational not in {m.name for m in settings.metrics}:
        raise InputError(f"{path}: sweep.rational: {settings.rational!r} is not one of the metrics")


def _check_critical_damping(path: Path, loaded: LoadedStudy) -> LoadedStudy:
    """Loadings are variants of the vehicle, the damping group exists, each mode's offsets and channel fit."""
    settings = loaded.study.critical_damping
    loaded = _with_variants(path, loaded, settings.loadings, "critical_damping.loadings")
    groups = {g.name for g in loaded.vehicle.parameter_groups}
    if settings.damping_group not in groups:
        raise InputError(
            f"{path}: critical_damping.damping_group: {settings.damping_group!r} is not a parameter group of "
            f"{loaded.vehicle_path} (it has {sorted(groups)})"
        )
    for member in next(g for g in loaded.vehicle.parameter_groups if g.name == settings.damping_group).members:
        law = getattr(loaded.vehicle.element(member.element), member.law)
        if law.kind != "linear":
            raise InputError(
                f"{path}: critical_damping.damping_group: element {member.element!r} has a {law.kind} law; the "
                "total damping needs linear dampers"
            )
    for k, mode in enumerate(settings.modes):
        _check_offsets(path, loaded, mode.offsets, f"critical_damping.modes[{k}].offsets")
        if mode.channel not in loaded.channels:
            raise InputError(f"{path}: critical_damping.modes[{k}].channel: {mode.channel!r} is not monitored")
    return loaded


def _with_variants(path: Path, loaded: LoadedStudy, names, key: str) -> LoadedStudy:
    """The study with the vehicle variants it runs loaded (each name a variant of the vehicle file or 'base')."""
    known = {v.name for v in loaded.vehicle.variants} | {BASE_VARIANT}
    for i, name in enumerate(names):
        where = key if key.endswith("variant") else f"{key}[{i}]"
        if name not in known:
            raise InputError(
                f"{path}: {where}: {name!r} is not a variant of {loaded.vehicle_path} (it has {sorted(known)})"
            )
        check_variant_keeps(path, loaded, name, where, _scaled_groups(loaded.study))
    variants = {name: load_vehicle(loaded.vehicle_path, name) for name in names if name != BASE_VARIANT}
    return replace(loaded, variants={**loaded.variants, **variants})


def check_variant_keeps(path: Path, loaded: LoadedStudy, variant: str, key: str, groups=()) -> None:
    """The monitored channels and the scaled parameter `groups` keep their force elements in `variant`."""
    if variant == BASE_VARIANT:
        return
    removed = set(next(v for v in loaded.vehicle.variants if v.name == variant).remove)
    members = {g.name: [m.element for m in g.members] for g in loaded.vehicle.parameter_groups}
    needs = [(f"channel {c!r}", [getattr(loaded.vehicle.channel(c), "element", None)]) for c in loaded.channels]
    needs += [(f"parameter group {g!r}", members.get(g, [])) for g in groups]
    for who, elements in needs:
        for element in elements:
            if element in removed:
                raise InputError(
                    f"{path}: {key}: variant {variant!r} removes force element {element!r}, which {who} of this "
                    "study needs (list the channels to monitor under channels:, or scale other groups)"
                )


def _scaled_groups(study) -> list[str]:
    """The parameter groups a sensitivity, critical-damping or sweep study scales."""
    groups = []
    if study.sensitivity is not None:
        step_study = study.sensitivity.step_study
        groups += [*study.sensitivity.parameters, *([step_study.parameter] if step_study else [])]
    if study.critical_damping is not None:
        groups.append(study.critical_damping.damping_group)
    if study.sweep is not None:
        groups += [axis.group for axis in study.sweep.axes if axis.group is not None]
    return groups


def _check_variant_findings(path: Path, loaded: LoadedStudy) -> None:
    settings = loaded.study.variants
    for k, finding in enumerate(settings.findings):
        for side in ("larger", "smaller"):
            selection = getattr(finding, side)
            for i, name in enumerate(selection.variants):
                if name not in settings.cases:
                    raise InputError(
                        f"{path}: variants.findings[{k}].{side}.variants[{i}]: {name!r} is not run by this study"
                    )
            for i, channel in enumerate(selection.channels):
                if channel not in loaded.channels:
                    raise InputError(
                        f"{path}: variants.findings[{k}].{side}.channels[{i}]: {channel!r} is not monitored"
                    )
        if finding.metric == "mean_absolute_difference" and loaded.study.reference is None:
            raise InputError(f"{path}: variants.findings[{k}].metric: mean_absolute_difference needs a reference table")
    _check_groups(path, "variants", settings.groups, loaded)


def initial_offsets(loaded: LoadedStudy, offsets) -> list[tuple[str, str, float]]:
    """(joint, coordinate, offset in m or rad) of CoordinateOffset entries."""
    joints = {j.name: j for j in loaded.vehicle.joints}
    return [(item.joint, item.coordinate, _offset_si(joints[item.joint], item)) for item in offsets]


def _offset_si(joint, item) -> float:
    return to_si(item.offset, "angle" if is_rotation(joint, item.coordinate) else "length")


def _check_offsets(path: Path, loaded: LoadedStudy, offsets, key_prefix: str) -> None:
    joints = {j.name: j for j in loaded.vehicle.joints}
    for i, item in enumerate(offsets):
        key = f"{key_prefix}[{i}]"
        if item.joint not in joints:
            raise InputError(f"{path}: {key}.joint: {item.joint!r} is not a joint of {loaded.vehicle_path}")
        joint = joints[item.joint]
        allowed = joint_coordinates(joint)
        if item.coordinate not in allowed:
            raise InputError(
                f"{path}: {key}.coordinate: joint {item.joint!r} ({joint.kind}) has no coordinate "
                f"{item.coordinate!r}; choose one of {sorted(allowed)}"
            )
        try:
            _offset_si(joint, item)
        except UnitError as exc:
            raise InputError(f"{path}: {key}.offset: {exc}") from None


def _check_groups(path: Path, block: str, groups, loaded: LoadedStudy) -> None:
    for k, group in enumerate(groups):
        for i, channel in enumerate(group.channels):
            if channel not in loaded.channels:
                raise InputError(
                    f"{path}: {block}.groups[{k}].channels[{i}]: {channel!r} is not a monitored channel of this "
                    f"study ({list(loaded.channels)})"
                )


def _check_sensitivity(path: Path, loaded: LoadedStudy) -> None:
    """Parameters, channels and near_zero of a sensitivity block must fit the vehicle."""
    settings, vehicle = loaded.study.sensitivity, loaded.vehicle
    groups = {g.name for g in vehicle.parameter_groups}

    def check_parameters(names, key):
        for i, name in enumerate(names):
            if name not in groups:
                raise InputError(
                    f"{path}: {key}[{i}]: {name!r} is not a parameter group of {loaded.vehicle_path} "
                    f"(it has {sorted(groups)})"
                )

    check_parameters(settings.parameters, "sensitivity.parameters")
    if settings.step_study is not None and settings.step_study.parameter not in groups:
        raise InputError(
            f"{path}: sensitivity.step_study.parameter: {settings.step_study.parameter!r} is not a parameter group "
            f"of {loaded.vehicle_path}"
        )
    for k, finding in enumerate(settings.findings):
        for side in ("larger", "smaller"):
            selection = getattr(finding, side)
            check_parameters(selection.parameters, f"sensitivity.findings[{k}].{side}.parameters")
            for i, channel in enumerate(selection.channels):
                if channel not in loaded.channels:
                    raise InputError(
                        f"{path}: sensitivity.findings[{k}].{side}.channels[{i}]: {channel!r} is not a monitored "
                        f"channel of this study ({list(loaded.channels)})"
                    )
    _check_groups(path, "sensitivity", settings.groups, loaded)
    for name in loaded.channels:
        if channel_dimension(vehicle.channel(name), vehicle) != "length":
            raise InputError(
                f"{path}: sensitivity.near_zero: is a length, but channel {name!r} is not a length; monitor only "
                "deflections and displacements in a sensitivity study"
            )
