"""Verification of the model builder against closed forms and an independent scipy integration."""

from __future__ import annotations

import numpy as np
import pytest
import yaml
from scipy.integrate import solve_ivp

from tests.conftest import ROOT, one_dof
from vdstudy.analysis.modal import modes
from vdstudy.excitations.obstacle_track import obstacle_height
from vdstudy.model.statics import SETTLED, StaticEquilibriumError, solve_static_equilibrium
from vdstudy.model.system import build_system
from vdstudy.plan import make_plan
from vdstudy.scaling import scaled_vehicle
from vdstudy.schema.study import Solver
from vdstudy.schema.vehicle_file import load_vehicle
from vdstudy.simulate import integrate, run_case

G = 9.81
MS, MU, KS, CS, KT, CT = 250.0, 35.0, 16e3, 1.2e3, 180e3, 100.0  # vehicles/quarter_car.yaml


def quarter_car(write_yaml, preload="-2.4525 kN", suspension_damping="1.2 kN s/m", tire_damping="0.1 kN s/m"):
    data = yaml.safe_load((ROOT / "vehicles/quarter_car.yaml").read_text())
    suspension, tire = data["force_elements"]
    suspension["stiffness"]["preload"] = preload
    suspension["damping"]["rate"] = suspension_damping
    tire["damping"]["rate"] = tire_damping
    return load_vehicle(write_yaml("quarter_car.yaml", data))


def test_static_deflections_are_m_g_over_k(write_yaml):
    vehicle = quarter_car(write_yaml, preload="0 kN")
    q = solve_static_equilibrium(build_system(vehicle)).q  # [sprung z, unsprung z] from the design position
    tire_deflection = -q[1]
    suspension_deflection = q[1] - q[0]
    assert tire_deflection == pytest.approx((MS + MU) * G / KT, rel=1e-9)
    assert suspension_deflection == pytest.approx(MS * G / KS, rel=1e-9)


@pytest.mark.parametrize("factor", [0.9, 1.15])
def test_static_equilibrium_with_a_scaled_preloaded_spring(write_yaml, factor):
    """Scaling the suspension law scales its preload too: the body rises or sinks while the tire, which just
    touches the road in the design configuration, must carry the whole weight (the root finders alone stall)."""
    vehicle = scaled_vehicle(quarter_car(write_yaml), {"suspension_stiffness": factor})
    equilibrium = solve_static_equilibrium(build_system(vehicle))
    preload = MS * G  # the file's preload carries the body in the design configuration
    extension = preload * (1 - 1 / factor) / KS  # factor·(−preload + KS·s) = −MS·G
    assert -equilibrium.q[1] == pytest.approx((MS + MU) * G / KT, rel=1e-9)
    assert equilibrium.q[0] - equilibrium.q[1] == pytest.approx(extension, rel=1e-7)
    assert equilibrium.method == SETTLED


@pytest.mark.parametrize("kinematics", ["linearized", "exact"])
def test_a_spring_too_soft_for_its_load_has_no_physical_equilibrium(write_yaml, kinematics):
    """×0.1 the suspension carries at most 0.73 kN before it reaches zero length; the body weighs 2.45 kN."""
    vehicle = scaled_vehicle(quarter_car(write_yaml), {"suspension_stiffness": 0.1})
    with pytest.raises(
        StaticEquilibriumError,
        match="force element 'suspension' would be compressed by .* through its whole length of 300.0 mm",
    ):
        solve_static_equilibrium(build_system(vehicle, kinematics=kinematics))


def test_undamped_natural_frequencies_match_the_two_dof_eigenvalues(write_yaml):
    vehicle = quarter_car(write_yaml, suspension_damping="0 kN s/m", tire_damping="0 kN s/m")
    system = build_system(vehicle)
    frequencies, zeta, _ = modes(system, solve_static_equilibrium(system).q)
    stiffness = np.array([[KS, -KS], [-KS, KS + KT]])
    mass = np.diag([MS, MU])
    expected = np.sqrt(np.sort(np.linalg.eigvals(np.linalg.solve(mass, stiffness)).real)) / (2 * np.pi)
    # closed form of the same eigenvalues: ω² = (b ∓ sqrt(b² − 4 ks kt / (ms mu))) / 2
    b = KS / MS + (KS + KT) / MU
    closed = np.sqrt(
        [(b - np.sqrt(b**2 - 4 * KS * KT / (MS * MU))) / 2, (b + np.sqrt(b**2 - 4 * KS * KT / (MS * MU))) / 2]
    )
    assert expected == pytest.approx(closed / (2 * np.pi), rel=1e-12)
    assert frequencies == pytest.approx(expected, rel=1e-9)  # the linearization is exact here: 4e-12 measured
    assert np.all(np.abs(zeta) < 1e-6)


