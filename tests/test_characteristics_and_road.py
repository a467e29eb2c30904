"""Force-law evaluation (the ramp form of vdstudy.model.network) and the obstacle profile, against direct
formulas."""

from __future__ import annotations

import numpy as np
import pytest

from vdstudy.excitations.obstacle_track import TrackRoad, obstacle_height
from vdstudy.excitations.tracks import LEFT, RIGHT, shifted
from vdstudy.model.network import NetworkBuilder
from vdstudy.schema.study import ObstacleTrack


def law_values(tables, arguments: np.ndarray) -> np.ndarray:
    """Law i (a table or None) at argument i, through a network with one input per law."""
    builder = NetworkBuilder(len(tables))
    return builder.build([builder.law(t, builder.input(i)) for i, t in enumerate(tables)]).evaluate(arguments)


def test_laws_interpolate_and_extrapolate_linearly():
    table = (np.array([-0.1, 0.0, 0.05, 0.2]), np.array([-30.0, 0.0, 10.0, 70.0]))
    linear = (np.array([-1.0, 1.0]), np.array([5.0 - 2.0, 5.0 + 2.0]))  # 5 + 2 x
    tables = [table, None, linear, table]
    x = np.array([0.025, 0.3, -0.5, -0.3])
    expected = [
        5.0,  # halfway 0 → 0.05
        0.0,  # no law
        5.0 + 2.0 * -0.5,
        -30.0 + (-0.3 + 0.1) * (-30.0 - 0.0) / (-0.1 - 0.0),  # beyond the first point, slope of the first piece
    ]
    assert law_values(tables, x) == pytest.approx(expected)
    beyond = law_values(tables, np.array([0.0, 0.0, 0.0, 0.5]))[3]
    assert beyond == pytest.approx(70.0 + 0.3 * (70.0 - 10.0) / 0.15)  # beyond the last point
    samples = np.tile(x[:, None], (1, 3))
    assert law_values(tables, samples) == pytest.approx(np.tile(np.array(expected)[:, None], (1, 3)))


def test_obstacle_profile_is_the_standards_circular_segment():
    h, r, d = 0.060, 0.551, 0.500
    xi = np.array([-0.1, 0.0, 0.125, 0.25, 0.5, 0.6])
    z, slope = obstacle_height(xi, h, r, d)
    assert z[3] == pytest.approx(h)  # the crest
    assert z[2] == pytest.approx(np.sqrt(r**2 - 0.125**2) - (r - h))
    assert z[0] == 0.0 and z[5] == 0.0
    assert abs(z[1]) < 3e-5 and abs(z[4]) < 3e-5  # the rounded standard values leave 0.02 mm at the edges
    assert slope[3] == pytest.approx(0.0) and slope[1] == pytest.approx(0.25 / np.sqrt(r**2 - 0.25**2))


def test_track_puts_each_obstacle_under_its_wheel_tracks():
    track = ObstacleTrack.model_validate(
        {
            "kind": "obstacle_track",
            "obstacles": [
                {"position": "3 m", "side": "right"},
                {"position": "23 m", "side": "both"},
                {"position": "43 m", "side": "left"},
            ],
        }
    )
    road = TrackRoad.from_track(track)
    crests = np.array([3.25, 23.25, 43.25])
    for side, expected in ((LEFT, [0.0, 0.06, 0.06]), (RIGHT, [0.06, 0.06, 0.0])):
        z, _ = road.height_and_slope(shifted(np.full(3, side), crests))
        assert z == pytest.approx(expected)
    flat = road.height_and_slope(shifted(np.array([LEFT, RIGHT]), np.array([10.0, 30.0])))
    assert np.array_equal(flat, np.zeros((2, 2)))


def test_laws_extrapolate_far_beyond_tables_with_large_arguments():
    # an inverse damper law: force [N] → velocity [m/s]; forces far beyond the table at high damper speeds
    inverse = (np.array([-1000.0, -300.0, 0.0, 600.0, 2500.0]), np.array([-0.5, -0.05, 0.0, 0.05, 0.5]))
    slope = (0.5 - 0.05) / (2500.0 - 600.0)
    value = law_values([inverse], np.array([20000.0]))
    assert value[0] == pytest.approx(0.5 + (20000.0 - 2500.0) * slope)


def test_coulomb_friction_is_regularized_and_saturates():
    from pydantic import TypeAdapter

    from vdstudy.schema.characteristics import DamperLaw

    law = TypeAdapter(DamperLaw).validate_python({"kind": "coulomb", "friction": "4 kN", "regularization": "0.01 m/s"})
    velocities = np.array([-3.0, -0.01, -0.005, 0.0, 0.002, 0.5, 7.0])
    forces = law_values([law.as_table()], velocities[None, :])[0]
    assert forces == pytest.approx([-4000.0, -4000.0, -2000.0, 0.0, 800.0, 4000.0, 4000.0])
