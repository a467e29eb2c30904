"""Kind `optimization`: the damping of the linear quarter car that minimises the weighted body acceleration on a
white-velocity road subject to a tire-load-ratio limit, from the exact covariance (a Lyapunov equation, written out
here) against the tool's optimum; resume after SIGKILL against an uninterrupted run; the case cache on a rerun; a
Pareto front in the table and the report; bad input."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

from tests.conftest import ROOT
from tests.test_physics_quarter_car import KS, KT, MS, MU
from vdstudy.schema.errors import InputError

G = 9.81
ISO_8608_B = 64e-6  # [m³] G_d(n0) of class B at n0 = 0.1 cycle/m (ISO 8608:2016, Table 1, geometric mean)
SPEED = 20.0  # [m/s]
LOAD_LIMIT = 0.15  # the dynamic tire-load ratio σ_F / F_static the optimum must keep to


def quarter_car(write_yaml) -> Path:
    """vehicles/quarter_car.yaml with an accelerometer on the body and no tire damping (with it, the tire force of a
    white-velocity road has a white part of infinite variance)."""
    data = yaml.safe_load((ROOT / "vehicles/quarter_car.yaml").read_text())
    data["channels"].append(
        {
            "name": "body_z",
            "kind": "acceleration",
            "unit": "m/s^2",
            "at": {"body": "sprung_mass", "point": ["0 m", "0 m", "0.6 m"]},
        }
    )
    tire = next(e for e in data["force_elements"] if e["name"] == "tire")
    tire["damping"] = {"kind": "linear", "rate": "0 kN s/m"}
    return write_yaml("quarter_car.yaml", data)


def road_study(write_yaml, name="road.yaml", shortest="0.02 m", longest="100 m", extra_metrics=()) -> Path:
    """The quarter car at 72 km/h on 4 m of an ISO 8608 class B road (w = 2: white velocity), with the a_w (Wk) of
    the body and the tire-load ratio by the frequency-domain method over `shortest` … `longest` wavelengths (which
    need no long run: the metrics are the linear model's)."""
    metrics = [
        {"name": "a_w", "kind": "spectral", "quantity": "a_w", "weighting": "Wk", "channels": ["body_z"]},
        {"name": "load", "kind": "spectral", "quantity": "load_ratio", "channels": ["tire_force"]},
        *extra_metrics,
    ]
    excitation = {"kind": "random_track", "psd": "iso8608", "profile_class": "B", "seed": 3, "length": "4 m"}
    excitation |= {"fade_in": "2 m", "shortest_wavelength": shortest, "longest_wavelength": longest}
    study = {"title": "quarter car on a class B road", "kind": "baseline", "vehicle": "quarter_car.yaml"}
    study |= {
        "speed": "72 km/h",
        "excitation": excitation,
        "channels": ["body_z", "tire_force", "suspension_deflection"],
    }
    return write_yaml(name, study | {"metrics": metrics})


def optimization_study(write_yaml, name="optimization.yaml", **block) -> Path:
    settings = {
        "variables": [{"group": "suspension_damping", "unit": "kN s/m", "low": 0.3, "high": 3.0}],
        "scenarios": [{"name": "road", "study": "road.yaml"}],
        "objectives": [{"name": "comfort", "metric": "a_w"}],
        "constraints": [{"name": "road holding", "metric": "load", "at_most": LOAD_LIMIT}],
        "trials": 40,
        "batch": 4,
        "seed": 1,
    } | block
    study = {"title": "quarter-car damping", "kind": "optimization", "vehicle": "quarter_car.yaml"}
    return write_yaml(name, study | {"optimization": settings})


def wk_state_space():
    """Wk of ISO 2631-1:1997 (Annex A) as a state-space model (A, B, C, D), from the product of its analog transfer
    functions: band limiting (Butterworth high pass 0.4 Hz, low pass 100 Hz), a-v transition (f3 = f4 = 12.5 Hz,
    Q4 = 0.63), upward step (f5 = 2.37 Hz, Q5 = 0.91, f6 = 3.35 Hz, Q6 = 0.91)."""
    from scipy.signal import tf2ss

    s = np.polynomial.Polynomial([0.0, 1.0])
    w1, w2, w3, w4, w5, w6 = (2 * np.pi * f for f in (0.4, 100.0, 12.5, 12.5, 2.37, 3.35))
    numerator = s**2 * w2**2 * (1 + s / w3) * (1 + s / (0.91 * w5) + (s / w5) ** 2) * (w5 / w6) ** 2
    denominator = (s**2 + np.sqrt(2) * w1 * s + w1**2) * (s**2 + np.sqrt(2) * w2 * s + w2**2)
    denominator *= (1 + s / (0.63 * w4) + (s / w4) ** 2) * (1 + s / (0.91 * w6) + (s / w6) ** 2)
    return tf2ss(numerator.coef[::-1], denominator.coef[::-1])


def exact_a_w_and_load_ratio(damping: float) -> tuple[float, float]:
    """a_w [m/s²] of the body and σ_F / F_static of the tire under a white road velocity ḣ of one-sided PSD
    S0 = (2π)² G_d(n0) n0² V, from the stationary covariance P of the quarter car with the Wk filter:
    A P + P Aᵀ + B (S0 / 2) Bᵀ = 0. States: suspension deflection z_s − z_u, tire deflection h − z_u, v_s, v_u."""
    from scipy.linalg import solve_continuous_lyapunov

    s0 = (2 * np.pi) ** 2 * ISO_8608_B * 0.1**2 * SPEED
    car = np.array(
        [
            [0, 0, 1, -1],
            [0, 0, 0, -1],
            [-KS / MS, 0, -damping / MS, damping / MS],
            [KS / MU, KT / MU, damping / MU, -damping / MU],
        ]
    )
    road = np.array([0.0, 1.0, 0.0, 0.0])
    acceleration = car[2]  # the body's acceleration, a row of the state derivative (no direct term)
    fa, fb, fc, fd = wk_state_space()
    n, m = 4, fa.shape[0]
    a = np.zeros((n + m, n + m))
    a[:n, :n], a[n:, :n], a[n:, n:] = car, np.outer(fb[:, 0], acceleration), fa
    b = np.concatenate([road, np.zeros(m)])
    covariance = solve_continuous_lyapunov(a, -np.outer(b, b) * s0 / 2)
    weighted = np.concatenate([fd[0, 0] * acceleration, fc[0]])
    tire_force = np.zeros(n + m)
    tire_force[1] = KT
    return (
        float(np.sqrt(weighted @ covariance @ weighted)),
        float(np.sqrt(tire_force @ covariance @ tire_force) / ((MS + MU) * G)),
    )


def run_optimization(study: Path, results: Path, workers: int = 2) -> tuple[pd.DataFrame, dict]:
    from vdstudy.kinds.optimization.run import optimize

    optimize(study, results, workers)
    table = pd.read_csv(results / "optimization_trials.csv", keep_default_na=False, na_values=[""])
    return table, json.loads((results / "optimization.json").read_text())


def test_the_lyapunov_reference_agrees_with_the_frequency_domain_integral():
    """The reference itself, against a direct integral of |H|² S0 over 0.001 … 10⁵ Hz."""
    from tests.test_spectral import by_hand
    from vdstudy.comfort.weighting import WEIGHTINGS

    frequency = np.geomspace(1e-3, 1e5, 200_000)
    s0 = (2 * np.pi) ** 2 * ISO_8608_B * 0.1**2 * SPEED
    height = s0 / (2 * np.pi * frequency) ** 2
    hand = by_hand(frequency, tire_damping=0.0)
    weighting = np.abs(WEIGHTINGS["Wk"].response(frequency)) ** 2
    a_w = np.sqrt(np.trapezoid(np.abs(hand["body_z"]) ** 2 * weighting * height, frequency))
    ratio = np.sqrt(np.trapezoid(np.abs(hand["tire_force"]) ** 2 * height, frequency)) / ((MS + MU) * G / 1e3)
    exact = exact_a_w_and_load_ratio(1.2e3)
    assert exact[0] == pytest.approx(a_w, rel=1e-4)
    assert exact[1] == pytest.approx(ratio, rel=1e-4)


@pytest.mark.slow
def test_the_optimum_damping_is_the_exact_one_within_2_percent(write_yaml, tmp_path):
    """a_w falls with less damping down to about 0.35 kN s/m, while the tire-load ratio rises: the optimum is where
    the ratio reaches its limit. Exact: brentq on the Lyapunov covariance. The tool: 40 TPE trials (the spectral
    metrics integrate 0.02 … 500 m wavelengths, which moves the root by −0.3 %)."""
    from scipy.optimize import brentq

    exact = brentq(lambda c: exact_a_w_and_load_ratio(c)[1] - LOAD_LIMIT, 400.0, 2000.0)
    assert exact_a_w_and_load_ratio(exact * 1.1)[0] > exact_a_w_and_load_ratio(exact)[0]  # the limit is active
    quarter_car(write_yaml)
    road_study(write_yaml)
    table, summary = run_optimization(optimization_study(write_yaml), tmp_path / "results")
    best = table.set_index("trial").loc[summary["best"]["comfort"]]
    assert best["suspension_damping"] * 1e3 == pytest.approx(exact, rel=0.02)  # measured −0.13 %
    assert best["road holding"] <= LOAD_LIMIT
    assert best["comfort"] == pytest.approx(exact_a_w_and_load_ratio(exact)[0], rel=0.02)
    assert summary["trials"] == 40 and summary["failed"] == 0
    assert summary["baseline"]["design"] == {"suspension_damping": pytest.approx(1.2)}
    assert summary["baseline"]["values"]["comfort"] > best["comfort"]


def _driver(study: Path, results: Path) -> subprocess.Popen:
    code = (
        "import sys; from pathlib import Path; from vdstudy.kinds.optimization.run import optimize; "
        "optimize(Path(sys.argv[1]), Path(sys.argv[2]), 2)"
    )
    return subprocess.Popen(
        [sys.executable, "-c", code, str(study), str(results)],
        start_new_session=True,
        cwd=ROOT,
        stderr=subprocess.DEVNULL,
    )


@pytest.mark.slow
def test_a_killed_optimization_resumes_to_the_result_of_an_uninterrupted_run(write_yaml, tmp_path):
    """SIGKILL to the driver and its workers once a few trials are done, the same command again: every trial of the
    budget, none run twice (each case simulated once). Then the storage removed and the same command: a run never
    killed, whose designs are all in the case cache (a design the killed run did not ask would be simulated): the
    same trials, no case simulated. Then a larger budget: 4 trials more, on from the 16."""
    quarter_car(write_yaml)
    road_study(write_yaml, shortest="0.5 m", longest="100 m")
    study = optimization_study(write_yaml, trials=16)
    results = tmp_path / "results"
    process = _driver(study, results)
    cases = results / "optimization" / "cases"
    deadline = time.monotonic() + 300
    while len(list(cases.glob("*.json"))) < 7 and process.poll() is None and time.monotonic() < deadline:
        time.sleep(0.05)
    os.killpg(process.pid, signal.SIGKILL)
    process.wait()
    assert not (results / "optimization.json").exists()  # it was killed before the end
    resumed, summary = run_optimization(study, results)
    assert len(resumed) == 16 and summary["cases_simulated"] <= 17 - 7
    assert len(list(cases.glob("*.json"))) == 17  # the baseline and 16 distinct designs, each simulated once

    (results / "optimization" / "optuna.db").unlink()
    whole, summary = run_optimization(study, results)
    columns = ["trial", "state", "suspension_damping", "comfort", "road holding", "feasible"]
    pd.testing.assert_frame_equal(resumed[columns], whole[columns])
    assert summary["cases_simulated"] == 0 and summary["cache_share"] == 1.0

    study.write_text(study.read_text().replace("trials: 16", "trials: 20"))
    extended, summary = run_optimization(study, results)
    assert len(extended) == 20 and summary["cases_simulated"] == 4 and not summary["started_over"]
    pd.testing.assert_frame_equal(extended.iloc[:16][columns], whole[columns])


@pytest.mark.slow
def test_a_pareto_front_of_two_objectives_in_the_table_and_the_report(write_yaml, tmp_path):
    """NSGA-II on comfort against road holding: every Pareto trial is feasible and no feasible trial dominates it;
    the report draws the front and tabulates the margins. (The optimize job of the workflow is the drive rule the
    identification's workflow test runs; `make run` runs the default optimization study through it.)"""
    from vdstudy.report.render import render_report

    quarter_car(write_yaml)
    road_study(write_yaml, shortest="0.5 m", longest="100 m")
    block = {
        "objectives": [{"name": "comfort", "metric": "a_w"}, {"name": "road holding", "metric": "load"}],
        "constraints": [{"name": "travel", "metric": "max", "channels": ["suspension_deflection"], "at_most": "60 mm"}],
        "sampler": "nsga2",
        "population": 6,
        "trials": 12,
    }
    study = optimization_study(write_yaml, **block)
    results = tmp_path / "results"
    table, _ = run_optimization(study, results)
    front = table[table["pareto"]]
    assert len(front) >= 2 and front["feasible"].all()
    feasible = table[table["feasible"]]
    for _, point in front.iterrows():
        dominates = (feasible["comfort"] <= point["comfort"]) & (feasible["road holding"] <= point["road holding"])
        dominates &= (feasible["comfort"] < point["comfort"]) | (feasible["road holding"] < point["road holding"])
        assert not dominates.any()
    render_report(study, results, tmp_path / "report.html")
    html = (tmp_path / "report.html").read_text()
    assert "Pareto front" in html and "<svg" in html and "travel margin" in html


@pytest.mark.parametrize(
    ("block", "message"),
    [
        (
            {"objectives": [{"name": "comfort", "metric": "kdv"}]},
            "optimization.objectives[0].metric: 'kdv' is not computed by scenario road",
        ),
        (
            {"constraints": [{"name": "tire", "metric": "max", "channels": ["tire_force"], "at_most": "70 mm"}]},
            "optimization.constraints[0].at_most: '70 mm' is not in a unit of the same kind as 'kN'",
        ),
        (
            {"variables": [{"group": "suspension_stiffness", "low": -0.2, "high": 1.5}]},
            "optimization.variables[0].low: -0.2 makes the laws of group 'suspension_stiffness' zero or negative",
        ),
        ({"trials": 0}, "optimization.trials: the trial budget must be at least 1"),
        ({"sampler": "nsga2"}, "optimization.sampler: nsga2 is for several objectives"),
        (
            {"objectives": [{"name": "comfort", "metric": "a_w", "scenarios": ["smooth"]}]},
            "optimization.objectives[0].scenarios: ['smooth'] are not scenarios (['road'])",
        ),
        (
            {"variables": [{"group": "suspension_damping", "unit": "kN/m", "low": 0.5, "high": 2}]},
            "optimization.variables[0].unit:",
        ),
        (
            {"objectives": [{"name": "comfort", "metric": "a_w", "windows": ["obstacle_1"]}]},
            "optimization.objectives[0].windows[0]: 'obstacle_1' is not a window of scenario road (['run'])",
        ),
    ],
)
def test_bad_input_names_the_file_and_the_key(write_yaml, block, message):
    from vdstudy.plan import make_plan

    quarter_car(write_yaml)
    road_study(write_yaml)
    study = optimization_study(write_yaml, **block)
    with pytest.raises(InputError) as error:
        make_plan(study)
    assert str(study) in str(error.value) and message in str(error.value)


def test_a_limit_in_another_unit_than_its_metric_is_named_with_its_key():
    """A study metric's unit is known from its values: the driver converts the limit at the first complete trial."""
    from vdstudy.kinds.optimization.settings import Constraint
    from vdstudy.kinds.optimization.trials import limit_in_unit

    constraint = Constraint(name="comfort", metric="a_w", at_most="0.5 kN")
    with pytest.raises(InputError, match=r"s.yaml: optimization.constraints\[2\].at_most: '0.5 kN' is not in a unit"):
        limit_in_unit(Path("s.yaml"), 2, constraint, "m/s^2")
    assert limit_in_unit(Path("s.yaml"), 0, Constraint(name="c", metric="a_w", at_most="50 cm/s^2"), "m/s^2") == 0.5
    assert limit_in_unit(Path("s.yaml"), 0, Constraint(name="r", metric="load", at_least=0.1), "-") == 0.1
    with pytest.raises(InputError, match="has no unit"):
        limit_in_unit(Path("s.yaml"), 0, Constraint(name="c", metric="a_w", at_most=0.5), "m/s^2")


def test_a_trial_killed_while_being_asked_is_told_as_failed():
    """A running trial without all its variables (the kill came between Optuna's ask and its last parameter) is
    not evaluated: it is told as failed, with the reason; a complete running trial is kept for evaluation."""
    import optuna
    from optuna.distributions import FloatDistribution

    from vdstudy.kinds.optimization.run import _fail_half_asked

    study = optuna.create_study()
    distributions = {"a": FloatDistribution(0.0, 1.0), "b": FloatDistribution(0.0, 1.0)}
    half = study.ask({"a": distributions["a"]})
    whole = study.ask(distributions)
    running = study.get_trials(deepcopy=False)
    kept = _fail_half_asked(study, running, distributions)
    assert [t.number for t in kept] == [whole.number]
    told = study.get_trials(deepcopy=False)[half.number]
    assert told.state == optuna.trial.TrialState.FAIL
    assert told.user_attrs["failed"] == "interrupted while its design was being asked"
