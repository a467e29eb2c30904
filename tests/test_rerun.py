"""An edit of a study file reruns only the cases it changes (the simulate rule's params and inputs)."""

from __future__ import annotations

import re
import shutil

import pandas as pd
import pytest

from tests.workflow import LOCAL, RESULTS, ROOT, record_times, snakemake, study_folder

pytestmark = pytest.mark.slow  # workflow runs or long simulations (make test-quick skips them)

NEW_STEP = ("relative_step: 0.1", "relative_step: 0.3")


def planned_jobs(folder) -> dict[str, int]:
    """Jobs a dry run would run, by rule (Snakemake's job stats)."""
    output = snakemake(folder, *LOCAL, "--dry-run").stdout
    return {rule: int(n) for rule, n in re.findall(r"^(\w+)\s+(\d+)$", output, re.MULTILINE) if rule != "total"}


def test_an_edit_reruns_only_the_cases_it_changes(local_run, tmp_path):
    folder = tmp_path / "run"
    shutil.copytree(local_run, folder)
    assert planned_jobs(folder) == {}, "a finished study has nothing to do"

    # a new relative step: two new cases (±0.3); the step study keeps ±0.05, ±0.1 and ±0.2
    before = record_times(folder)
    study_folder(folder, NEW_STEP)
    assert planned_jobs(folder) == {"simulate": 2, "extremes": 1, "analyse": 1, "report": 1, "index": 1, "all": 1}
    snakemake(folder, *LOCAL)
    after = record_times(folder)
    assert {case for case in after if after[case] != before.get(case)} == {
        "suspension_damping+0.3",
        "suspension_damping-0.3",
    }
    assert 0.3 in set(pd.read_csv(folder / RESULTS / "sensitivity.csv")["relative_step"])

    # the title changes no case, only the report; an obstacle moved changes every case
    study_folder(folder, NEW_STEP, ("title: Quarter car", "title: The quarter car"))
    assert "simulate" not in planned_jobs(folder)
    study_folder(folder, NEW_STEP, ("{position: 6 m, side: both}", "{position: 7 m, side: both}"))
    assert planned_jobs(folder)["simulate"] == 9


def test_the_vehicle_file_reruns_the_cases_by_its_content_not_its_time(local_run, tmp_path):
    folder = tmp_path / "run"
    shutil.copytree(local_run, folder)
    vehicle = folder / "quarter_car.yaml"
    shutil.copy(ROOT / "vehicles/quarter_car.yaml", vehicle)
    # the study names an identical copy, touched now: no case reruns, only the steps that read the study file
    study_folder(folder, (f"{ROOT}/vehicles/quarter_car.yaml", vehicle.name))
    assert "simulate" not in planned_jobs(folder)
    vehicle.touch()
    assert "simulate" not in planned_jobs(folder)
    # a new sprung mass changes every case, the checks included
    vehicle.write_text(vehicle.read_text().replace("mass: 250 kg", "mass: 260 kg"))
    assert planned_jobs(folder)["simulate"] == len(record_times(folder)) == 7
