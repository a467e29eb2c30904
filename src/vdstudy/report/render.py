"""A study's report: read its results, prepare each section's data, fill a template → HTML (and its PDF)."""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import pandas as pd
from jinja2 import Environment, FileSystemLoader, StrictUndefined
from markupsafe import Markup

from vdstudy.analysis.extremes import COLUMNS
from vdstudy.files import atomic_write
from vdstudy.plan import StudyPlan, make_plan
from vdstudy.report.critical_damping import oscillograms, table2_rows
from vdstudy.report.figures import svg_text, time_histories
from vdstudy.report.identification import identification_sections
from vdstudy.report.pdf import write_pdf
from vdstudy.report.provenance import provenance, report_command
from vdstudy.report.sensitivity import sensitivity_sections
from vdstudy.report.summary import write_summary
from vdstudy.report.sweep import sweep_sections
from vdstudy.report.tables import (
    accuracy_checks,
    agreement,
    case_status,
    extremes_table_html,
    paper_layout,
    read_reference,
)
from vdstudy.report.variants import variants_sections
from vdstudy.scaling import total_damping

REPORTS = Path(__file__).resolve().parents[3] / "reports"
FREE_WINDOW = "extremes are taken over the whole free oscillation"
STATIC_WINDOW = "extremes are taken over the load steps, from unloaded to full load (window 'load')"
WINDOW_DEFINITION = (
    "extremes per obstacle are taken from the moment the front axle reaches the obstacle "
    "until just before it reaches the next one, or the end of the run"
)


@dataclass(frozen=True)
class Results:
    """What the workflow wrote for a study: extremes.csv and every case's record (None if absent)."""

    directory: Path
    extremes: pd.DataFrame
    records: dict[str, dict | None]

    def completed(self, case: str) -> bool:
        record = self.records[case]
        return record is not None and record["status"] == "complete"

    def histories(self, case: str) -> pd.DataFrame:
        return pd.read_parquet(self.directory / "cases" / f"{case}.parquet")


def read_results(plan: StudyPlan, directory: Path) -> Results:
    """Read extremes.csv (empty if absent: every case failed) and the record of every planned case."""
    extremes_file = directory / "extremes.csv"
    extremes = pd.read_csv(extremes_file) if extremes_file.is_file() else pd.DataFrame(columns=COLUMNS)
    records = {}
    for case in plan.cases:
        record_file = directory / "cases" / f"{case.name}.json"
        records[case.name] = json.loads(record_file.read_text()) if record_file.is_file() else None
    return Results(directory, extremes, records)


def what_was_run(plan: StudyPlan, results: Results) -> dict:
    """Vehicle, speed (km/h), obstacles (m, mm), solver, the main case's static equilibrium, windows (s)."""
    study = plan.loaded.study
    static = study.excitation is not None and study.excitation.kind == "static_load"
    main = results.records[plan.main_case] if plan.cases and results.completed(plan.main_case) else None
    return {
        "vehicle": plan.loaded.vehicle.name,
        "vehicle_description": plan.loaded.vehicle.description,
        "vehicle_file": str(plan.loaded.vehicle_path),
        "speed_km_per_h": study.speed * 3.6 if study.speed is not None else None,
        "speed_m_per_s": study.speed,
        "obstacles": [
            {
                "position_m": o.position,
                "side": o.side,
                "height_mm": o.profile.height * 1e3,
                "radius_mm": o.profile.radius * 1e3,
                "length_mm": o.profile.length * 1e3,
            }
            for o in getattr(study.excitation, "obstacles", ())
        ],
        "offsets": [o.model_dump() for o in getattr(study.excitation, "offsets", ())],
        "run_out_m": getattr(study.excitation, "run_out", None),
        "excitation_text": excitation_text(study),
        "static": static,
        "duration_s": plan.duration,
        "solver": study.solver.model_dump(),
        "kinematics": study.kinematics,
        "equilibrium": main["static_equilibrium"] if main else None,
        "windows": plan.windows,
        "window_definition": WINDOW_DEFINITION if plan.on_track else STATIC_WINDOW if static else FREE_WINDOW,
    }


def excitation_text(study) -> str:
    """One sentence on a non-obstacle excitation (obstacle tracks get their own table)."""
    excitation = study.excitation
    if excitation is None or excitation.kind == "initial_offset":
        return "free oscillation on a level track from an initial offset of the static equilibrium"
    if excitation.kind == "static_load":
        return (
            f"static equilibrium under the vehicle's applied loads, raised to full load in {excitation.steps} "
            "steps (no time integration); channels relative to the unloaded equilibrium"
        )
    if excitation.kind == "random_track":
        rails = "the same on both rails" if excitation.same_on_both_rails else "independent on the two rails"
        band = f"{excitation.shortest_wavelength:g} – {excitation.longest_wavelength:g} m"
        return (
            f"random vertical irregularities, {excitation.psd.upper()} class {excitation.profile_class} PSD, "
            f"wavelengths {band}, seed {excitation.seed}, {rails}, over {excitation.length:g} m, "
            f"faded in over the first {excitation.fade_in:g} m"
        )
    return ""


def _at_speed(plan: StudyPlan) -> str:
    speed = plan.loaded.study.speed
    return f", {speed * 3.6:.1f} km/h" if speed is not None else ""


