"""Report sections of a curving study: the curving equilibrium per variant, speed and wheelset, and its trends."""

from __future__ import annotations

import pandas as pd
from matplotlib.figure import Figure

from vdstudy.plan import StudyPlan
from vdstudy.report.sections import Results, common_sections, inline_svg

TRENDS = (  # curving.csv column, axis label
    ("angle_of_attack_mrad", "angle of attack [mrad]"),
    ("derailment_quotient", "Y/Q [-]"),
    ("friction_work_N", "work of friction [N]"),
)


def trends_figure(table: pd.DataFrame) -> Figure:
    """Angle of attack, Y/Q and work of friction against speed: one line per variant and wheelset."""
    figure = Figure(figsize=(7.0, 2.0 * len(TRENDS) + 0.6), layout="constrained")
    axes = figure.subplots(len(TRENDS), 1, sharex=True)
    for ax, (column, label) in zip(axes, TRENDS, strict=True):
        for k, (variant, part) in enumerate(table.groupby("variant", sort=False)):
            for style, (wheelset, rows) in zip(
                ("-", "--", ":", "-."), part.groupby("wheelset", sort=False), strict=False
            ):
                ax.plot(
                    rows["speed_kmh"], rows[column], style, color=f"C{k}", marker=".", label=f"{variant}, {wheelset}"
                )
        ax.set_ylabel(label)
        ax.grid(True, linewidth=0.3, color="0.85")
    axes[-1].set_xlabel("speed [km/h]")
    handles, labels = axes[0].get_legend_handles_labels()
    figure.legend(
        handles, labels, loc="outside upper right", ncols=min(len(labels), 3), fontsize="small", frameon=False
    )
    return figure


def report_sections(plan: StudyPlan, results: Results) -> dict:
    """A curving study: curving.csv of results/<study>/."""
    table = pd.read_csv(results.directory / "curving.csv")
    return {
        **common_sections(plan, results),
        "curving": {
            "settings": plan.loaded.study.curving,
            "excitation": plan.loaded.study.excitation,
            "rows": table.to_dict("records"),
            "figure": inline_svg(trends_figure(table)),
        },
    }
