"""Metric kind `road_holding`: how well the wheels keep their load, and how much suspension travel they use, per
window (the largest over the metric's channels; the row names the channel where it occurs):

- `load_ratio` [-] of tire-force channels: the dynamic wheel-load ratio σ(F − F_static) / F_static, with the
  standard deviation over the window's samples and F_static the force at t = 0 (every run starts from the
  static equilibrium);
- `time_off` [s] of tire-force channels: the time the tire carries no load (F ≤ 0) in the window;
- `travel_rms` [m] of element-deflection or relative-displacement channels: the r.m.s. of the travel from
  static equilibrium;
- `travel_used` [-] of the same channels: max |travel| over the available travel from static to the stop, the
  option `travel` (the same in compression and rebound).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from vdstudy.metrics import si_channels, window_masks
from vdstudy.schema.errors import InputError

OPTIONS = ("quantity", "travel")
QUANTITIES = {"load_ratio": "-", "time_off": "s", "travel_rms": "m", "travel_used": "-"}
TRAVEL = ("element_deflection", "relative_displacement")  # channels of a travel: displacements from static
CHANNEL_KIND = {
    "load_ratio": ("element_force",),
    "time_off": ("element_force",),
    "travel_rms": TRAVEL,
    "travel_used": TRAVEL,
}


WORDS = {
    "load_ratio": "dynamic tire-load ratio σ(F − F_static) / F_static",
    "time_off": "time off the road [s]",
    "travel_rms": "r.m.s. suspension travel [m]",
    "travel_used": "share of the available travel used",
}


def describe(spec) -> str:
    travel = f" (available travel {spec.travel * 1e3:g} mm)" if spec.travel is not None else ""
    return f"{WORDS[spec.quantity]}{travel}, the largest of " + ", ".join(spec.channels)


def check(path: Path, loaded, spec, key: str) -> None:
    """A known quantity on channels of its kind (tire forces for the load quantities: a tire_contact element);
    `travel` given for travel_used only, and positive."""
    if spec.quantity not in QUANTITIES:
        raise InputError(f"{path}: {key}.quantity: {spec.quantity!r} is not one of {list(QUANTITIES)}")
    wanted = CHANNEL_KIND[spec.quantity]
    for i, name in enumerate(spec.channels):
        channel = loaded.vehicle.channel(name)
        tire = channel.kind == "element_force" and loaded.vehicle.element(channel.element).kind == "tire_contact"
        if channel.kind not in wanted or (channel.kind == "element_force" and not tire):
            what = (
                "the force of a tire_contact element" if wanted != TRAVEL else "a deflection or relative displacement"
            )
            raise InputError(f"{path}: {key}.channels[{i}]: {spec.quantity} needs {what}; {name!r} is not one")
    if (spec.quantity == "travel_used") != (spec.travel is not None):
        raise InputError(f"{path}: {key}.travel: give the available travel for travel_used, and only for it")
    if spec.travel is not None and spec.travel <= 0:
        raise InputError(f"{path}: {key}.travel: the available travel must be positive, got {spec.travel} m")


def compute(histories, record: dict, spec) -> list[tuple]:
    """(channel of the largest value, window, value, unit) for every window of the case."""
    time, step, series = si_channels(histories, record, spec.channels)
    rows = []
    for window, inside in zip(record["windows"], window_masks(time, record["windows"]), strict=True):
        values = [_value(spec, s[inside], s[0], step) for s in series]
        largest = int(np.argmax(values))
        rows.append((spec.channels[largest], window["name"], values[largest], QUANTITIES[spec.quantity]))
    return rows


def _value(spec, samples: np.ndarray, static: float, step: float) -> float:
    if spec.quantity == "load_ratio":
        return float(np.std(samples - static) / abs(static))
    if spec.quantity == "time_off":
        return float(np.count_nonzero(samples <= 0.0) * step)
    if spec.quantity == "travel_rms":
        return float(np.sqrt(np.mean(np.square(samples))))
    return float(np.max(np.abs(samples)) / spec.travel)
