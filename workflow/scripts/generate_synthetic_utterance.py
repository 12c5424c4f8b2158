"""Rule generate_synthetic_utterance: one synthetic utterance and its ground truth."""

from pathlib import Path

from speechmorph.logs import start_job
from speechmorph.synthetic import generate

sm = snakemake  # noqa: F821 (injected by Snakemake)
start_job(sm)
face = generate.make_face(sm.params.synthetic, sm.params.seed)
generate.generate_utterance(sm.wildcards.uid, cfg=sm.params.synthetic, fps=sm.params.fps, seed=sm.params.seed,
                            face=face,
                            source_dir=Path(sm.output.video).parent, truth_dir=Path(sm.output.truth).parent)
