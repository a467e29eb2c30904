"""Metric kind `dynamic_coefficient`: the coefficient of vertical dynamics K_dv of force channels, per window.

K_dv = max over the metric's channels and the window of |F(t) − F_static| / |F_static|, with F_static the value at
t = 0 (every run starts from the static equilibrium on a level track); a window is [start, end), the last one
to the end of the run. With wheel-rail forces this is the coefficient of vertical dynamics of the CIS wagon
norms (dynamic increment of the vertical wheel force over the static one; "Нормы для расчета и проектирования
вагонов железных дорог МПС колеи 1520 мм", 1996). The row's channel is the one where the maximum occurs.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from vdstudy.metrics import window_masks
from vdstudy.schema.errors import InputError

OPTIONS = ()


def check(path: Path, loaded, spec, key: str) -> None:
    """Force channels only: the coefficient divides by the static force."""
    for i, channel in enumerate(spec.channels):
        if loaded.vehicle.channel(channel).kind != "element_force":
            raise InputError(
                f"{path}: {key}.channels[{i}]: {channel!r} is not a force channel; a dynamic coefficient divides "
                "by the static force"
            )


def describe(spec) -> str:
    """What the metric is, in words, for the report."""
    return "coefficient of vertical dynamics K_dv = max |F − F_static| / F_static over " + ", ".join(spec.channels)


def coefficient(histories, channel: str, inside) -> float:
    """max over the samples `inside` of |F(t) − F(0)| / |F(0)| of one channel."""
    series = np.asarray(histories[channel])
    return float(np.max(np.abs(series[inside] - series[0])) / abs(series[0]))


def compute(histories, record: dict, spec) -> list[tuple]:
    """(channel of the maximum, window, K_dv, '-') for every window of the case."""
    rows = []
    masks = window_masks(np.asarray(histories["time_s"]), record["windows"])
    for window, inside in zip(record["windows"], masks, strict=True):
        values = [coefficient(histories, channel, inside) for channel in spec.channels]
        largest = int(np.argmax(values))
        rows.append((spec.channels[largest], window["name"], values[largest], "-"))
    return rows
