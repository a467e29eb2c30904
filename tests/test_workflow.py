"""The Snakemake workflow: lint, dry run of the default studies, and a real run of a tiny study."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from tests.conftest import ROOT
from vdstudy.workers import job_wall_time

pytestmark = pytest.mark.slow  # workflow runs or long simulations (make test-quick skips them)

SNAKEMAKE = [sys.executable, "-m", "snakemake", "--snakefile", str(ROOT / "Snakefile")]
TINY = ROOT / "tests/fixtures/quarter_car_two_obstacles.yaml"


def run(arguments: list[str], cwd: Path) -> subprocess.CompletedProcess:
    return subprocess.run(SNAKEMAKE + arguments, cwd=cwd, capture_output=True, text=True, timeout=600)


def test_lint_is_clean():
    result = run(["--lint", "--cores", "1"], ROOT)
    assert result.returncode == 0, result.stdout + result.stderr
    assert "Lints for" not in result.stdout + result.stderr


def test_dry_run_of_the_default_studies_plans_every_case():
    # --forceall: the plan is listed even where a previous `make run` left the results up to date
    result = run(["-n", "--forceall", "--cores", "2", "--directory", str(ROOT)], ROOT)
    assert result.returncode == 0, result.stderr
    for study in (ROOT / "studies").glob("*.yaml"):
        for report in ("report.html", "report.pdf"):
            assert f"results/{study.stem}/{report}" in result.stdout + result.stderr
    assert "results/index.html" in result.stdout + result.stderr


def test_an_invalid_study_stops_the_run_before_any_job(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text(TINY.read_text().replace("speed: 30 km/h", "speed: 30 kg"))
    result = run(["-n", "--cores", "1", "--config", f"studies={bad}"], tmp_path)
    assert result.returncode == 2
    assert (
        result.stderr
        == f"error: {bad}: speed: '30 kg' is not a speed (its unit kg is [mass]; expected something like 'km/h')\n"
    )  # the tool's words only
    assert not (tmp_path / "results").exists()


def test_a_tiny_study_runs_end_to_end_in_parallel(tmp_path):
    # without the local profile: every job in a Snakemake process of its own, as a plain `snakemake --cores 2`
    result = run(["--cores", "2", "--config", f"studies={TINY}"], tmp_path)
    assert result.returncode == 0, result.stdout + result.stderr
    out = tmp_path / "results/quarter_car_two_obstacles"
    extremes = pd.read_csv(out / "extremes.csv")
    assert {"case", "channel", "window", "min", "max", "unit"} <= set(extremes.columns)
    assert set(extremes["window"]) == {"obstacle_1", "obstacle_2"}
    assert set(extremes["case"]) == {"baseline", "baseline-tight", "baseline-exact"}
    deflection = extremes[(extremes.case == "baseline") & (extremes.channel == "suspension_deflection")]
    assert (deflection["min"] < -10).all() and (deflection["max"] > 10).all()  # a 60 mm obstacle at 30 km/h
    record = json.loads((out / "cases/baseline.json").read_text())
    assert record["status"] == "complete" and record["static_equilibrium"]["residual"] < 1e-6
    assert (out / "report.html").stat().st_size > 10_000
    assert (out / "report.pdf").read_bytes().startswith(b"%PDF-")
    # the study's metric, per window, in metrics.csv beside the extremes, and in the report
    metrics = pd.read_csv(out / "metrics.csv")
    kdv = metrics[(metrics.case == "baseline") & (metrics.metric == "kdv")].set_index("window")
    histories = pd.read_parquet(out / "cases/baseline.parquet")
    force, time = histories["tire_force"].to_numpy(), histories["time_s"].to_numpy()
    for k, window in enumerate(record["windows"]):
        last = k == len(record["windows"]) - 1  # [start, end), the last window to the end of the run
        inside = (time >= window["start"]) & ((time < window["end"]) | last)
        by_hand = np.max(np.abs(force[inside] - force[0])) / force[0]
        assert kdv.loc[window["name"], "value"] == pytest.approx(by_hand, rel=1e-12)
    minima = metrics[(metrics.case == "baseline") & (metrics.metric == "min")]
    assert minima["value"].round(4).tolist() == extremes[extremes.case == "baseline"]["min"].round(4).tolist()
    html = (out / "report.html").read_text()
    assert '<section id="metrics">' in html and f"{kdv['value'].iloc[0]:.4g}" in html
    index = (tmp_path / "results/index.html").read_text()
    for link in ("quarter_car_two_obstacles/report.html", "quarter_car_two_obstacles/report.pdf"):
        assert f'href="{link}"' in index
    # a simulate job's log ends with its wall time, which is more than its case's own
    job_wall = job_wall_time(tmp_path / "logs/simulate/quarter_car_two_obstacles/baseline.log")
    assert record["statistics"]["case_wall_s"] < job_wall < record["statistics"]["case_wall_s"] + 60
    # a deleted study folder is made again although the index is up to date (Snakemake does not remake a missing
    # intermediate file below an up-to-date target: the reports are targets of their own)
    shutil.rmtree(out)
    again = run(["-n", "--cores", "2", "--config", f"studies={TINY}"], tmp_path)
    assert "results/quarter_car_two_obstacles/report.html" in again.stdout + again.stderr
