"""The HTML report of a baseline study, rendered from hand-written results (no simulation)."""

from __future__ import annotations

import base64
import hashlib
import json
import re
import subprocess

import numpy as np
import pandas as pd
import pytest

from vdstudy.analysis.extremes import COLUMNS
from vdstudy.plan import make_plan
from vdstudy.report.pdf import figures_as_images
from vdstudy.report.render import read_results, render_report
from vdstudy.report.tables import agreement, obstacle_label, paper_layout, read_reference

from .conftest import ROOT

CHANNELS = ("suspension_deflection", "body_displacement")
# (window, suspension min, suspension max, body min, body max) of the baseline case, mm
BASELINE = [
    ("obstacle_1", -20.34, 8.12, -5.55, 3.21),
    ("obstacle_2", -30.0, 12.5, -7.0, 4.0),
    ("obstacle_3", -18.0, 6.0, -4.5, 2.5),
]
REFERENCE = """# Hand-made reference in the paper's layout [mm]
# second comment line
obstacle,value,suspension_deflection,body_displacement
1,min,-21,-5
1,max,8,4
2,min,-29,-7
2,max,13,-1
3,min,-18,-4
3,max,6,2
"""
# |ours − paper| cell by cell: suspension 0.66, 0.12, 1.0, 0.5, 0, 0; body 0.55, 0.79, 0, 5.0, 0.5, 0.5
MEAN_ABS_DIFFERENCE = (0.66 + 0.12 + 1.0 + 0.5 + 0.55 + 0.79 + 5.0 + 0.5 + 0.5) / 12
FAILURE = "the state became non-finite at t = 1.2340 s"


@pytest.fixture
def study(write_yaml, tmp_path):
    (tmp_path / "reference.csv").write_text(REFERENCE)
    return write_yaml(
        "fake_study.yaml",
        {
            "kind": "baseline",
            "title": "Quarter car over three obstacles",
            "description": "A <small> test study & its report.",
            "vehicle": str(ROOT / "vehicles" / "quarter_car.yaml"),
            "speed": "10 km/h",
            "excitation": {
                "kind": "obstacle_track",
                "obstacles": [
                    {"position": "2 m", "side": "right"},
                    {"position": "10 m", "side": "both"},
                    {"position": "18 m", "side": "both"},
                ],
            },
            "channels": list(CHANNELS),
            "reference": {"file": "reference.csv"},
            "verify_kinematics": False,
        },
    )


def _extremes(case: str, rows, shift: float = 0.0) -> list[dict]:
    """extremes.csv rows of one case from (window, suspension min, max, body min, max) [mm], shifted."""
    return [
        {
            "case": case,
            "channel": channel,
            "window": window,
            "min": low + shift,
            "max": high + shift,
            "unit": "mm",
            "t_min_s": 1.0,
            "t_max_s": 1.5,
        }
        for window, s_min, s_max, b_min, b_max in rows
        for channel, low, high in [(CHANNELS[0], s_min, s_max), (CHANNELS[1], b_min, b_max)]
    ]


def _write_case(results, plan, name: str, failed: bool) -> None:
    cases = results / "cases"
    cases.mkdir(parents=True, exist_ok=True)
    if failed:
        record = {"case": {"name": name}, "status": "failed", "reason": FAILURE}
    else:
        time = np.arange(0.0, plan.duration, 0.01)
        histories = pd.DataFrame({"time_s": time, CHANNELS[0]: 20 * np.sin(time), CHANNELS[1]: 5 * np.cos(time)})
        histories.to_parquet(cases / f"{name}.parquet", index=False)
        record = {
            "case": {"name": name},
            "status": "complete",
            "static_equilibrium": {
                "method": "solved (scipy root, hybr)",
                "residual": 3.2e-12,
                "evaluations": 9,
            },
            "statistics": {
                "steps": 1234,
                "derivative_evaluations": 4321,
                "case_wall_s": 2.5,
                "case_cpu_s": 2.4,
            },
        }
    (cases / f"{name}.json").write_text(json.dumps(record))


def _results(tmp_path, study, failed: tuple[str, ...] = ()):
    """A results folder: baseline as above, its accuracy check 0.01 mm off except one cell 0.04 mm off."""
    plan = make_plan(study)
    results = tmp_path / "results"
    check = _extremes("baseline-tight", BASELINE, shift=0.01)
    check[2]["min"] = -30.04  # suspension, obstacle_2
    rows = [r for r in _extremes("baseline", BASELINE) + check if r["case"] not in failed]
    results.mkdir()
    pd.DataFrame(rows, columns=COLUMNS).to_csv(results / "extremes.csv", index=False)
    for case in plan.cases:
        _write_case(results, plan, case.name, case.name in failed)
    return results


