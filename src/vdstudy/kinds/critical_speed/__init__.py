"""Kind `critical_speed`: the running speed at which a rail vehicle starts to hunt, per vehicle variant.

Analysis (kinds/critical_speed/analysis.py): the linearized model's least-damped oscillatory mode over the
search range of speeds, its damping bisected to the speed where it turns unstable; cases: free runs at the
block's check speeds from a lateral offset, whose growth or decay rate is compared with the eigenvalues'.
"""

from __future__ import annotations

from pathlib import Path

from vdstudy.cases import Case, variant_speed_cases
from vdstudy.kinds.critical_speed.settings import CriticalSpeed
from vdstudy.registry import StudyKind
from vdstudy.schema.checks import check_offsets, with_variants
from vdstudy.schema.errors import InputError
from vdstudy.schema.vehicle import JointCoordinateChannel, RelativeDisplacementChannel, channel_dimension


def cases(baseline: Case, loaded) -> list[Case]:
    """Every variant × check speed: a free run from the block's offsets."""
    settings = loaded.study.critical_speed
    return variant_speed_cases(baseline, settings.variants, settings.speeds)


def check(path: Path, loaded):
    """Variants of the vehicle, offsets of its joints, a monitored displacement channel to judge the runs by."""
    settings = loaded.study.critical_speed
    loaded = with_variants(path, loaded, settings.variants, "critical_speed.variants")
    check_offsets(path, loaded, settings.offsets, "critical_speed.offsets")
    if settings.channel not in loaded.channels:
        raise InputError(f"{path}: critical_speed.channel: {settings.channel!r} is not monitored (channels:)")
    channel = loaded.vehicle.channel(settings.channel)
    if not isinstance(channel, JointCoordinateChannel | RelativeDisplacementChannel) or (
        channel_dimension(channel, loaded.vehicle) != "length"
    ):
        raise InputError(
            f"{path}: critical_speed.channel: {settings.channel!r} must be a displacement (a relative_displacement "
            "or a translational joint_coordinate channel): its growth is judged against linear_amplitude"
        )
    return loaded


KIND = StudyKind(
    name="critical_speed",
    description="the hunting (critical) speed by eigenvalues, checked by free runs at chosen speeds",
    settings=CriticalSpeed,
    check=check,
    cases=cases,
    offsets=lambda loaded, case: loaded.study.critical_speed.offsets,
    analyses={
        "critical_speed.csv": "vdstudy.kinds.critical_speed.analysis:critical_speed_csv",
        "free_runs.csv": "vdstudy.kinds.critical_speed.analysis:free_runs_csv",
        "stability.csv": "vdstudy.kinds.critical_speed.analysis:stability_csv",
    },
    report="vdstudy.kinds.critical_speed.report:report_sections",
    starts_itself="whose free runs start from the block's offsets",
    duration=lambda settings: settings.duration,
    sets_speed=lambda settings: True,
)
