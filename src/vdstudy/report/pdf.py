"""The PDF of a report: the same HTML rendered by WeasyPrint with the stylesheet's print rules (A4).

Each inline figure goes to WeasyPrint as an SVG image (`<img src="data:image/svg+xml;base64,...">`), drawn by
the same SVG renderer: inline, its thousands of nodes would also be parsed as HTML and given CSS styles, which
cost a quarter of the PDF's time (the Morris study's report: 13.0 s → 9.4 s, the comfort study's 11.2 s → 9.5 s).
"""

from __future__ import annotations

import base64
import re
from pathlib import Path

from vdstudy.files import atomic_write

_INLINE_SVG = re.compile(r"<svg\b.*?</svg>", re.DOTALL)


def _svg_image(match: re.Match) -> str:
    data = base64.b64encode(match.group(0).encode()).decode("ascii")
    return f'<img class="svg" alt="" src="data:image/svg+xml;base64,{data}">'


def figures_as_images(html: str) -> str:
    """`html` with every inline <svg> element (a matplotlib figure, vdstudy.report.figures) as an SVG image."""
    return _INLINE_SVG.sub(_svg_image, html)


def write_pdf(html: str, path: Path) -> None:
    """Render the self-contained report `html` to a PDF at `path` (figures stay vector)."""
    # imported here: WeasyPrint loads pango at import, which only the report job needs
    from weasyprint import HTML

    document = HTML(string=figures_as_images(html), base_url=str(path.parent)).render()
    atomic_write(path, lambda p: document.write_pdf(p))
