"""Rule check_vocabulary: every transcript word has a pronunciation, before any alignment runs."""

from speechmorph.atomic import write_json
from speechmorph.corpus.manifest import read_manifest
from speechmorph.align.stage import check_vocabulary, load_aligner
from speechmorph.logs import start_job

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
summary = check_vocabulary(read_manifest(sm.input.manifest), load_aligner(sm.params.extra), sm.input.manifest,
                           on_error=sm.params.on_error)
write_json(sm.output.vocabulary, summary)
log.info("%d utterances, %d distinct words; pronounced by eSpeak NG: %s; without a pronunciation (skipped): %s",
         summary["utterances"], summary["distinct_words"], ", ".join(summary["pronounced_by_espeak"]) or "none",
         ", ".join(summary["unpronounceable"]) or "none")
