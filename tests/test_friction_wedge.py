"""Spring sets with friction wedges (vdstudy.model.families.friction_wedge): the energy a driven wedge dissipates
per cycle, and the free decay of a mass on one, against the closed forms of Coulomb friction."""

from __future__ import annotations

import math

import numpy as np
import pytest

from vdstudy.model.system import build_system
from vdstudy.plan import make_plan
from vdstudy.schema.errors import InputError
from vdstudy.schema.vehicle_file import load_vehicle
from vdstudy.simulate import run_case

MASS, STIFFNESS, MU, ANGLE, SHARE, STICKING = 1000.0, 1e6, 0.3, 45.0, 0.1, 1e7  # kg, N/m, -, deg, -, N s/m
G = 9.81
PHI = MU * SHARE / math.tan(math.radians(ANGLE))  # the friction limit per unit spring force

VEHICLE = f"""
name: mass_on_a_wedge_spring_set
gravity: {G} m/s^2
bodies:
  - {{name: mass, mass: {MASS} kg, center_of_mass: [0 m, 0 m, 1 m]}}
joints:
  - {{name: guide, kind: prismatic, parent: world, child: mass, location: [0 m, 0 m, 1 m], axis: [0, 0, 1]}}
force_elements:
  - name: spring_set
    kind: friction_wedge
    a: {{body: world, point: [0 m, 0 m, 0 m]}}
    b: {{body: mass, point: [0 m, 0 m, 1 m]}}
    stiffness: {{kind: linear, rate: {STIFFNESS / 1e3} kN/m}}
    friction_coefficient: {MU}
    wedge_angle: {ANGLE} deg
    wedge_spring_share: {SHARE}
    sticking_damping: {STICKING / 1e3} kN s/m
channels:
  - {{name: bounce, kind: element_deflection, element: spring_set, unit: mm}}
"""


def vehicle(tmp_path, text: str = VEHICLE):
    (tmp_path / "vehicle.yaml").write_text(text)
    return load_vehicle(tmp_path / "vehicle.yaml")


def test_a_driven_wedge_dissipates_four_times_friction_times_amplitude_per_cycle(tmp_path):
    """s = s0 + A sin ωt about a compression s0: the spring's work cancels over the cycle and the friction's is
    ∮ clamp(c ṡ, −F(s), F(s)) ds with F = φ k (−s): 4 F(s0) A less the regularisation's r²/6 (r = F/(c A ω)),
    computed here by quadrature of the law itself, and within 1e-4 of 4 F A."""
    forces = build_system(vehicle(tmp_path)).forces
    s0, amplitude, omega = -0.04, 0.01, 2 * math.pi * 2.0
    t = np.linspace(0.0, 2 * math.pi / omega, 200_001)
    s, rate = s0 + amplitude * np.sin(omega * t), amplitude * omega * np.cos(omega * t)
    e = np.vstack([s, rate, np.ones_like(t)])  # inputs [s; ṡ; λ]
    force = forces.network.evaluate(e)[0]
    work = np.trapezoid(force * rate, t)
    limit = PHI * STIFFNESS * np.maximum(-s, 0.0)
    by_hand = np.trapezoid((STIFFNESS * s + np.clip(STICKING * rate, -limit, limit)) * rate, t)
    coulomb = 4 * PHI * STIFFNESS * (-s0) * amplitude
    assert work == pytest.approx(by_hand, rel=1e-9)
    r = PHI * STIFFNESS * (-s0) / (STICKING * amplitude * omega)
    assert work == pytest.approx(coulomb * (1 - r**2 / 6), rel=1e-4)
    assert abs(work / coulomb - 1) < 1e-4  # the regularisation's share here


def test_a_mass_on_a_wedge_spring_set_decays_linearly_by_four_friction_over_stiffness_per_cycle(tmp_path, write_yaml):
    """Coulomb decay: each cycle loses 4 F / k of amplitude, F = φ m g (the friction at the static load; the load
    swings by ±k A around it, which cancels over a cycle to first order), and the motion stops within F / k."""
    (tmp_path / "vehicle.yaml").write_text(VEHICLE)
    study = write_yaml(
        "study.yaml",
        {
            "title": "free decay on a wedge",
            "kind": "baseline",
            "vehicle": str(tmp_path / "vehicle.yaml"),
            "excitation": {
                "kind": "initial_offset",
                "offsets": [{"joint": "guide", "offset": "5 mm"}],
                "duration": "2 s",
            },
            "solver": {"accuracy": 1e-7, "max_step": "0.2 ms", "output_step": "0.2 ms"},
            "verify_accuracy": False,
            "verify_kinematics": False,
        },
    )
    plan = make_plan(study)
    histories, record = run_case(plan, plan.cases[0])
    assert record["status"] == "complete"
    x = histories["bounce"].to_numpy() / 1e3
    x = x - x[-1]  # about where it sticks
    period = 2 * math.pi * math.sqrt(MASS / STIFFNESS)
    peaks = [x[int(round(k * period / 2e-4))] for k in range(4)]  # the maxima a period apart
    step = 4 * PHI * MASS * G / STIFFNESS
    np.testing.assert_allclose(-np.diff(peaks), step, rtol=0.03)
    assert abs(x[-1]) <= PHI * MASS * G / STIFFNESS


@pytest.mark.parametrize(
    ("old", "new", "fragment"),
    [
        (f"friction_coefficient: {MU}", "friction_coefficient: -0.2", "friction_coefficient"),
        (f"wedge_angle: {ANGLE} deg", "wedge_angle: 95 deg", "wedge_angle must lie between 0 and 90 deg"),
        (f"wedge_spring_share: {SHARE}", "wedge_spring_share: 1.5", "wedge_spring_share"),
    ],
)
def test_bad_wedges_name_the_key(tmp_path, old, new, fragment):
    with pytest.raises(InputError) as caught:
        vehicle(tmp_path, VEHICLE.replace(old, new))
    message = str(caught.value)
    assert str(tmp_path / "vehicle.yaml") in message and "force_elements[0]" in message and fragment in message
