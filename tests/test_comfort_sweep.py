"""A comfort sweep end to end: the quarter car with two damper variants on an ISO 8608 road (a variant axis and
a speed axis), the comfort, road-holding and spectral metrics through sweep.csv into the report, and the input
checks of a variant axis."""

from __future__ import annotations

import re

import pytest
import yaml

from tests.conftest import ROOT
from tests.test_spectral import BODY_Z
from vdstudy.kinds.sweep.analysis import sweep_table
from vdstudy.metrics.table import study_tables
from vdstudy.plan import make_plan
from vdstudy.report.render import render_report
from vdstudy.schema.errors import InputError
from vdstudy.simulate import run_case, write_case

SPEED = {"kind": "speed", "label": "speed", "values": ["54 km/h"], "unit": "km/h"}


def comfort_sweep(write_yaml, **changes):
    vehicle = yaml.safe_load((ROOT / "vehicles/quarter_car.yaml").read_text())
    vehicle["channels"].append(BODY_Z)
    vehicle["variants"] = [
        {"name": name, "elements": {"suspension": {"damping": {"kind": "linear", "rate": rate}}}}
        for name, rate in (("soft", "0.8 kN s/m"), ("firm", "2.4 kN s/m"))
    ]
    comfort = {"channels": ["body_z"], "quantity": "a_w", "weighting": "Wk"}
    load = {"channels": ["tire_force"], "quantity": "load_ratio"}
    study = {
        "title": "quarter car comfort against road holding",
        "kind": "sweep",
        "vehicle": str(write_yaml("quarter_car.yaml", vehicle)),
        "excitation": {
            "kind": "random_track",
            "psd": "iso8608",
            "profile_class": "B",
            "seed": 5,
            "length": "300 m",
            "fade_in": "10 m",
            "shortest_wavelength": "0.5 m",
            "longest_wavelength": "60 m",
        },
        "channels": ["body_z", "tire_force", "suspension_deflection"],
        "verify_accuracy": False,
        "verify_kinematics": False,
        "metrics": [
            {"name": "a_w", "kind": "iso2631", **comfort},
            {"name": "a_w_spectral", "kind": "spectral", **comfort},
            {"name": "load", "kind": "road_holding", **load},
            {"name": "load_spectral", "kind": "spectral", **load},
        ],
        "sweep": {
            "axes": [
                {"kind": "variant", "label": "damper", "values": ["soft", "firm"]},
                SPEED,
            ],
            "trade_off": {"x": "load", "y": "a_w"},
        },
    }
    for key, value in changes.items():
        study["sweep"][key] = value
    return write_yaml("comfort.yaml", study)


def test_a_variant_axis_runs_each_variant(write_yaml):
    plan = make_plan(comfort_sweep(write_yaml))
    assert [(c.name, c.variant) for c in plan.cases] == [("dampersoft-speed54", "soft"), ("damperfirm-speed54", "firm")]
    assert set(plan.loaded.variants) == {"soft", "firm"}


@pytest.mark.parametrize(
    ("axes", "message"),
    [
        (
            [{"kind": "variant", "label": "damper", "values": ["soft", "stiff"]}, SPEED],
            r"sweep\.axes\[0\]\.values\[1\]: 'stiff' is not a variant of .*quarter_car\.yaml",
        ),
        (
            [{"kind": "variant", "label": "damper", "values": ["soft", "soft"]}, SPEED],
            r"sweep\.axes\[0\]\.values: each variant once, got \['soft', 'soft'\]",
        ),
        (
            [{"kind": "variant", "label": "damper", "values": ["soft"], "unit": "-"}, SPEED],
            r"sweep\.axes\[0\]: a speed or damping_rate axis gives its unit; a variant axis has none",
        ),
    ],
)
def test_bad_variant_axes(write_yaml, axes, message):
    with pytest.raises(InputError, match=message):
        make_plan(comfort_sweep(write_yaml, axes=axes))


