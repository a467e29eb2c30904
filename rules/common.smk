# Study discovery and case expansion at parse time; an invalid study stops the run before any job starts.
import sys
from pathlib import Path

from vdstudy.plan import make_plan
from vdstudy.registry import registry, study_kind
from vdstudy.schema.errors import InputError
from vdstudy.workers import command_in_worker, simulate_in_worker

PYTHON = sys.executable


def study_paths():
    given = config.get("studies")
    if given is None:
        return sorted(Path("studies").glob("*.yaml"))
    if isinstance(given, str):
        given = given.replace(",", " ").split()
    return [Path(p) for p in given]


def stop(message):
    """End the run before any job with the tool's message alone (no traceback of the workflow files)."""
    print(f"error: {message}", file=sys.stderr)
    sys.exit(2)


def load_plans():
    plans = {}
    for path in study_paths():
        try:
            plan = make_plan(path)
        except InputError as exc:
            stop(exc)
        if plan.name in plans:
            stop(
                f"{path}: study name {plan.name!r} is also used by {plans[plan.name].loaded.path}"
            )
        plans[plan.name] = plan
    return plans


PLANS = load_plans()


wildcard_constraints:
    study="|".join(PLANS) or "no_study",
    case="[A-Za-z0-9_.+-]+",


def get_study_file(wildcards):
    return str(PLANS[wildcards.study].loaded.path)


def get_study_inputs(wildcards):
    return [str(p) for p in PLANS[wildcards.study].loaded.input_files()]


# A case depends on its fingerprint (params: the case, and the content of the vehicle files), not on any file's
# mtime: an edit of the study or vehicle reruns only the cases it changes.
def get_case_fingerprint(wildcards):
    plan = PLANS[wildcards.study]
    return plan.fingerprint(plan.case(wildcards.case))


def get_case_records(wildcards):
    plan = PLANS[wildcards.study]
    return [f"results/{plan.name}/cases/{c.name}.json" for c in plan.cases]


def get_case_histories(wildcards):
    plan = PLANS[wildcards.study]
    return [f"results/{plan.name}/cases/{c.name}.parquet" for c in plan.cases]


def kind_of(plan):
    return study_kind(plan.loaded.study.kind)


ANALYSIS_NAMES = sorted(
    {Path(f).stem for kind in registry().values() for f in kind.analyses}
)
# The kinds whose cases are decided while they run: one job per study (rules/drive.smk), by job name.
DRIVERS = {kind.driver.job: kind for kind in registry().values() if kind.driver}


def get_analysis_outputs(wildcards):
    plan = PLANS[wildcards.study]
    return [f"results/{plan.name}/{f}" for f in kind_of(plan).result_files]


# A study whose kind drives its own cases has no planned cases, hence no extremes and metrics tables.
def get_extremes(wildcards):
    plan = PLANS[wildcards.study]
    tables = ("extremes.csv", "metrics.csv")
    return [] if kind_of(plan).driver else [f"results/{plan.name}/{t}" for t in tables]


def studies_driven_by(kind):
    return "|".join(n for n, p in PLANS.items() if kind_of(p) is kind) or "no_study"
