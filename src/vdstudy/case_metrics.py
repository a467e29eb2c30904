"""One case simulated in a worker process and reduced to its metrics table, for the kinds that decide their cases
while they run (identification, optimization): picklable in and out, the study's plan read once per process."""

from __future__ import annotations

import time
from functools import lru_cache

from vdstudy.cases import Case
from vdstudy.plan import StudyPlan, make_plan


@lru_cache(maxsize=8)
def study_plan(study_path: str) -> StudyPlan:
    return make_plan(study_path)


def simulate_metrics(study_path: str, case: Case) -> dict:
    """Run `case` of the study at `study_path`: {"status": its record's status ('complete', 'implausible') or
    'failed', "reason" (not complete), "metrics": its metrics table (extremes and the study's metrics) as CSV text
    ('' if it failed), "wall_s": [s]}. A numerical failure (Drake, statics, NaN state) is a result, not an error."""
    from vdstudy.analysis.extremes import case_extremes
    from vdstudy.metrics.table import case_metrics
    from vdstudy.simulate import run_case

    start = time.perf_counter()
    plan = study_plan(study_path)
    try:
        histories, record = run_case(plan, case)
    except (ArithmeticError, RuntimeError) as exc:
        return {"status": "failed", "reason": str(exc), "metrics": "", "wall_s": time.perf_counter() - start}
    metrics = case_metrics(histories, record, plan.loaded.study.metrics, case_extremes(histories, record))
    entry = {"status": record["status"], "metrics": metrics.to_csv(index=False)}
    if "reason" in record:
        entry["reason"] = record["reason"]
    return entry | {"wall_s": time.perf_counter() - start}
