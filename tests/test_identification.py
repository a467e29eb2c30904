"""Study kind identification: recovery of known quarter-car parameters, statistics, targets and bad input."""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

from tests.conftest import ROOT, one_dof
from vdstudy.analysis.extremes import case_extremes
from vdstudy.cases import Case
from vdstudy.kinds.identification.fit import estimate_statistics
from vdstudy.kinds.identification.run import identify
from vdstudy.plan import make_plan
from vdstudy.report.render import render_report
from vdstudy.scaling import scaled_vehicle
from vdstudy.schema.errors import InputError
from vdstudy.simulate import run_case

TRUTH = {"tire_stiffness": 1.15, "suspension_damping": 0.8}
CHANNELS = ["suspension_deflection", "body_displacement"]
TRACK = {
    "kind": "obstacle_track",
    "obstacles": [{"position": "1 m", "side": "both"}, {"position": "6 m", "side": "both"}],
    "run_out": "3 m",
}


def quarter_car_study(write_yaml, kind: str = "baseline", **blocks) -> Path:
    study = {
        "title": f"quarter car {kind}",
        "kind": kind,
        "vehicle": str(ROOT / "vehicles/quarter_car.yaml"),
        "speed": "30 km/h",
        "excitation": TRACK,
        "channels": CHANNELS,
        "verify_kinematics": False,
        **blocks,
    }
    return write_yaml(f"{kind}.yaml", study)


def identification_block(**targets) -> dict:
    return {
        "stages": [
            {
                "name": "suspension",
                "parameters": [
                    {"name": "tire", "group": "tire_stiffness", "lower": 0.5, "upper": 2.0},
                    {"name": "damper", "group": "suspension_damping", "lower": 0.5, "upper": 2.0},
                ],
                "targets": {"file": "targets.csv", "layout": "extremes_table", "unit": "mm", **targets},
            }
        ]
    }


@pytest.fixture
def measured(write_yaml, tmp_path) -> pd.DataFrame:
    """The 'measurement': extremes of the quarter car with the TRUTH factors, as an obstacle,value table [mm]."""
    plan = make_plan(quarter_car_study(write_yaml))
    extremes = case_extremes(*run_case(plan, Case(name="truth", accuracy=1e-5, scales=TRUTH)))
    table = extremes.melt(id_vars=["window", "channel"], value_vars=["min", "max"], var_name="value", value_name="mm")
    table["obstacle"] = table["window"].str.removeprefix("obstacle_").astype(int)
    return table.pivot(index=["obstacle", "value"], columns="channel", values="mm").reset_index()


def run_identification(write_yaml, tmp_path, table: pd.DataFrame, workers: int = 2, **targets) -> pd.DataFrame:
    table.to_csv(tmp_path / "targets.csv", index=False)
    study = quarter_car_study(write_yaml, "identification", identification=identification_block(**targets))
    identify(study, tmp_path / "results", workers=workers)
    return pd.read_csv(tmp_path / "results/identification.csv").set_index("group")


@pytest.mark.slow
def test_recovers_known_parameters_without_noise(write_yaml, tmp_path, measured):
    result = run_identification(write_yaml, tmp_path, measured)
    for group, true in TRUTH.items():
        assert result.loc[group, "initial"] == 1.0
        assert result.loc[group, "identified"] == pytest.approx(true, rel=0.02)
    targets = pd.read_csv(tmp_path / "results/identification_targets.csv")
    assert len(targets) == 8 and set(targets["set"]) == {"fit"}
    assert targets["difference_identified"].abs().max() < 0.1 * targets["difference_initial"].abs().max()
    history = pd.read_csv(tmp_path / "results/identification_history.csv")
    assert history["best_cost"].is_monotonic_decreasing and history["cost"].iloc[-1] < history["cost"].iloc[0]
    summary = json.loads((tmp_path / "results/identification.json").read_text())["stages"][0]
    assert summary["degrees_of_freedom"] == 6 and summary["cost_identified"] < 1e-3 * summary["cost_initial"]


