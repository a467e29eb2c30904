"""The sample of an uncertainty study: uniform draws (independent, Latin hypercube or a scrambled Sobol
sequence, seeded) mapped through each factor's distribution, in the factors' own values."""

from __future__ import annotations

import numpy as np

from vdstudy.factors import cached_design


def uniform_draws(settings) -> np.ndarray:
    """samples × factors draws on [0, 1)."""
    d = len(settings.factors)
    if settings.sampling == "monte_carlo":
        return np.random.default_rng(settings.seed).random((settings.samples, d))
    from scipy.stats import qmc

    if settings.sampling == "latin_hypercube":
        return qmc.LatinHypercube(d, seed=settings.seed).random(settings.samples)
    return qmc.Sobol(d, scramble=True, seed=settings.seed).random_base2(int(np.log2(settings.samples)))


def sample(settings) -> np.ndarray:
    """samples × factors values: each column the quantiles of its factor's distribution at the draws (from the
    design cache, vdstudy.factors.cached_design, once computed)."""
    what = {
        "kind": "uncertainty",
        **settings.model_dump(mode="json", include={"sampling", "factors", "samples", "seed"}),
    }
    return cached_design(what, lambda: quantiles(settings))


def quantiles(settings) -> np.ndarray:
    """The draws mapped through the factors' quantile functions."""
    from scipy import stats

    u = np.clip(uniform_draws(settings), 2.0**-53, 1 - 2.0**-53)  # a draw of exactly 0 has no normal quantile
    columns = []
    for k, f in enumerate(settings.factors):
        if f.distribution == "uniform":
            columns.append(f.low + u[:, k] * (f.high - f.low))
        elif f.distribution == "normal":
            columns.append(stats.norm.ppf(u[:, k], loc=f.mean, scale=f.std))
        else:
            a, b = (f.low - f.mean) / f.std, (f.high - f.mean) / f.std
            columns.append(stats.truncnorm.ppf(u[:, k], a, b, loc=f.mean, scale=f.std))
    return np.column_stack(columns)
