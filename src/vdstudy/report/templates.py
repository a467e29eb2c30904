"""The one jinja2 environment of all reports and the style sheet they inline (reports/ beside src/)."""

from __future__ import annotations

import math
from pathlib import Path

from jinja2 import Environment, FileSystemLoader, StrictUndefined
from markupsafe import Markup

REPORTS = Path(__file__).resolve().parents[3] / "reports"


def environment(*folders: Path) -> Environment:
    """The one jinja2 environment of all reports (autoescaped, undefined names are errors); templates are found
    in reports/templates, then in `folders` (a kind of another package brings its own, extending base.html.j2)."""
    env = Environment(
        loader=FileSystemLoader([REPORTS / "templates", *folders]),
        autoescape=True,
        undefined=StrictUndefined,
        trim_blocks=True,
        lstrip_blocks=True,
        keep_trailing_newline=True,
    )
    env.filters["significant"] = significant
    env.filters["breakable"] = breakable
    return env


def breakable(name: str) -> str:
    """`name` with a zero-width space after each '_' and '@', where a narrow table header may wrap it
    ('Sha_front@rebound')."""
    return name.replace("_", "_\u200b").replace("@", "@\u200b")


def significant(value: float | None, digits: int = 3) -> str:
    """`value` with `digits` significant digits in fixed notation (6.3 → '6.30', 157.4 → '157', 1234 → '1234',
    0.01234 → '0.0123'); '—' for None or NaN. A report's precision follows the number, not a fixed decimal."""
    if value is None or not math.isfinite(value):
        return "—"
    if value == 0:
        return f"{0:.{digits - 1}f}"
    rounded = float(f"{value:.{digits - 1}e}")  # 0.0099999 → 0.0100: the exponent after rounding
    if abs(rounded) >= 10 ** (digits - 1):
        return f"{value:.0f}"
    decimals = max(0, digits - 1 - math.floor(math.log10(abs(rounded))))
    return f"{rounded:.{decimals}f}"


def stylesheet() -> Markup:
    """reports/css/report.css, to inline in a document (screen and print rules)."""
    return Markup((REPORTS / "css" / "report.css").read_text(encoding="utf-8"))
