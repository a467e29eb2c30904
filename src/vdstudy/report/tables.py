"""The report's tables: extremes in the paper's layout, agreement with it, accuracy checks, case status."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from vdstudy.plan import StudyPlan

EXTREMES = ("min", "max")


def obstacle_label(k: int) -> str:
    """'1st obst.', '2nd obst.', ... as the papers label obstacle k (1-based)."""
    suffix = "th" if 10 <= k % 100 <= 20 else {1: "st", 2: "nd", 3: "rd"}.get(k % 10, "th")
    return f"{k}{suffix} obst."


def window_key(window: str) -> int | str:
    """Obstacle number k of window 'obstacle_k', else the window's own name (e.g. 'free_oscillation')."""
    suffix = window.removeprefix("obstacle_")
    return int(suffix) if window.startswith("obstacle_") and suffix.isdigit() else window


def window_label(window: str | int) -> str:
    """'1st obst.' for obstacle_1 (or 1), 'free oscillation' for free_oscillation."""
    key = window_key(window) if isinstance(window, str) else window
    return obstacle_label(key) if isinstance(key, int) else key.replace("_", " ")


def output_label(row, labels, unit: bool = True) -> str:
    """A row of metrics.csv (metric, channel, window, unit) as a table shows it: 'min right front, 1st obst.
    [mm]'; `labels` maps channels to their labels; without `unit`, or a ratio ('-'): no unit."""
    channel = labels.get(row["channel"], row["channel"])
    window = window_label(row["window"]) if isinstance(row["window"], str) else ""
    shown = f" [{row['unit']}]" if unit and row["unit"] not in ("-", "") else ""
    return f"{row['metric']} {channel}" + (f", {window}" if window else "") + shown


def paper_layout(extremes: pd.DataFrame, case: str, channels: Sequence[str]) -> pd.DataFrame:
    """One case's extremes (channel units) as the paper lays them out.

    Rows (obstacle k, 'min' | 'max') for the windows obstacle_k, columns the channels.
    """
    rows = extremes[extremes["case"] == case]
    tidy = rows.melt(id_vars=["channel", "window"], value_vars=list(EXTREMES), var_name="value", value_name="number")
    tidy["obstacle"] = tidy["window"].map(window_key)
    table = tidy.pivot(index=["obstacle", "value"], columns="channel", values="number")
    rows_in_order = pd.MultiIndex.from_product([list(dict.fromkeys(tidy["obstacle"])), EXTREMES])
    return table.reindex(index=rows_in_order, columns=list(channels))


def read_reference(path: Path) -> pd.DataFrame:
    """A paper's table of extremes [mm] (obstacle,value,<channel>,..., '#' comments) as paper_layout."""
    return pd.read_csv(path, comment="#").set_index(["obstacle", "value"])


@dataclass(frozen=True)
class Agreement:
    """How our extremes compare with the paper's over the cells both tables have."""

    cells: int
    mean_abs_difference: float  # mm
    max_abs_difference: float  # mm
    sign_differences: int  # cells whose sign differs from the paper's


def agreement(ours: pd.DataFrame, paper: pd.DataFrame) -> Agreement:
    """Compare two paper_layout tables cell by cell (ours − paper) over their common rows and columns."""
    columns = [c for c in ours.columns if c in paper.columns]
    both = pd.DataFrame({"ours": ours[columns].stack(), "paper": paper[columns].stack()}).dropna()
    difference = (both["ours"] - both["paper"]).abs()
    return Agreement(
        cells=len(both),
        mean_abs_difference=float(difference.mean()),
        max_abs_difference=float(difference.max()),
        sign_differences=int((np.sign(both["ours"]) != np.sign(both["paper"])).sum()),
    )


def extremes_table_html(
    ours: pd.DataFrame,
    paper: pd.DataFrame | None,
    headers: Mapping[str, str],
    reference_label: str,
    caption: str,
) -> str:
    """Table 1 as HTML: per channel ours (1 decimal) and, given a reference, the paper's (as given) and ours − paper.

    `headers` maps channel name to its column header (label and unit).
    """
    if len(set(headers.values())) < len(headers):
        raise ValueError(f"channel headers must be unique, got {sorted(headers.values())}")
    parts, formats = {}, {}
    for channel, header in headers.items():
        parts[(header, "ours")] = ours[channel]
        formats[(header, "ours")] = "{:.1f}"
        if paper is not None and channel in paper.columns:
            reference = paper[channel].reindex(ours.index)
            parts[(header, reference_label)] = reference
            parts[(header, f"ours − {reference_label}")] = ours[channel] - reference
            formats[(header, reference_label)] = "{:g}"  # as the reference gives it
            formats[(header, f"ours − {reference_label}")] = _difference
    table = pd.DataFrame(parts)
    table.index = pd.MultiIndex.from_tuples([(window_label(k), value) for k, value in ours.index])
    return (
        table.style.set_uuid("table1")
        .format(formats, na_rep="–")
        .set_caption(caption)
        .set_table_attributes('class="paper-table"')
        .to_html()
    )


