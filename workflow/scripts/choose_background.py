"""Checkpoint choose_background: the utterance whose frames new renders are composited onto
(render.background, or the most typical training utterance of the default space)."""

from speechmorph.atomic import write_json
from speechmorph.logs import start_job
from speechmorph.trajectory import articulator, joint

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
choice = joint.background_choice(sm.params.background, articulator.load(sm.input.articulator).space)
write_json(sm.output.background, choice)
log.info("background: %s", choice)
