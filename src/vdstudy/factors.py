"""Sampled parameter-group factors, shared by the kinds that sample them (global_sensitivity, uncertainty): the
Factor and Output settings, their checks against the vehicle and the study, scale factors of a design, the sample
cases, and the outputs of every case from metrics.csv.

A factor scales every force value of a parameter group's laws (or one side of them), as a sensitivity parameter
does; a factor with a `unit` is the group's common linear rate in that unit instead.
"""

from __future__ import annotations

import hashlib
import json
import os
from dataclasses import replace
from importlib.metadata import version
from pathlib import Path
from typing import Literal

import numpy as np
from pydantic import Field, model_validator

from vdstudy.scaling import SIDE_SEPARATOR, group_members, group_rate
from vdstudy.schema.checks import check_monitored
from vdstudy.schema.errors import InputError
from vdstudy.schema.quantities import Strict
from vdstudy.units import UnitError, unit_scale

EXTREMES = ("min", "max")
KEY = ["metric", "channel", "window"]  # an output: a row of metrics.csv of each case
SAMPLE_PREFIX = "sample"
NORMAL_SIGMAS = 4.753  # a normal factor keeps P(value ≤ 0) below 1e-6: mean > 4.753 std
LAW_DIMENSION = {"stiffness": "stiffness", "damping": "damping"}


class Factor(Strict):
    """One input of the global analysis: a parameter group's scale factor (of its whole laws or one `part`), or
    its common linear rate in a unit (`unit`, e.g. 'kN s/m': the values are then rates, not factors).

    uniform: `low` … `high`; normal: `mean`, `std`; truncated_normal: `mean`, `std` cut to `low` … `high`.
    """

    group: str = Field(description="a parameter group of the vehicle file")
    part: Literal["whole", "rebound", "compression"] = "whole"
    distribution: Literal["uniform", "normal", "truncated_normal"] = "uniform"
    low: float | None = None
    high: float | None = None
    mean: float | None = None
    std: float | None = Field(default=None, gt=0)
    unit: str | None = Field(default=None, description="the values are the group's linear rate in this unit")

    @model_validator(mode="after")
    def _fields_of_the_distribution(self):
        needs = {
            "uniform": ("low", "high"),
            "normal": ("mean", "std"),
            "truncated_normal": ("low", "high", "mean", "std"),
        }[self.distribution]
        given = {name for name in ("low", "high", "mean", "std") if getattr(self, name) is not None}
        if given != set(needs):
            raise ValueError(f"a {self.distribution} factor gives {', '.join(needs)} (got {', '.join(sorted(given))})")
        if self.low is not None and not self.low < self.high:
            raise ValueError(f"low must be below high (got {self.low:g} … {self.high:g})")
        if self.distribution == "truncated_normal" and not self.low <= self.mean <= self.high:
            raise ValueError("the mean of a truncated normal factor must lie within low … high")
        return self

    @property
    def label(self) -> str:
        """The factor's name in tables and as a case scale: 'Sha_front', or 'Sha_rear@rebound' for one side."""
        return self.group if self.part == "whole" else f"{self.group}{SIDE_SEPARATOR}{self.part}"


class Output(Strict):
    """Rows of the study's metrics table to analyse: a metric ('min', 'max' or one of the study's `metrics:`),
    optionally on some channels and windows only."""

    metric: str
    channels: tuple[str, ...] = ()
    windows: tuple[str, ...] = ()


def design_cache() -> Path:
    """The folder of cached designs: $VDSTUDY_CACHE/designs, else $XDG_CACHE_HOME/vdstudy/designs (default
    ~/.cache)."""
    base = (
        os.environ.get("VDSTUDY_CACHE") or Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "vdstudy"
    )
    return Path(base) / "designs"


def cached_design(what: dict, compute) -> np.ndarray:
    """The design (rows × factors) described by `what` (the kind and every setting the sampler reads): read from
    the design cache, else `compute()`d and stored there. Planning a study then imports no sampler once its
    design is cached (SALib's samplers and scipy.stats cost 2-3 s of imports in every process that plans it).
    The key is the SHA-256 of `what` and the versions of SALib, scipy and numpy."""
    from vdstudy.files import atomic_write

    versions = {name: version(name) for name in ("SALib", "scipy", "numpy")}
    key = hashlib.sha256(json.dumps([what, versions], sort_keys=True).encode()).hexdigest()
    path = design_cache() / f"{key}.npy"
    if path.is_file():
        return np.load(path)
    values = np.asarray(compute(), dtype=float)

    def write(temporary: Path) -> None:
        with open(temporary, "wb") as file:
            np.save(file, values)

    atomic_write(path, write)
    return values


def sample_name(row: int) -> str:
    return f"{SAMPLE_PREFIX}{row:05d}"


def nominal_value(factor: Factor, vehicle) -> float:
    """The factor's value at the vehicle as it is: 1, or the group's linear rate in the factor's unit."""
    if factor.unit is None:
        return 1.0
    return group_rate(vehicle, factor.group) / unit_scale(factor.unit, rate_dimension(vehicle, factor.group))


def rate_dimension(vehicle, group: str) -> str | None:
    """'stiffness' or 'damping', the dimension of a group's common linear rate; None unless every member is a
    linear spring (or every one a linear damper) of one rate."""
    members = next(g for g in vehicle.parameter_groups if g.name == group).members
    dimensions = {LAW_DIMENSION.get(m.law) for m in members}
    laws = [law.model_dump() for _, law in group_members(vehicle, group)]
    if len(dimensions) != 1 or None in dimensions or len({law.get("rate") for law in laws}) != 1:
        return None
    return dimensions.pop() if all(law["kind"] == "linear" for law in laws) else None


