"""Warm worker processes for the simulate jobs of one Snakemake run.

A fresh `python -m vdstudy simulate` process spends about a second importing pydrake, pandas, pint and scipy
and reading the study before its case starts, longer than many cases simulate. Under the local profile the
rules' `run:` blocks execute in threads of the Snakemake process (`force-use-threads`), so a simulate job hands
its case to a pool of worker processes started once per run, one per core: each worker imports once, keeps the
plans it has read while their files are unchanged, and exits when the process that started it is gone. A job's
inputs, outputs, log, fingerprint and rerun behaviour are those of the process it replaces; a worker that dies
fails its job as a crashed process did, and the next job starts a new pool.
"""

from __future__ import annotations

import multiprocessing
import os
import sys
import threading
import time
import traceback
from concurrent.futures import ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from contextlib import redirect_stderr
from pathlib import Path

TASKS_PER_WORKER = 500  # a worker is replaced after this many cases, so nothing it accumulates grows unbounded
OWNER_CHECK_S = 1.0  # [s] how often a worker checks that the process that started it is alive
JOB_WALL_TIME = "job wall time [s]: "  # the last line of a simulate job's log

_lock = threading.Lock()
_pool: ProcessPoolExecutor | None = None
_plans: dict[str, tuple[tuple, object]] = {}  # in a worker: study path → (file stamps, plan)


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


def _job(study: str, case: str, parquet: str, record: str, log: str) -> None:
    """A simulate job inside a worker: its error output goes to the job's log, as the command's did."""
    with open(log, "w") as stream, redirect_stderr(stream):
        simulate_files(study, case, parquet, record)


def _watch_owner(owner: int) -> None:
    """In a worker: exit as soon as the process that started it is gone (a SIGKILLed Snakemake leaves no idle
    workers behind); then import what every case needs, before the first job."""

    def watch():
        while os.getppid() == owner:
            time.sleep(OWNER_CHECK_S)
        os._exit(1)  # a case in progress leaves nothing: its files are written atomically

    threading.Thread(target=watch, daemon=True).start()
    import vdstudy.simulate  # noqa: F401


def _executor(workers: int) -> ProcessPoolExecutor:
    global _pool
    with _lock:
        if _pool is None:
            os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # one core per worker, as one job per core
            _pool = ProcessPoolExecutor(
                workers,
                mp_context=multiprocessing.get_context("spawn"),  # fresh interpreters: the parent runs threads
                initializer=_watch_owner,
                initargs=(os.getpid(),),
                max_tasks_per_child=TASKS_PER_WORKER,
            )
        return _pool


def simulate_in_worker(workers: int, study: str, case: str, parquet: str, record: str, log: str) -> None:
    """Run a simulate job in the run's pool of `workers` processes and wait for it, then add its wall time to its
    log (`job_wall_time`); raise if its worker died while it ran (a pool found broken before, by a worker that died
    idle, is started again)."""
    start = time.perf_counter()
    for _ in range(2):
        pool = _executor(workers)
        try:
            future = pool.submit(_job, study, case, parquet, record, log)
        except BrokenProcessPool:
            _discard(pool)
            continue
        try:
            future.result()
            with open(log, "a") as stream:
                stream.write(f"{JOB_WALL_TIME}{time.perf_counter() - start:.4f}\n")
            return
        except BrokenProcessPool as exc:
            _discard(pool)
            raise RuntimeError(f"the worker process running case {case} of {study} died (see {log})") from exc
    raise RuntimeError(f"no worker process could start for case {case} of {study}")


def job_wall_time(log: Path) -> float:
    """Wall time [s] of the simulate job whose log is `log`: from handing its case to a worker to having its
    files, as seen by the thread of Snakemake that runs the job."""
    last = log.read_text().rstrip().rsplit("\n", 1)[-1]
    if not last.startswith(JOB_WALL_TIME):
        raise ValueError(f"{log}: no job wall time on its last line")
    return float(last.removeprefix(JOB_WALL_TIME))


def _discard(pool: ProcessPoolExecutor) -> None:
    global _pool
    with _lock:
        if _pool is pool:
            _pool = None
