"""Calibrate the unknown values of vehicles/skoda_21tr.yaml against the 2008 paper's Table 1 (10 km/h).

Fits multiplicative factors on the estimated laws (damper rebound and compression forces, air-spring rate
about the design height, tire radial stiffness and damping; front and rear) by bounded least squares on the
24 extremes. Run from the project root: `python scripts/calibrate_skoda_21tr.py`; it prints the factors and
the resulting table, which docs/calibration.md records. It changes no file.
"""

from __future__ import annotations

from concurrent.futures import ProcessPoolExecutor
from dataclasses import replace

import numpy as np
import pandas as pd
from scipy.optimize import least_squares

from vdstudy.analysis.extremes import case_extremes
from vdstudy.cases import Case
from vdstudy.plan import make_plan
from vdstudy.simulate import run_case

STUDY = "studies/trolleybus_10kmh_baseline.yaml"
# (element name prefix, what is scaled, lower bound, upper bound): the bounds keep every value physical —
# tire radial stiffness within ±20 % of published bus-tire data, the other estimates within a factor 2.
FACTORS = [
    ("damper_front", "rebound", 0.5, 2.0),
    ("damper_front", "compression", 0.5, 2.0),
    ("damper_rear", "rebound", 0.5, 2.0),
    ("damper_rear", "compression", 0.5, 2.0),
    ("air_spring_front", "rate", 0.7, 1.4),
    ("air_spring_rear", "rate", 0.7, 1.4),
    ("tire_front", "stiffness", 0.8, 1.2),
    ("tire_rear", "stiffness", 0.8, 1.2),
    ("tire_front", "damping", 0.5, 3.0),
    ("tire_rear", "damping", 0.5, 3.0),
]


def _scaled_law(law, what: str, factor: float):
    if law.kind == "bilinear":
        side = getattr(law, what)
        scaled = side.model_construct(
            knee=side.knee.model_construct(x=side.knee.x, force=side.knee.force * factor),
            reference=side.reference.model_construct(x=side.reference.x, force=side.reference.force * factor),
        )
        return law.model_copy(update={what: scaled})
    if what == "rate":  # scale the rate about the design height, keeping the static load
        x, f = law.as_table()
        f0 = np.interp(0.0, x, f)
        return law.model_copy(update={"value": tuple(f0 + (f - f0) * factor), "scale": 1.0})
    return law.scaled(factor)


def vehicle_with(vehicle, factors: np.ndarray):
    elements = []
    for e in vehicle.force_elements:
        for (prefix, what, _, _), factor in zip(FACTORS, factors, strict=True):
            if not e.name.startswith(prefix):
                continue
            law_name = "damping" if what in ("rebound", "compression", "damping") else "stiffness"
            e = e.model_copy(update={law_name: _scaled_law(getattr(e, law_name), what, factor)})
        elements.append(e)
    return vehicle.model_copy(update={"force_elements": tuple(elements)})


def extremes(factors: np.ndarray) -> np.ndarray:
    plan = make_plan(STUDY)
    plan = replace(plan, loaded=replace(plan.loaded, vehicle=vehicle_with(plan.loaded.vehicle, factors)))
    histories, record = run_case(plan, Case(name="calibration", accuracy=1e-3))
    table = case_extremes(histories, record).set_index(["window", "channel"])
    return np.array([table.loc[(f"obstacle_{o}", c), m] for o, m, c in CELLS])


REFERENCE = pd.read_csv("studies/reference/trolleybus_10kmh_simulation_extremes.csv", comment="#")
CELLS = [(r.obstacle, r.value, c) for r in REFERENCE.itertuples() for c in REFERENCE.columns[2:]]
TARGET = np.array([REFERENCE.set_index(["obstacle", "value"]).loc[(o, m), c] for o, m, c in CELLS], dtype=float)


def main() -> None:
    with ProcessPoolExecutor(2) as pool:

        def residuals(p):
            return extremes(p) - TARGET

        def jacobian(p):
            steps = 0.03 * p
            points = [p + np.eye(len(p))[i] * steps[i] for i in range(len(p))]
            base = extremes(p)
            columns = list(pool.map(extremes, points))
            return np.column_stack([(c - base) / s for c, s in zip(columns, steps, strict=True)])

        x0 = np.ones(len(FACTORS))
        result = least_squares(
            residuals,
            x0,
            jac=jacobian,
            bounds=([f[2] for f in FACTORS], [f[3] for f in FACTORS]),
            x_scale=1.0,
            max_nfev=25,
            verbose=2,
        )
    for (name, what, _, _), factor in zip(FACTORS, result.x, strict=True):
        print(f"{name:18s} {what:12s} × {factor:.3f}")
    final = extremes(result.x)
    print("mean absolute difference [mm]:", np.mean(np.abs(final - TARGET)).round(2))
    for (o, m, c), ours, paper in zip(CELLS, final, TARGET, strict=True):
        print(o, m, c, round(ours, 1), paper)


if __name__ == "__main__":
    main()
