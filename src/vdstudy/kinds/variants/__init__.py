"""Kind `variants`: named variants of the vehicle file run side by side, against a reference (measured) table.

Cases: one per variant (the checks rerun the first); analysis: comparison.csv (kinds/variants/analysis.py).
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

from vdstudy.cases import Case
from vdstudy.kinds.variants.settings import Variants
from vdstudy.registry import StudyKind
from vdstudy.schema.checks import check_channel_groups, check_extremes_reference, check_monitored, with_variants
from vdstudy.schema.errors import InputError


def cases(baseline: Case, loaded) -> list[Case]:
    """One case per variant, named after it."""
    return [replace(baseline, name=name, variant=name) for name in loaded.study.variants.cases]


def check(path: Path, loaded):
    """The variants exist and keep the monitored channels; the findings select run variants and monitored
    channels, and a difference metric needs a reference table."""
    settings = loaded.study.variants
    loaded = with_variants(path, loaded, settings.cases, "variants.cases")
    for k, finding in enumerate(settings.findings):
        for side in ("larger", "smaller"):
            selection = getattr(finding, side)
            for i, name in enumerate(selection.variants):
                if name not in settings.cases:
                    raise InputError(
                        f"{path}: variants.findings[{k}].{side}.variants[{i}]: {name!r} is not run by this study"
                    )
            check_monitored(path, loaded, selection.channels, f"variants.findings[{k}].{side}.channels")
        if finding.metric == "mean_absolute_difference" and loaded.study.reference is None:
            raise InputError(f"{path}: variants.findings[{k}].metric: mean_absolute_difference needs a reference table")
    check_channel_groups(path, "variants", settings.groups, loaded)
    return check_extremes_reference(path, loaded)


KIND = StudyKind(
    name="variants",
    description="variants of the vehicle file side by side, against a reference table",
    settings=Variants,
    check=check,
    cases=cases,
    analyses={"comparison.csv": "vdstudy.kinds.variants.analysis:comparison_csv"},
    report="vdstudy.kinds.variants.report:report_sections",
)
