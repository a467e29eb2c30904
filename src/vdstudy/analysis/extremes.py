"""Extreme values of every monitored channel in every window: the tidy table of extremes.csv."""

from __future__ import annotations

from pathlib import Path

import pandas as pd

COLUMNS = ["case", "channel", "window", "min", "max", "unit", "t_min_s", "t_max_s"]


def case_extremes(histories: pd.DataFrame, record: dict) -> pd.DataFrame:
    """Minimum and maximum of each channel over each window [start, end) of one case, with their times."""
    rows = []
    time = histories["time_s"].to_numpy()
    for window in record["windows"]:
        inside = (time >= window["start"]) & (time < window["end"])
        if window is record["windows"][-1]:
            inside |= time == window["end"]
        for channel, info in record["channels"].items():
            values = histories[channel].to_numpy()[inside]
            t = time[inside]
            rows.append(
                {
                    "case": record["case"]["name"],
                    "channel": channel,
                    "window": window["name"],
                    "min": values.min(),
                    "max": values.max(),
                    "unit": info["unit"],
                    "t_min_s": t[values.argmin()],
                    "t_max_s": t[values.argmax()],
                }
            )
    return pd.DataFrame(rows, columns=COLUMNS)


def read_extremes(results: Path) -> pd.DataFrame:
    """extremes.csv of the study whose results are in the folder `results`."""
    return pd.read_csv(Path(results) / "extremes.csv")
