"""Rule align_utterance: words and phones of one utterance, and its per-frame phone stream."""

from speechmorph.phonetic.stage import align_utterance, load_aligner
from speechmorph.workflow_tools.logs import log_to

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = log_to(sm.log[0])
record = align_utterance(sm.input.utterance, sm.output.aligned, load_aligner(sm.params.extra), sm.params.on_error)
log.info("%s: %s", sm.wildcards.uid, record.get("reason") or f"aligned ({record['source']}) in {record['align_s']} s")
