# A simulate job hands its case to the run's warm worker processes (vdstudy.workers: one per core, imports paid
# once per worker, not per job); under the local profile run: blocks execute in threads of this process.
rule simulate:
    input:
        get_case_inputs,
    output:
        histories="results/{study}/cases/{case}.parquet",
        record="results/{study}/cases/{case}.json",
    log:
        "logs/simulate/{study}/{case}.log",
    benchmark:
        "benchmarks/simulate/{study}/{case}.tsv"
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
