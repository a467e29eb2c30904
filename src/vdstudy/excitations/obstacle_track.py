"""Excitation `obstacle_track`: obstacles (ČSN 30 0560 Obstacle II) on the wheel tracks of a smooth road.

Windows: one per obstacle, from the front axle reaching it until just before it reaches the next, or the end.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from vdstudy.cases import Window
from vdstudy.excitations.tracks import LEFT, RIGHT, TRACK_SHIFT, shifted, track_of, unshifted
from vdstudy.schema.elements import TireContact
from vdstudy.schema.errors import InputError
from vdstudy.schema.study import ObstacleTrack
from vdstudy.schema.vehicle import Vehicle


def obstacle_height(xi: np.ndarray, height: float, radius: float, length: float) -> tuple[np.ndarray, np.ndarray]:
    """ČSN 30 0560 Obstacle II at local coordinate xi [m]: (height [m], slope dz/dx [-]); zero outside [0, d]."""
    inside = (xi >= 0.0) & (xi <= length)
    u = np.where(inside, xi - length / 2, 0.0)
    root = np.sqrt(radius**2 - u**2)
    z = np.where(inside, root - (radius - height), 0.0)
    slope = np.where(inside, -u / root, 0.0)
    return np.maximum(z, 0.0), slope


@dataclass(frozen=True)
class TrackRoad:
    """Obstacles on the left and right wheel tracks of a smooth road, in one sorted lookup table.

    Positions are lookup coordinates (vdstudy.excitations.tracks.shifted). Under a moving contact point the road is
    flat between `arcs` and a cubic Hermite curve through the exact heights and slopes at the knots of each arc
    (vdstudy.model.road_input): with knots 2 mm apart it departs from the standard's circle by less than 1e-11 m
    """

    INTERPOLATION = "cubic_hermite_arcs"
    KNOT_SPACING = 0.002  # [m]

    starts: np.ndarray  # obstacle start positions (shifted) [m], sorted
    heights: np.ndarray  # [m]
    radii: np.ndarray  # [m]
    lengths: np.ndarray  # [m]

    @classmethod
    def from_track(cls, track: ObstacleTrack) -> TrackRoad:
        rows = []
        for obstacle in track.obstacles:
            for side in {"left": [LEFT], "right": [RIGHT], "both": [LEFT, RIGHT]}[obstacle.side]:
                p = obstacle.profile
                rows.append((shifted(side, obstacle.position), p.height, p.radius, p.length))
        rows.sort()
        starts, heights, radii, lengths = (np.array(column) for column in zip(*rows, strict=True))
        return cls(starts=starts, heights=heights, radii=radii, lengths=lengths)

    def height_and_slope(self, shifted_x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Road height [m] and slope [-] at lookup coordinates (tracks.shifted)."""
        k = np.maximum(np.searchsorted(self.starts, shifted_x, side="right") - 1, 0)
        local = shifted_x - self.starts[k]
        return obstacle_height(local, self.heights[k], self.radii[k], self.lengths[k])

    @property
    def extent(self) -> float:
        """Road coordinate [m] of the end of the last obstacle."""
        return float(np.max(unshifted(self.starts + self.lengths)[1]))

    def arcs(self, lookup_x: float) -> list[np.ndarray]:
        """Knots (lookup coordinates) of every obstacle on the track of lookup coordinate `lookup_x` not yet behind
        it, in driving order."""
        ahead = (np.abs(self.starts - lookup_x) < TRACK_SHIFT / 2) & (self.starts + self.lengths >= lookup_x)
        return [
            np.linspace(start, start + length, math.ceil(length / self.KNOT_SPACING) + 1)
            for start, length in zip(self.starts[ahead], self.lengths[ahead], strict=True)
        ]


ROAD = "vdstudy.excitations.obstacle_track:TrackRoad.from_track"
WINDOWS = (
    "extremes per obstacle are taken from the moment the front axle reaches the obstacle "
    "until just before it reaches the next one, or the end of the run"
)


def wheelbase(vehicle: Vehicle) -> float:
    """Distance from the frontmost to the rearmost tire contact [m]."""
    xs = [e.wheel_center[0] for e in vehicle.force_elements if isinstance(e, TireContact)]
    return max(xs) - min(xs) if xs else 0.0


def timing(track: ObstacleTrack, speed: float, vehicle: Vehicle) -> tuple[float, tuple[Window, ...]]:
    """Run length [s] until `run_out` after the last axle left the last obstacle, and one window per obstacle."""
    last = track.obstacles[-1]
    duration = (last.position + last.profile.length + wheelbase(vehicle) + track.run_out) / speed
    starts = [o.position / speed for o in track.obstacles]
    windows = tuple(
        Window(f"obstacle_{k + 1}", t0, t1)
        for k, (t0, t1) in enumerate(zip(starts, starts[1:] + [duration], strict=True))
    )
    return duration, windows


def check(track: ObstacleTrack, path, loaded) -> None:
    """Every obstacle is on a wheel track some tire of the vehicle runs on; else its window would be a result of
    nothing (InputError naming the obstacle)."""
    tires = [e for e in loaded.vehicle.force_elements if isinstance(e, TireContact)]
    tracks = {track_of(e.wheel_center[1]) for e in tires}
    names = {LEFT: "left", RIGHT: "right"}
    for k, obstacle in enumerate(track.obstacles):
        needed = {LEFT, RIGHT} if obstacle.side == "both" else {LEFT if obstacle.side == "left" else RIGHT}
        if not needed & tracks:
            on = ", ".join(sorted(names[s] for s in tracks)) or "no"
            raise InputError(
                f"{path}: excitation.obstacles[{k}].side: no tire of vehicle {loaded.vehicle.name!r} runs on the "
                f"{obstacle.side} wheel track (its tires run on the {on} track; left: wheel centre at y > 0), so no "
                "wheel meets this obstacle"
            )


def describe(track: ObstacleTrack) -> str:
    """Nothing: the report shows an obstacle track as a table of its own."""
    return ""
