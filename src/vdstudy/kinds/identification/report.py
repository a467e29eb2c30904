"""Report sections of an identification study: estimates, correlations, residuals before and after, history."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd
from matplotlib.figure import Figure
from matplotlib.ticker import MaxNLocator

from vdstudy.plan import StudyPlan
from vdstudy.report.sections import Results, inline_svg
from vdstudy.scaling import group_rate

NAMES = dict.fromkeys(("stage", "parameter", "other", "target", "column", "channel", "window"), str)  # never numbers


def read_identification(directory: Path) -> dict[str, pd.DataFrame | dict]:
    """The tables and the summary the identify job wrote into `directory`."""
    tables = {
        name: pd.read_csv(directory / f"identification{suffix}.csv", dtype=NAMES)
        for name, suffix in (
            ("parameters", ""),
            ("targets", "_targets"),
            ("history", "_history"),
            ("correlation", "_correlation"),
        )
    }
    return {**tables, "summary": json.loads((directory / "identification.json").read_text())}


def identification_sections(plan: StudyPlan, directory: Path, inline_svg) -> dict:
    """Per stage: its parameters, correlation, agreement per target set, target rows and convergence figure."""
    results = read_identification(directory)
    settings = plan.loaded.study.identification
    stages = []
    completed = {summary["stage"]: summary for summary in results["summary"]["stages"]}
    for stage in [s for s in settings.stages if s.name in completed]:
        summary = completed[stage.name]
        parameters = results["parameters"][results["parameters"]["stage"] == stage.name]
        targets = results["targets"][results["targets"]["stage"] == stage.name]
        history = results["history"][results["history"]["stage"] == stage.name]
        correlation = results["correlation"][results["correlation"]["stage"] == stage.name]
        rows = parameters.to_dict("records")
        for row, parameter in zip(rows, stage.parameters, strict=True):
            row["rate"] = identified_rate(plan.loaded.vehicle_for(stage.variant), parameter, row["identified"])
        stages.append(
            {
                "stage": stage,
                "summary": summary,
                "parameters": rows,
                "correlation": correlation.pivot(index="parameter", columns="other", values="correlation")
                .loc[parameters["parameter"], parameters["parameter"]]
                .reset_index()
                .to_dict("records"),
                "names": list(parameters["parameter"]),
                "agreement": agreement_by_set(targets),
                "targets": targets.to_dict("records"),
                "accuracy_change": float((targets["identified_tight"] - targets["identified"]).abs().max()),
                "unit": targets["unit"].iloc[0] if targets["unit"].nunique() == 1 else "",
                "figure": inline_svg(convergence_figure(history, stage.name)),
                "targets_figure": inline_svg(targets_figure(targets, stage.name)),
            }
        )
    return {
        "settings": settings,
        "status": results["summary"]["status"],
        "reason": results["summary"].get("reason", ""),
        "stage_status": results["summary"]["stage_status"],
        "stages": stages,
        "workers": results["summary"]["workers"],
        "confidence": results["summary"]["confidence"],
        "staged_table": staged_table(plan, results["targets"]),
    }


RATE_UNITS = {"Spring": "kN/m", "Damper": "kN s/m", "TorsionalSpring": "kN m/rad", "TorsionalDamper": "kN m s/rad"}


def identified_rate(vehicle, parameter, factor: float) -> str:
    """The identified rate of a parameter group of linear laws of one common rate, e.g. '3190 kN/m'; else ''."""
    if parameter.part != "whole":
        return ""
    try:
        rate = group_rate(vehicle, parameter.group)
    except ValueError:  # not linear laws of one common rate
        return ""
    member = next(g for g in vehicle.parameter_groups if g.name == parameter.group).members[0]
    unit = RATE_UNITS[type(getattr(vehicle.element(member.element), member.law)).__name__.removesuffix("Linear")]
    return f"{rate * factor / 1e3:.4g} {unit} (from {rate / 1e3:.4g})"


def agreement_by_set(targets: pd.DataFrame) -> list[dict]:
    """Mean |model − measured| at the initial and the identified factors, per target set and over all targets."""
    rows = []
    for name, part in [*targets.groupby("set", sort=False), ("all", targets)]:
        rows.append(
            {
                "set": name,
                "targets": len(part),
                "initial": part["difference_initial"].abs().mean(),
                "identified": part["difference_identified"].abs().mean(),
                "initial_relative": (part["difference_initial"] / part["measured"]).abs().mean() * 100,
                "identified_relative": (part["difference_identified"] / part["measured"]).abs().mean() * 100,
            }
        )
    return rows


def staged_table(plan: StudyPlan, targets: pd.DataFrame) -> dict | None:
    """Stages whose targets are table columns, in that table's layout (e.g. Table 1 of the 2017 paper): per stage
    the measured row and the identified model's row, and the discrepancy [%] of every column."""
    done = set(targets["stage"])
    stages = [s for s in plan.loaded.study.identification.stages if s.targets.layout == "columns" and s.name in done]
    if not stages:
        return None
    specs = [c for s in stages for c in s.targets.columns]
    columns = list(dict.fromkeys(c.column for c in specs))
    loads = {c.column: c.load for c in specs if c.load is not None}
    headings = {c.column: f"{c.label or c.column} [{c.unit}]" for c in [*specs, *loads.values()]}
    rows = []
    for stage in stages:
        mine = targets[targets["stage"] == stage.name].set_index("column")
        source = pd.read_csv(plan.loaded.path.parent / stage.targets.file, comment="#")
        for key, value in stage.targets.rows.items():
            source = source[source[key].astype(str) == str(value)]
        load_values = {load.column: float(source[load.column].iloc[0]) for load in loads.values()}
        for what, field in (("measured", "measured"), ("model", "identified")):
            rows.append(
                {
                    "stage": stage.name,
                    "source": what,
                    "values": [mine.loc[c, field] if c in mine.index else np.nan for c in columns],
                    "loads": load_values,
                }
            )
        rows.append(
            {
                "stage": stage.name,
                "source": "discrepancy [%]",
                "values": [
                    100 * (mine.loc[c, "identified"] / mine.loc[c, "measured"] - 1) if c in mine.index else np.nan
                    for c in columns
                ],
                "loads": {},
            }
        )
    return {
        "columns": columns,
        "headings": headings,
        "load_columns": list(dict.fromkeys(load.column for load in loads.values())),
        "rows": rows,
        "sets": {c: targets.loc[targets["column"] == c, "set"].iloc[0] for c in columns},
        "derived": next((s.targets.validate_on.derived for s in stages if s.targets.validate_on), None),
    }


