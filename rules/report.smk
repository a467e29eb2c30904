rule report:
    input:
        extremes=get_extremes,
        analysis=get_analysis_outputs,
        records=get_case_records,
        histories=get_case_histories,
        study=get_study_inputs,
    output:
        html=report(
            "results/{study}/report.html",
            category="Studies",
            subcategory="HTML",
            caption="../reports/caption.rst",
        ),
        pdf=report(
            "results/{study}/report.pdf",
            category="Studies",
            subcategory="PDF",
            caption="../reports/caption.rst",
        ),
        summary="results/{study}/summary.json",
    log:
        "logs/report/{study}.log",
    params:
        study=get_study_file,
        results=lambda wildcards: f"results/{wildcards.study}",
    run:
        command_in_worker(
            workflow.cores,
            ["report", "--study", params.study, "--results", params.results]
            + [
                "--out",
                output.html,
                "--pdf",
                output.pdf,
                "--summary",
                output.summary,
            ],
            log[0],
        )


# The run's index: every study of this run, its kind, status and links to its reports. Its own process, once per
# run: on a cluster this local rule runs in the Snakemake process that submits the jobs, which has no core count
# for a worker pool.
rule index:
    input:
        reports=expand(
            "results/{study}/report.{format}", study=PLANS, format=("html", "pdf")
        ),
        summaries=expand("results/{study}/summary.json", study=PLANS),
    output:
        "results/index.html",
    log:
        "logs/index.log",
    params:
        studies=list(PLANS),
    run:
        shell(
            "{PYTHON:q} -m vdstudy index --results results --out {output:q} {params.studies:q} 2> {log:q}"
        )
