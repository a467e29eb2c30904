"""Study kinds: the registry that maps a study file's `kind:` to the module owning everything about that kind.

A kind is a `StudyKind`: its settings block, its cross-file checks, its expansion into cases, the files its
analysis writes, its report sections and template. The core (loader, plan, rules, report shell, index) asks the
registry and names no kind. The built-in kinds are the packages of vdstudy.kinds listed in BUILT_IN; other
packages add kinds through the entry-point group `vdstudy.kinds` (each entry point names a StudyKind object),
see docs/extending.md. A kind's package must stay light to import (pydantic models and plain functions): every
job imports it. Its analysis, report and driver functions are named as 'module:function' strings and imported
only by the job that calls them.
"""

from __future__ import annotations

import functools
import importlib
from collections.abc import Callable
from dataclasses import dataclass, field
from importlib.metadata import entry_points
from pathlib import Path
from typing import Any, Literal

from pydantic import Field, create_model, model_validator

from vdstudy.schema.errors import LocatedError
from vdstudy.schema.study import StudyFields

ENTRY_POINT_GROUP = "vdstudy.kinds"
BUILT_IN = (
    "baseline",
    "sensitivity",
    "variants",
    "critical_damping",
    "critical_speed",
    "curving",
    "sweep",
    "identification",
    "global_sensitivity",
    "uncertainty",
    "optimization",
)


def _no_check(path: Path, loaded):
    return loaded


def _no_groups(settings) -> list[str]:
    return []


def _main_case_only(baseline, loaded) -> list:
    return [baseline]


@dataclass(frozen=True)
class Driver:
    """A kind whose cases are decided while it runs (e.g. a fit): one job per study runs them in a pool.

    `job` names the Snakemake rule and its log folder; the rule runs `python -m vdstudy drive`, which calls `run`
    ('module:function') with (study file, results folder, workers). `threads` is the rule's default,
    `--config <kind>_threads=N` changes it; memory is asked per worker process plus one [MB], run time in minutes.
    """

    job: str
    run: str
    threads: int = 8
    mem_mb_per_worker: int = 600
    runtime_min: int = 120


@dataclass(frozen=True)
class StudyKind:
    """Everything the core needs of one study kind.

    name: the `kind:` value; settings: the pydantic model of its block (the study key of the same name), or None.
    check(path, loaded) → loaded: cross-file checks after the study and its vehicle are loaded (may load variants).
    cases(baseline, loaded) → cases: the study's main cases from its baseline case (the checks are added after).
    verified(main, loaded) → the main cases rerun as accuracy checks (default: the first; the kinematics check
    is always of the first alone).
    scaled_groups(settings) → parameter groups its cases scale (a variant the study runs must keep them).
    offsets(loaded, case) → the CoordinateOffset entries a case starts from, or None for the excitation's.
    check_plan: 'module:function' (plan) checking what needs the planned cases and windows (e.g. target files).
    data_files(loaded) → measured-data files of its block (inputs of its analysis, not of its cases).
    analyses: result file → 'module:function' computing it as a DataFrame from (plan, results folder).
    report: 'module:function' (plan, results) → the sections its template reads; template: its file name
    (default '<name>.html.j2'), in reports/templates or in template_folder (a kind of another package).
    statuses: 'module:function' (results folder) → {part: status} the index counts beside the cases, or None.
    driver: set for a kind whose cases are decided while it runs; outputs: the files its driver writes.
    starts_itself: words on how its cases start moving when it needs no excitation (e.g. from modes), or None;
    duration(settings) → then the run length [s] of its cases.
    sets_speed(settings) → whether its block gives the cases their speed (a speed axis), so none is needed;
    speed_hint: words on where it takes the speed from, for the message when a speed is missing.
    """

    name: str
    description: str
    report: str
    settings: type | None = None
    check: Callable = _no_check
    cases: Callable = _main_case_only
    verified: Callable = lambda main, loaded: main[:1]
    scaled_groups: Callable = _no_groups
    offsets: Callable = lambda loaded, case: None
    check_plan: str | None = None
    data_files: Callable = lambda loaded: []
    analyses: dict[str, str] = field(default_factory=dict)
    statuses: str | None = None
    driver: Driver | None = None
    outputs: tuple[str, ...] = ()
    template: str | None = None
    template_folder: Path | None = None
    starts_itself: str | None = None
    duration: Callable[[Any], float] | None = None
    sets_speed: Callable[[Any], bool] = lambda settings: False
    speed_hint: str | None = None

    @property
    def template_file(self) -> str:
        return self.template or f"{self.name}.html.j2"

    @property
    def result_files(self) -> tuple[str, ...]:
        """The files its analysis or its driver writes into results/<study>/."""
        return self.outputs if self.driver else tuple(self.analyses)


