"""Uncertainty propagation (kind uncertainty): the sampling and the statistics against closed forms, the rule
for cases that did not complete, and bad input."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from scipy import stats

from tests.workflow import LOCAL, ROOT, fixture_text, snakemake
from vdstudy.factors import design_rows, sample_name
from vdstudy.kinds.uncertainty.analysis import clopper_pearson, statistics
from vdstudy.kinds.uncertainty.design import sample
from vdstudy.kinds.uncertainty.settings import Uncertainty
from vdstudy.plan import make_plan
from vdstudy.schema.errors import InputError

FIXTURE = ROOT / "tests/fixtures/quarter_car_uncertainty.yaml"
NORMALS = [(1.0, 0.05), (2.0, 0.2), (0.5, 0.1)]  # (mean, std) of three normal factors


def normal_settings(sampling: str, samples: int) -> Uncertainty:
    factors = [{"group": f"x{k}", "distribution": "normal", "mean": m, "std": s} for k, (m, s) in enumerate(NORMALS)]
    return Uncertainty(sampling=sampling, factors=factors, samples=samples, seed=3, confidence=0.99)


@pytest.mark.parametrize("sampling", ["monte_carlo", "latin_hypercube", "sobol"])
def test_mean_and_variance_of_a_linear_function_of_normal_factors(sampling):
    """y = c·x + 4 with independent normal x: E[y] = c·μ + 4, Var[y] = Σ c² σ², both within their intervals."""
    c = np.array([3.0, -1.0, 10.0])
    settings = normal_settings(sampling, 4096)
    y = sample(settings) @ c + 4.0
    result = statistics(y, settings)
    mean = c @ np.array([m for m, _ in NORMALS]) + 4.0
    std = np.sqrt(np.sum((c * np.array([s for _, s in NORMALS])) ** 2))
    value, low, high = result["mean"]
    assert low <= mean <= high and high - low < 6 * std / np.sqrt(4096)  # ≈ 2 × 2.58 σ/√n at 99 %
    value, low, high = result["std"]
    assert low <= std <= high and high - low < 0.1 * std
    value, low, high = result["p50"]
    assert low <= mean <= high  # the median of a normal is its mean


@pytest.mark.parametrize("sampling", ["monte_carlo", "latin_hypercube", "sobol"])
def test_each_factor_follows_its_distribution(sampling):
    factors = [
        {"group": "u", "low": 0.8, "high": 1.2},
        {"group": "n", "distribution": "normal", "mean": 1.0, "std": 0.05},
        {"group": "t", "distribution": "truncated_normal", "mean": 1.0, "std": 0.2, "low": 0.9, "high": 1.3},
    ]
    x = sample(Uncertainty(sampling=sampling, factors=factors, samples=1024, seed=9))
    distributions = [
        stats.uniform(0.8, 0.4),
        stats.norm(1.0, 0.05),
        stats.truncnorm((0.9 - 1.0) / 0.2, (1.3 - 1.0) / 0.2, loc=1.0, scale=0.2),
    ]
    for k, distribution in enumerate(distributions):
        assert stats.kstest(x[:, k], distribution.cdf).pvalue > 0.01, k
    assert 0.9 <= x[:, 2].min() and x[:, 2].max() <= 1.3


def test_clopper_pearson_against_its_closed_forms():
    """k = 0: the upper end is 1 − (α/2)^(1/n); k = n: the lower end is (α/2)^(1/n)."""
    assert clopper_pearson(0, 10, 0.95) == pytest.approx((0.0, 1 - 0.025 ** (1 / 10)))
    assert clopper_pearson(10, 10, 0.95) == pytest.approx((0.025 ** (1 / 10), 1.0))
    low, high = clopper_pearson(5, 10, 0.95)
    assert low == pytest.approx(1 - high) and low == pytest.approx(0.187086, abs=1e-6)


# down to 5 % of its stiffness the suspension cannot carry the body (the statics fail, see test_numerical_failure)
TOO_SOFT = (
    "{group: suspension_stiffness, distribution: truncated_normal, mean: 1.0, std: 0.1, low: 0.8, high: 1.2}",
    "{group: suspension_stiffness, low: 0.05, high: 1.2}",
)


@pytest.mark.slow
def test_an_uncertainty_study_with_failed_cases_through_the_workflow(tmp_path):
    (tmp_path / "study.yaml").write_text(fixture_text(FIXTURE, TOO_SOFT))
    snakemake(tmp_path, *LOCAL)
    results = tmp_path / "results/quarter_car_uncertainty"
    plan = make_plan(tmp_path / "study.yaml")
    settings = plan.loaded.study.uncertainty
    names = [sample_name(i) for i in range(len(design_rows(plan, settings.factors)))]
    metrics = pd.read_csv(results / "metrics.csv")
    failed = [n for n in names if n not in set(metrics["case"])]
    assert 0 < len(failed) < len(names) / 2
    exceedance = pd.read_csv(results / "exceedance.csv")
    first = exceedance.iloc[0]
    assert (first["limit"], first["exceeding"], first["samples_used"]) == ("case did not complete", len(failed), 16)
    travel = metrics.query("metric == 'min' and channel == 'suspension_deflection' and case.str.startswith('sample')")
    for window, values in travel.groupby("window"):
        row = exceedance[(exceedance["limit"] == "bump stop") & (exceedance["window"] == window)].iloc[0]
        assert row["exceeding"] == int((values["value"] < -40.0).sum())
        assert row["samples_used"] == len(values) == len(names) - len(failed)
    table = pd.read_csv(results / "uncertainty.csv")
    body = metrics.query("metric == 'max' and channel == 'body_displacement' and window == 'obstacle_1'")
    mean = table.query("metric == 'max' and channel == 'body_displacement' and window == 'obstacle_1'")
    mean = mean.set_index("statistic").loc["mean"]
    assert mean["value"] == pytest.approx(body[body["case"].isin(names)]["value"].mean(), rel=1e-5)  # 6 digits
    assert mean["low"] < mean["value"] < mean["high"]
    report = (results / "report.html").read_text()
    assert f"{len(failed)} of 16 cases did not complete" in report and "bump stop" in report


@pytest.mark.parametrize(
    ("replacement", "fragments"),
    [
        (("below: -40 mm", "below: -40 kN"), ["uncertainty.limits[0].below", "'-40 kN'", "suspension_deflection"]),
        (
            ("channels: [suspension_deflection], below", "channels: [tire_force], below"),
            ["uncertainty.limits[0].channels[0]"],
        ),
        (("samples: 16", "samples: 16\n  outputs: [{metric: rms}]"), ["uncertainty.outputs[0].metric", "'rms'"]),
        (("sampling: latin_hypercube\n  samples: 16", "sampling: sobol\n  samples: 30"), ["power of two"]),
        (
            (
                "{group: tire_stiffness, low: 0.9, high: 1.1}",
                "{group: tire_stiffness, distribution: normal, mean: 1, std: 0.3}",
            ),
            ["uncertainty.factors[2]", "probability above 1e-6"],
        ),
        (("{group: tire_stiffness, low: 0.9", "{group: tyre, low: 0.9"), ["uncertainty.factors[2].group", "'tyre'"]),
    ],
)
def test_bad_input_names_the_file_and_the_key(tmp_path, replacement, fragments):
    path = tmp_path / "study.yaml"
    path.write_text(fixture_text(FIXTURE, replacement))
    with pytest.raises(InputError) as caught:
        make_plan(path)
    message = str(caught.value)
    assert message.startswith(str(path)), message
    for fragment in fragments:
        assert fragment in message, message


def test_the_fixture_plans_its_nominal_point_and_samples():
    plan = make_plan(FIXTURE)
    names = [c.name for c in plan.cases if c.check is None]
    assert names == ["baseline", *(sample_name(i) for i in range(16))]
