"""Report sections of an optimization study: the problem, the baseline beside the best designs, the Pareto front,
the convergence, and the characteristics of the chosen design beside the baseline's."""

from __future__ import annotations

import json

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from vdstudy.excitations import excitation_module
from vdstudy.factors import nominal_value
from vdstudy.loading import load_study
from vdstudy.plan import StudyPlan
from vdstudy.report.sections import Results, inline_svg
from vdstudy.scaling import group_members, scaled_vehicle

SAMPLER_WORDS = {
    "tpe": "Optuna's Tree-structured Parzen Estimator (multivariate, constant liar for the parallel trials of a batch)",
    "nsga2": "Optuna's NSGA-II",
    "random": "uniform random sampling",
}
LAW_AXES = {"damping": ("velocity [m/s]", 1.0), "stiffness": ("deflection [mm]", 1e3)}  # label, SI → shown


def read_optimization(directory) -> tuple[pd.DataFrame, dict]:
    table = pd.read_csv(directory / "optimization_trials.csv", keep_default_na=False, na_values=[""])
    return table, json.loads((directory / "optimization.json").read_text())


def chosen_trial(table: pd.DataFrame, summary: dict, settings) -> int | None:
    """The design the report draws: one objective's best; of several, the Pareto design nearest the utopia point
    once each objective is scaled to 0 … 1 over the front (a compromise, not an extreme of the front)."""
    if not summary["best"]:
        return None
    if len(settings.objectives) == 1:
        return summary["best"][settings.objectives[0].name]
    front = table[table["pareto"]]
    scaled = []
    for objective in settings.objectives:
        values = front[objective.name].to_numpy(dtype=float)
        values = values if objective.direction == "minimize" else -values
        span = values.max() - values.min()
        scaled.append((values - values.min()) / span if span > 0 else np.zeros_like(values))
    return int(front["trial"].iloc[int(np.argmin(np.hypot.reduce(np.array(scaled), axis=0)))])


def comparison_rows(table: pd.DataFrame, summary: dict, settings, columns: dict[str, int]) -> list[dict]:
    """Rows (variables, objectives, constraints with margins) × columns: the baseline, then each named trial."""
    baseline = summary["baseline"]
    by_trial = table.set_index("trial")
    rows = []
    for v in settings.variables:
        unit = v.unit or "factor"
        values = [baseline["design"][v.label], *(by_trial.loc[t, v.label] for t in columns.values())]
        rows.append({"what": "variable", "name": v.label, "unit": unit, "values": values})
    for c in (*settings.objectives, *settings.constraints):
        base = baseline.get("values", {}).get(c.name, np.nan)
        values = [base, *(by_trial.loc[t, c.name] for t in columns.values())]
        row = {"what": "objective" if c in settings.objectives else "constraint", "name": c.name}
        row |= {"unit": summary["units"].get(c.name, ""), "values": values}
        if row["what"] == "constraint":
            k = list(settings.constraints).index(c)
            side = "≤" if c.side == "at_most" else "≥"
            row["name"] = f"{c.name} ({side} {summary['limits'].get(c.name, np.nan):g})"
            base_margin = -baseline["violations"][k] if "violations" in baseline else np.nan
            row["margins"] = [base_margin, *(by_trial.loc[t, f"{c.name} margin"] for t in columns.values())]
        rows.append(row)
    return rows


def pareto_figure(table: pd.DataFrame, summary: dict, settings, chosen: int | None) -> Figure:
    """The first two objectives of every complete trial (feasible, infeasible), the Pareto front, the baseline."""
    a, b = settings.objectives[0].name, settings.objectives[1].name
    complete = table[table["state"] == "complete"]
    figure = Figure(figsize=(6.4, 4.2), layout="constrained")
    ax = figure.subplots()
    infeasible = complete[~complete["feasible"]]
    feasible = complete[complete["feasible"]]
    ax.plot(infeasible[a], infeasible[b], "x", color="0.6", label="infeasible trial")
    ax.plot(feasible[a], feasible[b], "o", color="tab:blue", markersize=4, label="feasible trial")
    front = feasible[feasible["pareto"]].sort_values(a)
    ax.plot(front[a], front[b], "o-", color="tab:red", markersize=6, label="Pareto front")
    base = summary["baseline"].get("values")
    if base:
        ax.plot(base[a], base[b], "*", color="black", markersize=12, label="baseline")
    if chosen is not None:
        row = table.set_index("trial").loc[chosen]
        ax.plot(row[a], row[b], "s", markerfacecolor="none", color="tab:green", markersize=12, label="chosen")
    ax.set_xlabel(f"{a} [{summary['units'].get(a, '')}]")
    ax.set_ylabel(f"{b} [{summary['units'].get(b, '')}]")
    ax.grid(True, linewidth=0.3, color="0.8")
    ax.legend(fontsize="small", frameon=False)
    return figure


