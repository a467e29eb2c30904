"""Report sections of a variants study: the 2005 paper's Tab. 1 (reference block, then one block per variant),
the differences to the reference, the findings, lift-off times and overlaid time histories (Figs 8-11)."""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence

import pandas as pd
from matplotlib.figure import Figure

from vdstudy.cases import Window
from vdstudy.kinds.variants.analysis import check_variant_findings, mean_absolute_differences
from vdstudy.plan import StudyPlan
from vdstudy.report.figures import QUANTITY
from vdstudy.report.sections import Results, common_sections, inline_svg, metric_rows
from vdstudy.report.tables import obstacle_label, window_label

LINE_STYLES = ["-", "--", "-.", ":"]


def _block(rows: pd.DataFrame, column: str, channels: Sequence[str]) -> list[dict]:
    """Rows (obstacle k, min/max) of one source: {'obstacle', 'extreme', 'values': [per channel]}."""
    table = rows.pivot_table(index=["window", "extreme"], columns="channel", values=column, sort=False)
    return [
        {
            "obstacle": window_label(w),
            "extreme": e,
            "values": [table.loc[(w, e), c] for c in channels],
        }
        for w, e in table.index
    ]


def tab1_blocks(table: pd.DataFrame, channels: Sequence[str], reference_label: str | None) -> list[dict]:
    """The reference block (if any), then each variant's values and its differences to the reference."""
    sources = list(dict.fromkeys(table["source"]))
    blocks = []
    if reference_label is not None:
        first = table[table["source"] == sources[0]]
        blocks.append({"title": reference_label, "rows": _block(first, "measured", channels), "differences": None})
    for source in sources:
        rows = table[table["source"] == source]
        blocks.append(
            {
                "title": source,
                "rows": _block(rows, "value", channels),
                "differences": _block(rows, "difference", channels) if reference_label is not None else None,
            }
        )
    return blocks


def overlaid_histories(histories: Mapping[str, pd.DataFrame], channels: Sequence, windows: Sequence[Window]) -> Figure:
    """One subplot per channel with every variant's time history, like Figs 8-11 of the 2005 paper."""
    figure = Figure(figsize=(7.0, 1.7 * len(channels) + 0.7), layout="constrained")
    axes = figure.subplots(len(channels), 1, sharex=True, squeeze=False)[:, 0]
    for ax, channel in zip(axes, channels, strict=True):
        for k, (source, frame) in enumerate(histories.items()):
            ax.plot(
                frame["time_s"],
                frame[channel.name],
                color="black" if k == 0 else f"C{k}",
                linestyle=LINE_STYLES[k % len(LINE_STYLES)],
                linewidth=0.8,
                label=source,
            )
        for window in windows:
            ax.axvline(window.start, color="0.5", linestyle=(0, (2, 3)), linewidth=0.6)
        ax.set_title(channel.label or channel.name, loc="left", fontsize="medium")
        ax.set_ylabel(f"{QUANTITY[channel.kind]} [{channel.unit}]")
        ax.grid(True, linewidth=0.3, color="0.85")
    axes[-1].set_xlabel("time [s]")
    top = axes[0].secondary_xaxis("top")
    top.set_xticks(
        [w.start for w in windows], labels=[obstacle_label(k) for k in range(1, len(windows) + 1)], fontsize="small"
    )
    handles, labels = axes[0].get_legend_handles_labels()
    figure.legend(handles, labels, loc="outside upper right", ncols=len(labels), fontsize="small", frameon=False)
    return figure


def variants_sections(
    plan: StudyPlan, table: pd.DataFrame, records, histories: Callable[[str], pd.DataFrame], svg
) -> dict:
    """Data of the variants report's sections; `histories(case)` reads a case's time histories."""
    study = plan.loaded.study
    channels = [plan.loaded.vehicle.channel(n) for n in plan.loaded.channels]
    names = [c.name for c in channels]
    variants = [v for v in study.variants.cases if records.get(v) and records[v]["status"] == "complete"]
    reference = study.reference
    groups = {g.title: list(g.channels) for g in study.variants.groups}
    agreement = mean_absolute_differences(table, groups) if reference is not None else None
    return {
        "labels": [c.label or c.name for c in channels],
        "units": [c.unit for c in channels],
        "blocks": tab1_blocks(table[table["source"].isin(variants)], names, reference.label if reference else None),
        "agreement": agreement.to_dict("records") if agreement is not None else None,
        "agreement_groups": list(groups),
        "findings": check_variant_findings(table, study.variants.findings),
        "figure": svg(overlaid_histories({v: histories(v) for v in variants}, channels, plan.windows))
        if variants
        else None,
    }


def report_sections(plan: StudyPlan, results: Results) -> dict:
    """A variants study: its Tab. 1, agreement, findings, lift-off (results/<study>/comparison.csv), checks."""
    table = pd.read_csv(results.directory / "comparison.csv")
    return {
        **common_sections(plan, results),
        "variants": variants_sections(plan, table, results.records, results.histories, inline_svg),
        "metrics": metric_rows(plan, results, list(plan.loaded.study.variants.cases)),
    }
