"""Linearization about the static equilibrium and the eigenvalues of the linear model.

The state matrix A = ∂ẋ/∂x comes from `vdstudy.model.linearization` (central finite differences).
"""

from __future__ import annotations

import numpy as np

from vdstudy.model.linearization import state_matrix
from vdstudy.model.system import VehicleSystem


def modes(system: VehicleSystem, q0: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Oscillatory and real modes about q0: (natural frequency [Hz], damping ratio [-], eigenvalues).

    One entry per complex-conjugate pair (positive imaginary part) and per real eigenvalue, sorted by frequency.
    """
    x0 = system.rest_state(q0)
    eigenvalues = np.linalg.eigvals(state_matrix(system, x0))
    kept = eigenvalues[eigenvalues.imag >= -1e-9]
    omega = np.abs(kept)
    zeta = np.where(omega > 0, -kept.real / np.where(omega > 0, omega, 1.0), 1.0)
    order = np.argsort(omega)
    return omega[order] / (2 * np.pi), zeta[order], kept[order]
