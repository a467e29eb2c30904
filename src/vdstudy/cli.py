"""Command line used by the Snakemake rules: `python -m vdstudy <command> ...`."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from vdstudy.schema.errors import InputError


def _simulate(args) -> int:
    from vdstudy.case_job import simulate_files

    simulate_files(args.study, args.case, args.parquet, args.record)
    return 0


def _extremes(args) -> int:
    from vdstudy.files import atomic_write
    from vdstudy.metrics.table import study_tables
    from vdstudy.plan import make_plan

    plan = make_plan(args.study)
    cases = Path(args.results) / "cases"
    pairs = [(cases / f"{c.name}.parquet", cases / f"{c.name}.json") for c in plan.cases]
    complete = [(p, r) for p, r in pairs if json.loads(r.read_text())["status"] == "complete"]
    table, metrics = study_tables(complete, plan.loaded.study.metrics)
    atomic_write(Path(args.out), lambda p: table.to_csv(p, index=False, float_format="%.4f"))
    if args.metrics:
        atomic_write(Path(args.metrics), lambda p: metrics.to_csv(p, index=False))
    return 0


def _analyse(args) -> int:
    from vdstudy.files import atomic_write
    from vdstudy.plan import make_plan
    from vdstudy.registry import resolve, study_kind

    plan = make_plan(args.study)
    results = Path(args.results)
    for filename, analysis in study_kind(plan.loaded.study.kind).analyses.items():
        if args.only and Path(filename).stem != args.only:
            continue
        table = resolve(analysis)(plan, results)
        atomic_write(results / filename, lambda p, table=table: table.to_csv(p, index=False, float_format="%.6g"))
    return 0


def _drive(args) -> int:
    from vdstudy.loading import load_study
    from vdstudy.registry import resolve, study_kind

    kind = study_kind(load_study(args.study).study.kind)
    if kind.driver is None:
        print(
            f"error: {args.study}: kind {kind.name} has no driver job; its cases run as simulate jobs", file=sys.stderr
        )
        return 2
    resolve(kind.driver.run)(Path(args.study), Path(args.results), args.workers)  # a failure is recorded as a result
    return 0


def _report(args) -> int:
    from vdstudy.report.render import render_report

    optional = {"pdf_path": args.pdf and Path(args.pdf), "summary_path": args.summary and Path(args.summary)}
    render_report(Path(args.study), Path(args.results), Path(args.out), **optional)
    return 0


def _index(args) -> int:
    from vdstudy.report.index import render_index

    render_index(Path(args.results), Path(args.out), args.studies)
    return 0


def _check(args) -> int:
    from vdstudy.plan import make_plan

    for path in args.studies:
        plan = make_plan(path)
        durations = [case.duration for case in plan.cases]
        print(f"{path}: study {plan.name!r}, {len(plan.cases)} cases, {sum(durations):.1f} s simulated in all")
    return 0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="vdstudy", description=__doc__)
    commands = parser.add_subparsers(dest="command", required=True)
    simulate = commands.add_parser("simulate", help="run one case of a study")
    simulate.add_argument("--study", required=True)
    simulate.add_argument("--case", required=True)
    simulate.add_argument("--parquet", required=True)
    simulate.add_argument("--record", required=True)
    simulate.set_defaults(run=_simulate)
    study_commands = {}
    analyse = commands.add_parser("analyse", help="the study kind's analysis of extremes.csv (e.g. sensitivity.csv)")
    analyse.add_argument("--study", required=True)
    analyse.add_argument("--results", required=True)
    analyse.add_argument("--only", help="one of the kind's result files, by name without '.csv' (default: all)")
    analyse.set_defaults(run=_analyse)
    drive = commands.add_parser(
        "drive", help="run a study whose kind decides its cases while it runs (e.g. fit an identification)"
    )
    drive.add_argument("--study", required=True)
    drive.add_argument("--results", required=True)
    drive.add_argument("--workers", type=int, default=1, help="simulations run in parallel")
    drive.set_defaults(run=_drive)
    for name, run, help_text in (
        ("extremes", _extremes, "tabulate the extremes (and metrics) of every complete case"),
        ("report", _report, "render the study's HTML report (and its PDF and summary)"),
    ):
        command = study_commands[name] = commands.add_parser(name, help=help_text)
        command.add_argument("--study", required=True)
        command.add_argument("--results", required=True)
        command.add_argument("--out", required=True)
        command.set_defaults(run=run)
    study_commands["extremes"].add_argument("--metrics", help="also write every case's metrics (metrics.csv) here")
    study_commands["report"].add_argument("--pdf", help="also write the report as PDF here")
    study_commands["report"].add_argument("--summary", help="also write the study's summary.json (for the index)")
    index = commands.add_parser("index", help="write the index of the studies' reports")
    index.add_argument("--results", required=True, help="the folder holding one folder per study")
    index.add_argument("--out", required=True)
    index.add_argument("studies", nargs="*", help="study names (default: every study folder with a summary.json)")
    index.set_defaults(run=_index)
    check = commands.add_parser("check", help="validate study files (and their vehicles) and list their cases")
    check.add_argument("studies", nargs="+")
    check.set_defaults(run=_check)
    args = parser.parse_args(argv)
    try:
        return args.run(args)
    except InputError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
