"""Report sections of a global sensitivity study: the factors and design, the main index of every output as a
table and a heat map, the global ranking beside the one-at-a-time ranking at the nominal point, convergence."""

from __future__ import annotations

import numpy as np
import pandas as pd
from markupsafe import Markup
from matplotlib.figure import Figure

from vdstudy.factors import KEY, SAMPLE_PREFIX
from vdstudy.kinds.global_sensitivity import block_size
from vdstudy.plan import StudyPlan
from vdstudy.report.sections import Results, common_sections, inline_svg
from vdstudy.report.tables import window_label

MAIN_INDEX = {"morris": "mu_star", "sobol": "ST"}
TABLED = {"morris": ("mu_star", "sigma"), "sobol": ("ST", "S1")}  # the report's tables, main index first
SYMBOL = {"mu_star": "μ*", "sigma": "σ", "S1": "S1", "ST": "ST"}
INDEX_WORDS = {
    "mu_star": "mean |elementary effect| over the factor's whole range, in the output's unit",
    "sigma": "standard deviation of the elementary effects, in the output's unit: non-linearity and interactions",
    "S1": "first-order Sobol index: the share of the output's variance due to the factor alone",
    "ST": "total Sobol index: the share of the variance due to the factor with all its interactions",
}
RANK_MOVE = 2  # a factor whose global rank and one-at-a-time rank differ by this many places is named


def ranking(table: pd.DataFrame, index: str) -> pd.Series:
    """Factors by their mean `index` over the outputs, each output's values divided by its largest (so outputs in
    different units weigh alike), largest first. Rows of global_sensitivity.csv (or one_at_a_time.csv with index
    'relative_sensitivity', by |S|)."""
    if index == "relative_sensitivity":
        rows = table.assign(value=table["relative_sensitivity"].abs())
    else:
        rows = table[table["index"] == index]
    largest = rows.groupby(KEY, dropna=False)["value"].transform("max")
    normalised = rows.assign(value=rows["value"] / largest.where(largest > 0))
    return normalised.groupby("factor", sort=False)["value"].mean().sort_values(ascending=False)


def output_label(row, labels) -> str:
    """An output as the tables show it: 'min suspension, 1st obst. [mm]'."""
    channel = labels.get(row["channel"], row["channel"])
    window = window_label(row["window"]) if isinstance(row["window"], str) else ""
    unit = f" [{row['unit']}]" if row["unit"] != "-" else ""
    return f"{row['metric']} {channel}" + (f", {window}" if window else "") + unit


def index_table_html(table: pd.DataFrame, index: str, labels, factors, caption: str) -> str:
    """Rows: outputs; columns: factors; cells 'value ± half-width' of `index`."""
    rows = table[table["index"] == index].assign(output=lambda t: t.apply(output_label, axis=1, labels=labels))
    cells = rows.assign(
        cell=[
            f"{v:.3g}" + (f" ± {h:.2g}" if np.isfinite(h) else "")
            for v, h in zip(rows["value"], rows["half_width"], strict=True)
        ]
    )
    pivot = cells.pivot_table(index="output", columns="factor", values="cell", aggfunc="first", sort=False)
    pivot = pivot.reindex(columns=list(factors))
    return pivot.style.set_caption(caption).set_table_attributes('class="data global"').to_html()


def heat_map(table: pd.DataFrame, index: str, labels, factors) -> Figure:
    """The main index per output (rows) and factor (columns), each output divided by its largest."""
    rows = table[table["index"] == index].assign(output=lambda t: t.apply(output_label, axis=1, labels=labels))
    pivot = rows.pivot_table(index="output", columns="factor", values="value", sort=False).reindex(
        columns=list(factors)
    )
    shares = pivot.div(pivot.max(axis=1).where(pivot.max(axis=1) > 0), axis=0)
    figure = Figure(figsize=(7.2, 1.2 + 0.22 * len(pivot)), layout="constrained")
    ax = figure.subplots()
    image = ax.imshow(shares.to_numpy(dtype=float), aspect="auto", cmap="viridis", vmin=0, vmax=1)
    ax.set_xticks(range(len(factors)), list(factors), rotation=45, ha="right", fontsize="small")
    ax.set_yticks(range(len(pivot)), list(pivot.index), fontsize="x-small")
    figure.colorbar(image, ax=ax, label=f"{SYMBOL[index]} / the output's largest [-]")
    return figure


