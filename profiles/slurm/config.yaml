# A SLURM cluster: .venv/bin/snakemake all --workflow-profile profiles/slurm
# (the executor plugin snakemake-executor-plugin-slurm is installed with the project; a real
# single-node cluster for trying it: workflow/cluster/slurm-local.sh start).
# On another cluster change slurm_partition (and add slurm_account, or drop slurm-no-account),
# and raise runtime (minutes) for long GRID-sized jobs; every rule's mem_mb and threads come
# from the workflow itself.
executor: slurm
jobs: 100
rerun-incomplete: true
show-failed-logs: true
rerun-triggers: [code, input, params, software-env]
# A job that fails for a transient reason (a node lost, a job cancelled) is submitted again.
retries: 1
latency-wait: 30
seconds-between-status-checks: 5
slurm-init-seconds-before-status-checks: 5
slurm-no-account: true
# squeue, not sacct: sacct needs the accounting database, which a cluster may not run.
slurm-status-command: squeue
# The job names are Snakemake's run id (the plugin tracks jobs by it); the rule and its
# wildcards are in each job's comment: squeue -o "%i %k %T".
slurm-keep-successful-logs: true
slurm-logdir: .snakemake/slurm_logs
default-resources:
  slurm_partition: main
  runtime: 60
  mem_mb: 2000
  cpus_per_task: 1
# Per-utterance work already goes in bundles: one job per shard of corpus.shard_size utterances.
