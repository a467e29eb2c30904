"""Post-processing shared by the kinds: extremes per window, the linear model's modes, the check of findings."""
