"""Report sections of a sensitivity study: the paper's Figs 6-7 as bar charts, tables, ranking, findings (of the
extremes), and a table of the study's own metrics."""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
import pandas as pd
from markupsafe import Markup
from matplotlib.figure import Figure

from vdstudy.kinds.sensitivity.analysis import check_findings, extremes_only, main_step, ranking
from vdstudy.plan import StudyPlan
from vdstudy.report.sections import Results, baseline_sections, inline_svg
from vdstudy.report.tables import window_label

EXTREME_LABEL = {"min": "Comp", "max": "Reb"}  # the paper's names: compression (min) and rebound (max)


def bar_chart(
    table: pd.DataFrame, channels: Sequence[str], labels: Mapping[str, str], parameters: Sequence[str]
) -> Figure:
    """One subplot per channel: bars of S per parameter, grouped by window and Comp/Reb (Figs 6-7)."""
    figure = Figure(figsize=(7.2, 2.4 * len(channels) + 0.8), layout="constrained")
    axes = figure.subplots(len(channels), 1, sharex=True, squeeze=False)[:, 0]
    windows = list(dict.fromkeys(table["window"]))
    groups = [(w, e) for w in windows for e in ("min", "max")]  # as the paper: per obstacle, Comp then Reb
    colours = matplotlib_colours(len(parameters))
    width = 0.8 / len(parameters)
    x = np.arange(len(groups))
    for ax, channel in zip(axes, channels, strict=True):
        rows = table[table["channel"] == channel].set_index(["parameter", "window", "metric"])["relative_sensitivity"]
        for k, parameter in enumerate(parameters):
            values = [rows.get((parameter, w, e), np.nan) for w, e in groups]
            ax.bar(x + (k - (len(parameters) - 1) / 2) * width, values, width, label=parameter, color=colours[k])
        ax.axhline(0.0, color="black", linewidth=0.6)
        ax.set_title(labels.get(channel, channel), loc="left", fontsize="medium")
        ax.set_ylabel("relative sensitivity [-]")
        ax.grid(True, axis="y", linewidth=0.3, color="0.8")
    axes[-1].set_xticks(x, [f"{window_label(w)}\n{EXTREME_LABEL[e]}" for w, e in groups], fontsize="small")
    handles, names = axes[0].get_legend_handles_labels()
    figure.legend(
        handles, names, loc="outside upper center", ncols=min(5, len(parameters)), fontsize="small", frameon=False
    )
    return figure


def matplotlib_colours(n: int) -> list:
    """n distinguishable colours (tab10, then tab20), the same for the same n in every run."""
    from matplotlib import colormaps

    palette = colormaps["tab10" if n <= 10 else "tab20"]
    return [palette(i) for i in range(n)]


def _parameter_columns_html(frame: pd.DataFrame, index: list[str], parameters: Sequence[str], caption: str) -> str:
    """S of `frame` with rows `index` and one column per parameter, 3 decimals, a missing S as '—'."""
    pivot = frame.pivot_table(
        index=index, columns="parameter", values="relative_sensitivity", sort=False, dropna=False
    )[list(parameters)]
    return (
        pivot.style.format("{:+.3f}", na_rep="—")
        .set_caption(caption)
        .set_table_attributes('class="data sensitivity"')
        .to_html()
    )


def values_table_html(table: pd.DataFrame, labels: Mapping[str, str], parameters: Sequence[str]) -> str:
    """All relative sensitivities: rows (channel, window, Comp/Reb), one column per parameter; flagged as '—'."""
    frame = table.assign(
        spring=table["channel"].map(lambda c: labels.get(c, c)),
        obstacle=table["window"].map(window_label),
        extreme=table["metric"].map(EXTREME_LABEL),
    )
    caption = "Relative sensitivities S [-] of every extreme; — : baseline below the near-zero threshold"
    return _parameter_columns_html(frame, ["spring", "obstacle", "extreme"], parameters, caption)


