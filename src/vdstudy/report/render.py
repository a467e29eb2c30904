"""A study's report: read its results, let its kind prepare its sections, fill its template → HTML and PDF."""

from __future__ import annotations

from pathlib import Path

from vdstudy.files import atomic_write
from vdstudy.plan import StudyPlan, make_plan
from vdstudy.registry import resolve, study_kind
from vdstudy.report.pdf import write_pdf
from vdstudy.report.provenance import provenance, report_command
from vdstudy.report.sections import Results, lift_off, read_results, what_was_run
from vdstudy.report.summary import write_summary
from vdstudy.report.tables import case_status
from vdstudy.report.templates import environment, stylesheet


def report_html(plan: StudyPlan, results: Results, rendered_by: str) -> str:
    """The report of `plan` as one self-contained HTML document; `rendered_by` is the command rendering it."""
    study = plan.loaded.study
    kind = study_kind(study.kind)
    cases = case_status(plan, results.records)
    return (
        environment(*[kind.template_folder] if kind.template_folder else [])
        .get_template(kind.template_file)
        .render(
            css=stylesheet(),
            study=study,
            study_name=plan.name,
            run=what_was_run(plan, results),
            cases=cases,
            unfinished=[row for row in cases if row["status"] != "complete"],
            lift_off=lift_off(plan, results),
            provenance=provenance(plan, results.records, rendered_by),
            **resolve(kind.report)(plan, results),
        )
    )


def render_report(
    study_path: Path,
    results_dir: Path,
    out_path: Path,
    pdf_path: Path | None = None,
    summary_path: Path | None = None,
) -> None:
    """Write the HTML report of the study at `study_path` from the results in `results_dir` to `out_path`.

    Given `pdf_path`, also its PDF (the same HTML); given `summary_path`, the study's summary for the index.
    """
    plan = make_plan(study_path)
    command = report_command(study_path, results_dir, out_path, pdf_path, summary_path)
    html = report_html(plan, read_results(plan, Path(results_dir)), command)
    atomic_write(Path(out_path), lambda path: path.write_text(html, encoding="utf-8"))
    if pdf_path:
        write_pdf(html, Path(pdf_path))
    if summary_path:
        write_summary(plan, Path(summary_path))