@pytest.mark.slow
def test_speculative_jacobians_change_the_rounds_not_the_result(write_yaml, tmp_path, measured):
    """With 3 workers for 2 factors every trial point is simulated with its Jacobian columns."""
    two = run_identification(write_yaml, tmp_path, measured, workers=2)
    (tmp_path / "results").rename(tmp_path / "two")  # and its cache with it
    three = run_identification(write_yaml, tmp_path, measured, workers=3)
    assert three.equals(two)
    summaries = [json.loads((tmp_path / n / "identification.json").read_text()) for n in ("two", "results")]
    plain, speculative = (s["stages"][0] for s in summaries)
    assert speculative["point_evaluations"] == plain["point_evaluations"]
    assert speculative["simulations"] >= plain["simulations"]  # the columns of rejected trial points are wasted


@pytest.mark.slow
def test_noisy_measurement_is_recovered_within_the_reported_confidence(write_yaml, tmp_path, measured):
    noisy = measured.copy()
    noise = np.random.default_rng(7).normal(0.0, 0.5, size=(len(noisy), len(CHANNELS)))  # 0.5 mm
    noisy[CHANNELS] += noise
    result = run_identification(write_yaml, tmp_path, noisy, fit={"windows": ["obstacle_1", "obstacle_2"]})
    for group, true in TRUTH.items():
        row = result.loc[group]
        assert row["ci_low"] <= true <= row["ci_high"], row
        assert 0 < row["std_error"] < 0.1  # informative, not vacuous
    correlation = pd.read_csv(tmp_path / "results/identification_correlation.csv")
    assert np.allclose(correlation.loc[correlation["parameter"] == correlation["other"], "correlation"], 1.0)


@pytest.mark.slow
def test_validation_targets_are_compared_but_not_fitted(write_yaml, tmp_path, measured):
    skewed = measured.copy()
    skewed.loc[skewed["obstacle"] == 2, CHANNELS] += 20.0  # a 'measurement' the model cannot meet
    run_identification(
        write_yaml, tmp_path, skewed, fit={"windows": ["obstacle_1"]}, validate={"windows": ["obstacle_2"]}
    )
    targets = pd.read_csv(tmp_path / "results/identification_targets.csv")
    fit, validate = (targets[targets["set"] == s]["difference_identified"].abs() for s in ("fit", "validate"))
    assert fit.max() < 0.5 and validate.min() > 10.0


def test_statistics_match_linear_regression():
    rng = np.random.default_rng(3)
    x = np.linspace(0.0, 1.0, 20)
    y = 2.0 + 3.0 * x + rng.normal(0.0, 0.1, x.size)
    coefficients, covariance = np.polyfit(x, y, 1, cov=True)
    jacobian = np.column_stack([x, np.ones_like(x)])  # model a·x + b
    residuals = jacobian @ coefficients - y
    std_error, correlation, dof = estimate_statistics(jacobian, residuals)
    assert dof == 18
    assert std_error == pytest.approx(np.sqrt(np.diag(covariance)), rel=1e-9)
    assert correlation[0, 1] == pytest.approx(covariance[0, 1] / np.sqrt(covariance[0, 0] * covariance[1, 1]))


