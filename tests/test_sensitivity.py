"""Relative sensitivities (eq. 5 of Polach & Hajžman 2008) against closed forms, through the study pipeline."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
import yaml

from tests.conftest import one_dof
from vdstudy.analysis.extremes import case_extremes
from vdstudy.kinds.sensitivity.analysis import check_findings, main_step, ranking, sensitivities
from vdstudy.kinds.sensitivity.report import metrics_table_html
from vdstudy.metrics.table import case_metrics
from vdstudy.plan import make_plan
from vdstudy.schema.findings import Finding
from vdstudy.simulate import run_case

MASS, STIFFNESS, DAMPING, OFFSET = 100.0, 40e3, 800.0, 0.02  # kg, N/m, N s/m, m: ζ = 0.2


def one_dof_study(write_yaml, scheme: str, step: float = 0.01, metrics=()):
    """The 1-DOF oscillator's sensitivity study; with `metrics`, the vehicle also has the spring's force channel
    `spring_force` [N]."""
    vehicle = one_dof(write_yaml, damping=f"{DAMPING} N s/m", groups=("k", "c"), channel="deflection")
    if metrics:
        data = yaml.safe_load(vehicle.read_text())
        data["channels"].append({"name": "spring_force", "kind": "element_force", "element": "spring", "unit": "N"})
        vehicle.write_text(yaml.safe_dump(data, sort_keys=False))
    return write_yaml(
        f"sensitivity_{scheme}.yaml",
        {
            "metrics": list(metrics),
            "title": "1-DOF free oscillation",
            "kind": "sensitivity",
            "vehicle": str(vehicle),
            "excitation": {
                "kind": "initial_offset",
                "offsets": [{"joint": "guide", "offset": f"{OFFSET * 1e3} mm"}],
                "duration": "0.5 s",
            },
            "solver": {"accuracy": 1e-9, "max_step": "1 ms", "output_step": "0.05 ms"},
            "verify_accuracy": False,
            "verify_kinematics": False,
            "sensitivity": {
                "parameters": ["k", "c"],
                "relative_step": step,
                "scheme": scheme,
                "step_study": {"parameter": "c", "steps": [0.01, 0.05, 0.1]},
            },
        },
    )


def run_in_process(study) -> tuple:
    plan = make_plan(study)
    frames = []
    for case in plan.cases:
        histories, record = run_case(plan, case)
        frames.append(case_metrics(histories, record, plan.loaded.study.metrics, case_extremes(histories, record)))
    return plan, sensitivities(plan, pd.concat(frames, ignore_index=True))


def as_metrics(extremes: pd.DataFrame) -> pd.DataFrame:
    """A metrics table (metrics min and max) of an extremes table with columns case, channel, window, min, max."""
    long = extremes.melt(["case", "channel", "window", "unit"], ["min", "max"], var_name="metric")
    return long[["case", "metric", "channel", "window", "value", "unit"]]


@pytest.mark.parametrize("scheme", ["forward", "central"])
def test_sensitivity_of_the_overshoot_matches_the_analytic_derivative(write_yaml, scheme):
    plan, table = run_in_process(one_dof_study(write_yaml, scheme))
    zeta = DAMPING / (2 * np.sqrt(STIFFNESS * MASS))
    # first undershoot after release: x_min = −x0 exp(−π ζ / sqrt(1 − ζ²)); ζ ∝ c k^(−1/2)
    d_log_overshoot_d_zeta = -np.pi / (1 - zeta**2) ** 1.5
    expected = {"k": d_log_overshoot_d_zeta * (-zeta / 2), "c": d_log_overshoot_d_zeta * zeta}
    rows = main_step(table, plan).set_index(["parameter", "metric"])
    for parameter, value in expected.items():
        assert rows.loc[(parameter, "min"), "relative_sensitivity"] == pytest.approx(value, rel=0.02)
        assert abs(rows.loc[(parameter, "max"), "relative_sensitivity"]) < 1e-6  # the initial offset itself
    assert not rows["flagged"].any()


def test_sensitivity_of_a_metric_matches_the_analytic_derivative(write_yaml):
    kdv = {"name": "kdv", "kind": "dynamic_coefficient", "channels": ["spring_force"]}
    plan, table = run_in_process(one_dof_study(write_yaml, "central", metrics=[kdv]))
    zeta = DAMPING / (2 * np.sqrt(STIFFNESS * MASS))
    # F = k x and F(0) = k x0: K_dv = (x0 − x_min) / x0 = 1 + D with D = exp(−π ζ / sqrt(1 − ζ²)) the first
    # undershoot ratio, so d ln K_dv = D / (1 + D) · d ln D, and d ln D / d ln ζ = −π ζ / (1 − ζ²)^1.5
    overshoot = np.exp(-np.pi * zeta / np.sqrt(1 - zeta**2))
    d_log_kdv_d_log_zeta = overshoot / (1 + overshoot) * -np.pi * zeta / (1 - zeta**2) ** 1.5
    rows = main_step(table, plan).set_index(["parameter", "metric", "channel"])
    assert rows.loc[("c", "kdv", "spring_force"), "baseline"] == pytest.approx(1 + overshoot, rel=1e-4)
    s_c, s_k = (rows.loc[(p, "kdv", "spring_force"), "relative_sensitivity"] for p in ("c", "k"))
    assert s_c == pytest.approx(d_log_kdv_d_log_zeta, rel=0.02)
    assert s_k == pytest.approx(-d_log_kdv_d_log_zeta / 2, rel=0.02)
    # the extremes are there as before (a force's in N), and only they enter the ranking
    assert (
        rows.loc[("c", "min", "deflection"), "unit"] == "mm" and rows.loc[("c", "min", "spring_force"), "unit"] == "N"
    )
    extremes = main_step(table, plan).query("metric in ['min', 'max']")
    by_hand = extremes.groupby("parameter")["relative_sensitivity"].apply(lambda s: s.abs().mean())
    assert ranking(main_step(table, plan)).to_dict() == pytest.approx(by_hand.to_dict())
    # the report's table of the metrics: one row (kdv, its channel, its window), S per parameter
    html = metrics_table_html(main_step(table, plan), {"spring_force": "spring force"}, ["k", "c"])
    assert "spring force" in html and f"{s_c:+.3f}" in html and f"{s_k:+.3f}" in html and ">min<" not in html


def test_step_study_and_flags(write_yaml):
    plan, table = run_in_process(one_dof_study(write_yaml, "forward"))
    steps = table[(table.parameter == "c") & (table.metric == "min")].set_index("relative_step")
    assert list(steps.index) == [0.01, 0.05, 0.1]
    # the forward difference drifts away from the derivative as the step grows (curvature of y(c))
    s = steps["relative_sensitivity"]
    assert abs(s[0.1] - s[0.01]) > abs(s[0.05] - s[0.01]) > 0
    assert list(ranking(main_step(table, plan)).index) == ["c", "k"]


def test_baselines_near_zero_are_flagged_not_divided(write_yaml, tmp_path):
    study = one_dof_study(write_yaml, "forward")
    plan = make_plan(study)
    extremes = pd.DataFrame(
        [
            {"case": case, "channel": "deflection", "window": "free_oscillation", "min": low, "max": high, "unit": "mm"}
            for case, low, high in [
                ("baseline", -0.0004, 20.0),
                ("k+0.01", -0.0005, 20.0),
                ("c+0.01", -0.0003, 20.0),
                ("c+0.05", -0.0003, 20.0),
                ("c+0.1", -0.0002, 20.0),
            ]
        ]
    )
    table = sensitivities(plan, as_metrics(extremes)).set_index(["parameter", "metric", "relative_step"])
    assert table.loc[("k", "min", 0.01), "flagged"] and np.isnan(table.loc[("k", "min", 0.01), "relative_sensitivity"])
    assert not table.loc[("k", "max", 0.01), "flagged"]


def test_findings_compare_mean_absolute_sensitivities(write_yaml):
    plan, table = run_in_process(one_dof_study(write_yaml, "forward"))
    finding = Finding.model_validate(
        {
            "claim": "damping matters more than stiffness",
            "larger": {"parameters": ["c"]},
            "smaller": {"parameters": ["k"]},
        }
    )
    (result,) = check_findings(main_step(table, plan), [finding])
    assert result["holds"] and result["larger"] == pytest.approx(2 * result["smaller"], rel=0.05)


def test_a_failed_perturbed_case_keeps_its_rows_and_says_why(write_yaml):
    plan = make_plan(one_dof_study(write_yaml, "forward"))
    extremes = pd.DataFrame(
        [
            {
                "case": case,
                "channel": "deflection",
                "window": "free_oscillation",
                "min": -10.0,
                "max": 20.0,
                "unit": "mm",
            }
            for case in ("baseline", "c+0.01", "c+0.05", "c+0.1")  # k+0.01 failed: no extremes
        ]
    )
    table = sensitivities(plan, as_metrics(extremes))
    failed = table[table.parameter == "k"]
    assert len(failed) == 2 and failed["relative_sensitivity"].isna().all()
    assert (failed["note"] == "case k+0.01 did not complete").all()
    assert (table[table.parameter == "c"]["note"] == "").all()
