"""The largest step at which an explicit Runge-Kutta integrator stays stable on the linearized vehicle.

A stiff element (a Hertzian wheel-rail contact under a wheelset, a bushing in series with a damper) adds a fast,
well-damped mode that the motion hardly shows but that bounds an explicit integrator's step: on y' = λy one step
multiplies y by the method's stability polynomial R(hλ), and |R(hλ)| > 1 lets the mode grow. An error-controlled
integrator then keeps stepping across that bound and rejecting steps (the container platform at 5 ms largest
step: 6.3 derivative evaluations a step instead of 4, and a less accurate K_dv). Capping the largest step below
the bound of the fastest mode, from the eigenvalues of the state matrix about the start state, removes those
rejections; the error control still decides every step beneath the cap.
"""

from __future__ import annotations

import numpy as np

from vdstudy.model.linearization import state_matrix
from vdstudy.model.system import VehicleSystem

# R(z) = Σ c_k z^k of Drake's explicit integrators, by their Butcher tableaux: the explicit trapezoid rule (RK2),
# Kutta's third-order rule (RK3; any three-stage third-order method, so also Bogacki-Shampine 3(2), whose fourth
# stage only estimates the error), Dormand-Prince 5(4) (RK5, the fifth-order solution's stability polynomial;
# Hairer, Nørsett and Wanner, Solving ODEs I, section IV.2).
STABILITY_POLYNOMIALS = {
    "runge_kutta2": (1.0, 1.0, 1 / 2),
    "runge_kutta3": (1.0, 1.0, 1 / 2, 1 / 6),
    "bogacki_shampine3": (1.0, 1.0, 1 / 2, 1 / 6),
    "runge_kutta5": (1.0, 1.0, 1 / 2, 1 / 6, 1 / 24, 1 / 120, 1 / 600),
}
# The cap is this share of the bound: the contact stiffness rises with the load (Hertz: the frequency with F^(1/6),
# 9 % at K_dv = 0.7, 17 % at K_dv = 1.6), and at the bound itself the mode neither grows nor decays. On the empty
# platform's sweep 0.85 takes 12 % fewer steps than 0.75, none rejected, and its extremes are as close to a reference
# run (RK5, accuracy 1e-9) as before, within the study's stated bound: at 120 km/h, beta 17.5 and 192.5 kN s/m,
# 0.037 → 0.019 kN and 0.037 → 0.020 kN (bounds 0.052 and 0.081 kN).
STABILITY_MARGIN = 0.85
_RADII = np.linspace(1e-3, 8.0, 8000)  # |hλ| searched for the first |R| > 1 (every bound above lies below 8)


def _first_unstable_radius(coefficients: tuple[float, ...], direction: complex) -> float:
    """The smallest ρ > 0 with |R(ρ·direction)| > 1 (|direction| = 1), to 1e-10 by bisection; inf if none ≤ 8."""
    polynomial = np.polynomial.Polynomial(coefficients)
    unstable = np.abs(polynomial(_RADII * direction)) > 1.0
    if not unstable.any():
        return np.inf
    first = int(np.argmax(unstable))
    low, high = (_RADII[first - 1] if first else 0.0), _RADII[first]
    while high - low > 1e-10:
        middle = 0.5 * (low + high)
        low, high = (low, middle) if abs(polynomial(middle * direction)) > 1.0 else (middle, high)
    return high


def stability_bound(eigenvalues: np.ndarray, integrator: str) -> float:
    """Largest step h [s] with |R(hλ)| ≤ 1 for every damped eigenvalue λ [1/s]; inf for an implicit integrator.

    Modes without damping (Re λ ≥ −1e-9·|λ|) are left out: for them no explicit step is stable for long, and the
    error control, not a cap, has to keep them accurate.
    """
    coefficients = STABILITY_POLYNOMIALS.get(integrator)
    if coefficients is None:
        return np.inf
    magnitude = np.abs(eigenvalues)
    damped = (magnitude > 0) & (eigenvalues.real < -1e-9 * magnitude)
    bounds = [_first_unstable_radius(coefficients, lam / abs(lam)) / abs(lam) for lam in eigenvalues[damped]]
    return min(bounds, default=np.inf)


def stable_max_step(system: VehicleSystem, x0: np.ndarray, integrator: str) -> float:
    """STABILITY_MARGIN × the stability bound [s] of `integrator` on the system linearized about state x0; inf
    (no cap) where the derivatives about x0 are not finite: the integration then meets that and fails with it."""
    if integrator not in STABILITY_POLYNOMIALS:
        return np.inf
    matrix = state_matrix(system, x0)
    if not np.isfinite(matrix).all():
        return np.inf
    return STABILITY_MARGIN * stability_bound(np.linalg.eigvals(matrix), integrator)
