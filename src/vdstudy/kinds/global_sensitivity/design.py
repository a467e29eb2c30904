"""The sample of a global sensitivity study, from SALib's samplers, as parameter-group scale factors.

Rows are in the sampler's order, which its analysis needs: Sobol (Saltelli's design, scrambled Sobol sequence
with the study's seed) in blocks of len(factors) + 2 rows per base point (A, the A_B^(i), B; with second order
2 len(factors) + 2), so the first 2^k blocks are the design of base sample 2^k, which the convergence table
reuses; Morris in trajectories of len(factors) + 1 rows.
"""

from __future__ import annotations

import numpy as np

from vdstudy.scaling import group_members, group_rate
from vdstudy.units import unit_scale

SALIB_DISTRIBUTION = {"uniform": "unif", "normal": "norm", "truncated_normal": "truncnorm"}
LAW_DIMENSION = {"stiffness": "stiffness", "damping": "damping"}


def problem(settings) -> dict:
    """SALib's problem definition of the factors (in their own values: factors, or rates in their unit)."""
    bounds = []
    for f in settings.factors:
        bounds.append(
            {
                "uniform": [f.low, f.high],
                "normal": [f.mean, f.std],
                "truncated_normal": [f.low, f.high, f.mean, f.std],
            }[f.distribution]
        )
    return {
        "num_vars": len(settings.factors),
        "names": [f.label for f in settings.factors],
        "bounds": bounds,
        "dists": [SALIB_DISTRIBUTION[f.distribution] for f in settings.factors],
    }


def sample(settings) -> np.ndarray:
    """The design: rows × factors, in the factors' own values, in the sampler's order."""
    if settings.method == "sobol":
        from SALib.sample import sobol

        return sobol.sample(
            problem(settings), settings.samples, calc_second_order=settings.second_order, seed=settings.seed
        )
    from SALib.sample import morris

    return morris.sample(problem(settings), settings.samples, num_levels=settings.levels, seed=settings.seed)


def nominal_value(factor, vehicle) -> float:
    """The factor's value at the vehicle as it is: 1, or the group's linear rate in the factor's unit."""
    if factor.unit is None:
        return 1.0
    return group_rate(vehicle, factor.group) / unit_scale(factor.unit, rate_dimension(vehicle, factor.group))


def rate_dimension(vehicle, group: str) -> str | None:
    """'stiffness' or 'damping', the dimension of a group's common linear rate; None unless every member is a
    linear spring (or every one a linear damper) of one rate."""
    members = next(g for g in vehicle.parameter_groups if g.name == group).members
    dimensions = {LAW_DIMENSION.get(m.law) for m in members}
    laws = [law.model_dump() for _, law in group_members(vehicle, group)]
    if len(dimensions) != 1 or None in dimensions or len({law.get("rate") for law in laws}) != 1:
        return None
    return dimensions.pop() if all(law["kind"] == "linear" for law in laws) else None


def scale_factors(settings, vehicle, values: np.ndarray) -> np.ndarray:
    """The scale factors of the design's `values` (rows × factors): a value in a unit over the group's rate."""
    nominal = np.array([nominal_value(f, vehicle) for f in settings.factors])
    return values / nominal
