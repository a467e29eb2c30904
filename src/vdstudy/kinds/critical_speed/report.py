"""Report sections of a critical-speed study: the critical speeds, the least-damped mode over speed, the free
runs against the eigenvalues."""

from __future__ import annotations

from collections.abc import Callable

import pandas as pd
from matplotlib.figure import Figure

from vdstudy.cases import variant_speed_name
from vdstudy.plan import StudyPlan
from vdstudy.report.figures import QUANTITY
from vdstudy.report.sections import Results, common_sections, inline_svg


def stability_figure(curves: pd.DataFrame, table: pd.DataFrame) -> Figure:
    """Damping ratio of the least-damped oscillatory mode against speed, one line per variant, the critical
    speeds marked."""
    figure = Figure(figsize=(7.0, 3.2), layout="constrained")
    ax = figure.subplots()
    for k, (variant, part) in enumerate(curves.groupby("variant", sort=False)):
        ax.plot(part["speed_kmh"], 100 * part["damping_ratio"], color=f"C{k}", linewidth=1.0, label=variant)
        critical = table.loc[table["variant"] == variant, "critical_speed_kmh"]
        if len(critical) and critical.notna().all():
            ax.axvline(float(critical.iloc[0]), color=f"C{k}", linewidth=0.6, linestyle="--")
    ax.axhline(0.0, color="black", linewidth=0.5)
    ax.set_xlabel("speed [km/h]")
    ax.set_ylabel("damping ratio of the\nleast-damped mode [%]")
    ax.grid(True, linewidth=0.3, color="0.85")
    ax.legend(fontsize="small", frameon=False, title="variant")
    return figure


def free_run_figure(plan: StudyPlan, histories: Callable[[str], pd.DataFrame], completed) -> Figure:
    """The judged channel of every free run: one subplot per variant, one line per speed."""
    settings = plan.loaded.study.critical_speed
    channel = plan.loaded.vehicle.channel(settings.channel)
    figure = Figure(figsize=(7.0, 1.9 * len(settings.variants) + 0.6), layout="constrained")
    axes = figure.subplots(len(settings.variants), 1, squeeze=False)[:, 0]
    for ax, variant in zip(axes, settings.variants, strict=True):
        for k, speed in enumerate(settings.speeds):
            case = variant_speed_name(variant, speed)
            if completed(case):
                frame = histories(case)
                ax.plot(
                    frame["time_s"], frame[channel.name], linewidth=0.8, color=f"C{k}", label=f"{speed * 3.6:g} km/h"
                )
        ax.set_title(variant, loc="left", fontsize="medium")
        ax.set_ylabel(f"{QUANTITY[channel.kind]} [{channel.unit}]")
        ax.grid(True, linewidth=0.3, color="0.85")
    axes[-1].set_xlabel("time [s]")
    handles, labels = axes[0].get_legend_handles_labels()
    figure.legend(handles, labels, loc="outside upper right", ncols=len(labels) or 1, fontsize="small", frameon=False)
    return figure


def report_sections(plan: StudyPlan, results: Results) -> dict:
    """A critical-speed study: critical_speed.csv, stability.csv and free_runs.csv of results/<study>/."""
    table = pd.read_csv(results.directory / "critical_speed.csv").fillna({"note": ""})
    curves = pd.read_csv(results.directory / "stability.csv")
    runs = pd.read_csv(results.directory / "free_runs.csv").fillna({"note": ""})
    return {
        **common_sections(plan, results),
        "critical": {
            "settings": plan.loaded.study.critical_speed,
            "channel": plan.loaded.vehicle.channel(plan.loaded.study.critical_speed.channel),
            "rows": table.to_dict("records"),
            "runs": runs.to_dict("records"),
            "stability": inline_svg(stability_figure(curves, table)),
            "free_runs": inline_svg(free_run_figure(plan, results.histories, results.completed)),
        },
    }
