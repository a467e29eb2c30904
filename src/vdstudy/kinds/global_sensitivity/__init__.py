"""Kind `global_sensitivity`: Morris elementary effects or Sobol indices (SALib) of every per-case metric over
parameter-group factors, beside the one-at-a-time relative sensitivities at the nominal point.

Cases: 'baseline' (the nominal point), one-at-a-time steps of every factor ('Sha_front+0.1'), then one case per
row of the sampler's design ('sample00000', … in the sampler's order); analysis: global_sensitivity.csv (the
indices with their confidence intervals), convergence.csv (Sobol: the indices on the first 2^k base points) and
one_at_a_time.csv (kinds/global_sensitivity/analysis.py).
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np

from vdstudy.cases import Case
from vdstudy.kinds.global_sensitivity.settings import GlobalSensitivity
from vdstudy.registry import StudyKind
from vdstudy.schema.checks import check_monitored
from vdstudy.schema.errors import InputError
from vdstudy.units import UnitError

EXTREMES = ("min", "max")
NORMAL_SIGMAS = 4.753  # a normal factor keeps P(value ≤ 0) below 1e-6: mean > 4.753 std
SAMPLE_PREFIX = "sample"
KEY = ["metric", "channel", "window"]  # an output: a row of metrics.csv of each case


def block_size(settings) -> int:
    """Rows per Sobol base point or per Morris trajectory."""
    d = len(settings.factors)
    if settings.method == "morris":
        return d + 1
    return 2 * d + 2 if settings.second_order else d + 2


def sample_name(row: int) -> str:
    return f"{SAMPLE_PREFIX}{row:05d}"


def step_name(factor, step: float) -> str:
    """Case name of a one-at-a-time step: 'Sha_front+0.1', 'Sha_rear.rebound+0.1' for one side."""
    return f"{factor.label.replace('@', '.')}{step:+g}"


def cases(baseline: Case, loaded) -> list[Case]:
    """The nominal point, each factor's one-at-a-time step, then the design's rows."""
    from vdstudy.kinds.global_sensitivity.design import sample, scale_factors

    settings = loaded.study.global_sensitivity
    steps = [
        replace(baseline, name=step_name(f, settings.relative_step), scales={f.label: 1 + settings.relative_step})
        for f in settings.factors
    ]
    factors = scale_factors(settings, loaded.vehicle, sample(settings))
    labels = [f.label for f in settings.factors]
    rows = [
        replace(baseline, name=sample_name(i), scales=dict(zip(labels, map(float, row), strict=True)))
        for i, row in enumerate(factors)
    ]
    return [baseline, *steps, *rows]


def check(path: Path, loaded):
    """Factors name parameter groups (a unit: of one linear rate, in a unit of that rate) and keep every scale
    above zero over the whole design; outputs name metrics the study computes, on monitored channels."""
    from vdstudy.kinds.global_sensitivity.design import nominal_value, rate_dimension, sample
    from vdstudy.units import unit_scale

    settings, vehicle = loaded.study.global_sensitivity, loaded.vehicle
    groups = {g.name for g in vehicle.parameter_groups}
    for k, factor in enumerate(settings.factors):
        key = f"{path}: global_sensitivity.factors[{k}]"
        if factor.group not in groups:
            raise InputError(
                f"{key}.group: {factor.group!r} is not a parameter group of {loaded.vehicle_path} "
                f"(it has {sorted(groups)})"
            )
        if factor.unit is not None:
            dimension = rate_dimension(vehicle, factor.group)
            if dimension is None:
                raise InputError(
                    f"{key}.unit: a value in a unit needs group {factor.group!r} to hold linear springs or linear "
                    "dampers of one common rate; give factors (no unit) instead"
                )
            if factor.part != "whole":
                raise InputError(f"{key}.unit: one side of a law ({factor.part}) is scaled by a factor, not a rate")
            try:
                unit_scale(factor.unit, dimension)
            except UnitError as exc:
                raise InputError(f"{key}.unit: {exc}") from None
    for k, factor in enumerate(settings.factors):
        if factor.distribution == "normal" and factor.mean <= NORMAL_SIGMAS * factor.std:
            raise InputError(
                f"{path}: global_sensitivity.factors[{k}]: a normal {factor.label} of mean {factor.mean:g} and std "
                f"{factor.std:g} is zero or negative with a probability above 1e-6, which makes its laws zero or "
                "negative (a stiffness or damping below zero); use a truncated_normal with low > 0"
            )
    values = sample(settings)
    for k, factor in enumerate(settings.factors):
        smallest = float(values[:, k].min())
        if smallest / nominal_value(factor, vehicle) <= 0:
            raise InputError(
                f"{path}: global_sensitivity.factors[{k}]: the design gives {factor.label} the value "
                f"{smallest:g}{' ' + factor.unit if factor.unit else ''}, which makes its laws zero or negative "
                "(a stiffness or damping below zero); narrow the range or use a truncated_normal with low > 0"
            )
    known = {*EXTREMES, *(m.name for m in loaded.study.metrics)}
    for k, output in enumerate(settings.outputs):
        if output.metric not in known:
            raise InputError(
                f"{path}: global_sensitivity.outputs[{k}].metric: {output.metric!r} is not computed by this study "
                f"(it computes {sorted(known)})"
            )
        check_monitored(path, loaded, output.channels, f"global_sensitivity.outputs[{k}].channels", listed=True)
    return loaded


def check_plan(plan) -> None:
    """The outputs' windows are windows of the study's cases."""
    windows = {w.name for w in plan.windows}
    for k, output in enumerate(plan.loaded.study.global_sensitivity.outputs):
        for i, window in enumerate(output.windows):
            if window not in windows:
                raise InputError(
                    f"{plan.loaded.path}: global_sensitivity.outputs[{k}].windows[{i}]: {window!r} is not a window "
                    f"of this study ({sorted(windows)})"
                )


def design_rows(plan) -> np.ndarray:
    """The design (rows × factors, the factors' own values) of the plan's sample cases, in the sampler's order."""
    from vdstudy.kinds.global_sensitivity.design import nominal_value

    settings = plan.loaded.study.global_sensitivity
    nominal = np.array([nominal_value(f, plan.loaded.vehicle) for f in settings.factors])
    rows = [c for c in plan.cases if c.name.startswith(SAMPLE_PREFIX) and c.check is None]
    return np.array([[c.scales[f.label] for f in settings.factors] for c in rows]) * nominal


KIND = StudyKind(
    name="global_sensitivity",
    description="Morris elementary effects or Sobol indices of every metric over parameter-group factors (SALib)",
    settings=GlobalSensitivity,
    check=check,
    cases=cases,
    check_plan="vdstudy.kinds.global_sensitivity:check_plan",
    scaled_groups=lambda settings: [f.group for f in settings.factors],
    analyses={
        "global_sensitivity.csv": "vdstudy.kinds.global_sensitivity.analysis:indices_csv",
        "convergence.csv": "vdstudy.kinds.global_sensitivity.analysis:convergence_csv",
        "one_at_a_time.csv": "vdstudy.kinds.global_sensitivity.analysis:one_at_a_time_csv",
    },
    report="vdstudy.kinds.global_sensitivity.report:report_sections",
)
