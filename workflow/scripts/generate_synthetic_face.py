"""Rule generate_synthetic_face: the synthetic corpus' face and reference masks."""

from speechmorph.synthetic import generate
from speechmorph.logs import start_job

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
face = generate.make_face(sm.params.synthetic, sm.params.seed)
generate.save_face(face, sm.output.face)
log.info("face %dx%d written to %s", face.geometry.width, face.geometry.height, sm.output.face)