def test_side_scaling_changes_only_that_side():
    vehicle = make_plan(ROOT / "studies/trolleybus_43kmh_damper_variants.yaml").loaded.variants["measured"]
    law = vehicle.element("damper_rear_left").damping
    scaled = scaled_vehicle(vehicle, {"Sha_rear@rebound": 0.5}).element("damper_rear_left").damping
    v, f = law.as_table()
    v2, f2 = scaled.as_table()
    assert np.array_equal(v, v2)
    assert np.allclose(f2[v > 0], 0.5 * f[v > 0]) and np.array_equal(f2[v <= 0], f[v <= 0])
    front = scaled_vehicle(vehicle, {"Sha_rear@rebound": 0.5}).element("damper_front_left").damping
    assert np.array_equal(front.as_table()[1], vehicle.element("damper_front_left").damping.as_table()[1])
    bilinear = make_plan(ROOT / "studies/trolleybus_43kmh_damper_variants.yaml").loaded.variants["bilinear"]
    law = bilinear.element("damper_rear_left").damping
    compressed = law.scaled_side(2.0, "compression")
    assert compressed.compression.reference.force == 2 * law.compression.reference.force
    assert compressed.rebound == law.rebound


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (lambda b, t: b["stages"][0]["targets"].update(file="missing.csv"), "targets.file: "),
        (lambda b, t: b["stages"][0]["parameters"][0].update(group="nope"), "parameters[0].group: 'nope' is not"),
        (
            lambda b, t: b["stages"][0]["parameters"][1].update(part="rebound"),
            "parameters[1].part: rebound scaling needs bilinear or table laws",
        ),
        (lambda b, t: b["stages"][0]["parameters"][0].update(initial=3.0), "lower ≤ initial ≤ upper"),
        (lambda b, t: t.__setitem__("obstacle", t["obstacle"] + 5), "window 'obstacle_6' is not one of"),
        (lambda b, t: b["stages"][0]["targets"].update(unit="kN"), "'kN' does not fit channel"),
        (
            lambda b, t: b["stages"][0]["targets"].update(fit={"windows": ["obstacle_1"]}, validate={}),
            "selected both to fit and to validate",
        ),
        (lambda b, t: b["stages"][0]["targets"].update(fit={"windows": ["obstacle_9"]}), "fit: selects no target"),
        (lambda b, t: b["stages"][0].update(variant="laden"), "variant: 'laden' is not a variant"),
    ],
)
def test_bad_identification_input_names_file_and_key(write_yaml, tmp_path, change, message):
    table = pd.DataFrame(
        {"obstacle": [1, 1, 2, 2], "value": ["min", "max"] * 2, "suspension_deflection": [-1.0, 1, -1, 1]}
    )
    block = identification_block()
    change(block, table)
    table.to_csv(tmp_path / "targets.csv", index=False)
    study = quarter_car_study(write_yaml, "identification", identification=block)
    with pytest.raises(InputError) as error:
        make_plan(study)
    assert str(study) in str(error.value) or "targets.csv" in str(error.value) or "missing.csv" in str(error.value)
    assert message in str(error.value)


@pytest.mark.slow
def test_identification_runs_in_the_workflow_and_replays_its_cached_simulations(write_yaml, tmp_path, measured):
    from tests.workflow import LOCAL, SNAKEMAKE

    measured.to_csv(tmp_path / "targets.csv", index=False)
    quarter_car_study(write_yaml, "identification", identification=identification_block())
    (tmp_path / "identification.yaml").rename(tmp_path / "study.yaml")
    command = [*SNAKEMAKE, *LOCAL, "--config", "studies=study.yaml"]

    def run(*extra: str) -> dict:
        done = subprocess.run([*command, *extra], cwd=tmp_path, capture_output=True, text=True, timeout=600)
        assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
        return json.loads((tmp_path / "results/study/identification.json").read_text())["stages"][0]

    first = run()
    assert first["simulations"] > 4
    report = (tmp_path / "results/study/report.html").read_text()
    identified = pd.read_csv(tmp_path / "results/study/identification.csv").set_index("group")
    assert f"{identified.loc['tire_stiffness', 'identified']:.4g}" in report and "Stage suspension" in report
    assert (tmp_path / "results/study/report.pdf").stat().st_size > 10_000
    assert "study" in (tmp_path / "results/index.html").read_text()
    second = run("--forcerun", "identify")  # the job reruns: every simulation is cached
    assert second["simulations"] == 0 and second["point_evaluations"] == first["point_evaluations"]
    assert pd.read_csv(tmp_path / "results/study/identification.csv").set_index("group").equals(identified)


def test_a_stage_variant_that_removes_an_identified_group_is_an_error(tmp_path):
    study = (ROOT / "studies/bogie_angular_stiffness_identification.yaml").read_text()
    study = study.replace("../vehicles/", f"{ROOT}/vehicles/").replace(
        "file: reference/", f"file: {ROOT}/studies/reference/"
    )
    study = study.replace("variant: stage3", "variant: stage1")  # stage 1 has no leashes (stage 2's) and no ties
    (tmp_path / "bogie.yaml").write_text(study)
    with pytest.raises(
        InputError,
        match=r"stages\[2\]\.variant: variant 'stage1' removes force element 'leash_left', which parameter group 'lea",
    ):
        make_plan(tmp_path / "bogie.yaml")


