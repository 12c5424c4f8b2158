"""Rule generate_synthetic_utterance: one synthetic utterance and its ground truth."""

from pathlib import Path

from speechmorph.synthetic import generate
from speechmorph.workflow_tools.logs import log_to

sm = snakemake  # noqa: F821 (injected by Snakemake)
log_to(sm.log[0])
face = generate.make_face(sm.params.synthetic, sm.params.seed)
generate.generate_utterance(sm.wildcards.uid, sm.params.synthetic, sm.params.fps, sm.params.seed, face,
                            Path(sm.output.video).parent, Path(sm.output.truth).parent)
