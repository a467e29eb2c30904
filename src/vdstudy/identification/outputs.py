"""The files an identification study's job writes into results/<study>/ (light: the Snakefile imports it)."""

IDENTIFICATION_OUTPUTS = (
    "identification.csv",  # stage, parameter, group, part, initial, identified, lower, upper, std_error, ci, at_bound
    "identification_targets.csv",  # every target: measured, model at initial / identified / tighter accuracy
    "identification_history.csv",  # per objective evaluation and parameter: cost, best cost so far, factor
    "identification_correlation.csv",  # per stage: correlation of every pair of estimates
    "identification.json",  # per stage: termination, cost, σ, evaluations, simulations, wall time
)
