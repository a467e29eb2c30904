"""Warm worker processes for the jobs of one Snakemake run.

A fresh `python -m vdstudy ...` process spends one to three seconds importing pydrake, pandas, pint, scipy,
matplotlib and WeasyPrint and reading the study before its work starts: longer than many cases simulate and than
most studies' tables take. Under the local profile the rules' `run:` blocks execute in threads of the Snakemake
process (`force-use-threads`), so a simulate job hands its case, and an extremes, analyse or report job its
command line, to a pool of worker processes started once per run, one per core: each worker imports once, keeps
the plans it has read while their files are unchanged, and exits when the process that started it is gone. A
job's inputs, outputs, log, fingerprint and rerun behaviour are those of the process it replaces (the job's error
output, Python's and the C libraries' alike, goes to its log); a worker that dies breaks the pool, which fails
every job running in it as crashed processes would, and the next job starts a new pool.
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
from contextlib import contextmanager, redirect_stderr
from pathlib import Path

TASKS_PER_WORKER = 500  # a worker is replaced after this many jobs, so nothing it accumulates grows unbounded
OWNER_CHECK_S = 1.0  # [s] how often a worker checks that the process that started it is alive
JOB_WALL_TIME = "job wall time [s]: "  # the last line of a job's log

_lock = threading.Lock()
_pool: ProcessPoolExecutor | None = None


@contextmanager
def _stderr_to(log: str):
    """Python's and the C libraries' error output (file descriptor 2) go to the file `log` meanwhile."""
    sys.stderr.flush()
    saved = os.dup(2)
    try:
        with open(log, "w", buffering=1) as stream:  # line by line, in order with what C writes to the file
            os.dup2(stream.fileno(), 2)
            with redirect_stderr(stream):
                yield
            sys.stderr.flush()
    finally:
        os.dup2(saved, 2)
        os.close(saved)


def _job(study: str, case: str, parquet: str, record: str, log: str) -> None:
    """A simulate job inside a worker: its error output goes to the job's log, as the command's did."""
    from vdstudy.case_job import simulate_files

    with _stderr_to(log):
        simulate_files(study, case, parquet, record)


def _command(argv: list[str], log: str) -> int:
    """`python -m vdstudy <argv>` inside a worker: its exit status, its error output (and the traceback of an
    error it did not expect, status 1) in the job's log."""
    from vdstudy.cli import main

    with _stderr_to(log):
        try:
            return main(argv)
        except SystemExit as exc:  # argparse's own exit on a bad argument: its status, its message in the log
            return exc.code if isinstance(exc.code, int) else 1
        except Exception:
            traceback.print_exc()
            return 1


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


def _in_pool(workers: int, what: str, log: str, function, *args):
    """`function(*args)` in the run's pool of `workers` processes, waited for; then its wall time is added to the
    job's `log` (`job_wall_time`). Raise if its worker died while it ran (a pool found broken before, by a worker
    that died idle, is started again)."""
    start = time.perf_counter()
    for _ in range(2):
        pool = _executor(workers)
        try:
            future = pool.submit(function, *args)
        except BrokenProcessPool:
            _discard(pool)
            continue
        try:
            result = future.result()
        except BrokenProcessPool as exc:
            _discard(pool)
            raise RuntimeError(f"the worker process running {what} died (see {log})") from exc
        with open(log, "a") as stream:
            stream.write(f"{JOB_WALL_TIME}{time.perf_counter() - start:.4f}\n")
        return result
    raise RuntimeError(f"no worker process could start for {what}")


def simulate_in_worker(workers: int, study: str, case: str, parquet: str, record: str, log: str) -> None:
    """Run a simulate job (case `case` of the study file `study`) in the run's worker pool."""
    _in_pool(workers, f"case {case} of {study}", log, _job, study, case, parquet, record, log)


def command_in_worker(workers: int, argv: list[str], log: str) -> None:
    """Run `python -m vdstudy <argv>` (extremes, analyse, report) in the run's worker pool; raise, naming
    the log, if it exits with a status other than 0, as a failed shell command fails its job."""
    status = _in_pool(workers, f"vdstudy {argv[0]}", log, _command, list(argv), log)
    if status != 0:
        raise RuntimeError(f"vdstudy {' '.join(argv)} exited with status {status} (see {log})")


def job_wall_time(log: Path) -> float:
    """Wall time [s] of the job whose log is `log`: from handing its work to a worker to having its files, as
    seen by the thread of Snakemake that runs the job."""
    last = log.read_text().rstrip().rsplit("\n", 1)[-1]
    if not last.startswith(JOB_WALL_TIME):
        raise ValueError(f"{log}: no job wall time on its last line")
    return float(last.removeprefix(JOB_WALL_TIME))


def _discard(pool: ProcessPoolExecutor) -> None:
    global _pool
    with _lock:
        if _pool is pool:
            _pool = None
