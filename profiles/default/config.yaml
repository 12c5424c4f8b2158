# Local defaults. Snakemake finds this profile by itself (profiles/default beside the Snakefile),
# so plain `snakemake all`, `make all` and the DVC stages' commands all use it.
# Command-line flags override these.
cores: all
rerun-incomplete: true
printshellcmds: true
show-failed-logs: true
# DVC restores files with new modification times; content, code and params decide reruns.
rerun-triggers: [code, input, params, software-env]