def sample_cases(baseline, factors, vehicle, values: np.ndarray) -> list:
    """One case per row of the design `values` (rows × factors, the factors' own values), 'sample00000', …, in
    the design's order, scaling each factor's group by value / nominal value."""
    scales = values / np.array([nominal_value(f, vehicle) for f in factors])
    labels = [f.label for f in factors]
    return [
        replace(baseline, name=sample_name(i), scales=dict(zip(labels, map(float, row), strict=True)))
        for i, row in enumerate(scales)
    ]


def design_rows(plan, factors) -> np.ndarray:
    """The design (rows × factors, the factors' own values) of the plan's sample cases, in the design's order."""
    nominal = np.array([nominal_value(f, plan.loaded.vehicle) for f in factors])
    rows = [c for c in plan.cases if c.name.startswith(SAMPLE_PREFIX) and c.check is None]
    return np.array([[c.scales[f.label] for f in factors] for c in rows]).reshape(len(rows), len(factors)) * nominal


def check_group_and_unit(key: str, loaded, item) -> None:
    """`item` (a factor or a design variable, at `key`) names a parameter group; with a unit, a group of one linear
    rate, whole, in a unit of that rate."""
    vehicle = loaded.vehicle
    groups = {g.name for g in vehicle.parameter_groups}
    if item.group not in groups:
        raise InputError(
            f"{key}.group: {item.group!r} is not a parameter group of {loaded.vehicle_path} (it has {sorted(groups)})"
        )
    if item.unit is not None:
        dimension = rate_dimension(vehicle, item.group)
        if dimension is None:
            raise InputError(
                f"{key}.unit: a value in a unit needs group {item.group!r} to hold linear springs or linear "
                "dampers of one common rate; give factors (no unit) instead"
            )
        if item.part != "whole":
            raise InputError(f"{key}.unit: one side of a law ({item.part}) is scaled by a factor, not a rate")
        try:
            unit_scale(item.unit, dimension)
        except UnitError as exc:
            raise InputError(f"{key}.unit: {exc}") from None


def check_factors(path: Path, loaded, factors, block: str) -> None:
    """Factors name parameter groups (with a unit: groups of one linear rate, in a unit of that rate); a normal
    factor is zero or negative with a probability below 1e-6."""
    for k, factor in enumerate(factors):
        key = f"{path}: {block}.factors[{k}]"
        check_group_and_unit(key, loaded, factor)
        if factor.distribution == "normal" and factor.mean <= NORMAL_SIGMAS * factor.std:
            raise InputError(
                f"{key}: a normal {factor.label} of mean {factor.mean:g} and std {factor.std:g} is zero or negative "
                "with a probability above 1e-6, which makes its laws zero or negative (a stiffness or damping below "
                "zero); use a truncated_normal with low > 0"
            )


def check_design_positive(path: Path, factors, values: np.ndarray, vehicle, block: str) -> None:
    """Every value of the design (rows × factors) keeps its group's laws above zero."""
    for k, factor in enumerate(factors):
        smallest = float(values[:, k].min())
        if smallest / nominal_value(factor, vehicle) <= 0:
            raise InputError(
                f"{path}: {block}.factors[{k}]: the design gives {factor.label} the value "
                f"{smallest:g}{' ' + factor.unit if factor.unit else ''}, which makes its laws zero or negative "
                "(a stiffness or damping below zero); narrow the range or use a truncated_normal with low > 0"
            )


def check_outputs(path: Path, loaded, outputs, key: str) -> None:
    """Outputs (at `key`[k], e.g. 'uncertainty.outputs') name metrics the study computes, on channels it
    monitors."""
    known = {*EXTREMES, *(m.name for m in loaded.study.metrics)}
    for k, output in enumerate(outputs):
        if output.metric not in known:
            raise InputError(
                f"{path}: {key}[{k}].metric: {output.metric!r} is not computed by this study "
                f"(it computes {sorted(known)})"
            )
        check_monitored(path, loaded, output.channels, f"{key}[{k}].channels", listed=True)


def check_output_windows(plan, outputs, key: str) -> None:
    """The outputs' windows (at `key`[k]) are windows of the study's cases."""
    windows = {w.name for w in plan.windows}
    for k, output in enumerate(outputs):
        for i, window in enumerate(output.windows):
            if window not in windows:
                raise InputError(
                    f"{plan.loaded.path}: {key}[{k}].windows[{i}]: {window!r} is not a window "
                    f"of this study ({sorted(windows)})"
                )


def output_matrix(metrics, outputs, cases: list[str]):
    """(the selected `outputs` as rows of metric, channel, window, unit in the order of the case 'baseline' (or
    the first complete case) in metrics.csv; their values: outputs × `cases`, NaN where a case did not
    complete). No `outputs`: every row."""
    import pandas as pd

    present = list(dict.fromkeys(metrics["case"]))
    if not present:
        return pd.DataFrame(columns=[*KEY, "unit"]), np.empty((0, len(cases)))
    first = "baseline" if "baseline" in present else present[0]
    rows = metrics[metrics["case"] == first][[*KEY, "unit"]]
    if outputs:
        chosen = np.zeros(len(rows), dtype=bool)
        for o in outputs:
            chosen |= (
                (rows["metric"] == o.metric).to_numpy()
                & (rows["channel"].isin(o.channels) if o.channels else True)
                & (rows["window"].isin(o.windows) if o.windows else True)
            )
        rows = rows[chosen]
    rows = rows.reset_index(drop=True)
    values = metrics.pivot_table(index=KEY, columns="case", values="value", sort=False)
    matrix = values.reindex(index=pd.MultiIndex.from_frame(rows[KEY]), columns=cases).to_numpy(dtype=float)
    return rows, matrix
