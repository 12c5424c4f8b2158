"""Rule sweep_point: one point of a sweep, a nested run of the MMM stage onward (speechmorph.sweeps.points)."""

from pathlib import Path

from speechmorph.atomic import read_json, write_json
from speechmorph.logs import start_job
from speechmorph.sweeps.points import sweep_point

sm = snakemake  # noqa: F821 (injected by Snakemake)
start_job(sm)
point = sweep_point(run=Path(sm.params.run), sweep=sm.wildcards.sweep, value=int(sm.wildcards.value),
                    config=sm.params.config, region=Path(sm.input.region), allowed_rules=list(sm.params.rules),
                    background=read_json(sm.input.background)["id"], cores=sm.threads, profile=sm.params.profile,
                    log_path=Path(sm.log[0]).with_suffix(".snakemake.log"))
write_json(sm.output.point, point)
