"""Report sections of a sweep: the 2017 paper's Tables 3-4 (rows × columns of a metric, minimum of each
column bold, maximum underlined), a heat map per metric, and the rational range of the first axis."""

from __future__ import annotations

import numpy as np
import pandas as pd
from markupsafe import Markup
from matplotlib.figure import Figure

from vdstudy.kinds.sweep.analysis import rational_range
from vdstudy.plan import StudyPlan
from vdstudy.report.sections import Results, common_sections, inline_svg
from vdstudy.report.templates import significant


def grid(table: pd.DataFrame, plan: StudyPlan, metric: str) -> pd.DataFrame:
    """The metric over the grid: rows the first axis, columns the second (or one column)."""
    axes = [a.label for a in plan.loaded.study.sweep.axes]
    if len(axes) == 1:
        return table.set_index(axes[0])[[metric]]
    return table.pivot_table(index=axes[0], columns=axes[1], values=metric, sort=False, dropna=False)


def _axis_value(value) -> str:
    return f"{value:g}" if isinstance(value, float | int) else str(value)


def grid_html(frame: pd.DataFrame, caption: str, extremes: bool = True, digits: int = 3) -> Markup:
    """A journal-style table of `digits` significant digits, axis values as given; with `extremes`, per column
    the minimum bold and the maximum underlined (as the paper)."""
    style = (
        frame.style.format(lambda v: significant(v, digits))
        .format_index(_axis_value, axis=0)
        .format_index(_axis_value, axis=1)
    )
    if extremes:
        style = style.highlight_min(axis=0, props="font-weight: bold").highlight_max(
            axis=0, props="text-decoration: underline"
        )
    return Markup(style.set_caption(caption).set_table_attributes('class="data sweep"').to_html())


def difference(ours: pd.DataFrame, paper: pd.DataFrame) -> tuple[pd.DataFrame, dict]:
    """ours − paper on the paper's grid (NaN where either has no value), and its mean and largest absolute value
    and the number of cells compared."""
    aligned = ours.reindex(index=paper.index, columns=paper.columns)
    delta = aligned - paper
    cells = delta.stack().dropna()
    stats = {"cells": int(cells.size), "mean_abs": float(cells.abs().mean()) if cells.size else None}
    stats["max_abs"] = float(cells.abs().max()) if cells.size else None
    return delta, stats


def heat_map(frame: pd.DataFrame, title: str, row_label: str, column_label: str) -> Figure:
    figure = Figure(figsize=(6.5, 4.2), layout="constrained")
    ax = figure.subplots()
    image = ax.imshow(frame.to_numpy(dtype=float), aspect="auto", origin="lower", cmap="viridis")
    ax.set_xticks(np.arange(frame.shape[1]), [f"{c:g}" if isinstance(c, float) else str(c) for c in frame.columns])
    ax.set_yticks(np.arange(frame.shape[0]), [f"{r:g}" for r in frame.index])
    ax.set_xlabel(column_label)
    ax.set_ylabel(row_label)
    figure.colorbar(image, ax=ax, label=title)
    return figure


def sweep_sections(plan: StudyPlan, table: pd.DataFrame, svg) -> dict:
    """Per metric of the study its grid table and heat map; the reference grid and its rational range."""
    settings, study_metrics = plan.loaded.study.sweep, plan.loaded.study.metrics
    axes = settings.axes
    row_label = f"{axes[0].label} [{axes[0].unit}]"
    column_label = f"{axes[1].label} [{axes[1].unit}]" if len(axes) > 1 else ""
    metrics = []
    for k, metric in enumerate(study_metrics):
        frame = grid(table, plan, metric.name)
        caption = f"Table {k + 1}. {metric.name} over {row_label}" + (
            f" (rows) and {column_label} (columns)" if column_label else ""
        )
        metrics.append(
            {
                "name": metric.name,
                "table": grid_html(frame, caption),
                "figure": (
                    svg(heat_map(frame, metric.name, row_label, column_label or metric.name))
                    if frame.notna().to_numpy().any()
                    else None
                ),
            }
        )
    failed = table[table["status"] != "complete"]["case"].tolist()
    reference = None
    if plan.loaded.reference_path is not None:  # a paper's grid of the first metric: rows axis 0, columns axis 1
        paper = pd.read_csv(plan.loaded.reference_path, comment="#", index_col=0)
        paper.columns = [float(c) for c in paper.columns]
        means = paper.mean(axis=1)
        chosen = means[means <= means.min() * (1 + settings.rational_tolerance)]
        label = plan.loaded.study.reference.label
        delta, stats = difference(grid(table, plan, study_metrics[0].name), paper)
        reference = {
            "label": label,
            "table": grid_html(paper, f"{label}: {study_metrics[0].name}, same layout"),
            "difference": grid_html(
                delta, f"Ours − {label}: {study_metrics[0].name}, cell by cell", extremes=False, digits=2
            ),
            "agreement": stats,
            "rational": {
                "best": float(means.idxmin()),
                "low": float(chosen.index.min()),
                "high": float(chosen.index.max()),
            },
        }
    return {
        "metrics": metrics,
        "rational": rational_range(table, plan),
        "failed": failed,
        "axes": axes,
        "reference": reference,
    }


def report_sections(plan: StudyPlan, results: Results) -> dict:
    """A sweep: its grid tables and heat maps (results/<study>/sweep.csv), the rational range, checks."""
    table = pd.read_csv(results.directory / "sweep.csv")
    return {**common_sections(plan, results), "sweep": sweep_sections(plan, table, inline_svg)}
