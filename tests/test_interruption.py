"""A study killed with SIGKILL while cases run resumes with the documented command to the uninterrupted results.

Every result file is written under a temporary name and renamed (`vdstudy.files.atomic_write`), so a killed
job never leaves a half-written file under its final name; Snakemake marks the killed jobs incomplete, and
`--rerun-incomplete` reruns them (README.md, docs/cluster.md).
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time

import pandas as pd
import pytest

from tests.workflow import LOCAL, RESULTS, csv_results, snakemake, snakemake_command, study_folder
from vdstudy.files import atomic_write

pytestmark = pytest.mark.slow  # workflow runs or long simulations (make test-quick skips them)


def _wait_for(condition, process, timeout: float = 120) -> None:
    deadline = time.monotonic() + timeout
    while not condition():
        assert process.poll() is None, "the run ended before it could be interrupted"
        assert time.monotonic() < deadline, "timed out"
        time.sleep(0.05)


def test_a_run_killed_while_cases_run_resumes_to_the_same_results(local_run, tmp_path):
    folder = study_folder(tmp_path)
    cases, logs = folder / RESULTS / "cases", folder / "logs/simulate/quarter_car_sensitivity"
    process = subprocess.Popen(
        snakemake_command(*LOCAL),
        cwd=folder,
        start_new_session=True,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    try:
        # two cases done; the next ones started (their logs exist) but not finished
        _wait_for(lambda: len(list(cases.glob("*.json"))) >= 2, process)
        _wait_for(lambda: len(list(logs.glob("*.log"))) > len(list(cases.glob("*.json"))), process)
    finally:
        os.killpg(process.pid, signal.SIGKILL)  # Snakemake and every job it started
        process.wait()
    records = list(cases.glob("*.json"))
    assert 2 <= len(records) < 7
    for record in records:  # every file under its final name is complete
        assert json.loads(record.read_text())["status"] == "complete"
        assert len(pd.read_parquet(record.with_suffix(".parquet"))) > 1000
    assert not (folder / RESULTS / "extremes.csv").exists()

    snakemake(folder, "--unlock")
    snakemake(folder, *LOCAL, "--rerun-incomplete")
    assert csv_results(folder) == csv_results(local_run)


KILLED_WRITER = """
import os, signal, sys
from pathlib import Path
from vdstudy.files import atomic_write

def half_then_killed(path):
    path.write_text("half of a file")
    os.kill(os.getpid(), signal.SIGKILL)

atomic_write(Path(sys.argv[1]), half_then_killed)
"""


def test_a_write_killed_halfway_leaves_no_file_under_the_final_name(tmp_path):
    target = tmp_path / "cases/baseline.json"
    result = subprocess.run([sys.executable, "-c", KILLED_WRITER, str(target)], timeout=60)
    assert result.returncode == -signal.SIGKILL
    assert not target.exists()
    # what is left is the hidden temporary file, which no rule reads
    assert [p.name for p in target.parent.iterdir()] == [p.name for p in target.parent.glob(".baseline.json.*.tmp")]


def test_a_failed_write_keeps_the_previous_file(tmp_path):
    target = tmp_path / "extremes.csv"
    target.write_text("complete\n")

    def failing(path):
        path.write_text("half")
        raise OSError("disk full")

    with pytest.raises(OSError):
        atomic_write(target, failing)
    assert target.read_text() == "complete\n"
    assert list(tmp_path.iterdir()) == [target]
