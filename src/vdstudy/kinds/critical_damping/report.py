"""Report sections of a critical-damping study: the 2017 paper's Table 2 layout and free-decay oscillograms."""

from __future__ import annotations

from collections.abc import Callable

import pandas as pd
from matplotlib.figure import Figure

from vdstudy.kinds.critical_damping import case_name
from vdstudy.plan import StudyPlan
from vdstudy.report.figures import QUANTITY
from vdstudy.report.sections import Results, common_sections, inline_svg
from vdstudy.scaling import total_damping


def table2_rows(table: pd.DataFrame, reference: pd.DataFrame | None) -> list[dict]:
    """Per loading and mode: both methods' critical total damping [kN s/m], the recommended range, the paper's,
    and the warning if the methods disagree."""
    rows = []
    for (loading, mode), part in table.groupby(["loading", "mode"], sort=False):
        methods = part.set_index("method")
        warning = next((w for w in part["warning"].fillna("") if w), "")  # the same on both methods' rows
        row = {"loading": loading, "mode": mode, "methods": methods.to_dict("index"), "paper": None, "warning": warning}
        if reference is not None:
            match = reference[(reference["loading"] == loading) & (reference["mode"] == mode)]
            row["paper"] = match.iloc[0].to_dict() if len(match) else None
        rows.append(row)
    return rows


def oscillograms(plan: StudyPlan, histories: Callable[[str], pd.DataFrame], completed) -> Figure:
    """Free decays of each mode's channel for every damping scale: one subplot per loading and mode."""
    settings = plan.loaded.study.critical_damping
    pairs = [(loading, mode) for loading in settings.loadings for mode in settings.modes]
    figure = Figure(figsize=(7.0, 1.9 * len(pairs) + 0.6), layout="constrained")
    axes = figure.subplots(len(pairs), 1, squeeze=False)[:, 0]
    for ax, (loading, mode) in zip(axes, pairs, strict=True):
        channel = plan.loaded.vehicle.channel(mode.channel)
        for k, scale in enumerate(settings.scales):
            case = case_name(loading, mode.name, scale)
            if completed(case):
                frame = histories(case)
                ax.plot(frame["time_s"], frame[channel.name], linewidth=0.8, color=f"C{k % 10}", label=f"× {scale:g}")
        ax.axhline(0.0, color="black", linewidth=0.5)
        ax.set_title(f"{loading}, mode {mode.name}", loc="left", fontsize="medium")
        ax.set_ylabel(f"{QUANTITY[channel.kind]} [{channel.unit}]")
        ax.grid(True, linewidth=0.3, color="0.85")
    axes[-1].set_xlabel("time [s]")
    handles, labels = axes[0].get_legend_handles_labels()
    figure.legend(
        handles,
        labels,
        loc="outside upper right",
        ncols=min(len(labels), 7),
        fontsize="small",
        frameon=False,
        title="damping scale",
    )
    return figure


def report_sections(plan: StudyPlan, results: Results) -> dict:
    """A critical-damping study: Table 2 (results/<study>/critical_damping.csv), checks, free decays."""
    table = pd.read_csv(results.directory / "critical_damping.csv")
    reference = plan.loaded.reference_path
    settings = plan.loaded.study.critical_damping
    return {
        **common_sections(plan, results),
        "critical": {
            "settings": settings,
            "total_kNs_per_m": total_damping(plan.loaded.vehicle_for(settings.loadings[0]), settings.damping_group)
            / 1e3,
            "rows": table2_rows(table, pd.read_csv(reference, comment="#") if reference else None),
            "figure": inline_svg(oscillograms(plan, results.histories, results.completed)),
        },
    }
