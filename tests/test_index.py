"""results/index.html: every study of the run with its kind, status and links to its reports."""

from __future__ import annotations

import json
import re
import shutil

from vdstudy.cli import main
from vdstudy.report.index import run_summary
from vdstudy.report.render import render_report

from .test_report import _results, study  # noqa: F401 (study is a fixture)


def _runs(tmp_path, study):  # noqa: F811
    """A results folder with two studies: the fake study (its check case failed, both reports rendered) and a
    hand-written one with only a summary, one complete and one missing case."""
    runs = tmp_path / "runs"
    folder = runs / "fake_study"
    shutil.move(_results(tmp_path, study, failed=("baseline-tight",)), folder)
    render_report(study, folder, folder / "report.html", folder / "report.pdf", folder / "summary.json")
    other = runs / "other_study"
    (other / "cases").mkdir(parents=True)
    summary = {"study": "other_study", "title": "A sweep & more", "kind": "sweep", "cases": ["a", "b"]}
    (other / "summary.json").write_text(json.dumps(summary))
    (other / "cases" / "a.json").write_text(json.dumps({"status": "complete"}))
    return runs


def _rows(html: str) -> dict[str, str]:
    """Index rows by study name, as text with the tags replaced by '|'."""
    rows = re.findall(r"<tr class=[^>]*>(.*?)</tr>", html, flags=re.S)
    cells = [" ".join(re.sub(r"<[^>]+>", "|", row).split()) for row in rows]
    return {re.search(r"\|(\w+)\|", text).group(1): text for text in cells}


def test_index_lists_every_study_with_kind_status_and_links(tmp_path, study):  # noqa: F811
    runs = _runs(tmp_path, study)
    assert main(["index", "--results", str(runs), "--out", str(runs / "index.html")]) == 0
    html = (runs / "index.html").read_text()
    rows = _rows(html)
    assert set(rows) == {"fake_study", "other_study"}
    assert "Quarter car over three obstacles| |baseline| |2| |1 failed (baseline-tight)|" in rows["fake_study"]
    assert "A sweep &amp; more| |sweep| |2| |1 missing (b)| |" in rows["other_study"]
    assert rows["other_study"].endswith("UTC| |not rendered|")
    links = re.findall(r'href="([^"]+)"', html)
    assert links == ["fake_study/report.html", "fake_study/report.pdf"]
    assert all((runs / link).is_file() for link in links)


def test_the_run_s_studies_come_first_and_earlier_ones_are_kept(tmp_path, study):  # noqa: F811
    runs = _runs(tmp_path, study)
    assert main(["index", "--results", str(runs), "--out", str(runs / "index.html"), "other_study"]) == 0
    rows = _rows((runs / "index.html").read_text())
    assert list(rows) == ["other_study", "fake_study"]
    assert "(earlier run)" in rows["fake_study"] and "(earlier run)" not in rows["other_study"]
    assert re.search(r"\|\d{4}-\d\d-\d\d \d\d:\d\d UTC\|", rows["fake_study"])


def test_the_console_summary_names_the_failed_cases_and_where_to_read_why(tmp_path, study):  # noqa: F811
    runs = _runs(tmp_path, study)
    assert run_summary(runs, ["fake_study", "other_study"]).splitlines() == [
        f"fake_study: 1 failed of 2 (baseline-tight); why: {runs}/fake_study/report.html#cases",
        f"other_study: 1 missing of 2 (b); why: {runs}/other_study/report.html#cases",
        f"Index of every study: {runs}/index.html",
    ]
