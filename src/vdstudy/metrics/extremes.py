"""Metrics `min` and `max`: the extreme values of every monitored channel in every window, in its unit.

The same numbers as extremes.csv (vdstudy.analysis.extremes.extreme_rows, which also gives their times).
"""

from __future__ import annotations

from vdstudy.analysis.extremes import COLUMNS

_CHANNEL, _WINDOW, _UNIT, _MIN, _MAX = (COLUMNS.index(name) for name in ("channel", "window", "unit", "min", "max"))


def rows(extremes: list[tuple]) -> list[tuple]:
    """('min' or 'max', channel, window, value, unit) of every extreme of one case's rows of extremes
    (vdstudy.analysis.extremes.extreme_rows): all minima, then all maxima."""
    return [
        (extreme, row[_CHANNEL], row[_WINDOW], row[column], row[_UNIT])
        for extreme, column in (("min", _MIN), ("max", _MAX))
        for row in extremes
    ]
