"""The frequency-domain method (vdstudy.analysis.spectral) against the quarter car written out by hand: its
frequency responses, and on an ISO 8608 road the time-domain a_w and dynamic tire-load ratio of a simulated case
against the tool's spectral values and a hand-written spectral computation, within the expected scatter."""

from __future__ import annotations

import numpy as np
import pytest
import yaml

from tests.conftest import ROOT
from tests.test_physics_quarter_car import CS, CT, KS, KT, MS, MU
from vdstudy.analysis.spectral import band_frequencies, linear_model, mean_square, relative_scatter, road_psd_in_time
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


def by_hand(frequency: np.ndarray) -> dict[str, np.ndarray]:
    """The 2-DOF quarter car's responses to the road height [per m]: [−ω² M + jω C + K] z = [0, k_t + jω c_t] h;
    body acceleration −ω² z_s [m/s²], tire force (k_t + jω c_t)(1 − z_u) [kN], suspension deflection z_s − z_u
    [mm] (extension positive)."""
    omega = 2 * np.pi * frequency
    tire = KT + 1j * omega * CT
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


@pytest.mark.slow
def test_on_an_iso_8608_road_the_time_domain_agrees_with_both_spectral_computations(write_yaml):
    """Class C road at 72 km/h over 1 km: a_w (Wk) of the body and the tire-load ratio σ(F − F_static)/F_static
    of the simulated case against the tool's spectral values and the hand-written ones, within the expected
    scatter of a time-domain r.m.s. over that window; the two spectral values within 1e-4."""
    from vdstudy.comfort.iso2631 import weighted_rms
    from vdstudy.comfort.weighting import WEIGHTINGS, weigh
    from vdstudy.plan import make_plan
    from vdstudy.simulate import run_case

    band = {"shortest_wavelength": "0.5 m", "longest_wavelength": "100 m"}
    study = write_yaml(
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
                "length": "1000 m",
                "fade_in": "20 m",
                **band,
            },
            "channels": ["body_z", "tire_force"],
        },
    )
    plan = make_plan(study)
    histories, record = run_case(plan, plan.cases[0])
    assert record["tire_lift_off"]["tire"]["lift_offs"] == 0  # the linear model holds
    window = record["windows"][0]
    time = histories["time_s"].to_numpy()
    late = time >= window["start"]
    step, duration, speed = time[1] - time[0], window["end"] - window["start"], plan.loaded.study.speed
    a_w_time = weighted_rms(weigh(histories["body_z"].to_numpy(), step, "Wk")[late])
    force = histories["tire_force"].to_numpy()
    ratio_time = np.std(force[late] - force[0]) / force[0]

    frequency = band_frequencies(speed, 0.5, 100.0)
    road = road_psd_in_time(lambda omega: iso_8608_psd(omega, "C"), frequency, speed)
    system = build_system(load_vehicle(quarter_car_with_accelerometer(write_yaml)))
    model = linear_model(system, solve_static_equilibrium(system).q, ("body_z", "tire_force"))
    psd = model.output_psd(frequency, speed, road, same_tracks=False)
    weighting = np.abs(WEIGHTINGS["Wk"].response(frequency)) ** 2
    a_w_psd = psd[0] * weighting
    a_w_spectral = np.sqrt(mean_square(a_w_psd, frequency))
    ratio_spectral = np.sqrt(mean_square(psd[1], frequency)) / model.static[1]

    hand = by_hand(frequency)
    a_w_hand = np.sqrt(np.trapezoid(np.abs(hand["body_z"]) ** 2 * weighting * road, frequency))
    ratio_hand = np.sqrt(np.trapezoid(np.abs(hand["tire_force"]) ** 2 * road, frequency)) / ((MS + MU) * G / 1e3)
    assert a_w_spectral == pytest.approx(a_w_hand, rel=1e-4)
    assert ratio_spectral == pytest.approx(ratio_hand, rel=1e-4)

    scatter_a_w = relative_scatter(a_w_psd, frequency, duration)
    scatter_ratio = relative_scatter(psd[1], frequency, duration)
    # a Gaussian road would scatter by 1.9 % (a_w) and 1.7 % (ratio) over this window; measured 0.013 % and 0.06 %:
    # the profile has the PSD's exact amplitudes with random phases, and the window covers nearly its period
    assert a_w_time == pytest.approx(a_w_spectral, rel=min(3 * scatter_a_w, 0.005))
    assert ratio_time == pytest.approx(ratio_spectral, rel=min(3 * scatter_ratio, 0.005))
    assert 0.01 < scatter_a_w < 0.03 and 0.01 < scatter_ratio < 0.03
