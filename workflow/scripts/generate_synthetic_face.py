"""Rule generate_synthetic_face: the synthetic corpus' face and reference masks."""

from speechmorph.synthetic import generate
from speechmorph.workflow_tools.logs import log_to

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = log_to(sm.log[0])
face = generate.make_face(sm.params.synthetic, sm.params.seed)
generate.save_face(face, sm.output.face)
log.info("face %dx%d written to %s", face.geometry.width, face.geometry.height, sm.output.face)
