"""Kind `sweep`: a full-factorial grid over the speed and damping rates, one case per grid point.

Cases: named from the axis labels and values ('beta17.5-speed40'), the accuracy checks at the grid's corners;
analysis: sweep.csv, the study's metrics per grid point, with the rational range of the first axis
(kinds/sweep/analysis.py).
"""

from __future__ import annotations

import itertools
from dataclasses import replace
from pathlib import Path

from vdstudy.cases import Case
from vdstudy.kinds.sweep.settings import Sweep
from vdstudy.registry import StudyKind
from vdstudy.scaling import group_rate
from vdstudy.schema.checks import table_rows
from vdstudy.schema.errors import InputError
from vdstudy.units import UnitError, to_si, unit_scale


def axis_values(axis, loaded) -> list[tuple[float, float, float]]:
    """(SI value, value in the axis unit, scale factor on the group) for every value of a sweep axis."""
    dimension = "speed" if axis.kind == "speed" else "damping"
    unit = unit_scale(axis.unit, dimension)
    rate = group_rate(loaded.vehicle, axis.group) if axis.kind == "damping_rate" else 1.0
    return [(to_si(v, dimension), to_si(v, dimension) / unit, to_si(v, dimension) / rate) for v in axis.values]


def case_axis_value(case: Case, axis, loaded) -> float:
    """The value of `axis` at `case`, in the axis unit, from the case's speed or group scale factor (rounded to 12
    significant digits, which the scale factor's round trip through the group's rate does not reach)."""
    dimension = "speed" if axis.kind == "speed" else "damping"
    value = case.speed if axis.kind == "speed" else case.scales[axis.group] * group_rate(loaded.vehicle, axis.group)
    return _rounded(value / unit_scale(axis.unit, dimension))


def _rounded(value: float) -> float:
    return float(f"{value:.12g}")


def cases(baseline: Case, loaded) -> list[Case]:
    """One case per point of the grid, named from the axis labels and values ('beta17.5-speed40')."""
    axes = loaded.study.sweep.axes
    grid = []
    for point in itertools.product(*(axis_values(axis, loaded) for axis in axes)):
        case = replace(
            baseline, name="-".join(f"{a.label}{shown:g}" for a, (_, shown, _) in zip(axes, point, strict=True))
        )
        for axis, (value, _, scale) in zip(axes, point, strict=True):
            case = (
                replace(case, speed=value)
                if axis.kind == "speed"
                else replace(case, scales={**case.scales, axis.group: scale})
            )
        grid.append(case)
    return grid


def grid_corners(main: list[Case], loaded) -> list[Case]:
    """The cases at the corners of the grid (every axis at its smallest or largest value), in plan order: the
    accuracy checks then span the grid's speeds and rates, not only its first point."""
    axes = loaded.study.sweep.axes
    shown = [[_rounded(v) for _, v, _ in axis_values(axis, loaded)] for axis in axes]
    ends = [{min(values), max(values)} for values in shown]
    return [
        case
        for case in main
        if all(case_axis_value(case, axis, loaded) in end for axis, end in zip(axes, ends, strict=True))
    ]


def check(path: Path, loaded):
    """Axis groups exist with one common linear rate, values and units fit the axis, `rational` is a metric."""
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
    if settings.rational is not None and settings.rational not in {m.name for m in loaded.study.metrics}:
        raise InputError(f"{path}: sweep.rational: {settings.rational!r} is not one of the study's metrics")
    check_reference_grid(path, loaded)
    return loaded


def check_reference_grid(path: Path, loaded) -> None:
    """A reference grid (rows the first axis' values, columns the second's, in the axes' units) has only values
    on the study's grid, so every reference cell is compared with one of ours."""
    if loaded.reference_path is None:
        return
    rows = table_rows(loaded.reference_path)
    axes = loaded.study.sweep.axes
    where = f"{path}: reference.file: {loaded.reference_path},"
    labels = [("row", [row[0] for row in rows[1:]])] + (
        [("column", rows[0][1:] if rows else [])] if len(axes) > 1 else []
    )
    for (what, values), axis in zip(labels, axes, strict=False):
        known = [shown for _, shown, _ in axis_values(axis, loaded)]
        for value in values:
            try:
                on_grid = any(abs(float(value) - v) <= 1e-9 * max(1.0, abs(v)) for v in known)
            except ValueError:
                on_grid = False
            if not on_grid:
                raise InputError(
                    f"{where} {what} {value!r} is not a value of sweep axis {axis.label!r} "
                    f"({', '.join(f'{v:g}' for v in known)} {axis.unit})"
                )


KIND = StudyKind(
    name="sweep",
    description="a full-factorial grid over speed and damping rates, with metrics per grid point",
    settings=Sweep,
    check=check,
    cases=cases,
    verified=grid_corners,
    scaled_groups=lambda settings: [axis.group for axis in settings.axes if axis.group is not None],
    analyses={"sweep.csv": "vdstudy.kinds.sweep.analysis:sweep_table"},
    report="vdstudy.kinds.sweep.report:report_sections",
    sets_speed=lambda settings: any(axis.kind == "speed" for axis in settings.axes),
    speed_hint="a sweep axis of kind speed",
)
