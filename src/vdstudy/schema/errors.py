"""Input files read and validated, with every failure as `<file>: <key path>: <what is wrong>`."""

from __future__ import annotations

import json
import re
from pathlib import Path

import yaml
from pydantic import ValidationError


class InputError(ValueError):
    """Invalid input file: the message names the file, the key and what is wrong."""


class LocatedError(ValueError):
    """A validator's failure that says where it is: `key`, the key path below the model being validated
    (e.g. ('joints', 2, 'parent') of a vehicle). The message lines put it after the model's own location."""

    def __init__(self, key: tuple, message: str):
        super().__init__(message)
        self.key = tuple(key)


def _walk(loc: tuple, data) -> tuple[list, object]:
    """The user's key path of a pydantic error location, and the part of the file it points at.

    Pydantic inserts its own names into locations (discriminator tags such as 'linear', model names such as
    'SpringTable', 'tagged-union[...]', 'function-after[...]'). A location part is kept when it is a key or an
    index of the data at that point, or when it names a key that is missing there (lower-case field names).
    """
    parts: list = []
    node = data
    for part in loc:
        if isinstance(node, list) and isinstance(part, int):
            parts.append(part)
            node = node[part] if 0 <= part < len(node) else None
        elif isinstance(node, dict) and part in node:
            parts.append(part)
            node = node[part]
        elif isinstance(part, str) and (
            (isinstance(node, dict) and part == node.get("kind")) or not part.isidentifier() or not part.islower()
        ):
            continue  # a pydantic-internal name, not a key of the file
        else:
            parts.append(part)
            node = None
    return parts, node


def _format_path(parts: list) -> str:
    path = ""
    for part in parts:
        if not isinstance(part, str):
            path += f"[{part}]"
            continue
        key = part if re.fullmatch(r"[\w+-]+", part) else json.dumps(part)  # e.g. "a: b", "\u2028"
        path += f".{key}" if path else key
    return path or "(top level)"


def _short(value) -> str:
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def _describe(error: dict) -> str:
    """What is wrong, in the file's terms (no pydantic type names)."""
    kind, message = error["type"], error["msg"].removeprefix("Value error, ")
    if kind == "extra_forbidden":
        return "unknown key (check its spelling against docs/ and schemas/)"
    if kind == "union_tag_invalid":
        return f"unknown kind {error['ctx']['tag']!r}; {error['ctx']['expected_tags']} are known"
    if kind == "union_tag_not_found":
        return "required key 'kind' is missing (it says which kind of item this is)"
    if kind == "missing":
        return "required key is missing"
    if kind == "literal_error":
        return f"{_short(error['input'])} is not allowed; expected {error['ctx']['expected']}"
    if kind in ("model_type", "model_attributes_type", "dict_type"):
        return f"expected a mapping of keys, got {_short(error['input'])}"
    if kind in ("tuple_type", "list_type"):
        return f"expected a list, got {_short(error['input'])}"
    if kind == "too_short":
        return f"needs at least {error['ctx']['min_length']} item(s)"
    if message.startswith("Input should"):
        return f"{message} (got {_short(error['input'])})"
    return message


def error_lines(errors: list[dict], data) -> list[str]:
    """`<key path>: <what is wrong>` for every error, without duplicates and follow-on errors."""
    lines = []
    for error in errors:
        loc = error["loc"]
        # a list whose item failed also reports itself as too short ("after validation"): that is noise
        if error["type"] == "too_short" and any(
            other is not error and other["loc"][: len(loc)] == loc and len(other["loc"]) > len(loc) for other in errors
        ):
            continue
        parts, _ = _walk(loc, data)
        located = (error.get("ctx") or {}).get("error")
        if isinstance(located, LocatedError):
            parts, message = [*parts, *located.key], str(located)
        else:
            message = _describe(error)
        lines.append(f"{_format_path(parts)}: {message}")
    return list(dict.fromkeys(lines))


def read_yaml(path: Path) -> dict:
    """The mapping at the top of a YAML file; InputError if the file is missing, not YAML or not a mapping."""
    if not path.is_file():
        raise InputError(f"{path}: file does not exist")
    try:
        data = yaml.safe_load(path.read_text())
    except yaml.YAMLError as exc:
        raise InputError(f"{path}: not valid YAML ({exc})") from None
    if data is None:
        raise InputError(f"{path}: the file is empty (or holds only comments)")
    if not isinstance(data, dict):
        raise InputError(f"{path}: expected a mapping of keys at the top level")
    return data


def validate_file(model, path: Path, data: dict):
    """`data` of the file at `path` validated as `model` (tables relative to the file's folder)."""
    try:
        return model.model_validate(data, context={"base_dir": str(path.parent)})
    except ValidationError as exc:
        raise InputError("\n".join(f"{path}: {line}" for line in error_lines(exc.errors(), data))) from None
