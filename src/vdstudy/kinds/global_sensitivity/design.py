"""The design of a global sensitivity study, from SALib's samplers, in the factors' own values.

Rows are in the sampler's order, which its analysis needs: Sobol (Saltelli's design, scrambled Sobol sequence
with the study's seed) in blocks of len(factors) + 2 rows per base point (A, the A_B^(i), B; with second order
2 len(factors) + 2), so the first 2^k blocks are the design of base sample 2^k, which the convergence table
reuses; Morris in trajectories of len(factors) + 1 rows.
"""

from __future__ import annotations

import numpy as np

from vdstudy.factors import cached_design

SALIB_DISTRIBUTION = {"uniform": "unif", "normal": "norm", "truncated_normal": "truncnorm"}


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
    """The design: rows × factors, in the factors' own values, in the sampler's order (from the design cache,
    vdstudy.factors.cached_design, once computed)."""
    fields = {"method", "factors", "samples", "levels", "second_order", "seed"}
    what = {"kind": "global_sensitivity", **settings.model_dump(mode="json", include=fields)}
    return cached_design(what, lambda: salib_sample(settings))


def salib_sample(settings) -> np.ndarray:
    """The design from SALib's sampler of the study's method."""
    if settings.method == "sobol":
        from SALib.sample import sobol

        return sobol.sample(
            problem(settings), settings.samples, calc_second_order=settings.second_order, seed=settings.seed
        )
    from SALib.sample import morris

    return morris.sample(problem(settings), settings.samples, num_levels=settings.levels, seed=settings.seed)
