"""Where a report comes from: git state, input hashes, package versions, solver, computing time, commands, date."""

from __future__ import annotations

import datetime
import hashlib
import platform
import shlex
import subprocess
from collections.abc import Mapping
from dataclasses import dataclass
from importlib import metadata
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from vdstudy.plan import StudyPlan


PACKAGES = ("vdstudy", "drake", "snakemake", "numpy", "pandas", "scipy", "matplotlib", "jinja2", "weasyprint")


@dataclass(frozen=True)
class Provenance:
    commit: str | None  # None when the study file is not in a git working tree
    dirty: bool  # the working tree has uncommitted changes
    inputs: dict[str, str]  # input file → sha256
    versions: dict[str, str]  # package → version ("not installed" if absent)
    solver: dict  # the study's solver settings (times in s)
    accuracies: dict[str, list[str]]  # integrator accuracy ("1e-04") → the cases run at it
    wall_s: float  # wall-clock time of the recorded cases, summed [s]
    cpu_s: float  # CPU time of the recorded cases, summed [s]
    timed_cases: int  # how many case records carry statistics
    command: str  # reproduces the study's results and report (run in the workflow folder)
    report_command: str  # the command that rendered this report from the results
    date: str  # UTC, YYYY-MM-DD


def sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def _git(folder: Path, *args: str) -> str | None:
    """Output of `git <args>` run in `folder`, or None outside a git working tree."""
    done = subprocess.run(["git", *args], cwd=folder, capture_output=True, text=True, check=False)
    return done.stdout.strip() if done.returncode == 0 else None


def version(package: str) -> str:
    try:
        return metadata.version(package)
    except metadata.PackageNotFoundError:
        return "not installed"


def report_command(study: Path, results: Path, out: Path, pdf: Path | None, summary: Path | None) -> str:
    """The `python -m vdstudy report ...` command line that renders these files, shell-quoted."""
    words = ["python", "-m", "vdstudy", "report", "--study", study, "--results", results, "--out", out]
    for option, path in (("--pdf", pdf), ("--summary", summary)):
        words += [option, path] if path else []
    return shlex.join(str(word) for word in words)


def provenance(plan: StudyPlan, records: Mapping[str, dict | None], rendered_by: str) -> Provenance:
    """Provenance of a report on `plan` from its case `records`; git state from the study file's working tree."""
    folder = plan.loaded.path.resolve().parent
    commit = _git(folder, "rev-parse", "HEAD")
    accuracies: dict[str, list[str]] = {}
    for case in sorted(plan.cases, key=lambda c: -c.accuracy):
        accuracies.setdefault(f"{case.accuracy:.0e}", []).append(case.name)
    statistics = [r["statistics"] for r in records.values() if r and "statistics" in r]
    return Provenance(
        commit=commit,
        dirty=bool(commit and _git(folder, "status", "--porcelain")),
        inputs={str(path): sha256(path) for path in plan.loaded.input_files()},
        versions={"python": platform.python_version()} | {p: version(p) for p in PACKAGES},
        solver=plan.loaded.study.solver.model_dump(),
        accuracies=accuracies,
        wall_s=sum(s["case_wall_s"] for s in statistics),
        cpu_s=sum(s["case_cpu_s"] for s in statistics),
        timed_cases=len(statistics),
        command=shlex.join(["snakemake", "--cores", "2", "--config", f"studies={plan.loaded.path}"]),
        report_command=rendered_by,
        date=datetime.datetime.now(datetime.UTC).date().isoformat(),
    )
