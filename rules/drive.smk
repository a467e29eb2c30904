# A kind whose cases are decided while it runs (an identification: the fit decides where to simulate next)
# cannot plan them as jobs: one job per study, named after the kind's driver (e.g. `identify`), runs them in a
# process pool of `threads` simulations. Locally Snakemake scales `threads` down to --cores; on a cluster the job
# asks for that many CPUs on one node (docs/studies.md, "identification"); --config <kind>_threads=N changes it.
for job, kind in DRIVERS.items():

    rule:
        name:
            job
        input:
            get_study_inputs,
        output:
            [f"results/{{study}}/{name}" for name in kind.outputs],
        log:
            f"logs/{job}/{{study}}.log",
        benchmark:
            f"benchmarks/{job}/{{study}}.tsv"
        wildcard_constraints:
            study=studies_driven_by(kind),
        threads: int(config.get(f"{kind.name}_threads", kind.driver.threads))
        resources:
            mem_mb=lambda wildcards, threads, kind=kind: kind.driver.mem_mb_per_worker
            * (threads + 1),
            runtime=kind.driver.runtime_min,
        params:
            study=get_study_file,
            results=lambda wildcards: f"results/{wildcards.study}",
        run:
            shell(
                "{PYTHON:q} -m vdstudy drive --study {params.study:q} --results {params.results:q} "
                "--workers {threads} 2> {log:q}"
            )