def resolve(reference: str) -> Callable:
    """The function named by 'package.module:function' (or 'module:Class.method'), imported now, not when the
    name was written down (so a job imports only the functions it calls)."""
    module, _, name = reference.partition(":")
    return functools.reduce(getattr, name.split("."), importlib.import_module(module))


@functools.cache
def registry() -> dict[str, StudyKind]:
    """Every known kind by name: the built-in ones in BUILT_IN order, then those of installed entry points."""
    kinds = {name: importlib.import_module(f"vdstudy.kinds.{name}").KIND for name in BUILT_IN}
    for point in entry_points(group=ENTRY_POINT_GROUP):
        kind = point.load()
        if not isinstance(kind, StudyKind) or kind.name != point.name:
            raise TypeError(
                f"entry point {point.value!r} ({ENTRY_POINT_GROUP}) is not a StudyKind named {point.name!r}"
            )
        if kind.name in kinds:
            raise ValueError(f"study kind {kind.name!r} of {point.value!r} is already registered")
        kinds[kind.name] = kind
    return kinds


def study_kind(name: str) -> StudyKind:
    """The kind named `name` (a validated study's kind is always registered)."""
    return registry()[name]


def _kind_validators(kinds: dict[str, StudyKind]) -> dict:
    """The study-level checks that depend on the kinds: the excitation, the speed, the kind's block."""
    with_settings = [kind for kind in kinds.values() if kind.settings is not None]
    starting = [kind for kind in kinds.values() if kind.starts_itself]
    speed_hints = "".join(f" (or {kind.speed_hint})" for kind in kinds.values() if kind.speed_hint)

    def excitation_and_speed(study):
        if (study.excitation is None) != (study.kind in {kind.name for kind in starting}):
            exceptions = "; ".join(f"kind {kind.name} {kind.starts_itself}" for kind in starting)
            raise ValueError(f"excitation: required, except for {exceptions}")
        if study.driven and study.speed is None and not kinds[study.kind].sets_speed(study.block()):
            raise LocatedError(("speed",), f"speed is required to drive a track{speed_hints}")
        if study.speed is not None and study.speed <= 0:
            raise LocatedError(("speed",), "speed must be positive")
        return study

    def kind_block(study):
        for kind in with_settings:
            if study.kind == kind.name and getattr(study, kind.name) is None:
                raise LocatedError(("kind",), f"kind {kind.name} needs a {kind.name}: block (see docs/studies.md)")
            if study.kind != kind.name and getattr(study, kind.name) is not None:
                raise LocatedError((kind.name,), f"a {kind.name}: block belongs to kind {kind.name}, not {study.kind}")
        return study

    return {
        "_speed": model_validator(mode="after")(excitation_and_speed),
        "_kind_block": model_validator(mode="after")(kind_block),
    }


@functools.cache
def study_model() -> type[StudyFields]:
    """The pydantic model of a study file: the common fields, `kind:` one of the registered kinds, and one
    optional block per kind with settings, which only a study of that kind may (and must) have."""
    kinds = registry()
    return create_model(
        "Study",
        __base__=StudyFields,
        __doc__="A study file: the vehicle, the excitation, the speed, what to monitor, how to integrate, and the "
        "block of its kind.",
        __validators__=_kind_validators(kinds),
        kind=(
            Literal[tuple(kinds)],
            Field(description="; ".join(f"{kind.name}: {kind.description}" for kind in kinds.values())),
        ),
        **{kind.name: (kind.settings | None, None) for kind in kinds.values() if kind.settings is not None},
    )
