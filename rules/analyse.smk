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
    benchmark:
        "benchmarks/extremes/{study}.tsv"
    params:
        study=get_study_file,
        results=lambda wildcards: f"results/{wildcards.study}",
    run:
        shell(
            "{PYTHON:q} -m vdstudy extremes --study {params.study:q} --results {params.results:q} "
            "--out {output.extremes:q} --metrics {output.metrics:q} 2> {log:q}"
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
    benchmark:
        "benchmarks/analyse/{study}/{analysis}.tsv"
    wildcard_constraints:
        analysis="|".join(ANALYSIS_NAMES) or "no_analysis",
    params:
        study=get_study_file,
        results=lambda wildcards: f"results/{wildcards.study}",
    run:
        shell(
            "{PYTHON:q} -m vdstudy analyse --study {params.study:q} --results {params.results:q} "
            "--only {wildcards.analysis:q} 2> {log:q}"
        )
