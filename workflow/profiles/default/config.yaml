# Local defaults, used by `make all`:
#   snakemake all --workflow-profile workflow/profiles/default
# Command-line flags override these.
cores: all
rerun-incomplete: true
printshellcmds: true
show-failed-logs: true
# DVC restores files with new modification times; content, code and params decide reruns.
rerun-triggers: [code, input, params, software-env]
