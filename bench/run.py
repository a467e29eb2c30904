"""Benchmarks of the trolleybus baseline case; writes a JSON file (default bench/results.json).

Figures: real-time factor of the whole case (model build + static equilibrium + simulation + channels) in
process and as a fresh `python -m vdstudy simulate` process (imports included); the cost of one derivative
evaluation of the full diagram divided by the plant alone; peak memory of one case process; the pipeline's
per-job overhead (simulate job wall time minus the case's own wall time in process, on the small sensitivity study
of tests/fixtures, one job at a time: the first job starts the pool of warm workers, vdstudy.workers) and the
import time a fresh process pays; the time of a no-op rerun of every default
study (results/ is brought up to date first, as by `make run`, which takes long the first time).
"""

from __future__ import annotations

import argparse
import json
import platform
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from vdstudy.workers import job_wall_time

ROOT = Path(__file__).resolve().parents[1]
STUDY = ROOT / "studies/trolleybus_10kmh_baseline.yaml"
SMALL_STUDY = ROOT / "tests/fixtures/quarter_car_sensitivity.yaml"
SNAKEMAKE = [
    sys.executable,
    "-m",
    "snakemake",
    "--snakefile",
    str(ROOT / "Snakefile"),
    "--profile",
    str(ROOT / "profiles/local"),
]


def merge_figures(path: Path, figures: dict) -> None:
    """Add `figures` to the JSON file `path`, which the other benchmarks write theirs to as well; print them."""
    results = json.loads(path.read_text()) if path.is_file() else {}
    path.write_text(json.dumps({**results, **figures}, indent=2, sort_keys=True) + "\n")
    print(json.dumps(figures, indent=2, sort_keys=True))


def best_of(function, repeats: int) -> float:
    """Smallest wall time [s] of `repeats` calls."""
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return min(times)


def timed_evaluations(system, context, state, times: np.ndarray):
    """A function returning the mean wall time [s] of one derivative evaluation of `system` at `state`, `times`."""

    def run() -> float:
        start = time.perf_counter()
        for t in times:
            context.SetTime(t)
            context.SetContinuousState(state)
            system.EvalTimeDerivatives(context)
        return (time.perf_counter() - start) / times.size

    return run


def derivative_costs(plan, evaluations: int = 300, rounds: int = 40) -> dict:
    """Cost of one derivative evaluation [µs]: the full diagram and the plant alone (zero applied force), each
    the fastest of `rounds` interleaved runs, so that a busy machine slows both alike."""
    from vdstudy.excitations import road_of
    from vdstudy.model.statics import solve_static_equilibrium
    from vdstudy.model.system import build_system

    case = plan.resolved(plan.cases[0])
    times = np.linspace(0.0, case.duration, evaluations)  # over the whole run: obstacles count as in a case
    figures = {}
    for kinematics in ("linearized", "exact"):
        system = build_system(plan.loaded.vehicle, road_of(plan.loaded.study.excitation), case.speed, kinematics)
        x = system.rest_state(solve_static_equilibrium(system).q)  # with the internal states
        plant_context = system.plant.CreateDefaultContext()
        system.plant.get_applied_generalized_force_input_port().FixValue(plant_context, np.zeros(system.nq))
        runs = {
            "full": timed_evaluations(system.diagram, system.diagram.CreateDefaultContext(), x, times),
            "plant": timed_evaluations(system.plant, plant_context, x[: 2 * system.nq], times),
        }
        best = dict.fromkeys(runs, np.inf)
        for _ in range(rounds):
            for name in runs:
                best[name] = min(best[name], runs[name]())
        label = "" if kinematics == "linearized" else "_exact"
        figures |= {
            f"derivative_evaluation_full_diagram{label}_us": best["full"] * 1e6,
            f"derivative_evaluation_plant_only{label}_us": best["plant"] * 1e6,
            f"force_system_overhead_ratio{label}": best["full"] / best["plant"],
        }
    figures["exact_over_linearized_derivative"] = (
        figures["derivative_evaluation_full_diagram_exact_us"] / figures["derivative_evaluation_full_diagram_us"]
    )
    return figures


