"""The simulate job: one case of a study run and its histories and record written, or its failure recorded.

Shared by the `simulate` command and the warm workers (vdstudy.workers), which keep the plans they have read.
"""

from __future__ import annotations

import sys
import traceback
from pathlib import Path

_plans: dict[str, tuple[tuple, object]] = {}  # study path → (file stamps, plan), for a process that runs many jobs


def simulate_files(study: str, case: str, parquet: str, record: str) -> None:
    """Run one case of a study and write its histories and record, or its failure, as the `simulate` command."""
    import pandas as pd

    from vdstudy.simulate import run_case, write_case

    plan = _plan(study)
    try:
        histories, result = run_case(plan, plan.case(case))
    except (ArithmeticError, RuntimeError) as exc:
        # A numerical failure is a result too: recorded as failed with its reason, never as valid data. Drake's
        # errors, StaticEquilibriumError and IntegrationError (NaN or infinite state) are RuntimeErrors.
        traceback.print_exc()
        result = {"study": plan.name, "case": {"name": case}, "status": "failed", "reason": str(exc)}
        histories = pd.DataFrame({"time_s": []})
        print(f"case {case} of {plan.name} FAILED: {exc}", file=sys.stderr)
    if result["status"] == "implausible":
        print(f"case {case} of {plan.name} is IMPLAUSIBLE: {result['reason']}", file=sys.stderr)
    write_case(histories, result, Path(parquet), Path(record))


def _stamps(paths) -> tuple:
    return tuple((str(p), p.stat().st_mtime_ns, p.stat().st_size) for p in paths)


def _plan(study: str):
    """The plan of `study`, read again only when one of its files changed."""
    from vdstudy.plan import make_plan

    cached = _plans.get(study)
    if cached is not None:
        stamps, plan = cached
        try:
            if _stamps(plan.loaded.input_files()) == stamps:
                return plan
        except OSError:
            pass  # a file went away: read the study again, which reports it
    plan = make_plan(study)
    _plans[study] = (_stamps(plan.loaded.input_files()), plan)
    return plan
