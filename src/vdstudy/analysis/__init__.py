"""Post-processing of case results: extremes per window, and each study kind's own analysis."""

from pathlib import Path

import pandas as pd

from vdstudy.analysis.comparison import comparison
from vdstudy.analysis.critical_damping import critical_damping_table
from vdstudy.analysis.sensitivity import sensitivities
from vdstudy.analysis.sweep import sweep_table


def _on_extremes(analysis):
    """An analysis of the extremes table, called with the results folder."""
    return lambda plan, results: analysis(plan, pd.read_csv(Path(results) / "extremes.csv"))


# Per study kind: the files its analysis writes into results/<study>/, and the function (plan, results folder)
# computing each.
ANALYSES = {
    "baseline": {},
    "sensitivity": {"sensitivity.csv": _on_extremes(sensitivities)},
    "variants": {"comparison.csv": _on_extremes(comparison)},
    "critical_damping": {"critical_damping.csv": _on_extremes(critical_damping_table)},
    "sweep": {"sweep.csv": sweep_table},
    "identification": {},  # its own job writes its tables (rules/identify.smk)
}
