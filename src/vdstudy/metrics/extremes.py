"""Metrics `min` and `max`: the extreme values of every monitored channel in every window, in its unit.

The same numbers as extremes.csv (vdstudy.analysis.extremes.case_extremes, which also gives their times).
"""

from __future__ import annotations

import pandas as pd

from vdstudy.analysis.extremes import case_extremes


def compute(histories: pd.DataFrame, record: dict, extreme: str) -> list[tuple]:
    """(channel, window, value, unit) of `extreme` ('min' or 'max') for every channel and window."""
    table = case_extremes(histories, record)
    return list(zip(table["channel"], table["window"], table[extreme], table["unit"], strict=True))
