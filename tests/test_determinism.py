"""Two runs of the same study give byte-identical results (the case records differ only in measured costs)."""

from __future__ import annotations

import json

import pytest

from tests.workflow import LOCAL, RESULTS, csv_results, snakemake, study_folder

pytestmark = pytest.mark.slow  # workflow runs or long simulations (make test-quick skips them)

# What a record measures about its own run rather than about the vehicle: wall and CPU times, memory.
MEASURED = {"simulation_wall_s", "case_wall_s", "case_cpu_s", "peak_memory_mb"}


def _record(path) -> dict:
    record = json.loads(path.read_text())
    assert record["status"] == "complete", record
    record["statistics"] = {k: v for k, v in record["statistics"].items() if k not in MEASURED}
    return record


def test_two_runs_give_byte_identical_results(local_run, tmp_path):
    folder = study_folder(tmp_path)
    snakemake(folder, *LOCAL)
    assert csv_results(folder) == csv_results(local_run)
    cases = sorted((local_run / RESULTS / "cases").glob("*.json"))
    assert len(cases) == 7
    for record in cases:
        again = folder / RESULTS / "cases" / record.name
        assert _record(again) == _record(record)
        parquet = record.with_suffix(".parquet")
        assert (folder / RESULTS / "cases" / parquet.name).read_bytes() == parquet.read_bytes()
