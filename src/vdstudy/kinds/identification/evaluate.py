"""Objective evaluations of an identification stage: cases simulated in a process pool, cached on disk.

An evaluation is one simulated case at one set of factors; its metrics (the extremes and the study's metrics)
are cached under the case's inputs hash (its fingerprint and the vehicle files), so an interrupted or repeated
fit replays what it has done.
"""

from __future__ import annotations

import io
import json
from concurrent.futures import Executor
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from vdstudy import case_metrics
from vdstudy.cases import Case
from vdstudy.files import atomic_write
from vdstudy.kinds.identification.settings import Stage
from vdstudy.kinds.identification.targets import model_values
from vdstudy.plan import StudyPlan
from vdstudy.scaling import SIDE_SEPARATOR


class EvaluationError(RuntimeError):
    """A simulation of the fit failed: the fit stops with the factors and the reason."""


def simulate_metrics(study_path: str, case: Case) -> tuple[str, float]:
    """Run one case in a worker process; its metrics table (extremes and the study's metrics) as CSV text and
    the wall time [s] (picklable). A failed simulation stops the fit (EvaluationError)."""
    entry = case_metrics.simulate_metrics(study_path, case)
    if entry["status"] == "failed":
        raise EvaluationError(f"case with scales {case.scales} failed: {entry['reason']}")
    return entry["metrics"], entry["wall_s"]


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
