"""Kind `uncertainty`: parameter scatter (vdstudy.factors) propagated to the distribution of every per-case
metric by sampling (Monte Carlo, Latin hypercube or a Sobol sequence).

Cases: 'baseline' (the nominal point), then one case per sample ('sample00000', …); analysis: uncertainty.csv
(mean, standard deviation and percentiles with confidence intervals per output) and exceedance.csv (the
probability of each limit being exceeded) (kinds/uncertainty/analysis.py).
"""

from __future__ import annotations

from pathlib import Path

from vdstudy.cases import Case
from vdstudy.factors import (
    EXTREMES,
    check_design_positive,
    check_factors,
    check_output_windows,
    check_outputs,
    sample_cases,
)
from vdstudy.kinds.uncertainty.settings import Uncertainty
from vdstudy.registry import StudyKind
from vdstudy.schema.errors import InputError
from vdstudy.units import UnitError, in_unit

BLOCK = "uncertainty"


def cases(baseline: Case, loaded) -> list[Case]:
    """The nominal point, then the samples."""
    from vdstudy.kinds.uncertainty.design import sample

    settings = loaded.study.uncertainty
    return [baseline, *sample_cases(baseline, settings.factors, loaded.vehicle, sample(settings))]


def check(path: Path, loaded):
    """Factors name parameter groups and keep every law above zero in every sample; outputs and limits name
    metrics the study computes, on monitored channels; a limit of an extreme is in a unit of its channels."""
    from vdstudy.kinds.uncertainty.design import sample

    settings = loaded.study.uncertainty
    check_factors(path, loaded, settings.factors, BLOCK)
    check_design_positive(path, settings.factors, sample(settings), loaded.vehicle, BLOCK)
    check_outputs(path, loaded, settings.outputs, f"{BLOCK}.outputs")
    check_outputs(path, loaded, [limit.output for limit in settings.limits], f"{BLOCK}.limits")
    for k, limit in enumerate(settings.limits):
        side = "above" if limit.above is not None else "below"
        if limit.metric not in EXTREMES:
            continue  # a metric's unit is known from its values: the analysis checks it
        for channel in limit.channels or loaded.channels:
            unit = loaded.vehicle.channel(channel).unit
            try:
                in_unit(limit.value, unit)
            except UnitError as exc:
                raise InputError(f"{path}: {BLOCK}.limits[{k}].{side}: {exc} (channel {channel!r})") from None
    return loaded


def check_plan(plan) -> None:
    """The windows of the outputs and limits are windows of the study's cases."""
    settings = plan.loaded.study.uncertainty
    check_output_windows(plan, settings.outputs, f"{BLOCK}.outputs")
    check_output_windows(plan, [limit.output for limit in settings.limits], f"{BLOCK}.limits")


KIND = StudyKind(
    name="uncertainty",
    description="distributions of every metric under parameter scatter (Monte Carlo, Latin hypercube, Sobol)",
    settings=Uncertainty,
    check=check,
    cases=cases,
    check_plan="vdstudy.kinds.uncertainty:check_plan",
    scaled_groups=lambda settings: [f.group for f in settings.factors],
    analyses={
        "uncertainty.csv": "vdstudy.kinds.uncertainty.analysis:statistics_csv",
        "exceedance.csv": "vdstudy.kinds.uncertainty.analysis:exceedance_csv",
    },
    report="vdstudy.kinds.uncertainty.report:report_sections",
)
