"""The run's index, results/index.html: every study's kind, status and links to its HTML and PDF reports.

A study's title, kind and planned cases come from its summary.json (written with its report), its status
from its case records `cases/<case>.json` and the other parts its kind lists in summary.json (e.g. an
identification's stages): complete when every planned case and part is, else how many failed or are missing.
"""

from __future__ import annotations

import json
import os
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from vdstudy.files import atomic_write
from vdstudy.report.provenance import version
from vdstudy.report.templates import environment, stylesheet

FORMATS = {"HTML": "report.html", "PDF": "report.pdf"}
SUMMARY = "summary.json"  # written by vdstudy.report.summary with the study's report


@dataclass(frozen=True)
class StudyEntry:
    """One row of the index; `links` maps a format (HTML, PDF) to its file relative to the index."""

    study: str
    title: str
    kind: str
    cases: int
    failed: list[str]
    missing: list[str]
    links: dict[str, str]

    @property
    def status(self) -> str:
        """'complete', or e.g. '1 failed', '1 failed, 2 missing' (of the planned cases)."""
        parts = [
            f"{len(names)} {word}" for names, word in ((self.failed, "failed"), (self.missing, "missing")) if names
        ]
        return ", ".join(parts) or "complete"


def read_summary(directory: Path) -> dict:
    """The summary of the study whose results are in `directory`."""
    return json.loads((directory / SUMMARY).read_text(encoding="utf-8"))


def study_entry(directory: Path, index_folder: Path) -> StudyEntry:
    """The index row of the study whose results are in `directory` (it holds summary.json)."""
    summary = read_summary(directory)
    statuses = {}
    for name in summary["cases"]:
        record = directory / "cases" / f"{name}.json"
        statuses[name] = json.loads(record.read_text())["status"] if record.is_file() else "missing"
    for name, status in summary.get("parts", {}).items():  # e.g. an identification's stages, beside its cases
        statuses[name] = {"not run": "missing"}.get(status, status)
    return StudyEntry(
        study=summary["study"],
        title=summary["title"],
        kind=summary["kind"],
        cases=len(statuses),
        failed=[name for name, status in statuses.items() if status == "failed"],
        missing=[name for name, status in statuses.items() if status == "missing"],
        links={
            label: Path(os.path.relpath(directory / file, index_folder)).as_posix()
            for label, file in FORMATS.items()
            if (directory / file).is_file()
        },
    )


def render_index(results: Path, out: Path, studies: Sequence[str] = ()) -> None:
    """Write the index of `studies` (folder names under `results`; default: every folder with a summary.json)."""
    folders = [results / name for name in studies] or sorted(p.parent for p in results.glob(f"*/{SUMMARY}"))
    entries = [study_entry(folder, out.parent) for folder in folders]
    html = (
        environment()
        .get_template("index.html.j2")
        .render(css=stylesheet(), entries=entries, version=version("vdstudy"))
    )
    atomic_write(out, lambda p: p.write_text(html, encoding="utf-8"))
