"""Rule fetch_corpus: fetch the corpus into corpus.path and verify its checksums."""

from speechmorph.corpus.fetch import fetch
from speechmorph.workflow_tools.logs import log_to

sm = snakemake  # noqa: F821 (injected by Snakemake)
log_to(sm.log[0])
f = sm.params.fetch
fetch(f["source"], f["archives"], f["checksums"], sm.params.dest)
