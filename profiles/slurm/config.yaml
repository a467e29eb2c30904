# A SLURM cluster: every job is an sbatch job (snakemake-executor-plugin-slurm); docs/cluster.md.
# Run from a folder on a filesystem that the login node and every compute node share (results/, logs/, .snakemake/).
executor: slurm
jobs: 100 # jobs queued or running at once
keep-going: true
rerun-incomplete: true
printshellcmds: false
latency-wait: 60 # s to wait for an output file to appear on a shared filesystem with caching
# Your site's account and partition, if it needs them:
#   default-resources: {slurm_account: my_account, slurm_partition: my_partition}
# Without job accounting (no slurmdbd) add `--slurm-status-command squeue` (or set it here):
#   slurm-status-command: squeue
default-resources:
  mem_mb: 1000
  runtime: 10 # min
  cpus_per_task: 1
# Per rule, measured on the shipped studies (peak resident memory and wall time of one job, from the case
# records and the jobs' logs):
# one simulation is single-threaded (DESIGN.md); reports render with matplotlib and WeasyPrint.
set-resources:
  simulate: {mem_mb: 1000, runtime: 30, cpus_per_task: 1} # ~400 MB, seconds to a few minutes per case
  extremes: {mem_mb: 1000, runtime: 10, cpus_per_task: 1}
  analyse: {mem_mb: 1000, runtime: 10, cpus_per_task: 1}
  report: {mem_mb: 2000, runtime: 20, cpus_per_task: 1}
# A study's tables and report are one sbatch job (its extremes, analysis and report in turn), not three: each job
# costs a queue wait and a status poll (the plugin polls 10 s less often each round no job has finished).
groups: [extremes=tables, analyse=tables, report=tables]
# Greedy job selection (see profiles/local): the ILP over thousands of ready cases costs more than it saves.
scheduler: greedy
