"""Acceleration channels (vdstudy.model.accelerations) against closed forms: a damped 1-DOF free decay, the
quarter car over an obstacle against an independent scipy integration, and a body turning about a hinge in its
own axes (centripetal and tangential parts)."""

from __future__ import annotations

import numpy as np
import pytest
import yaml

from tests.conftest import ROOT, one_dof
from tests.test_physics_quarter_car import G, _independent_quarter_car
from vdstudy.model.channels import channel_values
from vdstudy.model.system import build_system
from vdstudy.plan import make_plan
from vdstudy.schema.study import Solver
from vdstudy.schema.vehicle_file import load_vehicle
from vdstudy.simulate import integrate, run_case


def _with_channels(path, channels, write_yaml, name):
    data = yaml.safe_load(path.read_text())
    data["channels"] = data.get("channels", []) + channels
    return write_yaml(name, data)


def test_the_acceleration_of_a_free_decay_is_minus_k_x_plus_c_v_over_m(write_yaml):
    m, k, c, x0 = 100.0, 40e3, 400.0, 0.02
    mass_z = {
        "name": "mass_z",
        "kind": "acceleration",
        "at": {"body": "mass", "point": ["0 m", "0 m", "1 m"]},
        "unit": "m/s^2",
    }
    vehicle = load_vehicle(_with_channels(one_dof(write_yaml, damping=f"{c} N s/m"), [mass_z], write_yaml, "v.yaml"))
    system = build_system(vehicle)
    times, states, rates, _ = integrate(system, np.array([x0, 0.0]), 0.5, Solver(accuracy=1e-6))
    ours = channel_values(system, ("mass_z",), times, states, np.zeros(1))["mass_z"]  # by the forward dynamics
    recorded = channel_values(system, ("mass_z",), times, states, np.zeros(1), rates=rates)["mass_z"]
    omega_n, zeta = np.sqrt(k / m), c / (2 * np.sqrt(k * m))
    omega_d = omega_n * np.sqrt(1 - zeta**2)
    decay = np.exp(-zeta * omega_n * times)
    x = x0 * decay * (np.cos(omega_d * times) + zeta * omega_n / omega_d * np.sin(omega_d * times))
    v = -x0 * decay * omega_n**2 / omega_d * np.sin(omega_d * times)
    # measured 1.7e-5 of the largest acceleration k x0 / m at accuracy 1e-6, from the recorded rates 1.7e-5
    assert np.max(np.abs(ours - (-(k * x + c * v) / m))) <= 2e-4 * k * x0 / m
    assert np.max(np.abs(recorded - (-(k * x + c * v) / m))) <= 2e-4 * k * x0 / m


def test_the_sprung_acceleration_over_an_obstacle_matches_an_independent_integration(write_yaml):
    body_z = {
        "name": "body_z",
        "kind": "acceleration",
        "at": {"body": "sprung_mass", "point": ["0 m", "0 m", "0.6 m"]},
        "unit": "m/s^2",
    }
    vehicle = _with_channels(ROOT / "vehicles/quarter_car.yaml", [body_z], write_yaml, "quarter_car.yaml")
    study = write_yaml(
        "study.yaml",
        {
            "title": "quarter car over one obstacle",
            "kind": "baseline",
            "vehicle": str(vehicle),
            "speed": "43 km/h",
            "excitation": {
                "kind": "obstacle_track",
                "obstacles": [{"position": "1 m", "side": "both"}],
                "run_out": "2 m",
            },
            "solver": {"accuracy": 1e-6},
            "channels": ["suspension_deflection", "body_z"],
        },
    )
    plan = make_plan(study)
    histories, _ = run_case(plan, plan.cases[0])
    _, _, expected = _independent_quarter_car(plan.loaded.study.speed, plan.duration, 1.0)
    ours = histories["body_z"].to_numpy()
    peak = np.max(np.abs(expected))
    assert peak > 0.5 * G  # the obstacle shakes the body, this is not a test of zeros
    assert np.max(np.abs(ours - expected)) < 1e-4 * peak  # measured 2.3e-6 of the peak (accuracy 1e-6)


HINGE = {
    "name": "hinge",
    "gravity": "0 m/s^2",
    "bodies": [
        {
            "name": "arm",
            "mass": "10 kg",
            "center_of_mass": ["0.5 m", "0 m", "1 m"],
            "inertia": {"ixx": "0.1 kg m^2", "iyy": "2 kg m^2", "izz": "2 kg m^2"},
        }
    ],
    "joints": [
        {
            "name": "pin",
            "kind": "revolute",
            "parent": "world",
            "child": "arm",
            "location": ["0 m", "0 m", "1 m"],
            "axis": [0, 1, 0],
        }
    ],
    "force_elements": [
        {
            "name": "torsion",
            "kind": "joint_spring",
            "joint": "pin",
            "coordinate": "axis",
            "stiffness": {"kind": "linear", "rate": "200 N m/rad"},
        }
    ],
    "channels": [
        {
            "name": f"tip_{axis}",
            "kind": "acceleration",
            "at": {"body": "arm", "point": ["1 m", "0 m", "1 m"]},
            "direction": direction,
            "axes": "body",
            "unit": "m/s^2",
        }
        for axis, direction in (("x", [1, 0, 0]), ("z", [0, 0, 1]))
    ],
}


def test_a_turning_body_in_its_own_axes_has_centripetal_and_tangential_parts(write_yaml):
    """An undamped torsional oscillator θ = θ0 cos ωt about the hinge's y axis, tip at r = 1 m along the arm:
    along the arm a = −r θ̇², across it a = −r θ̈ (θ about +y turns x toward −z)."""
    system = build_system(load_vehicle(write_yaml("hinge.yaml", HINGE)))
    inertia = 2.0 + 10.0 * 0.5**2  # about the hinge [kg m²]
    omega, theta0 = np.sqrt(200.0 / inertia), 0.3
    times, states, rates, _ = integrate(system, np.array([theta0, 0.0]), 2.0, Solver(accuracy=1e-7))
    ours = channel_values(system, ("tip_x", "tip_z"), times, states, np.zeros(1), rates=rates)
    theta_rate = -theta0 * omega * np.sin(omega * times)
    theta_acceleration = -theta0 * omega**2 * np.cos(omega * times)
    scale = theta0 * omega**2
    assert ours["tip_x"] == pytest.approx(-(theta_rate**2), abs=1e-5 * scale)  # measured 2e-7 and 5e-7
    assert ours["tip_z"] == pytest.approx(-theta_acceleration, abs=1e-5 * scale)
