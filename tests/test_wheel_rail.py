"""Wheel-rail contact (vdstudy.model.families.wheel_rail): the creep law, and the hunting of a wheelset against
its hand-written linear equations of motion and Klingel's kinematic wavelength."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from vdstudy.analysis.modal import modes
from vdstudy.excitations.curve import Curving
from vdstudy.model.families.wheel_rail import creep_law, saturation
from vdstudy.model.statics import solve_static_equilibrium
from vdstudy.model.system import build_system
from vdstudy.schema.elements import WheelRailContact
from vdstudy.schema.errors import InputError
from vdstudy.schema.vehicle_file import load_vehicle

WHEELSET = Path(__file__).parent / "fixtures" / "wheelset_on_primary_suspension.yaml"
# the fixture's numbers: mass [kg], yaw inertia [kg m²], b [m], r0 [m], conicity, f11, f22 [N]
MASS, YAW_INERTIA, B, R0, CONICITY, F11, F22 = 1200.0, 650.0, 0.79, 0.475, 0.1, 10e6, 9e6
LATERAL_STIFFNESS, LONGITUDINAL_STIFFNESS, YAW_STIFFNESS = 1e6, 4e6, 4e6  # N/m, N/m, N m/rad (springs at ±1 m)


def hand_state_matrix(speed: float, springs: bool = True) -> np.ndarray:
    """The linear equations of a wheelset in plan, x = [u, y, ψ, u̇, ẏ, ψ̇]: creep damping 2f/V, the creep
    coupling −2 f22 ψ (lateral) and 2 f11 b γ y / r0 (yaw), written out by hand."""
    k = (LONGITUDINAL_STIFFNESS, LATERAL_STIFFNESS, YAW_STIFFNESS) if springs else (0.0, 0.0, 0.0)
    mass = np.diag([MASS, MASS, YAW_INERTIA])
    stiffness = np.array([[k[0], 0, 0], [0, k[1], -2 * F22], [0, 2 * F11 * B * CONICITY / R0, k[2]]])
    damping = np.diag([2 * F11, 2 * F22, 2 * F11 * B**2]) / speed
    zero, one = np.zeros((3, 3)), np.eye(3)
    return np.block([[zero, one], [-np.linalg.solve(mass, stiffness), -np.linalg.solve(mass, damping)]])


def upper_half(eigenvalues: np.ndarray) -> np.ndarray:
    kept = eigenvalues[eigenvalues.imag >= -1e-9]
    return kept[np.lexsort((kept.imag, kept.real))]


def test_creep_law_is_kalkers_coefficient_then_saturates_at_the_friction_limit():
    coefficient, limit = 10e6, 0.3 * 115e3
    creepage, force = creep_law(coefficient, limit)
    assert np.all(np.diff(creepage) > 0) and np.all(np.diff(force) >= 0)
    np.testing.assert_allclose(force, -force[::-1], atol=1e-9)  # odd
    small = 0.5 * 0.01 * limit / coefficient
    assert np.interp(small, creepage, force) == pytest.approx(coefficient * small, rel=1e-12)
    assert np.interp(1.0, creepage, force) == pytest.approx(limit)  # full sliding
    u = np.linspace(0.3, 3.0, 200)  # against Johnson and Vermeulen's cubic itself
    cubic = u - u**2 / 3 + u**3 / 27
    np.testing.assert_allclose(np.interp(u * limit / coefficient, creepage, force) / limit, cubic, atol=2e-3)
    assert saturation(np.array([3.0, 5.0])) == pytest.approx([1.0, 1.0])


@pytest.mark.parametrize("kinematics", ["linearized", "exact"])
@pytest.mark.parametrize("speed", [10.0, 60.0, 150.0])
def test_wheelset_eigenvalues_match_the_hand_written_equations(speed, kinematics):
    """Below and above the hunting speed (about 113 m/s for this wheelset): the same six eigenvalues."""
    system = build_system(load_vehicle(WHEELSET), None, speed, kinematics)
    _, _, eigenvalues = modes(system, np.zeros(system.nq))
    expected = upper_half(np.linalg.eigvals(hand_state_matrix(speed)))
    np.testing.assert_allclose(upper_half(eigenvalues), expected, rtol=1e-5)


def test_hunting_sets_in_between_100_and_120_m_per_s():
    growth = {v: upper_half(np.linalg.eigvals(hand_state_matrix(v))).real.max() for v in (100.0, 120.0)}
    for speed, rate in growth.items():
        system = build_system(load_vehicle(WHEELSET), None, speed)
        _, _, eigenvalues = modes(system, np.zeros(system.nq))
        assert eigenvalues.real.max() == pytest.approx(rate, rel=1e-4)
    assert growth[100.0] < 0 < growth[120.0]


def test_free_wheelset_oscillates_at_klingels_wavelength():
    """Without suspension, at a walking pace, the kinematic oscillation has Klingel's wavelength
    2π sqrt(b r0 / γ) (1883); the inertia shifts it by O(V²)."""
    vehicle = load_vehicle(WHEELSET)
    free = vehicle.model_copy(update={"force_elements": vehicle.force_elements[:1]})
    speed = 1.0
    system = build_system(free, None, speed)
    _, _, eigenvalues = modes(system, np.zeros(system.nq))
    oscillatory = eigenvalues[eigenvalues.imag > 1e-6]
    kinematic = oscillatory[np.argmin(np.abs(oscillatory.real))]
    wavelength = 2 * np.pi * speed / kinematic.imag
    assert wavelength == pytest.approx(2 * np.pi * np.sqrt(B * R0 / CONICITY), rel=1e-3)
    np.testing.assert_allclose(
        upper_half(eigenvalues), upper_half(np.linalg.eigvals(hand_state_matrix(speed, springs=False))), atol=1e-6
    )


def test_a_wheel_rail_contact_needs_a_running_speed():
    with pytest.raises(ValueError, match="'contact': a wheel-rail contact needs a running speed above 0"):
        build_system(load_vehicle(WHEELSET), None, 0.0)


@pytest.mark.parametrize(
    ("part", "message"),
    [
        (None, "force element 'contact' has the parts lateral_left, .*; the channel names none"),
        ("vertical", "the channel names part 'vertical'"),
    ],
)
def test_a_channel_of_a_contact_names_one_of_its_parts(tmp_path, part, message):
    text = WHEELSET.read_text().replace("part: lateral_left, ", "" if part is None else f"part: {part}, ")
    (tmp_path / "wheelset.yaml").write_text(text)
    with pytest.raises(InputError, match=message):
        load_vehicle(tmp_path / "wheelset.yaml")
    assert "lateral_left" in WheelRailContact.PARTS


def test_a_part_on_an_element_of_one_measure_is_an_error(tmp_path):
    text = WHEELSET.read_text().replace(
        "{name: yaw,",
        "{name: spring_force, kind: element_force, element: primary_lateral_left, part: x, unit: kN}\n  - {name: yaw,",
    )
    (tmp_path / "wheelset.yaml").write_text(text)
    with pytest.raises(InputError, match="'primary_lateral_left' has no parts"):
        load_vehicle(tmp_path / "wheelset.yaml")


def curving_equilibrium(vehicle, speed: float, curving: Curving) -> np.ndarray:
    """[u, y, ψ] of the wheelset at its static equilibrium in the curve [m, m, rad]."""
    system = build_system(vehicle, None, speed, curving=curving)
    return solve_static_equilibrium(system).q


@pytest.mark.parametrize("side", [1.0, -1.0])
@pytest.mark.parametrize("x", [0.0, 2.0])  # the wheelset at the frame's origin, and 2 m ahead of it
def test_a_wheelset_free_in_plan_takes_the_pure_rolling_line_of_a_curve(side, x, tmp_path):
    """Held along x only: the rolling-radius difference carries it round, y − κx²/2 = −b r0 κ / γ (outward of the
    track under it, which lies κx²/2 to the side at x); the uncompensated lateral acceleration a_y is taken by
    lateral creep alone, 2 f22 (ψ − κx) = −m a_y (the track turned by κx there)."""
    lines = WHEELSET.read_text().split("variants:")[0].splitlines()
    held = (
        "  - {name: hold, kind: spring, a: {body: world, point: [0 m, 0 m, 0.475 m]}, b: {body: wheelset, point: "
        "[0 m, 0 m, 0.475 m]}, direction: [1, 0, 0], stiffness: {kind: linear, rate: 4000 kN/m}}"
    )
    text = "\n".join(held if line.startswith("  - {name: primary_lateral_left") else line for line in lines)
    text = "\n".join(line for line in text.splitlines() if not line.startswith("  - {name: primary_"))
    (tmp_path / "free.yaml").write_text(text.replace("[0 m, 0 m, 0.475 m]", f"[{x} m, 0 m, 0.475 m]"))
    free = load_vehicle(tmp_path / "free.yaml")
    assert [e.kind for e in free.force_elements] == ["wheel_rail_contact", "spring"]
    assert free.force_elements[0].center[0] == x
    curvature, speed = side / 650.0, 10.0  # creepages within the creep law's linear band (u < 0.01)
    for cant in (0.0, 0.02, 0.05):  # an uncompensated acceleration outward, then inward (balanced at 0.025 m)
        curving = Curving(curvature, np.arcsin(cant / 1.6))
        lateral_acceleration = curving.gravity(speed, 9.81)[1]
        _, y, yaw = curving_equilibrium(free, speed, curving)
        assert y - curvature * x**2 / 2 == pytest.approx(-B * R0 * curvature / CONICITY, rel=1e-6)
        assert yaw - curvature * x == pytest.approx(-MASS * lateral_acceleration / (2 * F22), rel=1e-6, abs=1e-12)


def test_a_wheelset_on_its_primary_suspension_in_a_curve_solves_the_hand_written_balance():
    """k_y y − 2 f22 ψ = m a_y and k_ψ ψ + 2 f11 b (γ y / r0 + b κ) = 0 (the stiffness rows of the hand model,
    the curve's terms on the right), solved by hand."""
    curving = Curving(1 / 10e3, np.arcsin(0.005 / 1.6))  # a gentle curve: creepages in the law's linear band
    speed = 10.0
    lateral_acceleration = curving.gravity(speed, 9.81)[1]
    stiffness = np.array([[LATERAL_STIFFNESS, -2 * F22], [2 * F11 * B * CONICITY / R0, YAW_STIFFNESS]])
    load = np.array([MASS * lateral_acceleration, -2 * F11 * B**2 * curving.curvature])
    expected = np.linalg.solve(stiffness, load)
    _, y, yaw = curving_equilibrium(load_vehicle(WHEELSET), speed, curving)
    np.testing.assert_allclose([y, yaw], expected, rtol=1e-6)


def test_the_flange_force_is_on_the_wheel_toward_which_the_wheelset_moved(tmp_path):
    """A 350 m curve pushes the wheelset outward (right) past a 2 mm clearance: the right wheel carries the flange
    law of its lateral position, the left none (both carry the same creep force, at rest on the same yaw)."""
    (tmp_path / "flange.csv").write_text("lateral [mm],force [kN]\n-12,-300\n-2,0\n2,0\n12,300\n")
    text = WHEELSET.read_text().replace(
        "    friction_coefficient: 0.3\n",
        "    friction_coefficient: 0.3\n    flange: {kind: table, file: flange.csv}\n",
    )
    (tmp_path / "wheelset.yaml").write_text(text)
    vehicle = load_vehicle(tmp_path / "wheelset.yaml")
    curving = Curving(1 / 350.0, np.arcsin(0.1 / 1.6))
    system = build_system(vehicle, None, 25.0, curving=curving)
    q = solve_static_equilibrium(system).q
    _, _, force = system.forces.evaluate(np.zeros(1), system.rest_state(q)[:, None])
    left, right = (system.forces.names.index(f"contact.lateral_{side}") for side in ("left", "right"))
    y = q[1]  # the wheelset's lateral coordinate: at x_c = 0 the track centre line is the frame's x axis
    assert y < -2e-3
    flange = np.interp(y, [-0.012, -0.002, 0.002, 0.012], [-300e3, 0.0, 0.0, 300e3])
    assert force[left, 0] - force[right, 0] == pytest.approx(-flange, rel=1e-9)
    without = build_system(load_vehicle(WHEELSET), None, 25.0, curving=curving)
    assert solve_static_equilibrium(without).q[1] < y  # without the flange it runs further out


def test_a_contact_on_a_body_that_does_not_exist_names_it(tmp_path):
    (tmp_path / "wheelset.yaml").write_text(
        WHEELSET.read_text().replace("    body: wheelset\n", "    body: wheelsett\n")
    )
    with pytest.raises(InputError, match=r"force_elements\[0\]\.body: force element 'contact': body 'wheelsett' does"):
        load_vehicle(tmp_path / "wheelset.yaml")
