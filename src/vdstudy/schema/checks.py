"""Cross-file checks the kinds share: variants a study runs, parameter groups, monitored channels, offsets, a
reference table of extremes.

Each raises InputError as `<study file>: <key path>: <what is wrong>`; `loaded` is a vdstudy.loading.LoadedStudy.
"""

from __future__ import annotations

import csv
from dataclasses import replace
from pathlib import Path

from vdstudy.schema.errors import InputError
from vdstudy.schema.joints import is_rotation, joint_coordinates
from vdstudy.schema.vehicle_file import BASE_VARIANT, COMBINE, load_vehicle, removed_by
from vdstudy.units import UnitError, to_si


def with_variants(path: Path, loaded, names, key: str, groups=()):
    """The study with the vehicle variants it runs loaded (each name a variant of the vehicle file or 'base');
    each must keep the monitored channels' elements and those of the parameter `groups` the study scales."""
    known = {v.name for v in loaded.vehicle.variants}
    for i, name in enumerate(names):
        where = key if key.endswith("variant") else f"{key}[{i}]"
        unknown = [part for part in name.split(COMBINE) if part not in known] if name != BASE_VARIANT else []
        if unknown:
            raise InputError(
                f"{path}: {where}: {unknown[0]!r} is not a variant of {loaded.vehicle_path} (it has "
                f"{sorted(known | {BASE_VARIANT})}; join variants with '{COMBINE}')"
            )
        check_variant_keeps(path, loaded, name, where, groups)
    variants = {name: load_vehicle(loaded.vehicle_path, name) for name in names if name != BASE_VARIANT}
    return replace(loaded, variants={**loaded.variants, **variants})


def check_variant_keeps(path: Path, loaded, variant: str, key: str, groups=()) -> None:
    """The monitored channels and the scaled parameter `groups` keep their force elements in `variant`."""
    if variant == BASE_VARIANT:
        return
    removed = removed_by(loaded.vehicle, variant)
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


def check_parameter_groups(path: Path, loaded, names, key: str) -> None:
    """Every name is a parameter group of the study's vehicle (key[i] names the i-th)."""
    groups = {g.name for g in loaded.vehicle.parameter_groups}
    for i, name in enumerate(names):
        if name not in groups:
            raise InputError(
                f"{path}: {key}[{i}]: {name!r} is not a parameter group of {loaded.vehicle_path} "
                f"(it has {sorted(groups)})"
            )


def check_monitored(path: Path, loaded, channels, key: str, listed: bool = False) -> None:
    """Every channel is monitored by the study (key[i] names the i-th); `listed`: the message lists them."""
    for i, channel in enumerate(channels):
        if channel not in loaded.channels:
            which = f" of this study ({list(loaded.channels)})" if listed else ""
            raise InputError(
                f"{path}: {key}[{i}]: {channel!r} is not {'a monitored channel' if listed else 'monitored'}{which}"
            )


def check_channel_groups(path: Path, block: str, groups, loaded) -> None:
    """The channels of a block's report groups (`<block>.groups`) are monitored."""
    for k, group in enumerate(groups):
        check_monitored(path, loaded, group.channels, f"{block}.groups[{k}].channels", listed=True)


def initial_offsets(loaded, offsets) -> list[tuple[str, str, float]]:
    """(joint, coordinate, offset in m or rad) of CoordinateOffset entries."""
    joints = {j.name: j for j in loaded.vehicle.joints}
    return [(item.joint, item.coordinate, _offset_si(joints[item.joint], item)) for item in offsets]


def _offset_si(joint, item) -> float:
    return to_si(item.offset, "angle" if is_rotation(joint, item.coordinate) else "length")


def check_offsets(path: Path, loaded, offsets, key_prefix: str) -> None:
    """Each CoordinateOffset names a joint of the vehicle, one of its coordinates and a length or angle."""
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


def table_rows(path: Path) -> list[list[str]]:
    """The rows of a CSV table (header first), without '#' comment lines and empty lines; no pandas (the checks
    run in every job that loads a study)."""
    return [row for row in csv.reader(path.read_text().splitlines()) if row and not row[0].startswith("#")]


def check_extremes_reference(path: Path, loaded):
    """A reference table of extremes (`obstacle,value,<channel>,…`, '#' comments): every row names an obstacle of
    the study's obstacle track (1 … n) and `min` or `max`, every further column a monitored channel, so that no
    reference value is dropped without a word. Returns `loaded` (a kind's check)."""
    reference = loaded.reference_path
    if reference is None:
        return loaded
    rows = table_rows(reference)
    where = f"{path}: reference.file: {reference},"
    if not rows or rows[0][:2] != ["obstacle", "value"]:
        raise InputError(f"{where} the header must start with 'obstacle,value', then monitored channels")
    header = rows[0]
    for column in header[2:]:
        if column not in loaded.channels:
            raise InputError(f"{where} column {column!r} is not a monitored channel of the study ({loaded.channels})")
    excitation = loaded.study.excitation
    obstacles = len(excitation.obstacles) if excitation is not None and excitation.kind == "obstacle_track" else 0
    for number, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            raise InputError(f"{where} data row {number - 1}: {len(row)} values for {len(header)} columns")
        if row[0].strip() not in {str(k) for k in range(1, obstacles + 1)}:
            raise InputError(
                f"{where} data row {number - 1}: obstacle {row[0]!r} matches no obstacle of the study's track "
                f"(it has {obstacles}: 1 … {obstacles})"
            )
        if row[1].strip() not in ("min", "max"):
            raise InputError(f"{where} data row {number - 1}: value {row[1]!r} must be 'min' or 'max'")
    return loaded
