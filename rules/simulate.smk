# A simulate job hands its case to the run's warm worker processes (vdstudy.workers: one per core, imports paid
# once per worker, not per job); under the local profile run: blocks execute in threads of this process.
# No benchmark: in a thread, Snakemake's benchmark samples this process and all its children twice a second
# (35-45 % of Snakemake's own CPU time in a make run, none of it about the case); the case record has the
# case's wall and CPU time and the job's log its wall time.
# No input files: the vehicle file's and its tables' content is part of the fingerprint (vdstudy.plan), because
# Snakemake stats every ready job's inputs in every scheduling round (half its CPU time at 5,000 cases).
rule simulate:
    output:
        histories="results/{study}/cases/{case}.parquet",
        record="results/{study}/cases/{case}.json",
    log:
        "logs/simulate/{study}/{case}.log",
    resources:
        mem_mb=1000,
        runtime=30,
    params:
        study=get_study_file,
        fingerprint=get_case_fingerprint,
    run:
        simulate_in_worker(
            workflow.cores,
            params.study,
            wildcards.case,
            output.histories,
            output.record,
            log[0],
        )