def _render(tmp_path, study, failed: tuple[str, ...] = ()) -> str:
    out = tmp_path / "out" / "report.html"
    render_report(study, _results(tmp_path, study, failed), out)
    return out.read_text(encoding="utf-8")


def test_obstacle_labels():
    assert [obstacle_label(k) for k in (1, 2, 3, 4, 11, 12, 13, 21, 22)] == [
        "1st obst.",
        "2nd obst.",
        "3rd obst.",
        "4th obst.",
        "11th obst.",
        "12th obst.",
        "13th obst.",
        "21st obst.",
        "22nd obst.",
    ]


def test_agreement_is_computed_by_hand(tmp_path, study):
    plan = make_plan(study)
    results = read_results(plan, _results(tmp_path, study))
    ours = paper_layout(results.extremes, "baseline", CHANNELS)
    assert ours.loc[(2, "min"), "suspension_deflection"] == -30.0
    assert list(ours.index) == [(k, v) for k in (1, 2, 3) for v in ("min", "max")]
    found = agreement(ours, read_reference(plan.loaded.reference_path))
    assert found.cells == 12
    assert found.mean_abs_difference == pytest.approx(MEAN_ABS_DIFFERENCE)
    assert found.max_abs_difference == pytest.approx(5.0)
    assert found.sign_differences == 1


def test_report_shows_table_comparison_and_run(tmp_path, study):
    html = _render(tmp_path, study)
    text = " ".join(html.split())
    # ours (1 decimal), the paper's (0 decimals) and ours − paper, cell (obstacle 1, min) of both channels
    for cell in ["-20.3", "-21", "+0.7", "-5.5", "-5", "-0.5"]:
        assert f">{cell}</td>" in html
    assert 'class="data row4 col2" >0.0</td>' in html  # (3rd obst., min): -18.0 − (-18), no sign on zero
    assert "Table 1." in html and "suspension [mm]" in html and "body [mm]" in html
    assert "1st obst." in html and "3rd obst." in html
    assert f"mean absolute difference <strong>{MEAN_ABS_DIFFERENCE:.1f} mm</strong>" in text
    assert "largest absolute difference 5.0 mm, 1 cell whose sign differs" in text
    assert "quarter_car" in text and "10.0 km/h" in text and "runge_kutta3" in text
    assert "solved (scipy root, hybr)" in text and "3.2e-12 N" in text
    assert "until just before it reaches the next one, or the end of the run" in text
    assert "A &lt;small&gt; test study &amp; its report." in html  # autoescaped


def test_the_accuracy_check_bounds_the_error_by_the_largest_change(tmp_path, study):
    text = " ".join(_render(tmp_path, study).split())
    # the largest change, 0.04 mm, divided by 1 − 0.1
    assert (
        "Numerical error (integration and output sampling) of the extremes and metrics of case <code>baseline</code>: "
        "<strong>≤ 0.044 mm</strong> (largest: suspension, 2nd obst., min)."
    ) in text
    assert "its rerun at accuracy 1e-05, output every 0.1 ms (case <code>baseline-tight</code>)" in text


def test_a_baseline_report_shows_tire_lift_off(tmp_path, study):
    results = _results(tmp_path, study)
    record_file = results / "cases/baseline.json"
    record = json.loads(record_file.read_text())
    record_file.write_text(
        json.dumps(record | {"tire_lift_off": {"front_tire": {"time_off_s": 0.0123, "lift_offs": 2}}})
    )
    render_report(study, results, tmp_path / "report.html")
    text = " ".join((tmp_path / "report.html").read_text().split())
    assert '<section id="lift-off"> <h2>Tire lift-off</h2>' in text
    assert "<th>front tire</th>" in text and "<td><code>baseline</code></td><td>0.012 (2)</td>" in text


def test_report_is_self_contained_with_inline_figure(tmp_path, study):
    html = _render(tmp_path, study)
    assert 'src="http' not in html and 'href="http' not in html
    assert "<link" not in html and "<script" not in html and "<img" not in html
    assert "<svg" in html and "<?xml" not in html and "<metadata" not in html
    assert set(re.findall(r"https?://[^\"' <]+", html)) == {
        "http://www.w3.org/2000/svg",
        "http://www.w3.org/1999/xlink",
    }
    assert "<!-- 2nd obst. -->" in html and "<!-- time [s] -->" in html  # labels drawn as paths carry comments
    assert "<!-- deflection [mm] -->" in html and "<!-- displacement [mm] -->" in html
    assert "counter(section)" in html  # the stylesheet is inlined


