"""An identification study from start to end: every stage fitted in order, then its tables written.

Writes the files of `vdstudy.identification.outputs` into results/<study>/; the evaluations are cached in
results/<study>/identification/evaluations/.
"""

from __future__ import annotations

import json
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np
import pandas as pd

from vdstudy.files import atomic_write
from vdstudy.kinds.identification.evaluate import EvaluationError, StageEvaluator, scale_key
from vdstudy.kinds.identification.fit import confidence_half_width, fit_stage
from vdstudy.kinds.identification.targets import stage_targets
from vdstudy.plan import make_plan

COLUMNS = {
    "parameters": ["stage", "parameter", "group", "part", "initial", "identified", "lower", "upper", "std_error"]
    + ["ci_low", "ci_high", "at_bound"],
    "targets": ["stage", "target", "set", "channel", "window", "metric", "column", "unit", "measured", "initial"]
    + ["identified", "identified_tight", "difference_initial", "difference_identified"],
    "history": ["stage", "evaluation", "cost", "best_cost", "parameter", "factor"],
    "correlation": ["stage", "parameter", "other", "correlation"],
}


def identify(study: Path, results: Path, workers: int) -> None:
    """Fit every stage of the study with `workers` simulation processes and write the result tables.

    A simulation that fails stops the fit: the tables then hold the stages completed before it, and
    identification.json says which stage failed and why (status 'failed'), so the report and the index show it.
    """
    plan = make_plan(study)
    settings = plan.loaded.study.identification
    fixed: dict[str, float] = {}
    tables = {name: [] for name in COLUMNS}
    summary = {"status": "complete", "workers": workers, "confidence": settings.confidence, "stages": []}
    summary["stage_status"] = {stage.name: "not run" for stage in settings.stages}
    with ProcessPoolExecutor(workers) as pool:
        for k, stage in enumerate(settings.stages):
            evaluator = StageEvaluator(
                plan,
                stage,
                dict(fixed),
                stage_targets(plan, k),
                pool,
                workers,
                results / "identification" / "evaluations",
                [],
            )
            try:
                rows, stage_summary, identified = _fit_and_tabulate(plan, evaluator)
            except EvaluationError as exc:
                summary.update(status="failed", reason=f"stage {stage.name}: {exc}")
                summary["stage_status"][stage.name] = "failed"
                print(f"identification of {plan.name} failed: {summary['reason']}", file=sys.stderr)
                break
            fixed.update(identified)
            for name, frame in rows.items():
                tables[name].append(frame)
            summary["stages"].append(stage_summary)
            summary["stage_status"][stage.name] = "complete"
    for name, frames in tables.items():
        file = "identification.csv" if name == "parameters" else f"identification_{name}.csv"
        table = pd.concat(frames, ignore_index=True) if frames else pd.DataFrame(columns=COLUMNS[name])
        atomic_write(results / file, lambda p, table=table: table.to_csv(p, index=False, float_format="%.8g"))
    atomic_write(results / "identification.json", lambda p: p.write_text(json.dumps(summary, indent=2) + "\n"))


def _fit_and_tabulate(plan, evaluator: StageEvaluator) -> tuple[dict[str, pd.DataFrame], dict, dict[str, float]]:
    """Fit one stage: its rows of every table, its summary and its identified factors (case-scales keys)."""
    start = time.perf_counter()
    settings, stage = plan.loaded.study.identification, evaluator.stage
    fit = fit_stage(evaluator, settings.relative_step, settings.max_evaluations, settings.tolerance)
    initial, identified = evaluator.values([fit.initial, fit.identified], "report")
    tight = evaluator.values([fit.identified], "accuracy check", plan.loaded.study.solver.accuracy / 10)[0]
    half_width = confidence_half_width(fit.std_error, fit.degrees_of_freedom, settings.confidence)
    rows = {
        "parameters": _parameter_rows(stage, fit, half_width),
        "targets": _target_rows(stage.name, evaluator.targets, initial, identified, tight),
        "history": _history_rows(stage, fit),
        "correlation": _correlation_rows(stage, fit),
    }
    dof = fit.degrees_of_freedom
    summary = {
        "stage": stage.name,
        "variant": stage.variant,
        "message": fit.message,
        "cost_initial": fit.history[0]["cost"],
        "cost_identified": fit.cost,
        "degrees_of_freedom": dof,
        "residual_std": float(np.sqrt(2 * fit.cost / dof)) if dof > 0 else None,
        "point_evaluations": len(fit.history),
        "simulations": sum(not e["cached"] for e in evaluator.log),
        "simulation_wall_s": sum(e["wall_s"] for e in evaluator.log if not e["cached"]),
        "stage_wall_s": time.perf_counter() - start,
    }
    return rows, summary, {scale_key(p): float(x) for p, x in zip(stage.parameters, fit.identified, strict=True)}


def _parameter_rows(stage, fit, half_width) -> pd.DataFrame:
    rows = []
    for j, p in enumerate(stage.parameters):
        x = fit.identified[j]
        rows.append(
            {
                "stage": stage.name,
                "parameter": p.name,
                "group": p.group,
                "part": p.part,
                "initial": p.initial,
                "identified": x,
                "lower": p.lower,
                "upper": p.upper,
                "std_error": fit.std_error[j],
                "ci_low": x - half_width[j],
                "ci_high": x + half_width[j],
                "at_bound": bool(np.isclose(x, p.lower, rtol=1e-6) or np.isclose(x, p.upper, rtol=1e-6)),
            }
        )
    return pd.DataFrame(rows)


def _target_rows(stage: str, targets: pd.DataFrame, initial, identified, tight) -> pd.DataFrame:
    table = targets.drop(columns=["to_target", "load"]).copy()
    table.insert(0, "stage", stage)
    table["initial"] = initial
    table["identified"] = identified
    table["identified_tight"] = tight
    table["difference_initial"] = table["initial"] - table["measured"]
    table["difference_identified"] = table["identified"] - table["measured"]
    return table


def _history_rows(stage, fit) -> pd.DataFrame:
    best = np.minimum.accumulate([h["cost"] for h in fit.history])
    rows = []
    for h, best_cost in zip(fit.history, best, strict=True):
        for p, x in zip(stage.parameters, h["factors"], strict=True):
            rows.append(
                {
                    "stage": stage.name,
                    "evaluation": h["evaluation"],
                    "cost": h["cost"],
                    "best_cost": best_cost,
                    "parameter": p.name,
                    "factor": x,
                }
            )
    return pd.DataFrame(rows)


def _correlation_rows(stage, fit) -> pd.DataFrame:
    names = [p.name for p in stage.parameters]
    return pd.DataFrame(
        [
            {"stage": stage.name, "parameter": a, "other": b, "correlation": fit.correlation[i, j]}
            for i, a in enumerate(names)
            for j, b in enumerate(names)
        ]
    )
