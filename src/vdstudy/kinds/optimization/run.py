"""An optimization study from start to end: the baseline design, then the trials in batches, then its tables.

State: results/<study>/optimization/optuna.db (Optuna's RDB storage on SQLite) holds every trial asked and told;
results/<study>/optimization/cases/ the metrics of every case simulated (vdstudy.kinds.optimization.trials).
Neither is an output of the job, so Snakemake does not delete them when it reruns it.

Reproducible and resumable: the sampler is created anew before every ask, seeded from the study's seed and the
trial's number, and the trials of a batch are all asked before any is told. A design is then a function of the
seed, its number and the trials in the storage, so a run killed at any point and started again (the trials it
left running are evaluated and told, the rest of their batch asked) asks the same designs as a run never killed.
A larger `trials` goes on from the trials done (its later batches differ from those of a run with that budget
from the start, whose batches are cut elsewhere); any other change of the block, the scenarios' studies or the
vehicle starts the storage over, while the case cache still serves every case already simulated.
"""

from __future__ import annotations

import hashlib
import json
import math
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np
import pandas as pd

from vdstudy.factors import nominal_value
from vdstudy.files import atomic_write
from vdstudy.kinds.optimization.trials import Scenarios, criterion_value, failure, limit_in_unit, violation
from vdstudy.plan import make_plan

DIGEST = "vdstudy_digest"  # the study's user attribute: what the trials in the storage were judged on


NAME = "optimization"  # the study's name in the storage
DIGEST = "vdstudy_digest"  # its user attribute: what the trials in the storage were judged on


def optimize(study: Path, results: Path, workers: int) -> None:
    """Run the optimization of `study` with `workers` simulation processes; write OUTPUTS into `results`."""
    import optuna

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    start = time.perf_counter()
    plan = make_plan(study)
    settings = plan.loaded.study.optimization
    folder = results / "optimization"
    scenarios = Scenarios.of(plan, folder / "cases")
    judge = Judge(plan)
    run = {"cases": 0, "simulated": 0, "simulation_wall_s": 0.0, "resumed": 0}
    with ProcessPoolExecutor(workers) as pool:
        baseline = judge.judge(scenarios.evaluate([baseline_design(plan)], pool)[0], run)
        directions = [o.direction for o in settings.objectives]
        optuna_study, started_over = _open(folder / "optuna.db", _digest(plan, scenarios), directions)
        distributions = _distributions(settings)
        first = True
        while True:
            trials = optuna_study.get_trials(deepcopy=False)
            running = [t for t in trials if t.state == optuna.trial.TrialState.RUNNING]
            if first:
                running = _fail_half_asked(optuna_study, running, distributions)
                run["resumed"], first = len(running), False
            if not running and len(trials) >= settings.trials:
                break
            end = _batch_end(len(trials), bool(running), settings)
            asked = [_ask(optuna_study, settings, distributions, n) for n in range(len(trials), end)]
            pending = [optuna.trial.Trial(optuna_study, t._trial_id) for t in running] + asked
            designs = [{name: t.params[name] for name in distributions} for t in _frozen(optuna_study, pending)]
            for trial, evaluation in zip(pending, scenarios.evaluate(designs, pool), strict=True):
                _tell(optuna_study, trial, judge.judge(evaluation, run), settings.objectives, settings.constraints)
    table = trial_table(optuna_study, settings)
    summary = _summary(plan, judge, baseline, table, run, time.perf_counter() - start, workers, started_over)
    atomic_write(results / "optimization_trials.csv", lambda p: table.to_csv(p, index=False, float_format="%.8g"))
    atomic_write(results / "optimization.json", lambda p: p.write_text(json.dumps(summary, indent=2) + "\n"))
    print(f"optimization of {plan.name}: {summary['message']}", file=sys.stderr)


def _fail_half_asked(study, running: list, distributions: dict) -> list:
    """The running trials left by a killed run, less those killed while being asked (not every variable stored),
    which are told as failed."""
    import optuna

    complete = []
    for frozen in running:
        if set(frozen.params) == set(distributions):
            complete.append(frozen)
            continue
        trial = optuna.trial.Trial(study, frozen._trial_id)
        trial.set_user_attr("failed", "interrupted while its design was being asked")
        study.tell(trial, state=optuna.trial.TrialState.FAIL)
    return complete


def baseline_design(plan) -> dict[str, float]:
    """Every variable at the vehicle's own value."""
    return {v.label: nominal_value(v, plan.loaded.vehicle) for v in plan.loaded.study.optimization.variables}


