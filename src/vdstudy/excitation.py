"""Road excitation: obstacle profiles and test tracks, evaluated for many contact points at once.

Moving-road formulation: the vehicle does not move forward; contact point i at longitudinal position x_i
(vehicle frame) sees the road height z(v·t + x_i − x_front) of its wheel track, where x_front is the
frontmost contact point, so the front axle starts at road coordinate 0.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from vdstudy.schema.study import ObstacleTrack

LEFT, RIGHT = 0, 1


def obstacle_height(xi: np.ndarray, height: float, radius: float, length: float) -> tuple[np.ndarray, np.ndarray]:
    """ČSN 30 0560 Obstacle II at local coordinate xi [m]: (height [m], slope dz/dx [-]); zero outside [0, d]."""
    inside = (xi >= 0.0) & (xi <= length)
    u = np.where(inside, xi - length / 2, 0.0)
    root = np.sqrt(radius**2 - u**2)
    z = np.where(inside, root - (radius - height), 0.0)
    slope = np.where(inside, -u / root, 0.0)
    return np.maximum(z, 0.0), slope


# Road coordinates of the right track are shifted by this much so both tracks share one sorted array [m].
TRACK_SHIFT = 1.0e6


@dataclass(frozen=True)
class TrackRoad:
    """Obstacles on the left and right wheel tracks of a smooth road, in one sorted lookup table.

    Positions on the right track are shifted by TRACK_SHIFT; a query point on track `side` at road coordinate
    x is looked up at x + side · TRACK_SHIFT (see `shifted`).
    """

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
                rows.append((obstacle.position + side * TRACK_SHIFT, p.height, p.radius, p.length))
        rows.sort()
        starts, heights, radii, lengths = (np.array(column) for column in zip(*rows, strict=True))
        return cls(starts=starts, heights=heights, radii=radii, lengths=lengths)

    @staticmethod
    def shifted(side: np.ndarray, x: np.ndarray) -> np.ndarray:
        """Lookup coordinate of road coordinate x [m] on track `side` (LEFT or RIGHT)."""
        return x + side * TRACK_SHIFT

    def height_and_slope(self, shifted_x: np.ndarray) -> tuple[np.ndarray | None, np.ndarray | None]:
        """Road height [m] and slope [-] at lookup coordinates (see `shifted`); (None, None) if all flat."""
        k = np.maximum(np.searchsorted(self.starts, shifted_x, side="right") - 1, 0)
        local = shifted_x - self.starts[k]
        if not np.any((local >= 0.0) & (local <= self.lengths[k])):
            return None, None  # the common case: every point on the flat road
        return obstacle_height(local, self.heights[k], self.radii[k], self.lengths[k])


@dataclass(frozen=True)
class FadedProfile:
    """A rail/road profile whose irregularities fade in over the first `fade_in` metres (x ≥ 0).

    The weight is the C1-smooth step 3u² − 2u³, u = x / fade_in, so the road slope has no jump (a C1 road
    halves the integrator's steps, DESIGN.md).

    Behind the start (x < 0, where the rear axles stand at t = 0) the track is level, so the vehicle starts
    from its static equilibrium; the lookup convention is TrackRoad's.
    """

    profile: object  # anything with height_and_slope(shifted_x), e.g. irregularities.RandomRailProfile
    fade_in: float  # m

    def height_and_slope(self, shifted_x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        z, slope = self.profile.height_and_slope(shifted_x)
        side = np.rint(np.asarray(shifted_x) / TRACK_SHIFT)
        x = np.asarray(shifted_x) - side * TRACK_SHIFT
        if self.fade_in <= 0:
            weight, weight_slope = (x >= 0).astype(float), np.zeros_like(x)
        else:
            u = np.clip(x / self.fade_in, 0.0, 1.0)
            weight = u * u * (3.0 - 2.0 * u)
            weight_slope = 6.0 * u * (1.0 - u) / self.fade_in
        return weight * z, weight * slope + weight_slope * z


def road_of(excitation):
    """The road model of a study's excitation: obstacles, a faded random profile, or none (flat: free decay, static
    load)."""
    if excitation is None or excitation.kind in ("initial_offset", "static_load"):
        return None
    if excitation.kind == "obstacle_track":
        return TrackRoad.from_track(excitation)
    from vdstudy.irregularities import RandomRailProfile

    profile = RandomRailProfile.from_psd(
        excitation.psd,
        excitation.profile_class,
        excitation.seed,
        excitation.length,
        shortest_wavelength=excitation.shortest_wavelength,
        longest_wavelength=excitation.longest_wavelength,
        same_on_both_rails=excitation.same_on_both_rails,
    )
    return FadedProfile(profile, excitation.fade_in)
