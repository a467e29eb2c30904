"""The measured values a stage fits (and holds out): read from its data file, checked, as a tidy table."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from vdstudy.extremes_table import read_extremes_table
from vdstudy.kinds.identification.settings import Stage, TargetSelection
from vdstudy.schema.errors import InputError
from vdstudy.schema.vehicle import Vehicle, channel_dimension
from vdstudy.units import DIMENSIONS, REGISTRY, UnitError, si_factor, unit_scale

# `metric`: min or max (the channel's extreme), or the name of a metric of the study (channel empty)
EXTREMES = ("min", "max")
RATIO = "-"  # the unit of a ratio metric in metrics.csv
COLUMNS = ["target", "set", "channel", "window", "metric", "column", "unit", "measured", "to_target", "load"]


def read_targets(study_path: Path, key: str, stage: Stage, vehicle: Vehicle, windows: list[str]) -> pd.DataFrame:
    """One row per target of the stage: what the model value is (channel, window, metric: the extreme or a
    metric of the study, optional load [SI]), the measured value in `unit`, the factor from the model value (the
    channel's SI value, load / it, or the metric's value) to `unit`, and its set ('fit' or 'validate'). Raises
    InputError naming the file and key for anything that does not fit."""
    targets = stage.targets
    file = study_path.parent / targets.file
    try:
        table = pd.read_csv(file, comment="#")
    except (OSError, ValueError) as exc:
        raise InputError(f"{file}: cannot read the target table ({exc})") from None
    where = f"{study_path}: {key}.targets"
    reader = _extremes_targets if targets.layout == "extremes_table" else _column_targets
    rows = reader(table, file, where, targets, vehicle, windows)
    for row in rows:
        if row["window"] not in windows:
            raise InputError(f"{where}: target {row['target']!r}: window {row['window']!r} is not one of {windows}")
    frame = pd.DataFrame(rows, columns=[c for c in COLUMNS if c != "set"])
    fit = _selected(frame, targets.fit)
    validate = _selected(frame, targets.validate_on) if targets.validate_on is not None else fit & False
    if not fit.any():
        raise InputError(f"{where}.fit: selects no target (there are {list(frame['target'])})")
    if (fit & validate).any():
        both = list(frame.loc[fit & validate, "target"])
        raise InputError(f"{where}: targets {both} are selected both to fit and to validate")
    compared = "derived" if targets.validate_on is not None and targets.validate_on.derived else "validate"
    frame.insert(1, "set", np.where(fit, "fit", np.where(validate, compared, "")))
    return frame[frame["set"] != ""].reset_index(drop=True)


def _selected(frame: pd.DataFrame, selection: TargetSelection) -> pd.Series:
    chosen = pd.Series(True, index=frame.index)
    for field, column in (
        ("windows", "window"),
        ("channels", "channel"),
        ("extremes", "metric"),
        ("columns", "column"),
    ):
        values = getattr(selection, field)
        if values:
            chosen &= frame[column].isin(values)
    return chosen


def _extremes_targets(table, file, where, targets, vehicle, windows) -> list[dict]:
    """Every cell of an obstacle,value,<channel>,... table: the channel's extreme in window obstacle_k."""
    missing = {"obstacle", "value"} - set(table.columns)
    if missing:
        raise InputError(f"{file}: an extremes table needs the columns obstacle and value; missing {sorted(missing)}")
    wrong = sorted(set(table["value"]) - {"min", "max"})
    if wrong:
        raise InputError(f"{file}: column value: {wrong[0]!r} is neither min nor max")
    cells = read_extremes_table(file)
    conversions = {c: _conversion(where + ".unit", targets.unit, vehicle, c, None) for c in cells["channel"].unique()}
    return [
        {
            "target": f"{cell.window}.{cell.channel}.{cell.extreme}",
            "channel": cell.channel,
            "window": cell.window,
            "metric": cell.extreme,
            "column": cell.channel,
            "unit": targets.unit,
            "measured": float(cell.measured),
            "to_target": conversions[cell.channel],
            "load": np.nan,
        }
        for cell in cells.itertuples()
    ]


