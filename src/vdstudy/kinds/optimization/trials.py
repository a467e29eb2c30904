"""Trials of an optimization: a design's cases (one per scenario), simulated in a process pool and cached on
disk under their inputs hash, and the criteria (objectives, constraints) of a design from their metrics.

A design maps each variable's label to its value (a factor, or a rate in the variable's unit). Its case in a
scenario is that scenario study's baseline case at the scenario's speed with the design's scale factors, so it is
the case the scenario's own study would run at those factors: its inputs hash (the fingerprint and the vehicle
files) names its cache file, and a repeated design, in this run or a later one, is read, not simulated.
"""

from __future__ import annotations

import io
import json
from concurrent.futures import Executor
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from vdstudy.case_metrics import simulate_metrics
from vdstudy.cases import Case
from vdstudy.factors import nominal_value
from vdstudy.files import atomic_write
from vdstudy.plan import StudyPlan, make_plan
from vdstudy.schema.errors import InputError
from vdstudy.units import UnitError, in_unit

DIMENSIONLESS = ("-", "1", "")


@dataclass(frozen=True)
class Scenarios:
    """The plans of an optimization's scenarios and where their evaluated cases are cached."""

    plan: StudyPlan  # the optimization study's
    plans: dict[str, StudyPlan]  # scenario name → the plan of its study file
    cache: Path

    @classmethod
    def of(cls, plan: StudyPlan, cache: Path) -> Scenarios:
        folder = plan.loaded.path.parent
        scenarios = plan.loaded.study.optimization.scenarios
        plans = {file: make_plan(file) for file in dict.fromkeys(folder / s.study for s in scenarios)}
        return cls(plan, {s.name: plans[folder / s.study] for s in scenarios}, cache)

    @property
    def settings(self):
        return self.plan.loaded.study.optimization

    def scales(self, design: dict[str, float]) -> dict[str, float]:
        """The case scale factors of a design: value / the variable's nominal value."""
        vehicle = self.plan.loaded.vehicle
        return {v.label: float(design[v.label]) / nominal_value(v, vehicle) for v in self.settings.variables}

    def case(self, scenario, design: dict[str, float]) -> Case:
        scenario_plan = self.plans[scenario.name]
        study = scenario_plan.loaded.study
        case = Case(
            name=f"{scenario.name}",
            accuracy=study.solver.accuracy,
            kinematics=study.kinematics,
            variant=study.variant,
            scales=self.scales(design),
            speed=scenario.speed,
        )
        return scenario_plan.resolved(case)

    def evaluate(self, designs: list[dict[str, float]], pool: Executor) -> list[dict]:
        """Per design {"cases": {scenario: entry}, "simulated": number of cases run (not cached)}; an entry is that
        of vdstudy.case_metrics.simulate_metrics. Every uncached case of every design runs in the pool at once."""
        jobs = []  # (design index, scenario name, cache file, case, scenario plan)
        for k, design in enumerate(designs):
            for scenario in self.settings.scenarios:
                case = self.case(scenario, design)
                plan = self.plans[scenario.name]
                file = self.cache / f"{plan.name}-{plan.inputs_hash(case)}.json"
                jobs.append((k, scenario.name, file, case, plan))
        futures = {}
        for _, _, file, case, plan in jobs:
            if not file.is_file() and file not in futures:
                futures[file] = pool.submit(simulate_metrics, str(plan.loaded.path), case)
        for file, future in futures.items():
            entry = future.result()
            atomic_write(file, lambda p, entry=entry: p.write_text(json.dumps(entry)))
        out = [{"cases": {}, "simulated": 0, "simulation_wall_s": 0.0} for _ in designs]
        unattributed = set(futures)  # a case two designs share was simulated once: for the first of them
        for k, name, file, _, _ in jobs:
            entry = json.loads(file.read_text())
            out[k]["cases"][name] = entry
            if file in unattributed:
                unattributed.discard(file)
                out[k]["simulated"] += 1
                out[k]["simulation_wall_s"] += entry["wall_s"]
        return out


def failure(evaluation: dict) -> str | None:
    """Why a design's evaluation is no result (a scenario's case failed or is implausible), or None."""
    bad = [(name, e) for name, e in evaluation["cases"].items() if e["status"] != "complete"]
    return "; ".join(f"scenario {name}: {e['status']}: {e.get('reason', '')}" for name, e in bad) or None


def _worst_is_largest(criterion) -> bool:
    return getattr(criterion, "direction", None) == "minimize" or getattr(criterion, "side", None) == "at_most"


def criterion_value(criterion, evaluation: dict, scenarios) -> tuple[float, str]:
    """(value, unit) of a criterion for one design: per scenario the worst of its selected metric rows, then the
    worst over the criterion's scenarios or their weighted mean. NaN if a row is NaN (e.g. a spectral value where
    a tire lifted off)."""
    largest = _worst_is_largest(criterion)
    names = criterion.scenarios or [s.name for s in scenarios]
    weights = {s.name: s.weight for s in scenarios}
    values, units = [], set()
    for name in names:
        metrics = pd.read_csv(io.StringIO(evaluation["cases"][name]["metrics"]), keep_default_na=False)
        rows = metrics[_selected(metrics, criterion)]
        values.append(float(rows["value"].astype(float).max() if largest else rows["value"].astype(float).min()))
        units |= set(rows["unit"])
    unit = units.pop() if len(units) == 1 else "mixed"
    if criterion.aggregate == "mean":
        w = np.array([weights[n] for n in names])
        return float(np.dot(w, values) / w.sum()), unit
    return (max(values) if largest else min(values)), unit


def _selected(metrics: pd.DataFrame, criterion) -> np.ndarray:
    chosen = (metrics["metric"] == criterion.metric).to_numpy().copy()
    if criterion.channels:
        chosen &= metrics["channel"].isin(criterion.channels).to_numpy()
    if criterion.windows:
        chosen &= metrics["window"].isin(criterion.windows).to_numpy()
    return chosen


def limit_in_unit(path: Path, k: int, constraint, unit: str) -> float:
    """A constraint's limit in its output's `unit` (a plain number for a ratio), or an InputError naming the key."""
    key = f"{path}: optimization.constraints[{k}].{constraint.side}"
    limit = constraint.limit
    try:
        limit = float(limit)
    except ValueError:
        pass
    if isinstance(limit, float):
        if unit not in DIMENSIONLESS:
            raise InputError(
                f"{key}: {limit!r} has no unit, but {constraint.metric} is in {unit}: write e.g. '{limit} {unit}'"
            )
        return float(limit)
    try:
        return in_unit(limit, "dimensionless" if unit in DIMENSIONLESS else unit)
    except UnitError as exc:
        raise InputError(f"{key}: {exc} ({constraint.metric} is in {unit})") from None


def violation(constraint, value: float, limit: float) -> float:
    """Optuna's constraint value: ≤ 0 where the constraint holds (value − limit for at_most)."""
    return value - limit if constraint.side == "at_most" else limit - value
