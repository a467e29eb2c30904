"""The integrator's accepted steps, recorded by a simulator monitor, and their cubic Hermite interpolation.

This is Drake's own dense output of its Runge-Kutta integrators (a cubic Hermite segment per step from the states
and time derivatives at both ends; 2e-17 apart on a platform sweep case, whose steps are the same either way)
at a fraction of its cost: Drake's dense output builds a polynomial matrix per step and evaluates the derivative
at the step's end once more, while the monitor asks the diagram for that derivative in the context the next step
starts from, so the integrator's first stage finds it in the context's cache (three evaluations a step of RK3
instead of four).
"""

from __future__ import annotations

import numpy as np
from pydrake.systems.framework import EventStatus


class StepRecord:
    """Time [s], state and state derivative at the start and at the end of every accepted step of `simulator`."""

    def __init__(self, simulator, diagram):
        self._times: list[float] = []
        self._states: list[np.ndarray] = []
        self._rates: list[np.ndarray] = []

        def monitor(context):
            self._times.append(context.get_time())
            self._states.append(context.get_continuous_state_vector().CopyToVector())
            self._rates.append(diagram.EvalTimeDerivatives(context).CopyToVector())
            return EventStatus.Succeeded()

        simulator.set_monitor(monitor)

    def sampled(self, times: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """States and their time derivatives (each state size × samples) at `times` [s] within the recorded span,
        by the cubic Hermite segment of the step each time falls in and its derivative (a time on a step boundary:
        the later step's start, the same value). The derivative is the recorded one at the steps' ends and the
        segment's, quadratic, in between: its error is of the order h³ where the state's is h⁴."""
        knots = np.asarray(self._times)
        keep = np.append(np.diff(knots) > 0.0, True)  # a zero-length step (if any) adds no segment
        knots = knots[keep]
        states, rates = np.array(self._states)[keep].T, np.array(self._rates)[keep].T
        times = np.clip(times, knots[0], knots[-1])  # as Drake's piecewise polynomials: no extrapolation
        k = np.clip(np.searchsorted(knots, times, side="right") - 1, 0, knots.size - 2)
        h = knots[k + 1] - knots[k]
        s = (times - knots[k]) / h
        s2, s3 = s * s, s * s * s
        x0, r0, x1, r1 = states[:, k], rates[:, k], states[:, k + 1], rates[:, k + 1]
        values = (2 * s3 - 3 * s2 + 1) * x0 + (s3 - 2 * s2 + s) * h * r0 + (3 * s2 - 2 * s3) * x1 + (s3 - s2) * h * r1
        derivatives = (6 * (s2 - s) * (x0 - x1)) / h + (3 * s2 - 4 * s + 1) * r0 + (3 * s2 - 2 * s) * r1
        return values, derivatives
