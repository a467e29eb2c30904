"""A 5,000-case study on 2 cores: plan, DAG, run, SIGKILL and resume, aggregation, report; figures merged into
bench/results.json (issue 14).

The study is a synthetic sweep of the quarter car (tests' vehicle): 50 suspension damping rates × 100 speeds on a
40 m random road, so each case simulates about 1-7 s of a 2-DOF model and the figures measure the pipeline, not
the physics. Figures: `make_plan` time; Snakemake's dry run (parse + DAG of every job); the run, killed with
SIGKILL after `--kill-after` s, unlocked and resumed to the end (total wall, cases done before the kill, Σ
simulate job times); peak memory of the Snakemake process; the extremes and analysis jobs and the report,
each timed in the resumed run's benchmarks; a final no-op rerun.
"""

from __future__ import annotations

import argparse
import json
import os
import signal
import subprocess
import tempfile
import threading
import time
from pathlib import Path

import numpy as np
import psutil
from run import ROOT, SNAKEMAKE, merge_figures  # bench/run.py: the workflow with the local profile

from vdstudy.workers import job_wall_time

CORES = 2
STUDY = """name: large_sweep
title: Quarter car, 5,000 cases
kind: sweep
vehicle: {vehicle}
excitation: {{kind: random_track, psd: iso8608, profile_class: C, seed: 5, length: 40 m, fade_in: 10 m}}
channels: [tire_force, suspension_deflection]
solver: {{integrator: runge_kutta3, accuracy: 1.0e-3, max_step: 5 ms, output_step: 5 ms}}
verify_accuracy: false
verify_kinematics: false
metrics:
  - {{name: kdv, kind: dynamic_coefficient, channels: [tire_force]}}
sweep:
  axes:
    - {{kind: damping_rate, label: c, group: suspension_damping, unit: kN s/m, values: [{rates}]}}
    - {{kind: speed, label: speed, unit: km/h, values: [{speeds}]}}
  rational: kdv
"""


def write_study(folder: Path, rates: int, speeds: int) -> Path:
    path = folder / "large_sweep.yaml"
    path.write_text(
        STUDY.format(
            vehicle=ROOT / "vehicles/quarter_car.yaml",
            rates=", ".join(f"{c:.3f} kN s/m" for c in np.linspace(0.5, 3.0, rates)),
            speeds=", ".join(f"{v:.1f} km/h" for v in np.linspace(20.0, 120.0, speeds)),
        )
    )
    return path


def snakemake(study: Path, *extra: str) -> list[str]:
    return [*SNAKEMAKE, "--cores", str(CORES), "--config", f"studies={study}", "--quiet", *extra]


class PeakMemory:
    """Largest resident set [MB] of one process, sampled every 0.2 s while it runs."""

    def __init__(self, process: subprocess.Popen):
        self.peak = 0.0
        self._process = psutil.Process(process.pid)
        self._thread = threading.Thread(target=self._watch, daemon=True)
        self._thread.start()

    def _watch(self):
        try:
            while self._process.is_running() and self._process.status() != psutil.STATUS_ZOMBIE:
                self.peak = max(self.peak, self._process.memory_info().rss / 2**20)
                time.sleep(0.2)
        except psutil.NoSuchProcess:
            pass


def timed(command: list[str], folder: Path, kill_after: float | None = None) -> tuple[float, float, bool]:
    """(wall [s], Snakemake's peak memory [MB], killed) of a Snakemake run, SIGKILLed after `kill_after` s."""
    start = time.perf_counter()
    process = subprocess.Popen(command, cwd=folder, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    memory = PeakMemory(process)
    try:
        process.wait(timeout=kill_after)
        killed = False
    except subprocess.TimeoutExpired:
        process.send_signal(signal.SIGKILL)
        process.wait()
        killed = True
    return time.perf_counter() - start, memory.peak, killed


def job_times(folder: Path, rule: str) -> list[float]:
    """Wall times [s] of the rule's jobs, from the last line of their logs (vdstudy.workers)."""
    return [job_wall_time(log) for log in (folder / "logs" / rule).rglob("*.log")]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--out", default=str(ROOT / "bench/results.json"))
    parser.add_argument("--rates", type=int, default=50)
    parser.add_argument("--speeds", type=int, default=100)
    parser.add_argument("--kill-after", type=float, default=120.0, help="SIGKILL the first run after this many s")
    args = parser.parse_args()
    from vdstudy.plan import make_plan

    with tempfile.TemporaryDirectory() as name:
        folder = Path(name)
        study = write_study(folder, args.rates, args.speeds)
        start = time.perf_counter()
        cases = len(make_plan(study).cases)
        plan_s = time.perf_counter() - start
        dry_s, dry_memory, _ = timed(snakemake(study, "--dry-run"), folder)
        first_s, first_memory, killed = timed(snakemake(study), folder, kill_after=args.kill_after)
        records = list((folder / "results/large_sweep/cases").glob("*.json"))
        done_at_kill = sum(1 for r in records if json.loads(r.read_text())["status"] != "failed")
        unlock_s, _, _ = timed(snakemake(study, "--unlock"), folder)  # a killed run leaves its lock (README)
        resumed_s, resumed_memory, _ = timed(snakemake(study), folder)
        noop_s, _, _ = timed(snakemake(study), folder)
        statuses = [json.loads(r.read_text())["status"] for r in (folder / "results/large_sweep/cases").glob("*.json")]
        simulate = job_times(folder, "simulate")
        figures = {
            "large_study_cases": cases,
            "large_study_plan_s": plan_s,
            "large_study_dag_dry_run_s": dry_s,
            "large_study_first_run_s": first_s,
            "large_study_killed": killed,
            "large_study_cases_done_at_kill": done_at_kill,
            "large_study_unlock_s": unlock_s,
            "large_study_resumed_run_s": resumed_s,
            "large_study_total_wall_s": first_s + unlock_s + resumed_s,
            "large_study_complete_cases": statuses.count("complete"),
            "large_study_sum_of_simulate_job_times_s": sum(simulate),
            "large_study_mean_simulate_job_s": float(np.mean(simulate)) if simulate else None,
            "large_study_snakemake_peak_memory_mb": max(dry_memory, first_memory, resumed_memory),
            "large_study_extremes_job_s": sum(job_times(folder, "extremes")),
            "large_study_analyse_job_s": sum(job_times(folder, "analyse")),
            "large_study_report_job_s": sum(job_times(folder, "report")),
            "large_study_noop_rerun_s": noop_s,
            "large_study_cpu_count": os.cpu_count(),
        }
    merge_figures(Path(args.out), figures)


if __name__ == "__main__":
    main()