def baseline_sections(plan: StudyPlan, results: Results) -> dict:
    """A baseline's Table 1 beside the paper's, their agreement, accuracy checks, time-history figure."""
    channels = [plan.loaded.vehicle.channel(name) for name in plan.loaded.channels]
    labels = {c.name: c.label or c.name for c in channels}
    reference = plan.loaded.study.reference
    paper = read_reference(plan.loaded.reference_path) if reference else None
    sections = {
        "main_case": plan.main_case,
        "reference": reference,
        "table": None,
        "agreement": None,
        "figure": None,
        "accuracy_checks": accuracy_checks(plan, results.extremes, labels),
    }
    if not results.completed(plan.main_case):
        return sections
    ours = paper_layout(results.extremes, plan.main_case, plan.loaded.channels)
    caption = (
        f"Table 1. Extreme values per obstacle, case {plan.main_case}{_at_speed(plan)}: "
        "min = largest compression (negative), max = largest rebound (positive)"
        + (f"; {reference.label}: {reference.file}" if reference else "")
        + "."
    )
    headers = {c.name: f"{labels[c.name]} [{c.unit}]" for c in channels}
    label = reference.label if reference else ""
    sections["table"] = Markup(extremes_table_html(ours, paper, headers, label, caption))
    sections["agreement"] = agreement(ours, paper) if reference else None
    sections["figure"] = Markup(
        svg_text(time_histories(results.histories(plan.main_case), channels, plan.windows, f"case {plan.main_case}"))
    )
    return sections


def sensitivity_report_sections(plan: StudyPlan, results: Results) -> dict:
    """A sensitivity study: the baseline's sections, then the sensitivities (results/<study>/sensitivity.csv)."""
    table = pd.read_csv(results.directory / "sensitivity.csv", keep_default_na=True)
    table["note"] = table["note"].fillna("")
    return {**baseline_sections(plan, results), "sensitivity": sensitivity_sections(plan, table, inline_svg)}


def inline_svg(figure) -> Markup:
    """A matplotlib figure as SVG markup for a template."""
    return Markup(svg_text(figure))


def _common_sections(plan: StudyPlan, results: Results) -> dict:
    """What every kind's report shows besides its own sections: the reference, the main case, the checks."""
    labels = {name: plan.loaded.vehicle.channel(name).label or name for name in plan.loaded.channels}
    return {
        "reference": plan.loaded.study.reference,
        "main_case": plan.main_case,
        "accuracy_checks": accuracy_checks(plan, results.extremes, labels),
    }


def variants_report_sections(plan: StudyPlan, results: Results) -> dict:
    """A variants study: its Tab. 1, agreement, findings, lift-off (results/<study>/comparison.csv), checks."""
    table = pd.read_csv(results.directory / "comparison.csv")
    return {
        **_common_sections(plan, results),
        "variants": variants_sections(plan, table, results.records, results.histories, inline_svg),
    }


def critical_damping_report_sections(plan: StudyPlan, results: Results) -> dict:
    """A critical-damping study: Table 2 (results/<study>/critical_damping.csv), checks, free decays."""
    table = pd.read_csv(results.directory / "critical_damping.csv")
    reference = plan.loaded.reference_path
    settings = plan.loaded.study.critical_damping
    return {
        **_common_sections(plan, results),
        "critical": {
            "settings": settings,
            "total_kNs_per_m": total_damping(plan.loaded.vehicle_for(settings.loadings[0]), settings.damping_group)
            / 1e3,
            "rows": table2_rows(table, pd.read_csv(reference, comment="#") if reference else None),
            "figure": inline_svg(oscillograms(plan, results.histories, results.completed)),
        },
    }


def sweep_report_sections(plan: StudyPlan, results: Results) -> dict:
    """A sweep: its grid tables and heat maps (results/<study>/sweep.csv), the rational range, checks."""
    table = pd.read_csv(results.directory / "sweep.csv")
    return {
        **_common_sections(plan, results),
        "sweep": sweep_sections(plan, table, inline_svg),
    }


def identification_report_sections(plan: StudyPlan, results: Results) -> dict:
    """An identification study: estimates, correlations, residuals, history (results/<study>/identification*)."""
    return {
        "reference": plan.loaded.study.reference,
        "identification": identification_sections(plan, results.directory, inline_svg),
    }


SECTIONS = {
    "baseline": baseline_sections,
    "sensitivity": sensitivity_report_sections,
    "variants": variants_report_sections,
    "critical_damping": critical_damping_report_sections,
    "sweep": sweep_report_sections,
    "identification": identification_report_sections,
}


def environment() -> Environment:
    """The one jinja2 environment of all reports (autoescaped, undefined names are errors)."""
    return Environment(
        loader=FileSystemLoader(REPORTS / "templates"),
        autoescape=True,
        undefined=StrictUndefined,
        trim_blocks=True,
        lstrip_blocks=True,
        keep_trailing_newline=True,
    )


def stylesheet() -> Markup:
    """reports/css/report.css, to inline in a document (screen and print rules)."""
    return Markup((REPORTS / "css" / "report.css").read_text(encoding="utf-8"))


def report_html(plan: StudyPlan, results: Results, rendered_by: str) -> str:
    """The report of `plan` as one self-contained HTML document; `rendered_by` is the command rendering it."""
    study = plan.loaded.study
    cases = case_status(plan, results.records)
    return (
        environment()
        .get_template(f"{study.kind}.html.j2")
        .render(
            css=stylesheet(),
            study=study,
            study_name=plan.name,
            run=what_was_run(plan, results),
            cases=cases,
            unfinished=[row for row in cases if row["status"] != "complete"],
            provenance=provenance(plan, results.records, rendered_by),
            **SECTIONS[study.kind](plan, results),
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
