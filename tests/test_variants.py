"""Vehicle variants, the comparison with measured extremes, tire lift-off, and energy conservation."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
import yaml

from tests.conftest import ROOT
from vdstudy.excitations.obstacle_track import TrackRoad
from vdstudy.kinds.variants.analysis import check_variant_findings, comparison, mean_absolute_differences
from vdstudy.kinds.variants.settings import VariantFinding
from vdstudy.model.channels import tire_lift_off
from vdstudy.model.statics import solve_static_equilibrium
from vdstudy.model.system import build_system
from vdstudy.plan import make_plan
from vdstudy.schema.errors import InputError
from vdstudy.schema.study import Solver
from vdstudy.schema.vehicle_file import load_vehicle
from vdstudy.simulate import integrate

TROLLEYBUS = ROOT / "vehicles/skoda_21tr.yaml"
VARIANTS_STUDY = ROOT / "studies/trolleybus_43kmh_damper_variants.yaml"


def test_variants_replace_the_dampers_as_the_2005_paper_describes():
    kinds = {
        name: load_vehicle(TROLLEYBUS, name).element("damper_rear_left")
        for name in ("bilinear", "measured", "measured_silentblocks")
    }
    assert (kinds["bilinear"].kind, kinds["bilinear"].damping.kind) == ("damper", "bilinear")
    assert (kinds["measured"].kind, kinds["measured"].damping.kind) == ("damper", "table")
    assert kinds["measured_silentblocks"].kind == "bushing_in_series_with_damper"
    assert load_vehicle(TROLLEYBUS).element("damper_rear_left").kind == "bushing_in_series_with_damper"
    # a variant keeps the geometry of the element it overrides
    assert kinds["bilinear"].a == load_vehicle(TROLLEYBUS).element("damper_rear_left").a


@pytest.mark.parametrize(
    ("damper", "speeds"), [("damper_front_right", (-1.5, 1.5)), ("damper_rear_right", (-1.0, 0.8))]
)
def test_measured_dampers_are_steeper_than_the_extrapolated_bilinear_ones(damper, speeds):
    bilinear = load_vehicle(TROLLEYBUS, "bilinear").element(damper).damping.as_table()
    measured = load_vehicle(TROLLEYBUS, "measured").element(damper).damping.as_table()
    for speed in speeds:  # the ends of the measured range (front ±1.5 m/s, rear −1 … +0.8 m/s)
        extrapolated = np.interp(speed, *bilinear, left=None, right=None)
        if abs(speed) > 0.5:
            x, f = bilinear
            i = (0, 1) if speed < 0 else (-2, -1)
            extrapolated = f[i[1]] + (speed - x[i[1]]) * (f[i[1]] - f[i[0]]) / (x[i[1]] - x[i[0]])
        assert abs(np.interp(speed, *measured)) > abs(extrapolated)
        assert measured[0][0] == pytest.approx(speeds[0]) and measured[0][-1] == pytest.approx(speeds[1])


def test_an_unknown_variant_and_a_bad_override_name_the_file_and_the_variant(write_yaml):
    data = yaml.safe_load((ROOT / "vehicles/quarter_car.yaml").read_text())
    data["variants"] = [{"name": "soft", "elements": {"suspension": {"stiffness": {"kind": "linear", "rate": "9 kg"}}}}]
    path = write_yaml("quarter_car.yaml", data)
    with pytest.raises(InputError) as caught:
        load_vehicle(path)
    assert str(path) in str(caught.value) and "variant 'soft'" in str(caught.value)
    assert "is not a stiffness" in str(caught.value)
    data["variants"] = [
        {"name": "soft", "elements": {"suspension": {"stiffness": {"kind": "linear", "rate": "9 kN/m"}}}}
    ]
    with pytest.raises(InputError, match="there is no variant 'hard'"):
        load_vehicle(write_yaml("quarter_car.yaml", data), "hard")
    assert load_vehicle(path, "soft").element("suspension").stiffness.rate == pytest.approx(9000.0)


def test_comparison_table_and_its_agreement_by_hand():
    plan = make_plan(VARIANTS_STUDY)
    reference = pd.read_csv(plan.loaded.reference_path, comment="#")
    rows = []
    for case, shift in (("bilinear", 2.0), ("measured", -1.0), ("measured_silentblocks", 0.5)):
        for r in reference.itertuples(index=False):
            for channel in reference.columns[2:]:
                rows.append(
                    {
                        "case": case,
                        "channel": channel,
                        "window": f"obstacle_{r.obstacle}",
                        "extreme": r.value,
                        "value": getattr(r, channel) + (shift if r.value == "min" else 3 * shift),
                        "unit": "mm",
                    }
                )
    long = pd.DataFrame(rows)
    extremes = long.pivot_table(
        index=["case", "channel", "window", "unit"], columns="extreme", values="value"
    ).reset_index()
    table = comparison(plan, extremes)
    assert len(table) == 3 * 24 and list(dict.fromkeys(table["source"])) == [
        "bilinear",
        "measured",
        "measured_silentblocks",
    ]
    agreement = mean_absolute_differences(table, {"rear": ["right_rear", "left_rear"]}).set_index("source")
    assert agreement.loc["bilinear", "all"] == pytest.approx((2.0 + 6.0) / 2)
    assert agreement.loc["measured", "compression"] == pytest.approx(1.0)
    assert agreement.loc["measured", "rebound"] == pytest.approx(3.0)
    finding = VariantFinding.model_validate(
        {
            "claim": "rebound agrees worse",
            "metric": "mean_absolute_difference",
            "larger": {"extremes": ["max"]},
            "smaller": {"extremes": ["min"]},
            "factor": 2.5,
        }
    )
    (result,) = check_variant_findings(table, [finding])
    assert result["holds"] and result["larger"] == pytest.approx(3 * result["smaller"])


def _quarter_car_lift_off(write_yaml, speed: str):
    study = write_yaml(
        "study.yaml",
        {
            "title": "quarter car",
            "kind": "baseline",
            "vehicle": str(ROOT / "vehicles/quarter_car.yaml"),
            "speed": speed,
            "excitation": {
                "kind": "obstacle_track",
                "obstacles": [{"position": "1 m", "side": "both"}],
                "run_out": "2 m",
            },
            "verify_accuracy": False,
            "verify_kinematics": False,
        },
    )
    plan = make_plan(study)
    system = build_system(
        plan.loaded.vehicle, TrackRoad.from_track(plan.loaded.study.excitation), plan.loaded.study.speed
    )
    x0 = system.rest_state(solve_static_equilibrium(system).q)
    times, states, _, _ = integrate(system, x0, plan.duration, plan.loaded.study.solver)
    return tire_lift_off(system, times, system.forces.evaluate(times, states)[2])["tire"]


def test_tire_lift_off_is_measured(write_yaml):
    assert _quarter_car_lift_off(write_yaml, "10 km/h") == {"time_off_s": 0.0, "lift_offs": 0}
    fast = _quarter_car_lift_off(write_yaml, "60 km/h")
    assert fast["lift_offs"] >= 1 and 0.005 < fast["time_off_s"] < 0.5


def _potential(table, argument: float) -> float:
    """∫₀^s f: exact for a piecewise-linear law extended by its end slopes (independent of vdstudy's LawBank)."""
    x, f = (np.asarray(a, dtype=float) for a in table)
    reach = 10.0
    low = f[0] - reach * (f[1] - f[0]) / (x[1] - x[0])
    high = f[-1] + reach * (f[-1] - f[-2]) / (x[-1] - x[-2])
    x, f = np.concatenate([[x[0] - reach], x, [x[-1] + reach]]), np.concatenate([[low], f, [high]])
    grid = np.union1d(x, [0.0])
    values = np.interp(grid, x, f)
    cumulative = np.concatenate([[0.0], np.cumsum(np.diff(grid) * (values[1:] + values[:-1]) / 2)])
    k = int(np.clip(np.searchsorted(grid, argument) - 1, 0, grid.size - 2))
    partial = (argument - grid[k]) * (values[k] + np.interp(argument, grid, values)) / 2
    return float(cumulative[k] + partial - cumulative[np.searchsorted(grid, 0.0)])


@pytest.mark.slow
def test_energy_is_conserved_without_damping():
    vehicle = load_vehicle(TROLLEYBUS, "bilinear")
    undamped = vehicle.model_copy(
        update={
            "force_elements": tuple(
                e.model_copy(update={"damping": e.damping.scaled(0.0)})
                if getattr(e, "damping", None) is not None
                else e
                for e in vehicle.force_elements
            )
        }
    )
    system = build_system(undamped)
    q_static = solve_static_equilibrium(system).q
    q0 = q_static.copy()
    q0[system.plant_model.coordinate_index[("front_body_motion", "bounce")][0]] += 0.03
    times, states, _, _ = integrate(
        system, system.rest_state(q0), 10.0, Solver(accuracy=1e-7, max_step="5 ms", output_step="10 ms")
    )
    context = system.plant.CreateDefaultContext()

    def energy(state):
        system.plant.SetPositionsAndVelocities(context, state[: 2 * system.nq])
        s, _, _ = system.forces.evaluate(0.0, state)
        springs = 0.0
        for i, element in enumerate(undamped.force_elements):
            law = getattr(element, "stiffness", None)
            if law is not None and not (element.kind == "tire_contact" and s[i] <= 0):
                springs += _potential(law.as_table(), float(s[i]))
        return system.plant.CalcKineticEnergy(context) + system.plant.CalcPotentialEnergy(context) + springs

    totals = np.array([energy(state) for state in states.T])
    oscillation = totals[0] - energy(system.rest_state(q_static))
    assert oscillation > 100.0  # J: the 30 mm offset stores real energy
    drift = np.max(np.abs(totals - totals[0]))
    print(f"oscillation energy {oscillation:.1f} J, largest drift over 10 s {drift:.3g} J ({drift / oscillation:.2e})")
    assert drift < 1e-3 * oscillation


def test_a_variant_can_change_a_body_like_a_loading(write_yaml):
    data = yaml.safe_load((ROOT / "vehicles/quarter_car.yaml").read_text())
    data["variants"] = [{"name": "laden", "bodies": {"sprung_mass": {"mass": "400 kg"}}}]
    laden = load_vehicle(write_yaml("quarter_car.yaml", data), "laden")
    assert laden.body("sprung_mass").mass == pytest.approx(400.0)
    assert laden.body("unsprung_mass").mass == pytest.approx(35.0)


def test_variants_combine_in_order(write_yaml):
    """'laden+soft': the loading's body and the damper variant's element, a later override of the same key winning,
    removals together; an unknown part is named."""
    data = yaml.safe_load((ROOT / "vehicles/quarter_car.yaml").read_text())
    soft = {"stiffness": {"kind": "linear", "rate": "9 kN/m"}}
    data["variants"] = [
        {"name": "laden", "bodies": {"sprung_mass": {"mass": "400 kg"}}},
        {"name": "soft", "elements": {"suspension": soft}},
        {"name": "softer", "elements": {"suspension": {"stiffness": {"kind": "linear", "rate": "5 kN/m"}}}},
    ]
    path = write_yaml("quarter_car.yaml", data)
    both = load_vehicle(path, "laden+soft")
    assert both.body("sprung_mass").mass == pytest.approx(400.0)
    assert both.element("suspension").stiffness.rate == pytest.approx(9000.0)
    assert both.name.endswith(":laden+soft")
    assert load_vehicle(path, "soft+softer").element("suspension").stiffness.rate == pytest.approx(5000.0)
    with pytest.raises(InputError, match="there is no variant 'heavy'"):
        load_vehicle(path, "laden+heavy")
    data["variants"] += [
        {"name": "rigid", "remove": ["tire"]},
        {"name": "damped", "elements": {"tire": {"damping": {"kind": "linear", "rate": "2 kN s/m"}}}},
    ]
    path = write_yaml("quarter_car.yaml", data)
    with pytest.raises(
        InputError, match="variant 'rigid\\+damped': 'damped' overrides force element 'tire', which an earlier"
    ):
        load_vehicle(path, "rigid+damped")
    assert load_vehicle(path, "damped+rigid").name.endswith(":damped+rigid")  # removed after its override: fine
    data["variants"] = [{"name": "a+b", "bodies": {"sprung_mass": {"mass": "400 kg"}}}]
    with pytest.raises(InputError, match="variant name 'a\\+b' must be made of letters, digits and _ . -"):
        load_vehicle(write_yaml("quarter_car.yaml", data))


def test_the_platform_combines_a_loading_with_the_18_100_bogie():
    vehicle = load_vehicle(ROOT / "vehicles/container_platform_18-9945.yaml", "laden+bogie_18_100")
    wedges = [e for e in vehicle.force_elements if e.kind == "friction_wedge"]
    assert len(wedges) == 4 and not any(e.kind == "damper" for e in vehicle.force_elements)
    assert vehicle.body("car_body").mass == pytest.approx(85200.0)
    assert wedges[0].friction_ratio == pytest.approx(0.1, rel=0.01)  # the 18-100's relative friction