@pytest.mark.slow
def test_bogie_stages_meet_table_1_within_3_percent(tmp_path):
    """The 2017 paper's Table 1: K_phi fitted per stage; X and phi, which follow from K_phi (set `derived`, never
    called held out), within 3 % of the bench test."""
    identify(ROOT / "studies/bogie_angular_stiffness_identification.yaml", tmp_path, workers=1)
    targets = pd.read_csv(tmp_path / "identification_targets.csv")
    discrepancy = (targets["identified"] / targets["measured"] - 1).abs()
    assert len(targets) == 9 and (discrepancy <= 0.03).all(), targets
    fitted = targets[targets["set"] == "fit"]
    assert (fitted["target"] == "K_phi_kNm_per_rad").all() and (discrepancy[fitted.index] < 1e-4).all()
    assert set(targets.loc[targets["set"] != "fit", "set"]) == {"derived"}
    parameters = pd.read_csv(tmp_path / "identification.csv")
    assert list(parameters["parameter"]) == ["wedges", "leashes", "ties"]
    assert parameters["identified"].between(0.5, 2.0).all()  # the first estimates were within a factor 2
    render_report(ROOT / "studies/bogie_angular_stiffness_identification.yaml", tmp_path, tmp_path / "report.html")
    html = (tmp_path / "report.html").read_text()
    assert "Table 1. Measured values and the identified model per stage" in html
    assert html.count("discrepancy [%]") == 3 and html.count("<td>+0.00</td>") == 3  # K_phi of each stage
    assert "(held out)" not in html and "(derived)" in html and "check the table's" in " ".join(html.split())
    for k_t in parameters["identified"].iloc[2:] * 3000.0:  # the file's first estimate of the tie stiffness
        assert f"{k_t:.4g} kN/m (from 3000)" in html


def test_a_failing_simulation_is_recorded_and_reported_not_dropped(write_yaml, tmp_path, measured, monkeypatch, capsys):
    from concurrent.futures import ThreadPoolExecutor

    import vdstudy.simulate
    from vdstudy.cli import main
    from vdstudy.report.index import render_index
    from vdstudy.report.summary import write_summary

    def failing(plan, case):
        raise RuntimeError("the integrator failed at t = 0.5000 s")

    monkeypatch.setattr(vdstudy.simulate, "run_case", failing)
    monkeypatch.setattr("vdstudy.kinds.identification.run.ProcessPoolExecutor", ThreadPoolExecutor)  # in this process
    measured.to_csv(tmp_path / "targets.csv", index=False)
    study = quarter_car_study(write_yaml, "identification", identification=identification_block())
    results = tmp_path / "results/identification"
    assert main(["drive", "--study", str(study), "--results", str(results), "--workers", "1"]) == 0
    summary = json.loads((results / "identification.json").read_text())
    assert summary["status"] == "failed" and summary["stage_status"] == {"suspension": "failed"}
    assert (
        "stage suspension: case with scales {'tire_stiffness': 1.0, 'suspension_damping': 1.0} failed"
        in (summary["reason"])
    )
    assert "the integrator failed at t = 0.5000 s" in summary["reason"] and "failed" in capsys.readouterr().err
    assert pd.read_csv(results / "identification.csv").empty  # no stage completed: no estimate, only headers
    render_report(study, results, results / "report.html")
    assert "The identification did not complete: stage suspension" in (results / "report.html").read_text()
    write_summary(make_plan(study), results / "summary.json")
    render_index(tmp_path / "results", tmp_path / "results/index.html")
    assert "1 failed" in (tmp_path / "results/index.html").read_text()


@pytest.mark.slow
def test_trolleybus_rebound_fit_improves_the_held_out_obstacle(tmp_path):
    """The 2005 paper's next step: softer rebound fitted on obstacles 1-2 also agrees better on obstacle 3, and
    over all 24 values better than the paper's own models (MAE 9.8-11.6 mm)."""
    identify(ROOT / "studies/trolleybus_43kmh_rear_damper_identification.yaml", tmp_path, workers=2)
    targets = pd.read_csv(tmp_path / "identification_targets.csv")
    mae = targets.groupby("set")[["difference_initial", "difference_identified"]].agg(lambda d: d.abs().mean())
    assert set(targets.loc[targets["set"] == "validate", "window"]) == {"obstacle_3"}
    assert mae.loc["validate", "difference_identified"] < 0.8 * mae.loc["validate", "difference_initial"]
    assert targets["difference_identified"].abs().mean() < 9.8
    parameters = pd.read_csv(tmp_path / "identification.csv").set_index("parameter")
    assert (parameters["identified"] < 1.0).all()  # less steep rebound, front and rear
    assert (targets["identified_tight"] - targets["identified"]).abs().max() < 0.1  # mm: above the numerical noise