def _frozen(study, trials) -> list:
    numbers = {t.number for t in trials}
    by_number = {t.number: t for t in study.get_trials(deepcopy=False) if t.number in numbers}
    return [by_number[t.number] for t in trials]


class Judge:
    """A design's objectives, constraints and feasibility from its evaluation; the constraints' limits are put in
    their outputs' units at the first complete evaluation (a limit in the wrong unit stops the run there)."""

    def __init__(self, plan):
        self.plan = plan
        self.settings = plan.loaded.study.optimization
        self.units: dict[str, str] = {}
        self.limits: list[float] | None = None

    def judge(self, evaluation: dict, run: dict) -> dict:
        """{"cases", "simulated", "simulation_wall_s", and "failed" (why), or "values" (by criterion name),
        "violations" (by constraint: ≤ 0 holds) and "feasible"}; `run`'s counts go up by the evaluation's."""
        verdict = {key: evaluation[key] for key in ("simulated", "simulation_wall_s")}
        verdict["cases"] = len(evaluation["cases"])
        for key in ("cases", "simulated", "simulation_wall_s"):
            run[key] += verdict[key]
        reason = failure(evaluation)
        if reason is not None:
            return verdict | {"failed": reason}
        values = {}
        for criterion in (*self.settings.objectives, *self.settings.constraints):
            value, self.units[criterion.name] = criterion_value(criterion, evaluation, self.settings.scenarios)
            values[criterion.name] = value
        if self.limits is None:
            path, constraints = self.plan.loaded.path, self.settings.constraints
            self.limits = [limit_in_unit(path, k, c, self.units[c.name]) for k, c in enumerate(constraints)]
        undefined = [name for name, value in values.items() if not np.isfinite(value)]
        if undefined:
            return verdict | {"failed": f"not defined (NaN): {', '.join(undefined)}", "values": values}
        violations = [
            violation(c, values[c.name], limit) for c, limit in zip(self.settings.constraints, self.limits, strict=True)
        ]
        return verdict | {"values": values, "violations": violations, "feasible": all(v <= 0 for v in violations)}


def _digest(plan, scenarios: Scenarios) -> str:
    """What the stored trials were judged on: the block without its budget, and each scenario's case inputs at the
    baseline design (its study's settings, the vehicle files' content)."""
    settings = plan.loaded.study.optimization
    block = settings.model_dump(mode="json", exclude={"trials"})
    design = baseline_design(plan)
    cases = {s.name: scenarios.plans[s.name].inputs_hash(scenarios.case(s, design)) for s in settings.scenarios}
    return hashlib.sha256(json.dumps([block, cases], sort_keys=True).encode()).hexdigest()


def _open(path: Path, digest: str, directions: list[str]):
    """(study, started over): the study in the database at `path`, or a new one; started over (the file removed)
    if its trials were judged on something else."""
    import optuna

    path.parent.mkdir(parents=True, exist_ok=True)
    url = f"sqlite:///{path}"
    started_over = False
    if path.is_file():
        try:
            study = optuna.load_study(study_name=NAME, storage=url)
        except KeyError:  # no study of that name: a file left by something else
            study = None
        if study is not None and study.user_attrs.get(DIGEST) == digest:
            return study, False
        path.unlink()
        started_over = True
    study = optuna.create_study(storage=url, study_name=NAME, directions=directions)
    study.set_user_attr(DIGEST, digest)
    return study, started_over


def _distributions(settings) -> dict:
    from optuna.distributions import FloatDistribution

    return {v.label: FloatDistribution(v.low, v.high, log=v.log, step=v.step) for v in settings.variables}


def _batch_end(asked: int, running: bool, settings) -> int:
    """The number of trials once this batch is asked: up to the next multiple of `batch` (the batch the running
    trials of a killed run belong to, if any), within the budget."""
    size = settings.batch
    end = math.ceil(asked / size) * size if running else asked + size
    return max(asked, min(settings.trials, end))


def trial_seed(seed: int, number: int) -> int:
    """The sampler's seed for trial `number`."""
    return int(np.random.SeedSequence([seed, number]).generate_state(1)[0])


def _sampler(settings, seed: int):
    import optuna

    if settings.sampler == "tpe":
        return optuna.samplers.TPESampler(
            n_startup_trials=settings.startup_trials, seed=seed, constant_liar=True, multivariate=True
        )
    if settings.sampler == "nsga2":
        return optuna.samplers.NSGAIISampler(population_size=settings.population, seed=seed)
    return optuna.samplers.RandomSampler(seed=seed)