def test_the_pdf_gets_each_inline_figure_as_the_same_svg_image(tmp_path, study):
    html = _render(tmp_path, study)
    figures = re.findall(r"<svg\b.*?</svg>", html, flags=re.DOTALL)
    converted = figures_as_images(html)
    images = re.findall(r'<img class="svg" alt="" src="data:image/svg\+xml;base64,([A-Za-z0-9+/=]+)">', converted)
    assert figures and [base64.b64decode(i).decode() for i in images] == figures
    assert "<svg" not in converted
    assert re.sub(r"<svg\b.*?</svg>", "", html, flags=re.DOTALL) == re.sub(r"<img class=\"svg\"[^>]*>", "", converted)


def test_rerendering_gives_identical_bytes(tmp_path, study):
    results, out = _results(tmp_path, study), tmp_path / "report.html"
    render_report(study, results, out)
    first = out.read_text()
    render_report(study, results, out)  # the same command: the report names it in its provenance
    second = out.read_text()

    def without_date(html: str) -> list[str]:
        return [line for line in html.splitlines() if 'class="date"' not in line]

    assert without_date(first) == without_date(second)
    assert first == second  # the date is the same within a test run


def test_failed_check_case_is_listed_with_its_reason(tmp_path, study):
    text = " ".join(_render(tmp_path, study, failed=("baseline-tight",)).split())
    assert FAILURE in text
    assert '<tr class="status-failed"> <td><code>baseline-tight</code></td> <td>failed</td>' in text
    assert "1 of 2 cases did not complete (baseline-tight)" in text
    assert "Not available: case <code>baseline</code> or its rerun <code>baseline-tight</code>" in text
    assert ">-20.3</td>" in text and "<svg" in text  # everything else is still built


def test_failed_main_case_still_builds_the_report(tmp_path, study):
    results = _results(tmp_path, study, failed=("baseline", "baseline-tight"))
    (results / "extremes.csv").unlink()  # every case failed: nothing to take extremes of
    render_report(study, results, tmp_path / "report.html")
    text = " ".join((tmp_path / "report.html").read_text().split())
    assert text.count(FAILURE) == 2
    assert "No table: case <code>baseline</code> did not complete" in text
    assert "No figure: case <code>baseline</code> did not complete" in text
    assert "<svg" not in text


def test_missing_record_is_listed_not_dropped(tmp_path, study):
    results = _results(tmp_path, study)
    (results / "cases" / "baseline-tight.json").unlink()
    render_report(study, results, tmp_path / "report.html")
    text = " ".join((tmp_path / "report.html").read_text().split())
    assert "<td>missing</td>" in text and "no record was written for this case" in text


def test_provenance(tmp_path, study):
    html = _render(tmp_path, study)
    text = " ".join(html.split())
    assert "the study file is not in a git working tree" in text
    assert hashlib.sha256(study.read_bytes()).hexdigest() in html
    assert hashlib.sha256((tmp_path / "reference.csv").read_bytes()).hexdigest() in html
    assert f"snakemake --cores 2 --config studies={study}" in text
    out = tmp_path / "out" / "report.html"
    assert f"python -m vdstudy report --study {study} --results {tmp_path / 'results'} --out {out}" in text
    assert "Drake <code>runge_kutta3</code>, error-controlled, accuracy 1e-04 (baseline); accuracy 1e-05" in text
    assert "5.0 s wall-clock, 4.8 s CPU (summed over 2 of 2 cases)" in text  # 2 × 2.5 s, 2 × 2.4 s
    for package in ("drake", "snakemake", "numpy", "pandas", "scipy", "matplotlib"):
        assert f"<td>{package}</td>" in text


def test_provenance_names_the_git_commit(tmp_path, study):
    git = ["git", "-c", "user.name=test", "-c", "user.email=test@example.org"]
    subprocess.run([*git, "init", "-q"], cwd=tmp_path, check=True)
    subprocess.run([*git, "add", study.name, "reference.csv"], cwd=tmp_path, check=True)
    subprocess.run([*git, "commit", "-q", "-m", "study"], cwd=tmp_path, check=True)
    head = subprocess.run(["git", "rev-parse", "HEAD"], cwd=tmp_path, capture_output=True, text=True).stdout.strip()
    text = " ".join(_render(tmp_path, study).split())  # results/ and out/ are untracked: a dirty tree
    assert f"git commit <code>{head}</code>, with uncommitted changes in the working tree" in text
