"""Damper in series with a bushing: the first-order internal state against the auxiliary-mass formulation."""

from __future__ import annotations

import numpy as np
import pytest
import yaml

from tests.conftest import ROOT
from vdstudy.analysis.extremes import case_extremes
from vdstudy.plan import make_plan
from vdstudy.simulate import run_case

DAMPER = {
    "kind": "bilinear",
    "compression": {"knee": {"x": "-0.05 m/s", "force": "-0.3 kN"}, "reference": {"x": "-0.5 m/s", "force": "-1.0 kN"}},
    "rebound": {"knee": {"x": "0.05 m/s", "force": "0.6 kN"}, "reference": {"x": "0.5 m/s", "force": "2.5 kN"}},
}
BUSHING = {"kind": "table", "file": "bushing.csv"}  # progressive rubber, about 400 kN/m near zero
AUXILIARY_MASS = "0.02 kg"  # alaska's way: a small body between bushing and damper


def vehicle(write_yaml, formulation: str, bushing: dict = BUSHING):
    write_yaml("bushing.csv", "deformation [mm],force [kN]\n-8,-6.0\n-4,-1.8\n0,0\n4,1.8\n8,6.0\n")
    data = yaml.safe_load((ROOT / "vehicles/quarter_car.yaml").read_text())
    suspension = data["force_elements"][0]
    spring = {k: suspension[k] for k in ("a", "b", "stiffness")}
    data["force_elements"][0] = {"name": "suspension", "kind": "spring", **spring}
    data["parameter_groups"] = []
    if formulation == "internal_state":
        data["force_elements"].append(
            {
                "name": "damper",
                "kind": "bushing_in_series_with_damper",
                "a": spring["a"],
                "b": spring["b"],
                "damping": DAMPER,
                "bushing": bushing,
            }
        )
    else:
        data["bodies"].append(
            {"name": "damper_body", "mass": AUXILIARY_MASS, "center_of_mass": ["0 m", "0 m", "0.45 m"]}
        )
        data["joints"].append(
            {
                "name": "damper_guide",
                "kind": "prismatic",
                "parent": "world",
                "child": "damper_body",
                "location": ["0 m", "0 m", "0.45 m"],
                "axis": [0, 0, 1],
            }
        )
        point = ["0 m", "0 m", "0.45 m"]
        data["force_elements"] += [
            {
                "name": "bushing",
                "kind": "spring",
                "a": spring["a"],
                "b": {"body": "damper_body", "point": point},
                "direction": [0, 0, 1],
                "stiffness": bushing,
            },
            {
                "name": "damper",
                "kind": "damper",
                "a": {"body": "damper_body", "point": point},
                "b": spring["b"],
                "direction": [0, 0, 1],
                "damping": DAMPER,
            },
        ]
    return write_yaml(f"{formulation}.yaml", data)


def extremes(write_yaml, formulation: str, speed: str, bushing: dict = BUSHING):
    study = write_yaml(
        f"study_{formulation}.yaml",
        {
            "title": "damper in series with a bushing",
            "kind": "baseline",
            "vehicle": str(vehicle(write_yaml, formulation, bushing)),
            "speed": speed,
            "excitation": {
                "kind": "obstacle_track",
                "obstacles": [{"position": "1 m", "side": "both"}],
                "run_out": "3 m",
            },
            "channels": ["suspension_deflection", "body_displacement"],
            "solver": {"integrator": "runge_kutta3", "accuracy": 1e-6, "max_step": "1 ms"},
            "verify_accuracy": False,
            "verify_kinematics": False,
        },
    )
    plan = make_plan(study)
    histories, record = run_case(plan, plan.cases[0])
    return case_extremes(histories, record).set_index("channel")[["min", "max"]], record


@pytest.mark.slow
def test_internal_state_matches_the_auxiliary_mass_formulation(write_yaml):
    # 43 km/h: the tire lifts off and the damper works far beyond its last tabulated point
    internal, record = extremes(write_yaml, "internal_state", "43 km/h")
    auxiliary, _ = extremes(write_yaml, "auxiliary_mass", "43 km/h")
    assert np.max(np.abs(internal.to_numpy() - auxiliary.to_numpy())) < 0.1  # mm
    assert record["static_equilibrium"]["residual"] < 1e-6


def test_a_stiff_bushing_reduces_to_the_plain_damper(write_yaml):
    stiff, _ = extremes(write_yaml, "internal_state", "43 km/h", bushing={"kind": "linear", "rate": "10000 kN/m"})
    data = yaml.safe_load((ROOT / "vehicles/quarter_car.yaml").read_text())
    data["force_elements"][0]["damping"] = DAMPER
    study = write_yaml(
        "plain_study.yaml",
        {
            "title": "plain damper",
            "kind": "baseline",
            "vehicle": str(write_yaml("plain.yaml", data)),
            "speed": "43 km/h",
            "excitation": {
                "kind": "obstacle_track",
                "obstacles": [{"position": "1 m", "side": "both"}],
                "run_out": "3 m",
            },
            "channels": ["suspension_deflection", "body_displacement"],
            "solver": {"accuracy": 1e-6, "max_step": "1 ms"},
            "verify_accuracy": False,
            "verify_kinematics": False,
        },
    )
    plan = make_plan(study)
    histories, record = run_case(plan, plan.cases[0])
    plain = case_extremes(histories, record).set_index("channel")[["min", "max"]]
    # the bushing deforms by at most force / rate = 3 kN / (10 MN/m) = 0.3 mm
    assert np.max(np.abs(stiff.to_numpy() - plain.to_numpy())) < 0.3
