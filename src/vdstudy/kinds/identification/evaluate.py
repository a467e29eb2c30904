"""Objective evaluations of an identification stage: cases simulated in a process pool, cached on disk.

An evaluation is one simulated case at one set of factors; its metrics (the extremes and the study's metrics)
are cached under the case's inputs hash (its fingerprint and the vehicle files), so an interrupted or repeated
fit replays what it has done.
"""

from __future__ import annotations

import io
import json
import time
from concurrent.futures import Executor
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np
import pandas as pd

from vdstudy.cases import Case
from vdstudy.files import atomic_write
from vdstudy.kinds.identification.settings import Stage
from vdstudy.kinds.identification.targets import model_values
from vdstudy.plan import StudyPlan, make_plan
from vdstudy.scaling import SIDE_SEPARATOR


class EvaluationError(RuntimeError):
    """A simulation of the fit failed: the fit stops with the factors and the reason."""


@lru_cache(maxsize=4)
def _plan(study_path: str) -> StudyPlan:
    return make_plan(study_path)


def simulate_metrics(study_path: str, case: Case) -> tuple[str, float]:
    """Run one case in a worker process; its metrics table (extremes and the study's metrics) as CSV text and
    the wall time [s] (picklable)."""
    from vdstudy.analysis.extremes import case_extremes
    from vdstudy.metrics.table import case_metrics
    from vdstudy.simulate import run_case

    start = time.perf_counter()
    plan = _plan(study_path)
    try:
        histories, record = run_case(plan, case)
    except (ArithmeticError, RuntimeError) as exc:  # numerical failures (Drake, statics, NaN state)
        raise EvaluationError(f"case with scales {case.scales} failed: {exc}") from None
    metrics = case_metrics(histories, record, plan.loaded.study.metrics, case_extremes(histories, record))
    return metrics.to_csv(index=False), time.perf_counter() - start


def scale_key(parameter) -> str:
    """The case-scales key of a parameter: its group, with the side for a rebound or compression factor."""
    return parameter.group if parameter.part == "whole" else f"{parameter.group}{SIDE_SEPARATOR}{parameter.part}"


@dataclass
class StageEvaluator:
    """Model values of a stage's targets at sets of factors; every new set is one case in the pool."""

    plan: StudyPlan
    stage: Stage
    fixed_scales: dict[str, float]  # factors identified by earlier stages
    targets: pd.DataFrame
    pool: Executor
    workers: int  # of the pool
    cache: Path
    log: list[dict]  # one entry per evaluation: purpose, factors, wall time, whether it was cached

    def case(self, factors: np.ndarray, accuracy: float | None = None) -> Case:
        study = self.plan.loaded.study
        scales = {**self.fixed_scales}
        scales.update({scale_key(p): float(f) for p, f in zip(self.stage.parameters, factors, strict=True)})
        case = Case(
            name=self.stage.name,
            accuracy=accuracy or study.solver.accuracy,
            kinematics=study.kinematics,
            variant=self.stage.variant,
            scales=scales,
        )
        return self.plan.resolved(case)

    def values(self, factor_sets: list[np.ndarray], purpose: str, accuracy: float | None = None) -> list[np.ndarray]:
        """Model values (target units) at each factor set; the uncached ones are simulated in parallel."""
        cases = [self.case(factors, accuracy) for factors in factor_sets]
        files = [self.cache / f"{self.plan.inputs_hash(case)}.metrics.json" for case in cases]
        missing = [(case, file) for case, file in zip(cases, files, strict=True) if not file.is_file()]
        futures = [
            (case, file, self.pool.submit(simulate_metrics, str(self.plan.loaded.path), case)) for case, file in missing
        ]
        for case, file, future in futures:
            metrics, wall = future.result()
            entry = {"case": case.scales, "accuracy": case.accuracy, "metrics": metrics, "wall_s": wall}
            atomic_write(file, lambda p, entry=entry: p.write_text(json.dumps(entry)))
        simulated = {file for _, file in missing}
        out = []
        vehicle = self.plan.loaded.vehicle_for(self.stage.variant)
        for case, file in zip(cases, files, strict=True):
            entry = json.loads(file.read_text())
            self.log.append(
                {"purpose": purpose, "scales": case.scales, "wall_s": entry["wall_s"], "cached": file not in simulated}
            )
            out.append(model_values(self.targets, pd.read_csv(io.StringIO(entry["metrics"])), vehicle))
        return out
