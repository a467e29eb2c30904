"""Metric kind `sperling`: Sperling's ride index Wz of one acceleration channel per window (vdstudy.comfort.sperling):
vertical weighting for a channel within 45° of the vertical, lateral for a horizontal one."""

from __future__ import annotations

from pathlib import Path

from vdstudy.comfort.sperling import ride_index, ride_quality
from vdstudy.metrics import is_vertical, si_channels, window_masks
from vdstudy.metrics.iso2631 import check_accelerations
from vdstudy.schema.errors import InputError

OPTIONS = ()


def describe(spec) -> str:
    return f"Sperling's ride index Wz = 4.417 a_B^0.3 (Garg & Dukkipati's weighting B) of {spec.channels[0]}"


def words(spec, value: float) -> str:
    return ride_quality(value)


def check(path: Path, loaded, spec, key: str) -> None:
    """One acceleration channel."""
    check_accelerations(path, loaded, spec, key)
    if len(spec.channels) != 1:
        raise InputError(f"{path}: {key}.channels: Wz is of one channel, got {len(spec.channels)}")


def compute(histories, record: dict, spec) -> list[tuple]:
    """(channel, window, Wz, '-') for every window of the case."""
    channel = spec.channels[0]
    time, step, (a,) = si_channels(histories, record, spec.channels)
    lateral = not is_vertical(record["channels"][channel]["direction"])
    return [
        (channel, window["name"], ride_index(a[inside], step, lateral), "-")
        for window, inside in zip(record["windows"], window_masks(time, record["windows"]), strict=True)
    ]
