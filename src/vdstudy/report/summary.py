"""results/<study>/summary.json: what the run's index needs of a study beyond its case records."""

from __future__ import annotations

import json
from pathlib import Path
from typing import TYPE_CHECKING

from vdstudy.files import atomic_write
from vdstudy.registry import resolve, study_kind

if TYPE_CHECKING:
    from vdstudy.plan import StudyPlan


def write_summary(plan: StudyPlan, path: Path) -> None:
    """The study's name, title, kind, planned cases (in plan order) and the status of its other parts as JSON at
    `path` (parts: {name: 'complete', 'failed' or 'not run'})."""
    summary = {
        "study": plan.name,
        "title": plan.loaded.study.title,
        "kind": plan.loaded.study.kind,
        "cases": [case.name for case in plan.cases],
    }
    kind = study_kind(plan.loaded.study.kind)
    if kind.statuses is not None:  # parts of the study besides its cases, e.g. an identification's stages
        summary["parts"] = resolve(kind.statuses)(path.parent)
    atomic_write(path, lambda p: p.write_text(json.dumps(summary, indent=2, ensure_ascii=False) + "\n"))
