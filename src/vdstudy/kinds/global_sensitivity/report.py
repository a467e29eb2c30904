"""Report sections of a global sensitivity study: the factors and design, the main index of every output as a
table and a heat map, the global ranking beside the one-at-a-time ranking at the nominal point, convergence."""

from __future__ import annotations

import numpy as np
import pandas as pd
from markupsafe import Markup
from matplotlib.figure import Figure

from vdstudy.analysis.findings import verdict
from vdstudy.factors import EXTREMES, KEY, SAMPLE_PREFIX, design_rows, nominal_value
from vdstudy.kinds.global_sensitivity import block_size
from vdstudy.plan import StudyPlan
from vdstudy.report.sections import Results, common_sections, inline_svg
from vdstudy.report.tables import output_label

MAIN_INDEX = {"morris": "mu_star", "sobol": "ST"}
RANKED_BY = {"morris": "mu_star_relative", "sobol": "ST"}  # the global measure beside eq. 5's
LOCAL_MEASURE = {"morris": "|S|", "sobol": "(S s)² share"}  # eq. 5's measure of the same quantity
TABLED = {
    "morris": ("mu_star", "mu_star_relative", "sigma"),
    "sobol": ("ST", "S1"),
}  # the report's tables, main index first
SYMBOL = {"mu_star": "μ*", "mu_star_relative": "relative μ*", "sigma": "σ", "S1": "S1", "ST": "ST"}
INDEX_WORDS = {
    "mu_star": "mean |elementary effect| over the factor's whole range, in the output's unit",
    "mu_star_relative": "μ* · x0 / (R · |y0|): the global counterpart of |S| (x0 the factor's nominal value, R its "
    "range, y0 the output at the nominal point; equal to |S| for a model linear in the factor)",
    "sigma": "standard deviation of the elementary effects, in the output's unit: non-linearity and interactions",
    "S1": "first-order Sobol index: the share of the output's variance due to the factor alone",
    "ST": "total Sobol index: the share of the variance due to the factor with all its interactions",
}
RANK_MOVE = 2  # a factor whose global rank and one-at-a-time rank differ by this many places is named


def measure(table: pd.DataFrame, index: str) -> pd.DataFrame:
    """Rows (KEY, factor, value) of one sensitivity measure: an index of global_sensitivity.csv, or |S| of
    one_at_a_time.csv for index 'relative_sensitivity'; rows without a value left out."""
    if index == "relative_sensitivity":
        rows = table.assign(value=table["relative_sensitivity"].abs())
    else:
        rows = table[table["index"] == index]
    return rows.dropna(subset=["value"])


def linear_shares(one_at_a_time: pd.DataFrame, spread: dict[str, float]) -> pd.DataFrame:
    """one_at_a_time.csv with |S| replaced by the share of the variance that S predicts for an output linear in
    independent factors: (S_i s_i)² / Σ_j (S_j s_j)², s_i the relative standard deviation of factor i in the
    design. Sobol's ST is that share exactly for such an output, so the two compare number for number."""
    weight = (one_at_a_time["relative_sensitivity"] * one_at_a_time["factor"].map(spread)) ** 2
    total = weight.groupby([one_at_a_time[k] for k in KEY], dropna=False).transform("sum")
    return one_at_a_time.assign(relative_sensitivity=weight / total.where(total > 0))


def ranking(table: pd.DataFrame, index: str) -> pd.Series:
    """Factors by their mean measure over the outputs, largest first (see `measure`)."""
    return measure(table, index).groupby("factor", sort=False)["value"].mean().sort_values(ascending=False)


def mean_over(rows: pd.DataFrame, selection) -> float:
    """Mean measure over a finding's selection: its parameters, channels (default all), extremes (default both)."""
    chosen = rows[rows["factor"].isin(selection.parameters) & rows["metric"].isin(selection.extremes or EXTREMES)]
    if selection.channels:
        chosen = chosen[chosen["channel"].isin(selection.channels)]
    return float(chosen["value"].mean())


def checked_findings(findings, table: pd.DataFrame, one_at_a_time: pd.DataFrame, index: str) -> list[dict]:
    """Each finding checked on the global measure and on |S| at the nominal point."""
    global_rows, local_rows = measure(table, index), measure(one_at_a_time, "relative_sensitivity")
    out = []
    for finding in findings:
        globally = verdict(finding, mean_over(global_rows, finding.larger), mean_over(global_rows, finding.smaller))
        locally = verdict(finding, mean_over(local_rows, finding.larger), mean_over(local_rows, finding.smaller))
        out.append({"claim": finding.claim, "factor": finding.factor, "global": globally, "local": locally})
    return out


def decimals(values: np.ndarray) -> int:
    """Decimals that give the table's largest value three significant digits (0 … 4), as a paper's table has
    one number format per table."""
    finite = np.abs(values[np.isfinite(values)])
    if not finite.size or finite.max() == 0:
        return 3
    return int(np.clip(2 - np.floor(np.log10(finite.max())), 0, 4))


def fixed(value: float, digits: int) -> str:
    """`value` with `digits` decimals; a small negative estimate that rounds to zero shows as 0, not -0."""
    text = f"{value:.{digits}f}"
    return text.lstrip("-") if float(text) == 0 else text


def index_table_html(table: pd.DataFrame, index: str, labels, factors, caption: str) -> str:
    """Rows: outputs (with their unit where the index has it); columns: factors; cells 'value ± half-width' of
    `index` in one format (`decimals`), '—' where it has no value."""
    with_unit = index in ("mu_star", "sigma")
    rows = table[table["index"] == index]
    rows = rows.assign(output=rows.apply(output_label, axis=1, labels=labels, unit=with_unit))
    digits = decimals(rows["value"].to_numpy(dtype=float))
    cells = rows.assign(
        cell=[
            "—"
            if not np.isfinite(v)
            else fixed(v, digits) + (f"<br><small>± {h:.{digits}f}</small>" if np.isfinite(h) else "")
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
    ranked_by = RANKED_BY[settings.method]
    if settings.method == "sobol":  # eq. 5's variance shares if the outputs were linear in the factors
        spread = design_rows(plan, settings.factors).std(axis=0) / [
            nominal_value(f, plan.loaded.vehicle) for f in settings.factors
        ]
        one_at_a_time = linear_shares(one_at_a_time, dict(zip(factors, spread, strict=True)))
    sections["ranked_by"] = SYMBOL[ranked_by]
    sections["local_measure"] = LOCAL_MEASURE[settings.method]
    sections["ranking"] = rankings(computed, one_at_a_time, ranked_by)
    sections["findings"] = checked_findings(settings.findings, computed, one_at_a_time, ranked_by)
    return sections


def report_sections(plan: StudyPlan, results: Results) -> dict:
    """A global sensitivity study: the common sections, then the indices."""
    return {**common_sections(plan, results), "global_sensitivity": global_sections(plan, results)}
