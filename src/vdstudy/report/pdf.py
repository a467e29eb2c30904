"""The PDF of a report: the same HTML rendered by WeasyPrint with the stylesheet's print rules (A4)."""

from __future__ import annotations

import logging
import re
from pathlib import Path

from vdstudy.files import atomic_write

# WeasyPrint's HTML cascade warns about the SVG presentation properties of inline figures (stroke, fill, ...),
# which its SVG renderer then applies: noise that would hide real warnings in the report's log.
_SVG_PROPERTY = re.compile(r"Ignored `(fill|stroke)[-a-z]*:.*unknown property")


def _not_svg_property(record: logging.LogRecord) -> bool:
    return not _SVG_PROPERTY.search(record.getMessage())


def write_pdf(html: str, path: Path) -> None:
    """Render the self-contained report `html` to a PDF at `path` (figures stay vector: inline SVG)."""
    # imported here: WeasyPrint loads pango at import, which only the report job needs
    from weasyprint import HTML

    logger = logging.getLogger("weasyprint")
    logger.addFilter(_not_svg_property)
    try:
        document = HTML(string=html, base_url=str(path.parent)).render()
    finally:
        logger.removeFilter(_not_svg_property)
    atomic_write(path, lambda p: document.write_pdf(p))
