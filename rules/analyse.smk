rule extremes:
    input:
        records=get_case_records,
        histories=get_case_histories,
        study=get_study_file,  # windows and case list; the cases themselves do not depend on the study file
    output:
        extremes="results/{study}/extremes.csv",
        metrics="results/{study}/metrics.csv",
    log:
        "logs/extremes/{study}.log",
    params:
        study=get_study_file,
        results=lambda wildcards: f"results/{wildcards.study}",
    run:
        command_in_worker(
            workflow.cores,
            ["extremes", "--study", params.study, "--results", params.results]
            + ["--out", output.extremes, "--metrics", output.metrics],
            log[0],
        )


# The study kind's own analysis of the extremes (e.g. sensitivity.csv of a sensitivity study).
rule analyse:
    input:
        extremes="results/{study}/extremes.csv",
        metrics="results/{study}/metrics.csv",
        study=get_study_file,
    output:
        "results/{study}/{analysis}.csv",
    log:
        "logs/analyse/{study}/{analysis}.log",
    wildcard_constraints:
        analysis="|".join(ANALYSIS_NAMES) or "no_analysis",
    params:
        study=get_study_file,
        results=lambda wildcards: f"results/{wildcards.study}",
    run:
        command_in_worker(
            workflow.cores,
            ["analyse", "--study", params.study, "--results", params.results]
            + ["--only", wildcards.analysis],
            log[0],
        )
