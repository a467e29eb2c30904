"""Report sections of the metrics layer that any kind can show: what each metric is (standard and edition), the
frequency-domain values beside the time-domain ones with their expected scatter, the channels' responses to the
road, and the frequency weightings used."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from vdstudy.comfort.weighting import WEIGHTINGS
from vdstudy.metrics import description
from vdstudy.metrics.iso2631 import weightings

TIME_DOMAIN = {"a_w": "iso2631", "load_ratio": "road_holding"}  # a spectral quantity's time-domain kind
CURVE = np.geomspace(0.05, 100.0, 400)  # [Hz] where the weighting curves are drawn


def metric_notes(plan) -> list[dict]:
    """Every metric of the study with what it is in words."""
    return [{"name": spec.name, "description": description(spec)} for spec in plan.loaded.study.metrics]


def _same_quantity(spectral, other) -> bool:
    return (
        other.kind == TIME_DOMAIN.get(spectral.quantity)
        and other.quantity == spectral.quantity
        and other.channels == spectral.channels
        and (
            spectral.quantity != "a_w" or (weightings(other), other.factors) == (weightings(spectral), spectral.factors)
        )
    )


def spectral_pairs(plan) -> list[tuple]:
    """(time-domain spec, spectral spec) pairs of the study's metrics that compute the same quantity."""
    specs = plan.loaded.study.metrics
    return [(t, s) for s in specs if s.kind == "spectral" for t in specs if _same_quantity(s, t)]


def spectral_comparison(plan, results) -> list[dict]:
    """Per pair of metrics and main case: the time-domain value, the spectral value, their difference in per cent
    and the expected scatter of the time-domain value (per cent, one standard deviation), in the study's first
    window (a random track has one)."""
    values = results.metrics.set_index(["case", "metric", "window"])["value"]
    window = plan.windows[0].name
    tables = []
    for time_spec, spectral_spec in spectral_pairs(plan):
        rows = []
        for case in (c.name for c in plan.cases if c.check is None):
            if not results.completed(case):
                continue
            entry = results.records[case]["spectral"]["metrics"][spectral_spec.name]
            ours, theirs = values[(case, time_spec.name, window)], entry["value"]
            rows.append(
                {
                    "case": case,
                    "time": ours,
                    "spectral": theirs,
                    "difference": 100 * (ours / theirs - 1) if np.isfinite(theirs) else None,
                    "scatter": 100 * entry["scatter"][window],
                    "invalid": entry.get("invalid"),
                }
            )
        unit = "m/s^2" if spectral_spec.quantity == "a_w" else "-"
        tables.append({"time": time_spec.name, "spectral": spectral_spec.name, "unit": unit, "rows": rows})
    return tables


def spectral_figure(plan, results, psd: bool) -> Figure | None:
    """Per spectral channel over frequency, one line per main case: the magnitude of its response to the road
    (channel unit per metre of profile), or with `psd` its PSD |H|² S_r (unit²/Hz); None without spectral
    metrics."""
    cases = [c.name for c in plan.cases if c.check is None and results.completed(c.name)]
    cases = [c for c in cases if "spectral" in results.records[c]]
    if not cases or (psd and "road_psd" not in results.records[cases[0]]["spectral"]["response"]):
        return None  # (records written before the road's PSD was kept have no PSD to plot)
    units = results.records[cases[0]]["spectral"]["response"]["units"]
    columns = min(2, len(units))  # two panels a row: five channels still fit one page
    rows = -(-len(units) // columns)
    figure = Figure(figsize=(7.0, 0.6 + 2.0 * rows), layout="constrained")
    grid = figure.subplots(rows, columns, sharex=True, squeeze=False)
    axes = grid.ravel()[: len(units)]
    for ax in grid.ravel()[len(units) :]:
        ax.set_visible(False)
    for case in cases:
        response = results.records[case]["spectral"]["response"]
        for ax, channel in zip(axes, units, strict=True):
            magnitude = np.asarray(response["channels"][channel])
            values = magnitude**2 * np.asarray(response["road_psd"]) if psd else magnitude
            ax.loglog(response["frequency_hz"], values, lw=0.9, label=case)
    for ax, (channel, unit) in zip(axes, units.items(), strict=True):
        label = plan.loaded.vehicle.channel(channel).label or channel
        ax.set_ylabel(f"{label}\n[({unit})²/Hz]" if psd else f"{label}\n[{unit}/m]")
        ax.grid(True, which="both", lw=0.3)
    for column in range(columns):  # the lowest panel of each column carries the frequency axis
        lowest = axes[[k for k in range(len(axes)) if k % columns == column][-1]]
        lowest.tick_params(labelbottom=True)
        lowest.set_xlabel("frequency [Hz]")
    figure.legend(*axes[0].get_legend_handles_labels(), loc="outside lower center", fontsize=6, ncol=3)
    return figure


def weighting_figure(plan) -> Figure | None:
    """|W(f)| of every frequency weighting the study's metrics use (EN 12299 uses Wb and Wd); None if none."""
    used = set()
    for spec in plan.loaded.study.metrics:
        if spec.kind == "iso2631" or (spec.kind == "spectral" and spec.quantity == "a_w"):
            used |= set(weightings(spec))
        if spec.kind == "en12299":
            used |= {"Wb", "Wd"}
    if not used:
        return None
    figure = Figure(figsize=(6.0, 3.2), layout="constrained")
    ax = figure.subplots()
    for name in sorted(used):
        ax.loglog(CURVE, np.abs(WEIGHTINGS[name].response(CURVE)), label=f"{name}: {WEIGHTINGS[name].title}")
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel("|W(f)|")
    ax.set_ylim(1e-2, 2.0)
    ax.grid(True, which="both", lw=0.3)
    ax.legend(fontsize=7)
    return figure


def comfort_sections(plan, results, svg) -> dict:
    """The sections above as template data; figures through `svg` (None where there is nothing to show)."""
    response, psd, weighting = (
        spectral_figure(plan, results, False),
        spectral_figure(plan, results, True),
        weighting_figure(plan),
    )
    return {
        "notes": metric_notes(plan),
        "comparisons": spectral_comparison(plan, results),
        "response": svg(response) if response is not None else None,
        "psd": svg(psd) if psd is not None else None,
        "weighting": svg(weighting) if weighting is not None else None,
    }
