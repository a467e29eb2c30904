"""The small sensitivity study of tests/fixtures run by Snakemake in a folder of its own (workflow tests)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SNAKEMAKE = [sys.executable, "-m", "snakemake", "--snakefile", str(ROOT / "Snakefile")]
FIXTURE = ROOT / "tests/fixtures/quarter_car_sensitivity.yaml"
RESULTS = Path("results/quarter_car_sensitivity")
CSV_RESULTS = ("extremes.csv", "sensitivity.csv")
LOCAL = ["--profile", str(ROOT / "profiles/local"), "--cores", "2"]


def fixture_text(fixture: Path, *replacements: tuple[str, str]) -> str:
    """The text of a study of tests/fixtures naming the vehicles by absolute path, with texts replaced (old,
    new), each of which must be there."""
    text = fixture.read_text().replace("../../vehicles/", f"{ROOT}/vehicles/")
    for old, new in replacements:
        assert old in text, old
        text = text.replace(old, new)
    return text


def study_folder(folder: Path, *replacements: tuple[str, str]) -> Path:
    """`folder` with its own copy of the study, study.yaml, with texts replaced (old, new); returns `folder`."""
    text = fixture_text(FIXTURE, *replacements)
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "study.yaml").write_text(text)
    return folder


def snakemake_command(*arguments: str) -> list[str]:
    return [*SNAKEMAKE, *arguments, "--config", "studies=study.yaml"]


def snakemake(folder: Path, *arguments: str, timeout: float = 600) -> subprocess.CompletedProcess:
    """Run the workflow on folder/study.yaml in `folder`; fails the test with the output if Snakemake fails."""
    result = subprocess.run(snakemake_command(*arguments), cwd=folder, capture_output=True, text=True, timeout=timeout)
    assert result.returncode == 0, result.stdout[-5000:] + result.stderr[-5000:]
    return result


def csv_results(folder: Path) -> dict[str, bytes]:
    return {name: (folder / RESULTS / name).read_bytes() for name in CSV_RESULTS}


def record_times(folder: Path) -> dict[str, int]:
    """Modification time [ns] of every case record, by case name."""
    return {p.stem: p.stat().st_mtime_ns for p in (folder / RESULTS / "cases").glob("*.json")}
