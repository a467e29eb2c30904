"""metrics.csv: every metric of every complete case of a study, `case, metric, channel, window, value, unit`.

Values at full precision, in the metric's unit (extremes: the channel's unit; '-' for a ratio).
"""

from __future__ import annotations

import json
from pathlib import Path

import pandas as pd
import pyarrow.parquet as pq

from vdstudy.analysis.extremes import COLUMNS as EXTREME_COLUMNS
from vdstudy.analysis.extremes import extreme_rows
from vdstudy.metrics import extremes, metric_module

COLUMNS = ["case", "metric", "channel", "window", "value", "unit"]


def metric_rows(histories, record: dict, specs, extremes_rows: list[tuple]) -> list[tuple]:
    """Rows of COLUMNS of one complete case: its extremes (metrics 'min' and 'max', from its rows of extremes),
    then the study's `specs`. `histories` maps a column name to its samples (a DataFrame or a dict of arrays)."""
    rows = extremes.rows(extremes_rows)
    for spec in specs:
        rows += [(spec.name, *row) for row in metric_module(spec.kind).compute(histories, record, spec)]
    return [(record["case"]["name"], *row) for row in rows]


def case_metrics(histories, record: dict, specs, extremes_table: pd.DataFrame) -> pd.DataFrame:
    """The table of `metric_rows` of one case, from its extremes table (vdstudy.analysis.extremes)."""
    rows = list(extremes_table[EXTREME_COLUMNS].itertuples(index=False, name=None))
    return pd.DataFrame(metric_rows(histories, record, specs, rows), columns=COLUMNS)


def _histories(parquet: Path) -> dict:
    """Every column of a case's histories file as a numpy array, by name (without pandas: a study of thousands
    of cases reads them all)."""
    table = pq.read_table(parquet, use_threads=False)  # a few columns: threads cost more than they save
    return {name: table.column(name).to_numpy() for name in table.column_names}


def study_tables(case_files: list[tuple[Path, Path]], specs) -> tuple[pd.DataFrame, pd.DataFrame]:
    """extremes.csv and metrics.csv of a study from its complete cases' (parquet, json) pairs, in the given case
    order; each case is read once."""
    extreme_table, metric_table = [], []
    for parquet, record_file in case_files:
        histories, record = _histories(parquet), json.loads(record_file.read_text())
        rows = extreme_rows(histories, record)
        extreme_table += rows
        metric_table += metric_rows(histories, record, specs, rows)
    return pd.DataFrame(extreme_table, columns=EXTREME_COLUMNS), pd.DataFrame(metric_table, columns=COLUMNS)


def read_metrics(results: Path) -> pd.DataFrame:
    """metrics.csv of the study whose results are in the folder `results`."""
    return pd.read_csv(Path(results) / "metrics.csv")
