"""Steady curving: a circular curve of constant curvature and cant, in a vehicle frame that follows the track."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Curving:
    """The track's curvature κ [1/m] (positive: a curve to the left, +y) and its cant angle φ [rad] (the outer rail
    raised), constant along the vehicle."""

    curvature: float
    cant_angle: float = 0.0

    def gravity(self, speed: float, g: float) -> np.ndarray:
        """The gravity vector [m/s²] in the frame that follows the track at `speed` [m/s]: the cant tilts gravity
        toward the curve's centre by g sin φ, the frame's turning adds −V²κ along y (centrifugal, outward)."""
        inward = np.sign(self.curvature) * g * np.sin(self.cant_angle)
        return np.array([0.0, inward - speed**2 * self.curvature, -g * np.cos(self.cant_angle)])