def convergence_figure(history: pd.DataFrame, stage: str) -> Figure:
    """Cost ½Σr² per point evaluation (log scale, with the best so far) above each factor's path."""
    figure = Figure(figsize=(7.0, 3.6), layout="constrained")
    cost_axes, factor_axes = figure.subplots(2, 1, sharex=True)
    first = history.drop_duplicates("evaluation")
    cost_axes.semilogy(first["evaluation"], first["cost"], "o-", color="black", linewidth=0.8, label="cost")
    cost_axes.semilogy(first["evaluation"], first["best_cost"], color="0.5", linestyle="--", label="best so far")
    cost_axes.set_ylabel("½ Σ r²")
    cost_axes.legend(fontsize="small", frameon=False)
    cost_axes.set_title(f"stage {stage}", loc="left", fontsize="medium")
    for (name, part), marker in zip(history.groupby("parameter", sort=False), "osd^v<>", strict=False):
        factor_axes.plot(part["evaluation"], part["factor"], marker=marker, linewidth=0.8, label=name)
    factor_axes.set_ylabel("factor")
    factor_axes.xaxis.set_major_locator(MaxNLocator(integer=True))
    factor_axes.set_xlabel("objective evaluation")
    factor_axes.legend(fontsize="small", frameon=False)
    for ax in (cost_axes, factor_axes):
        ax.grid(True, linewidth=0.3, color="0.8")
    return figure


def targets_figure(targets: pd.DataFrame, stage: str) -> Figure:
    """Every target: measured, and the model at the initial and the identified factors, fitted ones first; in
    the targets' unit, or as the relative difference [%] when the units differ."""
    ordered = pd.concat([targets[targets["set"] == "fit"], targets[targets["set"] != "fit"]])
    x = np.arange(len(ordered))
    figure = Figure(figsize=(7.0, 3.2), layout="constrained")
    ax = figure.subplots()
    styles = {"initial": {"markerfacecolor": "none", "color": "0.4"}, "identified": {"color": "tab:blue"}}
    if ordered["unit"].nunique() == 1:
        ax.plot(x, ordered["measured"], "s", color="black", label="measured")
        for column, style in styles.items():
            ax.plot(x, ordered[column], "o", label=column, **style)
        ax.set_ylabel(f"value [{ordered['unit'].iloc[0]}]")
    else:
        for column, style in styles.items():
            ax.plot(x, 100 * (ordered[column] / ordered["measured"] - 1), "o", label=column, **style)
        ax.axhline(0.0, color="black", linewidth=0.8, label="measured")
        ax.set_ylabel("model / measured − 1 [%]")
    fitted = int((ordered["set"] == "fit").sum())
    if fitted < len(ordered):
        label = "held out" if (ordered["set"] == "validate").any() else "derived from the fitted"
        ax.axvspan(fitted - 0.5, len(ordered) - 0.5, color="0.92", label=label)
    ax.set_xticks(x, ordered["target"].str.replace("obstacle_", "obstacle ").str.replace(".", " "), rotation=90)
    ax.tick_params(axis="x", labelsize="x-small")
    ax.set_title(f"stage {stage}", loc="left", fontsize="medium")
    ax.grid(True, axis="y", linewidth=0.3, color="0.8")
    figure.legend(*ax.get_legend_handles_labels(), loc="outside upper right", ncols=4, fontsize="small", frameon=False)
    return figure


def report_sections(plan: StudyPlan, results: Results) -> dict:
    """An identification study: estimates, correlations, residuals, history (results/<study>/identification*)."""
    return {
        "reference": plan.loaded.study.reference,
        "identification": identification_sections(plan, results.directory, inline_svg),
    }
