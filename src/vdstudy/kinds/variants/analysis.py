"""A variants study against its reference (measured) table: every extreme of every variant beside the reference.

The reference table has the layout obstacle,value,<channel>,... (value min or max) in the channels' unit;
obstacle k is the window obstacle_k.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from vdstudy.analysis.extremes import read_extremes
from vdstudy.analysis.findings import verdict
from vdstudy.extremes_table import read_extremes_table
from vdstudy.plan import StudyPlan

COLUMNS = ["source", "channel", "window", "extreme", "unit", "value", "measured", "difference"]
EXTREMES = ("min", "max")


def comparison_csv(plan: StudyPlan, results: Path) -> pd.DataFrame:
    """comparison.csv from the study's extremes.csv."""
    return comparison(plan, read_extremes(results))


def comparison(plan: StudyPlan, extremes: pd.DataFrame) -> pd.DataFrame:
    """comparison.csv: one row per variant, channel, window and extreme; measured and difference NaN without one."""
    variants = [c.name for c in plan.cases if c.check is None]
    ours = extremes[extremes["case"].isin(variants)].melt(
        id_vars=["case", "channel", "window", "unit"], value_vars=list(EXTREMES), var_name="extreme", value_name="value"
    )
    ours = ours.rename(columns={"case": "source"})
    if plan.loaded.reference_path is not None:
        ours = ours.merge(
            read_extremes_table(plan.loaded.reference_path), on=["channel", "window", "extreme"], how="left"
        )
    else:
        ours["measured"] = np.nan
    ours["difference"] = ours["value"] - ours["measured"]
    ours["source"] = pd.Categorical(ours["source"], categories=variants, ordered=True)
    ours["window_order"] = ours["window"].map({w.name: k for k, w in enumerate(plan.windows)})
    ours = ours.sort_values(["source", "window_order"], kind="stable")  # min before max, channels in study order
    ours["source"] = ours["source"].astype(str)
    return ours.reset_index(drop=True)[COLUMNS]


def mean_absolute_differences(table: pd.DataFrame, groups: dict[str, list[str]]) -> pd.DataFrame:
    """Per variant: mean |difference| [mm] over all cells, compression, rebound and each channel group."""
    rows = []
    for source, part in table.dropna(subset=["measured"]).groupby("source", sort=False):
        row = {"source": source, "all": part["difference"].abs().mean(), "cells": len(part)}
        for extreme, name in (("min", "compression"), ("max", "rebound")):
            row[name] = part[part["extreme"] == extreme]["difference"].abs().mean()
        for name, channels in groups.items():
            row[name] = part[part["channel"].isin(channels)]["difference"].abs().mean()
        rows.append(row)
    return pd.DataFrame(rows)


def _select(table: pd.DataFrame, selection) -> pd.DataFrame:
    rows = table
    if selection.variants:
        rows = rows[rows["source"].isin(selection.variants)]
    if selection.channels:
        rows = rows[rows["channel"].isin(selection.channels)]
    if selection.extremes:
        rows = rows[rows["extreme"].isin(selection.extremes)]
    return rows


METRICS = {
    "mean_absolute_extreme": lambda rows: rows["value"].abs().mean(),
    "mean_absolute_difference": lambda rows: rows["difference"].abs().mean(),
}


def check_variant_findings(table: pd.DataFrame, findings) -> list[dict]:
    """Each finding with both sides' metric [mm] and whether it holds for this model."""
    results = []
    for finding in findings:
        metric = METRICS[finding.metric]
        larger, smaller = (float(metric(_select(table, getattr(finding, side)))) for side in ("larger", "smaller"))
        results.append({**verdict(finding, larger, smaller), "metric": finding.metric})
    return results
