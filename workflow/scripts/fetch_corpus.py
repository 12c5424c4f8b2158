"""Rule fetch_corpus: fetch the corpus into corpus.path and verify its checksums."""

from speechmorph.corpus.fetch import fetch
from speechmorph.logs import start_job

sm = snakemake  # noqa: F821 (injected by Snakemake)
start_job(sm)
f = sm.params.fetch
fetch(f["source"], archives=f["archives"], checksums=f["checksums"], dest=sm.params.dest)
