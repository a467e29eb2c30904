"""Planar joints, applied loads and static-load cases: closed forms, and the 18-9945 bogie on its bench in plan.

The bogie's angular stiffness in plan, with rigid spring sets and axle boxes (the parallelogram is then its only
motion), is K_phi = 4 k_w e_w² + 2 k_l e_l² + 2 k_t (2c/L)² (2b)², L = 2 sqrt(c² + b²): the energy of the
wedge pairs (longitudinal springs ±e_w beside each side-frame axis), the leashes (e_l inboard of it) and the
crossed ties (from (±c, b) to (∓c, −b)) when the bolster yaws by phi and the left side frame shifts by 2b phi.
"""

from __future__ import annotations

import numpy as np
import pytest

from tests.conftest import ROOT
from vdstudy.analysis.extremes import case_extremes
from vdstudy.model.channels import channel_values
from vdstudy.model.statics import solve_static_equilibrium
from vdstudy.model.system import build_system
from vdstudy.plan import make_plan
from vdstudy.scaling import scaled_vehicle
from vdstudy.schema.vehicle_file import load_vehicle
from vdstudy.simulate import run_case
from vdstudy.static_load import static_load_run

BOGIE = ROOT / "vehicles/bogie_18-9945_plan.yaml"
B, E_WEDGE, E_LEASH, C_TIE = 1.018, 0.15, 0.3, 0.75  # m, the file's geometry
STAGES = {"stage1": 22.6e3, "stage2": 39.46e3, "stage3": 31.68e3}  # N m


def closed_form(vehicle) -> float:
    """K_phi [N m/rad] of the rigid parallelogram from the vehicle's wedge, leash and tie rates."""
    rates = {e.name: e.stiffness.rate for e in vehicle.force_elements if hasattr(e, "stiffness")}
    tie_length = 2 * np.hypot(C_TIE, B)
    wedges = sum(rates[n] for n in rates if n.startswith("wedge_")) * E_WEDGE**2
    leashes = sum(rates[n] for n in rates if n.startswith("leash_")) * E_LEASH**2
    ties = sum(rates[n] for n in rates if n.startswith("tie_")) * (2 * C_TIE / tie_length) ** 2 * (2 * B) ** 2
    return wedges + leashes + ties


def bench(vehicle, kinematics: str = "linearized") -> tuple[float, float]:
    """(phi [rad], X [m]) at full load, relative to the unloaded bogie."""
    system = build_system(vehicle, kinematics=kinematics)
    factors, states, q_unloaded, _, _ = static_load_run(system, steps=2)
    values = channel_values(system, ("bolster_yaw", "side_frame_shift"), factors, states, q_unloaded)
    return values["bolster_yaw"][-1], values["side_frame_shift"][-1] * 1e-3


def test_a_body_on_a_planar_joint_turns_and_shifts_by_load_over_stiffness(write_yaml):
    moment, force, arm = 500.0, 200.0, 0.4  # N m about z; N along y at 0.4 m ahead of the joint
    k_yaw, k_lateral = 2.0e4, 1.0e5  # N m/rad, N/m
    body = {"name": "plate", "mass": "10 kg", "center_of_mass": ["0 m", "0 m", "0 m"]}
    body["inertia"] = {"ixx": "1 kg m^2", "iyy": "1 kg m^2", "izz": "1 kg m^2"}

    def spring(name, coordinate, rate):
        return {"name": name, "kind": "joint_spring", "joint": "plan", "coordinate": coordinate, "stiffness": rate}

    vehicle = load_vehicle(
        write_yaml(
            "plate.yaml",
            {
                "name": "plate",
                "bodies": [body],
                "joints": [
                    {"name": "plan", "kind": "planar", "parent": "world", "child": "plate", "location": "[0, 0, 0] m"}
                ],
                "force_elements": [
                    spring("yaw_spring", "yaw", {"kind": "linear", "rate": f"{k_yaw} N m/rad"}),
                    spring("lateral_spring", "lateral", {"kind": "linear", "rate": f"{k_lateral} N/m"}),
                    spring("longitudinal_spring", "longitudinal", {"kind": "linear", "rate": "1e5 N/m"}),
                    {
                        "name": "load",
                        "kind": "applied_load",
                        "body": "plate",
                        "point": f"[{arm}, 0, 0] m",
                        "force": f"[0, {force}, 0] N",
                        "moment": f"[0, 0, {moment}] N m",
                    },
                ],
            },
        )
    )
    for kinematics in ("linearized", "exact"):
        system = build_system(vehicle, kinematics=kinematics)
        q = solve_static_equilibrium(system).q
        index = system.plant_model.coordinate_index
        yaw, lateral = q[index[("plan", "yaw")][0]], q[index[("plan", "lateral")][0]]
        assert yaw == pytest.approx((moment + force * arm) / k_yaw, rel=1e-9 if kinematics == "linearized" else 1e-2)
        assert lateral == pytest.approx(force / k_lateral, rel=1e-9 if kinematics == "linearized" else 1e-2)
        system.forces.load_factor = 0.0
        assert np.abs(solve_static_equilibrium(system).q).max() < 1e-12  # the load was all there was


