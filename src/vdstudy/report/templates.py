"""The one jinja2 environment of all reports and the style sheet they inline (reports/ beside src/)."""

from __future__ import annotations

from pathlib import Path

from jinja2 import Environment, FileSystemLoader, StrictUndefined
from markupsafe import Markup

REPORTS = Path(__file__).resolve().parents[3] / "reports"


def environment(*folders: Path) -> Environment:
    """The one jinja2 environment of all reports (autoescaped, undefined names are errors); templates are found
    in reports/templates, then in `folders` (a kind of another package brings its own, extending base.html.j2)."""
    return Environment(
        loader=FileSystemLoader([REPORTS / "templates", *folders]),
        autoescape=True,
        undefined=StrictUndefined,
        trim_blocks=True,
        lstrip_blocks=True,
        keep_trailing_newline=True,
    )


def stylesheet() -> Markup:
    """reports/css/report.css, to inline in a document (screen and print rules)."""
    return Markup((REPORTS / "css" / "report.css").read_text(encoding="utf-8"))