def step_study_rows(table: pd.DataFrame, parameter: str, labels: Mapping[str, str]) -> list[dict]:
    """S of one parameter for each of its steps, per extreme, with the spread between steps."""
    rows = table[table["parameter"] == parameter]
    pivot = rows.pivot_table(
        index=["channel", "window", "metric"], columns="relative_step", values="relative_sensitivity", sort=False
    )
    out = []
    for (channel, window, extreme), values in pivot.iterrows():
        out.append(
            {
                "cell": f"{labels.get(channel, channel)}, {window_label(window)}, {EXTREME_LABEL[extreme]}",
                "values": [None if np.isnan(v) else v for v in values.to_numpy()],
                "spread": float(np.nanmax(values) - np.nanmin(values)) if values.notna().any() else None,
            }
        )
    return out


def metrics_table_html(table: pd.DataFrame, labels: Mapping[str, str], parameters: Sequence[str]) -> str | None:
    """Relative sensitivities of the study's own metrics (not the extremes): rows (metric, channel, window), one
    column per parameter; None if the study has none."""
    rows = table[~table["metric"].isin(EXTREME_LABEL)]
    if rows.empty:
        return None
    frame = rows.assign(
        channel=rows["channel"].map(lambda c: labels.get(c, c)), window=rows["window"].map(window_label)
    )
    caption = "Relative sensitivities S [-] of the study's metrics (channel: where the baseline's value is)"
    return _parameter_columns_html(frame, ["metric", "channel", "window"], parameters, caption)


def summary_sentences(table: pd.DataFrame, axle_channels: Mapping[str, Sequence[str]]) -> list[str]:
    """One sentence per axle group naming the dominant parameters by mean |S|."""
    sentences = []
    for name, channels in axle_channels.items():
        order = ranking(table, channels)
        top = [f"{p} ({v:.2f})" for p, v in order.head(3).items()]
        least = order.index[-1]
        sentences.append(
            f"{name}: the most influential parameters are {', '.join(top)} (mean |S| over the compression and "
            f"rebound extremes of all obstacles); the least is {least} ({order.iloc[-1]:.3f})."
        )
    return sentences


def sensitivity_sections(plan: StudyPlan, table: pd.DataFrame, svg) -> dict:
    """Data of the sensitivity report's sections; `svg` turns a matplotlib figure into inline SVG text."""
    settings = plan.loaded.study.sensitivity
    channels = [plan.loaded.vehicle.channel(n) for n in plan.loaded.channels]
    labels = {c.name: c.label or c.name for c in channels}
    everything = main_step(table, plan)
    main = extremes_only(everything)
    if everything.empty:  # the baseline failed: nothing to differentiate (the Cases section says why)
        return {"settings": settings, "missing": True}
    parameters = list(settings.parameters)
    axles = {g.title: list(g.channels) for g in settings.groups} or {"All channels": list(labels)}
    figures = [
        {"title": name, "svg": svg(bar_chart(main, group, labels, parameters)), "channels": group}
        for name, group in axles.items()
    ]
    rankings = {
        name: [{"parameter": p, "mean": v} for p, v in ranking(main, group).items()] for name, group in axles.items()
    }
    step = settings.step_study
    return {
        "settings": settings,
        "missing": False,
        "figures": figures,
        "values_table": Markup(values_table_html(main, labels, parameters)),
        "metrics_table": Markup(metrics_table_html(everything, labels, parameters) or ""),
        "rankings": rankings,
        "summary": summary_sentences(main, axles),
        "findings": check_findings(main, settings.findings),
        "flagged": int(main["flagged"].sum()),
        "step_study": (
            {
                "parameter": step.parameter,
                "steps": sorted(step.steps),
                "rows": step_study_rows(extremes_only(table), step.parameter, labels),
            }
            if step is not None
            else None
        ),
    }


def report_sections(plan: StudyPlan, results: Results) -> dict:
    """A sensitivity study: the baseline's sections, then the sensitivities (results/<study>/sensitivity.csv)."""
    table = pd.read_csv(results.directory / "sensitivity.csv", keep_default_na=True)
    table["note"] = table["note"].fillna("")
    return {**baseline_sections(plan, results), "sensitivity": sensitivity_sections(plan, table, inline_svg)}
