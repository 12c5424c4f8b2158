"""Rule align_utterance_<shard>: words and phones of the shard's utterances, and their per-frame phone streams."""

from speechmorph.align.stage import align_shard
from speechmorph.logs import start_job

sm = snakemake  # noqa: F821 (injected by Snakemake)
start_job(sm)
align_shard(sm.params.ids, sm.input.utterances, sm.output.aligned, extra=sm.params.extra, on_error=sm.params.on_error,
            timing_out=sm.output.timing)
