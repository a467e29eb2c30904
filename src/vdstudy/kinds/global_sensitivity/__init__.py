"""Kind `global_sensitivity`: Morris elementary effects or Sobol indices (SALib) of every per-case metric over
parameter-group factors (vdstudy.factors), beside the one-at-a-time relative sensitivities at the nominal point.

Cases: 'baseline' (the nominal point), one-at-a-time steps of every factor ('Sha_front+0.1'), then one case per
row of the sampler's design ('sample00000', … in the sampler's order); analysis: global_sensitivity.csv (the
indices with their confidence intervals), convergence.csv (the indices on the first 2^k blocks of the design) and
one_at_a_time.csv (kinds/global_sensitivity/analysis.py).
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

from vdstudy.cases import Case
from vdstudy.factors import (
    check_design_positive,
    check_factors,
    check_output_windows,
    check_outputs,
    sample_cases,
)
from vdstudy.kinds.global_sensitivity.settings import GlobalSensitivity
from vdstudy.registry import StudyKind
from vdstudy.schema.checks import check_monitored
from vdstudy.schema.errors import InputError

BLOCK = "global_sensitivity"


def block_size(settings) -> int:
    """Cases per Sobol base point or per Morris trajectory."""
    d = len(settings.factors)
    if settings.method == "morris":
        return d + 1
    return 2 * d + 2 if settings.second_order else d + 2


def step_name(factor, step: float) -> str:
    """Case name of a one-at-a-time step: 'Sha_front+0.1', 'Sha_rear.rebound+0.1' for one side."""
    return f"{factor.label.replace('@', '.')}{step:+g}"


def cases(baseline: Case, loaded) -> list[Case]:
    """The nominal point, each factor's one-at-a-time step, then the design's rows."""
    from vdstudy.kinds.global_sensitivity.design import sample

    settings = loaded.study.global_sensitivity
    steps = [
        replace(baseline, name=step_name(f, settings.relative_step), scales={f.label: 1 + settings.relative_step})
        for f in settings.factors
    ]
    return [baseline, *steps, *sample_cases(baseline, settings.factors, loaded.vehicle, sample(settings))]


def check(path: Path, loaded):
    """Factors name parameter groups and keep every law above zero over the whole design; outputs name metrics
    the study computes, on monitored channels."""
    from vdstudy.kinds.global_sensitivity.design import sample

    settings = loaded.study.global_sensitivity
    check_factors(path, loaded, settings.factors, BLOCK)
    check_design_positive(path, settings.factors, sample(settings), loaded.vehicle, BLOCK)
    check_outputs(path, loaded, settings.outputs, f"{BLOCK}.outputs")
    labels = [f.label for f in settings.factors]
    for k, finding in enumerate(settings.findings):
        for side in ("larger", "smaller"):
            key = f"{BLOCK}.findings[{k}].{side}"
            for i, name in enumerate(getattr(finding, side).parameters):
                if name not in labels:
                    raise InputError(f"{path}: {key}.parameters[{i}]: {name!r} is not a factor of this study {labels}")
            check_monitored(path, loaded, getattr(finding, side).channels, f"{key}.channels", listed=True)
    return loaded


def check_plan(plan) -> None:
    """The outputs' windows are windows of the study's cases."""
    check_output_windows(plan, plan.loaded.study.global_sensitivity.outputs, f"{BLOCK}.outputs")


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
