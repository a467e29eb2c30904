"""A case whose numerics fail is recorded as failed with its reason (time, state); the other cases go on."""

from __future__ import annotations

import json
import subprocess

import numpy as np
import pandas as pd
import pytest
import yaml

from tests.workflow import LOCAL, ROOT, SNAKEMAKE, snakemake
from vdstudy import cli, simulate
from vdstudy.excitations.obstacle_track import TrackRoad
from vdstudy.model.system import build_system
from vdstudy.plan import make_plan

# The quarter car with its suspension 90 % softer cannot carry its body: the spring reaches zero length (0.3 m of
# compression) at 0.1 × (2.45 kN + 16 kN/m × 0.3 m) = 0.73 kN < 2.45 kN, its weight. Settled, the body would sink
# through the wheel; the statics reject that balance of forces.
FAILING = "suspension_stiffness-0.9"
STUDY = {
    "name": "soft_quarter_car",
    "title": "Quarter car with a suspension too soft to carry it",
    "kind": "sensitivity",
    "vehicle": str(ROOT / "vehicles/quarter_car.yaml"),
    "speed": "30 km/h",
    "excitation": {"kind": "obstacle_track", "obstacles": [{"position": "1 m", "side": "both"}], "run_out": "2 m"},
    "channels": ["suspension_deflection", "body_displacement"],
    "kinematics": "exact",
    "verify_accuracy": False,
    "sensitivity": {
        "parameters": ["suspension_stiffness", "suspension_damping"],
        "relative_step": 0.9,
        "scheme": "central",
    },
}


@pytest.fixture
def study(tmp_path):
    path = tmp_path / "study.yaml"
    path.write_text(yaml.safe_dump(STUDY, sort_keys=False))
    return path


def test_a_non_finite_state_names_the_time_and_the_coordinate():
    plan = make_plan(ROOT / "tests/fixtures/quarter_car_two_obstacles.yaml")
    system = build_system(plan.loaded.vehicle, TrackRoad.from_track(plan.loaded.study.excitation), 8.33)
    names = simulate.state_names(system)
    times = np.arange(0.0, 0.01, 0.001)
    states = np.zeros((len(names), times.size))
    unsprung = names.index("position of joint 'unsprung_bounce' (axis)")
    states[unsprung, 7:] = np.inf
    states[unsprung + system.nq, 8:] = np.nan
    with pytest.raises(simulate.IntegrationError) as caught:
        simulate.check_finite(times, states, names, "state")
    assert str(caught.value) == (
        "the state became NaN or infinite at t = 0.0070 s (first such sample): position of joint 'unsprung_bounce' "
        "(axis)"
    )


def test_an_integrator_that_gives_up_fails_the_case_with_the_time(study, tmp_path, monkeypatch):
    reset = simulate.ResetIntegratorFromFlags

    def demanding(simulator, scheme, max_step):  # a minimum step the error control cannot keep to
        integrator = reset(simulator, scheme, max_step)
        integrator.set_requested_minimum_step_size(max_step)
        integrator.set_throw_on_minimum_step_size_violation(True)
        return integrator

    monkeypatch.setattr(simulate, "ResetIntegratorFromFlags", demanding)
    parquet, record = tmp_path / "baseline.parquet", tmp_path / "baseline.json"
    arguments = ["simulate", "--study", str(study), "--case", "baseline", "--parquet", str(parquet)]
    assert cli.main([*arguments, "--record", str(record)]) == 0
    written = json.loads(record.read_text())
    assert written["status"] == "failed"
    assert written["reason"].startswith("the integrator failed at t = 0.")
    assert "minimum" in written["reason"]
    assert pd.read_parquet(parquet).empty  # nothing that looks like a result


