# A SLURM cluster: snakemake all --profile profiles/slurm
# (needs snakemake-executor-plugin-slurm, installed with the project).
executor: slurm
jobs: 100
rerun-incomplete: true
show-failed-logs: true
rerun-triggers: [code, input, params, software-env]
default-resources:
  slurm_partition: ""
  runtime: 60
  mem_mb: 4000
  cpus_per_task: 1