def _ask(study, settings, distributions: dict, number: int):
    """Trial `number`, asked of a sampler seeded for it."""
    study.sampler = _sampler(settings, trial_seed(settings.seed, number))
    trial = study.ask(distributions)
    if trial.number != number:
        raise RuntimeError(f"expected to ask trial {number}, the storage gave {trial.number}")
    return trial


def _tell(study, trial, verdict: dict, objectives, constraints) -> None:
    """Store the verdict in the trial's user attributes and its constraints' violations as Optuna's constraints
    (which the samplers and the best trials take into account), then tell it."""
    import optuna

    for key, value in verdict.items():
        trial.set_user_attr(key, value)
    for constraint, value in zip(constraints, verdict.get("violations", []), strict=False):
        trial.set_constraint(constraint.name, value)
    if "failed" in verdict:
        study.tell(trial, state=optuna.trial.TrialState.FAIL)
    else:
        study.tell(trial, [verdict["values"][o.name] for o in objectives])


def trial_table(study, settings) -> pd.DataFrame:
    """One row per trial: number, state (complete, failed), reason, the variables, every criterion's value, each
    constraint's margin (≥ 0 holds, in its output's unit), feasible, pareto (non-dominated among the feasible:
    Optuna's best trials), the cases it simulated (0: every case came from the cache) and their wall time [s]."""
    best = {t.number for t in study.best_trials} if _any_feasible(study) else set()
    rows = []
    for trial in study.get_trials(deepcopy=False):
        attrs = trial.user_attrs
        values, violations = attrs.get("values", {}), attrs.get("violations")
        row = {"trial": trial.number, "state": "failed" if "failed" in attrs else "complete"}
        row["reason"] = attrs.get("failed", "")
        row |= {v.label: trial.params.get(v.label, np.nan) for v in settings.variables}
        row |= {c.name: values.get(c.name, np.nan) for c in (*settings.objectives, *settings.constraints)}
        for k, c in enumerate(settings.constraints):
            row[f"{c.name} margin"] = -violations[k] if violations else np.nan
        row["feasible"] = bool(attrs.get("feasible", False))
        row["pareto"] = trial.number in best
        row["cases_simulated"] = attrs.get("simulated", 0)
        row["simulation_wall_s"] = attrs.get("simulation_wall_s", 0.0)
        rows.append(row)
    return pd.DataFrame(rows)


def _any_feasible(study) -> bool:
    return any(t.user_attrs.get("feasible") for t in study.get_trials(deepcopy=False))


def _summary(
    plan, judge: Judge, baseline: dict, table: pd.DataFrame, run: dict, wall: float, workers: int, started_over: bool
) -> dict:
    """optimization.json: status, counts, the baseline's and the best designs, the cost of this run."""
    settings = plan.loaded.study.optimization
    feasible = table[table["feasible"]] if len(table) else table
    best = {}
    for objective in settings.objectives:
        if len(feasible):
            column = feasible[objective.name]
            row = feasible.loc[column.idxmin() if objective.direction == "minimize" else column.idxmax()]
            best[objective.name] = int(row["trial"])
    failed = int((table["state"] == "failed").sum()) if len(table) else 0
    status = "complete" if best else "no feasible design"
    message = (
        f"{len(table)} trials ({failed} failed, {len(feasible)} feasible); {run['simulated']} of {run['cases']} cases "
        f"simulated, the rest from the cache, in {wall:.1f} s"
    )
    if not best:
        message += "; no trial is feasible and complete"
    return {
        "status": status,
        "message": message,
        "budget": settings.trials,
        "trials": len(table),
        "failed": failed,
        "feasible": len(feasible),
        "best": best,
        "pareto": [int(t) for t in table.loc[table["pareto"], "trial"]] if len(table) else [],
        "baseline": {"design": baseline_design(plan), **baseline},
        "units": judge.units,
        "limits": dict(zip([c.name for c in settings.constraints], judge.limits or [], strict=False)),
        "started_over": started_over,
        "resumed_trials": run["resumed"],
        "cases": run["cases"],
        "cases_simulated": run["simulated"],
        "cache_share": 1 - run["simulated"] / run["cases"] if run["cases"] else 0.0,
        "simulation_wall_s": run["simulation_wall_s"],
        "wall_s": wall,
        "workers": workers,
        "parallel_efficiency": run["simulation_wall_s"] / (wall * workers) if run["simulated"] else None,
    }