@pytest.mark.slow
def test_a_failing_case_does_not_stop_the_others_and_the_report_lists_it(study):
    folder = study.parent
    snakemake(folder, *LOCAL)  # exits 0: a failed case is a result
    results = folder / "results/soft_quarter_car"
    records = {p.stem: json.loads(p.read_text()) for p in (results / "cases").glob("*.json")}
    assert {name: r["status"] for name, r in records.items()} == {
        "baseline": "complete",
        "suspension_stiffness+0.9": "complete",
        FAILING: "failed",
        "suspension_damping+0.9": "complete",
        "suspension_damping-0.9": "complete",
    }
    assert records[FAILING]["reason"].startswith(
        "no physical static equilibrium: force element 'suspension' would be compressed by"
    )
    assert FAILING not in set(pd.read_csv(results / "extremes.csv")["case"])
    report = (results / "report.html").read_text()
    assert FAILING in report and "no physical static equilibrium" in report
    assert FAILING in (folder / "results/index.html").read_text()


# The quarter car with 10 % of its spring rate and a fifth of its preload: at full compression (0.3 m) the spring
# carries 0.5 kN + 1.6 kN/m × 0.3 m = 0.98 kN < 2.45 kN, the body's weight. No case of any kind can start.
SOFT_STUDIES = {
    "soft_sensitivity": {
        "kind": "sensitivity",
        "speed": "30 km/h",
        "excitation": STUDY["excitation"],
        "channels": ["suspension_deflection"],
        "sensitivity": {"parameters": ["suspension_damping"], "relative_step": 0.1, "scheme": "central"},
    },
    "soft_sweep": {
        "kind": "sweep",
        "excitation": {
            "kind": "random_track",
            "psd": "fra",
            "profile_class": 6,
            "seed": 1,
            "length": "20 m",
            "fade_in": "5 m",
        },
        "channels": ["tire_force"],
        "metrics": [{"name": "kdv", "kind": "dynamic_coefficient", "channels": ["tire_force"]}],
        "sweep": {
            "axes": [{"kind": "speed", "label": "speed", "unit": "km/h", "values": ["40 km/h", "50 km/h"]}],
            "rational": "kdv",
        },
    },
    "soft_critical_damping": {
        "kind": "critical_damping",
        "critical_damping": {
            "damping_group": "suspension_damping",
            "modes": [
                {
                    "name": "Z",
                    "channel": "body_displacement",
                    "offsets": [{"joint": "sprung_bounce", "offset": "20 mm"}],
                }
            ],
            "scales": [1.0, 2.0],
            "duration": "0.5 s",
        },
    },
}


@pytest.mark.slow
def test_studies_whose_every_case_fails_end_in_reports_the_index_and_the_console(tmp_path):
    vehicle = (ROOT / "vehicles/quarter_car.yaml").read_text()
    vehicle = vehicle.replace("rate: 16 kN/m, preload: -2.4525 kN", "rate: 1.6 kN/m, preload: -0.5 kN")
    (tmp_path / "soft.yaml").write_text(vehicle)
    for name, settings in SOFT_STUDIES.items():
        study = {"name": name, "title": name, "vehicle": "soft.yaml", "verify_kinematics": False, **settings}
        (tmp_path / f"{name}.yaml").write_text(yaml.safe_dump(study, sort_keys=False))
    files = " ".join(f"{name}.yaml" for name in SOFT_STUDIES)
    command = [*SNAKEMAKE, *LOCAL, "--config", f"studies={files}"]
    result = subprocess.run(command, cwd=tmp_path, capture_output=True, text=True, timeout=600)
    assert result.returncode == 0, result.stdout[-5000:] + result.stderr[-5000:]
    index = (tmp_path / "results/index.html").read_text()
    for name in SOFT_STUDIES:
        results = tmp_path / "results" / name
        records = [json.loads(p.read_text()) for p in (results / "cases").glob("*.json")]
        assert records and {r["status"] for r in records} == {"failed"}
        assert all(r["reason"].startswith("no physical static equilibrium") for r in records)
        report = (results / "report.html").read_text()
        for record in records:
            assert record["case"]["name"] in report
        assert report.count("cannot carry its load") >= len(records)
        assert (results / "report.pdf").stat().st_size > 0
        assert f"{len(records)} failed" in index
        assert f"{name}: {len(records)} failed of {len(records)}" in result.stdout
    assert "Index of every study: results/index.html" in result.stdout
