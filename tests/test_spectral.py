"""The frequency-domain method (vdstudy.analysis.spectral) against the quarter car written out by hand: its
frequency responses, and on an ISO 8608 road the time-domain a_w and dynamic tire-load ratio of a simulated case
against the tool's spectral values and a hand-written spectral computation, within the expected scatter."""

from __future__ import annotations

import numpy as np
import pytest
import yaml

from tests.conftest import ROOT
from tests.test_physics_quarter_car import CS, CT, KS, KT, MS, MU
from vdstudy.analysis.spectral import band_frequencies, linear_model, road_psd_in_time
from vdstudy.excitations.irregularities import iso_8608_psd
from vdstudy.excitations.tracks import LEFT, RIGHT
from vdstudy.model.statics import solve_static_equilibrium
from vdstudy.model.system import build_system
from vdstudy.schema.vehicle_file import load_vehicle

G = 9.81
BODY_Z = {
    "name": "body_z",
    "kind": "acceleration",
    "at": {"body": "sprung_mass", "point": ["0 m", "0 m", "0.6 m"]},
    "unit": "m/s^2",
}


def quarter_car_with_accelerometer(write_yaml):
    data = yaml.safe_load((ROOT / "vehicles/quarter_car.yaml").read_text())
    data["channels"].append(BODY_Z)
    return write_yaml("quarter_car.yaml", data)


def by_hand(frequency: np.ndarray, tire_damping: float = CT) -> dict[str, np.ndarray]:
    """The 2-DOF quarter car's responses to the road height [per m]: [−ω² M + jω C + K] z = [0, k_t + jω c_t] h;
    body acceleration −ω² z_s [m/s²], tire force (k_t + jω c_t)(1 − z_u) [kN], suspension deflection z_s − z_u
    [mm] (extension positive)."""
    omega = 2 * np.pi * frequency
    tire = KT + 1j * omega * tire_damping
    suspension = KS + 1j * omega * CS
    matrices = np.empty((omega.size, 2, 2), dtype=complex)
    matrices[:, 0, 0] = -(omega**2) * MS + suspension
    matrices[:, 0, 1] = matrices[:, 1, 0] = -suspension
    matrices[:, 1, 1] = -(omega**2) * MU + suspension + tire
    road = np.stack([np.zeros_like(tire), tire], axis=1)[:, :, None]
    z = np.linalg.solve(matrices, road)[:, :, 0]
    return {
        "body_z": -(omega**2) * z[:, 0],
        "tire_force": tire * (1 - z[:, 1]) / 1e3,
        "suspension_deflection": (z[:, 0] - z[:, 1]) * 1e3,
    }


def test_the_quarter_cars_frequency_responses_are_those_written_out_by_hand(write_yaml):
    vehicle = load_vehicle(quarter_car_with_accelerometer(write_yaml))
    system = build_system(vehicle)
    q_static = solve_static_equilibrium(system).q
    channels = ("body_z", "tire_force", "suspension_deflection")
    model = linear_model(system, q_static, channels)
    frequency = np.geomspace(0.1, 100.0, 300)
    ours = model.responses(frequency, speed=20.0)
    assert np.all(ours[LEFT] == 0)  # the single tire runs on the right track (y = 0)
    expected = by_hand(frequency)
    for k, name in enumerate(channels):
        scale = np.max(np.abs(expected[name]))
        assert np.max(np.abs(ours[RIGHT][k] - expected[name])) < 1e-8 * scale, name  # measured 2e-10
    assert model.static[channels.index("tire_force")] == pytest.approx((MS + MU) * G / 1e3, rel=1e-9)


def _study_on_a_class_c_road(write_yaml, length="1000 m"):
    """The quarter car with an accelerometer on an ISO 8608 class C road at 72 km/h, its comfort and road-holding
    metrics in the time domain (iso2631, road_holding) and by the frequency-domain method (spectral)."""
    comfort = {"channels": ["body_z"], "quantity": "a_w", "weighting": "Wk"}
    load = {"channels": ["tire_force"], "quantity": "load_ratio"}
    return write_yaml(
        "study.yaml",
        {
            "title": "quarter car on an ISO 8608 class C road",
            "kind": "baseline",
            "vehicle": str(quarter_car_with_accelerometer(write_yaml)),
            "speed": "72 km/h",
            "excitation": {
                "kind": "random_track",
                "psd": "iso8608",
                "profile_class": "C",
                "seed": 7,
                "length": length,
                "fade_in": "20 m",
                "shortest_wavelength": "0.5 m",
                "longest_wavelength": "100 m",
            },
            "channels": ["body_z", "tire_force"],
            "metrics": [
                {"name": "a_w", "kind": "iso2631", **comfort},
                {"name": "a_w_spectral", "kind": "spectral", **comfort},
                {"name": "load", "kind": "road_holding", **load},
                {"name": "load_spectral", "kind": "spectral", **load},
            ],
        },
    )


