"""Metric kind `en12299`: the mean comfort N_MV of rail vehicles by the standard method of EN 12299:2009, per
window.

The floor accelerations are weighted (Wb vertical, Wd horizontal: vdstudy.comfort.weighting), their r.m.s. is
taken over consecutive 5 s blocks from the window's start (an incomplete last block is dropped), and

    N_MV = 6 √((a_XP95)² + (a_YP95)² + (a_ZP95)²)   [-],

with a_P95 the 95th percentile of an axis' block values (numpy's linear interpolation between order statistics)
in m/s². A model without lateral or longitudinal motion gives the vertical channel alone (its other terms are
zero). The standard's scale: below 1 very comfortable, 1-2 comfortable, 2-4 medium, 4-5 uncomfortable, from
5 very uncomfortable (`comfort_scale`).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from vdstudy.metrics import is_vertical, window_masks
from vdstudy.metrics.iso2631 import check_accelerations, weighted_channels
from vdstudy.schema.errors import InputError

OPTIONS = ()
BLOCK = 5.0  # [s]
SCALE = ((1.0, "very comfortable"), (2.0, "comfortable"), (4.0, "medium"), (5.0, "uncomfortable"))


def describe(spec) -> str:
    return "EN 12299:2009 mean comfort N_MV, standard method (5 s blocks, P95; Wb vertical, Wd horizontal), of " + (
        ", ".join(spec.channels)
    )


def words(spec, value: float) -> str:
    return comfort_scale(value)


def axis_weighting(direction) -> str:
    """Wb for a channel along the vertical (within 45°), Wd for a horizontal one."""
    return "Wb" if is_vertical(direction) else "Wd"


def check(path: Path, loaded, spec, key: str) -> None:
    """One to three acceleration channels, at most one vertical."""
    check_accelerations(path, loaded, spec, key)
    if len(spec.channels) > 3:
        raise InputError(
            f"{path}: {key}.channels: N_MV takes the floor's x, y and z channels, got {len(spec.channels)}"
        )
    vertical = [c for c in spec.channels if axis_weighting(loaded.vehicle.channel(c).direction) == "Wb"]
    if len(vertical) > 1:
        raise InputError(f"{path}: {key}.channels: N_MV takes one vertical channel, got {vertical}")


def check_plan(path: Path, plan, spec, key: str) -> None:
    """Every window of every case lasts at least one 5 s block."""
    for case in plan.cases:
        for window in case.windows:
            if window.end - window.start < BLOCK:
                raise InputError(
                    f"{path}: {key}: N_MV needs at least one {BLOCK:g} s block, but window {window.name!r} of case "
                    f"{case.name!r} lasts {window.end - window.start:.3g} s"
                )


def compute(histories, record: dict, spec) -> list[tuple]:
    """(channels joined by '+', window, N_MV, '-') for every window of the case."""
    names = [axis_weighting(record["channels"][c]["direction"]) for c in spec.channels]
    time, step, weighted = weighted_channels(histories, record, spec.channels, names)
    width = int(round(BLOCK / step))
    rows = []
    for window, inside in zip(record["windows"], window_masks(time, record["windows"]), strict=True):
        percentiles = [np.percentile(block_rms(a[inside], width), 95) for a in weighted]
        rows.append(
            ("+".join(spec.channels), window["name"], 6.0 * float(np.sqrt(np.sum(np.square(percentiles)))), "-")
        )
    return rows


def block_rms(a: np.ndarray, width: int) -> np.ndarray:
    """The r.m.s. of each complete block of `width` samples."""
    blocks = a[: a.size // width * width].reshape(-1, width)
    return np.sqrt(np.mean(np.square(blocks), axis=1))


def comfort_scale(n_mv: float) -> str:
    """The words of EN 12299's mean comfort scale for `n_mv`."""
    return next((word for limit, word in SCALE if n_mv < limit), "very uncomfortable")
