"""Kind `sensitivity`: one-at-a-time relative sensitivities of every extreme and metric (Polach & Hajžman 2008,
eq. 5).

Cases: the baseline, then every parameter group scaled by 1 + step (and 1 − step for central differences), and
the step study's steps; analysis: sensitivity.csv (kinds/sensitivity/analysis.py).
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

from vdstudy.cases import Case
from vdstudy.kinds.sensitivity.settings import Sensitivity
from vdstudy.registry import StudyKind
from vdstudy.schema.checks import (
    check_channel_groups,
    check_extremes_reference,
    check_monitored,
    check_parameter_groups,
)
from vdstudy.schema.errors import InputError


def perturbation_name(parameter: str, relative_step: float) -> str:
    """Case name of a parameter group scaled by 1 + relative_step, e.g. 'Sha_front+0.1', 'Sha_front-0.1'."""
    return f"{parameter}{relative_step:+g}"


def scaled_groups(settings: Sensitivity) -> list[str]:
    """The parameters, and the step study's."""
    step_study = settings.step_study
    return [*settings.parameters, *([step_study.parameter] if step_study else [])]


def cases(baseline: Case, loaded) -> list[Case]:
    """The baseline, each parameter at +step (and −step for central), and the step study's steps."""
    settings = loaded.study.sensitivity
    signs = (1, -1) if settings.scheme == "central" else (1,)
    wanted = [(p, settings.relative_step) for p in settings.parameters]
    if settings.step_study is not None:
        wanted += [(settings.step_study.parameter, step) for step in settings.step_study.steps]
    perturbed = {}
    for parameter, step in wanted:
        for sign in signs:
            name = perturbation_name(parameter, sign * step)
            perturbed[name] = replace(baseline, name=name, scales={parameter: 1 + sign * step})
    return [baseline, *perturbed.values()]


def check(path: Path, loaded):
    """Parameters and channels of a sensitivity block must fit the vehicle."""
    settings, vehicle = loaded.study.sensitivity, loaded.vehicle
    check_parameter_groups(path, loaded, settings.parameters, "sensitivity.parameters")
    groups = {g.name for g in vehicle.parameter_groups}
    if settings.step_study is not None and settings.step_study.parameter not in groups:
        raise InputError(
            f"{path}: sensitivity.step_study.parameter: {settings.step_study.parameter!r} is not a parameter group "
            f"of {loaded.vehicle_path}"
        )
    for k, finding in enumerate(settings.findings):
        for side in ("larger", "smaller"):
            selection = getattr(finding, side)
            check_parameter_groups(path, loaded, selection.parameters, f"sensitivity.findings[{k}].{side}.parameters")
            key = f"sensitivity.findings[{k}].{side}.channels"
            check_monitored(path, loaded, selection.channels, key, listed=True)
    check_channel_groups(path, "sensitivity", settings.groups, loaded)
    return check_extremes_reference(path, loaded)


KIND = StudyKind(
    name="sensitivity",
    description="relative sensitivities of every extreme and metric to parameter groups (one at a time)",
    settings=Sensitivity,
    check=check,
    cases=cases,
    scaled_groups=scaled_groups,
    analyses={"sensitivity.csv": "vdstudy.kinds.sensitivity.analysis:sensitivity_csv"},
    report="vdstudy.kinds.sensitivity.report:report_sections",
)
