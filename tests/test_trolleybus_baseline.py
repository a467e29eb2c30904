"""The trolleybus at 10 km/h: the paper's signs, its agreement, and the numerical error of the baseline."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from tests.conftest import ROOT
from vdstudy.analysis.extremes import case_extremes
from vdstudy.plan import make_plan
from vdstudy.simulate import run_case

pytestmark = pytest.mark.slow  # workflow runs or long simulations (make test-quick skips them)

STUDY = ROOT / "studies/trolleybus_10kmh_baseline.yaml"


@pytest.fixture(scope="module")
def extremes():
    plan = make_plan(STUDY)
    tables = {}
    for case in plan.cases:
        if case.check == "kinematics":
            continue  # no test here reads the exact-kinematics check, the costliest case (tests/test_kinematics.py)
        histories, record = run_case(plan, case)
        tables[case.name] = case_extremes(histories, record).set_index(["window", "channel"])
    return tables


def paper_cells():
    reference = pd.read_csv(ROOT / "studies/reference/trolleybus_10kmh_simulation_extremes.csv", comment="#")
    for row in reference.itertuples(index=False):
        for channel in reference.columns[2:]:
            yield f"obstacle_{row.obstacle}", channel, row.value, getattr(row, channel)


def test_every_extreme_has_the_papers_sign_and_the_table_agrees_within_2_mm(extremes):
    ours = extremes["baseline"]
    differences = []
    for window, channel, extreme, paper in paper_cells():
        value = ours.loc[(window, channel), extreme]
        assert np.sign(value) == np.sign(paper), (window, channel, extreme, value, paper)
        differences.append(abs(value - paper))
    assert len(differences) == 24
    assert np.mean(differences) < 2.0  # calibrated: 1.1 mm (docs/calibration.md); the issue aims at ≤ 6 mm


def test_ten_times_tighter_accuracy_changes_no_extreme_by_more_than_0_1_mm(extremes):
    change = (extremes["baseline"][["min", "max"]] - extremes["baseline-tight"][["min", "max"]]).abs()
    assert change.to_numpy().max() < 0.1
