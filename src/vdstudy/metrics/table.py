"""metrics.csv: every metric of every complete case of a study, `case, metric, channel, window, value, unit`.

Values at full precision, in the metric's unit (extremes: the channel's unit; '-' for a ratio).
"""

from __future__ import annotations

import json
from pathlib import Path

import pandas as pd

from vdstudy.metrics import extremes, metric_module

COLUMNS = ["case", "metric", "channel", "window", "value", "unit"]


def case_metrics(histories: pd.DataFrame, record: dict, specs) -> pd.DataFrame:
    """Every metric of one complete case: its extremes (metrics 'min' and 'max'), then the study's `specs`."""
    rows = [("min", *row) for row in extremes.compute(histories, record, "min")]
    rows += [("max", *row) for row in extremes.compute(histories, record, "max")]
    for spec in specs:
        rows += [(spec.name, *row) for row in metric_module(spec.kind).compute(histories, record, spec)]
    frame = pd.DataFrame(rows, columns=COLUMNS[1:])
    frame.insert(0, "case", record["case"]["name"])
    return frame


def study_metrics(case_files: list[tuple[Path, Path]], specs) -> pd.DataFrame:
    """metrics.csv of a study from its complete cases' (parquet, json) pairs, in the given case order."""
    frames = [
        case_metrics(pd.read_parquet(parquet), json.loads(record.read_text()), specs) for parquet, record in case_files
    ]
    return pd.concat(frames, ignore_index=True) if frames else pd.DataFrame(columns=COLUMNS)


def read_metrics(results: Path) -> pd.DataFrame:
    """metrics.csv of the study whose results are in the folder `results`."""
    return pd.read_csv(Path(results) / "metrics.csv")
