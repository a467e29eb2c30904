# From study files to reports: one simulate job per case, then extremes and the report per study.
# Default: every study in studies/; any other: snakemake --cores 2 --config studies=path/to/study.yaml


from snakemake.utils import min_version

min_version("9.0")


include: "rules/common.smk"
include: "rules/simulate.smk"
include: "rules/analyse.smk"
include: "rules/drive.smk"
include: "rules/report.smk"


# The console's last word: which cases of this run's studies did not complete, where to read why, the index.
onsuccess:
    from vdstudy.report.index import run_summary

    print(run_summary(Path("results"), list(PLANS)))


# On a cluster the index (one small HTML page from every study's summary) is written where Snakemake runs.
localrules:
    all,
    index,


# The reports are targets themselves, not only the index's inputs: Snakemake does not remake a missing
# intermediate file below an up-to-date target, so a deleted results/<study>/ would otherwise stay deleted.
rule all:
    default_target: True
    input:
        "results/index.html",
        expand("results/{study}/report.{format}", study=PLANS, format=("html", "pdf")),
