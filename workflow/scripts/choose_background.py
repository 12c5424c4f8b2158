"""Checkpoint choose_background: the utterance whose frames new renders are composited onto
(render.background, or the most typical training utterance of the default space)."""

from speechmorph.atomic import write_json
from speechmorph.trajectory import articulator, joint
from speechmorph.workflow_tools.logs import log_to

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = log_to(sm.log[0])
chosen = sm.params.background
rule = "render.background"
if chosen is None:
    chosen = joint.typical_session(articulator.load(sm.input.articulator).space)
    rule = "the training utterance whose mean mouth shape and appearance are nearest the corpus mean"
write_json(sm.output.background, {"id": chosen, "rule": rule})
log.info("background: %s (%s)", chosen, rule)
