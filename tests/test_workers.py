"""The warm worker pool of the jobs (vdstudy.workers): same files as the command, plans reread when a file
changes, a worker that dies fails its job and not the next one, a command's exit status and error output."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import threading
import time

import pandas as pd
import psutil
import pytest

from tests.conftest import ROOT
from vdstudy import cli, workers


@pytest.fixture
def study(tmp_path):
    vehicle = tmp_path / "quarter_car.yaml"
    vehicle.write_text((ROOT / "vehicles/quarter_car.yaml").read_text())
    text = (ROOT / "tests/fixtures/quarter_car_sensitivity.yaml").read_text()
    path = tmp_path / "study.yaml"
    path.write_text(text.replace("../../vehicles/quarter_car.yaml", str(vehicle)))
    return path, vehicle


def run(study_path, case: str, folder) -> tuple[pd.DataFrame, dict]:
    parquet, record, log = (str(folder / f"{case}.{ext}") for ext in ("parquet", "json", "log"))
    workers.simulate_in_worker(1, str(study_path), case, parquet, record, log)
    return pd.read_parquet(parquet), json.loads((folder / f"{case}.json").read_text())


@pytest.mark.slow
def test_a_worker_writes_what_the_command_writes_and_rereads_a_changed_vehicle(study, tmp_path):
    path, vehicle = study
    histories, record = run(path, "baseline", tmp_path)
    cli.main(
        ["simulate", "--study", str(path), "--case", "baseline", "--parquet", str(tmp_path / "cli.parquet")]
        + ["--record", str(tmp_path / "cli.json")]
    )
    by_command = json.loads((tmp_path / "cli.json").read_text())
    assert pd.read_parquet(tmp_path / "cli.parquet").equals(histories)
    assert {k: v for k, v in record.items() if k != "statistics"} == {
        k: v for k, v in by_command.items() if k != "statistics"
    }
    # the same worker, a heavier sprung mass: the cached plan is not reused
    vehicle.write_text(vehicle.read_text().replace("mass: 250", "mass: 300", 1))
    heavier, again = run(path, "baseline", tmp_path)
    assert again["inputs_hash"] != record["inputs_hash"]
    assert not heavier["suspension_deflection"].equals(histories["suspension_deflection"])


def workers_of(process: psutil.Process) -> list[psutil.Process]:
    return [child for child in process.children() if "spawn_main" in " ".join(child.cmdline())]


def kill_workers() -> None:
    for worker in workers_of(psutil.Process()):
        worker.kill()


@pytest.mark.slow
def test_a_worker_that_dies_fails_its_job_and_the_next_job_runs(study, tmp_path):
    path, _ = study
    long = tmp_path / "long.yaml"  # a 4 min drive: still running when its worker is killed
    long.write_text(path.read_text().replace("run_out: 3 m", "run_out: 2000 m"))
    run(path, "baseline", tmp_path)  # the pool is up
    failure = []

    def job():
        try:
            run(long, "baseline", tmp_path)
        except RuntimeError as exc:
            failure.append(str(exc))

    thread = threading.Thread(target=job)
    thread.start()
    time.sleep(2.0)
    kill_workers()
    thread.join(timeout=120)
    assert failure and "died" in failure[0] and "case baseline of" in failure[0]
    _, record = run(path, "suspension_damping+0.1", tmp_path)
    assert record["status"] == "complete"
    kill_workers()  # idle: the next job starts a new pool and runs
    time.sleep(0.5)
    _, record = run(path, "suspension_damping-0.1", tmp_path)
    assert record["status"] == "complete"


@pytest.mark.slow
def test_the_workers_of_a_killed_run_exit(study, tmp_path):
    path, _ = study
    script = (
        "import sys, time; from vdstudy import workers\n"
        f"workers.simulate_in_worker(2, {str(path)!r}, 'baseline', *[{str(tmp_path)!r} + '/b.' + e for e in "
        "('parquet', 'json', 'log')])\n"
        "print('ready', flush=True); time.sleep(600)\n"
    )
    owner = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True)
    assert owner.stdout.readline().strip() == "ready"
    pool = workers_of(psutil.Process(owner.pid))
    assert pool  # started on demand: one worker for the one job
    owner.send_signal(signal.SIGKILL)  # as a SIGKILLed Snakemake: no atexit, no pool shutdown
    owner.wait()
    gone, alive = psutil.wait_procs(pool, timeout=5 * workers.OWNER_CHECK_S + 5)
    assert not alive, f"workers left behind: {[p.pid for p in alive]}"


def test_a_command_in_a_worker_fails_its_job_with_its_status_and_its_message_in_the_log(tmp_path):
    log = tmp_path / "check.log"
    with pytest.raises(RuntimeError, match=r"vdstudy check .*missing\.yaml exited with status 2 \(see .*check\.log\)"):
        workers.command_in_worker(1, ["check", str(tmp_path / "missing.yaml")], str(log))
    text = log.read_text()
    assert "error:" in text and "missing.yaml" in text
    assert workers.job_wall_time(log) > 0.0


def test_a_command_line_that_argparse_rejects_fails_its_job_and_does_not_escape_the_worker(tmp_path):
    log = tmp_path / "extremes.log"
    with pytest.raises(RuntimeError, match=r"vdstudy extremes --study exited with status 2"):
        workers.command_in_worker(1, ["extremes", "--study"], str(log))  # SystemExit(2) inside the worker
    assert "usage: vdstudy extremes" in log.read_text()


def test_a_jobs_log_takes_the_c_libraries_error_output_too(tmp_path, capfd):
    log = tmp_path / "job.log"
    with workers._stderr_to(str(log)):
        print("from python", file=sys.stderr)
        os.write(2, b"from a C library\n")
    os.write(2, b"after the job\n")
    assert log.read_text() == "from python\nfrom a C library\n"
    assert "after the job" in capfd.readouterr().err
