"""Per-case metrics (vdstudy.metrics): the extremes and the coefficient of vertical dynamics of one case, against
the extremes table and a computation by hand from the time histories."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from vdstudy.analysis.extremes import case_extremes
from vdstudy.metrics.table import COLUMNS, case_metrics
from vdstudy.schema.study import MetricSpec

RECORD = {
    "case": {"name": "baseline"},
    "windows": [{"name": "obstacle_1", "start": 0.0, "end": 1.0}, {"name": "obstacle_2", "start": 1.0, "end": 2.0}],
    "channels": {"left": {"unit": "kN"}, "right": {"unit": "kN"}},
}


def histories() -> pd.DataFrame:
    """Two wheel forces from a static 10 kN: the left one peaks at 13 kN in the first window, the right one
    drops to 4 kN in the second."""
    time = np.linspace(0.0, 2.0, 201)
    left = 10.0 + 3.0 * np.exp(-(((time - 0.5) / 0.05) ** 2))
    right = 10.0 - 6.0 * np.exp(-(((time - 1.5) / 0.05) ** 2))
    return pd.DataFrame({"time_s": time, "left": left, "right": right})


def test_the_extremes_are_those_of_the_extremes_table():
    table = case_extremes(histories(), RECORD)
    metrics = case_metrics(histories(), RECORD, [], table)
    assert list(metrics.columns) == COLUMNS
    for extreme in ("min", "max"):
        ours = metrics[metrics["metric"] == extreme].reset_index(drop=True)
        assert list(ours["channel"]) == list(table["channel"]) and list(ours["window"]) == list(table["window"])
        assert ours["value"].to_numpy() == pytest.approx(table[extreme].to_numpy(), abs=0)


def test_the_dynamic_coefficient_per_window_by_hand():
    spec = MetricSpec(name="kdv", kind="dynamic_coefficient", channels=("left", "right"))
    metrics = case_metrics(histories(), RECORD, [spec], case_extremes(histories(), RECORD))
    kdv = metrics[metrics["metric"] == "kdv"].set_index("window")
    # window 1 [0, 1) s: the left wheel's 3 kN peak over the static 10 kN; the right wheel's drop comes later
    assert kdv.loc["obstacle_1", "value"] == pytest.approx(0.3, rel=1e-9)
    assert kdv.loc["obstacle_1", "channel"] == "left"
    # window 2, the last, [1, 2] s: the right wheel's 6 kN drop
    assert kdv.loc["obstacle_2", "value"] == pytest.approx(0.6, rel=1e-9)
    assert kdv.loc["obstacle_2", "channel"] == "right"
    left_only = spec.model_copy(update={"channels": ("left",)})
    only_left = case_metrics(histories(), RECORD, [left_only], case_extremes(histories(), RECORD))
    left = only_left[only_left["metric"] == "kdv"].set_index("window")["value"]
    assert left["obstacle_1"] == pytest.approx(0.3, rel=1e-9)  # 3 kN over the static 10 kN
    assert left["obstacle_2"] == pytest.approx(3.0 * np.exp(-((0.5 / 0.05) ** 2)) / 10.0, abs=1e-12)  # its tail
    assert set(kdv["unit"]) == {"-"}


def test_iso2631_metrics_of_a_sine_through_the_whole_chain():
    """A 4 Hz sine of 150 cm/s² in a seat channel in cm/s^2, weighted by Wk from rest: in the late window (the
    start-up has died away) a_w = MTVV = A |Wk(4 Hz)| / √2 in m/s², VDV = A |Wk| (3T/8)^¼, crest factor √2; over
    two channels with k = 1.4 and 1, a_v = √(1.4² + 1) a_w."""
    from vdstudy.comfort.weighting import WEIGHTINGS

    time = np.arange(0.0, 40.0, 1e-3)
    seat = 150.0 * np.sin(2 * np.pi * 4.0 * time)
    histories = pd.DataFrame({"time_s": time, "seat": seat, "floor": seat})
    record = {
        "case": {"name": "sine"},
        "windows": [{"name": "start", "start": 0.0, "end": 10.0}, {"name": "late", "start": 10.0, "end": 40.0}],
        "channels": {"seat": {"unit": "cm/s^2"}, "floor": {"unit": "cm/s^2"}},
    }
    amplitude = 1.5 * abs(WEIGHTINGS["Wk"].response(np.array([4.0]))[0])  # m/s²
    assert amplitude == pytest.approx(1.5 * 0.967, rel=2e-3)  # ISO 2631-1 Table 3: Wk(4 Hz) = 0.967
    specs = [
        MetricSpec(name=quantity, kind="iso2631", channels=("seat",), quantity=quantity, weighting="Wk")
        for quantity in ("a_w", "mtvv", "vdv", "crest_factor")
    ]
    specs.append(
        MetricSpec(
            name="a_v",
            kind="iso2631",
            channels=("seat", "floor"),
            quantity="a_w",
            weighting=("Wk", "Wk"),
            factors=(1.4, 1.0),
        )
    )
    metrics = case_metrics(histories, record, specs, case_extremes(histories, record))
    late = metrics[metrics["window"] == "late"].set_index("metric")
    assert late.loc["a_w", "value"] == pytest.approx(amplitude / np.sqrt(2), rel=2e-3)
    assert late.loc["mtvv", "value"] == pytest.approx(amplitude / np.sqrt(2), rel=2e-3)
    assert late.loc["vdv", "value"] == pytest.approx(amplitude * (3 * 30.0 / 8) ** 0.25, rel=2e-3)
    assert late.loc["crest_factor", "value"] == pytest.approx(np.sqrt(2), rel=2e-3)
    assert late.loc["a_v", "value"] == pytest.approx(np.sqrt(1.4**2 + 1) * amplitude / np.sqrt(2), rel=2e-3)
    assert late.loc["a_v", "channel"] == "seat+floor"
    assert dict(late.drop(index=["min", "max"])["unit"]) == {
        "a_w": "m/s^2",
        "mtvv": "m/s^2",
        "vdv": "m/s^1.75",
        "crest_factor": "-",
        "a_v": "m/s^2",
    }