@pytest.mark.slow
def test_on_an_iso_8608_road_the_time_domain_agrees_with_both_spectral_computations(write_yaml):
    """Class C road at 72 km/h over 1 km: a_w (Wk) of the body and the tire-load ratio σ(F − F_static)/F_static
    of the simulated case (metrics iso2631 and road_holding) against the tool's spectral values (metric spectral)
    and the hand-written ones, within the expected scatter of a time-domain r.m.s. over the window; the two
    spectral values within 1e-4."""
    from vdstudy.analysis.extremes import case_extremes
    from vdstudy.comfort.weighting import WEIGHTINGS
    from vdstudy.metrics.table import case_metrics
    from vdstudy.plan import make_plan
    from vdstudy.simulate import run_case

    plan = make_plan(_study_on_a_class_c_road(write_yaml))
    histories, record = run_case(plan, plan.cases[0])
    assert record["tire_lift_off"]["tire"]["lift_offs"] == 0  # the linear model holds
    specs = plan.loaded.study.metrics
    value = case_metrics(histories, record, specs, case_extremes(histories, record)).set_index("metric")["value"]

    speed = plan.loaded.study.speed
    frequency = band_frequencies(speed, 0.5, 100.0)
    road = road_psd_in_time(lambda omega: iso_8608_psd(omega, "C"), frequency, speed)
    hand = by_hand(frequency)
    weighting = np.abs(WEIGHTINGS["Wk"].response(frequency)) ** 2
    a_w_hand = np.sqrt(np.trapezoid(np.abs(hand["body_z"]) ** 2 * weighting * road, frequency))
    ratio_hand = np.sqrt(np.trapezoid(np.abs(hand["tire_force"]) ** 2 * road, frequency)) / ((MS + MU) * G / 1e3)
    assert value["a_w_spectral"] == pytest.approx(a_w_hand, rel=1e-4)
    assert value["load_spectral"] == pytest.approx(ratio_hand, rel=1e-4)

    scatter_a_w = record["spectral"]["metrics"]["a_w_spectral"]["scatter"]["run"]
    scatter_ratio = record["spectral"]["metrics"]["load_spectral"]["scatter"]["run"]
    # a Gaussian road would scatter by 1.9 % (a_w) and 1.7 % (ratio) over this window; measured 0.013 % and 0.06 %:
    # the profile has the PSD's exact amplitudes with random phases, and the window covers nearly its period
    assert 0.01 < scatter_a_w < 0.03 and 0.01 < scatter_ratio < 0.03
    assert value["a_w"] == pytest.approx(value["a_w_spectral"], rel=min(3 * scatter_a_w, 0.005))
    assert value["load"] == pytest.approx(value["load_spectral"], rel=min(3 * scatter_ratio, 0.005))


def test_the_spectral_value_is_not_given_when_a_tire_lifts_off(write_yaml):
    """The linear model holds only with every tire on the road: a case whose tire lifted off gets NaN and why."""
    from vdstudy.metrics.spectral import evaluate
    from vdstudy.plan import make_plan

    plan = make_plan(_study_on_a_class_c_road(write_yaml))
    system = build_system(plan.loaded.vehicle)
    specs = [m for m in plan.loaded.study.metrics if m.kind == "spectral"]
    q_static = solve_static_equilibrium(system).q
    args = (system, q_static, specs, plan.loaded.study.excitation, plan.loaded.study.speed, plan.cases[0].windows)
    on_the_road = evaluate(*args, {"tire": 0})["metrics"]
    assert all(np.isfinite(entry["value"]) and "invalid" not in entry for entry in on_the_road.values())
    lifted = evaluate(*args, {"tire": 3})["metrics"]
    for entry in lifted.values():
        assert np.isnan(entry["value"])
        assert entry["invalid"].startswith("tires lifted off in the time domain (tire 3 times)")
