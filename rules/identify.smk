# An identification study is one job: the fit decides where to simulate next, so its cases cannot be planned
# as jobs. The job drives a process pool of `threads` simulations (the Jacobian columns of one iteration run
# side by side); locally Snakemake scales `threads` down to --cores, on a cluster the job asks for that many CPUs
# on one node (docs/studies.md, "identification"); --config identification_threads=N changes it.
rule identify:
    input:
        get_study_inputs,
    output:
        [f"results/{{study}}/{name}" for name in IDENTIFICATION_OUTPUTS],
    log:
        "logs/identify/{study}.log",
    benchmark:
        "benchmarks/identify/{study}.tsv"
    threads: int(config.get("identification_threads", 8))
    resources:
        mem_mb=lambda wildcards, threads: 600 * (threads + 1),
        runtime=120,
    params:
        study=get_study_file,
        results=lambda wildcards: f"results/{wildcards.study}",
    run:
        shell(
            "{PYTHON:q} -m vdstudy identify --study {params.study:q} --results {params.results:q} "
            "--workers {threads} 2> {log:q}"
        )