@dataclass(frozen=True)
class LargestChange:
    """The largest absolute change of any extreme in one unit, and the cell it is in."""

    size: float  # in `unit`
    unit: str
    cell: str  # "<channel label>, <obstacle>, <min|max>"


# The accuracy check's own numerical error is taken as at most this share of its case's: its accuracy and output
# step are 10× finer, and an error-controlled integrator's error shrinks about in proportion to its accuracy, the
# output sampling's error of an extreme with the step (at a kink) or its square (at a smooth peak). Then
# e ≤ |d| + RATIO · e, so e ≤ |d| / (1 − RATIO) for a difference d of case and check (tests/test_error_bound.py).
CHECK_ERROR_RATIO = 0.1


@dataclass(frozen=True)
class AccuracyCheck:
    """How much the extremes of a case change when it is rerun with one choice changed (`what`); for the accuracy
    check, the largest changes are the bound of the case's numerical error, |d| / (1 − error_ratio)."""

    case: str
    check: str
    what: str  # e.g. "at accuracy 1e-05, output every 0.1 ms", "with exact kinematics"
    largest_changes: list[LargestChange]  # one per channel unit (then per metric); empty without extremes
    error_ratio: float | None = None  # the accuracy check: its error's assumed largest share of the case's


def accuracy_checks(
    plan: StudyPlan, extremes: pd.DataFrame, labels: Mapping[str, str], metrics: pd.DataFrame | None = None
) -> list[AccuracyCheck]:
    """One AccuracyCheck per check case of the plan, comparing it with the case it reruns (the accuracy check:
    the error bound of the case's extremes, and of each of the study's `metrics` (metrics.csv) other than the
    extremes)."""
    checks = []
    for check in plan.cases:
        if check.check_of is None:
            continue
        case = plan.case(check.check_of)
        pair = extremes[extremes["case"] == case.name].merge(
            extremes[extremes["case"] == check.name],
            on=["channel", "window", "unit"],
            suffixes=("", "_check"),
        )
        changes = pd.concat(
            [pair.assign(value=v, change=(pair[v] - pair[f"{v}_check"]).abs()) for v in EXTREMES],
            ignore_index=True,
        )
        ratio = CHECK_ERROR_RATIO if check.check == "accuracy" else None
        factor = 1 / (1 - ratio) if ratio else 1.0
        largest = [
            LargestChange(float(row["change"]) * factor, unit, _cell(row, labels))
            for unit, group in changes.groupby("unit", sort=True)
            for row in [group.loc[group["change"].idxmax()]]
        ]
        if metrics is not None and largest:
            largest += _metric_changes(metrics, case.name, check.name, factor)
        checks.append(AccuracyCheck(case.name, check.name, check.describe_check(), largest, ratio))
    return checks


def _metric_changes(metrics: pd.DataFrame, case: str, check: str, factor: float) -> list[LargestChange]:
    """Per metric of metrics.csv besides the extremes: its largest change between `case` and `check` × factor."""
    own = metrics[~metrics["metric"].isin(EXTREMES)]
    pair = own[own["case"] == case].merge(
        own[own["case"] == check], on=["metric", "channel", "window", "unit"], suffixes=("", "_check")
    )
    pair = pair.assign(change=(pair["value"] - pair["value_check"]).abs())
    return [
        LargestChange(
            float(row["change"]) * factor, "" if row["unit"] == "-" else row["unit"], f"{name}, {row['window']}"
        )
        for name, group in pair.groupby("metric", sort=False)
        for row in [group.loc[group["change"].idxmax()]]
    ]


def _cell(row: pd.Series, labels: Mapping[str, str]) -> str:
    return f"{labels[row['channel']]}, {window_label(row['window'])}, {row['value']}"


def case_status(plan: StudyPlan, records: Mapping[str, dict | None]) -> list[dict[str, str]]:
    """One display row per planned case: status, accuracy, solver statistics (times in s), failure reason."""
    rows = []
    for case in plan.cases:
        record = records[case.name] or {"status": "missing", "reason": "no record was written for this case"}
        stats = record.get("statistics", {})
        rows.append(
            {
                "case": case.name,
                "status": record["status"],
                "accuracy": f"{case.accuracy:.0e}",
                "steps": _number(stats.get("steps"), "{:d}"),
                "derivative_evaluations": _number(stats.get("derivative_evaluations"), "{:d}"),
                "wall_s": _number(stats.get("case_wall_s"), "{:.1f}"),
                "cpu_s": _number(stats.get("case_cpu_s"), "{:.1f}"),
                "reason": record.get("reason", ""),
            }
        )
    return rows


def _difference(value: float) -> str:
    """ours − paper with its sign, 1 decimal; a difference that rounds to zero is 0.0, never -0.0 or +0.0."""
    rounded = round(value, 1) + 0.0
    return f"{rounded:+.1f}" if rounded else "0.0"


def _number(value: float | int | None, spec: str) -> str:
    return "–" if value is None else spec.format(value)
