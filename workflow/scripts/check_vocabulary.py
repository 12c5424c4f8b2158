"""Rule check_vocabulary: every transcript word has a pronunciation, before any alignment runs."""

from speechmorph.atomic import write_json
from speechmorph.corpus.manifest import read_manifest
from speechmorph.phonetic.stage import check_vocabulary, load_aligner
from speechmorph.workflow_tools.logs import log_to

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = log_to(sm.log[0])
summary = check_vocabulary(read_manifest(sm.input.manifest), load_aligner(sm.params.extra), sm.input.manifest)
write_json(sm.output.vocabulary, summary)
log.info("%d utterances, %d distinct words, all pronounceable", summary["utterances"], summary["distinct_words"])
