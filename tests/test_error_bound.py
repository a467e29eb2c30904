"""The report's numerical-error bound of the extremes holds against a converged answer (quarter car, two
obstacles, 10 and 43 km/h; at 43 km/h the tire lifts off)."""

from __future__ import annotations

from dataclasses import replace

import pandas as pd
import pytest

from tests.conftest import ROOT
from vdstudy.analysis.extremes import case_extremes
from vdstudy.metrics.table import case_metrics
from vdstudy.plan import make_plan
from vdstudy.report.tables import CHECK_ERROR_RATIO, accuracy_checks
from vdstudy.simulate import run_case

pytestmark = pytest.mark.slow

# Accuracy 1e-9 with output every 0.01 ms differs from 1e-10 every 0.005 ms by at most 2.2e-7 (mm, kN) at 43 km/h,
# 1e4 times less than the errors it measures here.
CONVERGED = {"accuracy": 1e-9, "output_step": 1e-5}


def _extremes(plan, case) -> pd.DataFrame:
    return _results(plan, case)[0]


def _results(plan, case) -> tuple[pd.DataFrame, pd.DataFrame]:
    """(extremes, metrics) of one case."""
    histories, record = run_case(plan, case)
    extremes = case_extremes(histories, record)
    return extremes, case_metrics(histories, record, plan.loaded.study.metrics, extremes)


def _kdv(metrics: pd.DataFrame) -> pd.Series:
    return metrics[metrics["metric"] == "kdv"].set_index("window")["value"]


@pytest.mark.parametrize("speed", ["10 km/h", "43 km/h"])
def test_the_stated_bound_holds_against_the_converged_answer_and_the_old_statement_does_not(tmp_path, speed):
    study = (ROOT / "tests/fixtures/quarter_car_two_obstacles.yaml").read_text()
    study = study.replace("../../vehicles/", f"{ROOT}/vehicles/").replace("speed: 30 km/h", f"speed: {speed}")
    (tmp_path / "study.yaml").write_text(study + "verify_kinematics: false\n")
    plan = make_plan(tmp_path / "study.yaml")
    main, tight = plan.case("baseline"), plan.case("baseline-tight")
    assert (tight.accuracy, tight.output_step) == pytest.approx((main.accuracy / 10, main.output_step / 10))
    (main_extremes, main_metrics), (tight_extremes, tight_metrics) = _results(plan, main), _results(plan, tight)
    extremes = pd.concat([main_extremes, tight_extremes], ignore_index=True)
    converged_extremes, converged_metrics = _results(plan, replace(main, **CONVERGED))
    converged = converged_extremes.set_index(["channel", "window"])
    ours = extremes[extremes["case"] == "baseline"].set_index(["channel", "window"])
    checked = extremes[extremes["case"] == "baseline-tight"].set_index(["channel", "window"])
    error = (ours[["min", "max"]] - converged[["min", "max"]]).abs()
    bound = (ours[["min", "max"]] - checked[["min", "max"]]).abs() / (1 - CHECK_ERROR_RATIO)
    # every extreme whose error is not tiny is within its own bound; where an error is tiny the rerun's own error
    # need not be below ρ times it (43 km/h: 0.0005 mm against its own 0.00049, a twentieth of the stated bound)
    large = error > 0.1 * bound.to_numpy().max()
    assert large.to_numpy().sum() >= 2 and ((error <= bound + 1e-9) | ~large).all().all(), pd.concat(
        {"error": error, "bound": bound}, axis=1
    )
    # the report states, per unit, the largest of these bounds, and every extreme's error is within it
    labels = {name: name for name in plan.loaded.channels}
    (check,) = accuracy_checks(plan, extremes, labels, pd.concat([main_metrics, tight_metrics], ignore_index=True))
    *per_unit, kdv = check.largest_changes
    stated = {change.unit: change.size for change in per_unit}
    # the coefficient of vertical dynamics of the tire force, per window: its bound holds too
    assert kdv.cell.startswith("kdv, obstacle_")
    kdv_error = (_kdv(main_metrics) - _kdv(converged_metrics)).abs().max()
    assert kdv_error <= kdv.size and kdv.size < 1.5e-3  # about 0.1 % of K_dv (1.1 at 10 km/h, 2.8 at 43)
    units = ours["unit"]
    for unit in stated:
        assert stated[unit] == pytest.approx(bound[units == unit].to_numpy().max(), rel=1e-12)
        assert error[units == unit].to_numpy().max() <= stated[unit]
    # the first round's statement, a rerun at 10× tighter accuracy but the same output step, missed the sampling
    # error: its largest change is below the true error of the suspension's extremes
    same_step = _extremes(plan, replace(tight, output_step=main.output_step)).set_index(["channel", "window"])
    old = (ours[["min", "max"]] - same_step[["min", "max"]]).abs()
    length = units == "mm"
    assert old[length].to_numpy().max() < error[length].to_numpy().max()
