"""Report figures as inline SVG text, byte-identical between runs (fixed hash salt, no date)."""

from __future__ import annotations

import io
from collections.abc import Sequence

import matplotlib
import pandas as pd
from matplotlib.figure import Figure

from vdstudy.cases import Window
from vdstudy.report.tables import obstacle_label

QUANTITY = {
    "element_deflection": "deflection",
    "element_velocity": "velocity",
    "element_force": "force",
    "relative_displacement": "displacement",
    "joint_coordinate": "coordinate",
    "acceleration": "acceleration",
}


def svg_text(figure: Figure) -> str:
    """The figure as an <svg> element (no XML prolog), reproducible byte for byte."""
    buffer = io.StringIO()
    # no <metadata> block: it would carry a date, the matplotlib version and external URIs
    with matplotlib.rc_context({"svg.hashsalt": "vdstudy", "svg.fonttype": "path"}):
        figure.savefig(buffer, format="svg", metadata=dict.fromkeys(("Date", "Creator", "Format", "Type")))
    text = buffer.getvalue()
    return text[text.index("<svg") :]


def time_histories(
    histories: pd.DataFrame, channels: Sequence, windows: Sequence[Window], legend: str = "simulation"
) -> Figure:
    """One subplot per channel over a shared time axis [s], in the channel's unit; lines at window starts.

    `histories` has time_s and one column per channel; `channels` are the vehicle's channel models (name,
    label, unit, kind); `legend` names the curves (e.g. the case). Laid out like Fig. 5 of the 2008 paper
    (air-spring deflections), obstacles named as in its Table 1.
    """
    figure = Figure(figsize=(7.0, 1.6 * len(channels) + 0.6), layout="constrained")
    axes = figure.subplots(len(channels), 1, sharex=True, squeeze=False)[:, 0]
    time = histories["time_s"]
    for ax, channel in zip(axes, channels, strict=True):
        label = channel.label or channel.name
        ax.plot(time, histories[channel.name], color="black", linewidth=0.8, label=legend)
        ax.set_title(label, loc="left", fontsize="medium")
        ax.set_ylabel(f"{QUANTITY[channel.kind]} [{channel.unit}]")
        ax.grid(True, linewidth=0.3, color="0.8")
        for window in windows:
            ax.axvline(window.start, color="0.4", linestyle="--", linewidth=0.7, label="front axle reaches obstacle")
    obstacles = axes[0].secondary_xaxis("top")
    obstacles.set_xticks(
        [w.start for w in windows],
        labels=[obstacle_label(k) for k in range(1, len(windows) + 1)],
        fontsize="small",
    )
    handles, labels = axes[0].get_legend_handles_labels()
    figure.legend(handles[:2], labels[:2], loc="outside upper right", ncols=2, fontsize="small", frameon=False)
    axes[-1].set_xlabel("time [s]")
    axes[-1].set_xlim(time.iloc[0], time.iloc[-1])
    return figure
