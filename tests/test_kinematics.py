"""Element kinematics: exact geometry against closed forms, velocity rows against finite differences."""

from __future__ import annotations

import numpy as np
import pytest

from tests.conftest import ROOT
from vdstudy.model.kinematics import ExactKinematics, LinearizedKinematics, element_measures
from vdstudy.model.plant import build_plant
from vdstudy.schema.vehicle_file import load_vehicle

ARM, SPRING_TOP = 0.8, (0.8, 0.0, 1.5)  # a 0.8 m arm pivoting about y at the origin; spring to a world point


@pytest.fixture
def swing_arm(write_yaml):
    vehicle = load_vehicle(
        write_yaml(
            "arm.yaml",
            {
                "name": "swing_arm",
                "bodies": [
                    {
                        "name": "arm",
                        "mass": "20 kg",
                        "center_of_mass": [f"{ARM} m", "0 m", "0 m"],
                        "inertia": {"ixx": "0.1 kg m^2", "iyy": "1 kg m^2", "izz": "1 kg m^2"},
                    }
                ],
                "joints": [
                    {
                        "name": "pivot",
                        "kind": "revolute",
                        "parent": "world",
                        "child": "arm",
                        "location": ["0 m", "0 m", "0 m"],
                        "axis": [0, 1, 0],
                    }
                ],
                "force_elements": [
                    {
                        "name": "strut",
                        "kind": "spring",
                        "a": {"body": "arm", "point": [f"{ARM} m", "0 m", "0 m"]},
                        "b": {"body": "world", "point": [f"{c} m" for c in SPRING_TOP]},
                        "stiffness": {"kind": "linear", "rate": "10 kN/m"},
                    },
                    {
                        "name": "bump",
                        "kind": "spring",
                        "direction": [0, 0, 1],
                        "a": {"body": "arm", "point": [f"{ARM} m", "0 m", "0 m"]},
                        "b": {"body": "world", "point": [f"{ARM} m", "0 m", "0 m"]},
                        "stiffness": {"kind": "linear", "rate": "10 kN/m"},
                    },
                ],
            },
        )
    )
    model = build_plant(vehicle)
    return model, element_measures(vehicle, model)


def test_exact_deflections_follow_the_rotated_geometry(swing_arm):
    model, measures = swing_arm
    theta = 0.4  # rad about +y: the arm tip goes down to (L cos θ, 0, −L sin θ)
    s, _ = ExactKinematics(measures, model).values_and_rows(np.array([theta]))
    tip = np.array([ARM * np.cos(theta), 0.0, -ARM * np.sin(theta)])
    design_length = np.linalg.norm(np.array(SPRING_TOP) - np.array([ARM, 0.0, 0.0]))
    assert s[0] == pytest.approx(np.linalg.norm(np.array(SPRING_TOP) - tip) - design_length, rel=1e-12)
    assert s[1] == pytest.approx(-tip[2], rel=1e-12)  # world-vertical distance change, b (world) minus a (tip)
    linear, _ = LinearizedKinematics(measures, model).evaluate(np.array([theta, 0.0]))
    assert linear[1] == pytest.approx(ARM * theta, rel=1e-12)  # the small-angle approximation of L sin θ


def test_velocity_rows_are_the_derivatives_of_the_deflections(write_yaml):
    vehicle = load_vehicle(ROOT / "vehicles/skoda_21tr.yaml")
    model = build_plant(vehicle)
    kinematics = ExactKinematics(element_measures(vehicle, model), model)
    rng = np.random.default_rng(7)
    q = rng.normal(scale=0.05, size=model.plant.num_positions())
    v = rng.normal(scale=0.5, size=model.plant.num_velocities())
    context = model.plant.CreateDefaultContext()
    model.plant.SetPositions(context, q)
    qdot = model.plant.MapVelocityToQDot(context, v)
    h = 1e-6
    s_plus, _ = kinematics.values_and_rows(q + h * qdot)
    s_minus, _ = kinematics.values_and_rows(q - h * qdot)
    _, rows = kinematics.values_and_rows(q)
    assert rows @ v == pytest.approx((s_plus - s_minus) / (2 * h), abs=1e-7)


def test_the_spherical_joints_angle_rates_are_drakes():
    """A joint coordinate's rate row on a spherical joint (roll-pitch-yaw rates from the angular velocity, compiled
    kernel) against Drake's map from v to q̇, at large angles."""
    vehicle = load_vehicle(ROOT / "vehicles/skoda_21tr.yaml")
    model = build_plant(vehicle)
    kinematics = ExactKinematics(element_measures(vehicle, model), model)
    assert kinematics._spherical_q.size  # the file has joint springs on spherical joints
    context = model.plant.CreateDefaultContext()
    rng = np.random.default_rng(11)
    for _ in range(5):
        q = rng.normal(scale=0.5, size=model.plant.num_positions())
        model.plant.SetPositions(context, q)
        drake = model.plant.MakeVelocityToQDotMap(context).toarray()
        _, rows = kinematics.values_and_rows(q)
        expected = drake[kinematics._coordinate_q]
        assert rows[kinematics._coordinate_element] == pytest.approx(expected, abs=1e-12)
        assert not np.allclose(expected, np.eye(*drake.shape)[kinematics._coordinate_q])  # not the identity's