def convergence_figure(table: pd.DataFrame, settings) -> Figure:
    """Per objective: its value at every feasible trial and the best feasible value so far, against the trial."""
    figure = Figure(figsize=(7.0, 2.4 * len(settings.objectives) + 0.3), layout="constrained")
    axes = np.atleast_1d(figure.subplots(len(settings.objectives), 1, squeeze=False)).ravel()
    for ax, objective in zip(axes, settings.objectives, strict=True):
        values = table[objective.name].where(table["feasible"]).to_numpy(dtype=float)
        sign = 1.0 if objective.direction == "minimize" else -1.0
        best = sign * np.fmin.accumulate(np.where(np.isfinite(values), sign * values, np.inf))
        ax.plot(table["trial"], values, "o", markersize=3, color="tab:blue", label="feasible trial")
        ax.step(table["trial"], np.where(np.isfinite(best), best, np.nan), where="post", color="tab:red", label="best")
        ax.set_ylabel(objective.name, fontsize="small")
        ax.grid(True, linewidth=0.3, color="0.8")
    axes[0].legend(fontsize="small", frameon=False)
    axes[-1].set_xlabel("trial")
    return figure


def characteristics_figure(plan: StudyPlan, design: dict[str, float]) -> Figure:
    """The first law of every variable's group, at the baseline and at `design` (the variables' values)."""
    settings = plan.loaded.study.optimization
    vehicle = plan.loaded.vehicle
    scales = {v.label: design[v.label] / nominal_value(v, vehicle) for v in settings.variables}
    chosen = scaled_vehicle(vehicle, scales)
    groups = list(dict.fromkeys(v.group for v in settings.variables))
    columns = min(len(groups), 2)
    rows = -(-len(groups) // columns)
    figure = Figure(figsize=(7.0, 2.8 * rows + 0.3), layout="constrained")
    axes = np.atleast_1d(figure.subplots(rows, columns, squeeze=False)).ravel()
    for ax, group in zip(axes, groups, strict=False):
        member = next(g for g in vehicle.parameter_groups if g.name == group).members[0]
        label, scale = LAW_AXES.get(member.law, ("argument [SI]", 1.0))
        for which, model, style in (("baseline", vehicle, "--"), ("chosen", chosen, "-")):
            x, force = dict(group_members(model, group))[member.element].as_table()
            ax.plot(np.asarray(x) * scale, np.asarray(force) / 1e3, style, label=which)
        ax.set_title(f"{group}: {member.element}", loc="left", fontsize="small")
        ax.set_xlabel(label, fontsize="small")
        ax.set_ylabel("force [kN]", fontsize="small")
        ax.grid(True, linewidth=0.3, color="0.8")
    for ax in axes[len(groups) :]:
        ax.set_visible(False)
    axes[0].legend(fontsize="small", frameon=False)
    return figure


def _excitation_words(excitation) -> str:
    words = excitation_module(excitation).describe(excitation)
    if not words and excitation.kind == "obstacle_track":
        words = f"obstacle track, {len(excitation.obstacles)} obstacles, run-out {excitation.run_out:g} m"
    return words


def scenario_facts(plan: StudyPlan) -> tuple[list[dict], list[dict]]:
    """(per scenario: its study file, speed [km/h], weight; per study file, once however many scenarios share it:
    its variant, excitation in words and solver)."""
    scenarios, studies = [], {}
    for scenario in plan.loaded.study.optimization.scenarios:
        study = studies.get(scenario.study) or load_study(plan.loaded.path.parent / scenario.study).study
        studies[scenario.study] = study
        speed = scenario.speed or study.speed
        scenarios.append({"scenario": scenario, "speed_km_per_h": speed * 3.6 if speed else None})
    files = [
        {
            "file": file,
            "variant": study.variant,
            "excitation": _excitation_words(study.excitation),
            "solver": study.solver.model_dump(),
        }
        for file, study in studies.items()
    ]
    return scenarios, files


def optimization_sections(plan: StudyPlan, results: Results) -> dict:
    settings = plan.loaded.study.optimization
    table, summary = read_optimization(results.directory)
    chosen = chosen_trial(table, summary, settings)
    columns = {f"best {name}": trial for name, trial in summary["best"].items()}
    if chosen is not None and chosen not in columns.values():
        columns["chosen (compromise)"] = chosen
    pareto = table[table["pareto"]].sort_values(settings.objectives[0].name)
    sections = {
        "settings": settings,
        "summary": summary,
        "sampler": SAMPLER_WORDS[settings.sampler],
        "columns": list(columns),
        "comparison": comparison_rows(table, summary, settings, columns) if columns else [],
        "pareto": pareto.to_dict("records") if len(settings.objectives) > 1 else [],
        "failed": table[table["state"] == "failed"][["trial", "reason"]].to_dict("records"),
        "trials": table.to_dict("records"),
        **dict(zip(("scenarios", "scenario_studies"), scenario_facts(plan), strict=True)),
        "chosen": chosen,
        "pareto_figure": None,
        "convergence_figure": inline_svg(convergence_figure(table, settings)) if summary["best"] else None,
        "characteristics_figure": None,
    }
    if len(settings.objectives) > 1 and (table["state"] == "complete").any():
        sections["pareto_figure"] = inline_svg(pareto_figure(table, summary, settings, chosen))
    if chosen is not None:
        design = table.set_index("trial").loc[chosen, [v.label for v in settings.variables]].to_dict()
        sections["characteristics_figure"] = inline_svg(characteristics_figure(plan, design))
    return sections


def report_sections(plan: StudyPlan, results: Results) -> dict:
    """An optimization study (results/<study>/optimization*)."""
    return {"reference": plan.loaded.study.reference, "optimization": optimization_sections(plan, results)}
