"""The committed JSON Schemas in schemas/ match the pydantic models and accept the shipped vehicle files."""

from __future__ import annotations

import json
from pathlib import Path

import jsonschema
import pytest
import yaml

from vdstudy.json_schemas import write_schemas

ROOT = Path(__file__).resolve().parents[1]
COMMITTED = ROOT / "schemas"


def _schema(name: str) -> dict:
    return json.loads((COMMITTED / name).read_text(encoding="utf-8"))


def test_committed_schemas_are_up_to_date(tmp_path):
    written = write_schemas(tmp_path)
    assert sorted(p.name for p in written) == ["study.schema.json", "vehicle.schema.json"]
    for path in written:
        committed = COMMITTED / path.name
        assert committed.is_file(), "schemas/ is stale: run python -m vdstudy.json_schemas"
        assert path.read_bytes() == committed.read_bytes(), "schemas/ is stale: run python -m vdstudy.json_schemas"


@pytest.mark.parametrize("name", ["vehicle.schema.json", "study.schema.json"])
def test_schemas_are_valid_json_schemas(name):
    jsonschema.Draft202012Validator.check_schema(_schema(name))


def test_quarter_car_validates_against_the_vehicle_schema():
    data = yaml.safe_load((ROOT / "vehicles" / "quarter_car.yaml").read_text())
    jsonschema.Draft202012Validator(_schema("vehicle.schema.json")).validate(data)


def test_vehicle_schema_rejects_an_unknown_key_and_a_written_table_column():
    validator = jsonschema.Draft202012Validator(_schema("vehicle.schema.json"))
    data = yaml.safe_load((ROOT / "vehicles" / "quarter_car.yaml").read_text())
    data["bodies"][0]["mas"] = data["bodies"][0].pop("mass")
    assert not validator.is_valid(data)
    data = yaml.safe_load((ROOT / "vehicles" / "quarter_car.yaml").read_text())
    # argument/value of a table are read from its CSV file by the loader, never written in the vehicle file
    data["force_elements"][0]["stiffness"] = {"kind": "table", "file": "data/x.csv", "argument": [0.0, 1.0]}
    assert not validator.is_valid(data)
    data["force_elements"][0]["stiffness"] = {"kind": "table", "file": "data/x.csv"}
    assert validator.is_valid(data)


def test_main_writes_into_the_given_directory(tmp_path, capsys):
    from vdstudy.json_schemas import main

    assert main([str(tmp_path / "out")]) == 0
    assert (tmp_path / "out" / "vehicle.schema.json").is_file()
    assert (tmp_path / "out" / "study.schema.json").is_file()
