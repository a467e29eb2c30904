"""Kind `baseline`: one case of the vehicle as it is; its extremes per window beside a reference table."""

from vdstudy.registry import StudyKind

KIND = StudyKind(
    name="baseline",
    description="the vehicle as it is: extremes per window, beside a reference table",
    report="vdstudy.report.sections:baseline_sections",
)
