"""Weighted bounded least squares of one stage, and the statistics of its estimate.

Residual of target i: r_i = (model_i − measured_i) / s_i with s_i = 1 (in the target's unit, `absolute`) or
|measured_i| (`relative`). scipy's trust-region reflective method minimises ½ Σ r_i² within the bounds; the
Jacobian is a forward difference whose columns are simulated in parallel. At the estimate, the residual variance
σ² = Σ r_i² / (m − n) and the covariance σ² (JᵀJ)⁻¹ give standard errors, t-based confidence intervals and
correlations (approximate: linearised, and conditional on the parameters sitting on a bound). With more workers
than factors, every trial point is simulated together with its Jacobian columns (speculatively: they are used if
the point is accepted), so an iteration takes one round of simulations instead of two.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import least_squares
from scipy.stats import t as student_t

from vdstudy.kinds.identification.evaluate import StageEvaluator


@dataclass(frozen=True)
class StageFit:
    initial: np.ndarray  # factors
    identified: np.ndarray
    jacobian: np.ndarray  # of the fit residuals at the estimate, per unit factor
    cost: float  # ½ Σ r² at the estimate
    std_error: np.ndarray  # NaN where m ≤ n
    correlation: np.ndarray
    degrees_of_freedom: int
    message: str
    history: list[dict]  # per point evaluation: evaluation number, cost, factors


def fit_stage(evaluator: StageEvaluator, relative_step: float, max_evaluations: int, tolerance: float) -> StageFit:
    """Fit the stage's factors to its 'fit' targets; every residual evaluation is one simulation."""
    parameters = evaluator.stage.parameters
    lower = np.array([p.lower for p in parameters])
    upper = np.array([p.upper for p in parameters])
    x0 = np.array([p.initial for p in parameters])
    targets = evaluator.targets
    fitted = (targets["set"] == "fit").to_numpy()
    measured = targets["measured"].to_numpy()
    scale = np.abs(measured) if evaluator.stage.targets.weighting == "relative" else np.ones_like(measured)
    history: list[dict] = []

    def residuals_from(values: np.ndarray) -> np.ndarray:
        return ((values - measured) / scale)[fitted]

    def shifted(x: np.ndarray) -> tuple[np.ndarray, list[np.ndarray]]:
        """Forward-difference steps (backward at an upper bound) and the shifted factor sets."""
        steps = relative_step * np.maximum(np.abs(x), 1e-3)
        steps = np.where(x + steps > upper, -steps, steps)
        return steps, [x + np.eye(x.size)[j] * steps[j] for j in range(x.size)]

    def residuals(x: np.ndarray) -> np.ndarray:
        # with a worker to spare for every column, the Jacobian at x is simulated with x, in case x is accepted
        speculative = shifted(x)[1] if evaluator.workers > x.size else []
        r = residuals_from(evaluator.values([x, *speculative], "point")[0])
        history.append({"evaluation": len(history) + 1, "cost": 0.5 * float(r @ r), "factors": x.copy()})
        return r

    def jacobian(x: np.ndarray) -> np.ndarray:
        steps, columns = shifted(x)
        r0 = residuals_from(evaluator.values([x], "point")[0])
        values = evaluator.values(columns, "jacobian")
        return np.column_stack([(residuals_from(v) - r0) / h for v, h in zip(values, steps, strict=True)])

    result = least_squares(
        residuals,
        x0,
        jac=jacobian,
        bounds=(lower, upper),
        method="trf",
        x_scale=np.maximum(np.abs(x0), 1e-3),
        xtol=tolerance,
        ftol=tolerance,
        gtol=1e-10,
        max_nfev=max_evaluations,
    )
    std_error, correlation, dof = estimate_statistics(result.jac, result.fun)
    return StageFit(
        initial=x0,
        identified=result.x,
        jacobian=result.jac,
        cost=float(result.cost),
        std_error=std_error,
        correlation=correlation,
        degrees_of_freedom=dof,
        message=result.message,
        history=history,
    )


def estimate_statistics(jacobian: np.ndarray, residuals: np.ndarray) -> tuple[np.ndarray, np.ndarray, int]:
    """Standard errors (NaN without residual degrees of freedom), correlation matrix and m − n."""
    m, n = jacobian.shape
    dof = m - n
    covariance_unit = np.linalg.pinv(jacobian.T @ jacobian)
    if dof <= 0:
        std_error = np.full(n, np.nan)
    else:
        variance = float(residuals @ residuals) / dof
        std_error = np.sqrt(np.clip(np.diag(covariance_unit), 0.0, None) * variance)
    scale = np.sqrt(np.clip(np.diag(covariance_unit), 1e-300, None))
    correlation = covariance_unit / np.outer(scale, scale)
    return std_error, correlation, dof


def confidence_half_width(std_error: np.ndarray, dof: int, level: float) -> np.ndarray:
    """Half-width of the two-sided `level` confidence interval (Student t with `dof` degrees of freedom)."""
    if dof <= 0:
        return np.full_like(std_error, np.nan)
    return student_t.ppf(0.5 + level / 2, dof) * std_error
