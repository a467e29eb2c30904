"""A full-factorial sweep: one row per case with its axis values and metrics (sweep.csv).

dynamic_coefficient: max over the metric's channels and the window of |F(t) − F_static| / |F_static|, with
F_static the value at t = 0 (every run starts from the static equilibrium on a level track). With wheel-rail
forces this is the coefficient of vertical dynamics K_dv of the CIS wagon norms (dynamic increment of the
vertical wheel force over the static one; "Нормы для расчета и проектирования вагонов железных дорог МПС
колеи 1520 мм", 1996).
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd

from vdstudy.kinds.sweep import axis_values
from vdstudy.plan import StudyPlan


def dynamic_coefficient(histories: pd.DataFrame, channels, start: float) -> float:
    """max over channels and t ≥ start of |F(t) − F(0)| / |F(0)|."""
    inside = histories["time_s"].to_numpy() >= start
    values = []
    for channel in channels:
        series = histories[channel].to_numpy()
        values.append(np.max(np.abs(series[inside] - series[0])) / abs(series[0]))
    return float(max(values))


def sweep_table(plan: StudyPlan, results: Path) -> pd.DataFrame:
    """sweep.csv of a sweep study from its cases' time histories (results/<study>/cases)."""
    settings = plan.loaded.study.sweep
    shown = [[v for _, v, _ in axis_values(axis, plan.loaded)] for axis in settings.axes]
    main = [c for c in plan.cases if c.check is None]
    rows = []
    for index, case in enumerate(main):
        point = np.unravel_index(index, [len(values) for values in shown])
        row = {"case": case.name, **{a.label: shown[k][point[k]] for k, a in enumerate(settings.axes)}}
        record = json.loads((results / "cases" / f"{case.name}.json").read_text())
        row["status"] = record["status"]
        if record["status"] == "complete":
            histories = pd.read_parquet(results / "cases" / f"{case.name}.parquet")
            start = record["windows"][0]["start"]
            for metric in settings.metrics:
                row[metric.name] = dynamic_coefficient(histories, metric.channels, start)
        rows.append(row)
    return pd.DataFrame(rows)


def rational_range(table: pd.DataFrame, plan: StudyPlan) -> dict | None:
    """The first axis' values whose metric, averaged over the other axis, is within the tolerance of the best."""
    settings = plan.loaded.study.sweep
    if settings.rational is None:
        return None
    axis = settings.axes[0].label
    means = table.groupby(axis, sort=False)[settings.rational].mean()
    best = means.min()
    chosen = means[means <= best * (1 + settings.rational_tolerance)]
    return {
        "axis": axis,
        "metric": settings.rational,
        "best": float(means.idxmin()),
        "low": float(chosen.index.min()),
        "high": float(chosen.index.max()),
        "tolerance": settings.rational_tolerance,
    }
