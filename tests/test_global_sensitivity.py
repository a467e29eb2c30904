"""Global sensitivity (kind global_sensitivity): the analysis path against closed forms, the rule for cases that
did not complete, and bad input."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

from tests.workflow import LOCAL, ROOT, fixture_text, snakemake
from vdstudy.factors import KEY, design_rows, sample_name
from vdstudy.kinds.global_sensitivity import block_size
from vdstudy.kinds.global_sensitivity.analysis import indices
from vdstudy.kinds.global_sensitivity.design import sample
from vdstudy.kinds.global_sensitivity.settings import GlobalSensitivity
from vdstudy.plan import make_plan
from vdstudy.schema.errors import InputError

ISHIGAMI_A, ISHIGAMI_B = 7.0, 0.1


def settings(method: str, bounds, samples: int, **more) -> GlobalSensitivity:
    factors = [{"group": f"x{k + 1}", "low": low, "high": high} for k, (low, high) in enumerate(bounds)]
    return GlobalSensitivity(method=method, factors=factors, samples=samples, seed=11, **more)


def ishigami(x: np.ndarray) -> np.ndarray:
    return np.sin(x[:, 0]) + ISHIGAMI_A * np.sin(x[:, 1]) ** 2 + ISHIGAMI_B * x[:, 2] ** 4 * np.sin(x[:, 0])


def ishigami_indices() -> tuple[np.ndarray, np.ndarray]:
    """Closed-form S1 and ST of the Ishigami function on [-π, π]³ (Ishigami & Homma 1990; Sobol' & Levitan
    1999): V1 = (1 + b π⁴/5)²/2, V2 = a²/8, V13 = b² π⁸ (1/18 − 1/50), V = V1 + V2 + V13."""
    a, b, pi = ISHIGAMI_A, ISHIGAMI_B, np.pi
    v1 = 0.5 * (1 + b * pi**4 / 5) ** 2
    v2 = a**2 / 8
    v13 = b**2 * pi**8 * (1 / 18 - 1 / 50)
    v = v1 + v2 + v13
    return np.array([v1, v2, 0.0]) / v, np.array([v1 + v13, v2, v13]) / v


def test_sobol_indices_of_the_ishigami_function_within_their_bootstrap_intervals():
    spec = settings("sobol", [(-np.pi, np.pi)] * 3, 4096)
    x = sample(spec)
    result = indices(spec, x, ishigami(x))
    s1, st = ishigami_indices()
    assert result["blocks_used"] == 4096 and result["blocks_left_out"] == 0
    for k in range(3):
        for name, exact in (("S1", s1[k]), ("ST", st[k])):
            value, half_width = result[(f"x{k + 1}", name)]
            assert abs(value - exact) <= half_width, (k, name, value, exact, half_width)
            assert half_width < 0.05


def test_morris_mu_star_of_a_linear_model_is_the_coefficient_times_the_range():
    coefficients = np.array([3.0, -0.5, 0.0, 12.0])
    bounds = [(0.8, 1.2), (0.5, 1.5), (0.9, 1.1), (0.95, 1.0)]
    spec = settings("morris", bounds, 20)
    x = sample(spec)
    result = indices(spec, x, x @ coefficients + 4.0)
    for k, (c, (low, high)) in enumerate(zip(coefficients, bounds, strict=True)):
        assert result[(f"x{k + 1}", "mu_star")][0] == pytest.approx(abs(c) * (high - low), abs=1e-9)
        assert result[(f"x{k + 1}", "sigma")][0] == pytest.approx(0.0, abs=1e-9)


def test_a_case_that_did_not_complete_leaves_out_its_whole_block():
    spec = settings("sobol", [(-np.pi, np.pi)] * 3, 256)
    x = sample(spec)
    y = ishigami(x)
    size = block_size(spec)
    failed = y.copy()
    failed[[3, 7 * size + 1, 7 * size + 4]] = np.nan  # rows of blocks 0 and 7
    result = indices(spec, x, failed)
    assert (result["blocks_used"], result["blocks_left_out"]) == (254, 2)
    kept = np.delete(np.arange(y.size).reshape(-1, size), [0, 7], axis=0).ravel()
    expected = indices(spec, x[kept], y[kept])
    for key, value in result.items():
        if isinstance(key, tuple):
            assert value == pytest.approx(expected[key]), key


def test_too_few_complete_blocks_give_no_indices():
    spec = settings("morris", [(0.9, 1.1)] * 2, 3)
    x = sample(spec)
    y = x.sum(axis=1)
    y[[0, 4]] = np.nan  # trajectories 0 and 1 of 3
    result = indices(spec, x, y)
    assert result == {"blocks_used": 1, "blocks_left_out": 2}


@pytest.mark.parametrize(
    ("method", "samples", "more", "message"),
    [
        ("sobol", 100, {}, "power of two"),
        ("morris", 4, {"factors": [{"group": "a", "mean": 1.0, "std": 0.1, "distribution": "normal"}]}, "uniform"),
    ],
)
def test_settings_refuse_a_design_that_cannot_be_sampled(method, samples, more, message):
    factors = more.pop("factors", []) + [{"group": "b", "low": 0.9, "high": 1.1}, {"group": "c", "low": 1, "high": 2}]
    with pytest.raises(ValueError, match=message):
        GlobalSensitivity(method=method, factors=factors, samples=samples, **more)


GS_FIXTURE = ROOT / "tests/fixtures/quarter_car_morris.yaml"
# suspension stiffness down to 5 %: below about 35 % the spring cannot carry the body (the statics fail), so the
# trajectories that visit the lowest level do not complete
TOO_SOFT = (
    "{group: suspension_stiffness, low: 0.8, high: 1.2}",
    "{group: suspension_stiffness, low: 0.05, high: 1.25}",
)


def hand_mu_star(design: np.ndarray, y: np.ndarray, ranges: np.ndarray) -> np.ndarray:
    """μ* by the definition, over the trajectories (rows of len(factors) + 1) with every case complete: each step
    changes one factor by Δx, its elementary effect is Δy / (Δx / range)."""
    d = design.shape[1]
    effects = [[] for _ in range(d)]
    for start in range(0, y.size, d + 1):
        rows = slice(start, start + d + 1)
        if not np.isfinite(y[rows]).all():
            continue
        dx, dy = np.diff(design[rows], axis=0), np.diff(y[rows])
        for step in range(d):
            k = int(np.flatnonzero(dx[step])[0])
            effects[k].append(dy[step] / (dx[step, k] / ranges[k]))
    return np.array([np.mean(np.abs(e)) for e in effects])


@pytest.mark.slow
def test_a_morris_study_with_failed_cases_through_the_workflow(tmp_path):
    (tmp_path / "study.yaml").write_text(fixture_text(GS_FIXTURE, TOO_SOFT))
    snakemake(tmp_path, *LOCAL)
    results = tmp_path / "results/quarter_car_morris"
    plan = make_plan(tmp_path / "study.yaml")
    settings = plan.loaded.study.global_sensitivity
    design = design_rows(plan, settings.factors)
    metrics = pd.read_csv(results / "metrics.csv")
    table = pd.read_csv(results / "global_sensitivity.csv")
    names = [sample_name(i) for i in range(len(design))]
    failed = [n for n in names if n not in set(metrics["case"])]
    assert failed, "the design visits the lowest stiffness level"
    trajectories = {int(n.removeprefix("sample")) // 4 for n in failed}
    assert set(table["blocks_left_out"]) == {len(trajectories)}
    assert set(table["blocks_used"]) == {settings.samples - len(trajectories)}
    ranges = np.array([f.high - f.low for f in settings.factors])
    values = metrics.set_index(["metric", "channel", "window", "case"])["value"]
    for (metric, channel, window), rows in table[table["index"] == "mu_star"].groupby(KEY, sort=False):
        y = np.array([values.get((metric, channel, window, n), np.nan) for n in names])
        expected = hand_mu_star(design, y, ranges)
        got = rows.set_index("factor")["value"][[f.label for f in settings.factors]].to_numpy()
        assert got == pytest.approx(expected, rel=1e-5), (metric, channel, window)
    # relative μ* = μ* · x0 / (R · |y0|), x0 = 1 for a factor; none where |y0| < near_zero (1 mm)
    nominal = metrics[metrics["case"] == "baseline"].set_index(KEY)["value"]
    mu_star = table[table["index"] == "mu_star"].set_index([*KEY, "factor"])["value"]
    relative = table[table["index"] == "mu_star_relative"].set_index([*KEY, "factor"])["value"]
    assert len(relative) == len(mu_star)
    for (*key, factor), value in relative.items():
        y0 = nominal[tuple(key)]
        span = ranges[[f.label for f in settings.factors].index(factor)]
        expected = mu_star[(*key, factor)] / (span * abs(y0)) if abs(y0) >= 1.0 else np.nan
        assert value == pytest.approx(expected, rel=1e-4, nan_ok=True), (key, factor)
    report = (results / "report.html").read_text()
    assert f"{len(failed)} of {len(names)} cases of the design did not complete" in report
    assert "Global ranking beside the one-at-a-time ranking" in report


def bad_study(tmp_path, *replacements) -> Path:
    path = tmp_path / "study.yaml"
    path.write_text(fixture_text(GS_FIXTURE, *replacements))
    return path


@pytest.mark.parametrize(
    ("replacements", "fragments"),
    [
        (
            [("{group: tire_stiffness, low: 0.9, high: 1.1}", "{group: tyre_stiffness, low: 0.9, high: 1.1}")],
            ["global_sensitivity.factors[2].group", "'tyre_stiffness' is not a parameter group"],
        ),
        (
            [
                ("method: morris\n  samples: 4", "method: sobol\n  samples: 8"),
                (
                    "{group: tire_stiffness, low: 0.9, high: 1.1}",
                    "{group: tire_stiffness, distribution: normal, mean: 1.0, std: 0.4}",
                ),
            ],
            ["global_sensitivity.factors[2]", "makes its laws zero or negative"],
        ),
        (
            [("{group: suspension_damping, low: 0.5, high: 1.5}", "{group: suspension_damping, low: -0.5, high: 1.5}")],
            ["global_sensitivity.factors[1]", "makes its laws zero or negative"],
        ),
        ([("method: morris\n  samples: 4", "method: sobol\n  samples: 12")], ["global_sensitivity", "power of two"]),
        ([("seed: 7", "seed: 7\n  outputs: [{metric: kdv}]")], ["global_sensitivity.outputs[0].metric", "'kdv'"]),
        (
            [("seed: 7", "seed: 7\n  outputs: [{metric: max, channels: [tire_force]}]")],
            ["global_sensitivity.outputs[0].channels[0]", "'tire_force'"],
        ),
        (
            [("seed: 7", "seed: 7\n  outputs: [{metric: max, windows: [obstacle_9]}]")],
            ["global_sensitivity.outputs[0].windows[0]", "'obstacle_9' is not a window"],
        ),
        (
            [
                (
                    "{group: suspension_damping, low: 0.5, high: 1.5}",
                    "{group: suspension_damping, low: 1, high: 3, unit: kN/m}",
                )
            ],
            ["global_sensitivity.factors[1].unit"],
        ),
    ],
)
def test_bad_input_names_the_file_and_the_key(tmp_path, replacements, fragments):
    path = bad_study(tmp_path, *replacements)
    with pytest.raises(InputError) as caught:
        make_plan(path)
    message = str(caught.value)
    assert message.startswith(str(path)), message
    for fragment in fragments:
        assert fragment in message, message


# A vehicle closed form: a mass on two parallel springs (40 and 20 kN/m, factors a and b, each uniform on
# 0.5 … 1.5) under a static load of 1 kN deflects by δ = F / (k1 a + k2 b). Its Sobol indices are integrals of
# that closed form over the square, here by Gauss-Legendre quadrature (64 nodes a side: exact to rounding for
# this smooth integrand).
K1, K2, LOAD = 40e3, 20e3, 1e3  # N/m, N/m, N
TWO_SPRINGS = {
    "name": "two_springs",
    "gravity": "0 m/s^2",
    "bodies": [{"name": "mass", "mass": "100 kg", "center_of_mass": ["0 m", "0 m", "1 m"]}],
    "joints": [
        {"name": "guide", "kind": "prismatic", "parent": "world", "child": "mass", "location": ["0 m", "0 m", "1 m"]}
        | {"axis": [0, 0, 1]}
    ],
    "force_elements": [
        {
            "name": name,
            "kind": "spring",
            "a": {"body": "world", "point": ["0 m", "0 m", "0 m"]},
            "b": {"body": "mass", "point": ["0 m", "0 m", "1 m"]},
            "stiffness": {"kind": "linear", "rate": f"{rate / 1e3:g} kN/m"},
        }
        for name, rate in (("spring_1", K1), ("spring_2", K2))
    ]
    + [
        {"name": "load", "kind": "applied_load", "body": "mass", "point": ["0 m", "0 m", "1 m"]}
        | {"force": ["0 kN", "0 kN", f"{-LOAD / 1e3:g} kN"]}
    ],
    "channels": [{"name": "deflection", "kind": "element_deflection", "element": "spring_1", "unit": "mm"}],
    "parameter_groups": [
        {"name": "a", "members": [{"element": "spring_1", "law": "stiffness"}]},
        {"name": "b", "members": [{"element": "spring_2", "law": "stiffness"}]},
    ],
}


def static_deflection(x: np.ndarray) -> np.ndarray:
    """δ [mm] (negative: compression) at factors x (rows × (a, b))."""
    return -LOAD / (K1 * x[:, 0] + K2 * x[:, 1]) * 1e3


def quadrature_indices() -> tuple[np.ndarray, np.ndarray]:
    """S1 and ST of (a, b) from the closed form by Gauss-Legendre quadrature on 0.5 … 1.5 squared."""
    nodes, weights = np.polynomial.legendre.leggauss(64)
    nodes, weights = 1.0 + nodes / 2, weights / 2  # on 0.5 … 1.5, weights summing to 1
    a, b = np.meshgrid(nodes, nodes, indexing="ij")
    y = static_deflection(np.column_stack([a.ravel(), b.ravel()])).reshape(a.shape)
    w = np.outer(weights, weights)
    mean = (w * y).sum()
    variance = (w * (y - mean) ** 2).sum()
    given_a, given_b = y @ weights, weights @ y  # E[y | a], E[y | b]
    first = np.array([weights @ (given_a - mean) ** 2, weights @ (given_b - mean) ** 2]) / variance
    within_a = (w * (y - given_b[None, :]) ** 2).sum()  # E_b[Var_a(y | b)]
    within_b = (w * (y - given_a[:, None]) ** 2).sum()
    return first, np.array([within_a, within_b]) / variance


def test_sobol_indices_of_a_static_deflection_against_quadrature_of_its_closed_form():
    first, total = quadrature_indices()
    assert (total > first).all() and first.sum() < 1  # δ is not additive in a and b: some interaction
    spec = settings("sobol", [(0.5, 1.5)] * 2, 8192)
    x = sample(spec)
    result = indices(spec, x, static_deflection(x))
    for k in range(2):
        for name, exact in (("S1", first[k]), ("ST", total[k])):
            value, half_width = result[(f"x{k + 1}", name)]
            assert abs(value - exact) <= half_width, (k, name, value, exact, half_width)


@pytest.mark.slow
def test_the_workflow_gives_the_closed_form_at_every_design_point_and_its_indices(tmp_path):
    (tmp_path / "two_springs.yaml").write_text(yaml.safe_dump(TWO_SPRINGS, sort_keys=False))
    study = {
        "name": "two_springs_sobol",
        "title": "Static deflection of a mass on two springs: Sobol indices",
        "kind": "global_sensitivity",
        "vehicle": "two_springs.yaml",
        "excitation": {"kind": "static_load", "steps": 1},
        "verify_accuracy": False,
        "global_sensitivity": {
            "method": "sobol",
            "samples": 16,
            "seed": 3,
            "factors": [{"group": "a", "low": 0.5, "high": 1.5}, {"group": "b", "low": 0.5, "high": 1.5}],
            "outputs": [{"metric": "min"}],
        },
    }
    (tmp_path / "study.yaml").write_text(yaml.safe_dump(study, sort_keys=False))
    snakemake(tmp_path, *LOCAL)
    results = tmp_path / "results/two_springs_sobol"
    plan = make_plan(tmp_path / "study.yaml")
    x = design_rows(plan, plan.loaded.study.global_sensitivity.factors)
    metrics = pd.read_csv(results / "metrics.csv").query("metric == 'min'").set_index("case")["value"]
    simulated = metrics[[sample_name(i) for i in range(len(x))]].to_numpy()
    assert simulated == pytest.approx(static_deflection(x), rel=1e-6)
    table = pd.read_csv(results / "global_sensitivity.csv").set_index(["factor", "index"])
    expected = indices(plan.loaded.study.global_sensitivity, x, static_deflection(x))
    for (factor, index), (value, half_width) in ((k, v) for k, v in expected.items() if isinstance(k, tuple)):
        assert table.loc[(factor, index), "value"] == pytest.approx(value, rel=1e-4, abs=1e-6)
        assert table.loc[(factor, index), "half_width"] == pytest.approx(half_width, rel=1e-2, abs=1e-4)


def test_the_variance_shares_eq5_predicts_equal_sobol_st_for_a_linear_output():
    """y = c·x with independent uniform factors: S_i = c_i x0_i / y0, and (S_i s_i)² / Σ (S_j s_j)² is the
    exact ST_i, which SALib's estimate matches within its interval."""
    from vdstudy.kinds.global_sensitivity.report import linear_shares

    c = np.array([2.0, -1.0, 0.5])
    bounds = [(0.9, 1.1), (0.8, 1.2), (0.95, 1.05)]
    spec = settings("sobol", bounds, 2048)
    x = sample(spec)
    result = indices(spec, x, x @ c)
    y0 = c.sum()  # at the nominal point x = 1
    spread = {f"x{k + 1}": (high - low) / np.sqrt(12) for k, (low, high) in enumerate(bounds)}
    frame = pd.DataFrame(
        {"metric": "max", "channel": "y", "window": "w", "factor": list(spread), "relative_sensitivity": c / y0}
    )
    shares = linear_shares(frame, spread).set_index("factor")["relative_sensitivity"]
    for k in range(3):
        value, half_width = result[(f"x{k + 1}", "ST")]
        assert abs(value - shares[f"x{k + 1}"]) <= half_width
    assert shares.sum() == pytest.approx(1.0)


def test_a_factor_in_a_unit_is_the_groups_rate(tmp_path):
    """suspension_damping as a rate of 0.6 … 1.8 kN s/m on the quarter car's 1.2 kN s/m: each case scales the
    group by rate / 1.2 kN s/m, and the design holds the rates."""
    path = tmp_path / "study.yaml"
    unit = "{group: suspension_damping, low: 0.6, high: 1.8, unit: kN s/m}"
    path.write_text(fixture_text(GS_FIXTURE, ("{group: suspension_damping, low: 0.5, high: 1.5}", unit)))
    plan = make_plan(path)
    settings = plan.loaded.study.global_sensitivity
    rates = design_rows(plan, settings.factors)[:, 1]
    assert rates.min() == pytest.approx(0.6) and rates.max() == pytest.approx(1.8) and np.ptp(rates) > 1
    scales = [c.scales["suspension_damping"] for c in plan.cases if c.name.startswith("sample")]
    assert scales == pytest.approx(list(rates / 1.2))
    assert sample(settings)[:, 1] == pytest.approx(rates)