def case_in_process(plan) -> dict:
    from vdstudy.simulate import run_case

    case = plan.cases[0]
    wall = best_of(lambda: run_case(plan, case), 3)
    _, record = run_case(plan, case)
    return {
        "case_wall_in_process_s": wall,
        "real_time_factor_in_process": plan.duration / wall,
        "steps": record["statistics"]["steps"],
        "derivative_evaluations": record["statistics"]["derivative_evaluations"],
    }


def case_as_process(plan) -> dict:
    with tempfile.TemporaryDirectory() as folder:
        command = [
            sys.executable,
            "-m",
            "vdstudy",
            "simulate",
            "--study",
            str(STUDY),
            "--case",
            plan.cases[0].name,
            "--parquet",
            f"{folder}/case.parquet",
            "--record",
            f"{folder}/case.json",
        ]
        start = time.perf_counter()
        subprocess.run(command, check=True, cwd=ROOT)
        wall = time.perf_counter() - start
    peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024
    return {
        "case_wall_process_s": wall,
        "real_time_factor_process": plan.duration / wall,
        "peak_memory_case_mb": peak,
    }


def _wall(command: list[str], cwd: Path = ROOT) -> float:
    start = time.perf_counter()
    subprocess.run(command, check=True, cwd=cwd, capture_output=True)
    return time.perf_counter() - start


def job_overhead() -> dict:
    """Simulate jobs of the small study, one at a time: job wall time (the last line of its log) − the case's own
    wall time in process (model, statics, simulation, channels: `case_wall_s` of its record)."""
    with tempfile.TemporaryDirectory() as folder:
        study = Path(folder) / "study.yaml"
        study.write_text(SMALL_STUDY.read_text().replace("../../vehicles/", f"{ROOT}/vehicles/"))
        subprocess.run(
            [*SNAKEMAKE, "--cores", "1", "--config", f"studies={study}"], check=True, cwd=folder, capture_output=True
        )
        overheads = []
        for log in Path(folder).glob("logs/simulate/*/*.log"):
            record = json.loads(Path(folder, "results", log.parent.name, "cases", f"{log.stem}.json").read_text())
            overheads.append(job_wall_time(log) - record["statistics"]["case_wall_s"])
    imports = best_of(lambda: _wall([sys.executable, "-c", "import vdstudy.cli, vdstudy.simulate"]), 3)
    bare = best_of(lambda: _wall([sys.executable, "-c", "pass"]), 3)
    return {
        "job_overhead_mean_s": float(np.mean(overheads)),
        "job_overhead_median_s": float(np.median(overheads)),  # a warm worker's; the first job starts the pool
        "job_overhead_max_s": float(np.max(overheads)),
        "job_overhead_jobs": len(overheads),
        "job_imports_s": imports - bare,
        "python_start_s": bare,
    }


def noop_rerun() -> dict:
    """Wall time [s] of rerunning every default study when all is up to date: as `make run` twice, in the project."""
    command = [*SNAKEMAKE, "--cores", "2"]
    subprocess.run(command, check=True, cwd=ROOT, capture_output=True)  # brings results/ up to date, if needed
    return {"noop_rerun_default_studies_s": best_of(lambda: _wall(command), 3)}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--out", default=str(ROOT / "bench/results.json"))
    args = parser.parse_args()
    from vdstudy.plan import make_plan

    plan = make_plan(STUDY)
    results = {
        "study": plan.name,
        "simulated_s": plan.duration,
        "machine": {"python": platform.python_version(), "processor": platform.machine(), "cores_used": 1},
        **case_as_process(plan),
        **case_in_process(plan),
        **derivative_costs(plan),
        **job_overhead(),
        **noop_rerun(),
    }
    merge_figures(Path(args.out), results)


if __name__ == "__main__":
    main()
