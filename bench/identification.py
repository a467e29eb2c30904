"""Benchmark of the identification kind, merged into bench/results.json.

The trolleybus rebound identification (studies/trolleybus_43kmh_rear_damper_identification.yaml) fitted with 1,
2 and 3 simulation processes, each from an empty evaluation cache: wall time, simulations and the speed-up of
running the Jacobian columns side by side (2 factors: 2 columns per iteration), and with 3 processes also each
trial point with its columns (speculative; on 2 cores the third process shares a core).
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from pathlib import Path

from run import ROOT, merge_figures  # bench/run.py

STUDY = ROOT / "studies/trolleybus_43kmh_rear_damper_identification.yaml"


def fit_wall(workers: int) -> dict:
    """Wall time [s] of the whole identification with `workers` processes and what it simulated."""
    from vdstudy.kinds.identification.run import identify

    with tempfile.TemporaryDirectory() as folder:
        start = time.perf_counter()
        identify(STUDY, Path(folder), workers)
        wall = time.perf_counter() - start
        stage = json.loads((Path(folder) / "identification.json").read_text())["stages"][0]
    return {"wall_s": wall, "simulations": stage["simulations"], "simulation_wall_s": stage["simulation_wall_s"]}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--out", default=str(ROOT / "bench/results.json"))
    args = parser.parse_args()
    serial, parallel, speculative = fit_wall(1), fit_wall(2), fit_wall(3)
    results = {
        "identification_trolleybus_1_worker": serial,
        "identification_trolleybus_2_workers": parallel,
        "identification_trolleybus_3_workers": speculative,
        "identification_trolleybus_speedup": serial["wall_s"] / parallel["wall_s"],
        "identification_trolleybus_speedup_speculative": serial["wall_s"] / speculative["wall_s"],
    }
    merge_figures(Path(args.out), results)


if __name__ == "__main__":
    main()
