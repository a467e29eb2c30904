"""Input files read and validated, with every failure as `<file>: <key path>: <what is wrong>`."""

from __future__ import annotations

import json
import re
from pathlib import Path

import yaml
from pydantic import ValidationError


class InputError(ValueError):
    """Invalid input file: the message names the file, the key and what is wrong."""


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


# Vehicle-level cross-checks name what they are about: "joint 'front': parent 'x' is not a body".
_SECTIONS = {
    "body": "bodies",
    "joint": "joints",
    "force element": "force_elements",
    "channel": "channels",
    "parameter group": "parameter_groups",
    "variant": "variants",
}
_NAMED = re.compile(r"^(?P<what>body|joint|force element|channel|parameter group|variant) '(?P<name>[^']*)'")
_TWICE = re.compile(r"^(?P<section>[a-z_]+): the name '(?P<name>[^']*)' is used twice")
_RESERVED = re.compile(r"^'(?P<name>[^']*)' is reserved and cannot name a body")


def _find_value(node, value, parts: list) -> list | None:
    """Key path below `node` of the first string equal to `value` (names excluded)."""
    items = node.items() if isinstance(node, dict) else enumerate(node) if isinstance(node, list) else ()
    for key, child in items:
        if key == "name":
            continue
        if child == value:
            return [*parts, key]
        found = _find_value(child, value, [*parts, key])
        if found:
            return found
    return None


def _index_of(data: dict, section: str, name: str, last: bool = False) -> int | None:
    items = data.get(section)
    if not isinstance(items, list):
        return None
    hits = [i for i, item in enumerate(items) if isinstance(item, dict) and item.get("name") == name]
    return (hits[-1] if last else hits[0]) if hits else None


def _refine(parts: list, node, message: str, data) -> tuple[list, str]:
    """Point a model-level message at the key it is about; strip what the key path then says."""
    if not parts and isinstance(data, dict):
        if match := _TWICE.match(message):
            i = _index_of(data, match["section"], match["name"], last=True)
            if i is not None:
                return [match["section"], i, "name"], message[match.end("section") + 2 :]
        if match := _RESERVED.match(message):
            i = _index_of(data, "bodies", match["name"])
            if i is not None:
                return ["bodies", i, "name"], message
        if match := _NAMED.match(message):
            section = _SECTIONS[match["what"]]
            i = _index_of(data, section, match["name"])
            if i is not None:
                item = data[section][i]
                # the key holding the last value the message quotes, e.g. parent 'chassis' → .parent
                found = [_find_value(item, q, []) for q in re.findall(r"'([^']*)'", message[match.end() :])]
                below = next((f for f in reversed(found) if f), [])
                return [section, i, *below], message
        first = message.split(" ", 1)[0]
        if (first in data and first in _SECTIONS.values()) or message.startswith(f"{first} is required"):
            return [first], message
        if (block := re.search(r"\b([a-z_]+): block", message)) and block[1] in data:  # "a sensitivity: block ..."
            return [block[1]], message
    if isinstance(node, dict):
        if message.startswith("table file ") and "file" in node:
            return [*parts, "file"], message
        first = re.match(r"[a-z_]+", message)
        if first and len(first[0]) > 1 and first[0] in node and message[first.end() : first.end() + 1] == " ":
            return [*parts, first[0]], message
    return parts, message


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
        parts, node = _walk(loc, data)
        parts, message = _refine(parts, node, _describe(error), data)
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
    if not isinstance(data, dict):
        raise InputError(f"{path}: expected a mapping of keys at the top level")
    return data


def validate_file(model, path: Path, data: dict):
    """`data` of the file at `path` validated as `model` (tables relative to the file's folder)."""
    try:
        return model.model_validate(data, context={"base_dir": str(path.parent)})
    except ValidationError as exc:
        raise InputError("\n".join(f"{path}: {line}" for line in error_lines(exc.errors(), data))) from None
