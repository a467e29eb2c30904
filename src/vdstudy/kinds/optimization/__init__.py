"""Kind `optimization`: design variables (parameter-group factors or rates) chosen by Optuna to minimise or
maximise per-case metrics under constraints, every trial judged on the scenarios of other study files.

Its cases are decided while it runs, so one `optimize` job per study runs the trials in a process pool
(kinds/optimization/run.py), keeps the optimizer's state in an SQLite database (a killed run resumes, a larger
budget goes on from the trials done) and writes the files of OUTPUTS; every trial's scenario is one case of that
scenario's study, cached by its inputs hash.
"""

from __future__ import annotations

from pathlib import Path

from vdstudy.factors import EXTREMES, check_group_and_unit, nominal_value
from vdstudy.kinds.optimization.settings import Optimization
from vdstudy.registry import Driver, StudyKind
from vdstudy.schema.errors import InputError
from vdstudy.units import UnitError, in_unit

BLOCK = "optimization"
OUTPUTS = (
    "optimization_trials.csv",  # per trial: state, variables, objectives, constraints and their margins, Pareto
    "optimization.json",  # status, budget, baseline and best designs, cache share, parallel efficiency
)


def scenario_path(loaded, scenario) -> Path:
    return loaded.path.parent / scenario.study


def check(path: Path, loaded):
    """Variables name parameter groups and keep their laws above zero over their range; scenarios are studies
    on the same vehicle file that drive at a speed; objectives and constraints name metrics their scenarios
    compute, and a constraint of an extreme is in a unit of its channels."""
    settings = loaded.study.optimization
    _check_variables(path, loaded, settings.variables)
    scenarios, studies = {}, {}  # by scenario name; by file (scenarios at several speeds share one)
    for k, scenario in enumerate(settings.scenarios):
        key = f"{path}: {BLOCK}.scenarios[{k}]"
        file = scenario_path(loaded, scenario)
        if not file.is_file():
            raise InputError(f"{key}.study: {str(file)!r} does not exist")
        other = studies[file] = studies.get(file) or _load(file)
        if other.study.kind == BLOCK:
            raise InputError(f"{key}.study: {file} is itself an optimization; name a study of one excitation")
        if other.vehicle_path.resolve() != loaded.vehicle_path.resolve():
            raise InputError(
                f"{key}.study: {file} drives {other.vehicle_path}, not this study's vehicle {loaded.vehicle_path}"
            )
        if other.study.driven and (scenario.speed or other.study.speed) is None:
            raise InputError(f"{key}.speed: {file} gives no speed (e.g. a sweep's axis), so the scenario needs one")
        groups = {g.name for g in other.vehicle_for(other.study.variant).parameter_groups}
        for i, variable in enumerate(settings.variables):
            if variable.group not in groups:
                raise InputError(
                    f"{path}: {BLOCK}.variables[{i}].group: {variable.group!r} is not a parameter group of the "
                    f"variant {other.study.variant} that scenario {scenario.name!r} runs"
                )
        scenarios[scenario.name] = other
    for what, criteria in (("objectives", settings.objectives), ("constraints", settings.constraints)):
        for k, criterion in enumerate(criteria):
            key = f"{BLOCK}.{what}[{k}]"
            unknown = [s for s in criterion.scenarios if s not in scenarios]
            if unknown:
                raise InputError(f"{path}: {key}.scenarios: {unknown} are not scenarios ({list(scenarios)})")
            for name in criterion.scenarios or scenarios:
                _check_criterion(path, key, criterion, name, scenarios[name])
            if what == "constraints" and criterion.metric in EXTREMES:
                _check_limit_unit(path, f"{key}.{criterion.side}", criterion, scenarios)
    return loaded


def _check_criterion(path: Path, key: str, criterion, name: str, other) -> None:
    """The criterion's metric is computed by the scenario's study, on channels it monitors."""
    known = {*EXTREMES, *(m.name for m in other.study.metrics)}
    if criterion.metric not in known:
        raise InputError(
            f"{path}: {key}.metric: {criterion.metric!r} is not computed by scenario {name} ({other.path}: it "
            f"computes {sorted(known)})"
        )
    for i, channel in enumerate(criterion.channels):
        if channel not in other.channels:
            raise InputError(
                f"{path}: {key}.channels[{i}]: {channel!r} is not monitored by scenario {name} ({other.path})"
            )


def _load(file: Path):
    from vdstudy.loading import load_study

    return load_study(file)


def _check_variables(path: Path, loaded, variables) -> None:
    for k, variable in enumerate(variables):
        key = f"{path}: {BLOCK}.variables[{k}]"
        check_group_and_unit(key, loaded, variable)
        if variable.low / nominal_value(variable, loaded.vehicle) <= 0:
            unit = f" {variable.unit}" if variable.unit else ""
            raise InputError(
                f"{key}.low: {variable.low:g}{unit} makes the laws of group {variable.group!r} zero or negative "
                "(a stiffness or damping below zero); the range must stay above zero"
            )


def _check_limit_unit(path: Path, key: str, constraint, scenarios: dict) -> None:
    for name in constraint.scenarios or scenarios:
        other = scenarios[name]
        for channel in constraint.channels or other.channels:
            unit = other.vehicle.channel(channel).unit
            try:
                in_unit(constraint.limit, unit)
            except UnitError as exc:
                raise InputError(f"{path}: {key}: {exc} (channel {channel!r} of scenario {name!r})") from None


def check_windows(plan) -> None:
    """The criteria's windows are windows of their scenarios' cases (at the scenario's speed)."""
    from vdstudy.cases import Case
    from vdstudy.plan import make_plan

    settings = plan.loaded.study.optimization
    windows, plans = {}, {}
    for scenario in settings.scenarios:
        file = scenario_path(plan.loaded, scenario)
        other = plans[file] = plans.get(file) or make_plan(file)
        case = other.resolved(Case(name=scenario.name, accuracy=1.0, speed=scenario.speed))
        windows[scenario.name] = {w.name for w in case.windows}
    for what, criteria in (("objectives", settings.objectives), ("constraints", settings.constraints)):
        for k, criterion in enumerate(criteria):
            for name in criterion.scenarios or windows:
                for i, window in enumerate(criterion.windows):
                    if window not in windows[name]:
                        raise InputError(
                            f"{plan.loaded.path}: {BLOCK}.{what}[{k}].windows[{i}]: {window!r} is not a window of "
                            f"scenario {name} ({sorted(windows[name])})"
                        )


def scenario_files(loaded) -> list[Path]:
    """The scenarios' study files: inputs of the optimize job."""
    return [scenario_path(loaded, s) for s in loaded.study.optimization.scenarios]


def trial_statuses(directory: Path) -> dict[str, str]:
    """The optimization's status for the index, from optimization.json."""
    import json

    summary = json.loads((directory / "optimization.json").read_text())
    return {"optimization": summary["status"]}


KIND = StudyKind(
    name="optimization",
    description="design variables chosen by Optuna (TPE, NSGA-II) to minimise metrics under constraints, on the "
    "scenarios of other study files",
    settings=Optimization,
    check=check,
    cases=lambda baseline, loaded: [],
    check_plan="vdstudy.kinds.optimization:check_windows",
    data_files=scenario_files,
    statuses="vdstudy.kinds.optimization:trial_statuses",
    driver=Driver(job="optimize", run="vdstudy.kinds.optimization.run:optimize"),
    outputs=OUTPUTS,
    starts_itself="whose scenarios' study files give the excitations",
    duration=lambda settings: 0.0,
    report="vdstudy.kinds.optimization.report:report_sections",
)
