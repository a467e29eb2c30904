"""Metrics `min` and `max`: the extreme values of every monitored channel in every window, in its unit.

The same numbers as extremes.csv (vdstudy.analysis.extremes.case_extremes, which also gives their times).
"""

from __future__ import annotations

import pandas as pd


def rows(table: pd.DataFrame) -> list[tuple]:
    """('min' or 'max', channel, window, value, unit) of every extreme of one case's extremes table
    (vdstudy.analysis.extremes.case_extremes): all minima, then all maxima."""
    return [
        (extreme, *row)
        for extreme in ("min", "max")
        for row in zip(table["channel"], table["window"], table[extreme], table["unit"], strict=True)
    ]
