"""A study kind from another package (tests/fixtures/plugin_kind/travel_used), registered through the entry-point
group `vdstudy.kinds`, runs through the whole workflow: the walk-through of docs/extending.md, kept honest."""

from __future__ import annotations

import os
import subprocess
import sys

import pandas as pd
import pytest

from tests.conftest import ROOT
from tests.workflow import LOCAL, SNAKEMAKE

PLUGIN = ROOT / "tests/fixtures/plugin_kind"
STUDY = f"""
name: quarter_car_travel
title: Travel used by the quarter car over two obstacles
kind: travel_used
vehicle: {ROOT}/vehicles/quarter_car.yaml
speed: 30 km/h
excitation:
  kind: obstacle_track
  obstacles:
    - {{position: 1 m, side: both}}
    - {{position: 6 m, side: both}}
  run_out: 3 m
channels: [suspension_deflection, tire_force]
verify_kinematics: false
travel_used:
  available: {{suspension_deflection: 80 mm}}
"""


@pytest.fixture
def installed(tmp_path):
    """An environment in which the plugin package is importable and its entry point is installed."""
    site = tmp_path / "site"
    info = site / "travel_used_kind-0.1.dist-info"
    info.mkdir(parents=True)
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: travel-used-kind\nVersion: 0.1\n")
    (info / "entry_points.txt").write_text("[vdstudy.kinds]\ntravel_used = travel_used:KIND\n")
    return os.environ | {"PYTHONPATH": os.pathsep.join([str(PLUGIN), str(site)])}


def check(study, env) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "vdstudy", "check", str(study)], capture_output=True, text=True, env=env, timeout=120
    )


@pytest.mark.slow
def test_a_kind_of_another_package_runs_through_the_workflow(tmp_path, installed):
    (tmp_path / "study.yaml").write_text(STUDY)
    result = subprocess.run(
        [*SNAKEMAKE, *LOCAL, "--config", "studies=study.yaml"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        env=installed,
        timeout=600,
    )
    assert result.returncode == 0, result.stdout[-4000:] + result.stderr[-4000:]
    out = tmp_path / "results/quarter_car_travel"
    travel = pd.read_csv(out / "travel_used.csv")
    extremes = pd.read_csv(out / "extremes.csv")
    deflection = extremes[(extremes.case == "baseline") & (extremes.channel == "suspension_deflection")]
    assert list(travel["window"]) == list(deflection["window"]) == ["obstacle_1", "obstacle_2"]
    # extremes.csv holds mm with 4 decimals: the kind's used travel is its compression, in m
    assert travel["used_m"].to_numpy() == pytest.approx(-deflection["min"].to_numpy() / 1e3, abs=1e-7)
    assert travel["share"].to_numpy() == pytest.approx(travel["used_m"].to_numpy() / 0.080)
    assert (travel["share"] > 0.1).all()  # a 60 mm obstacle at 30 km/h compresses the suspension well
    html = (out / "report.html").read_text()
    assert "Travel used" in html and f"{travel['share'][0] * 100:.0f}</td>" in html
    assert "quarter_car_travel" in (tmp_path / "results/index.html").read_text()


def test_its_block_is_checked_like_every_other(tmp_path, installed):
    study = tmp_path / "study.yaml"
    study.write_text(STUDY.replace("{suspension_deflection: 80 mm}", "{tire_force: 80 mm}"))
    result = check(study, installed)
    assert result.returncode == 2
    assert f"{study}: travel_used.available.tire_force: channel 'tire_force' is not a length" in result.stderr
    study.write_text(STUDY.replace("available:", "availabel:"))
    assert f"{study}: travel_used.availabel: unknown key" in check(study, installed).stderr
    study.write_text(STUDY.replace("kind: travel_used", "kind: baseline"))
    assert f"{study}: travel_used: a travel_used: block belongs to kind travel_used" in check(study, installed).stderr


def test_without_the_plugin_the_kind_is_unknown(tmp_path):
    study = tmp_path / "study.yaml"
    study.write_text(STUDY)
    result = check(study, os.environ | {"PYTHONPATH": ""})
    assert result.returncode == 2
    assert f"{study}: kind: 'travel_used' is not allowed; expected 'baseline'" in result.stderr
