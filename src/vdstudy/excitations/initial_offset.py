"""Excitation `initial_offset` (and a kind's own start, e.g. a mode's): free oscillation on a level road from
an offset of the static equilibrium. Window: the whole free oscillation."""

from __future__ import annotations

from vdstudy.cases import Window

ROAD = None  # a level road
WINDOWS = "extremes are taken over the whole free oscillation"


def free_oscillation(duration: float) -> tuple[float, tuple[Window, ...]]:
    """A free oscillation of `duration` [s] and its one window."""
    return duration, (Window("free_oscillation", 0.0, duration),)


def timing(excitation, speed, vehicle) -> tuple[float, tuple[Window, ...]]:
    """The study's duration, one window."""
    return free_oscillation(excitation.duration)


def describe(excitation) -> str:
    """One sentence for the report."""
    return "free oscillation on a level track from an initial offset of the static equilibrium"
