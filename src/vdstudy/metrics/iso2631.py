"""Metric kind `iso2631`: a comfort quantity of frequency-weighted acceleration channels, per window (ISO 2631-1).

Each channel is weighted over the whole run (vdstudy.comfort.weighting, from rest at t = 0), then evaluated in
each window [start, end) (the last one to the end of the run), vdstudy.comfort.iso2631:

- `a_w` [m/s²]: the weighted r.m.s.; over several channels the vibration total value a_v = (Σ k² a_w²)^½;
- `vdv` [m/s^1.75]: the vibration dose value; over several channels (Σ (k VDV)⁴)^¼;
- `mtvv` [m/s²] and `crest_factor` [-]: of one channel (times its k for mtvv).

The row's channel is the channel, or the channels joined by '+'.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from vdstudy.comfort import iso2631
from vdstudy.comfort.weighting import WEIGHTINGS, weigh
from vdstudy.metrics import si_channels, window_masks
from vdstudy.schema.errors import InputError

OPTIONS = ("quantity", "weighting", "factors")
QUANTITIES = {"a_w": "m/s^2", "vdv": "m/s^1.75", "mtvv": "m/s^2", "crest_factor": "-"}
SINGLE_CHANNEL = ("mtvv", "crest_factor")


def weightings(spec) -> tuple[str, ...]:
    """The weighting of each of the spec's channels."""
    given = (spec.weighting,) if isinstance(spec.weighting, str) else tuple(spec.weighting or ())
    return given * len(spec.channels) if len(given) == 1 else given


WORDS = {
    "a_w": "weighted r.m.s. a_w",
    "vdv": "vibration dose value",
    "mtvv": "maximum transient vibration value",
    "crest_factor": "crest factor",
}


def describe(spec) -> str:
    """What the metric is, in words: the standard, the quantity, the channels, their weightings and factors."""
    names = weightings(spec)
    factors = spec.factors or (1.0,) * len(spec.channels)
    parts = [
        f"{c} ({w}{'' if k == 1 else f', k = {k:g}'})" for c, w, k in zip(spec.channels, names, factors, strict=True)
    ]
    combined = " combined as a_v" if spec.quantity == "a_w" and len(spec.channels) > 1 else ""
    return f"ISO 2631-1:1997 {WORDS[spec.quantity]}{combined} of " + ", ".join(parts)


def words(spec, value: float) -> str | None:
    """ISO 2631-1 Annex C's likely reaction to an a_w (public transport), None for the other quantities."""
    return iso2631.comfort_reaction(value) if spec.quantity == "a_w" else None


def check_accelerations(path: Path, loaded, spec, key: str) -> None:
    """The spec's channels are acceleration channels."""
    for i, channel in enumerate(spec.channels):
        if loaded.vehicle.channel(channel).kind != "acceleration":
            raise InputError(
                f"{path}: {key}.channels[{i}]: {channel!r} is not an acceleration channel; comfort is judged from "
                "weighted accelerations"
            )


def weighted_channels(histories, record: dict, channels, names) -> tuple[np.ndarray, float, list[np.ndarray]]:
    """(times [s], sample step [s], each channel in m/s² weighted by its weighting `names`) of one case."""
    time, step, values = si_channels(histories, record, channels)
    return time, step, [weigh(a, step, name) for a, name in zip(values, names, strict=True)]


def check(path: Path, loaded, spec, key: str) -> None:
    """Acceleration channels, a known quantity, one known weighting (or one per channel) and one positive factor
    per channel; mtvv and crest_factor of one channel."""
    if spec.quantity not in QUANTITIES:
        raise InputError(f"{path}: {key}.quantity: {spec.quantity!r} is not one of {list(QUANTITIES)}")
    check_accelerations(path, loaded, spec, key)
    if spec.quantity in SINGLE_CHANNEL and len(spec.channels) != 1:
        raise InputError(f"{path}: {key}.channels: {spec.quantity} is of one channel, got {len(spec.channels)}")
    names = weightings(spec)
    if len(names) != len(spec.channels):
        raise InputError(
            f"{path}: {key}.weighting: give one weighting or one per channel ({len(spec.channels)}), got {len(names)}"
        )
    for name in names:
        if name not in WEIGHTINGS:
            raise InputError(f"{path}: {key}.weighting: unknown weighting {name!r}; {list(WEIGHTINGS)} are known")
    factors = spec.factors or ()
    if spec.factors is not None and (len(factors) != len(spec.channels) or min(factors) <= 0):
        raise InputError(f"{path}: {key}.factors: give one positive factor k per channel, got {list(factors)}")


def compute(histories, record: dict, spec) -> list[tuple]:
    """(channel(s), window, value, unit) for every window of the case."""
    time, step, weighted = weighted_channels(histories, record, spec.channels, weightings(spec))
    factors = spec.factors or (1.0,) * len(spec.channels)
    label, unit = "+".join(spec.channels), QUANTITIES[spec.quantity]
    rows = []
    for window, inside in zip(record["windows"], window_masks(time, record["windows"]), strict=True):
        parts = [a[inside] for a in weighted]
        rows.append((label, window["name"], _value(spec.quantity, parts, step, factors), unit))
    return rows


def _value(quantity: str, parts: list[np.ndarray], step: float, factors) -> float:
    if quantity == "a_w":
        return iso2631.combined([iso2631.weighted_rms(a) for a in parts], factors, 2)
    if quantity == "vdv":
        return iso2631.combined([iso2631.vibration_dose(a, step) for a in parts], factors, 4)
    if quantity == "mtvv":
        return factors[0] * iso2631.mtvv(parts[0], step)
    return iso2631.crest_factor(parts[0])
