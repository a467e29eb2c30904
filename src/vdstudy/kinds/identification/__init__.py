"""Kind `identification`: factors on parameter groups fitted to measured values, stage by stage.

Its cases are decided while it runs (the fit chooses where to simulate next), so one `identify` job per study
runs them in a process pool (kinds/identification/run.py) and writes the files of OUTPUTS; the report reads them.
"""

from __future__ import annotations

import json
from pathlib import Path

from vdstudy.kinds.identification.settings import Identification
from vdstudy.registry import Driver, StudyKind
from vdstudy.schema.checks import with_variants
from vdstudy.schema.errors import InputError
from vdstudy.schema.vehicle_file import BASE_VARIANT

OUTPUTS = (
    "identification.csv",  # stage, parameter, group, part, initial, identified, lower, upper, std_error, ci, at_bound
    "identification_targets.csv",  # every target: measured, model at initial / identified / tighter accuracy
    "identification_history.csv",  # per objective evaluation and parameter: cost, best cost so far, factor
    "identification_correlation.csv",  # per stage: correlation of every pair of estimates
    "identification.json",  # per stage: termination, cost, σ, evaluations, simulations, wall time
)


def check(path: Path, loaded):
    """Stage variants exist, parameters scale parameter groups of them, target files, channels and metrics
    exist."""
    stages = loaded.study.identification.stages
    for k, stage in enumerate(stages):
        key = f"identification.stages[{k}]"
        if stage.variant is not None:
            # the variant keeps this stage's groups and those identified before it, which stay in force
            scaled = [p.group for earlier in stages[: k + 1] for p in earlier.parameters]
            loaded = with_variants(path, loaded, [stage.variant], f"{key}.variant", scaled)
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
        metrics = {m.name: m for m in loaded.study.metrics}
        for i, column in enumerate(stage.targets.columns):
            where = f"{path}: {key}.targets.columns[{i}]"
            if column.metric is not None and column.metric not in metrics:
                raise InputError(f"{where}.metric: {column.metric!r} is not one of the study's metrics {list(metrics)}")
            if column.channel is not None and column.channel not in loaded.channels:
                raise InputError(f"{where}.channel: {column.channel!r} is not monitored")
    return loaded


def target_files(loaded) -> list[Path]:
    """The measured-value files of the stages."""
    return [loaded.path.parent / stage.targets.file for stage in loaded.study.identification.stages]


def stage_statuses(directory: Path) -> dict[str, str]:
    """Each stage's status ('complete', 'failed', 'not run') from identification.json, for the index."""
    summary = json.loads((directory / "identification.json").read_text())
    return {f"stage {name}": status for name, status in summary["stage_status"].items()}


KIND = StudyKind(
    name="identification",
    description="factors on parameter groups fitted to measured values by least squares, stage by stage",
    settings=Identification,
    check=check,
    cases=lambda baseline, loaded: [],
    check_plan="vdstudy.kinds.identification.targets:check_targets",
    data_files=target_files,
    statuses="vdstudy.kinds.identification:stage_statuses",
    driver=Driver(job="identify", run="vdstudy.kinds.identification.run:identify"),
    outputs=OUTPUTS,
    report="vdstudy.kinds.identification.report:report_sections",
)