def _column_targets(table, file, where, targets, vehicle, windows) -> list[dict]:
    """The listed columns of the one row that matches `rows`."""
    chosen = pd.Series(True, index=table.index)
    for column, value in targets.rows.items():
        if column not in table.columns:
            raise InputError(f"{where}.rows: {file} has no column {column!r} (it has {list(table.columns)})")
        chosen &= table[column].astype(str) == str(value)
    if chosen.sum() != 1:
        raise InputError(f"{where}.rows: {dict(targets.rows)} matches {int(chosen.sum())} rows of {file}, not one")
    row = table[chosen].iloc[0]
    rows = []
    for i, spec in enumerate(targets.columns):
        key = f"{where}.columns[{i}]"
        for column in [spec.column] + ([spec.load.column] if spec.load else []):
            if column not in table.columns:
                raise InputError(f"{key}: {file} has no column {column!r} (it has {list(table.columns)})")
        load = _load_si(key, spec, row) if spec.load else np.nan
        to_target = (
            _metric_conversion(key + ".unit", spec.unit, spec.metric)
            if spec.metric
            else _conversion(key + ".unit", spec.unit, vehicle, spec.channel, spec.load)
        )
        rows.append(
            {
                "target": spec.column,
                "channel": spec.channel or "",
                "window": spec.window or (windows[0] if len(windows) == 1 else ""),
                "metric": spec.quantity,
                "column": spec.column,
                "unit": spec.unit,
                "measured": float(row[spec.column]),
                "to_target": to_target,
                "load": load,
            }
        )
    return rows


def _load_si(key: str, spec, row) -> float:
    try:
        return float(row[spec.load.column]) * si_factor(spec.load.unit)
    except UnitError as exc:
        raise InputError(f"{key}.load.unit: {exc}") from None


def _conversion(key: str, unit: str, vehicle: Vehicle, channel: str, load) -> float:
    """Factor from the model value in SI (channel value, or load / channel value) to `unit`, dimension-checked."""
    names = {c.name for c in vehicle.channels}
    if channel not in names:
        raise InputError(f"{key}: {channel!r} is not a channel of the vehicle (it has {sorted(names)})")
    dimension = channel_dimension(vehicle.channel(channel), vehicle)
    try:
        model = REGISTRY.Quantity(1.0, DIMENSIONS[dimension][1])
        if load is not None:
            model = REGISTRY.Quantity(1.0, load.unit) / model
        target = REGISTRY.Quantity(1.0, unit)
        if model.dimensionality != target.dimensionality:
            raise UnitError(f"{unit!r} does not fit channel {channel!r} ({model.units:~} expected)")
    except UnitError as exc:
        raise InputError(f"{key}: {exc}") from None
    except Exception as exc:  # pint's parse errors
        raise InputError(f"{key}: cannot parse the unit {unit!r} ({exc})") from None
    return 1.0 / si_factor(unit)


def _metric_conversion(key: str, unit: str, metric: str) -> float:
    """Factor from a ratio metric's value to `unit`: '-' or a dimensionless unit (e.g. 'percent')."""
    if unit == RATIO:
        return 1.0
    try:
        if not REGISTRY.Quantity(1.0, unit).dimensionless:
            raise UnitError(f"{unit!r} does not fit metric {metric!r}, a ratio ('-' or e.g. 'percent' expected)")
        return 1.0 / si_factor(unit)
    except UnitError as exc:
        raise InputError(f"{key}: {exc}") from None
    except Exception as exc:  # pint's parse errors
        raise InputError(f"{key}: cannot parse the unit {unit!r} ({exc})") from None


def model_values(targets: pd.DataFrame, metrics: pd.DataFrame, vehicle: Vehicle) -> np.ndarray:
    """The model's value of every target (in the target's unit) from one case's metrics table
    (vdstudy.metrics.table.case_metrics: its extremes, then the study's metrics)."""
    extremes = metrics.set_index(["metric", "window", "channel"])
    others = metrics.drop_duplicates(["metric", "window"]).set_index(["metric", "window"])
    values = []
    for target in targets.itertuples():
        if target.metric not in EXTREMES:
            values.append(others.loc[(target.metric, target.window), "value"] * target.to_target)
            continue
        row = extremes.loc[(target.metric, target.window, target.channel)]
        channel_si = row["value"] * unit_scale(row["unit"], channel_dimension(vehicle.channel(target.channel), vehicle))
        model_si = target.load / channel_si if np.isfinite(target.load) else channel_si
        values.append(model_si * target.to_target)
    return np.array(values)


def stage_targets(plan, k: int) -> pd.DataFrame:
    """The targets of identification stage k, checked against the plan's windows and the stage's vehicle."""
    stage = plan.loaded.study.identification.stages[k]
    vehicle = plan.loaded.vehicle_for(stage.variant)
    key = f"identification.stages[{k}]"
    return read_targets(plan.loaded.path, key, stage, vehicle, [w.name for w in plan.windows])


def check_targets(plan) -> None:
    """Read every stage's targets, so that a bad target file fails before any job runs."""
    for k in range(len(plan.loaded.study.identification.stages)):
        stage_targets(plan, k)