@pytest.mark.parametrize("stage", STAGES)
def test_bogie_angular_stiffness_matches_the_rigid_parallelogram(stage):
    vehicle = load_vehicle(BOGIE, stage)
    assert vehicle.element("bench_moment").moment == (0.0, 0.0, pytest.approx(STAGES[stage]))
    rigid = scaled_vehicle(vehicle, {"connections": 10.0})
    phi, shift = bench(rigid)
    assert STAGES[stage] / phi == pytest.approx(closed_form(vehicle), rel=0.01)
    assert shift == pytest.approx(2 * B * phi, rel=0.01)
    phi, shift = bench(vehicle)  # the file's own connections are stiff too
    assert shift == pytest.approx(2 * B * phi, rel=0.01)
    assert STAGES[stage] / phi == pytest.approx(closed_form(vehicle), rel=0.02)
    exact_phi, exact_shift = bench(vehicle, "exact")
    assert exact_phi == pytest.approx(phi, rel=0.01) and exact_shift == pytest.approx(shift, rel=0.01)


def test_bogie_stages_keep_what_the_paper_says():
    names = {stage: {e.name for e in load_vehicle(BOGIE, stage).force_elements} for stage in STAGES}
    assert not {n for n in names["stage1"] if n.startswith(("leash_", "tie_"))}
    assert {"leash_left", "leash_right"} <= names["stage2"] and not {n for n in names["stage2"] if "tie_" in n}
    assert names["stage3"] == {e.name for e in load_vehicle(BOGIE).force_elements}
    groups = {stage: {g.name for g in load_vehicle(BOGIE, stage).parameter_groups} for stage in STAGES}
    assert groups["stage1"] == {"wedges", "connections"} and groups["stage3"] >= {"wedges", "leashes", "ties"}


def test_static_load_study_gives_the_full_load_response_as_its_extreme(write_yaml):
    study = {
        "title": "18-9945 bogie on the bench, stage 2",
        "kind": "baseline",
        "vehicle": str(BOGIE),
        "variant": "stage2",
        "excitation": {"kind": "static_load", "steps": 4},
        "channels": ["bolster_yaw", "side_frame_shift"],
        "verify_accuracy": False,
    }
    plan = make_plan(write_yaml("bench.yaml", study))
    assert [c.name for c in plan.cases] == ["baseline", "baseline-exact"]
    assert [(w.name, w.start, w.end) for w in plan.windows] == [("load", 0.0, 1.0)]
    histories, record = run_case(plan, plan.cases[0])
    assert histories["time_s"].tolist() == [0.0, 0.25, 0.5, 0.75, 1.0]
    assert histories.iloc[0][["bolster_yaw", "side_frame_shift"]].abs().max() < 1e-12
    phi = histories["bolster_yaw"].iloc[-1]
    extremes = case_extremes(histories, record).set_index("channel")
    assert extremes.loc["bolster_yaw", "max"] == phi and extremes.loc["bolster_yaw", "t_max_s"] == 1.0
    assert STAGES["stage2"] / phi == pytest.approx(closed_form(plan.loaded.vehicle_for("stage2")), rel=0.02)
    assert np.diff(histories["bolster_yaw"]) == pytest.approx(np.full(4, phi / 4), rel=1e-6)  # linear springs
    statics = record["static_equilibrium"]
    assert statics["load_factors"] == [0.0, 0.25, 0.5, 0.75, 1.0] and len(statics["residuals"]) == 5
    assert statics["residual"] < 1e-8 * STAGES["stage2"]
    exact, _ = run_case(plan, plan.cases[1])
    assert exact["bolster_yaw"].iloc[-1] == pytest.approx(phi, rel=0.01)