MASS, STIFFNESS, ZETA = 100.0, 40e3, 0.3  # the 1-DOF oscillator of tests/fixtures, the damping ratio "measured"
KDV_TARGET = {"column": "K_dv", "unit": "-", "metric": "kdv"}


def kdv_identification_study(write_yaml, tmp_path, target: dict = KDV_TARGET) -> Path:
    """The 1-DOF oscillator (1000 N s/m) released from 20 mm, its damping fitted to the K_dv of its spring force
    at ζ = 0.3: K_dv = 1 + D, D = exp(−π ζ / sqrt(1 − ζ²)) the first undershoot ratio (bench.csv)."""
    vehicle = one_dof(write_yaml, damping="1000 N s/m", groups=("k", "c"), channel="deflection")
    data = yaml.safe_load(vehicle.read_text())
    data["channels"].append({"name": "spring_force", "kind": "element_force", "element": "spring", "unit": "N"})
    vehicle.write_text(yaml.safe_dump(data, sort_keys=False))
    kdv = 1 + np.exp(-np.pi * ZETA / np.sqrt(1 - ZETA**2))
    (tmp_path / "bench.csv").write_text(f"run,K_dv\n1,{kdv}\n")
    return write_yaml(
        "identify_kdv.yaml",
        {
            "title": "damping from K_dv",
            "kind": "identification",
            "vehicle": str(vehicle),
            "excitation": {
                "kind": "initial_offset",
                "offsets": [{"joint": "guide", "offset": "20 mm"}],
                "duration": "0.3 s",
            },
            "solver": {"accuracy": 1e-8, "max_step": "1 ms", "output_step": "0.02 ms"},
            "verify_kinematics": False,
            "metrics": [{"name": "kdv", "kind": "dynamic_coefficient", "channels": ["spring_force"]}],
            "identification": {
                "tolerance": 1e-8,
                "stages": [
                    {
                        "name": "damper",
                        "parameters": [{"name": "c", "group": "c", "lower": 0.5, "upper": 2.0}],
                        "targets": {"file": "bench.csv", "layout": "columns", "rows": {"run": 1}, "columns": [target]},
                    }
                ],
            },
        },
    )


def test_a_damping_is_identified_from_a_measured_dynamic_coefficient(write_yaml, tmp_path):
    identify(kdv_identification_study(write_yaml, tmp_path), tmp_path / "results", workers=2)
    result = pd.read_csv(tmp_path / "results/identification.csv").set_index("group")
    expected = 2 * ZETA * np.sqrt(STIFFNESS * MASS) / 1000.0  # the factor on 1000 N s/m
    assert result.loc["c", "identified"] == pytest.approx(expected, rel=1e-4)  # measured: 1e-7
    targets = pd.read_csv(tmp_path / "results/identification_targets.csv")
    assert targets.loc[0, "metric"] == "kdv" and targets.loc[0, "measured"] == pytest.approx(1.3723261, rel=1e-7)


@pytest.mark.parametrize(
    ("target", "message"),
    [
        ({**KDV_TARGET, "metric": "kd"}, "columns[0].metric: 'kd' is not one of the study's metrics ['kdv']"),
        ({**KDV_TARGET, "unit": "mm"}, "columns[0].unit: 'mm' does not fit metric 'kdv', a ratio"),
        ({**KDV_TARGET, "channel": "spring_force"}, "a metric target takes no channel, extreme or load"),
        ({"column": "K_dv", "unit": "-"}, "give a channel and its extreme (min or max), or a metric of the study"),
    ],
)
def test_bad_metric_targets_name_file_and_key(write_yaml, tmp_path, target, message):
    study = kdv_identification_study(write_yaml, tmp_path, target)
    with pytest.raises(InputError) as error:
        make_plan(study)
    assert str(study) in str(error.value) and message in str(error.value)
