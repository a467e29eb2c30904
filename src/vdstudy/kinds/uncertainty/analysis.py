"""Distributions of the selected per-case metrics over the sample: mean, standard deviation and percentiles
with bootstrap confidence intervals (uncertainty.csv), and the probability of exceeding each limit with its
Clopper-Pearson interval (exceedance.csv).

A case that did not complete has no value: the statistics are those of the complete cases (conditional on
completing), and the tables give how many were used and how many failed, which the report states as a
probability of its own.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from vdstudy.factors import KEY, design_rows, output_matrix, sample_name
from vdstudy.metrics.table import read_metrics
from vdstudy.plan import StudyPlan
from vdstudy.units import UnitError, in_unit

COLUMNS = [*KEY, "unit", "statistic", "value", "low", "high", "samples_used", "samples_failed"]
EXCEEDANCE_COLUMNS = [
    "limit",
    *KEY,
    "unit",
    "side",
    "limit_value",
    "exceeding",
    "samples_used",
    "probability",
    "low",
    "high",
]
ANY = "any"  # channel and window of a limit's row over all its outputs: a case exceeds in at least one
NOT_COMPLETE = "case did not complete"  # the first row of exceedance.csv: the probability that a case fails


def percentile_name(p: float) -> str:
    return f"p{p:g}"


def statistics(y: np.ndarray, settings) -> dict:
    """{statistic: (value, low, high)} of the finite values of `y`: mean, std (n − 1) and each percentile
    (numpy's linear interpolation), with percentile-bootstrap intervals at the study's confidence."""
    from scipy.stats import bootstrap

    y = y[np.isfinite(y)]
    functions = {"mean": np.mean, "std": lambda v, axis: np.std(v, axis=axis, ddof=1)}
    functions |= {
        percentile_name(p): (lambda v, axis, p=p: np.percentile(v, p, axis=axis)) for p in settings.percentiles
    }
    out = {}
    for name, function in functions.items():
        value = float(function(y, axis=-1))
        if y.size < 2 or np.ptp(y) == 0:
            out[name] = (value, value if y.size else np.nan, value if y.size else np.nan)
            continue
        result = bootstrap(
            (y,),
            function,
            n_resamples=settings.bootstrap,
            confidence_level=settings.confidence,
            method="percentile",
            rng=np.random.default_rng(settings.seed),
        )
        out[name] = (value, float(result.confidence_interval.low), float(result.confidence_interval.high))
    return out


def clopper_pearson(k: int, n: int, confidence: float) -> tuple[float, float]:
    """The exact binomial interval of a probability from k of n."""
    from scipy.stats import beta

    alpha = 1 - confidence
    low = 0.0 if k == 0 else float(beta.ppf(alpha / 2, k, n - k + 1))
    high = 1.0 if k == n else float(beta.ppf(1 - alpha / 2, k + 1, n - k))
    return low, high


def sample_values(plan: StudyPlan, metrics: pd.DataFrame, outputs) -> tuple[pd.DataFrame, np.ndarray]:
    """(the selected outputs, their values: outputs × samples, NaN where a case did not complete)."""
    settings = plan.loaded.study.uncertainty
    n = len(design_rows(plan, settings.factors))
    return output_matrix(metrics, outputs, [sample_name(i) for i in range(n)])


def statistics_csv(plan: StudyPlan, results: Path) -> pd.DataFrame:
    """uncertainty.csv: the statistics of every output."""
    settings = plan.loaded.study.uncertainty
    outputs, matrix = sample_values(plan, read_metrics(results), settings.outputs)
    rows = []
    for (_, output), y in zip(outputs.iterrows(), matrix, strict=True):
        used = int(np.isfinite(y).sum())
        base = output.to_dict() | {"samples_used": used, "samples_failed": y.size - used}
        for name, (value, low, high) in statistics(y, settings).items():
            rows.append(base | {"statistic": name, "value": value, "low": low, "high": high})
    return pd.DataFrame(rows, columns=COLUMNS)


def exceedance_csv(plan: StudyPlan, results: Path) -> pd.DataFrame:
    """exceedance.csv: first the share of the samples that did not complete; then per limit and output, and
    over all the limit's outputs ('any'), the share of the complete cases beyond the limit."""
    settings = plan.loaded.study.uncertainty
    metrics = read_metrics(results)
    n = len(design_rows(plan, settings.factors))
    complete = {sample_name(i) for i in range(n)} & set(metrics["case"])
    low, high = clopper_pearson(n - len(complete), n, settings.confidence)
    rows = [
        {"limit": NOT_COMPLETE, "channel": ANY, "window": ANY, "exceeding": n - len(complete), "samples_used": n}
        | {"probability": (n - len(complete)) / n, "low": low, "high": high}
    ]
    for k, limit in enumerate(settings.limits):
        outputs, matrix = sample_values(plan, metrics, [limit.output])
        side = "above" if limit.above is not None else "below"
        beyond = np.zeros(matrix.shape, dtype=bool)
        for j, (_, output) in enumerate(outputs.iterrows()):
            try:
                value = in_unit(limit.value, output["unit"])
            except UnitError as exc:
                raise ValueError(f"{plan.loaded.path}: uncertainty.limits[{k}].{side}: {exc}") from None
            beyond[j] = matrix[j] > value if side == "above" else matrix[j] < value
            complete = np.isfinite(matrix[j])
            rows.append(_exceedance_row(limit, k, output.to_dict(), side, value, beyond[j], complete, settings))
        complete = np.isfinite(matrix).all(axis=0)
        units = set(outputs["unit"])
        whole = {"metric": limit.metric, "channel": ANY, "window": ANY, "unit": units.pop() if len(units) == 1 else ""}
        rows.append(_exceedance_row(limit, k, whole, side, np.nan, beyond.any(axis=0), complete, settings))
    return pd.DataFrame(rows, columns=EXCEEDANCE_COLUMNS)


def _exceedance_row(limit, k, output: dict, side, value, beyond, complete, settings) -> dict:
    n, hits = int(complete.sum()), int((beyond & complete).sum())
    low, high = clopper_pearson(hits, n, settings.confidence) if n else (np.nan, np.nan)
    return output | {
        "limit": limit.label or f"limits[{k}]",
        "side": side,
        "limit_value": value,
        "exceeding": hits,
        "samples_used": n,
        "probability": hits / n if n else np.nan,
        "low": low,
        "high": high,
    }
