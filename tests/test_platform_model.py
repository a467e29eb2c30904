"""The container platform on 18-9945 bogies: every loading rests on its wheels and has plausible body modes."""

from functools import cache

import numpy as np
import pytest

from tests.conftest import ROOT
from vdstudy.kinds.critical_damping.analysis import from_eigenvalues
from vdstudy.model.linearization import state_matrix
from vdstudy.model.statics import solve_static_equilibrium
from vdstudy.model.system import build_system
from vdstudy.scaling import scaled_vehicle, total_damping
from vdstudy.schema.vehicle_file import load_vehicle

PATH = ROOT / "vehicles" / "container_platform_18-9945.yaml"
LOADINGS = ("empty", "medium", "laden")
# Igembayev et al. 2017, Table 2: critical total damping of all car dampers for bouncing Z [kN s/m]
# (reference/railcar_critical_damping.csv of the shared paper data).
PAPER_BOUNCE_CRITICAL = {"empty": 830.0, "medium": 1400.0, "laden": 1800.0}


@cache
def linearized(loading: str):
    """(system, q at rest, mass matrix, A without dampers, A with the file's dampers) of one loading."""
    vehicle = load_vehicle(PATH, loading)
    system = build_system(vehicle)
    q = solve_static_equilibrium(system).q
    undamped = build_system(scaled_vehicle(vehicle, {"all_dampers": 0.0}))
    context = system.plant.GetMyContextFromRoot(system.diagram.CreateDefaultContext())
    system.plant.SetPositions(context, q)
    mass = system.plant.CalcMassMatrix(context)
    return system, q, mass, state_matrix(undamped, undamped.rest_state(q)), state_matrix(system, system.rest_state(q))


def dominant(vectors: np.ndarray, mass: np.ndarray, index: int) -> np.ndarray:
    """Columns (mode shapes in q) whose kinetic energy is largest in coordinate `index`."""
    energy = np.abs(vectors) ** 2 * np.diag(mass)[:, None]
    return np.argmax(energy, axis=0) == index


def body_index(system, coordinate: str) -> int:
    return system.plant_model.coordinate_index[("car_body_motion", coordinate)][0]


def undamped_frequency(loading: str, coordinate: str) -> float:
    """Undamped natural frequency [Hz] of the car body's bounce, roll or pitch mode."""
    system, _, mass, without_dampers, _ = linearized(loading)
    nq = system.nq
    omega_squared, shapes = np.linalg.eig(-without_dampers[nq:, :nq])
    mode = np.flatnonzero(dominant(shapes, mass, body_index(system, coordinate)))
    assert mode.size == 1
    return float(np.sqrt(omega_squared[mode[0]].real) / (2 * np.pi))


def critical_total_damping(loading: str, channel: str) -> float:
    """Total coefficient of all vertical dampers [N s/m] at which the body mode moving `channel` turns aperiodic."""
    vehicle = load_vehicle(PATH, loading)
    scale, note, _ = from_eigenvalues(vehicle, "all_dampers", vehicle.channel(channel), 0.5, 20.0)
    assert not note, note
    return scale * total_damping(vehicle, "all_dampers")


@pytest.mark.parametrize("loading", LOADINGS)
def test_static_wheel_loads_sum_to_the_weight_and_are_equal_on_the_symmetric_car(loading):
    system, q, *_ = linearized(loading)
    _, _, forces = system.forces.evaluate(0.0, system.rest_state(q))
    wheel_loads = forces[system.forces.tire_index]
    weight = system.vehicle.gravity * sum(body.mass for body in system.vehicle.bodies)
    assert wheel_loads.size == 8
    assert wheel_loads.sum() == pytest.approx(weight, rel=1e-3)
    np.testing.assert_allclose(wheel_loads, weight / 8, rtol=1e-3)


def test_a_raised_wheelset_unloads_its_wheels():
    system, q, *_ = linearized("empty")
    raised = q.copy()
    raised[system.plant_model.coordinate_index[("wheelset_1_motion", "bounce")][0]] += 1e-3
    _, _, forces = system.forces.evaluate(0.0, system.rest_state(raised))
    names = [system.forces.names[i] for i in system.forces.tire_index]
    loads = dict(zip(names, forces[system.forces.tire_index], strict=True))
    assert loads["wheel_1_left"] == loads["wheel_1_right"] == 0.0
    assert loads["wheel_2_left"] > 0.0


@pytest.mark.parametrize("coordinate", ["bounce", "pitch"])
def test_body_frequencies_are_those_of_a_freight_car_and_fall_with_the_load(coordinate):
    # Linear spring sets: a laden freight car bounces and pitches at 1-3 Hz, an empty one at 3-6 Hz.
    frequencies = [undamped_frequency(loading, coordinate) for loading in LOADINGS]
    assert 3.0 < frequencies[0] < 6.0
    assert 1.0 < frequencies[2] < 3.0
    assert frequencies[0] > frequencies[1] > frequencies[2]


@pytest.mark.parametrize("loading", LOADINGS)
def test_bounce_critical_damping_is_of_the_order_of_the_papers(loading):
    ours = critical_total_damping(loading, "body_bounce") / 1e3
    assert 0.5 < ours / PAPER_BOUNCE_CRITICAL[loading] < 2.0
