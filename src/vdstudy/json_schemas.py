"""JSON Schemas of the vehicle and study files, for editors and for validating files outside Python.

Run ``python -m vdstudy.json_schemas [directory]`` (default ``schemas/``) after changing a model in
`vdstudy.schema` or a kind's settings; tests/test_schemas.py fails while the committed schemas/ are stale.

The schemas describe the files as users write them (pydantic's "validation" mode): quantities are unit
strings. Fields the loader fills in itself are left out (a table characteristic's `argument` and `value`, read
from its CSV file, are ``readOnly`` in the models), so with ``additionalProperties: false`` a file that writes
them is rejected. The pydantic models remain the authority: cross-field rules (names that must exist,
monotonic tables, units of channels) are checked only by `vdstudy.schema.vehicle_file.load_vehicle` and
`vdstudy.loading.load_study`.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from vdstudy.registry import study_model
from vdstudy.schema.vehicle import Vehicle

JSON_SCHEMA_DIALECT = "https://json-schema.org/draft/2020-12/schema"
SCHEMAS = {"vehicle.schema.json": Vehicle, "study.schema.json": study_model()}
DEFAULT_DIRECTORY = Path("schemas")


def schema_text(model) -> str:
    """The JSON Schema of `model` as written to disk: sorted keys, two-space indent, final newline."""
    schema = _without_read_only(model.model_json_schema(mode="validation"))
    schema["$schema"] = JSON_SCHEMA_DIALECT
    return json.dumps(schema, indent=2, sort_keys=True, ensure_ascii=False) + "\n"


def _without_read_only(node):
    """Drop read-only properties (computed by the loader, never written by users) from every object schema."""
    if isinstance(node, list):
        return [_without_read_only(item) for item in node]
    if not isinstance(node, dict):
        return node
    node = {key: _without_read_only(value) for key, value in node.items()}
    properties = node.get("properties")
    if node.get("type") == "object" and isinstance(properties, dict):
        read_only = {name for name, sub in properties.items() if isinstance(sub, dict) and sub.get("readOnly")}
        node["properties"] = {name: sub for name, sub in properties.items() if name not in read_only}
        if "required" in node:
            node["required"] = [name for name in node["required"] if name not in read_only]
    return node


def write_schemas(directory: Path) -> list[Path]:
    """Write vehicle.schema.json and study.schema.json into `directory` (created if missing)."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    written = []
    for filename, model in SCHEMAS.items():
        path = directory / filename
        path.write_text(schema_text(model), encoding="utf-8")
        written.append(path)
    return written


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    if len(args) > 1 or any(a in ("-h", "--help") for a in args):
        print("usage: python -m vdstudy.json_schemas [directory]   (default: schemas/)", file=sys.stderr)
        return 2
    for path in write_schemas(Path(args[0]) if args else DEFAULT_DIRECTORY):
        print(path)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
