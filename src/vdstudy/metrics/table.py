"""metrics.csv: every metric of every complete case of a study, `case, metric, channel, window, value, unit`.

Values at full precision, in the metric's unit (extremes: the channel's unit; '-' for a ratio).
"""

from __future__ import annotations

import json
from pathlib import Path

import pandas as pd

from vdstudy.analysis.extremes import COLUMNS as EXTREME_COLUMNS
from vdstudy.analysis.extremes import case_extremes
from vdstudy.metrics import extremes, metric_module

COLUMNS = ["case", "metric", "channel", "window", "value", "unit"]


def case_metrics(histories: pd.DataFrame, record: dict, specs, extremes_table: pd.DataFrame) -> pd.DataFrame:
    """Every metric of one complete case: its extremes (metrics 'min' and 'max', from its extremes table), then
    the study's `specs`."""
    rows = extremes.rows(extremes_table)
    for spec in specs:
        rows += [(spec.name, *row) for row in metric_module(spec.kind).compute(histories, record, spec)]
    frame = pd.DataFrame(rows, columns=COLUMNS[1:])
    frame.insert(0, "case", record["case"]["name"])
    return frame


def study_tables(case_files: list[tuple[Path, Path]], specs) -> tuple[pd.DataFrame, pd.DataFrame]:
    """extremes.csv and metrics.csv of a study from its complete cases' (parquet, json) pairs, in the given case
    order; each case is read once."""
    extremes_frames, metric_frames = [], []
    for parquet, record_file in case_files:
        histories, record = pd.read_parquet(parquet), json.loads(record_file.read_text())
        extremes_frames.append(case_extremes(histories, record))
        metric_frames.append(case_metrics(histories, record, specs, extremes_frames[-1]))
    if not case_files:
        return pd.DataFrame(columns=EXTREME_COLUMNS), pd.DataFrame(columns=COLUMNS)
    return pd.concat(extremes_frames, ignore_index=True), pd.concat(metric_frames, ignore_index=True)


def read_metrics(results: Path) -> pd.DataFrame:
    """metrics.csv of the study whose results are in the folder `results`."""
    return pd.read_csv(Path(results) / "metrics.csv")
