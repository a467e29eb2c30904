"""Global sensitivity indices (SALib) of every selected per-case metric, their convergence, and the
one-at-a-time relative sensitivities at the nominal point.

Morris (Morris 1991; Campolongo et al. 2007): μ* (mean |elementary effect|, in the output's unit, for the
factor's whole range: a model y = c·x over a range R has μ* = |c|·R), μ, σ, and μ*'s bootstrap half-width at
the study's confidence. Sobol (Saltelli 2002, Saltelli et al. 2010 estimators, as SALib): S1, ST (and S2) with
bootstrap half-widths.

A case that did not complete leaves a hole in the design. Its whole block (the Sobol base point's
len(factors) + 2 rows, the Morris trajectory's len(factors) + 1) is left out and the indices come from the
complete blocks; the table says how many blocks were used and how many left out. With fewer than
MINIMUM_BLOCKS complete blocks an output gets no indices and says so.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from vdstudy.factors import KEY, design_rows, nominal_value, output_matrix, sample_name
from vdstudy.kinds.global_sensitivity import block_size, step_name
from vdstudy.kinds.global_sensitivity.design import problem
from vdstudy.metrics.table import read_metrics
from vdstudy.plan import StudyPlan
from vdstudy.units import near_zero_in

MINIMUM_BLOCKS = 2
COLUMNS = [*KEY, "unit", "factor", "index", "value", "half_width", "blocks_used", "blocks_left_out", "note"]


def complete_blocks(y: np.ndarray, block: int) -> np.ndarray:
    """Indices of the blocks of `y` (the design's rows in order, NaN where the case did not complete) with every
    row present."""
    return np.flatnonzero(np.isfinite(y.reshape(-1, block)).all(axis=1))


def indices(settings, x: np.ndarray, y: np.ndarray, blocks: int | None = None) -> dict:
    """{(factor, index): (value, half-width)} of one output over the first `blocks` blocks of the design (default
    all), from the complete ones; with 'blocks_used' and 'blocks_left_out'. `x`: rows × factors in the factors'
    own values; `y`: the output per row, NaN for a case that did not complete."""
    size = block_size(settings)
    blocks = y.size // size if blocks is None else blocks
    x, y = x[: blocks * size], y[: blocks * size]
    kept = complete_blocks(y, size)
    out = {"blocks_used": kept.size, "blocks_left_out": blocks - kept.size}
    if kept.size < MINIMUM_BLOCKS:
        return out
    rows = (kept[:, None] * size + np.arange(size)).ravel()
    names = [f.label for f in settings.factors]
    spec = problem(settings)
    if settings.method == "morris":
        from SALib.analyze import morris

        result = morris.analyze(
            spec,
            x[rows],
            y[rows],
            num_resamples=settings.bootstrap,
            conf_level=settings.confidence,
            num_levels=settings.levels,
            seed=settings.seed,
        )
        for k, name in enumerate(names):
            out[(name, "mu_star")] = (result["mu_star"][k], result["mu_star_conf"][k])
            out[(name, "mu")] = (result["mu"][k], np.nan)
            out[(name, "sigma")] = (result["sigma"][k], np.nan)
        return out
    from SALib.analyze import sobol

    result = sobol.analyze(
        spec,
        y[rows],
        calc_second_order=settings.second_order,
        num_resamples=settings.bootstrap,
        conf_level=settings.confidence,
        seed=settings.seed,
    )
    for k, name in enumerate(names):
        out[(name, "S1")] = (result["S1"][k], result["S1_conf"][k])
        out[(name, "ST")] = (result["ST"][k], result["ST_conf"][k])
        if settings.second_order:
            for j in range(k + 1, len(names)):
                out[(f"{name} × {names[j]}", "S2")] = (result["S2"][k, j], result["S2_conf"][k, j])
    return out


def outputs_of(plan: StudyPlan, metrics: pd.DataFrame) -> tuple[pd.DataFrame, np.ndarray, np.ndarray]:
    """(the selected outputs, their values: outputs × design rows with NaN for a case that did not complete, the
    design: rows × factors)."""
    settings = plan.loaded.study.global_sensitivity
    x = design_rows(plan, settings.factors)
    outputs, matrix = output_matrix(metrics, settings.outputs, [sample_name(i) for i in range(len(x))])
    return outputs, matrix, x


def index_rows(settings, outputs: pd.DataFrame, x: np.ndarray, matrix: np.ndarray, blocks=None) -> list[dict]:
    """Rows of COLUMNS for every output (a row of `outputs`, its values a row of `matrix`)."""
    rows = []
    for (_, output), y in zip(outputs.iterrows(), matrix, strict=True):
        result = indices(settings, x, y, blocks)
        base = {**output[[*KEY, "unit"]].to_dict(), "blocks_used": result["blocks_used"]}
        base["blocks_left_out"] = result["blocks_left_out"]
        if result["blocks_used"] < MINIMUM_BLOCKS:
            rows.append(
                base
                | {
                    "note": f"no indices: {result['blocks_used']} complete block(s) of the design, "
                    f"{MINIMUM_BLOCKS} needed ({result['blocks_left_out']} left out for cases that did not complete)"
                }
            )
            continue
        for key, value in result.items():
            if isinstance(key, tuple):
                rows.append(base | {"factor": key[0], "index": key[1], "value": value[0], "half_width": value[1]})
    return rows


def indices_csv(plan: StudyPlan, results: Path) -> pd.DataFrame:
    """global_sensitivity.csv: the indices of every output on the whole design; Morris' with relative μ*."""
    settings = plan.loaded.study.global_sensitivity
    metrics = read_metrics(results)
    outputs, matrix, x = outputs_of(plan, metrics)
    table = pd.DataFrame(index_rows(settings, outputs, x, matrix), columns=COLUMNS)
    if settings.method == "morris":
        relative = relative_mu_star(plan, table, outputs, nominal_outputs(metrics, outputs))
        table = pd.concat([table, relative], ignore_index=True)
    return table


def nominal_outputs(metrics: pd.DataFrame, outputs: pd.DataFrame) -> np.ndarray:
    """Each output's value at the nominal point (case 'baseline'; NaN if it did not complete)."""
    values = metrics[metrics["case"] == "baseline"].set_index(KEY)["value"]
    return values.reindex(pd.MultiIndex.from_frame(outputs[KEY])).to_numpy(dtype=float)


def relative_mu_star(plan: StudyPlan, table: pd.DataFrame, outputs: pd.DataFrame, y0: np.ndarray) -> pd.DataFrame:
    """Rows of index 'mu_star_relative': μ* · x0 / (R · |y0|), empty where |y0| is below `near_zero` (a length)
    or zero, or where the nominal case did not complete."""
    settings = plan.loaded.study.global_sensitivity
    nominal = {f.label: nominal_value(f, plan.loaded.vehicle) for f in settings.factors}
    ranges = {f.label: f.high - f.low for f in settings.factors}
    rows = table[table["index"] == "mu_star"].copy()
    y = pd.Series(y0, index=pd.MultiIndex.from_frame(outputs[KEY]), dtype=float)
    base = y.reindex(pd.MultiIndex.from_frame(rows[KEY])).to_numpy(dtype=float)
    threshold = rows["unit"].map(lambda unit: near_zero_in(unit, settings.near_zero)).to_numpy(dtype=float)
    divided = (np.abs(base) >= threshold) & (base != 0)
    scale = rows["factor"].map(nominal).to_numpy() / rows["factor"].map(ranges).to_numpy()
    rows["value"] = np.where(divided, rows["value"] * scale / np.abs(np.where(divided, base, 1.0)), np.nan)
    rows["half_width"] = np.where(divided, rows["half_width"] * scale / np.abs(np.where(divided, base, 1.0)), np.nan)
    rows["index"] = "mu_star_relative"
    return rows


def convergence_csv(plan: StudyPlan, results: Path) -> pd.DataFrame:
    """convergence.csv: the indices on the first 2, 4, 8, … blocks of the design and on all of them (Sobol: the
    designs of those base samples), column `blocks` (the prefix taken)."""
    settings = plan.loaded.study.global_sensitivity
    outputs, matrix, x = outputs_of(plan, read_metrics(results))
    total = x.shape[0] // block_size(settings)
    prefixes = [n for n in 2 ** np.arange(1, 31) if n < total] + [total]
    frames = [
        pd.DataFrame(index_rows(settings, outputs, x, matrix, int(n)), columns=COLUMNS).assign(blocks=int(n))
        for n in prefixes
    ]
    return pd.concat(frames, ignore_index=True)[["blocks", *COLUMNS]]


def one_at_a_time_csv(plan: StudyPlan, results: Path) -> pd.DataFrame:
    """one_at_a_time.csv: S = (y(1 + r) − y0) / (r · y0) at the nominal point for every factor and output (eq. 5
    of Polach & Hajžman 2008); empty where |y0| is below `near_zero` (a length) or zero, or a case did not
    complete."""
    settings = plan.loaded.study.global_sensitivity
    metrics = read_metrics(results)
    outputs, _, _ = outputs_of(plan, metrics)
    values = metrics.set_index(["case", *KEY])["value"]
    step = settings.relative_step
    rows = []
    for _, output in outputs.iterrows():
        key = tuple(output[KEY])
        y0 = values.get(("baseline", *key), np.nan)
        divided = abs(y0) >= near_zero_in(output["unit"], settings.near_zero) and y0 != 0
        for factor in settings.factors:
            y = values.get((step_name(factor, step), *key), np.nan)
            s = (y - y0) / (step * y0) if divided else np.nan
            rows.append({**output.to_dict(), "factor": factor.label, "relative_step": step, "relative_sensitivity": s})
    return pd.DataFrame(rows, columns=[*KEY, "unit", "factor", "relative_step", "relative_sensitivity"])
