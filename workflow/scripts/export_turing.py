"""Rule export_turing: stimuli, trial lists, the jsPsych experiment folder, the answer key."""

from pathlib import Path

from speechmorph.turing.export import export
from speechmorph.workflow_tools.logs import log_to

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = log_to(sm.log[0])
clips = {}
for uid, real, synthetic in zip(sm.params.uids, sm.input.real, sm.input.synthetic):
    clips[(uid, "real")], clips[(uid, "synthetic")] = Path(real), Path(synthetic)
info = export(clips, Path(sm.input.node_modules).parent, sm.params.turing["subjects"], sm.params.seed,
              Path(sm.output.export))
log.info("Turing export: %s", info)
