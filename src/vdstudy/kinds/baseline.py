"""Kind `baseline`: one case of the vehicle as it is; its extremes per window beside a reference table."""

from vdstudy.registry import StudyKind
from vdstudy.schema.checks import check_extremes_reference

KIND = StudyKind(
    name="baseline",
    description="the vehicle as it is: extremes per window, beside a reference table",
    check=check_extremes_reference,
    report="vdstudy.report.sections:baseline_sections",
)