def convergence_figure(convergence: pd.DataFrame, index: str, size: int) -> Figure:
    """Each factor's ranking measure (mean over the outputs of its share of the largest index) against the
    number of cases of the design prefix."""
    figure = Figure(figsize=(7.2, 3.2), layout="constrained")
    ax = figure.subplots()
    measures = {int(n): ranking(rows, index) for n, rows in convergence.groupby("blocks")}
    blocks = sorted(measures)
    for factor in measures[blocks[-1]].index:
        ax.plot([n * size for n in blocks], [measures[n].get(factor, np.nan) for n in blocks], marker="o", label=factor)
    ax.set_xscale("log", base=2)
    ax.set_xlabel("cases of the design [-]")
    ax.set_ylabel(f"mean of {SYMBOL[index]} / the output's largest [-]")
    ax.grid(True, linewidth=0.3, color="0.8")
    figure.legend(loc="outside right center", fontsize="small", frameon=False)
    return figure


def rankings(table: pd.DataFrame, one_at_a_time: pd.DataFrame, index: str) -> dict:
    """The global ranking beside the one-at-a-time ranking, and the factors whose place moves."""
    global_order = ranking(table, index)
    local_order = ranking(one_at_a_time, "relative_sensitivity")
    global_rank = {f: k + 1 for k, f in enumerate(global_order.index)}
    local_rank = {f: k + 1 for k, f in enumerate(local_order.index)}
    rows = [
        {
            "factor": f,
            "global": float(v),
            "global_rank": global_rank[f],
            "local": float(local_order.get(f, np.nan)),
            "local_rank": local_rank.get(f),
        }
        for f, v in global_order.items()
    ]
    moved = [
        r | {"direction": "more" if r["global_rank"] < r["local_rank"] else "less"}
        for r in rows
        if r["local_rank"] is not None and abs(r["global_rank"] - r["local_rank"]) >= RANK_MOVE
    ]
    moved_factors = [r["factor"] for r in moved]
    return {
        "rows": rows,
        "moved": moved,
        "moved_factors": moved_factors,
        "same_top": bool(rows) and rows[0]["local_rank"] == 1,
    }


def global_sections(plan: StudyPlan, results: Results) -> dict:
    """Data of the global sensitivity report's sections."""
    settings = plan.loaded.study.global_sensitivity
    directory = results.directory
    table = pd.read_csv(directory / "global_sensitivity.csv", keep_default_na=True)
    convergence = pd.read_csv(directory / "convergence.csv")
    one_at_a_time = pd.read_csv(directory / "one_at_a_time.csv")
    labels = {name: plan.loaded.vehicle.channel(name).label or name for name in plan.loaded.channels}
    factors = [f.label for f in settings.factors]
    index = MAIN_INDEX[settings.method]
    samples = [c.name for c in plan.cases if c.name.startswith(SAMPLE_PREFIX) and c.check is None]
    failed = [name for name in samples if not results.completed(name)]
    computed = table.dropna(subset=["index"])
    sections = {
        "settings": settings,
        "index": SYMBOL[index],
        "index_words": {
            SYMBOL[k]: INDEX_WORDS[k] for k in (("mu_star", "sigma") if index == "mu_star" else ("ST", "S1"))
        },
        "cases": len(samples),
        "blocks": len(samples) // block_size(settings),
        "block_size": block_size(settings),
        "failed": failed,
        "refused": table[table["index"].isna()][[*KEY, "note"]].to_dict("records"),
        "left_out": int(computed["blocks_left_out"].max()) if not computed.empty else 0,
        "tables": [],
        "figures": {},
    }
    if computed.empty:
        return sections
    sections["tables"] = [
        Markup(index_table_html(computed, name, labels, factors, f"{SYMBOL[name]}: {INDEX_WORDS[name]}"))
        for name in TABLED[settings.method]
    ]
    sections["figures"] = {
        "heat_map": inline_svg(heat_map(computed, index, labels, factors)),
        "convergence": inline_svg(
            convergence_figure(convergence.dropna(subset=["index"]), index, block_size(settings))
        ),
    }
    sections["ranking"] = rankings(computed, one_at_a_time, index)
    return sections


def report_sections(plan: StudyPlan, results: Results) -> dict:
    """A global sensitivity study: the common sections, then the indices."""
    return {**common_sections(plan, results), "global_sensitivity": global_sections(plan, results)}
