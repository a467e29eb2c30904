"""Tables of extremes in the papers' layout — obstacle,value,<channel>,... (value min or max) — as tidy rows.

Used for reference (measured) tables beside a study's results and for the targets of an identification.
"""

from __future__ import annotations

from pathlib import Path

import pandas as pd


def read_extremes_table(path: Path) -> pd.DataFrame:
    """Rows channel, window, extreme, measured (channel-major, then the file's row order); obstacle k is the
    window obstacle_k; '#' lines are comments."""
    table = pd.read_csv(path, comment="#")
    long = table.melt(id_vars=["obstacle", "value"], var_name="channel", value_name="measured")
    long["window"] = "obstacle_" + long["obstacle"].astype(str)
    return long.rename(columns={"value": "extreme"})[["channel", "window", "extreme", "measured"]]
