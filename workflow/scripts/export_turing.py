"""Rule export_turing: stimuli, trial lists, the jsPsych experiment folder, the answer key."""

from pathlib import Path

from speechmorph.turing.export import export
from speechmorph.logs import start_job

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
clips = {}
for uid, real, synthetic in zip(sm.params.uids, sm.input.real, sm.input.synthetic):
    clips[(uid, "real")], clips[(uid, "synthetic")] = Path(real), Path(synthetic)
info = export(clips, Path(sm.input.node_modules).parent, subjects=sm.params.subjects, seed=sm.params.seed,
              out_dir=Path(sm.output.export))
log.info("Turing export: %s", info)
