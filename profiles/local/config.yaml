# One machine: every core, keep going past a failed job so the other cases still finish.
cores: all
keep-going: true
printshellcmds: false
rerun-incomplete: true
# The rules' run: blocks only hand a command to shell(); in threads they skip re-parsing the workflow in a new
# Snakemake process for every job (about 1.5 s each).
force-use-threads: true
# Greedy job selection: the default ILP solves a problem over every ready job each round, which at thousands of
# cases costs more than it saves (a 1,000-case sweep: 486 cases in 150 s greedy, 320 with the ILP).
scheduler: greedy
