"""Mutated study and vehicle files fail only with an InputError naming the file and a key, never a traceback.

Hypothesis deletes keys, renames them, and replaces values by wrong types, wrong units, random strings and nested
garbage, anywhere in a valid file, one to three times per example.
"""

from __future__ import annotations

import copy
import re
from pathlib import Path

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from tests.conftest import ROOT
from vdstudy.loading import load_study
from vdstudy.schema.errors import InputError
from vdstudy.schema.vehicle_file import load_vehicle

QUARTER_CAR = yaml.safe_load((ROOT / "vehicles/quarter_car.yaml").read_text())
# the quarter car with a table law, so that file references are mutated too
VEHICLE = copy.deepcopy(QUARTER_CAR)
VEHICLE["force_elements"][0]["stiffness"] = {"kind": "table", "file": "data/spring.csv"}
SPRING_TABLE = "deflection [mm],force [kN]\n-100,-4\n0,-2.4525\n100,-0.9\n"
TRACK = {
    "title": "Quarter car over two obstacles",
    "kind": "sensitivity",
    "vehicle": "vehicle.yaml",
    "speed": "10 km/h",
    "excitation": {
        "kind": "obstacle_track",
        "obstacles": [{"position": "2 m", "side": "both"}, {"position": "6 m", "side": "right"}],
        "run_out": "3 m",
    },
    "channels": ["suspension_deflection", "body_displacement"],
    "solver": {"integrator": "runge_kutta3", "accuracy": 1e-4, "max_step": "5 ms", "output_step": "1 ms"},
    "sensitivity": {
        "parameters": ["suspension_stiffness", "suspension_damping"],
        "relative_step": 0.1,
        "scheme": "central",
        "near_zero": "1 mm",
        "step_study": {"parameter": "suspension_damping", "steps": [0.05, 0.1]},
        "groups": [{"title": "suspension", "channels": ["suspension_deflection"]}],
        "findings": [
            {
                "claim": "damping matters more",
                "larger": {"parameters": ["suspension_damping"]},
                "smaller": {"parameters": ["suspension_stiffness"], "extremes": ["min"]},
            }
        ],
    },
}
FREE_DECAY = {
    "title": "Free decay",
    "kind": "baseline",
    "vehicle": "vehicle.yaml",
    "excitation": {
        "kind": "initial_offset",
        "offsets": [{"joint": "sprung_bounce", "coordinate": "axis", "offset": "20 mm"}],
        "duration": "2 s",
    },
    "kinematics": "exact",
    "verify_accuracy": False,
}

scalars = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(-(10**20), 10**20),
    st.floats(allow_nan=True, allow_infinity=True),
    st.text(max_size=12),
    st.sampled_from(["12 kg", "3 m/s", "-1 mm", "0 m", "1e400 m", "nan m", "inf kN/m", "2 deg", "kg", "[1, 2] m"]),
    st.sampled_from(["linear", "table", "both", "world", "sprung_mass", "suspension", "data/spring.csv", "../"]),
)
garbage = st.recursive(
    scalars,
    lambda children: st.lists(children, max_size=3) | st.dictionaries(st.text(max_size=6), children, max_size=3),
    max_leaves=6,
)


def _paths(node, prefix=()) -> list[tuple]:
    items = node.items() if isinstance(node, dict) else enumerate(node) if isinstance(node, list) else ()
    found = []
    for key, child in items:
        found.append((*prefix, key))
        found += _paths(child, (*prefix, key))
    return found


@st.composite
def mutated(draw, base: dict) -> dict:
    data = copy.deepcopy(base)
    for _ in range(draw(st.integers(1, 3))):
        paths = _paths(data)
        if not paths:
            break
        *parents, last = draw(st.sampled_from(paths))
        node = data
        for part in parents:
            node = node[part]
        operation = draw(st.sampled_from(["delete", "rename", "replace", "replace"]))
        if operation == "delete":
            node.pop(last)
        elif operation == "rename" and isinstance(node, dict):
            node[draw(st.text(min_size=1, max_size=8))] = node.pop(last)
        else:
            node[last] = draw(garbage)
    return data


# a key path: names and [indices], unusual keys quoted as JSON strings ("a: b")
LINE = re.compile(r'^(?P<file>.+?\.yaml): (?P<key>(?:[^:"\n]|"(?:[^"\\]|\\.)*")+): \S')


def _check(load, path: Path, data: dict) -> None:
    path.write_text(yaml.safe_dump(data, sort_keys=False, allow_unicode=True))
    try:
        load(path)
    except InputError as exc:
        for line in str(exc).splitlines():
            match = LINE.match(line)
            assert match, f"not '<file>: <key path>: <what>':\n{line}"
            assert Path(match["file"]).name in ("vehicle.yaml", "study.yaml"), line


@pytest.fixture(scope="module")
def folder(tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("fuzz")
    (folder / "data").mkdir()
    (folder / "data/spring.csv").write_text(SPRING_TABLE)
    return folder


# The same 300 mutations every run (derandomized): a CI run must not fail on what another run did not draw. To
# hunt for new holes, set derandomize=False and raise max_examples.
FUZZ = settings(
    max_examples=300,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow],
    database=None,
    derandomize=True,
)


def test_the_unmutated_files_load(folder):
    (folder / "vehicle.yaml").write_text(yaml.safe_dump(VEHICLE))
    for study in (TRACK, FREE_DECAY):
        (folder / "study.yaml").write_text(yaml.safe_dump(study))
        load_study(folder / "study.yaml")


@pytest.mark.slow
@FUZZ
@given(data=mutated(VEHICLE))
def test_mutated_vehicle_files(folder, data):
    _check(load_vehicle, folder / "vehicle.yaml", data)


@pytest.mark.slow
@FUZZ
@given(data=st.one_of(mutated(TRACK), mutated(FREE_DECAY)))
def test_mutated_study_files(folder, data):
    (folder / "vehicle.yaml").write_text(yaml.safe_dump(VEHICLE))
    _check(load_study, folder / "study.yaml", data)
