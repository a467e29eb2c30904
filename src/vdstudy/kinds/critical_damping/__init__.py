"""Kind `critical_damping`: the smallest total damping at which each mode's free oscillation is aperiodic.

Cases: every loading × mode × damper scale, one free oscillation each, started by the mode's offsets; analysis:
critical_damping.csv by free oscillation and by eigenvalues (kinds/critical_damping/analysis.py).
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

from vdstudy.cases import Case
from vdstudy.kinds.critical_damping.settings import CriticalDamping
from vdstudy.registry import StudyKind
from vdstudy.schema.checks import check_offsets, table_rows, with_variants
from vdstudy.schema.errors import InputError


def case_name(loading: str, mode: str, scale: float) -> str:
    """Case name of one free oscillation, e.g. 'empty.Z.x0.5'."""
    return f"{loading}.{mode}.x{scale:g}"


def cases(baseline: Case, loaded) -> list[Case]:
    """Every loading × mode × damping scale."""
    settings = loaded.study.critical_damping
    return [
        replace(
            baseline,
            name=case_name(loading, mode.name, scale),
            variant=loading,
            mode=mode.name,
            scales={settings.damping_group: scale},
        )
        for loading in settings.loadings
        for mode in settings.modes
        for scale in settings.scales
    ]


def offsets(loaded, case: Case):
    """A case starts from its mode's offsets."""
    return next(m.offsets for m in loaded.study.critical_damping.modes if m.name == case.mode)


def check(path: Path, loaded):
    """Loadings are variants of the vehicle, the damping group exists, each mode's offsets and channel fit."""
    settings = loaded.study.critical_damping
    loaded = with_variants(path, loaded, settings.loadings, "critical_damping.loadings", [settings.damping_group])
    groups = {g.name for g in loaded.vehicle.parameter_groups}
    if settings.damping_group not in groups:
        raise InputError(
            f"{path}: critical_damping.damping_group: {settings.damping_group!r} is not a parameter group of "
            f"{loaded.vehicle_path} (it has {sorted(groups)})"
        )
    for member in next(g for g in loaded.vehicle.parameter_groups if g.name == settings.damping_group).members:
        law = getattr(loaded.vehicle.element(member.element), member.law)
        if law.kind != "linear":
            raise InputError(
                f"{path}: critical_damping.damping_group: element {member.element!r} has a {law.kind} law; the "
                "total damping needs linear dampers"
            )
    for k, mode in enumerate(settings.modes):
        check_offsets(path, loaded, mode.offsets, f"critical_damping.modes[{k}].offsets")
        if mode.channel not in loaded.channels:
            raise InputError(f"{path}: critical_damping.modes[{k}].channel: {mode.channel!r} is not monitored")
    if loaded.reference_path is not None:
        check_reference_rows(path, loaded)
    return loaded


def check_reference_rows(path: Path, loaded) -> None:
    """Every row of the reference table (`loading,mode,…`) names a loading and a mode of the study."""
    settings = loaded.study.critical_damping
    where = f"{path}: reference.file: {loaded.reference_path},"
    header, *values = table_rows(loaded.reference_path) or [[]]
    rows = [dict(zip(header, row, strict=False)) for row in values]
    if rows and not {"loading", "mode"} <= set(rows[0]):
        raise InputError(f"{where} the header must have columns 'loading' and 'mode'")
    modes = [mode.name for mode in settings.modes]
    for number, row in enumerate(rows, start=1):
        if row["loading"] not in settings.loadings or row["mode"] not in modes:
            raise InputError(
                f"{where} data row {number}: loading {row['loading']!r}, mode {row['mode']!r} is not one the study "
                f"runs (loadings {list(settings.loadings)}, modes {modes})"
            )


KIND = StudyKind(
    name="critical_damping",
    description="the critical damping of free-oscillation modes, by free decay and by eigenvalues",
    settings=CriticalDamping,
    check=check,
    cases=cases,
    scaled_groups=lambda settings: [settings.damping_group],
    offsets=offsets,
    analyses={"critical_damping.csv": "vdstudy.kinds.critical_damping.analysis:critical_damping_csv"},
    report="vdstudy.kinds.critical_damping.report:report_sections",
    starts_itself="whose modes start the oscillation",
    duration=lambda settings: settings.duration,
)