def test_a_trade_off_of_a_metric_the_study_does_not_have(write_yaml):
    with pytest.raises(InputError, match=r"sweep\.trade_off\.y: 'vdv' is not one of the study's metrics"):
        make_plan(comfort_sweep(write_yaml, trade_off={"x": "load", "y": "vdv"}))


@pytest.mark.slow
def test_the_comfort_sweep_reports_both_methods_with_the_standards_words(write_yaml, tmp_path):
    """The firm damper rides harder (larger a_w) and holds the road better (smaller load ratio) than the soft one on
    this road; the report gives the words of ISO 2631-1 Annex C, the spectral values beside the simulated ones
    (linear dampers: within 3 expected scatters), the trade-off figure and the weighting curve."""
    study = comfort_sweep(write_yaml)
    plan = make_plan(study)
    results = tmp_path / "results"
    for case in plan.cases:
        histories, record = run_case(plan, case)
        write_case(
            histories, record, results / "cases" / f"{case.name}.parquet", results / "cases" / f"{case.name}.json"
        )
    files = [(results / "cases" / f"{c.name}.parquet", results / "cases" / f"{c.name}.json") for c in plan.cases]
    extremes, metrics = study_tables(files, plan.loaded.study.metrics)
    extremes.to_csv(results / "extremes.csv", index=False)
    metrics.to_csv(results / "metrics.csv", index=False)
    table = sweep_table(plan, results).set_index("damper")
    table.reset_index().to_csv(results / "sweep.csv", index=False)
    assert table.loc["firm", "a_w"] > table.loc["soft", "a_w"]
    assert table.loc["firm", "load"] < table.loc["soft", "load"]
    out = tmp_path / "report.html"
    render_report(study, results, out)
    text = " ".join(out.read_text().split())
    assert "ISO 2631-1:1997 weighted r.m.s. a_w of body_z (Wk)" in text
    assert re.search(r"(not uncomfortable|a little uncomfortable|fairly uncomfortable)", text)
    assert "a_w (time domain) beside a_w_spectral (frequency domain, the same quantity)" in text
    assert "a_w against load, a point per case" in text
    assert "Wk: vertical, seated, standing and recumbent (ISO 2631-1)" in text
    assert "Power spectral density of the same channels" in text and text.count("<svg") >= 6
    rows = re.findall(
        r"<code>damper(soft|firm)-speed54</code></td><td>[^<]+</td> <td>[^<]+</td><td>([-+0-9.]+)</td> "
        r"<td>([0-9.]+)</td>",
        text,
    )
    assert len(rows) == 4  # two cases in each of the two comparisons
    for _, difference, scatter in rows:
        assert abs(float(difference)) < 3 * float(scatter)


def test_a_spectral_metric_reruns_the_cases_and_a_time_domain_metric_does_not(write_yaml):
    """The simulate job evaluates spectral metrics, the extremes job the others: only the former are in the case's
    fingerprint."""
    before = make_plan(comfort_sweep(write_yaml))
    study = yaml.safe_load(before.loaded.path.read_text())
    study["metrics"][0]["weighting"] = "Wd"  # a_w, time domain
    after_time = make_plan(write_yaml("comfort.yaml", study))
    study["metrics"][1]["weighting"] = "Wd"  # a_w_spectral
    after_spectral = make_plan(write_yaml("comfort.yaml", study))
    case = before.cases[0]
    assert after_time.fingerprint(case) == before.fingerprint(case)
    assert after_spectral.fingerprint(case) != before.fingerprint(case)


@pytest.mark.parametrize(
    "study",
    sorted([*(ROOT / "studies/extra").glob("*.yaml"), *(ROOT / "studies/scenarios").glob("*.yaml")]),
    ids=lambda p: p.stem,
)
def test_the_opt_in_studies_plan(study):
    """The opt-in studies of studies/extra/ (README) and the optimizations' scenarios of studies/scenarios/ stay
    valid though `make run` does not run them: each loads, passes every input check (an optimization's loads its
    scenarios' studies) and plans its cases (an optimization has none before it runs)."""
    plan = make_plan(study)
    assert plan.cases or plan.loaded.study.kind == "optimization"
