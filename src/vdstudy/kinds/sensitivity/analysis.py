"""Relative sensitivities of every per-case metric to every parameter (Polach & Hajžman 2008, eq. 5).

S_j = (y(p0 + Δp_j) − y(p0)) / Δp_j · p_j0 / y(p0). A parameter is a scaling of whole characteristics, so
Δp_j / p_j0 is the relative step r and S_j = (y(+r) − y0) / (r · y0); central differences use
(y(+r) − y(−r)) / (2 r · y0). y is any row of metrics.csv: the extremes of every monitored channel in every
window (metrics `min` and `max`, the paper's figures) and the study's own metrics (e.g. K_dv). Values whose
baseline is within `near_zero` of zero (a length; for metrics in other units: exactly zero) are flagged, not
divided.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from vdstudy.analysis.findings import verdict
from vdstudy.kinds.sensitivity import perturbation_name
from vdstudy.metrics.table import read_metrics
from vdstudy.plan import StudyPlan
from vdstudy.units import near_zero_in

COLUMNS = [
    "parameter",
    "metric",
    "channel",
    "window",
    "unit",
    "baseline",
    "perturbed",
    "perturbed_minus",
    "relative_step",
    "scheme",
    "relative_sensitivity",
    "flagged",
    "note",
]
EXTREMES = ("min", "max")  # the metrics of the paper's figures: compression and rebound extremes


def sensitivity_csv(plan: StudyPlan, results: Path) -> pd.DataFrame:
    """sensitivity.csv from the study's metrics.csv."""
    return sensitivities(plan, read_metrics(results))


def sensitivities(plan: StudyPlan, metrics: pd.DataFrame) -> pd.DataFrame:
    """The sensitivity table of a sensitivity study from its metrics table (vdstudy.metrics.table), main step
    first, then the step study's other steps; rows in the baseline's metric order. Values are in each metric's
    unit."""
    settings = plan.loaded.study.sensitivity
    values = metrics.set_index(["case", "metric", "channel", "window"])
    cases = set(values.index.get_level_values("case"))
    if "baseline" not in cases:
        return pd.DataFrame(columns=COLUMNS)  # nothing to compare with; the report lists the failed baseline
    order = values.loc["baseline"].index  # the metrics table's order (before sorting)
    values = values.sort_index()
    baseline = values.loc["baseline"]
    threshold = baseline["unit"].map(lambda unit: near_zero_in(unit, settings.near_zero))
    pairs = [(p, settings.relative_step) for p in settings.parameters]
    if settings.step_study is not None:
        pairs += [(settings.step_study.parameter, s) for s in settings.step_study.steps]
    rows = []
    for parameter, step in dict.fromkeys(pairs):
        needed = [perturbation_name(parameter, step)]
        if settings.scheme == "central":
            needed.append(perturbation_name(parameter, -step))
        missing = [name for name in needed if name not in cases]
        y0 = baseline["value"]
        if missing:  # a failed case: its rows stay, without a value, and say why
            plus = pd.Series(np.nan, index=y0.index)
            minus = plus if len(needed) == 2 else None
        else:
            plus = values.loc[needed[0], "value"]
            minus = values.loc[needed[1], "value"] if len(needed) == 2 else None
        flagged = (y0.abs() < threshold) | (y0 == 0)
        difference = (plus - minus) / 2 if minus is not None else plus - y0
        sensitivity = (difference / (step * y0)).where(~flagged)
        frame = (
            pd.DataFrame(
                {
                    "parameter": parameter,
                    "unit": baseline["unit"],
                    "baseline": y0,
                    "perturbed": plus,
                    "perturbed_minus": minus if minus is not None else np.nan,
                    "relative_step": step,
                    "scheme": settings.scheme,
                    "relative_sensitivity": sensitivity,
                    "flagged": flagged,
                    "note": f"case {', '.join(missing)} did not complete" if missing else "",
                }
            )
            .loc[order]
            .reset_index()
        )
        rows.append(frame)
    return pd.concat(rows, ignore_index=True)[COLUMNS]


def extremes_only(table: pd.DataFrame) -> pd.DataFrame:
    """The rows of the extremes (metrics min and max)."""
    return table[table["metric"].isin(EXTREMES)].reset_index(drop=True)


def main_step(table: pd.DataFrame, plan: StudyPlan) -> pd.DataFrame:
    """The rows of the study's own relative step (without the step study's extra steps)."""
    settings = plan.loaded.study.sensitivity
    return table[
        (table["relative_step"] == settings.relative_step) & table["parameter"].isin(settings.parameters)
    ].reset_index(drop=True)


def mean_absolute(table: pd.DataFrame, parameters, channels=(), extremes=()) -> float:
    """Mean |S| over the selected rows of the extremes (flagged rows excluded)."""
    rows = table[table["parameter"].isin(parameters) & table["metric"].isin(extremes or EXTREMES)]
    if channels:
        rows = rows[rows["channel"].isin(channels)]
    return float(rows["relative_sensitivity"].abs().mean())


def ranking(table: pd.DataFrame, channels=()) -> pd.Series:
    """Parameters by mean |S| over the extremes of the selected channels, largest first."""
    rows = extremes_only(table)
    rows = rows[rows["channel"].isin(channels)] if channels else rows
    return (
        rows.groupby("parameter")["relative_sensitivity"].apply(lambda s: s.abs().mean()).sort_values(ascending=False)
    )


def check_findings(table: pd.DataFrame, findings) -> list[dict]:
    """Each finding of the study with both means and whether it holds for this model."""
    results = []
    for finding in findings:
        larger = mean_absolute(table, finding.larger.parameters, finding.larger.channels, finding.larger.extremes)
        smaller = mean_absolute(table, finding.smaller.parameters, finding.smaller.channels, finding.smaller.extremes)
        results.append(verdict(finding, larger, smaller))
    return results