@pytest.mark.parametrize("integrator", ["runge_kutta3", "runge_kutta5", "radau3"])
def test_free_decay_of_a_damped_one_dof_oscillator_matches_the_analytic_solution(write_yaml, integrator):
    m, k, c, x0 = 100.0, 40e3, 400.0, 0.02
    vehicle = load_vehicle(one_dof(write_yaml, damping=f"{c} N s/m"))  # 100 kg, 40 kN/m
    solver = Solver(integrator=integrator, accuracy=1e-6)
    times, states, _, _ = integrate(build_system(vehicle), np.array([x0, 0.0]), 1.0, solver)
    omega_n = np.sqrt(k / m)
    zeta = c / (2 * np.sqrt(k * m))
    omega_d = omega_n * np.sqrt(1 - zeta**2)
    analytic = (
        x0
        * np.exp(-zeta * omega_n * times)
        * (np.cos(omega_d * times) + zeta * omega_n / omega_d * np.sin(omega_d * times))
    )
    # accuracy 1e-6 reaches 1.0e-5 × x0 with RK3, 2.2e-7 with RK5 and 1.7e-6 with radau3 (measured; radau3 ran
    # only once the states were sampled from the recorded steps); a 1 % error in k or c shifts the decay by about
    # 1e-3 × x0
    assert np.max(np.abs(states[0] - analytic)) <= 2e-4 * x0


def _independent_quarter_car(speed, duration, start):
    """The same quarter car written out by hand and integrated with scipy's Radau solver: times [s], suspension
    deflection from static [m] and the sprung mass's acceleration [m/s²] at every millisecond."""
    x_static_u = -(MS + MU) * G / KT  # unsprung static position (design position 0)
    x_static_s = x_static_u  # preload carries the sprung weight: suspension at design length

    def road(t):
        z, slope = obstacle_height(np.array([speed * t - start]), 0.060, 0.551, 0.500)
        return z[0], slope[0] * speed

    def rhs(t, y):
        zs, zu, vs, vu = y
        zr, vr = road(t)
        suspension = KS * (zs - zu) + CS * (vs - vu) - MS * G  # tension, preload −ms·g
        compression = zr - zu  # tire compression from the design position (free radius = centre height)
        tire = max(KT * compression + CT * (vr - vu), 0.0) if compression > 0 else 0.0
        return [vs, vu, (-suspension - MS * G) / MS, (suspension + tire - MU * G) / MU]

    t = np.arange(0.0, duration + 1e-12, 0.001)
    sol = solve_ivp(
        rhs,
        (0, duration),
        [x_static_s, x_static_u, 0, 0],
        method="Radau",
        t_eval=t,
        rtol=1e-9,
        atol=1e-12,
        max_step=1e-3,
    )
    sprung_acceleration = np.array([rhs(ti, yi)[2] for ti, yi in zip(t, sol.y.T, strict=True)])
    return t, (sol.y[0] - sol.y[1]) - (x_static_s - x_static_u), sprung_acceleration


@pytest.mark.parametrize("speed_kmh", [10, 43])
def test_quarter_car_over_one_obstacle_matches_an_independent_scipy_integration(write_yaml, speed_kmh):
    study = write_yaml(
        "study.yaml",
        {
            "title": "quarter car over one obstacle",
            "kind": "baseline",
            "vehicle": str(ROOT / "vehicles/quarter_car.yaml"),
            "speed": f"{speed_kmh} km/h",
            "excitation": {
                "kind": "obstacle_track",
                "obstacles": [{"position": "1 m", "side": "both"}],
                "run_out": "2 m",
            },
            "solver": {"accuracy": 1e-6},
        },
    )
    plan = make_plan(study)
    histories, _ = run_case(plan, plan.cases[0])
    t, deflection, _ = _independent_quarter_car(plan.loaded.study.speed, plan.duration, 1.0)
    ours = histories["suspension_deflection"].to_numpy() / 1e3
    # accuracy 1e-6 against Radau at rtol 1e-9: 3e-6 of the peak measured (10 and 43 km/h); allowed 1e-4, 30×
    # that, so a 1 % error of any force law, a sign flip of a road or rate term or a tensile tire fails here
    assert ours.min() == pytest.approx(deflection.min(), rel=1e-4)
    assert ours.max() == pytest.approx(deflection.max(), rel=1e-4)
    assert np.max(np.abs(ours - deflection)) < 1e-4 * np.max(np.abs(deflection))
