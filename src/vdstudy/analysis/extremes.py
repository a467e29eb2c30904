"""Extreme values of every monitored channel in every window: the tidy table of extremes.csv."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

COLUMNS = ["case", "channel", "window", "min", "max", "unit", "t_min_s", "t_max_s"]


def extreme_rows(histories, record: dict) -> list[tuple]:
    """Rows of COLUMNS: minimum and maximum of each channel over each window [start, end) of one case (the last
    window to the end of the run), with their times [s]. `histories` maps a column name to its samples (a
    DataFrame or a dict of arrays)."""
    time = np.asarray(histories["time_s"])
    channels = list(record["channels"])
    values = np.array([np.asarray(histories[channel]) for channel in channels])  # channels × samples
    rows = []
    for window in record["windows"]:
        inside = (time >= window["start"]) & (time < window["end"])
        if window is record["windows"][-1]:
            inside |= time == window["end"]
        t, part = time[inside], values[:, inside]
        lowest, highest = part.argmin(axis=1), part.argmax(axis=1)
        for k, channel in enumerate(channels):
            rows.append(
                (
                    record["case"]["name"],
                    channel,
                    window["name"],
                    part[k, lowest[k]],
                    part[k, highest[k]],
                    record["channels"][channel]["unit"],
                    t[lowest[k]],
                    t[highest[k]],
                )
            )
    return rows


def case_extremes(histories, record: dict) -> pd.DataFrame:
    """The table of `extreme_rows` of one case."""
    return pd.DataFrame(extreme_rows(histories, record), columns=COLUMNS)


def read_extremes(results: Path) -> pd.DataFrame:
    """extremes.csv of the study whose results are in the folder `results`."""
    return pd.read_csv(Path(results) / "extremes.csv")
