"""The small sensitivity study through a real single-node SLURM cluster gives the local run's results.

The node is this machine (.ci/slurm-node: munged, slurmctld, slurmd, no accounting). The test uses a running node,
or starts one when it can (root, SLURM installed) and stops what it started. Without SLURM it is skipped, except
where VDSTUDY_REQUIRE_SLURM=1 (CI, set by .ci/run): there it fails.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import time

import pytest

from tests.conftest import ROOT
from tests.workflow import csv_results, snakemake, study_folder

pytestmark = pytest.mark.slow  # workflow runs or long simulations (make test-quick skips them)

SLURM_NODE = ROOT / ".ci/slurm-node"
SLURM = [
    "--profile",
    str(ROOT / "profiles/slurm"),
    "--slurm-status-command",
    "squeue",  # no accounting here (docs/cluster.md)
    "--slurm-init-seconds-before-status-checks",
    "2",
    "--slurm-keep-successful-logs",
]


def _node_idle() -> bool:
    result = subprocess.run(
        ["sinfo", "--noheader", "--responding", "--states=idle,mixed", "-o", "%n"],
        capture_output=True,
        text=True,
        timeout=30,
    )
    return result.returncode == 0 and bool(result.stdout.strip())


def _unavailable(reason: str):
    if os.environ.get("VDSTUDY_REQUIRE_SLURM") == "1":
        pytest.fail(f"SLURM is required here (VDSTUDY_REQUIRE_SLURM=1) but {reason}")
    pytest.skip(reason)


@pytest.fixture(scope="module")
def slurm_node():
    """A responding SLURM node: the running one, or one started here and stopped afterwards."""
    if not shutil.which("sbatch"):
        _unavailable("SLURM is not installed (Debian: slurmctld slurmd slurm-client munge; .ci/slurm-node install)")
    if _node_idle():
        yield
        return
    if os.geteuid() != 0:
        _unavailable("no SLURM node responds and only root can start one (.ci/slurm-node start)")
    started = subprocess.run([str(SLURM_NODE), "start"], capture_output=True, text=True, timeout=300)
    try:
        if started.returncode != 0:
            _unavailable(f"the single-node SLURM did not start: {started.stderr[-2000:]}")
        yield
    finally:
        subprocess.run([str(SLURM_NODE), "stop"], timeout=120)


def test_the_study_on_slurm_gives_the_local_results(slurm_node, local_run, tmp_path):
    folder = study_folder(tmp_path)
    start = time.perf_counter()
    snakemake(folder, *SLURM, timeout=900)
    print(f"\nSLURM run of 7 cases (12 jobs): {time.perf_counter() - start:.0f} s wall time")
    assert csv_results(folder) == csv_results(local_run)
    # every case ran as a SLURM job (one log per job, kept)
    simulate_logs = list((folder / ".snakemake/slurm_logs/rule_simulate").rglob("*.log"))
    assert len(simulate_logs) == 7
