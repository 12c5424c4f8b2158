"""Rule generate_synthetic_utterance_<shard>: the shard's synthetic utterances and their ground truth."""

from pathlib import Path

from speechmorph.logs import start_job
from speechmorph.synthetic import generate

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
face = generate.make_face(sm.params.synthetic, sm.params.seed)
for uid, video, truth in zip(sm.params.ids, sm.output.video, sm.output.truth):
    generate.generate_utterance(uid, cfg=sm.params.synthetic, fps=sm.params.fps, seed=sm.params.seed, face=face,
                                source_dir=Path(video).parent, truth_dir=Path(truth).parent)
    log.info("%s: generated", uid)
