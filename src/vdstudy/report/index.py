"""The index, results/index.html: every study found under results/ with its kind, status, the time of its last
report and links to its HTML and PDF reports; the studies of the run that wrote it come first.

A study's title, kind and planned cases come from its summary.json (written with its report), its status
from its case records `cases/<case>.json` and the other parts its kind lists in summary.json (e.g. an
identification's stages): complete when every planned case and part is, else how many failed or are missing.
"""

from __future__ import annotations

import json
import os
from collections.abc import Sequence
from dataclasses import dataclass, replace
from datetime import UTC, datetime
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
    implausible: list[str]  # complete runs that failed a plausibility check (vdstudy.model.plausibility)
    links: dict[str, str]
    reported: str  # when summary.json (written with the report) was last written, UTC, to the minute
    in_run: bool = True  # one of the studies of the run that wrote the index

    @property
    def status(self) -> str:
        """'complete', or e.g. '1 failed', '1 failed, 2 missing' (of the planned cases)."""
        groups = ((self.failed, "failed"), (self.implausible, "implausible"), (self.missing, "missing"))
        return ", ".join(f"{len(names)} {word}" for names, word in groups if names) or "complete"

    @property
    def unfinished(self) -> list[str]:
        """The cases (and parts) that did not complete, failed first."""
        return self.failed + self.implausible + self.missing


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
        implausible=[name for name, status in statuses.items() if status == "implausible"],
        links={
            label: Path(os.path.relpath(directory / file, index_folder)).as_posix()
            for label, file in FORMATS.items()
            if (directory / file).is_file()
        },
        reported=datetime.fromtimestamp((directory / SUMMARY).stat().st_mtime, UTC).strftime("%Y-%m-%d %H:%M UTC"),
    )


def study_folders(results: Path) -> list[Path]:
    """Every folder under `results` that holds a study's summary.json, by name."""
    return sorted(p.parent for p in results.glob(f"*/{SUMMARY}"))


def render_index(results: Path, out: Path, studies: Sequence[str] = ()) -> None:
    """Write the index of every study under `results`; `studies` (folder names) are the run's, listed first (the
    others are marked as from earlier runs)."""
    run = [results / name for name in studies]
    earlier = [folder for folder in study_folders(results) if folder not in run]
    entries = [study_entry(folder, out.parent) for folder in run]
    entries += [replace(study_entry(folder, out.parent), in_run=False) for folder in earlier]
    html = (
        environment()
        .get_template("index.html.j2")
        .render(css=stylesheet(), entries=entries, version=version("vdstudy"), of_run=bool(studies))
    )
    atomic_write(out, lambda p: p.write_text(html, encoding="utf-8"))


def run_summary(results: Path, studies: Sequence[str]) -> str:
    """What the console shows at the end of a run: per study of `studies` that has a case that did not complete,
    which ones and where to read why; then where the index is."""
    lines = []
    for name in studies:
        folder = results / name
        if not (folder / SUMMARY).is_file():
            continue
        entry = study_entry(folder, results)
        if entry.status != "complete":
            where = folder / FORMATS["HTML"]
            lines.append(
                f"{entry.study}: {entry.status} of {entry.cases} ({', '.join(entry.unfinished)}); why: {where}#cases"
            )
    lines.append(f"Index of every study: {results / 'index.html'}")
    return "\n".join(lines)
