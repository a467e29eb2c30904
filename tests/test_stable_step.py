"""The explicit integrators' stability bound (vdstudy.model.stable_step) against Drake's own integrators, and the
cap it puts on a stiff oscillator's largest step."""

from __future__ import annotations

import numpy as np
import pytest
import yaml
from pydrake.systems.analysis import ResetIntegratorFromFlags, Simulator
from pydrake.systems.primitives import LinearSystem

from tests.conftest import ROOT
from vdstudy.excitations import road_of
from vdstudy.loading import load_study
from vdstudy.model.stable_step import STABILITY_MARGIN, stability_bound, stable_max_step
from vdstudy.model.statics import solve_static_equilibrium
from vdstudy.model.system import build_system
from vdstudy.plan import make_plan
from vdstudy.simulate import run_case


def oscillator_eigenvalue(omega: float, zeta: float) -> complex:
    """λ = ω(−ζ + i√(1 − ζ²)) [1/s] of a damped oscillator (ζ ≥ 1: the faster real root)."""
    if zeta >= 1:
        return complex(-omega * (zeta + np.sqrt(zeta**2 - 1)), 0.0)
    return complex(-zeta * omega, omega * np.sqrt(1 - zeta**2))


def growth_over_fixed_steps(eigenvalue: complex, integrator: str, step: float, steps: int = 400) -> float:
    """|x(end)| / |x(0)| of Drake's `integrator` at fixed `step` [s] on ẋ = A x with A's eigenvalues λ, λ̄."""
    a, b = eigenvalue.real, eigenvalue.imag
    matrix = np.array([[a, b], [-b, a]]) if b else np.diag([a, a])
    system = LinearSystem(matrix, np.zeros((2, 1)), np.zeros((1, 2)), np.zeros((1, 1)))
    simulator = Simulator(system)
    context = simulator.get_mutable_context()
    system.get_input_port().FixValue(context, [0.0])
    context.SetContinuousState([1.0, 0.0])
    drake_integrator = ResetIntegratorFromFlags(simulator, integrator, step)
    drake_integrator.set_fixed_step_mode(True)
    simulator.Initialize()
    simulator.AdvanceTo(steps * step)
    return float(np.linalg.norm(context.get_continuous_state_vector().CopyToVector()))


@pytest.mark.parametrize("integrator", ["runge_kutta2", "runge_kutta3", "bogacki_shampine3", "runge_kutta5"])
@pytest.mark.parametrize("zeta", [0.035, 0.3, 2.0])
def test_drake_s_fixed_step_integrators_decay_just_below_the_bound_and_grow_just_above(integrator, zeta):
    eigenvalue = oscillator_eigenvalue(1000.0, zeta)
    bound = stability_bound(np.array([eigenvalue, eigenvalue.conjugate()]), integrator)
    assert 1e-4 < bound < 1e-2
    # |R| moves by about 1 % over ±3 % of the step: e^(∓4) over 400 steps, far from 1 either way
    assert growth_over_fixed_steps(eigenvalue, integrator, 0.97 * bound) < 0.5
    assert growth_over_fixed_steps(eigenvalue, integrator, 1.03 * bound) > 2.0


def test_known_bounds_on_the_negative_real_axis_and_no_bound_for_implicit_or_undamped_modes():
    # the real roots of R(z) = −1: Heun's method −2, Kutta's third order −2.5127
    assert stability_bound(np.array([-1000.0]), "runge_kutta2") == pytest.approx(2e-3, rel=1e-8)
    assert stability_bound(np.array([-1000.0]), "runge_kutta3") == pytest.approx(2.5127453266e-3, rel=1e-8)
    assert stability_bound(np.array([-1000.0]), "radau3") == np.inf
    assert stability_bound(np.array([1000j, -1000j, 0.0]), "runge_kutta3") == np.inf
    # the fastest mode decides
    assert stability_bound(np.array([-10.0, -1000.0, -100.0]), "runge_kutta3") == pytest.approx(2.5127453266e-3)


def stiff_one_dof(tmp_path, stiffness: float, damping: float):
    """The 1-DOF oscillator of tests/fixtures (100 kg) with `stiffness` [N/m] and `damping` [N s/m], its study."""
    vehicle = yaml.safe_load((ROOT / "tests/fixtures/one_dof.yaml").read_text())
    vehicle["force_elements"][0]["stiffness"]["rate"] = f"{stiffness} N/m"
    vehicle["force_elements"][1]["damping"]["rate"] = f"{damping} N*s/m"
    (tmp_path / "one_dof.yaml").write_text(yaml.safe_dump(vehicle))
    study = yaml.safe_load((ROOT / "tests/fixtures/one_dof_critical_damping.yaml").read_text())
    study["solver"] = {"accuracy": 1e-4, "max_step": "5 ms", "output_step": "1 ms"}
    study["critical_damping"]["scales"] = [1.0, 2.0]
    study["critical_damping"]["duration"] = "0.2 s"
    path = tmp_path / "study.yaml"
    path.write_text(yaml.safe_dump(study))
    return path


def test_a_stiff_oscillator_s_largest_step_is_capped_below_its_bound(tmp_path):
    mass, omega, zeta = 100.0, 2000.0, 0.05  # RK3 bound about 0.86 ms, far below the 5 ms max_step
    study = stiff_one_dof(tmp_path, mass * omega**2, 2 * zeta * omega * mass)
    loaded = load_study(study)
    system = build_system(loaded.vehicle, road_of(loaded.study.excitation), 0.0, "linearized")
    x0 = system.rest_state(solve_static_equilibrium(system).q)
    eigenvalue = oscillator_eigenvalue(omega, zeta)
    expected = STABILITY_MARGIN * stability_bound(np.array([eigenvalue, eigenvalue.conjugate()]), "runge_kutta3")
    assert stable_max_step(system, x0, "runge_kutta3") == pytest.approx(expected, rel=1e-6)
    plan = make_plan(study)
    _, record = run_case(plan, plan.cases[0])
    assert record["statistics"]["largest_step_s"] <= expected * (1 + 1e-9)


def test_derivatives_that_are_not_finite_give_no_cap(monkeypatch):
    """(Drake itself raises on a NaN generalized force; a NaN internal-state rate reaches the derivatives.)"""
    from vdstudy.model import stable_step

    monkeypatch.setattr(stable_step, "state_matrix", lambda system, x0: np.array([[np.nan]]))
    assert stable_step.stable_max_step(None, np.zeros(1), "runge_kutta3") == np.inf
