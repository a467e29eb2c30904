"""results/<study>/summary.json: what the run's index needs of a study beyond its case records."""

from __future__ import annotations

import json
from pathlib import Path

from vdstudy.files import atomic_write
from vdstudy.plan import StudyPlan

SUMMARY = "summary.json"


def write_summary(plan: StudyPlan, path: Path) -> None:
    """The study's name, title, kind and planned cases (in plan order) as JSON at `path`."""
    summary = {
        "study": plan.name,
        "title": plan.loaded.study.title,
        "kind": plan.loaded.study.kind,
        "cases": [case.name for case in plan.cases],
    }
    if plan.loaded.study.kind == "identification":  # no cases: its stages' status ('complete', 'failed', 'not run')
        summary["stages"] = json.loads((path.parent / "identification.json").read_text())["stage_status"]
    atomic_write(path, lambda p: p.write_text(json.dumps(summary, indent=2, ensure_ascii=False) + "\n"))


def read_summary(directory: Path) -> dict:
    """The summary of the study whose results are in `directory`."""
    return json.loads((directory / SUMMARY).read_text(encoding="utf-8"))
