"""Report sections of an uncertainty study: the factors and sample, the statistics of every output with their
confidence intervals, the probability of exceeding each limit, and the empirical distribution functions."""

from __future__ import annotations

import numpy as np
import pandas as pd
from markupsafe import Markup
from matplotlib.figure import Figure

from vdstudy.factors import SAMPLE_PREFIX, output_matrix, sample_name
from vdstudy.plan import StudyPlan
from vdstudy.report.sections import Results, common_sections, inline_svg
from vdstudy.report.tables import output_label
from vdstudy.units import in_unit

ECDF_PANELS = 12  # the figure shows the limits' outputs first, then the others, up to this many panels
SAMPLING_WORDS = {
    "monte_carlo": "independent draws (Monte Carlo)",
    "latin_hypercube": "a Latin hypercube",
    "sobol": "a scrambled Sobol sequence",
}


def statistics_table_html(table: pd.DataFrame, labels, settings) -> str:
    """Rows: outputs; columns: mean, std and the percentiles, each 'value [low, high]'."""
    names = ["mean", "std", *(f"p{p:g}" for p in settings.percentiles)]
    cells = table.assign(
        output=table.apply(output_label, axis=1, labels=labels),
        cell=[
            f"{v:.4g}<br><small>[{lo:.4g}, {hi:.4g}]</small>"
            for v, lo, hi in zip(table["value"], table["low"], table["high"], strict=True)
        ],
    )
    pivot = cells.pivot_table(index="output", columns="statistic", values="cell", aggfunc="first", sort=False)
    caption = (
        f"Statistics of every output over the complete cases, with {100 * settings.confidence:.0f} % bootstrap "
        "intervals [low, high]; p: percentiles"
    )
    return pivot.reindex(columns=names).style.set_caption(caption).set_table_attributes('class="data global"').to_html()


def ecdf_figure(outputs: pd.DataFrame, matrix: np.ndarray, labels, limits) -> Figure:
    """One panel per output (at most ECDF_PANELS): the empirical distribution function of its values, with the
    limits that apply to it."""
    shown = list(range(min(len(outputs), ECDF_PANELS)))
    columns = 3 if len(shown) > 4 else len(shown)
    rows = -(-len(shown) // columns)
    figure = Figure(figsize=(7.2, 2.0 * rows + 0.4), layout="constrained")
    axes = np.atleast_1d(figure.subplots(rows, columns, squeeze=False)).ravel()
    for ax, j in zip(axes, shown, strict=False):
        y = np.sort(matrix[j][np.isfinite(matrix[j])])
        ax.step(y, np.arange(1, y.size + 1) / y.size, where="post", linewidth=1.0)
        for value in limits.get(j, []):
            ax.axvline(value, color="tab:red", linewidth=0.8, linestyle="--")
        ax.set_title(output_label(outputs.iloc[j], labels), fontsize="x-small", loc="left")
        ax.set_ylim(0, 1)
        ax.tick_params(labelsize="x-small")
        ax.grid(True, linewidth=0.3, color="0.8")
    for ax in axes[len(shown) :]:
        ax.set_visible(False)
    figure.supylabel("share of cases ≤ value [-]", fontsize="small")
    return figure


def uncertainty_sections(plan: StudyPlan, results: Results) -> dict:
    """Data of the uncertainty report's sections."""
    settings = plan.loaded.study.uncertainty
    directory = results.directory
    table = pd.read_csv(directory / "uncertainty.csv")
    exceedance = pd.read_csv(directory / "exceedance.csv")
    labels = {name: plan.loaded.vehicle.channel(name).label or name for name in plan.loaded.channels}
    samples = [c.name for c in plan.cases if c.name.startswith(SAMPLE_PREFIX) and c.check is None]
    failed = [name for name in samples if not results.completed(name)]
    sections = {
        "settings": settings,
        "sampling": SAMPLING_WORDS[settings.sampling],
        "cases": len(samples),
        "failed": failed,
        "failure": exceedance.iloc[0].to_dict(),
        "table": Markup(statistics_table_html(table, labels, settings)) if not table.empty else None,
        "limits": [
            r | {"output": "any of its outputs" if r["channel"] == "any" else output_label(r, labels)}
            for r in exceedance.iloc[1:].to_dict("records")
        ],
        "figure": None,
    }
    outputs, matrix = output_matrix(results.metrics, settings.outputs, [sample_name(i) for i in range(len(samples))])
    if np.isfinite(matrix).any():
        order, limits = _limits_first(outputs, settings)
        sections["figure"] = inline_svg(ecdf_figure(outputs.iloc[order], matrix[order], labels, limits))
    return sections


def _limits_first(outputs: pd.DataFrame, settings) -> tuple[list[int], dict[int, list[float]]]:
    """The outputs' order with those a limit applies to first, and each shown panel's limit values."""
    applies: dict[int, list[float]] = {}
    for limit in settings.limits:
        for j, row in outputs.iterrows():
            selected = row["metric"] == limit.metric
            selected &= not limit.channels or row["channel"] in limit.channels
            selected &= not limit.windows or row["window"] in limit.windows
            if selected:
                applies.setdefault(j, []).append(in_unit(limit.value, row["unit"]))
    order = [*applies, *(j for j in range(len(outputs)) if j not in applies)]
    return order, {position: applies[j] for position, j in enumerate(order) if j in applies}


def report_sections(plan: StudyPlan, results: Results) -> dict:
    """An uncertainty study: the common sections, then the distributions."""
    return {**common_sections(plan, results), "uncertainty": uncertainty_sections(plan, results)}
